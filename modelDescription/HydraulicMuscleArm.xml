<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HydraulicMuscleArm" guid="{cbe67be7-e178-5d7c-8d9c-f1cbcde9e168}" description="One-degree-of-freedom arm lifting 4.54 kg with six parallel oil-hydraulic McKibben muscles and one servovalve (Meller et al. 2018); states theta, omega, p_m, x_v. Parameter sets named here: M-STIFF: Meller 2018 with the paper's own physical assumptions (stiff oil), a what-if case." author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HydraulicMuscleArm" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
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
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="ml" factor="1000000"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="m3/(s.V.Pa0.5)">
      <DisplayUnit name="L/(min.V.bar0.5)" factor="18973665.961010274"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="L/(min.bar)" factor="6000000000"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="cm2" factor="10000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Integrator" description="The plant's integrator">
      <Enumeration>
        <Item name="dopri5" value="1" description="Dormand-Prince 5(4), adaptive"/>
        <Item name="rodas" value="2" description="Rosenbrock RODAS 4(3), adaptive"/>
        <Item name="rk4_fixed" value="3" description="RK4, fixed step"/>
        <Item name="rodas_fixed" value="4" description="RODAS, fixed step (real time)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ValveLoad" description="What the servovalve feeds">
      <Enumeration>
        <Item name="muscles" value="0" description="the muscles (the arm)"/>
        <Item name="ports_connected" value="1" description="ports A and B connected (no-load flow test)"/>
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
    <ScalarVariable name="u_v" valueReference="0" description="Valve command; beyond the valve's input range of +-10 V [M18 4.2] it saturates (clipped); the declared range refuses only what no command source delivers" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="1" description="Arm angle from horizontal, up positive" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_enc" valueReference="2" description="Arm angle as the encoder reports it (quantised to 2 pi/enc_counts)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="3" description="Angular velocity of the arm" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="p_m" valueReference="4" description="Gauge pressure common to all muscles (sensor)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="q_v" valueReference="5" description="Valve flow into the muscles (positive = filling)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="x_v" valueReference="6" description="Spool position as an equivalent voltage" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="V_m" valueReference="7" description="Total volume of the muscles" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="ml" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="F_m" valueReference="8" description="Total muscle tension" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="V_in" valueReference="9" description="Oil volume delivered through the valve since initialization (integral of q_v)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="ml" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="N" valueReference="10" description="Number of muscles in parallel" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="l0" valueReference="11" description="Active muscle length at rest" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="10" start="0.1778"/>
    </ScalarVariable>
    <ScalarVariable name="r0" valueReference="12" description="Initial muscle radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.0001" max="1" start="0.00635"/>
    </ScalarVariable>
    <ScalarVariable name="alpha0" valueReference="13" description="Initial braid angle, below the neutral 54.7 deg" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="0.9553166181245094" start="0.5183627878423158"/>
    </ScalarVariable>
    <ScalarVariable name="R" valueReference="14" description="Moment arm of the muscle attachment" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.001" max="10" start="0.034"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="15" description="Angle at rest length of the muscles; lower end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="-0.6981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="theta_max" valueReference="16" description="Upper end stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.4363323129985824"/>
    </ScalarVariable>
    <ScalarVariable name="m_load" valueReference="17" description="Point load at the arm's end" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="10000" start="4.54"/>
    </ScalarVariable>
    <ScalarVariable name="m_arm" valueReference="18" description="Mass of the uniform link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0" max="10000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="L" valueReference="19" description="Arm length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="100" start="0.4182"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="20" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="b_v" valueReference="21" description="Viscous friction of the joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="3.4"/>
    </ScalarVariable>
    <ScalarVariable name="tau_c" valueReference="22" description="Coulomb friction torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0" max="1000000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="w_eps" valueReference="23" description="Regularisation speed of the Coulomb friction, tanh(omega/w_eps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="0.000001" max="1000" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="k_stop" valueReference="24" description="Stiffness of the end stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" max="1000000000" start="5000"/>
    </ScalarVariable>
    <ScalarVariable name="c_stop" valueReference="25" description="Damping of the end stops (while pressing in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" max="10000000" start="50"/>
    </ScalarVariable>
    <ScalarVariable name="p_s" valueReference="26" description="Supply gauge pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1000" max="100000000" start="760000"/>
    </ScalarVariable>
    <ScalarVariable name="p_t" valueReference="27" description="Tank gauge pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="-100000" max="100000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_v" valueReference="28" description="Valve flow coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.V.Pa0.5)" displayUnit="L/(min.V.bar0.5)" min="0.000000000001" max="0.001" nominal="0.0000001" start="0.00000007062"/>
    </ScalarVariable>
    <ScalarVariable name="tau_v" valueReference="29" description="Spool time constant (10 Hz first-order lag)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.00001" max="10" start="0.015915494309189534"/>
    </ScalarVariable>
    <ScalarVariable name="q_sat" valueReference="30" description="Inflow limit of valve and pump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" min="0.000000001" max="1" start="0.00006666666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="beta_e" valueReference="31" description="Effective bulk modulus (oil, air, bladder, hoses)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="10000" max="1000000000000" nominal="10000000" start="6000000"/>
    </ScalarVariable>
    <ScalarVariable name="V_h" valueReference="32" description="Hose and manifold volume" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="ml" min="0.000000001" max="1" start="0.00003"/>
    </ScalarVariable>
    <ScalarVariable name="G_L" valueReference="33" description="Null leakage conductance of the valve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" min="0" max="0.000001" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="dp_reg" valueReference="34" description="Regularisation pressure of the orifice square root" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="1" max="1000000" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="p_floor" valueReference="35" description="Pressure floor (vapour and air release)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="-101325" max="100000000" start="-90000"/>
    </ScalarVariable>
    <ScalarVariable name="enc_counts" valueReference="36" description="Encoder counts per revolution (2500 CPR decoded x4)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000000" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="theta_start" valueReference="37" description="Start angle: the arm starts at rest in static equilibrium there" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="-0.17453292519943295"/>
    </ScalarVariable>
    <ScalarVariable name="solver" valueReference="38" description="Integrator: 1 = Dormand-Prince 5(4) adaptive, 2 = Rosenbrock RODAS 4(3) adaptive (stiff sets such as M-STIFF), 3 = RK4 fixed step, 4 = RODAS fixed step (real time)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="Integrator" min="1" max="4" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rtol" valueReference="39" description="Relative tolerance of the adaptive integrators (absolute: rtol times 1 rad, 1 rad/s, 1 bar, 1 V, 0.1 L); a smaller tolerance from fmi2SetupExperiment wins" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="0.00000000000001" max="0.01" start="0.00000001"/>
    </ScalarVariable>
    <ScalarVariable name="h_fixed" valueReference="40" description="Largest substep of the fixed-step integrators" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0000001" max="1" start="0.00025"/>
    </ScalarVariable>
    <ScalarVariable name="load" valueReference="41" description="What the valve feeds: 0 = the muscles (the arm), 1 = ports A and B connected, the muscles shut off (the no-load flow test of [M18 4.2]; the arm holds still and q_v is the flow from A to B)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ValveLoad" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_load" valueReference="42" description="External torque on the joint, positive lifting the arm (a disturbance; 0 by default). Set before initialization ends, the arm starts at rest under it" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_noise" valueReference="43" description="Sensor noise and resolution on the measured outputs theta_enc and p_m (true: on); theta and the other outputs stay the true state" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="noise_seed" valueReference="44" description="Selects the sensor noise: the noise at a communication point depends only on this number, the sensor and the time" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2147483647" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sd_theta_enc" valueReference="45" description="Standard deviation of the encoder's noise before its counts (an incremental encoder has none: 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sd_p_m" valueReference="46" description="Standard deviation of the pressure sensor's noise" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="10000000" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="res_p_m" valueReference="47" description="Resolution of the pressure reading (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" min="0" max="10000000" start="244"/>
    </ScalarVariable>
    <ScalarVariable name="hysteresis" valueReference="48" description="Friction and hysteresis of the muscles (a Dahl element per joint); false: the ideal muscle" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="F_h0" valueReference="49" description="Coulomb friction level of one muscle at zero gauge pressure (Dahl element)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0" max="100000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="a_h" valueReference="50" description="Growth of one muscle's friction level with its gauge pressure, F_c = F_h0 + a_h p" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="cm2" min="0" max="1" start="0.000015"/>
    </ScalarVariable>
    <ScalarVariable name="delta_h" valueReference="51" description="Presliding travel of the friction: after a reversal the friction crosses over within a few delta_h of contraction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="1" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="p_supply" valueReference="52" description="Supply gauge pressure while use_p_supply is true (a supply disturbance); its start is the default of p_s. Ignored while use_p_supply is false" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1000" max="100000000" nominal="100000" start="760000"/>
    </ScalarVariable>
    <ScalarVariable name="use_p_supply" valueReference="53" description="true: the supply is the input p_supply, at every step and at initialization; false (default): the parameter p_s" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
