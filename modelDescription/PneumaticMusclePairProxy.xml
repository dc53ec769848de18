<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PneumaticMusclePairProxy" guid="{7b8f6595-8959-5526-bcbf-bb4549af4fe0}" description="The PneumaticMusclePair interface answered by a test bench over UDP (hardware in the loop)" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PneumaticMusclePairProxy" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="u" valueReference="0" description="Valve voltage (valve = 1); 5 V closes every way, below 5 V muscle 1 fills; clipped to the valve's 0..10 V (the declared range refuses only what no command source delivers) (from the bench)" causality="input" variability="continuous">
      <Real unit="V" min="-100" max="100" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="p1_cmd" valueReference="1" description="Gauge pressure command of muscle 1's regulator (valve = 2; ignored otherwise); clipped to 0..p_s (from the bench)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-10000000" max="10000000" nominal="100000" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="p2_cmd" valueReference="2" description="Gauge pressure command of muscle 2's regulator (valve = 2; ignored otherwise); clipped to 0..p_s (from the bench)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="-10000000" max="10000000" nominal="100000" start="250000"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="3" description="Arm angle, positive when muscle 1 contracts (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phi_m" valueReference="4" description="Arm angle as the angle sensor reports it (after its filter; phi when tau_f = 0) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="5" description="Angular velocity of the arm (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="p1" valueReference="6" description="Gauge pressure in muscle 1 (on valve port 2) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="p2" valueReference="7" description="Gauge pressure in muscle 2 (on valve port 4) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <ScalarVariable name="s" valueReference="8" description="Normalised spool position: -1 at 0 V, 0 at 5 V, 1 at 10 V (0 with valve = 2) (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="F1" valueReference="9" description="Pulling force of muscle 1 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F2" valueReference="10" description="Pulling force of muscle 2 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mdot1" valueReference="11" description="Net mass flow into muscle 1 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" displayUnit="g/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="mdot2" valueReference="12" description="Net mass flow into muscle 2 (from the bench)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg/s" displayUnit="g/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="lost_packets" valueReference="13" description="Steps since initialization without a valid reply within timeout (their outputs held the last values)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_a" valueReference="14" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="127"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_b" valueReference="15" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_c" valueReference="16" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="bench_ip_d" valueReference="17" description="Octet of the bench's IPv4 address (a.b.c.d)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="255" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="bench_port" valueReference="18" description="UDP port of the bench" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="65535" start="50400"/>
    </ScalarVariable>
    <ScalarVariable name="timeout" valueReference="19" description="How long a step waits for the bench's reply, retransmissions included" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0.0001" max="10" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_lost" valueReference="20" description="Lost steps in a row after which the step fails with fmi2Discard" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="retries" valueReference="21" description="Retransmissions of a step's request within its timeout, at evenly spaced instants" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="10" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="stale_replies" valueReference="22" description="Replies discarded since initialization: of another session or step (duplicated, reordered, late)" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="tau_load" valueReference="23" description="External torque on the arm, positive towards positive phi (a disturbance; 0 by default). The pair starts at its rest without it: a load set before initialization ends acts from the first step (from the bench)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="p_supply" valueReference="24" description="Supply gauge pressure while use_p_supply is true (a supply disturbance); its start is the default of p_s. Ignored while use_p_supply is false (from the bench)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" min="1000" max="500000" nominal="100000" start="500000"/>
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
      <Unknown index="14" dependencies=""/>
      <Unknown index="23" dependencies=""/>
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
      <Unknown index="14"/>
      <Unknown index="23"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
