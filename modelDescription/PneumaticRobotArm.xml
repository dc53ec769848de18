<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PneumaticRobotArm" guid="{2e20c322-ee3e-567d-8d8d-2e5b69140b72}" description="Two-axis planar robot driven by four pneumatic muscles in two antagonistic pairs, each muscle with its own 3/3 proportional valve (Hildebrandt et al. 2005); states q, dq, four pressures, four spools" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PneumaticRobotArm" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="ml" factor="1000000"/>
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
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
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
    <ScalarVariable name="u1" valueReference="0" description="Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 closes the valve apart from its leakage" causality="input" variability="continuous">
      <Real unit="V" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u2" valueReference="1" description="Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 closes the valve apart from its leakage" causality="input" variability="continuous">
      <Real unit="V" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u3" valueReference="2" description="Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 closes the valve apart from its leakage" causality="input" variability="continuous">
      <Real unit="V" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u4" valueReference="3" description="Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 closes the valve apart from its leakage" causality="input" variability="continuous">
      <Real unit="V" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext1" valueReference="4" description="External torque on joint 1, in the direction of q1" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext2" valueReference="5" description="External torque on joint 2, in the direction of q2" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q1" valueReference="6" description="Angle of joint 1 from its neutral pose (absolute angle q1_neutral + q1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q2" valueReference="7" description="Angle of joint 2 from its neutral pose (link 2 against link 1: q2_neutral + q2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dq1" valueReference="8" description="Angular velocity of joint 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq2" valueReference="9" description="Angular velocity of joint 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="q1_enc" valueReference="10" description="q1 as its incremental encoder reports it: quantised to 2 pi/enc_counts" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q2_enc" valueReference="11" description="q2 as its incremental encoder reports it: quantised to 2 pi/enc_counts" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="p1" valueReference="12" description="Gauge pressure in muscle 1 (joint 1, pulls q1 positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p2" valueReference="13" description="Gauge pressure in muscle 2 (joint 1, pulls q1 negative)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p3" valueReference="14" description="Gauge pressure in muscle 3 (joint 2, pulls q2 positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p4" valueReference="15" description="Gauge pressure in muscle 4 (joint 2, pulls q2 negative)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="F1" valueReference="16" description="Pulling force of muscle 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F2" valueReference="17" description="Pulling force of muscle 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F3" valueReference="18" description="Pulling force of muscle 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F4" valueReference="19" description="Pulling force of muscle 4" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="x_tcp" valueReference="20" description="x of the tool centre point (joint 1 at the origin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="y_tcp" valueReference="21" description="y of the tool centre point (gravity, if any, along -y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tau1" valueReference="22" description="Torque of muscles 1 and 2 on joint 1, r (F1 - F2): what a torque sensor reads when clamped" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau2" valueReference="23" description="Torque of muscles 3 and 4 on joint 2, r (F3 - F4): what a torque sensor reads when clamped" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="l1" valueReference="24" description="Length of link 1 (joint 1 to joint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="5" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="l2" valueReference="25" description="Length of link 2 (joint 2 to the TCP)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="5" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="m1" valueReference="26" description="Mass of link 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="m2" valueReference="27" description="Mass of link 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="lc1" valueReference="28" description="Distance of link 1's centre of mass from joint 1 (at most l1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="5" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="lc2" valueReference="29" description="Distance of link 2's centre of mass from joint 2 (at most l2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="5" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="I1" valueReference="30" description="Moment of inertia of link 1 about its centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="100" start="0.041666666666666664"/>
    </ScalarVariable>
    <ScalarVariable name="I2" valueReference="31" description="Moment of inertia of link 2 about its centre of mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.000001" max="100" start="0.020000000000000004"/>
    </ScalarVariable>
    <ScalarVariable name="m_p" valueReference="32" description="Payload, a point mass at the TCP" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="incl" valueReference="33" description="Inclination of the plane of motion: 0 = horizontal (no gravity), 90 deg = vertical (gravity g along -y)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q1_neutral" valueReference="34" description="Absolute angle of link 1 against the x axis at q1 = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q2_neutral" valueReference="35" description="Angle of link 2 against link 1 at q2 = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="r" valueReference="36" description="Pulley radius of both joints' muscle pairs" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="l_n" valueReference="37" description="Rated (nominal) muscle length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="z0" valueReference="38" description="Contraction of both muscles of a pair at the neutral pose" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" displayUnit="%" min="0" max="0.3" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="A0" valueReference="39" description="Virtual piston area A(z) = A0 + A1 z + A2 z^2: constant term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="0.000001" max="0.1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="A1" valueReference="40" description="Virtual piston area: coefficient of z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="-1" max="1" start="-0.0099425"/>
    </ScalarVariable>
    <ScalarVariable name="A2" valueReference="41" description="Virtual piston area: coefficient of z^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="-1" max="1" start="0.0049712"/>
    </ScalarVariable>
    <ScalarVariable name="c0" valueReference="42" description="Muscle volume V(z) = c0 + c1 z + c2 z^2 + c3 z^3 (Eq. 4): constant term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="0.00000001" max="0.1" nominal="0.0001" start="0.00012566"/>
    </ScalarVariable>
    <ScalarVariable name="c1" valueReference="43" description="Muscle volume: coefficient of z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="-1" max="1" nominal="0.001" start="0.0012"/>
    </ScalarVariable>
    <ScalarVariable name="c2" valueReference="44" description="Muscle volume: coefficient of z^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="-1" max="1" nominal="0.001" start="-0.0019885"/>
    </ScalarVariable>
    <ScalarVariable name="c3" valueReference="45" description="Muscle volume: coefficient of z^3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="-1" max="1" nominal="0.001" start="0.00066283"/>
    </ScalarVariable>
    <ScalarVariable name="f1" valueReference="46" description="Membrane force F(z) = f1 z + f2 z^2 + f3 z^3 + f4 z^f5: coefficient of z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000" max="1000000" start="1980"/>
    </ScalarVariable>
    <ScalarVariable name="f2" valueReference="47" description="Membrane force: coefficient of z^2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f3" valueReference="48" description="Membrane force: coefficient of z^3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f4" valueReference="49" description="Membrane force: factor of the power term f4 max(z, 0)^f5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f5" valueReference="50" description="Membrane force: exponent of the power term" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.01" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="force_model" valueReference="51" description="Muscle force law: 1 = F = p A(z) - F(z) (Eq. 5 of Hildebrandt et al. 2005), 2 = F = p A(z), proportional to the pressure (the simpler law that paper argues against); both only pull" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ForceLaw" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="52" description="Supply pressure, gauge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000" max="1000000" start="600000"/>
    </ScalarVariable>
    <ScalarVariable name="p_atm" valueReference="53" description="Atmospheric pressure, absolute" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="50000" max="120000" start="101300"/>
    </ScalarVariable>
    <ScalarVariable name="C_max" valueReference="54" description="Sonic conductance of a fully open valve edge (ISO 6358)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="L/(min.bar)" min="0.000000000001" max="0.000001" nominal="0.00000001" start="0.0000000136"/>
    </ScalarVariable>
    <ScalarVariable name="u_ov" valueReference="55" description="Overlap of the valve edges around the centre (normalised spool)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="0.5" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="C_l" valueReference="56" description="Leakage conductance of each valve edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="L/(min.bar)" min="0" max="0.0000001" nominal="0.0000000001" start="0.000000000136"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="57" description="Critical pressure ratio of both valve edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.99" start="0.32"/>
    </ScalarVariable>
    <ScalarVariable name="chi" valueReference="58" description="Polytropic exponent of the air in the muscles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="1.67" start="1.26"/>
    </ScalarVariable>
    <ScalarVariable name="R_air" valueReference="59" description="Specific gas constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="100" max="5000" start="287"/>
    </ScalarVariable>
    <ScalarVariable name="T_air" valueReference="60" description="Temperature of the air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" displayUnit="degC" min="200" max="400" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="q_max" valueReference="61" description="Angle of the end stops of both joints, +-q_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0017453292519943296" max="1.5707963267948966" start="0.2617993877991494"/>
    </ScalarVariable>
    <ScalarVariable name="k_stop" valueReference="62" description="Stiffness of the end stops (push only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1000000" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="c_stop" valueReference="63" description="Damping of the end stops, while the joint presses in" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="10000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="b_j" valueReference="64" description="Viscous damping of each joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tau_v" valueReference="65" description="Time constant of the spool's position loop (first order)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0001" max="1" start="0.0015915494309189533"/>
    </ScalarVariable>
    <ScalarVariable name="q1_start" valueReference="66" description="Start angle of joint 1 (at rest; within the stops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q2_start" valueReference="67" description="Start angle of joint 2 (at rest; within the stops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_mean_start" valueReference="68" description="Mean gauge pressure of each pair at the start; the two pressures hold the arm at rest at the start angles (clamped: every muscle starts at it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="1000000" start="300000"/>
    </ScalarVariable>
    <ScalarVariable name="clamp" valueReference="69" description="Joints clamped at their start angles (torque-loop experiments): q stays, dq = 0, every muscle starts at p_mean_start, tau1 and tau2 are the torques on the clamp" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="enc_counts" valueReference="70" description="Encoder resolution in counts per revolution (q_enc = round(q/d) d with d = 2 pi/enc_counts)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000000" start="20000"/>
    </ScalarVariable>
    <ScalarVariable name="rtol" valueReference="71" description="Relative tolerance of the integrator (absolute: rtol times 1 rad, 1 rad/s, 1 bar, 1); a smaller tolerance from fmi2SetupExperiment wins" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.000000000001" max="0.001" start="0.0000000001"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_noise" valueReference="72" description="Sensor noise and resolution on the measured outputs (q1_enc, q2_enc, tau1, tau2) (true: on); the true-state outputs stay noise-free" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="73" description="Selects the sensor noise: the noise at a communication point depends only on this number, the sensor and the time" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sd_q_enc" valueReference="74" description="Standard deviation of both encoders' noise before their counts (an incremental encoder has none: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sd_tau" valueReference="75" description="Standard deviation of both torque sensors' noise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="res_tau" valueReference="76" description="Resolution of both torque readings (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="hysteresis" valueReference="77" description="Friction and hysteresis of the muscles (a Dahl element per joint); false: the ideal muscle" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="F_h0" valueReference="78" description="Coulomb friction level of one muscle at zero gauge pressure (Dahl element)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="a_h" valueReference="79" description="Growth of one muscle's friction level with its gauge pressure, F_c = F_h0 + a_h p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="0" max="1" start="0.00003"/>
    </ScalarVariable>
    <ScalarVariable name="delta_h" valueReference="80" description="Presliding travel of the friction: after a reversal the friction crosses over within a few delta_h of contraction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="p_supply" valueReference="81" description="Supply gauge pressure while use_p_supply is true (a supply disturbance); its start is the default of p_s. Ignored while use_p_supply is false" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="10000" max="1000000" nominal="100000" start="600000"/>
    </ScalarVariable>
    <ScalarVariable name="use_p_supply" valueReference="82" description="true: the supply is the input p_supply, at every step and at initialization; false (default): the parameter p_s" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
