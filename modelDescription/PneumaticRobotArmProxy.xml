<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PneumaticRobotArmProxy" guid="{5a32c526-a9c0-5f1e-ada2-2c10ace2c0fa}" description="The PneumaticRobotArm interface answered by a test bench over UDP (hardware in the loop)" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PneumaticRobotArmProxy" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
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
    <ScalarVariable name="u1" valueReference="0" description="Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 closes the valve apart from its leakage (from the bench)" causality="input" variability="continuous">
      <Real unit="V" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u2" valueReference="1" description="Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 closes the valve apart from its leakage (from the bench)" causality="input" variability="continuous">
      <Real unit="V" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u3" valueReference="2" description="Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 closes the valve apart from its leakage (from the bench)" causality="input" variability="continuous">
      <Real unit="V" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="u4" valueReference="3" description="Valve command of muscle (normalised spool reference): +1 fills it from the supply, -1 vents it, 0 closes the valve apart from its leakage (from the bench)" causality="input" variability="continuous">
      <Real unit="V" min="-1" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext1" valueReference="4" description="External torque on joint 1, in the direction of q1 (from the bench)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_ext2" valueReference="5" description="External torque on joint 2, in the direction of q2 (from the bench)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="q1" valueReference="6" description="Angle of joint 1 from its neutral pose (absolute angle q1_neutral + q1) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q2" valueReference="7" description="Angle of joint 2 from its neutral pose (link 2 against link 1: q2_neutral + q2) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dq1" valueReference="8" description="Angular velocity of joint 1 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq2" valueReference="9" description="Angular velocity of joint 2 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="q1_enc" valueReference="10" description="q1 as its incremental encoder reports it: quantised to 2 pi/enc_counts (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q2_enc" valueReference="11" description="q2 as its incremental encoder reports it: quantised to 2 pi/enc_counts (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="p1" valueReference="12" description="Gauge pressure in muscle 1 (joint 1, pulls q1 positive) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p2" valueReference="13" description="Gauge pressure in muscle 2 (joint 1, pulls q1 negative) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p3" valueReference="14" description="Gauge pressure in muscle 3 (joint 2, pulls q2 positive) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p4" valueReference="15" description="Gauge pressure in muscle 4 (joint 2, pulls q2 negative) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="F1" valueReference="16" description="Pulling force of muscle 1 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F2" valueReference="17" description="Pulling force of muscle 2 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F3" valueReference="18" description="Pulling force of muscle 3 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F4" valueReference="19" description="Pulling force of muscle 4 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="x_tcp" valueReference="20" description="x of the tool centre point (joint 1 at the origin) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="y_tcp" valueReference="21" description="y of the tool centre point (gravity, if any, along -y) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tau1" valueReference="22" description="Torque of muscles 1 and 2 on joint 1, r (F1 - F2): what a torque sensor reads when clamped (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tau2" valueReference="23" description="Torque of muscles 3 and 4 on joint 2, r (F3 - F4): what a torque sensor reads when clamped (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="lost_packets" valueReference="24" description="Steps since initialization without a valid reply within timeout (their outputs held the last values)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_a" valueReference="25" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="127"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_b" valueReference="26" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_c" valueReference="27" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_d" valueReference="28" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bench_port" valueReference="29" description="UDP port of the bench" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="65535" start="50400"/>
    </ScalarVariable>
    <ScalarVariable name="timeout" valueReference="30" description="How long a step waits for the bench's reply, retransmissions included" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_lost" valueReference="31" description="Lost steps in a row after which the step fails with fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="retries" valueReference="32" description="Retransmissions of a step's request within its timeout, at evenly spaced instants" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="stale_replies" valueReference="33" description="Replies discarded since initialization: of another session or step (duplicated, reordered, late)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="p_supply" valueReference="34" description="Supply gauge pressure while use_p_supply is true (a supply disturbance); its start is the default of p_s. Ignored while use_p_supply is false (from the bench)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="10000" max="1000000" nominal="100000" start="600000"/>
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
      <Unknown index="25" dependencies=""/>
      <Unknown index="34" dependencies=""/>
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
      <Unknown index="25"/>
      <Unknown index="34"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
