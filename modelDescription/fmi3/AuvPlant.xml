<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="AuvPlant" instantiationToken="{f4edf36d-8031-a62b-1e5a-2e026caff7fe}" description="NPS AUV II nonlinear 6-DOF plant (Healey &amp; Lienard 1993; MSS npsauv.m) with actuators, current, buoyancy change and sensors; SI units" generationTool="auv-cosim fmi3 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="AuvPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="AuvPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" recommendedIntermediateInputSmoothness="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="rpm">
      <BaseUnit s="-1" rad="1" factor="0.10471975511965977"/>
    </Unit>
    <Unit name="rpm/s">
      <BaseUnit s="-2" rad="1" factor="0.10471975511965977"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Crossflow">
      <Item name="mss" value="1" description="MSS rectangle rule, 11 strips, (w + x q) in the pitch term"/>
      <Item name="gauss" value="2" description="Boncal 4-point Gauss quadrature, (w - x q)"/>
    </EnumerationType>
    <EnumerationType name="RigidBodySigns">
      <Item name="mss" value="1" description="As MSS npsauv.m (2024)"/>
      <Item name="dtnsrdc" value="2" description="DTNSRDC / seed 000 signs of the heave Coriolis and (Iz-Ix)pr terms"/>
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
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="77" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="delta_r_cmd" valueReference="0" description="Rudder command; positive turns to port (r &lt; 0)" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="delta_s_cmd" valueReference="1" description="Stern plane command; positive pitches nose down and dives" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="delta_bp_cmd" valueReference="2" description="Port bow plane command" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="delta_bs_cmd" valueReference="3" description="Starboard bow plane command" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="n_cmd" valueReference="4" description="Propeller speed command" causality="input" variability="continuous" unit="rpm" start="1500.0"/>
    <Float64 name="buoyancy_change" valueReference="5" description="Added buoyancy dB (seed 000&apos;s sixth control); positive = lighter" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="current_speed" valueReference="6" description="Horizontal ocean current speed" causality="input" variability="continuous" unit="m/s" min="0.0" start="0.0"/>
    <Float64 name="current_direction" valueReference="7" description="Direction the current flows towards, NED (0 = north)" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="current_w" valueReference="8" description="Vertical current, positive down" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="u" valueReference="9" description="Surge velocity (BODY)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="v" valueReference="10" description="Sway velocity (BODY)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="w" valueReference="11" description="Heave velocity (BODY)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="p" valueReference="12" description="Roll rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="q" valueReference="13" description="Pitch rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="r" valueReference="14" description="Yaw rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="x" valueReference="15" description="North position (NED)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="y" valueReference="16" description="East position (NED)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z" valueReference="17" description="Down position (NED): depth" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="phi" valueReference="18" description="Roll angle" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="theta" valueReference="19" description="Pitch angle, positive nose up" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="psi" valueReference="20" description="Heading (yaw angle)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="delta_r" valueReference="21" description="Rudder position" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="delta_s" valueReference="22" description="Stern plane position" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="delta_bp" valueReference="23" description="Port bow plane position" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="delta_bs" valueReference="24" description="Starboard bow plane position" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="n" valueReference="25" description="Propeller speed" causality="output" variability="continuous" initial="calculated" unit="rpm"/>
    <Float64 name="U" valueReference="26" description="Speed through the ground, sqrt(u^2 + v^2 + w^2)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="depth_meas" valueReference="27" description="Depth cell: z + bias + noise" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pitch_meas" valueReference="28" description="Pitch sensor: theta + bias + noise" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="pitch_rate_meas" valueReference="29" description="Pitch-rate gyro: q + bias + noise" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="heading_meas" valueReference="30" description="Compass: psi + bias + noise" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="yaw_rate_meas" valueReference="31" description="Yaw-rate gyro: r + bias + noise" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="der(u)" valueReference="32" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="9"/>
    <Float64 name="der(v)" valueReference="33" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="10"/>
    <Float64 name="der(w)" valueReference="34" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="11"/>
    <Float64 name="der(p)" valueReference="35" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="12"/>
    <Float64 name="der(q)" valueReference="36" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="13"/>
    <Float64 name="der(r)" valueReference="37" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="14"/>
    <Float64 name="der(x)" valueReference="38" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="15"/>
    <Float64 name="der(y)" valueReference="39" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="16"/>
    <Float64 name="der(z)" valueReference="40" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="17"/>
    <Float64 name="der(phi)" valueReference="41" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="18"/>
    <Float64 name="der(theta)" valueReference="42" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="19"/>
    <Float64 name="der(psi)" valueReference="43" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="20"/>
    <Float64 name="der(delta_r)" valueReference="44" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="21"/>
    <Float64 name="der(delta_s)" valueReference="45" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="22"/>
    <Float64 name="der(delta_bp)" valueReference="46" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="23"/>
    <Float64 name="der(delta_bs)" valueReference="47" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="24"/>
    <Float64 name="der(n)" valueReference="48" causality="local" variability="continuous" initial="calculated" unit="rpm/s" derivative="25"/>
    <Float64 name="u_start" valueReference="49" description="Initial surge; 1.885 m/s is steady flight at 1500 rpm" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="1.885"/>
    <Float64 name="x_start" valueReference="50" description="Initial north position" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="y_start" valueReference="51" description="Initial east position" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="z_start" valueReference="52" description="Initial depth" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="phi_start" valueReference="53" description="Initial roll" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="theta_start" valueReference="54" description="Initial pitch" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1.4835298641951802" max="1.4835298641951802" start="0.0"/>
    <Float64 name="psi_start" valueReference="55" description="Initial heading" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="rho" valueReference="56" description="Water density (MSS 1025; seed 002 uses 1000)" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="0.0" start="1025.0"/>
    <Float64 name="delta_r_max" valueReference="57" description="Rudder stop (MSS 20 deg; Boncal 0.6 rad)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_s_max" valueReference="58" description="Stern plane stop" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.3490658503988659"/>
    <Float64 name="delta_b_max" valueReference="59" description="Bow plane stop (port and starboard)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.3490658503988659"/>
    <Float64 name="n_max" valueReference="60" description="Propeller speed limit" causality="parameter" variability="fixed" initial="exact" unit="rpm" min="0.0" start="1500.0"/>
    <Float64 name="actuator_time_constant" valueReference="61" description="First-order lag of every actuator" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.1"/>
    <Float64 name="internal_step" valueReference="62" description="Largest RK4 step inside a communication step; ≥ 1e-6 s; at most 100000 sub-steps per step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-6" start="0.01"/>
    <Enumeration name="crossflow" valueReference="63" description="Crossflow integral: 1 = MSS rectangle rule (w + xq), 2 = Boncal 4-point Gauss (w - xq)" causality="parameter" variability="fixed" declaredType="Crossflow" initial="exact" start="1"/>
    <Enumeration name="rigid_body_signs" valueReference="64" description="1 = as MSS npsauv.m (2024); 2 = DTNSRDC/seed 000 signs of the heave Coriolis and (Iz-Ix)pr terms" causality="parameter" variability="fixed" declaredType="RigidBodySigns" initial="exact" start="1"/>
    <Float64 name="depth_bias" valueReference="65" description="Depth cell bias" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="depth_noise" valueReference="66" description="Depth cell white-noise standard deviation" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" start="0.0"/>
    <Float64 name="pitch_bias" valueReference="67" description="Pitch sensor bias" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="pitch_noise" valueReference="68" description="Pitch sensor noise standard deviation" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="pitch_rate_bias" valueReference="69" description="Pitch-rate gyro bias" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="pitch_rate_noise" valueReference="70" description="Pitch-rate gyro noise standard deviation" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" start="0.0"/>
    <Float64 name="heading_bias" valueReference="71" description="Compass bias" causality="parameter" variability="fixed" initial="exact" unit="rad" start="0.0"/>
    <Float64 name="heading_noise" valueReference="72" description="Compass noise standard deviation" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.0"/>
    <Float64 name="yaw_rate_bias" valueReference="73" description="Yaw-rate gyro bias" causality="parameter" variability="fixed" initial="exact" unit="rad/s" start="0.0"/>
    <Float64 name="yaw_rate_noise" valueReference="74" description="Yaw-rate gyro noise standard deviation" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="0.0" start="0.0"/>
    <Int32 name="noise_seed" valueReference="75" description="Seed of the sensor noise generator: equal seeds give equal runs" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="sensor_period" valueReference="76" description="Sensor noise is drawn anew every sensor_period from the start time and held in between (time events in Model Exchange); 0: at every communication point (Model Exchange: drawn once, at initialization)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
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
    <Output valueReference="26" dependencies="9 10 11"/>
    <Output valueReference="27" dependencies="17"/>
    <Output valueReference="28" dependencies="19"/>
    <Output valueReference="29" dependencies="13"/>
    <Output valueReference="30" dependencies="20"/>
    <Output valueReference="31" dependencies="14"/>
    <ContinuousStateDerivative valueReference="32"/>
    <ContinuousStateDerivative valueReference="33"/>
    <ContinuousStateDerivative valueReference="34"/>
    <ContinuousStateDerivative valueReference="35"/>
    <ContinuousStateDerivative valueReference="36"/>
    <ContinuousStateDerivative valueReference="37"/>
    <ContinuousStateDerivative valueReference="38"/>
    <ContinuousStateDerivative valueReference="39"/>
    <ContinuousStateDerivative valueReference="40"/>
    <ContinuousStateDerivative valueReference="41"/>
    <ContinuousStateDerivative valueReference="42"/>
    <ContinuousStateDerivative valueReference="43"/>
    <ContinuousStateDerivative valueReference="44"/>
    <ContinuousStateDerivative valueReference="45"/>
    <ContinuousStateDerivative valueReference="46"/>
    <ContinuousStateDerivative valueReference="47"/>
    <ContinuousStateDerivative valueReference="48"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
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
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
  </ModelStructure>
</fmiModelDescription>
