<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HeadingAutopilot" instantiationToken="{6765f5c4-d3e7-559f-cbf3-7861264950c2}" description="Seed 001 ch. V steering autopilot: sway/yaw model, observer from yaw rate and heading, discrete LQR on the rudder" generationTool="auv-cosim fmi3 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="HeadingAutopilot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" recommendedIntermediateInputSmoothness="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.2"/>
  <ModelVariables>
    <Float64 name="time" valueReference="34" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="yaw_rate_meas" valueReference="0" description="Measured yaw rate" causality="input" variability="continuous" unit="rad/s" start="0.0"/>
    <Float64 name="heading_meas" valueReference="1" description="Measured heading" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="psi_ref" valueReference="2" description="Commanded heading" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="delta_r_cmd" valueReference="3" description="Rudder command sat(-K_1 v_hat - K_2 r_hat - K_3 wrap(psi_hat - psi_ref)); positive turns to port" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="v_hat" valueReference="4" description="Estimated sway velocity" causality="output" variability="discrete" initial="calculated" unit="m/s"/>
    <Float64 name="r_hat" valueReference="5" description="Estimated yaw rate" causality="output" variability="discrete" initial="calculated" unit="rad/s"/>
    <Float64 name="psi_hat" valueReference="6" description="Estimated heading (a one-sample prediction)" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="sample_time" valueReference="7" description="Controller sample time Ts (≥ 1 µs); samples at t0 + k·Ts inside any communication step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" start="0.2"/>
    <Float64 name="delta_max" valueReference="8" description="Rudder saturation" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.4"/>
    <Float64 name="psi_hat_start" valueReference="9" description="Initial heading estimate" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="Ac[1,1]" valueReference="10" description="Sway/yaw model: dv/dt per v (seed 001 eq. 5.10)" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-1.18119"/>
    <Float64 name="Ac[1,2]" valueReference="11" description="dv/dt per r [m/s2 per rad/s]" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0.2750563968"/>
    <Float64 name="Ac[2,1]" valueReference="12" description="dr/dt per v [rad/s2 per m/s] (seed 001 eq. 5.11)" causality="parameter" variability="fixed" initial="exact" start="-0.8082020997375328"/>
    <Float64 name="Ac[2,2]" valueReference="13" description="dr/dt per r" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-1.36119"/>
    <Float64 name="Bc[1]" valueReference="14" description="dv/dt per rudder angle [m/s2 per rad]" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="0.190030608"/>
    <Float64 name="Bc[2]" valueReference="15" description="dr/dt per rudder angle [rad/s2 per rad]" causality="parameter" variability="fixed" initial="exact" start="-0.7709"/>
    <Float64 name="Q_1" valueReference="16" description="LQR weight on v" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0"/>
    <Float64 name="Q_2" valueReference="17" description="LQR weight on r" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1.0"/>
    <Float64 name="Q_3" valueReference="18" description="LQR weight on the heading error" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1.0"/>
    <Float64 name="R" valueReference="19" description="LQR rudder weight" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1.0"/>
    <Float64 name="W_1" valueReference="20" description="Observer process-noise weight on v (steady-state Kalman gain)" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0001"/>
    <Float64 name="W_2" valueReference="21" description="Observer process-noise weight on r" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0001"/>
    <Float64 name="W_3" valueReference="22" description="Observer process-noise weight on psi" causality="parameter" variability="fixed" initial="exact" min="0.0" start="1e-6"/>
    <Float64 name="V_1" valueReference="23" description="Yaw-rate measurement-noise weight" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0001"/>
    <Float64 name="V_2" valueReference="24" description="Heading measurement-noise weight" causality="parameter" variability="fixed" initial="exact" min="0.0" start="0.0001"/>
    <Float64 name="K_1" valueReference="25" description="Feedback gain on v_hat" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K_2" valueReference="26" description="Feedback gain on r_hat" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="K_3" valueReference="27" description="Feedback gain on the heading error" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="L_1" valueReference="28" description="Observer gain, v row, yaw-rate innovation" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="L_2" valueReference="29" description="Observer gain, v row, heading innovation" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="L_3" valueReference="30" description="Observer gain, r row, yaw-rate innovation" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="L_4" valueReference="31" description="Observer gain, r row, heading innovation" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="L_5" valueReference="32" description="Observer gain, psi row, yaw-rate innovation" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="L_6" valueReference="33" description="Observer gain, psi row, heading innovation" causality="calculatedParameter" variability="fixed" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
  </ModelStructure>
</fmiModelDescription>
