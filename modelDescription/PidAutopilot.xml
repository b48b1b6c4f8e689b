<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PidAutopilot" guid="{cf859836-1bec-6b0c-697b-df4c3c33b681}" description="Seed 002 PID pitch autopilot (parallel form, filtered derivative) with an outer proportional depth loop and a heading PID; discrete at sample_time, clamping anti-windup, output limits" generationTool="auv-cosim fmi2 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PidAutopilot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.05"/>
  <ModelVariables>
    <ScalarVariable name="z" valueReference="0" description="Depth, positive down" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="1" description="Pitch angle, positive nose up" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="2" description="Pitch rate (used when rate_feedback = true)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="3" description="Heading" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="4" description="Yaw rate (used when rate_feedback = true)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref" valueReference="5" description="Depth reference (depth_loop = true)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref" valueReference="6" description="Heading reference; the error is wrapped to (-pi, pi]" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_in" valueReference="7" description="Pitch reference used instead of the depth loop when depth_loop = false" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_cmd" valueReference="8" description="Stern plane command: plane_sign * pitch PID, clamped to delta_s_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_cmd" valueReference="9" description="Port bow plane command: bow_plane_ratio * delta_s_cmd, clamped to delta_b_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_cmd" valueReference="10" description="Starboard bow plane command (equal to delta_bp_cmd)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_cmd" valueReference="11" description="Rudder command: rudder_sign * heading PID, clamped to delta_r_max" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref" valueReference="12" description="Pitch reference of the inner loop: kpd*(z_ref - z) clamped to theta_ref_max, or theta_ref_in" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_integral" valueReference="13" description="Integral term of the pitch PID (before plane_sign)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="heading_integral" valueReference="14" description="Integral term of the heading PID (before rudder_sign)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sample_time" valueReference="15" description="Controller sample time Ts (≥ 1 µs); samples at t0 + k·Ts inside any communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="kp_pitch" valueReference="16" description="Pitch PID proportional gain [rad/rad]" causality="parameter" variability="tunable" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_pitch" valueReference="17" description="Pitch PID integral gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="kd_pitch" valueReference="18" description="Pitch PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="n_pitch" valueReference="19" description="Pitch PID derivative filter coefficient N (filter pole at -N)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="kpd" valueReference="20" description="Depth loop gain [rad/m]: theta_ref = kpd*(z_ref - z); negative, since nose up reduces depth" causality="parameter" variability="tunable" initial="exact">
      <Real start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_max" valueReference="21" description="Limit on |theta_ref| [rad]" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="depth_loop" valueReference="22" description="true: theta_ref from the depth loop; false: theta_ref = theta_ref_in (pitch autopilot alone)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="kp_heading" valueReference="23" description="Heading PID proportional gain [rad/rad]" causality="parameter" variability="tunable" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="ki_heading" valueReference="24" description="Heading PID integral gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="kd_heading" valueReference="25" description="Heading PID derivative gain" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_heading" valueReference="26" description="Heading PID derivative filter coefficient N" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="rate_feedback" valueReference="27" description="false: derivative of the filtered error (seed 002 form); true: -kd*n/(s+n) applied to the measured rate q (r), no derivative kick" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="plane_sign" valueReference="28" description="Sign of the pitch response to a positive plane command: +1 = seed 002 linear model (positive delta raises theta), -1 = NPS AUV II / AuvPlant (positive delta_s pitches nose down)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="rudder_sign" valueReference="29" description="Sign of the heading response to a positive rudder: -1 = AuvPlant (positive delta_r turns to port, psi decreases), +1 = the opposite convention" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="bow_plane_ratio" valueReference="30" description="Bow plane command as a multiple of the stern plane command (0: bow planes held at zero)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_max" valueReference="31" description="Stern plane command limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_b_max" valueReference="32" description="Bow plane command limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_max" valueReference="33" description="Rudder command limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
