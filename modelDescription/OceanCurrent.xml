<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="OceanCurrent" guid="{5fc9286e-7c26-a565-3e4c-4e2bd7024036}" description="Ocean current at the vehicle: depth profile (up to 16 points, linear, held beyond its ends) plus a linear shear, first-order Gauss-Markov drift of speed and direction (seeded, exact discretization), tidal term; outputs in AuvPlant&apos;s convention" generationTool="auv-cosim fmi2 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="OceanCurrent" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="600.0" stepSize="1.0"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" description="Vehicle north position; the field is horizontally uniform, so no output depends on it" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="1" description="Vehicle east position; the field is horizontally uniform, so no output depends on it" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="2" description="Vehicle depth (positive down): where the profile is read" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="current_speed" valueReference="3" description="Horizontal current speed, |s| of s = profile(z) + shear (z - depth[1]) + speed_perturbation + tide" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="current_direction" valueReference="4" description="Direction the current flows towards: profile(z) + direction_perturbation, plus pi where s &lt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="current_w" valueReference="5" description="Vertical current, positive down (vertical_current)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed_perturbation" valueReference="6" description="Gauss-Markov part of the speed, at the last communication point" causality="output" variability="discrete" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="direction_perturbation" valueReference="7" description="Gauss-Markov part of the direction, at the last communication point" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="tide" valueReference="8" description="Tidal part of the speed: tide_amplitude sin(2 pi (t - t0) / tide_period + tide_phase), t0 the first communication point" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="points" valueReference="9" description="Number of profile points used (1 to 16): depth[1..points], speed[1..points], direction[1..points]" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="16" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="depth[1]" valueReference="10" description="Depth of profile point 1 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[2]" valueReference="11" description="Depth of profile point 2 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[3]" valueReference="12" description="Depth of profile point 3 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[4]" valueReference="13" description="Depth of profile point 4 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[5]" valueReference="14" description="Depth of profile point 5 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[6]" valueReference="15" description="Depth of profile point 6 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[7]" valueReference="16" description="Depth of profile point 7 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[8]" valueReference="17" description="Depth of profile point 8 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[9]" valueReference="18" description="Depth of profile point 9 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[10]" valueReference="19" description="Depth of profile point 10 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[11]" valueReference="20" description="Depth of profile point 11 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[12]" valueReference="21" description="Depth of profile point 12 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[13]" valueReference="22" description="Depth of profile point 13 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[14]" valueReference="23" description="Depth of profile point 14 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[15]" valueReference="24" description="Depth of profile point 15 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="depth[16]" valueReference="25" description="Depth of profile point 16 (positive down); the first `points` are sorted, shallowest first" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[1]" valueReference="26" description="Current speed at profile point 1, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[2]" valueReference="27" description="Current speed at profile point 2, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[3]" valueReference="28" description="Current speed at profile point 3, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[4]" valueReference="29" description="Current speed at profile point 4, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[5]" valueReference="30" description="Current speed at profile point 5, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[6]" valueReference="31" description="Current speed at profile point 6, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[7]" valueReference="32" description="Current speed at profile point 7, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[8]" valueReference="33" description="Current speed at profile point 8, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[9]" valueReference="34" description="Current speed at profile point 9, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[10]" valueReference="35" description="Current speed at profile point 10, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[11]" valueReference="36" description="Current speed at profile point 11, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[12]" valueReference="37" description="Current speed at profile point 12, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[13]" valueReference="38" description="Current speed at profile point 13, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[14]" valueReference="39" description="Current speed at profile point 14, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[15]" valueReference="40" description="Current speed at profile point 15, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed[16]" valueReference="41" description="Current speed at profile point 16, along its direction (negative: the opposite way)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[1]" valueReference="42" description="Direction the current flows towards at profile point 1, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[2]" valueReference="43" description="Direction the current flows towards at profile point 2, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[3]" valueReference="44" description="Direction the current flows towards at profile point 3, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[4]" valueReference="45" description="Direction the current flows towards at profile point 4, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[5]" valueReference="46" description="Direction the current flows towards at profile point 5, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[6]" valueReference="47" description="Direction the current flows towards at profile point 6, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[7]" valueReference="48" description="Direction the current flows towards at profile point 7, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[8]" valueReference="49" description="Direction the current flows towards at profile point 8, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[9]" valueReference="50" description="Direction the current flows towards at profile point 9, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[10]" valueReference="51" description="Direction the current flows towards at profile point 10, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[11]" valueReference="52" description="Direction the current flows towards at profile point 11, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[12]" valueReference="53" description="Direction the current flows towards at profile point 12, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[13]" valueReference="54" description="Direction the current flows towards at profile point 13, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[14]" valueReference="55" description="Direction the current flows towards at profile point 14, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[15]" valueReference="56" description="Direction the current flows towards at profile point 15, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction[16]" valueReference="57" description="Direction the current flows towards at profile point 16, NED (0 = north, pi/2 = east); interpolated as written, not wrapped" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="shear" valueReference="58" description="Linear vertical shear added to the profile&apos;s speed: + shear (z - depth[1]); negative slows with depth" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vertical_current" valueReference="59" description="Vertical current, positive down" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_sigma" valueReference="60" description="Stationary standard deviation of the speed perturbation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="speed_time_constant" valueReference="61" description="Correlation time of the speed perturbation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction_sigma" valueReference="62" description="Stationary standard deviation of the direction perturbation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="direction_time_constant" valueReference="63" description="Correlation time of the direction perturbation" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="64" description="Seed of the perturbations&apos; generator (ChaCha20): equal seeds give equal runs" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tide_amplitude" valueReference="65" description="Amplitude of the tidal speed term (0: no tide)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tide_period" valueReference="66" description="Tidal period; default M2, 12.4206 h" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" start="44714.16"/>
    </ScalarVariable>
    <ScalarVariable name="tide_phase" valueReference="67" description="Tidal phase at the first communication point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="3"/>
      <Unknown index="5" dependencies="3"/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
