<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PneumaticMusclePair" guid="{0d2b7e1e-c7a2-570d-85e3-09e0750d4699}" description="Pivot arm driven by an antagonistic pair of pneumatic McKibben muscles (PAM-20-330) through one 5/3 proportional flow valve or two pressure regulators (Takosoglu 2020); states phi, omega, p1, p2, s" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PneumaticMusclePair" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="0.00001"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="g/s" factor="1000"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="ml" factor="1000000"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="L/(s.bar)" factor="100000000"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="J/(kg.K)">
      <BaseUnit m="2" s="-2" K="-1"/>
    </Unit>
    <Unit name="K">
      <BaseUnit K="1"/>
      <DisplayUnit name="degC" factor="1" offset="-273.15"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ValveKind" description="What feeds the muscles">
      <Enumeration>
        <Item name="mpye" value="1" description="one 5/3 proportional flow valve (MPYE)"/>
        <Item name="regulators" value="2" description="two proportional pressure regulators"/>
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
    <ScalarVariable name="u" valueReference="0" description="Valve voltage (valve = 1); 5 V closes every way, below 5 V muscle 1 fills; clipped to the valve's 0..10 V (the declared range refuses only what no command source delivers)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="p1_cmd" valueReference="1" description="Gauge pressure command of muscle 1's regulator (valve = 2; ignored otherwise); clipped to 0..p_s" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-10000000" max="10000000" nominal="100000" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="p2_cmd" valueReference="2" description="Gauge pressure command of muscle 2's regulator (valve = 2; ignored otherwise); clipped to 0..p_s" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-10000000" max="10000000" nominal="100000" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="3" description="Arm angle, positive when muscle 1 contracts" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m" valueReference="4" description="Arm angle as the angle sensor reports it (after its filter; phi when tau_f = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="5" description="Angular velocity of the arm" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="p1" valueReference="6" description="Gauge pressure in muscle 1 (on valve port 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p2" valueReference="7" description="Gauge pressure in muscle 2 (on valve port 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="s" valueReference="8" description="Normalised spool position: -1 at 0 V, 0 at 5 V, 1 at 10 V (0 with valve = 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="F1" valueReference="9" description="Pulling force of muscle 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F2" valueReference="10" description="Pulling force of muscle 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mdot1" valueReference="11" description="Net mass flow into muscle 1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" displayUnit="g/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mdot2" valueReference="12" description="Net mass flow into muscle 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" displayUnit="g/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="r0" valueReference="13" description="Braid radius at full extension (internal diameter Dn / 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="0.1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0" valueReference="14" description="Braid angle at full extension, below the neutral 54.7 deg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.001" max="0.9553166181245093" start="0.5260040448925764"/>
    </ScalarVariable>
    <ScalarVariable name="k_tl" valueReference="15" description="Contraction correction k of the Tondu-Lopez law" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.1" max="10" start="1.1357147750980883"/>
    </ScalarVariable>
    <ScalarVariable name="L_max" valueReference="16" description="Fully extended muscle length (reference of the contraction)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.41"/>
    </ScalarVariable>
    <ScalarVariable name="L_n" valueReference="17" description="Nominal muscle length; the pre-tension spring pulls above it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.33"/>
    </ScalarVariable>
    <ScalarVariable name="k_el" valueReference="18" description="Stiffness of the pre-tension spring (bladder stretched beyond L_n)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0" max="1000000" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="V_d" valueReference="19" description="Dead volume of each muscle (end fittings; tubing when there is no line)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="0" max="0.01" nominal="0.00001" start="0.000005"/>
    </ScalarVariable>
    <ScalarVariable name="l_c" valueReference="20" description="Length of both muscles at phi = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="r_a" valueReference="21" description="Attachment radius of the muscles on the arm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="J" valueReference="22" description="Moment of inertia of the arm about the pivot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="0.00001" max="1000" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="b_v" valueReference="23" description="Viscous damping of joint and muscles" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="24" description="Supply gauge pressure (at most the muscles' 0.5 MPa)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000" max="500000" nominal="100000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="p_atm" valueReference="25" description="Atmospheric (exhaust) pressure, absolute" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="50000" max="120000" nominal="100000" start="101300"/>
    </ScalarVariable>
    <ScalarVariable name="C_max" valueReference="26" description="Sonic conductance of a fully open valve edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="L/(s.bar)" min="0.000000000001" max="0.00001" nominal="0.00000001" start="0.0000000272"/>
    </ScalarVariable>
    <ScalarVariable name="b_cr" valueReference="27" description="Critical pressure ratio of the valve edges and regulators" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.9" start="0.32"/>
    </ScalarVariable>
    <ScalarVariable name="eps_leak" valueReference="28" description="Leakage conductance of every edge, as a fraction of g_v C_max" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.000001" max="1" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="tau_v" valueReference="29" description="Time constant of the spool (first-order, 100 Hz)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0001" max="1" start="0.0015915494309189533"/>
    </ScalarVariable>
    <ScalarVariable name="chi" valueReference="30" description="Polytropic exponent of the muscles' air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="1.4" start="1.26"/>
    </ScalarVariable>
    <ScalarVariable name="R_air" valueReference="31" description="Specific gas constant of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/(kg.K)" min="200" max="500" start="287"/>
    </ScalarVariable>
    <ScalarVariable name="T_air" valueReference="32" description="Air temperature" causality="parameter" variability="fixed" initial="exact">
      <Real unit="K" min="200" max="400" start="293.15"/>
    </ScalarVariable>
    <ScalarVariable name="u_start" valueReference="33" description="Valve voltage the pair rests at when initialization ends (valve = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="10" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="valve" valueReference="34" description="Valve: 1 = one 5/3 proportional flow valve (input u), 2 = two proportional pressure regulators (inputs p1_cmd, p2_cmd)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ValveKind" min="1" max="2" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="g_v" valueReference="35" description="Null flow gain factor: an edge opens g_v C_max per unit spool travel, up to C_max; leakage scales with it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1" max="100" start="4.43"/>
    </ScalarVariable>
    <ScalarVariable name="u_db" valueReference="36" description="Dead band of the spool either side of 5 V" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="V_line" valueReference="37" description="Volume of the line between valve port and muscle (0: no line)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="0" max="0.01" nominal="0.00001" start="0.00001257"/>
    </ScalarVariable>
    <ScalarVariable name="C_line" valueReference="38" description="Sonic conductance of the line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="L/(s.bar)" min="0.000000000001" max="0.00001" nominal="0.00000001" start="0.00000001"/>
    </ScalarVariable>
    <ScalarVariable name="b_line" valueReference="39" description="Critical pressure ratio of the line" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0" max="0.9" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="tau_f" valueReference="40" description="Time constant of each of the angle sensor's two low-pass stages (0: no filter)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="10" start="0.0826"/>
    </ScalarVariable>
    <ScalarVariable name="tau_r" valueReference="41" description="Time constant of the regulators' pressure response (valve = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0001" max="10" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="C_reg" valueReference="42" description="Sonic conductance (flow limit) of each regulator (valve = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="L/(s.bar)" min="0.000000000001" max="0.00001" nominal="0.00000001" start="0.0000000272"/>
    </ScalarVariable>
    <ScalarVariable name="p_start" valueReference="43" description="Gauge pressure both muscles rest at when initialization ends (valve = 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="500000" nominal="100000" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="rtol" valueReference="44" description="Relative tolerance of the integrator (absolute: rtol times 1 rad, 1 rad/s, 1 bar, 1); a smaller tolerance from fmi2SetupExperiment wins" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.000000000001" max="0.001" start="0.00000001"/>
    </ScalarVariable>
    <ScalarVariable name="tau_load" valueReference="45" description="External torque on the arm, positive towards positive phi (a disturbance; 0 by default). The pair starts at its rest without it: a load set before initialization ends acts from the first step" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_noise" valueReference="46" description="Sensor noise and resolution on the measured outputs (phi_m) (true: on); the true-state outputs stay noise-free" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="47" description="Selects the sensor noise: the noise at a communication point depends only on this number, the sensor and the time" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sd_phi_m" valueReference="48" description="Standard deviation of the angle sensor's noise, after its filter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1" start="0.00035"/>
    </ScalarVariable>
    <ScalarVariable name="res_phi_m" valueReference="49" description="Resolution of the angle reading (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1" start="0.00035"/>
    </ScalarVariable>
    <ScalarVariable name="hysteresis" valueReference="50" description="Friction and hysteresis of the muscles (a Dahl element per joint); false: the ideal muscle" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="F_h0" valueReference="51" description="Coulomb friction level of one muscle at zero gauge pressure (Dahl element)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="a_h" valueReference="52" description="Growth of one muscle's friction level with its gauge pressure, F_c = F_h0 + a_h p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="0" max="1" start="0.00003"/>
    </ScalarVariable>
    <ScalarVariable name="delta_h" valueReference="53" description="Presliding travel of the friction: after a reversal the friction crosses over within a few delta_h of contraction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="p_supply" valueReference="54" description="Supply gauge pressure while use_p_supply is true (a supply disturbance); its start is the default of p_s. Ignored while use_p_supply is false" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1000" max="500000" nominal="100000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="use_p_supply" valueReference="55" description="true: the supply is the input p_supply, at every step and at initialization; false (default): the parameter p_s" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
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
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
