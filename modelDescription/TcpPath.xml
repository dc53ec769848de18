<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TcpPath" guid="{850309ba-db6c-5099-9c28-06392f79ab40}" description="Cartesian path of a two-link arm's tool centre point (hold, straight line, circle) mapped through the inverse kinematics to joint references with exact first and second derivatives" author="McKibben muscle FMUs" version="0.2.0" copyright="Copyright (c) 2026 the McKibben muscle FMUs authors" license="MIT OR Apache-2.0 (the texts: documentation/licenses/ of this FMU)" generationTool="fmi2-slave 0.2.0 (Rust)" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TcpPath" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="PathKind" description="The tool centre point's path">
      <Enumeration>
        <Item name="hold" value="1" description="hold (x_a, y_a)"/>
        <Item name="line" value="2" description="straight line, rest to rest"/>
        <Item name="circle" value="3" description="circle"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ElbowBranch" description="Branch of the inverse kinematics">
      <Enumeration>
        <Item name="positive" value="1" description="link 2 at 0 to 180 deg against link 1"/>
        <Item name="mirrored" value="-1" description="the mirror image"/>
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
    <ScalarVariable name="q1_ref" valueReference="0" description="Joint 1 angle (from the neutral pose) that puts the TCP on the path" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q2_ref" valueReference="1" description="Joint 2 angle (from the neutral pose) that puts the TCP on the path" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="dq1_ref" valueReference="2" description="First derivative of q1_ref (exact, through the inverse kinematics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="dq2_ref" valueReference="3" description="First derivative of q2_ref (exact, through the inverse kinematics)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="ddq1_ref" valueReference="4" description="Second derivative of q1_ref (exact)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ddq2_ref" valueReference="5" description="Second derivative of q2_ref (exact)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_ref" valueReference="6" description="x of the TCP on the path (joint 1 at the origin)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="y_ref" valueReference="7" description="y of the TCP on the path" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="path" valueReference="8" description="Path: 1 = hold (x_a, y_a); 2 = straight line from (x_a, y_a) to (x_b, y_b) over duration from t0, rest to rest (quintic time law); 3 = circle around (x_c, y_c) of radius and frequency from phase, its speed rising smoothly over duration from t0" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="PathKind" min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="x_a" valueReference="9" description="x of the hold point and the line's start (default: the TCP of the neutral pose)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="-0.4"/>
    </ScalarVariable>
    <ScalarVariable name="y_a" valueReference="10" description="y of the hold point and the line's start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="x_b" valueReference="11" description="x of the line's end" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="-0.35"/>
    </ScalarVariable>
    <ScalarVariable name="y_b" valueReference="12" description="y of the line's end" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0.45"/>
    </ScalarVariable>
    <ScalarVariable name="x_c" valueReference="13" description="x of the circle's centre (default: the circle through the neutral TCP)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="-0.42"/>
    </ScalarVariable>
    <ScalarVariable name="y_c" valueReference="14" description="y of the circle's centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="-10" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="15" description="Radius of the circle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0" max="10" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="frequency" valueReference="16" description="Revolutions per second on the circle (negative: clockwise)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="-100" max="100" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="phase" valueReference="17" description="Angle of the circle's start point seen from its centre (0: to the right of the centre)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-6.283185307179586" max="6.283185307179586" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="t0" valueReference="18" description="Time at which the line or the circle starts to move" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="-1000000000" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="duration" valueReference="19" description="Duration of the line's motion; for the circle the time over which its speed rises from 0 (0: at once)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" max="1000000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="elbow" valueReference="20" description="Elbow branch of the inverse kinematics: +1 = angle of link 2 against link 1 in [0, 180 deg] (the neutral pose's), -1 = the mirror image" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="ElbowBranch" min="-1" max="1" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="l1" valueReference="21" description="Length of link 1 (joint 1 to joint 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="5" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="l2" valueReference="22" description="Length of link 2 (joint 2 to the TCP)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" min="0.01" max="5" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="q1_neutral" valueReference="23" description="Absolute angle of link 1 against the x axis at q1 = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="q2_neutral" valueReference="24" description="Angle of link 2 against link 1 at q2 = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-3.141592653589793" max="3.141592653589793" start="1.5707963267948966"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
