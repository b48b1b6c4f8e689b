<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PidAutopilot" instantiationToken="{67350b2c-8441-1312-ae4b-44cde9fea52b}" description="Seed 002 PID pitch autopilot (parallel form, filtered derivative) with an outer proportional depth loop and a heading PID; discrete at sample_time, clamping anti-windup, output limits" generationTool="auv-cosim fmi3 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="PidAutopilot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" recommendedIntermediateInputSmoothness="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusDiscard" description="Steps the model could not complete (fmi3Discard)"/>
    <Category name="logStatusError" description="Calls that return fmi3Error, including illegal call sequences"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.05"/>
  <ModelVariables>
    <Float64 name="time" valueReference="34" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="z" valueReference="0" description="Depth, positive down" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="theta" valueReference="1" description="Pitch angle, positive nose up" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="q" valueReference="2" description="Pitch rate (used when rate_feedback = true)" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="psi" valueReference="3" description="Heading" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="r" valueReference="4" description="Yaw rate (used when rate_feedback = true)" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="z_ref" valueReference="5" description="Depth reference (depth_loop = true)" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="psi_ref" valueReference="6" description="Heading reference; the error is wrapped to (-pi, pi]" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="theta_ref_in" valueReference="7" description="Pitch reference used instead of the depth loop when depth_loop = false" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="delta_s_cmd" valueReference="8" description="Stern plane command: plane_sign * pitch PID, clamped to delta_s_max" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="delta_bp_cmd" valueReference="9" description="Port bow plane command: bow_plane_ratio * delta_s_cmd, clamped to delta_b_max" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="delta_bs_cmd" valueReference="10" description="Starboard bow plane command (equal to delta_bp_cmd)" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="delta_r_cmd" valueReference="11" description="Rudder command: rudder_sign * heading PID, clamped to delta_r_max" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="theta_ref" valueReference="12" description="Pitch reference of the inner loop: kpd*(z_ref - z) clamped to theta_ref_max, or theta_ref_in" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="pitch_integral" valueReference="13" description="Integral term of the pitch PID (before plane_sign)" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="heading_integral" valueReference="14" description="Integral term of the heading PID (before rudder_sign)" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="sample_time" valueReference="15" description="Controller sample time Ts (≥ 1 µs); samples at t0 + k·Ts inside any communication step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" start="0.05"/>
    <Float64 name="kp_pitch" valueReference="16" description="Pitch PID proportional gain [rad/rad]" causality="parameter" variability="tunable" initial="exact" start="1.0"/>
    <Float64 name="ki_pitch" valueReference="17" description="Pitch PID integral gain" causality="parameter" variability="tunable" initial="exact" unit="1/s" start="0.1"/>
    <Float64 name="kd_pitch" valueReference="18" description="Pitch PID derivative gain" causality="parameter" variability="tunable" initial="exact" unit="s" start="0.5"/>
    <Float64 name="n_pitch" valueReference="19" description="Pitch PID derivative filter coefficient N (filter pole at -N)" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" start="20.0"/>
    <Float64 name="kpd" valueReference="20" description="Depth loop gain [rad/m]: theta_ref = kpd*(z_ref - z); negative, since nose up reduces depth" causality="parameter" variability="tunable" initial="exact" start="-0.1"/>
    <Float64 name="theta_ref_max" valueReference="21" description="Limit on |theta_ref| [rad]" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.35"/>
    <Boolean name="depth_loop" valueReference="22" description="true: theta_ref from the depth loop; false: theta_ref = theta_ref_in (pitch autopilot alone)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="kp_heading" valueReference="23" description="Heading PID proportional gain [rad/rad]" causality="parameter" variability="tunable" initial="exact" start="1.0"/>
    <Float64 name="ki_heading" valueReference="24" description="Heading PID integral gain" causality="parameter" variability="tunable" initial="exact" unit="1/s" start="0.0"/>
    <Float64 name="kd_heading" valueReference="25" description="Heading PID derivative gain" causality="parameter" variability="tunable" initial="exact" unit="s" start="1.0"/>
    <Float64 name="n_heading" valueReference="26" description="Heading PID derivative filter coefficient N" causality="parameter" variability="tunable" initial="exact" unit="1/s" min="0.0" start="20.0"/>
    <Boolean name="rate_feedback" valueReference="27" description="false: derivative of the filtered error (seed 002 form); true: -kd*n/(s+n) applied to the measured rate q (r), no derivative kick" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Int32 name="plane_sign" valueReference="28" description="Sign of the pitch response to a positive plane command: +1 = seed 002 linear model (positive delta raises theta), -1 = NPS AUV II / AuvPlant (positive delta_s pitches nose down)" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="-1"/>
    <Int32 name="rudder_sign" valueReference="29" description="Sign of the heading response to a positive rudder: -1 = AuvPlant (positive delta_r turns to port, psi decreases), +1 = the opposite convention" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="-1"/>
    <Float64 name="bow_plane_ratio" valueReference="30" description="Bow plane command as a multiple of the stern plane command (0: bow planes held at zero)" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="delta_s_max" valueReference="31" description="Stern plane command limit" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_b_max" valueReference="32" description="Bow plane command limit" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_r_max" valueReference="33" description="Rudder command limit" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.3490658503988659"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
  </ModelStructure>
</fmiModelDescription>
