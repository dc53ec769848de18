<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HydraulicMuscleArmProxy" guid="{da2ddf2a-52ea-5fe3-904d-c0216171dacd}" description="The HydraulicMuscleArm interface answered by a test bench over UDP (hardware in the loop)" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HydraulicMuscleArmProxy" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <ScalarVariable name="u_v" valueReference="0" description="Valve command; beyond the valve's input range of +-10 V [M18 4.2] it saturates (clipped); the declared range refuses only what no command source delivers (from the bench)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="1" description="Arm angle from horizontal, up positive (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta_enc" valueReference="2" description="Arm angle as the encoder reports it (quantised to 2 pi/enc_counts) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="3" description="Angular velocity of the arm (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="p_m" valueReference="4" description="Gauge pressure common to all muscles (sensor) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="q_v" valueReference="5" description="Valve flow into the muscles (positive = filling) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="x_v" valueReference="6" description="Spool position as an equivalent voltage (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="V_m" valueReference="7" description="Total volume of the muscles (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="ml" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="F_m" valueReference="8" description="Total muscle tension (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="V_in" valueReference="9" description="Oil volume delivered through the valve since initialization (integral of q_v) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="ml" nominal="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="lost_packets" valueReference="10" description="Steps since initialization without a valid reply within timeout (their outputs held the last values)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_a" valueReference="11" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="127"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_b" valueReference="12" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_c" valueReference="13" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_d" valueReference="14" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bench_port" valueReference="15" description="UDP port of the bench" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="65535" start="50400"/>
    </ScalarVariable>
    <ScalarVariable name="timeout" valueReference="16" description="How long a step waits for the bench's reply, retransmissions included" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_lost" valueReference="17" description="Lost steps in a row after which the step fails with fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="retries" valueReference="18" description="Retransmissions of a step's request within its timeout, at evenly spaced instants" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="stale_replies" valueReference="19" description="Replies discarded since initialization: of another session or step (duplicated, reordered, late)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="tau_load" valueReference="20" description="External torque on the joint, positive lifting the arm (a disturbance; 0 by default). Set before initialization ends, the arm starts at rest under it (from the bench)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_supply" valueReference="21" description="Supply gauge pressure while use_p_supply is true (a supply disturbance); its start is the default of p_s. Ignored while use_p_supply is false (from the bench)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1000" max="100000000" nominal="100000" start="760000"/>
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
      <Unknown index="11" dependencies=""/>
      <Unknown index="20" dependencies=""/>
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
      <Unknown index="11"/>
      <Unknown index="20"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
