<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ZigzagPilot" guid="{99959a9f-96ee-b961-e767-bb83e3b013d8}" description="ITTC zigzag manoeuvre: a deflection of +-deflection from the execute, reversed each time the controlled angle passes +-check_angle from its value at the execute (rudder against heading, or stern plane against pitch)" generationTool="auv-cosim fmi2 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ZigzagPilot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusDiscard" description="Steps the model could not complete (fmi2Discard)"/>
    <Category name="logStatusError" description="Calls that return fmi2Error, including illegal call sequences"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything above"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="angle" valueReference="0" description="The controlled angle: heading psi for a horizontal zigzag, pitch theta for a vertical one" causality="input" variability="continuous">
      <Real unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="command" valueReference="1" description="Deflection command: 0 before the execute, then command_sign * first_direction * (+-deflection); for delta_r_cmd or delta_s_cmd" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="angle_change" valueReference="2" description="The angle read at the last communication point minus its value at the execute, wrapped to (-pi, pi]; 0 before the execute" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="executes" valueReference="3" description="Deflection commands given so far (a count, as a Real): 1 = the execute, 2 = the first reversal, 3 = the second, ..." causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="deflection" valueReference="4" description="Deflection magnitude delta (ITTC zigzag 20/20: 20 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="check_angle" valueReference="5" description="Angle change psi at which the deflection reverses (ITTC zigzag 20/20: 20 deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <ScalarVariable name="execute_time" valueReference="6" description="The execute: the first communication point at or after it gives the first deflection" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="command_sign" valueReference="7" description="Sign of the angle&apos;s response to a positive command: -1 for AuvPlant&apos;s rudder (positive turns to port) and stern plane (positive pitches nose down)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="-1"/>
    </ScalarVariable>
    <ScalarVariable name="first_direction" valueReference="8" description="Way of the first turn: +1 towards increasing angle (to starboard, nose up), -1 the other way" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-1" max="1" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
