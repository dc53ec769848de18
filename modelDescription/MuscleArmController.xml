<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MuscleArmController" guid="{931fbef3-218c-5ffd-b2a6-108c0f55815d}" description="Angle controllers of the hydraulic McKibben muscle arm (Meller et al. 2018): PI, PI + model-based feedforward, cascaded PI-P + feedforward; sampled-data, zero-order hold. Parameter sets named here: M-CAL: Meller 2018, calibrated to reproduce the paper's results (the plant's defaults)." author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="MuscleArmController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="0.00001"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V/rad">
      <BaseUnit kg="1" m="2" s="-3" A="-1" rad="-1"/>
      <DisplayUnit name="V/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="V/(rad.s)">
      <BaseUnit kg="1" m="2" s="-4" A="-1" rad="-1"/>
      <DisplayUnit name="V/(deg.s)" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="Pa/rad">
      <BaseUnit kg="1" m="-1" s="-2" rad="-1"/>
      <DisplayUnit name="bar/deg" factor="0.00000017453292519943297"/>
    </Unit>
    <Unit name="Pa/(rad.s)">
      <BaseUnit kg="1" m="-1" s="-3" rad="-1"/>
      <DisplayUnit name="bar/(deg.s)" factor="0.00000017453292519943297"/>
    </Unit>
    <Unit name="V/Pa">
      <BaseUnit m="3" s="-1" A="-1"/>
      <DisplayUnit name="V/bar" factor="100000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m3/(s.V.Pa0.5)">
      <DisplayUnit name="L/(min.V.bar0.5)" factor="18973665.961010274"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ControlLaw" description="Control law of the arm (Meller 2018, sections 3.1-3.3)">
      <Enumeration>
        <Item name="pi" value="1" description="PI"/>
        <Item name="pi_ff" value="2" description="PI+FF"/>
        <Item name="pi_p_ff" value="3" description="PI-P+FF"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="DerivativeSource" description="Where the feedforward takes the derivative of theta_ref from">
      <Enumeration>
        <Item name="input" value="1" description="input theta_ref_der"/>
        <Item name="input_derivatives" value="2" description="fmi2SetRealInputDerivatives"/>
        <Item name="backward_difference" value="3" description="backward difference over one sample"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Functions that return fmi2Warning (always logged)"/>
    <Category name="logStatusDiscard" description="Functions that return fmi2Discard (always logged)"/>
    <Category name="logStatusError" description="Functions that return fmi2Error (always logged)"/>
    <Category name="logStatusFatal" description="Functions that return fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every call of an FMI function, with its arguments"/>
    <Category name="logAll" description="All categories above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="20" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="theta_ref" valueReference="0" description="Reference arm angle theta_d (from horizontal, up positive)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref_der" valueReference="1" description="Time derivative of the reference angle, used by the feedforward (ref_der_source = 1)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="2" description="Measured arm angle (connect the plant's theta_enc)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="-0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="p_m" valueReference="3" description="Measured muscle gauge pressure (used by mode 3; its start value is the M-CAL holding pressure at -10 deg)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-100000" max="100000000" nominal="100000" start="213000"/>
    </ScalarVariable>
    <ScalarVariable name="u_v" valueReference="4" description="Valve command, saturated to [u_min, u_max], held between samples" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="u_ff" valueReference="5" description="Feedforward part of u_v, Q_m(theta_ref, theta_ref_der)/K_q0 (0 in mode 1)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="p_ref" valueReference="6" description="Pressure reference of the inner loop, clamped to [0, p_s] (mode 3; 0 otherwise)" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="7" description="Control law: 1 = PI, 2 = PI + model feedforward, 3 = cascaded PI-P + feedforward" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControlLaw" min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="Kp" valueReference="8" description="Proportional gain of the angle PI (modes 1, 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V/rad" displayUnit="V/deg" min="0" max="1000000" start="2.984"/>
    </ScalarVariable>
    <ScalarVariable name="Ki" valueReference="9" description="Integral gain of the angle PI (modes 1, 2)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V/(rad.s)" displayUnit="V/(deg.s)" min="0" max="1000000" start="3.598"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_outer" valueReference="10" description="Proportional gain of the outer angle PI of the cascade (mode 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa/rad" displayUnit="bar/deg" min="0" max="1000000000000" nominal="1000000" start="1109000"/>
    </ScalarVariable>
    <ScalarVariable name="Ki_outer" valueReference="11" description="Integral gain of the outer angle PI of the cascade (mode 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa/(rad.s)" displayUnit="bar/(deg.s)" min="0" max="1000000000000" nominal="1000000" start="1532000"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_inner" valueReference="12" description="Proportional gain of the inner pressure loop (mode 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V/Pa" displayUnit="V/bar" min="0" max="1000" nominal="0.00001" start="0.00002"/>
    </ScalarVariable>
    <ScalarVariable name="u_min" valueReference="13" description="Lower limit of the valve command" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V" min="-10" max="10" start="-10"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="14" description="Upper limit of the valve command" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V" min="-10" max="10" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="Ts" valueReference="15" description="Sample period: inputs are sampled and outputs updated at start time + k Ts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.000001" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="ref_der_source" valueReference="16" description="Reference derivative for the feedforward: 1 = input theta_ref_der, 2 = derivative of theta_ref given by fmi2SetRealInputDerivatives, 3 = backward difference of theta_ref over one sample" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="DerivativeSource" min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="N" valueReference="17" description="Number of muscles in parallel" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="r0" valueReference="18" description="Initial muscle radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="1" start="0.00635"/>
    </ScalarVariable>
    <ScalarVariable name="l0" valueReference="19" description="Active muscle length at rest" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="10" start="0.1778"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0" valueReference="20" description="Initial braid angle, below the neutral 54.7 deg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="0.9553166181245094" start="0.5183627878423158"/>
    </ScalarVariable>
    <ScalarVariable name="R" valueReference="21" description="Moment arm of the muscle attachment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="10" start="0.034"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="22" description="Angle at rest length of the muscles; lower end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="-0.6981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="c_v" valueReference="23" description="Valve flow coefficient; the feedforward gain is 1/K_q0 with K_q0 = c_v sqrt(p_s/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.V.Pa0.5)" displayUnit="L/(min.V.bar0.5)" min="0.000000000001" max="0.001" nominal="0.0000001" start="0.00000007062"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="24" description="Supply gauge pressure: feedforward gain and upper clamp of p_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000" max="100000000" start="760000"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
