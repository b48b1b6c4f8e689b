<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="AuvPlant" guid="{929eda6b-1a72-2140-b52e-65886acf778f}" description="NPS AUV II nonlinear 6-DOF plant (Healey &amp; Lienard 1993; MSS npsauv.m) with actuators, current, buoyancy change and sensors; SI units" generationTool="auv-cosim fmi2 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="AuvPlant" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="AuvPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <LogCategories>
    <Category name="logEvents" description="Initialization, parameter checks, maneuver and mode changes"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Steps the model could not complete (fmi2Discard)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, including illegal call sequences"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="delta_r_cmd" valueReference="0" description="Rudder command; positive turns to port (r &lt; 0)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_cmd" valueReference="1" description="Stern plane command; positive pitches nose down and dives" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_cmd" valueReference="2" description="Port bow plane command" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_cmd" valueReference="3" description="Starboard bow plane command" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_cmd" valueReference="4" description="Propeller speed command" causality="input" variability="continuous">
      <Real unit="rpm" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="buoyancy_change" valueReference="5" description="Added buoyancy dB (seed 000&apos;s sixth control); positive = lighter" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_speed" valueReference="6" description="Horizontal ocean current speed" causality="input" variability="continuous">
      <Real unit="m/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_direction" valueReference="7" description="Direction the current flows towards, NED (0 = north)" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_w" valueReference="8" description="Vertical current, positive down" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="9" description="Surge velocity (BODY)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="10" description="Sway velocity (BODY)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="w" valueReference="11" description="Heave velocity (BODY)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="p" valueReference="12" description="Roll rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="q" valueReference="13" description="Pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="14" description="Yaw rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="15" description="North position (NED)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="16" description="East position (NED)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="17" description="Down position (NED): depth" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="18" description="Roll angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="19" description="Pitch angle, positive nose up" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="20" description="Heading (yaw angle)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r" valueReference="21" description="Rudder position" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s" valueReference="22" description="Stern plane position" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp" valueReference="23" description="Port bow plane position" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs" valueReference="24" description="Starboard bow plane position" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="n" valueReference="25" description="Propeller speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="U" valueReference="26" description="Speed through the ground, sqrt(u^2 + v^2 + w^2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="depth_meas" valueReference="27" description="Depth cell: z + bias + noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_meas" valueReference="28" description="Pitch sensor: theta + bias + noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate_meas" valueReference="29" description="Pitch-rate gyro: q + bias + noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="heading_meas" valueReference="30" description="Compass: psi + bias + noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_meas" valueReference="31" description="Yaw-rate gyro: r + bias + noise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(u)" valueReference="32" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(v)" valueReference="33" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(w)" valueReference="34" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="12"/>
    </ScalarVariable>
    <ScalarVariable name="der(p)" valueReference="35" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="13"/>
    </ScalarVariable>
    <ScalarVariable name="der(q)" valueReference="36" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="14"/>
    </ScalarVariable>
    <ScalarVariable name="der(r)" valueReference="37" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="15"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="38" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="16"/>
    </ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="39" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(z)" valueReference="40" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="18"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi)" valueReference="41" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(theta)" valueReference="42" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="20"/>
    </ScalarVariable>
    <ScalarVariable name="der(psi)" valueReference="43" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="21"/>
    </ScalarVariable>
    <ScalarVariable name="der(delta_r)" valueReference="44" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="22"/>
    </ScalarVariable>
    <ScalarVariable name="der(delta_s)" valueReference="45" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="23"/>
    </ScalarVariable>
    <ScalarVariable name="der(delta_bp)" valueReference="46" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="24"/>
    </ScalarVariable>
    <ScalarVariable name="der(delta_bs)" valueReference="47" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="25"/>
    </ScalarVariable>
    <ScalarVariable name="der(n)" valueReference="48" description="" causality="local" variability="continuous" initial="calculated">
      <Real unit="rpm/s" derivative="26"/>
    </ScalarVariable>
    <ScalarVariable name="u_start" valueReference="49" description="Initial surge; 1.885 m/s is steady flight at 1500 rpm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="1.885"/>
    </ScalarVariable>
    <ScalarVariable name="x_start" valueReference="50" description="Initial north position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_start" valueReference="51" description="Initial east position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_start" valueReference="52" description="Initial depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_start" valueReference="53" description="Initial roll" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_start" valueReference="54" description="Initial pitch" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1.4835298641951802" max="1.4835298641951802" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi_start" valueReference="55" description="Initial heading" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="56" description="Water density (MSS 1025; seed 002 uses 1000)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.0" start="1025.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_r_max" valueReference="57" description="Rudder stop (MSS 20 deg; Boncal 0.6 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_max" valueReference="58" description="Stern plane stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="delta_b_max" valueReference="59" description="Bow plane stop (port and starboard)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="n_max" valueReference="60" description="Propeller speed limit" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rpm" min="0.0" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="actuator_time_constant" valueReference="61" description="First-order lag of every actuator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="internal_step" valueReference="62" description="Largest RK4 step inside a communication step; ≥ 1e-6 s; at most 100000 sub-steps per step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="crossflow" valueReference="63" description="Crossflow integral: 1 = MSS rectangle rule (w + xq), 2 = Boncal 4-point Gauss (w - xq)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rigid_body_signs" valueReference="64" description="1 = as MSS npsauv.m (2024); 2 = DTNSRDC/seed 000 signs of the heave Coriolis and (Iz-Ix)pr terms" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="depth_bias" valueReference="65" description="Depth cell bias" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth_noise" valueReference="66" description="Depth cell white-noise standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_bias" valueReference="67" description="Pitch sensor bias" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_noise" valueReference="68" description="Pitch sensor noise standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate_bias" valueReference="69" description="Pitch-rate gyro bias" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate_noise" valueReference="70" description="Pitch-rate gyro noise standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="heading_bias" valueReference="71" description="Compass bias" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="heading_noise" valueReference="72" description="Compass noise standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_bias" valueReference="73" description="Yaw-rate gyro bias" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate_noise" valueReference="74" description="Yaw-rate gyro noise standard deviation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="75" description="Seed of the sensor noise generator: equal seeds give equal runs" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_period" valueReference="76" description="Sensor noise is drawn anew every sensor_period from the start time and held in between (time events in Model Exchange); 0: at every communication point (Model Exchange: drawn once, at initialization)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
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
      <Unknown index="27" dependencies="10 11 12"/>
      <Unknown index="28" dependencies="18"/>
      <Unknown index="29" dependencies="20"/>
      <Unknown index="30" dependencies="14"/>
      <Unknown index="31" dependencies="21"/>
      <Unknown index="32" dependencies="15"/>
    </Outputs>
    <Derivatives>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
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
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
