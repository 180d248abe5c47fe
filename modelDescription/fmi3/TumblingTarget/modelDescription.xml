<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in the source code. Do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="TumblingTarget"
  instantiationToken="{d8268424-a45a-e7a0-9d0e-4975b9f1df7d}"
  description="Target satellite tumbling at constant rate (optionally spinning); closed-form pose, twist and acceleration of its grasp point"
  generationTool="free-floating-servicer 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="TumblingTarget"
    needsExecutionTool="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps, resets, state save and restore"/>
    <Category name="logWarnings" description="Conditions that do not stop the simulation"/>
    <Category name="logErrors" description="Errors: illegal calls, bad arguments, failed steps"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="12" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="2147483647" causality="independent" variability="continuous" description="Simulation time (the independent variable of FMI 3.0)"/>
    <Float64 name="tumble.axis" valueReference="0" description="Tumble axis in the inertial frame (normalized by the model)" causality="parameter" variability="fixed" start="0 0.6 0.8">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="tumble.rate" valueReference="3" description="Tumble rate about tumble.axis" causality="parameter" variability="fixed" unit="rad/s" start="0.03490658503988659"/>
    <Float64 name="spin.axis" valueReference="4" description="Spin axis in the target body frame (normalized by the model)" causality="parameter" variability="fixed" start="0 0 1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="spin.rate" valueReference="7" description="Spin rate about spin.axis (0: rotation at constant angular velocity)" causality="parameter" variability="fixed" unit="rad/s" start="0"/>
    <Float64 name="center" valueReference="8" description="Centre of the target in the inertial frame" causality="parameter" variability="fixed" unit="m" start="0.6 0 1.4">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="graspOffset" valueReference="11" description="Grasp point from the centre, in the target body frame" causality="parameter" variability="fixed" unit="m" start="-0.5 0 0.2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="grasp.position" valueReference="14" description="Grasp point position in the inertial frame" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="grasp.orientation" valueReference="17" description="Grasp frame attitude, unit quaternion (w, x, y, z), inertial frame" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="grasp.velocity" valueReference="21" description="Grasp point linear velocity in the inertial frame" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="grasp.angularVelocity" valueReference="24" description="Grasp frame angular velocity in the inertial frame" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="grasp.acceleration" valueReference="27" description="Grasp point linear acceleration in the inertial frame" causality="output" variability="continuous" initial="calculated" unit="m/s2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="grasp.angularAcceleration" valueReference="30" description="Grasp frame angular acceleration in the inertial frame" causality="output" variability="continuous" initial="calculated" unit="rad/s2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="graspOrientation" valueReference="33" description="Attitude of the grasp frame in the target body frame, w x y z (normalized by the model): the grasp frame&apos;s attitude is the body&apos;s turned by it" causality="parameter" variability="fixed" start="1 0 0 0">
      <Dimension start="4"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
      <Output valueReference="14" dependencies=""/>
      <Output valueReference="17" dependencies=""/>
      <Output valueReference="21" dependencies=""/>
      <Output valueReference="24" dependencies=""/>
      <Output valueReference="27" dependencies=""/>
      <Output valueReference="30" dependencies=""/>
      <InitialUnknown valueReference="14" dependencies="0 3 4 7 8 11 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="17" dependencies="0 3 4 7 8 11 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="21" dependencies="0 3 4 7 8 11 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="24" dependencies="0 3 4 7 8 11 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="27" dependencies="0 3 4 7 8 11 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="30" dependencies="0 3 4 7 8 11 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
