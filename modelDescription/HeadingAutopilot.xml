<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HeadingAutopilot" guid="{91422708-9b22-4952-7248-18fececaf863}" description="Seed 001 ch. V steering autopilot: sway/yaw model, observer from yaw rate and heading, discrete LQR on the rudder" generationTool="auv-cosim fmi2 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HeadingAutopilot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Steps the model could not complete (fmi2Discard)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, including illegal call sequences"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.2"/>
  <ModelVariables>
    <ScalarVariable name="yaw_rate_meas" valueReference="0" description="Measured yaw rate" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="heading_meas" valueReference="1" description="Measured heading" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_ref" valueReference="2" description="Commanded heading" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_cmd" valueReference="3" description="Rudder command sat(-K_1 v_hat - K_2 r_hat - K_3 wrap(psi_hat - psi_ref)); positive turns to port" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="v_hat" valueReference="4" description="Estimated sway velocity" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="r_hat" valueReference="5" description="Estimated yaw rate" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="psi_hat" valueReference="6" description="Estimated heading (a one-sample prediction)" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sample_time" valueReference="7" description="Controller sample time Ts (≥ 1 µs); samples at t0 + k·Ts inside any communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="delta_max" valueReference="8" description="Rudder saturation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="psi_hat_start" valueReference="9" description="Initial heading estimate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,1]" valueReference="10" description="Sway/yaw model: dv/dt per v (seed 001 eq. 5.10)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-1.18119"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,2]" valueReference="11" description="dv/dt per r [m/s2 per rad/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.2750563968"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,1]" valueReference="12" description="dr/dt per v [rad/s2 per m/s] (seed 001 eq. 5.11)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.8082020997375328"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,2]" valueReference="13" description="dr/dt per r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-1.36119"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[1]" valueReference="14" description="dv/dt per rudder angle [m/s2 per rad]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="0.190030608"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[2]" valueReference="15" description="dr/dt per rudder angle [rad/s2 per rad]" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.7709"/>
    </ScalarVariable>
    <ScalarVariable name="Q_1" valueReference="16" description="LQR weight on v" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q_2" valueReference="17" description="LQR weight on r" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q_3" valueReference="18" description="LQR weight on the heading error" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R" valueReference="19" description="LQR rudder weight" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="W_1" valueReference="20" description="Observer process-noise weight on v (steady-state Kalman gain)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="W_2" valueReference="21" description="Observer process-noise weight on r" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="W_3" valueReference="22" description="Observer process-noise weight on psi" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="V_1" valueReference="23" description="Yaw-rate measurement-noise weight" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="V_2" valueReference="24" description="Heading measurement-noise weight" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="K_1" valueReference="25" description="Feedback gain on v_hat" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_2" valueReference="26" description="Feedback gain on r_hat" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_3" valueReference="27" description="Feedback gain on the heading error" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_1" valueReference="28" description="Observer gain, v row, yaw-rate innovation" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_2" valueReference="29" description="Observer gain, v row, heading innovation" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_3" valueReference="30" description="Observer gain, r row, yaw-rate innovation" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_4" valueReference="31" description="Observer gain, r row, heading innovation" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_5" valueReference="32" description="Observer gain, psi row, yaw-rate innovation" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_6" valueReference="33" description="Observer gain, psi row, heading innovation" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
