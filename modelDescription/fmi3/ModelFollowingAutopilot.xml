<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ModelFollowingAutopilot" instantiationToken="{2708c357-f144-44e6-1dac-5a2c5c09a5df}" description="Seed 000 (Boncal 1987) LQR model-following maneuvering autopilot for NPS AUV II: 19-state pitch-plane design (full 30-state design with design_states = 30), stored dive/rise maneuvers; SI units" generationTool="auv-cosim fmi3 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="ModelFollowingAutopilot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" recommendedIntermediateInputSmoothness="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <EnumerationType name="Maneuver">
      <Item name="dive" value="1" description="The stored dive"/>
      <Item name="rise" value="2" description="The stored rise"/>
    </EnumerationType>
    <EnumerationType name="RigidBodySigns">
      <Item name="mss" value="1" description="As MSS npsauv.m (2024)"/>
      <Item name="dtnsrdc" value="2" description="DTNSRDC / seed 000 signs"/>
    </EnumerationType>
    <EnumerationType name="ControlPenalty">
      <Item name="plant_input" value="1" description="R penalizes the plant input u_p"/>
      <Item name="correction" value="2" description="R penalizes the correction u_p - u_m"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, parameter checks, maneuver and mode changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Steps the model could not complete (fmi3Discard)"/>
    <Category name="logStatusError" description="Calls that return fmi3Error, including illegal call sequences"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="151" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="u" valueReference="0" description="Plant surge velocity" causality="input" variability="continuous" unit="m/s" start="1.8288"/>
    <Float64 name="v" valueReference="1" description="Plant sway velocity" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="w" valueReference="2" description="Plant heave velocity" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="p" valueReference="3" description="Plant roll rate" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="q" valueReference="4" description="Plant pitch rate" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="r" valueReference="5" description="Plant yaw rate" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="x" valueReference="6" description="Plant north position (not fed back: zero gain)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="y" valueReference="7" description="Plant east position (not fed back: zero gain)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="z" valueReference="8" description="Plant depth; also the reference model&apos;s initial depth" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="phi" valueReference="9" description="Plant roll" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="theta" valueReference="10" description="Plant pitch" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="psi" valueReference="11" description="Plant heading (not fed back: zero gain)" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Enumeration name="maneuver" valueReference="12" description="Maneuver of the bag started by the next trigger: 1 = dive, 2 = rise" causality="input" variability="discrete" declaredType="Maneuver" start="1"/>
    <Int32 name="maneuver_start" valueReference="13" description="Trigger: a maneuver starts at each communication point where this value differs from the last one" causality="input" variability="discrete" start="0"/>
    <Float64 name="depth_change" valueReference="14" description="Ordered depth change (magnitude; the maneuver gives the direction)" causality="input" variability="continuous" unit="m" min="0.0" start="30.48"/>
    <Float64 name="delta_s_cmd" valueReference="15" description="Stern plane command, within +-plane_limit" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="delta_bp_cmd" valueReference="16" description="Port bow plane command, within +-plane_limit" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="delta_bs_cmd" valueReference="17" description="Starboard bow plane command, within +-plane_limit" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="w_model" valueReference="18" description="Reference model heave velocity" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="q_model" valueReference="19" description="Reference model pitch rate" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="z_model" valueReference="20" description="Reference model depth" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="theta_model" valueReference="21" description="Reference model pitch" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="x_model" valueReference="22" description="Reference model north position on its nominal path x0 + model_speed t" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="delta_s_model" valueReference="23" description="Model command u_m: stern plane" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="delta_bp_model" valueReference="24" description="Model command u_m: port bow plane" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="delta_bs_model" valueReference="25" description="Model command u_m: starboard bow plane" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="predicted_depth" valueReference="26" description="Depth the model ends at if it pulls out now (the pull-out criterion)" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="target_depth" valueReference="27" description="Ordered depth of the running maneuver" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="maneuver_phase" valueReference="28" description="0 idle, 1 planes deflected, 2 pitch held, 3 pulling out, 4 planes zeroed" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="model_speed" valueReference="29" description="Speed of the straight flight the model and gains are designed at (6 ft/s)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="0.0" start="1.8288"/>
    <Enumeration name="rigid_body_signs" valueReference="30" description="Linearize the plant with 1 = MSS or 2 = DTNSRDC rigid-body signs (as AuvPlant)" causality="parameter" variability="fixed" declaredType="RigidBodySigns" initial="exact" start="1"/>
    <Boolean name="feedback_enabled" valueReference="31" description="false = predictor only: the planes get the model commands u_m (seed 000 ch. VI.C)" causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Enumeration name="control_penalty" valueReference="32" description="What R penalizes: 1 = the plant input u_p (seed 000 eq. 4.25, u_p = -K x); 2 = the correction u_p - u_m (u_p = u_m - K x)" causality="parameter" variability="fixed" declaredType="ControlPenalty" initial="exact" start="1"/>
    <Float64 name="q_w" valueReference="33" description="Table 1 heave-rate error weight, 1 per (ft/s)^2 = 10.76 per (m/s)^2" causality="parameter" variability="fixed" initial="exact" min="0.0" start="10.763910416709722"/>
    <Float64 name="q_q" valueReference="34" description="Table 1 pitch-rate error weight [per (rad/s)^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.6"/>
    <Float64 name="q_z" valueReference="35" description="Table 1 depth error weight, 60 per ft^2 = 645.8 per m^2" causality="parameter" variability="fixed" initial="exact" min="0.0" start="645.8346250025833"/>
    <Float64 name="q_theta" valueReference="36" description="Table 1 pitch error weight [per rad^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="2.5"/>
    <Float64 name="r_rudder" valueReference="37" description="Table 2 rudder weight [per rad^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="10000.0"/>
    <Float64 name="r_stern" valueReference="38" description="Table 2 stern plane weight [per rad^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1000.0"/>
    <Float64 name="r_bow" valueReference="39" description="Table 2 bow plane weight, each [per rad^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1000.0"/>
    <Float64 name="r_rpm" valueReference="40" description="Table 2 propeller weight [per rpm^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1000000.0"/>
    <Float64 name="r_buoyancy" valueReference="41" description="Table 2 buoyancy weight, 1e6 per lbf^2 = 5.05e4 per N^2" causality="parameter" variability="fixed" initial="exact" min="0.0" start="50539.06089760888"/>
    <Float64 name="plane_limit" valueReference="42" description="Plane stops on every command (seed 000: 0.6 rad)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.6"/>
    <Float64 name="dive_plane_angle" valueReference="43" description="Plane deflection that starts a depth change (15 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.2617993877991494"/>
    <Float64 name="pitch_limit" valueReference="44" description="Model pitch at which the planes go to the trim that holds it (37 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.6457718232379019"/>
    <Float64 name="pullout_angle" valueReference="45" description="Reversed plane deflection of the pull-out (11 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.19198621771937624"/>
    <Float64 name="pitch_tolerance" valueReference="46" description="Pitch within which the pull-out ends and the planes are zeroed (4.1 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.0715584993317675"/>
    <Float64 name="riccati_residual" valueReference="47" description="Relative residual of the composite CARE solved (16 states: x y psi are unobservable)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="riccati_residual_19" valueReference="48" description="Relative residual of the gain-determining rows of the 19-state composite CARE" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="max_pole_real_part" valueReference="49" description="Largest real part of the closed-loop plant poles, x y psi integrators excluded" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="model_rpm" valueReference="50" description="Propeller speed of straight flight at model_speed" causality="calculatedParameter" variability="fixed" initial="calculated" unit="rpm"/>
    <Float64 name="predictor_step" valueReference="51" description="Step of the pull-out predictor" causality="calculatedParameter" variability="fixed" initial="calculated" unit="s"/>
    <Float64 name="model_pole_max_real_part" valueReference="52" description="Largest real part of the reference model&apos;s w q theta subsystem" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="K3_delta_s_u" valueReference="53" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_v" valueReference="54" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_w" valueReference="55" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_p" valueReference="56" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_q" valueReference="57" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_r" valueReference="58" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_x" valueReference="59" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_y" valueReference="60" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_z" valueReference="61" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_phi" valueReference="62" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_theta" valueReference="63" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_s_psi" valueReference="64" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_u" valueReference="65" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_v" valueReference="66" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_w" valueReference="67" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_p" valueReference="68" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_q" valueReference="69" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_r" valueReference="70" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_x" valueReference="71" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_y" valueReference="72" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_z" valueReference="73" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_phi" valueReference="74" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_theta" valueReference="75" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bp_psi" valueReference="76" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_u" valueReference="77" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_v" valueReference="78" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_w" valueReference="79" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_p" valueReference="80" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_q" valueReference="81" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_r" valueReference="82" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_x" valueReference="83" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_y" valueReference="84" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_z" valueReference="85" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_phi" valueReference="86" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_theta" valueReference="87" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K3_delta_bs_psi" valueReference="88" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_s_w_model" valueReference="89" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_s_q_model" valueReference="90" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_s_z_model" valueReference="91" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_s_theta_model" valueReference="92" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_bp_w_model" valueReference="93" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_bp_q_model" valueReference="94" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_bp_z_model" valueReference="95" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_bp_theta_model" valueReference="96" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_bs_w_model" valueReference="97" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_bs_q_model" valueReference="98" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_bs_z_model" valueReference="99" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K2_delta_bs_theta_model" valueReference="100" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_s_delta_s_model" valueReference="101" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_s_delta_bp_model" valueReference="102" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_s_delta_bs_model" valueReference="103" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_bp_delta_s_model" valueReference="104" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_bp_delta_bp_model" valueReference="105" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_bp_delta_bs_model" valueReference="106" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_bs_delta_s_model" valueReference="107" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_bs_delta_bp_model" valueReference="108" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K1_delta_bs_delta_bs_model" valueReference="109" description="Model-following gain (u_p = -(K3 x_p + K2 x_m + K1 u_m)), from LQR at initialization" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="pole_1_re" valueReference="110" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_1_im" valueReference="111" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_2_re" valueReference="112" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_2_im" valueReference="113" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_3_re" valueReference="114" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_3_im" valueReference="115" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_4_re" valueReference="116" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_4_im" valueReference="117" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_5_re" valueReference="118" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_5_im" valueReference="119" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_6_re" valueReference="120" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_6_im" valueReference="121" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_7_re" valueReference="122" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_7_im" valueReference="123" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_8_re" valueReference="124" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_8_im" valueReference="125" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_9_re" valueReference="126" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_9_im" valueReference="127" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_10_re" valueReference="128" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_10_im" valueReference="129" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_11_re" valueReference="130" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_11_im" valueReference="131" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_12_re" valueReference="132" description="Closed-loop plant pole (A_p - B_p K3), real part; sorted by real part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Float64 name="pole_12_im" valueReference="133" description="Closed-loop plant pole, imaginary part" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
    <Int32 name="design_states" valueReference="134" description="Composite of the design: 19 = seed 000 ch. VI pitch plane (12 plant states, w q z theta model states, 3 plane commands); 30 = the full design (12 plant, 12 model states, all 6 inputs; the rudder command is then fed back too)" causality="parameter" variability="fixed" initial="exact" min="19" max="30" start="19"/>
    <Float64 name="q_u" valueReference="135" description="30-state only: surge error weight, as heave (not in seed 000): 10.76 per (m/s)^2" causality="parameter" variability="fixed" initial="exact" min="0.0" start="10.763910416709722"/>
    <Float64 name="q_v" valueReference="136" description="30-state only: sway error weight, as heave (not in seed 000): 10.76 per (m/s)^2" causality="parameter" variability="fixed" initial="exact" min="0.0" start="10.763910416709722"/>
    <Float64 name="q_p" valueReference="137" description="30-state only: roll-rate error weight, as pitch rate (not in seed 000) [per (rad/s)^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.6"/>
    <Float64 name="q_r" valueReference="138" description="30-state only: yaw-rate error weight, as pitch rate (not in seed 000) [per (rad/s)^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.6"/>
    <Float64 name="q_phi" valueReference="139" description="30-state only: roll error weight, as pitch (not in seed 000) [per rad^2]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="2.5"/>
    <Float64 name="delta_r_cmd" valueReference="140" description="Rudder command, within +-plane_limit (30-state design; 0 with design_states = 19)" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="u_model" valueReference="141" description="Reference model surge velocity, model_speed + its deviation (model_speed with design_states = 19)" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="v_model" valueReference="142" description="Reference model sway velocity (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="p_model" valueReference="143" description="Reference model roll rate (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="r_model" valueReference="144" description="Reference model yaw rate (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="y_model" valueReference="145" description="Reference model east position: the plant&apos;s y at initialization + the model&apos;s deviation" causality="output" variability="discrete" initial="calculated" unit="m"/>
    <Float64 name="phi_model" valueReference="146" description="Reference model roll (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="psi_model" valueReference="147" description="Reference model heading deviation from the straight path (0 with design_states = 19)" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="delta_r_model" valueReference="148" description="Model command u_m: rudder (the stored maneuvers give 0)" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="structural_zero_poles" valueReference="149" description="How many of the closed-loop plant poles pole_k are structural zeros: the x y psi integrators, unobservable, with zero gain (the smallest in magnitude)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="applied_max_pole_real_part" valueReference="150" description="Largest real part of A_p - B_p K3 with only the rows the FMU outputs (planes, and rudder when 30-state), x y psi integrators excluded" causality="calculatedParameter" variability="fixed" initial="calculated" unit="1/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="140" dependencies=""/>
    <Output valueReference="141" dependencies=""/>
    <Output valueReference="142" dependencies=""/>
    <Output valueReference="143" dependencies=""/>
    <Output valueReference="144" dependencies=""/>
    <Output valueReference="145" dependencies=""/>
    <Output valueReference="146" dependencies=""/>
    <Output valueReference="147" dependencies=""/>
    <Output valueReference="148" dependencies=""/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
  </ModelStructure>
</fmiModelDescription>
