<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PneumaticPairController" guid="{406b9d34-e343-5474-a2f1-47431d6c0571}" description="Angle controller of the antagonistic pneumatic muscle pair (Takosoglu 2020): P, PI, PID on the 5/3 valve's voltage, or PID on the pressure difference of two regulators with a static feedforward; sampled-data, zero-order hold" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PneumaticPairController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="0.00001"/>
    </Unit>
    <Unit name="V/rad">
      <BaseUnit kg="1" m="2" s="-3" A="-1" rad="-1"/>
      <DisplayUnit name="V/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="Pa/rad">
      <BaseUnit kg="1" m="-1" s="-2" rad="-1"/>
      <DisplayUnit name="bar/deg" factor="0.00000017453292519943297"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ControlLaw" description="Control law of the pair (Takosoglu 2020, sections 3.1 and 4)">
      <Enumeration>
        <Item name="p" value="1" description="P"/>
        <Item name="pi" value="2" description="PI"/>
        <Item name="pid" value="3" description="PID"/>
        <Item name="pressure_pid" value="4" description="2 regulators"/>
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
    <ScalarVariable name="phi_ref" valueReference="0" description="Reference arm angle" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi_ref_der" valueReference="1" description="Time derivative of the reference: extrapolates phi_ref to the samples inside a communication step" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="2" description="Measured arm angle (connect the plant's phi_m)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u" valueReference="3" description="Valve voltage, clamped to [u_min, u_max] and held between samples (u_bias in mode 4)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="p1_cmd" valueReference="4" description="Gauge pressure command of muscle 1's regulator, p_mean + dp/2 (mode 4; p_mean otherwise)" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p2_cmd" valueReference="5" description="Gauge pressure command of muscle 2's regulator, p_mean - dp/2 (mode 4; p_mean otherwise)" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="6" description="Control law: 1 = P, 2 = PI, 3 = PID on the valve voltage; 4 = PID on the pressure difference of two regulators around p_mean, with the static torque balance as feedforward" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ControlLaw" min="1" max="4" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="kp" valueReference="7" description="Proportional gain on the valve voltage (modes 1-3); negative: below 5 V the angle grows" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V/rad" displayUnit="V/deg" min="-1000000" max="1000000" start="-3.124"/>
    </ScalarVariable>
    <ScalarVariable name="Ti" valueReference="8" description="Integral time (modes 2-4)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0.000001" max="1000000" start="0.22"/>
    </ScalarVariable>
    <ScalarVariable name="Td" valueReference="9" description="Derivative time (modes 3, 4)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" min="0" max="1000000" start="0.055"/>
    </ScalarVariable>
    <ScalarVariable name="N" valueReference="10" description="Derivative filter ratio: the derivative is filtered with Td/N" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="1" max="1000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="d_on_error" valueReference="11" description="Derivative on the error (a set-point step kicks) instead of on the measurement" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="u_bias" valueReference="12" description="Valve voltage at zero control action (5 V closes every way)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V" min="0" max="10" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="u_min" valueReference="13" description="Lower limit of the valve voltage" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V" min="0" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="14" description="Upper limit of the valve voltage" causality="parameter" variability="tunable" initial="exact">
      <Real unit="V" min="0" max="10" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="Ts" valueReference="15" description="Sample period: inputs are sampled and outputs updated at start time + k Ts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.000001" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="kp_p" valueReference="16" description="Proportional gain on the pressure difference (mode 4)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa/rad" displayUnit="bar/deg" min="-1000000000000" max="1000000000000" nominal="100000" start="1606000"/>
    </ScalarVariable>
    <ScalarVariable name="p_mean" valueReference="17" description="Mean gauge pressure of the two muscles (mode 4): sets the pair's stiffness" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="500000" nominal="100000" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="p_max" valueReference="18" description="Largest pressure command (mode 4): dp is limited to 2 min(p_max - p_mean, p_mean)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="500000" nominal="100000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="r0" valueReference="19" description="Braid radius at full extension (internal diameter Dn / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0" valueReference="20" description="Braid angle at full extension, below the neutral 54.7 deg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.001" max="0.9553166181245093" start="0.5260040448925764"/>
    </ScalarVariable>
    <ScalarVariable name="k_tl" valueReference="21" description="Contraction correction k of the Tondu-Lopez law" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="1.1357147750980883"/>
    </ScalarVariable>
    <ScalarVariable name="L_max" valueReference="22" description="Fully extended muscle length (reference of the contraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.41"/>
    </ScalarVariable>
    <ScalarVariable name="L_n" valueReference="23" description="Nominal muscle length; the pre-tension spring pulls above it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="k_el" valueReference="24" description="Stiffness of the pre-tension spring (bladder stretched beyond L_n)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="l_c" valueReference="25" description="Length of both muscles at phi = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="r_a" valueReference="26" description="Attachment radius of the muscles on the arm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="10" start="0.1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
