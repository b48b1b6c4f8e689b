<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ZigzagPilot" instantiationToken="{41d9e5d2-134c-03d4-131b-1e838a3fcc17}" description="ITTC zigzag manoeuvre: a deflection of +-deflection from the execute, reversed each time the controlled angle passes +-check_angle from its value at the execute (rudder against heading, or stern plane against pitch)" generationTool="auv-cosim fmi3 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="ZigzagPilot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" recommendedIntermediateInputSmoothness="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="9" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="angle" valueReference="0" description="The controlled angle: heading psi for a horizontal zigzag, pitch theta for a vertical one" causality="input" variability="continuous" unit="rad" start="0.0"/>
    <Float64 name="command" valueReference="1" description="Deflection command: 0 before the execute, then command_sign * first_direction * (+-deflection); for delta_r_cmd or delta_s_cmd" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="angle_change" valueReference="2" description="The angle read at the last communication point minus its value at the execute, wrapped to (-pi, pi]; 0 before the execute" causality="output" variability="discrete" initial="calculated" unit="rad"/>
    <Float64 name="executes" valueReference="3" description="Deflection commands given so far (a count, as a Real): 1 = the execute, 2 = the first reversal, 3 = the second, ..." causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="deflection" valueReference="4" description="Deflection magnitude delta (ITTC zigzag 20/20: 20 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.3490658503988659"/>
    <Float64 name="check_angle" valueReference="5" description="Angle change psi at which the deflection reverses (ITTC zigzag 20/20: 20 deg)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="0.0" start="0.3490658503988659"/>
    <Float64 name="execute_time" valueReference="6" description="The execute: the first communication point at or after it gives the first deflection" causality="parameter" variability="fixed" initial="exact" unit="s" start="10.0"/>
    <Int32 name="command_sign" valueReference="7" description="Sign of the angle&apos;s response to a positive command: -1 for AuvPlant&apos;s rudder (positive turns to port) and stern plane (positive pitches nose down)" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="-1"/>
    <Int32 name="first_direction" valueReference="8" description="Way of the first turn: +1 towards increasing angle (to starboard, nose up), -1 the other way" causality="parameter" variability="fixed" initial="exact" min="-1" max="1" start="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
  </ModelStructure>
</fmiModelDescription>
