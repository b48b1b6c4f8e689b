<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="StateSpace" instantiationToken="{568a24a5-47d3-cebe-7928-c92d9668456d}" description="Linear state space x&apos; = Ax + Bu, y = Cx + Du (continuous with exact ZOH per step, or discrete x[k+1] = Ax[k] + Bu[k]); up to 12 states, 6 inputs, 12 outputs" generationTool="auv-cosim fmi3 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="StateSpace" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" recommendedIntermediateInputSmoothness="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.1"/>
  <ModelVariables>
    <Float64 name="time" valueReference="479" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="u[1]" valueReference="0" description="Input 1" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[2]" valueReference="1" description="Input 2" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[3]" valueReference="2" description="Input 3" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[4]" valueReference="3" description="Input 4" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[5]" valueReference="4" description="Input 5" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="u[6]" valueReference="5" description="Input 6" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="y[1]" valueReference="6" description="Output 1: row 1 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[2]" valueReference="7" description="Output 2: row 2 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[3]" valueReference="8" description="Output 3: row 3 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[4]" valueReference="9" description="Output 4: row 4 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[5]" valueReference="10" description="Output 5: row 5 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[6]" valueReference="11" description="Output 6: row 6 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[7]" valueReference="12" description="Output 7: row 7 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[8]" valueReference="13" description="Output 8: row 8 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[9]" valueReference="14" description="Output 9: row 9 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[10]" valueReference="15" description="Output 10: row 10 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[11]" valueReference="16" description="Output 11: row 11 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="y[12]" valueReference="17" description="Output 12: row 12 of C x + D u (0 beyond ny)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[1]" valueReference="18" description="State 1 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[2]" valueReference="19" description="State 2 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[3]" valueReference="20" description="State 3 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[4]" valueReference="21" description="State 4 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[5]" valueReference="22" description="State 5 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[6]" valueReference="23" description="State 6 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[7]" valueReference="24" description="State 7 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[8]" valueReference="25" description="State 8 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[9]" valueReference="26" description="State 9 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[10]" valueReference="27" description="State 10 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[11]" valueReference="28" description="State 11 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="x[12]" valueReference="29" description="State 12 (0 beyond nx)" causality="output" variability="continuous" initial="calculated"/>
    <Int32 name="nx" valueReference="30" description="Number of states, 0..12" causality="parameter" variability="fixed" initial="exact" min="0" max="12" start="1"/>
    <Int32 name="nu" valueReference="31" description="Number of inputs, 0..6" causality="parameter" variability="fixed" initial="exact" min="0" max="6" start="1"/>
    <Int32 name="ny" valueReference="32" description="Number of outputs, 0..12" causality="parameter" variability="fixed" initial="exact" min="0" max="12" start="1"/>
    <Int32 name="mode" valueReference="33" description="1 = continuous x&apos; = Ax + Bu (exact ZOH over each communication step), 2 = discrete x[k+1] = A x[k] + B u[k] at t = k Ts" causality="parameter" variability="fixed" initial="exact" min="1" max="2" start="1"/>
    <Float64 name="Ts" valueReference="34" description="Sample time of the discrete mode; samples at the multiples of Ts" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" start="0.1"/>
    <Float64 name="x0[1]" valueReference="35" description="Initial state 1" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[2]" valueReference="36" description="Initial state 2" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[3]" valueReference="37" description="Initial state 3" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[4]" valueReference="38" description="Initial state 4" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[5]" valueReference="39" description="Initial state 5" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[6]" valueReference="40" description="Initial state 6" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[7]" valueReference="41" description="Initial state 7" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[8]" valueReference="42" description="Initial state 8" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[9]" valueReference="43" description="Initial state 9" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[10]" valueReference="44" description="Initial state 10" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[11]" valueReference="45" description="Initial state 11" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="x0[12]" valueReference="46" description="Initial state 12" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,1]" valueReference="47" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,2]" valueReference="48" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,3]" valueReference="49" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,4]" valueReference="50" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,5]" valueReference="51" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,6]" valueReference="52" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,7]" valueReference="53" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,8]" valueReference="54" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,9]" valueReference="55" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,10]" valueReference="56" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,11]" valueReference="57" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[1,12]" valueReference="58" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,1]" valueReference="59" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,2]" valueReference="60" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,3]" valueReference="61" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,4]" valueReference="62" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,5]" valueReference="63" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,6]" valueReference="64" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,7]" valueReference="65" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,8]" valueReference="66" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,9]" valueReference="67" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,10]" valueReference="68" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,11]" valueReference="69" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[2,12]" valueReference="70" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,1]" valueReference="71" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,2]" valueReference="72" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,3]" valueReference="73" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,4]" valueReference="74" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,5]" valueReference="75" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,6]" valueReference="76" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,7]" valueReference="77" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,8]" valueReference="78" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,9]" valueReference="79" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,10]" valueReference="80" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,11]" valueReference="81" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[3,12]" valueReference="82" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,1]" valueReference="83" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,2]" valueReference="84" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,3]" valueReference="85" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,4]" valueReference="86" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,5]" valueReference="87" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,6]" valueReference="88" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,7]" valueReference="89" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,8]" valueReference="90" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,9]" valueReference="91" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,10]" valueReference="92" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,11]" valueReference="93" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[4,12]" valueReference="94" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,1]" valueReference="95" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,2]" valueReference="96" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,3]" valueReference="97" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,4]" valueReference="98" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,5]" valueReference="99" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,6]" valueReference="100" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,7]" valueReference="101" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,8]" valueReference="102" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,9]" valueReference="103" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,10]" valueReference="104" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,11]" valueReference="105" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[5,12]" valueReference="106" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,1]" valueReference="107" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,2]" valueReference="108" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,3]" valueReference="109" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,4]" valueReference="110" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,5]" valueReference="111" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,6]" valueReference="112" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,7]" valueReference="113" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,8]" valueReference="114" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,9]" valueReference="115" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,10]" valueReference="116" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,11]" valueReference="117" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[6,12]" valueReference="118" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,1]" valueReference="119" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,2]" valueReference="120" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,3]" valueReference="121" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,4]" valueReference="122" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,5]" valueReference="123" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,6]" valueReference="124" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,7]" valueReference="125" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,8]" valueReference="126" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,9]" valueReference="127" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,10]" valueReference="128" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,11]" valueReference="129" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[7,12]" valueReference="130" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,1]" valueReference="131" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,2]" valueReference="132" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,3]" valueReference="133" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,4]" valueReference="134" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,5]" valueReference="135" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,6]" valueReference="136" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,7]" valueReference="137" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,8]" valueReference="138" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,9]" valueReference="139" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,10]" valueReference="140" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,11]" valueReference="141" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[8,12]" valueReference="142" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,1]" valueReference="143" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,2]" valueReference="144" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,3]" valueReference="145" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,4]" valueReference="146" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,5]" valueReference="147" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,6]" valueReference="148" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,7]" valueReference="149" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,8]" valueReference="150" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,9]" valueReference="151" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,10]" valueReference="152" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,11]" valueReference="153" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[9,12]" valueReference="154" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,1]" valueReference="155" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,2]" valueReference="156" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,3]" valueReference="157" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,4]" valueReference="158" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,5]" valueReference="159" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,6]" valueReference="160" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,7]" valueReference="161" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,8]" valueReference="162" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,9]" valueReference="163" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,10]" valueReference="164" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,11]" valueReference="165" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[10,12]" valueReference="166" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,1]" valueReference="167" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,2]" valueReference="168" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,3]" valueReference="169" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,4]" valueReference="170" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,5]" valueReference="171" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,6]" valueReference="172" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,7]" valueReference="173" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,8]" valueReference="174" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,9]" valueReference="175" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,10]" valueReference="176" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,11]" valueReference="177" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[11,12]" valueReference="178" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,1]" valueReference="179" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,2]" valueReference="180" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,3]" valueReference="181" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,4]" valueReference="182" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,5]" valueReference="183" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,6]" valueReference="184" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,7]" valueReference="185" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,8]" valueReference="186" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,9]" valueReference="187" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,10]" valueReference="188" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,11]" valueReference="189" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="A[12,12]" valueReference="190" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[1,1]" valueReference="191" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[1,2]" valueReference="192" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[1,3]" valueReference="193" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[1,4]" valueReference="194" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[1,5]" valueReference="195" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[1,6]" valueReference="196" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[2,1]" valueReference="197" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[2,2]" valueReference="198" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[2,3]" valueReference="199" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[2,4]" valueReference="200" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[2,5]" valueReference="201" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[2,6]" valueReference="202" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[3,1]" valueReference="203" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[3,2]" valueReference="204" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[3,3]" valueReference="205" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[3,4]" valueReference="206" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[3,5]" valueReference="207" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[3,6]" valueReference="208" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[4,1]" valueReference="209" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[4,2]" valueReference="210" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[4,3]" valueReference="211" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[4,4]" valueReference="212" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[4,5]" valueReference="213" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[4,6]" valueReference="214" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[5,1]" valueReference="215" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[5,2]" valueReference="216" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[5,3]" valueReference="217" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[5,4]" valueReference="218" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[5,5]" valueReference="219" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[5,6]" valueReference="220" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[6,1]" valueReference="221" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[6,2]" valueReference="222" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[6,3]" valueReference="223" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[6,4]" valueReference="224" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[6,5]" valueReference="225" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[6,6]" valueReference="226" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[7,1]" valueReference="227" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[7,2]" valueReference="228" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[7,3]" valueReference="229" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[7,4]" valueReference="230" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[7,5]" valueReference="231" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[7,6]" valueReference="232" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[8,1]" valueReference="233" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[8,2]" valueReference="234" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[8,3]" valueReference="235" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[8,4]" valueReference="236" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[8,5]" valueReference="237" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[8,6]" valueReference="238" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[9,1]" valueReference="239" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[9,2]" valueReference="240" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[9,3]" valueReference="241" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[9,4]" valueReference="242" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[9,5]" valueReference="243" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[9,6]" valueReference="244" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[10,1]" valueReference="245" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[10,2]" valueReference="246" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[10,3]" valueReference="247" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[10,4]" valueReference="248" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[10,5]" valueReference="249" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[10,6]" valueReference="250" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[11,1]" valueReference="251" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[11,2]" valueReference="252" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[11,3]" valueReference="253" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[11,4]" valueReference="254" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[11,5]" valueReference="255" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[11,6]" valueReference="256" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[12,1]" valueReference="257" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[12,2]" valueReference="258" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[12,3]" valueReference="259" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[12,4]" valueReference="260" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[12,5]" valueReference="261" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="B[12,6]" valueReference="262" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,1]" valueReference="263" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,2]" valueReference="264" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,3]" valueReference="265" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,4]" valueReference="266" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,5]" valueReference="267" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,6]" valueReference="268" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,7]" valueReference="269" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,8]" valueReference="270" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,9]" valueReference="271" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,10]" valueReference="272" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,11]" valueReference="273" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[1,12]" valueReference="274" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,1]" valueReference="275" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,2]" valueReference="276" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,3]" valueReference="277" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,4]" valueReference="278" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,5]" valueReference="279" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,6]" valueReference="280" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,7]" valueReference="281" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,8]" valueReference="282" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,9]" valueReference="283" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,10]" valueReference="284" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,11]" valueReference="285" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[2,12]" valueReference="286" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,1]" valueReference="287" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,2]" valueReference="288" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,3]" valueReference="289" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,4]" valueReference="290" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,5]" valueReference="291" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,6]" valueReference="292" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,7]" valueReference="293" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,8]" valueReference="294" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,9]" valueReference="295" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,10]" valueReference="296" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,11]" valueReference="297" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[3,12]" valueReference="298" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,1]" valueReference="299" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,2]" valueReference="300" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,3]" valueReference="301" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,4]" valueReference="302" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,5]" valueReference="303" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,6]" valueReference="304" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,7]" valueReference="305" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,8]" valueReference="306" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,9]" valueReference="307" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,10]" valueReference="308" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,11]" valueReference="309" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[4,12]" valueReference="310" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,1]" valueReference="311" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,2]" valueReference="312" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,3]" valueReference="313" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,4]" valueReference="314" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,5]" valueReference="315" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,6]" valueReference="316" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,7]" valueReference="317" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,8]" valueReference="318" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,9]" valueReference="319" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,10]" valueReference="320" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,11]" valueReference="321" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[5,12]" valueReference="322" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,1]" valueReference="323" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,2]" valueReference="324" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,3]" valueReference="325" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,4]" valueReference="326" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,5]" valueReference="327" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,6]" valueReference="328" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,7]" valueReference="329" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,8]" valueReference="330" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,9]" valueReference="331" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,10]" valueReference="332" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,11]" valueReference="333" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[6,12]" valueReference="334" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,1]" valueReference="335" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,2]" valueReference="336" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,3]" valueReference="337" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,4]" valueReference="338" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,5]" valueReference="339" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,6]" valueReference="340" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,7]" valueReference="341" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,8]" valueReference="342" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,9]" valueReference="343" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,10]" valueReference="344" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,11]" valueReference="345" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[7,12]" valueReference="346" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,1]" valueReference="347" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,2]" valueReference="348" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,3]" valueReference="349" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,4]" valueReference="350" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,5]" valueReference="351" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,6]" valueReference="352" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,7]" valueReference="353" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,8]" valueReference="354" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,9]" valueReference="355" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,10]" valueReference="356" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,11]" valueReference="357" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[8,12]" valueReference="358" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,1]" valueReference="359" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,2]" valueReference="360" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,3]" valueReference="361" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,4]" valueReference="362" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,5]" valueReference="363" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,6]" valueReference="364" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,7]" valueReference="365" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,8]" valueReference="366" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,9]" valueReference="367" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,10]" valueReference="368" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,11]" valueReference="369" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[9,12]" valueReference="370" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,1]" valueReference="371" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,2]" valueReference="372" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,3]" valueReference="373" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,4]" valueReference="374" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,5]" valueReference="375" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,6]" valueReference="376" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,7]" valueReference="377" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,8]" valueReference="378" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,9]" valueReference="379" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,10]" valueReference="380" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,11]" valueReference="381" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[10,12]" valueReference="382" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,1]" valueReference="383" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,2]" valueReference="384" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,3]" valueReference="385" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,4]" valueReference="386" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,5]" valueReference="387" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,6]" valueReference="388" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,7]" valueReference="389" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,8]" valueReference="390" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,9]" valueReference="391" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,10]" valueReference="392" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,11]" valueReference="393" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[11,12]" valueReference="394" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,1]" valueReference="395" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,2]" valueReference="396" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,3]" valueReference="397" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,4]" valueReference="398" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,5]" valueReference="399" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,6]" valueReference="400" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,7]" valueReference="401" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,8]" valueReference="402" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,9]" valueReference="403" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,10]" valueReference="404" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,11]" valueReference="405" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="C[12,12]" valueReference="406" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[1,1]" valueReference="407" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[1,2]" valueReference="408" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[1,3]" valueReference="409" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[1,4]" valueReference="410" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[1,5]" valueReference="411" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[1,6]" valueReference="412" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[2,1]" valueReference="413" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[2,2]" valueReference="414" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[2,3]" valueReference="415" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[2,4]" valueReference="416" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[2,5]" valueReference="417" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[2,6]" valueReference="418" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[3,1]" valueReference="419" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[3,2]" valueReference="420" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[3,3]" valueReference="421" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[3,4]" valueReference="422" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[3,5]" valueReference="423" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[3,6]" valueReference="424" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[4,1]" valueReference="425" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[4,2]" valueReference="426" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[4,3]" valueReference="427" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[4,4]" valueReference="428" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[4,5]" valueReference="429" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[4,6]" valueReference="430" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[5,1]" valueReference="431" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[5,2]" valueReference="432" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[5,3]" valueReference="433" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[5,4]" valueReference="434" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[5,5]" valueReference="435" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[5,6]" valueReference="436" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[6,1]" valueReference="437" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[6,2]" valueReference="438" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[6,3]" valueReference="439" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[6,4]" valueReference="440" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[6,5]" valueReference="441" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[6,6]" valueReference="442" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[7,1]" valueReference="443" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[7,2]" valueReference="444" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[7,3]" valueReference="445" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[7,4]" valueReference="446" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[7,5]" valueReference="447" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[7,6]" valueReference="448" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[8,1]" valueReference="449" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[8,2]" valueReference="450" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[8,3]" valueReference="451" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[8,4]" valueReference="452" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[8,5]" valueReference="453" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[8,6]" valueReference="454" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[9,1]" valueReference="455" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[9,2]" valueReference="456" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[9,3]" valueReference="457" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[9,4]" valueReference="458" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[9,5]" valueReference="459" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[9,6]" valueReference="460" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[10,1]" valueReference="461" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[10,2]" valueReference="462" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[10,3]" valueReference="463" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[10,4]" valueReference="464" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[10,5]" valueReference="465" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[10,6]" valueReference="466" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[11,1]" valueReference="467" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[11,2]" valueReference="468" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[11,3]" valueReference="469" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[11,4]" valueReference="470" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[11,5]" valueReference="471" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[11,6]" valueReference="472" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[12,1]" valueReference="473" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[12,2]" valueReference="474" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[12,3]" valueReference="475" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[12,4]" valueReference="476" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[12,5]" valueReference="477" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
    <Float64 name="D[12,6]" valueReference="478" causality="parameter" variability="fixed" initial="exact" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="6" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="7" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="8" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="9" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="10" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="11" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="12" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="13" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="14" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="15" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="16" dependencies="0 1 2 3 4 5"/>
    <Output valueReference="17" dependencies="0 1 2 3 4 5"/>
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
    <Output valueReference="29" dependencies=""/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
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
  </ModelStructure>
</fmiModelDescription>
