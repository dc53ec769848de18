<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ReferenceSignals" guid="{1243c724-d44c-5716-a062-f41811199351}" description="Four reference signals (constant, step, smooth step, ramp, sine, chirp or table), each with its first and second derivative, for masters without a signal generator" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ReferenceSignals" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="SignalKind" description="Shape of a reference channel's signal">
      <Enumeration>
        <Item name="constant" value="0" description="constant (offset)"/>
        <Item name="step" value="1" description="step"/>
        <Item name="smooth_step" value="2" description="smooth step (Eq. 9 of Meller 2018)"/>
        <Item name="ramp" value="3" description="ramp"/>
        <Item name="sine" value="4" description="sine"/>
        <Item name="chirp" value="5" description="chirp"/>
        <Item name="table" value="6" description="table (CSV file)"/>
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
    <ScalarVariable name="y1" valueReference="0" description="Value of the channel's signal (SI, in the unit of the input it drives)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y1_der" valueReference="1" description="First time derivative of the channel's signal, per second" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y1_der2" valueReference="2" description="Second time derivative of the channel's signal, per second squared" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="kind1" valueReference="3" description="Signal kind: 0 constant (offset), 1 step, 2 smooth step (Eq. 9 of Meller 2018), 3 ramp, 4 sine, 5 chirp, 6 table (CSV file); steps and ramps start at offset and rise by amplitude" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SignalKind" min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="offset1" valueReference="4" description="Start value (steps, ramps), centre (sine, chirp) or value (constant)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude1" valueReference="5" description="Height of a step or ramp, amplitude of a sine or chirp" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t0_1" valueReference="6" description="Time of a step, centre of a smooth step, start of a ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau1" valueReference="7" description="Time scale of a smooth step: (1 + tanh((t - t0)/tau))/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000001" max="1000000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="frequency1" valueReference="8" description="Frequency of a sine; start frequency of a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="phase1" valueReference="9" description="Phase of a sine at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f1_1" valueReference="10" description="End frequency of a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="duration1" valueReference="11" description="Duration of a ramp or a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000001" max="1000000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="table1" valueReference="12" description="Table: a CSV file of time,value lines, relative to the FMU's resources folder or absolute" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="y2" valueReference="13" description="Value of the channel's signal (SI, in the unit of the input it drives)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y2_der" valueReference="14" description="First time derivative of the channel's signal, per second" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y2_der2" valueReference="15" description="Second time derivative of the channel's signal, per second squared" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="kind2" valueReference="16" description="Signal kind: 0 constant (offset), 1 step, 2 smooth step (Eq. 9 of Meller 2018), 3 ramp, 4 sine, 5 chirp, 6 table (CSV file); steps and ramps start at offset and rise by amplitude" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SignalKind" min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="offset2" valueReference="17" description="Start value (steps, ramps), centre (sine, chirp) or value (constant)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude2" valueReference="18" description="Height of a step or ramp, amplitude of a sine or chirp" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t0_2" valueReference="19" description="Time of a step, centre of a smooth step, start of a ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau2" valueReference="20" description="Time scale of a smooth step: (1 + tanh((t - t0)/tau))/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000001" max="1000000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="frequency2" valueReference="21" description="Frequency of a sine; start frequency of a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="phase2" valueReference="22" description="Phase of a sine at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f1_2" valueReference="23" description="End frequency of a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="duration2" valueReference="24" description="Duration of a ramp or a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000001" max="1000000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="table2" valueReference="25" description="Table: a CSV file of time,value lines, relative to the FMU's resources folder or absolute" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="y3" valueReference="26" description="Value of the channel's signal (SI, in the unit of the input it drives)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y3_der" valueReference="27" description="First time derivative of the channel's signal, per second" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y3_der2" valueReference="28" description="Second time derivative of the channel's signal, per second squared" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="kind3" valueReference="29" description="Signal kind: 0 constant (offset), 1 step, 2 smooth step (Eq. 9 of Meller 2018), 3 ramp, 4 sine, 5 chirp, 6 table (CSV file); steps and ramps start at offset and rise by amplitude" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SignalKind" min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="offset3" valueReference="30" description="Start value (steps, ramps), centre (sine, chirp) or value (constant)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude3" valueReference="31" description="Height of a step or ramp, amplitude of a sine or chirp" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t0_3" valueReference="32" description="Time of a step, centre of a smooth step, start of a ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau3" valueReference="33" description="Time scale of a smooth step: (1 + tanh((t - t0)/tau))/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000001" max="1000000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="frequency3" valueReference="34" description="Frequency of a sine; start frequency of a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="phase3" valueReference="35" description="Phase of a sine at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f1_3" valueReference="36" description="End frequency of a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="duration3" valueReference="37" description="Duration of a ramp or a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000001" max="1000000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="table3" valueReference="38" description="Table: a CSV file of time,value lines, relative to the FMU's resources folder or absolute" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="y4" valueReference="39" description="Value of the channel's signal (SI, in the unit of the input it drives)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y4_der" valueReference="40" description="First time derivative of the channel's signal, per second" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="y4_der2" valueReference="41" description="Second time derivative of the channel's signal, per second squared" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="kind4" valueReference="42" description="Signal kind: 0 constant (offset), 1 step, 2 smooth step (Eq. 9 of Meller 2018), 3 ramp, 4 sine, 5 chirp, 6 table (CSV file); steps and ramps start at offset and rise by amplitude" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="SignalKind" min="0" max="6" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="offset4" valueReference="43" description="Start value (steps, ramps), centre (sine, chirp) or value (constant)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude4" valueReference="44" description="Height of a step or ramp, amplitude of a sine or chirp" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t0_4" valueReference="45" description="Time of a step, centre of a smooth step, start of a ramp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau4" valueReference="46" description="Time scale of a smooth step: (1 + tanh((t - t0)/tau))/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000001" max="1000000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="frequency4" valueReference="47" description="Frequency of a sine; start frequency of a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="phase4" valueReference="48" description="Phase of a sine at t = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="f1_4" valueReference="49" description="End frequency of a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="duration4" valueReference="50" description="Duration of a ramp or a chirp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.000000001" max="1000000000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="table4" valueReference="51" description="Table: a CSV file of time,value lines, relative to the FMU's resources folder or absolute" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
