<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LqgAutopilot" guid="{9dba79f5-52f3-3930-aa28-d67c5aebcfb3}" description="Seed 001 discrete depth autopilot: LQR u = -K x_hat - M w_hat + N r, state observer from depth (optionally pitch rate), disturbance observer, dive-plane saturation; gains designed at initialization" generationTool="auv-cosim fmi2 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="LqgAutopilot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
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
    <ScalarVariable name="depth_meas" valueReference="0" description="Measured depth (depth cell)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate_meas" valueReference="1" description="Measured pitch rate; used only when use_pitch_rate" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref" valueReference="2" description="Commanded depth" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_s_cmd" valueReference="3" description="Stern plane command u = sat(-K x_hat - M w_hat + N r); positive dives" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bp_cmd" valueReference="4" description="Port bow plane command: bow_plane_ratio * delta_s_cmd" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="delta_bs_cmd" valueReference="5" description="Starboard bow plane command: bow_plane_ratio * delta_s_cmd" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="q_hat" valueReference="6" description="Estimated pitch rate" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_hat" valueReference="7" description="Estimated pitch angle" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="z_hat" valueReference="8" description="Estimated depth (a one-sample prediction)" causality="output" variability="discrete" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="disturbance_hat" valueReference="9" description="Estimated constant disturbance w_hat, as an equivalent stern-plane angle at the model&apos;s input" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="sample_time" valueReference="10" description="Controller sample time Ts (≥ 1 µs); samples at t0 + k·Ts inside any communication step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-6" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="delta_max" valueReference="11" description="Dive-plane saturation |delta_s_cmd| &lt;= delta_max (prototype: 0.4 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="0.0" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="bow_plane_ratio" valueReference="12" description="Bow plane commands = ratio * stern command (0: bow planes not used)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="use_disturbance_observer" valueReference="13" description="Estimate and cancel a constant input disturbance (seed 001 ch. IV); false: plain state observer" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="use_pitch_rate" valueReference="14" description="Also feed pitch_rate_meas to the observer (combined output y_z + pitch_rate_weight * q)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate_weight" valueReference="15" description="Weight alpha of the pitch-rate innovation when use_pitch_rate" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_hat_start" valueReference="16" description="Initial depth estimate" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="model_form" valueReference="17" description="1: seed 001 eq. 3.4 from MQ, MD, Iyy, hull_length, speed; 2: the matrices Ac, Bc" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="18" description="Forward speed Ux (model_form 1; seed 001 ch. VI: 2.1 ft/s)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" start="0.64008"/>
    </ScalarVariable>
    <ScalarVariable name="hull_length" valueReference="19" description="Hull length L (model_form 1; prototype 28 in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.7112"/>
    </ScalarVariable>
    <ScalarVariable name="MQ" valueReference="20" description="Pitch damping coefficient (model_form 1)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="MD" valueReference="21" description="Dive-plane moment coefficient (model_form 1; ch. VI.D.1: 0.1289)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1289"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy" valueReference="22" description="Nondimensional pitch inertia (model_form 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="0.072"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,1]" valueReference="23" description="Continuous model A, row q, column q (model_form 2; design units)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,2]" valueReference="24" description="A, row q, column theta" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,3]" valueReference="25" description="A, row q, column z" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,1]" valueReference="26" description="A, row theta, column q" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,2]" valueReference="27" description="A, row theta, column theta" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,3]" valueReference="28" description="A, row theta, column z" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,1]" valueReference="29" description="A, row z, column q" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,2]" valueReference="30" description="A, row z, column theta (-U for straight flight)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,3]" valueReference="31" description="A, row z, column z" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[1]" valueReference="32" description="Continuous model B, row q (model_form 2)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[2]" valueReference="33" description="B, row theta" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[3]" valueReference="34" description="B, row z" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="b_scale" valueReference="35" description="Factor on the discretized B (seed 001 DISTPOLE: 1.5)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="length_unit" valueReference="36" description="Design length unit in metres (1 = SI; 0.3048 = seed 001&apos;s feet)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" start="0.3048"/>
    </ScalarVariable>
    <ScalarVariable name="depth_gain" valueReference="37" description="Depth output gain: y = depth_gain * depth / length_unit (seed 001: 3.08)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3.08"/>
    </ScalarVariable>
    <ScalarVariable name="Q_1" valueReference="38" description="LQR state weight on q" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q_2" valueReference="39" description="LQR state weight on theta" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Q_3" valueReference="40" description="LQR state weight on z (design units)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R" valueReference="41" description="LQR control weight" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="observer_pole_1" valueReference="42" description="Discrete observer pole (real, |p| &lt; 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.0" max="1.0" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="observer_pole_2" valueReference="43" description="Discrete observer pole" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.0" max="1.0" start="0.31"/>
    </ScalarVariable>
    <ScalarVariable name="observer_pole_3" valueReference="44" description="Discrete observer pole" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.0" max="1.0" start="0.32"/>
    </ScalarVariable>
    <ScalarVariable name="observer_pole_4" valueReference="45" description="Discrete observer pole of the disturbance state (with use_disturbance_observer)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1.0" max="1.0" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="explicit_gains" valueReference="46" description="Use the given_* gains instead of designing them (the model is still used by the observer)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="given_K_1" valueReference="47" description="Explicit K_1" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_K_2" valueReference="48" description="Explicit K_2" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_K_3" valueReference="49" description="Explicit K_3" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_N" valueReference="50" description="Explicit N" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_M" valueReference="51" description="Explicit M" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_L_1" valueReference="52" description="Explicit observer gain, depth column, q row" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_L_2" valueReference="53" description="Explicit observer gain, depth column, theta row" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_L_3" valueReference="54" description="Explicit observer gain, depth column, z row" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_L_4" valueReference="55" description="Explicit observer gain, depth column, disturbance row" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_L_5" valueReference="56" description="Explicit observer gain, pitch-rate column, q row" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_L_6" valueReference="57" description="Explicit observer gain, pitch-rate column, theta row" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_L_7" valueReference="58" description="Explicit observer gain, pitch-rate column, z row" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="given_L_8" valueReference="59" description="Explicit observer gain, pitch-rate column, disturbance row" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_1" valueReference="60" description="State feedback gain on q_hat" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_2" valueReference="61" description="State feedback gain on theta_hat" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="K_3" valueReference="62" description="State feedback gain on z_hat (design units)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="N" valueReference="63" description="Setpoint gain on r = depth_gain * z_ref / length_unit" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="M" valueReference="64" description="Disturbance compensation gain (1: disturbance lumped at the input)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_1" valueReference="65" description="Observer gain, depth innovation, q row" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_2" valueReference="66" description="Observer gain, depth innovation, theta row" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_3" valueReference="67" description="Observer gain, depth innovation, z row" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_4" valueReference="68" description="Observer gain, depth innovation, disturbance row" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_5" valueReference="69" description="Observer gain, pitch-rate innovation, q row" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_6" valueReference="70" description="Observer gain, pitch-rate innovation, theta row" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_7" valueReference="71" description="Observer gain, pitch-rate innovation, z row" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="L_8" valueReference="72" description="Observer gain, pitch-rate innovation, disturbance row" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[1,1]" valueReference="73" description="Discretized model (ZOH at sample_time), row-major" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[1,2]" valueReference="74" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[1,3]" valueReference="75" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[2,1]" valueReference="76" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[2,2]" valueReference="77" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[2,3]" valueReference="78" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[3,1]" valueReference="79" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[3,2]" valueReference="80" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Ad[3,3]" valueReference="81" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Bd[1]" valueReference="82" description="Discretized B times b_scale" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Bd[2]" valueReference="83" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Bd[3]" valueReference="84" description="" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
