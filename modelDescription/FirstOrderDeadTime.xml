<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FirstOrderDeadTime" guid="{e5a3d61b-7c5d-53ad-b1bd-b156dd0bef40}" description="First-order lag with dead time around an operating point, y = y0 + k exp(-T0 s)/(T s + 1) (u - u0), exact for inputs held over communication steps" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="FirstOrderDeadTime" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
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
    <ScalarVariable name="u" valueReference="0" description="Input, held over each communication step (the range of u0)" causality="input" variability="continuous">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="1" description="Output y = y0 + G(s) (u - u0), G(s) = k exp(-T0 s)/(T s + 1)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="k" valueReference="2" description="Static gain" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000" max="1000000000" start="0.021"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="3" description="Time constant (0: no lag, the delayed input times k)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="0.64"/>
    </ScalarVariable>
    <ScalarVariable name="T0" valueReference="4" description="Dead time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" displayUnit="ms" min="0" max="1000000" start="0.11"/>
    </ScalarVariable>
    <ScalarVariable name="u0" valueReference="5" description="Input at the operating point (the input before the start)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="6" description="Output at the operating point (the output at the start)" causality="parameter" variability="fixed" initial="exact">
      <Real min="-1000000000000" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="history_size" valueReference="7" description="Most changes of the input the block keeps while their dead time runs (16 bytes each, allocated at initialization); a step that would need more is discarded" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="1000000" start="65536"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="2" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="2"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
