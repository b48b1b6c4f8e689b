<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ModelFollowingAutopilot" guid="{f3f8170d-383c-d73f-c319-6a48c0a964ce}" description="Seed 000 (Boncal 1987) LQR model-following maneuvering autopilot for NPS AUV II: 19-state pitch-plane design (full 30-state design with design_states = 30), stored dive/rise maneuvers; SI units" generationTool="auv-cosim fmi2 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ModelFollowingAutopilot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rpm">
      <BaseUnit s="-1" rad="1" factor="0.10471975511965977"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, parameter checks, maneuver and mode changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Steps the model could not complete (fmi2Discard)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, including illegal call sequences"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="0" description="Plant surge velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="1.8288"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="1" description="Plant sway velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="2" description="Plant heave velocity" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="3" description="Plant roll rate" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="4" description="Plant pitch rate" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="5" description="Plant yaw rate" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="6" description="Plant north position (not fed back: zero gain)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="7" description="Plant east position (not fed back: zero gain)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="8" description="Plant depth; also the reference model&apos;s initial depth" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="9" description="Plant roll" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="10" description="Plant pitch" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="11" description="Plant heading (not fed back: zero gain)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver" valueReference="12" description="Maneuver of the bag started by the next trigger: 1 = dive, 2 = rise" causality="input" variability="discrete">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver_start" valueReference="13" description="Trigger: a maneuver starts at each communication point where this value differs from the last one" causality="input" variability="discrete">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="depth_change" valueReference="14" description="Ordered depth change (magnitude; the maneuver gives the direction)" causality="input" variability="continuous">
      <Real unit="m" min="0.0" start="30.48"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_cmd" valueReference="15" description="Stern plane command, within +-plane_limit" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_cmd" valueReference="16" description="Port bow plane command, within +-plane_limit" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_cmd" valueReference="17" description="Starboard bow plane command, within +-plane_limit" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="w_model" valueReference="18" description="Reference model heave velocity" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="q_model" valueReference="19" description="Reference model pitch rate" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="z_model" valueReference="20" description="Reference model depth" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_model" valueReference="21" description="Reference model pitch" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_model" valueReference="22" description="Reference model north position on its nominal path x0 + model_speed t" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_model" valueReference="23" description="Model command u_m: stern plane" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_model" valueReference="24" description="Model command u_m: port bow plane" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_model" valueReference="25" description="Model command u_m: starboard bow plane" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="predicted_depth" valueReference="26" description="Depth the model ends at if it pulls out now (the pull-out criterion)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="target_depth" valueReference="27" description="Ordered depth of the running maneuver" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="maneuver_phase" valueReference="28" description="0 idle, 1 planes deflected, 2 pitch held, 3 pulling out, 4 planes zeroed" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="model_speed" valueReference="29" description="Speed of the straight flight the model and gains are designed at (6 ft/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="1.8288"/>
    </ScalarVariable>
    <ScalarVariable name="rigid_body_signs" valueReference="30" description="Linearize the plant with 1 = MSS or 2 = DTNSRDC rigid-body signs (as AuvPlant)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="feedback_enabled" valueReference="31" description="false = predictor only: the planes get the model commands u_m (seed 000 ch. VI.C)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="control_penalty" valueReference="32" description="What R penalizes: 1 = the plant input u_p (seed 000 eq. 4.25, u_p = -K x); 2 = the correction u_p - u_m (u_p = u_m - K x)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="q_w" valueReference="33" description="Table 1 heave-rate error weight, 1 per (ft/s)^2 = 10.76 per (m/s)^2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="10.763910416709722"/>
    </ScalarVariable>
    <ScalarVariable name="q_q" valueReference="34" description="Table 1 pitch-rate error weight [per (rad/s)^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="q_z" valueReference="35" description="Table 1 depth error weight, 60 per ft^2 = 645.8 per m^2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="645.8346250025833"/>
    </ScalarVariable>
    <ScalarVariable name="q_theta" valueReference="36" description="Table 1 pitch error weight [per rad^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="r_rudder" valueReference="37" description="Table 2 rudder weight [per rad^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_stern" valueReference="38" description="Table 2 stern plane weight [per rad^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_bow" valueReference="39" description="Table 2 bow plane weight, each [per rad^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_rpm" valueReference="40" description="Table 2 propeller weight [per rpm^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="r_buoyancy" valueReference="41" description="Table 2 buoyancy weight, 1e6 per lbf^2 = 5.05e4 per N^2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="50539.06089760888"/>
    </ScalarVariable>
    <ScalarVariable name="plane_limit" valueReference="42" description="Plane stops on every command (seed 000: 0.6 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="dive_plane_angle" valueReference="43" description="Plane deflection that starts a depth change (15 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_limit" valueReference="44" description="Model pitch at which the planes go to the trim that holds it (37 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.6457718232379019"/>
    </ScalarVariable>
    <ScalarVariable name="pullout_angle" valueReference="45" description="Reversed plane deflection of the pull-out (11 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.19198621771937624"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_tolerance" valueReference="46" description="Pitch within which the pull-out ends and the planes are zeroed (4.1 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.0715584993317675"/>
    </ScalarVariable>
    <ScalarVariable name="riccati_residual" valueReference="47" description="Relative residual of the composite CARE solved (16 states: x y psi are unobservable)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="riccati_residual_19" valueReference="48" description="Relative residual of the gain-determining rows of the 19-state composite CARE" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="max_pole_real_part" valueReference="49" description="Largest real part of the closed-loop plant poles, x y psi integrators excluded" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="model_rpm" valueReference="50" description="Propeller speed of straight flight at model_speed" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="predictor_step" valueReference="51" description="Step of the pull-out predictor" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="model_pole_max_real_part" valueReference="52" description="Largest real part of the reference model&apos;s w q theta subsystem" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_u" valueReference="53" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_v" valueReference="54" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_w" valueReference="55" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_p" valueReference="56" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_q" valueReference="57" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_r" valueReference="58" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_x" valueReference="59" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_y" valueReference="60" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_z" valueReference="61" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_phi" valueReference="62" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_theta" valueReference="63" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_s_psi" valueReference="64" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_u" valueReference="65" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_v" valueReference="66" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_w" valueReference="67" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_p" valueReference="68" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_q" valueReference="69" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_r" valueReference="70" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_x" valueReference="71" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_y" valueReference="72" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_z" valueReference="73" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_phi" valueReference="74" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_theta" valueReference="75" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bp_psi" valueReference="76" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_u" valueReference="77" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_v" valueReference="78" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_w" valueReference="79" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_p" valueReference="80" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_q" valueReference="81" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_r" valueReference="82" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_x" valueReference="83" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_y" valueReference="84" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_z" valueReference="85" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_phi" valueReference="86" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_theta" valueReference="87" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K3_delta_bs_psi" valueReference="88" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_s_w_model" valueReference="89" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_s_q_model" valueReference="90" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_s_z_model" valueReference="91" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_s_theta_model" valueReference="92" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_bp_w_model" valueReference="93" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_bp_q_model" valueReference="94" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_bp_z_model" valueReference="95" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_bp_theta_model" valueReference="96" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_bs_w_model" valueReference="97" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_bs_q_model" valueReference="98" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_bs_z_model" valueReference="99" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K2_delta_bs_theta_model" valueReference="100" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_s_delta_s_model" valueReference="101" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_s_delta_bp_model" valueReference="102" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_s_delta_bs_model" valueReference="103" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_bp_delta_s_model" valueReference="104" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_bp_delta_bp_model" valueReference="105" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_bp_delta_bs_model" valueReference="106" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_bs_delta_s_model" valueReference="107" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_bs_delta_bp_model" valueReference="108" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K1_delta_bs_delta_bs_model" valueReference="109" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pole_1_re" valueReference="110" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_1_im" valueReference="111" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_2_re" valueReference="112" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_2_im" valueReference="113" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_3_re" valueReference="114" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_3_im" valueReference="115" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_4_re" valueReference="116" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_4_im" valueReference="117" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_5_re" valueReference="118" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_5_im" valueReference="119" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_6_re" valueReference="120" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_6_im" valueReference="121" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_7_re" valueReference="122" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_7_im" valueReference="123" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_8_re" valueReference="124" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_8_im" valueReference="125" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_9_re" valueReference="126" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_9_im" valueReference="127" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_10_re" valueReference="128" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_10_im" valueReference="129" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_11_re" valueReference="130" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_11_im" valueReference="131" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_12_re" valueReference="132" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="pole_12_im" valueReference="133" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="design_states" valueReference="134" description="Composite of the design: 19 = seed 000 ch. VI pitch plane (12 plant states, w q z theta model states, 3 plane commands); 30 = the full design (12 plant, 12 model states, all 6 inputs; the rudder command is then fed back too)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="19" max="30" start="19"/>
    </ScalarVariable>
    <ScalarVariable name="q_u" valueReference="135" description="30-state only: surge error weight, as heave (not in seed 000): 10.76 per (m/s)^2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="10.763910416709722"/>
    </ScalarVariable>
    <ScalarVariable name="q_v" valueReference="136" description="30-state only: sway error weight, as heave (not in seed 000): 10.76 per (m/s)^2" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="10.763910416709722"/>
    </ScalarVariable>
    <ScalarVariable name="q_p" valueReference="137" description="30-state only: roll-rate error weight, as pitch rate (not in seed 000) [per (rad/s)^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="q_r" valueReference="138" description="30-state only: yaw-rate error weight, as pitch rate (not in seed 000) [per (rad/s)^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="q_phi" valueReference="139" description="30-state only: roll error weight, as pitch (not in seed 000) [per rad^2]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_cmd" valueReference="140" description="Rudder command, within +-plane_limit (30-state design; 0 with design_states = 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="u_model" valueReference="141" description="Reference model surge velocity, model_speed + its deviation (model_speed with design_states = 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_model" valueReference="142" description="Reference model sway velocity (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p_model" valueReference="143" description="Reference model roll rate (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_model" valueReference="144" description="Reference model yaw rate (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="y_model" valueReference="145" description="Reference model east position: the plant&apos;s y at initialization + the model&apos;s deviation" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi_model" valueReference="146" description="Reference model roll (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="psi_model" valueReference="147" description="Reference model heading deviation from the straight path (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_model" valueReference="148" description="Model command u_m: rudder (the stored maneuvers give 0)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="structural_zero_poles" valueReference="149" description="How many of the closed-loop plant poles pole_k are structural zeros: the x y psi integrators, unobservable, with zero gain (the smallest in magnitude)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="applied_max_pole_real_part" valueReference="150" description="Largest real part of A_p - B_p K3 with only the rows the FMU outputs (planes, and rudder when 30-state), x y psi integrators excluded" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
