<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PneumaticRobotController" guid="{38458e7d-7758-5883-a9fb-659cf96bcfb9}" description="Cascaded control of the two-axis pneumatic-muscle robot (Hildebrandt et al. 2005): computed torque (or PD with gravity compensation), pressure references of maximum joint stiffness, feedback-linearised pressure loops through the inverted valve flow; sampled-data, zero-order hold" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PneumaticRobotController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
      <DisplayUnit name="Hz" factor="0.15915494309189535"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="0.00001"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="ml" factor="1000000"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="L/(min.bar)" factor="6000000000"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="PositionLaw" description="Position law and mean pressure (Hildebrandt et al. 2005, Fig. 6)">
      <Enumeration>
        <Item name="max_stiffness" value="1" description="computed torque, max. stiffness"/>
        <Item name="fixed_mean" value="2" description="computed torque, fixed p_mean"/>
        <Item name="pd_gravity" value="3" description="PD + gravity, max. stiffness"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ForceLaw" description="The muscle's force law">
      <Enumeration>
        <Item name="area_minus_membrane" value="1" description="F = p A(z) - F(z) (Eq. 5 of Hildebrandt et al. 2005)"/>
        <Item name="proportional" value="2" description="F = p A(z), proportional to the pressure"/>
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
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="q1_ref" valueReference="0" description="Reference angle of joint 1 (from the neutral pose)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q2_ref" valueReference="1" description="Reference angle of joint 2 (from the neutral pose)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dq1_ref" valueReference="2" description="First derivative of q1_ref" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dq2_ref" valueReference="3" description="First derivative of q2_ref" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq1_ref" valueReference="4" description="Second derivative of q1_ref" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="ddq2_ref" valueReference="5" description="Second derivative of q2_ref" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q1" valueReference="6" description="Measured angle of joint 1 (connect the plant's q1_enc)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q2" valueReference="7" description="Measured angle of joint 2 (connect the plant's q2_enc)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p1" valueReference="8" description="Measured gauge pressure of muscle (connect the plant's p)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-100000" max="2000000" nominal="100000" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="p2" valueReference="9" description="Measured gauge pressure of muscle (connect the plant's p)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-100000" max="2000000" nominal="100000" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="p3" valueReference="10" description="Measured gauge pressure of muscle (connect the plant's p)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-100000" max="2000000" nominal="100000" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="p4" valueReference="11" description="Measured gauge pressure of muscle (connect the plant's p)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-100000" max="2000000" nominal="100000" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="u1" valueReference="12" description="Valve command of muscle in [-1, 1] (connect to the plant's u)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="u2" valueReference="13" description="Valve command of muscle in [-1, 1] (connect to the plant's u)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="u3" valueReference="14" description="Valve command of muscle in [-1, 1] (connect to the plant's u)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="u4" valueReference="15" description="Valve command of muscle in [-1, 1] (connect to the plant's u)" causality="output" variability="discrete" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="tau1_d" valueReference="16" description="Joint torque demanded of joint 1, limited to what [p_min, p_max] allows" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau2_d" valueReference="17" description="Joint torque demanded of joint 2, limited to what [p_min, p_max] allows" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="p1_d" valueReference="18" description="Pressure reference of muscle, gauge, within [p_min, p_max]" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p2_d" valueReference="19" description="Pressure reference of muscle, gauge, within [p_min, p_max]" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p3_d" valueReference="20" description="Pressure reference of muscle, gauge, within [p_min, p_max]" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p4_d" valueReference="21" description="Pressure reference of muscle, gauge, within [p_min, p_max]" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p_mean1" valueReference="22" description="Mean pressure reference of joint 1's pair" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p_mean2" valueReference="23" description="Mean pressure reference of joint 2's pair" causality="output" variability="discrete" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="dq1_est" valueReference="24" description="Velocity of joint 1 estimated from the encoder" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq2_est" valueReference="25" description="Velocity of joint 2 estimated from the encoder" causality="output" variability="discrete" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="26" description="Position law and mean pressure: 1 = computed torque, mean pressure of maximum stiffness; 2 = computed torque, fixed mean pressure p_mean; 3 = PD with gravity compensation, mean pressure of maximum stiffness" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PositionLaw" min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="Ts" valueReference="27" description="Sample period: inputs are sampled and outputs updated at start time + k Ts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.00001" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="omega_n" valueReference="28" description="Natural frequency of the computed-torque error dynamics: K_P = omega_n^2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="Hz" min="0" max="1000" start="18.84955592153876"/>
    </ScalarVariable>
    <ScalarVariable name="zeta" valueReference="29" description="Damping ratio of the computed-torque error dynamics: K_D = 2 zeta omega_n" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" min="0" max="10" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_pd1" valueReference="30" description="Proportional gain of joint 1 (mode 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" max="1000000" start="293.71942697641924"/>
    </ScalarVariable>
    <ScalarVariable name="Kp_pd2" valueReference="31" description="Proportional gain of joint 2 (mode 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" min="0" max="1000000" start="56.84892135027471"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_pd1" valueReference="32" description="Derivative gain of joint 1 (mode 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000" start="31.164599123610742"/>
    </ScalarVariable>
    <ScalarVariable name="Kd_pd2" valueReference="33" description="Derivative gain of joint 2 (mode 3)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="100000" start="6.031857894892403"/>
    </ScalarVariable>
    <ScalarVariable name="p_min" valueReference="34" description="Lowest pressure reference, gauge" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1000000" start="30000"/>
    </ScalarVariable>
    <ScalarVariable name="p_max" valueReference="35" description="Highest pressure reference, gauge (at most p_s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1000000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="p_mean" valueReference="36" description="Mean pressure of each pair in mode 2, gauge (within [p_min, p_max])" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1000000" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="k_p" valueReference="37" description="Bandwidth of the pressure loops (rate of the pressure error's decay)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="Hz" min="0" max="100000" start="125.66370614359172"/>
    </ScalarVariable>
    <ScalarVariable name="tau_dq" valueReference="38" description="Time constant of the low-pass on the encoder difference that estimates the joint velocity (0 = plain difference)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="freeze_at" valueReference="39" description="From the first sample at or after this time the pressure references (and tau_d, p_mean) are held and only the pressure loops run: the position loop is opened, for the static-stiffness experiment (1e9 s: never)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="q_max" valueReference="40" description="The plant's stop angle: the muscle model is evaluated at measured angles within +-2 q_max, where the plant checks it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0017453292519943296" max="1.5707963267948966" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="tau_dp" valueReference="41" description="Time constant of the low-pass on the difference of the pressure references that gives their rate dp_d/dt for the pressure loops (0 = plain difference)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="l1" valueReference="42" description="Length of link 1 (joint 1 to joint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="5" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="l2" valueReference="43" description="Length of link 2 (joint 2 to the TCP)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="5" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="m1" valueReference="44" description="Mass of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="m2" valueReference="45" description="Mass of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="lc1" valueReference="46" description="Distance of link 1's centre of mass from joint 1 (at most l1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="5" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="lc2" valueReference="47" description="Distance of link 2's centre of mass from joint 2 (at most l2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="5" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="I1" valueReference="48" description="Moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="100" start="0.041666666666666664"/>
    </ScalarVariable>
    <ScalarVariable name="I2" valueReference="49" description="Moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="100" start="0.020000000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="m_p" valueReference="50" description="Payload, a point mass at the TCP" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="incl" valueReference="51" description="Inclination of the plane of motion: 0 = horizontal (no gravity), 90 deg = vertical (gravity g along -y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q1_neutral" valueReference="52" description="Absolute angle of link 1 against the x axis at q1 = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q2_neutral" valueReference="53" description="Angle of link 2 against link 1 at q2 = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="54" description="Pulley radius of both joints' muscle pairs" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="l_n" valueReference="55" description="Rated (nominal) muscle length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="z0" valueReference="56" description="Contraction of both muscles of a pair at the neutral pose" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="0.3" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="A0" valueReference="57" description="Virtual piston area A(z) = A0 + A1 z + A2 z^2: constant term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="0.000001" max="0.1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="A1" valueReference="58" description="Virtual piston area: coefficient of z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="-1" max="1" start="-0.0099425"/>
    </ScalarVariable>
    <ScalarVariable name="A2" valueReference="59" description="Virtual piston area: coefficient of z^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="-1" max="1" start="0.0049712"/>
    </ScalarVariable>
    <ScalarVariable name="c0" valueReference="60" description="Muscle volume V(z) = c0 + c1 z + c2 z^2 + c3 z^3 (Eq. 4): constant term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="0.00000001" max="0.1" nominal="0.0001" start="0.00012566"/>
    </ScalarVariable>
    <ScalarVariable name="c1" valueReference="61" description="Muscle volume: coefficient of z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="-1" max="1" nominal="0.001" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="c2" valueReference="62" description="Muscle volume: coefficient of z^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="-1" max="1" nominal="0.001" start="-0.0019885"/>
    </ScalarVariable>
    <ScalarVariable name="c3" valueReference="63" description="Muscle volume: coefficient of z^3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="-1" max="1" nominal="0.001" start="0.00066283"/>
    </ScalarVariable>
    <ScalarVariable name="f1" valueReference="64" description="Membrane force F(z) = f1 z + f2 z^2 + f3 z^3 + f4 z^f5: coefficient of z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000" max="1000000" start="1980"/>
    </ScalarVariable>
    <ScalarVariable name="f2" valueReference="65" description="Membrane force: coefficient of z^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f3" valueReference="66" description="Membrane force: coefficient of z^3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f4" valueReference="67" description="Membrane force: factor of the power term f4 max(z, 0)^f5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f5" valueReference="68" description="Membrane force: exponent of the power term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="force_model" valueReference="69" description="Muscle force law: 1 = F = p A(z) - F(z) (Eq. 5 of Hildebrandt et al. 2005), 2 = F = p A(z), proportional to the pressure (the simpler law that paper argues against); both only pull" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ForceLaw" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="70" description="Supply pressure, gauge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000" max="1000000" start="600000"/>
    </ScalarVariable>
    <ScalarVariable name="p_atm" valueReference="71" description="Atmospheric pressure, absolute" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="50000" max="120000" start="101300"/>
    </ScalarVariable>
    <ScalarVariable name="C_max" valueReference="72" description="Sonic conductance of a fully open valve edge (ISO 6358)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="L/(min.bar)" min="0.000000000001" max="0.000001" nominal="0.00000001" start="0.0000000136"/>
    </ScalarVariable>
    <ScalarVariable name="u_ov" valueReference="73" description="Overlap of the valve edges around the centre (normalised spool)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="0.5" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="C_l" valueReference="74" description="Leakage conductance of each valve edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="L/(min.bar)" min="0" max="0.0000001" nominal="0.0000000001" start="0.000000000136"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="75" description="Critical pressure ratio of both valve edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.99" start="0.32"/>
    </ScalarVariable>
    <ScalarVariable name="chi" valueReference="76" description="Polytropic exponent of the air in the muscles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="1.67" start="1.26"/>
    </ScalarVariable>
    <ScalarVariable name="R_air" valueReference="77" description="Specific gas constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="100" max="5000" start="287"/>
    </ScalarVariable>
    <ScalarVariable name="T_air" valueReference="78" description="Temperature of the air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="200" max="400" start="293.15"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
