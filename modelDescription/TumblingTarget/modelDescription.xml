<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in the source code. Do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TumblingTarget"
  guid="{12734373-805c-9cb9-bdcb-ccb2c66a099d}"
  description="Target satellite tumbling at constant rate (optionally spinning); closed-form pose, twist and acceleration of its grasp point"
  generationTool="free-floating-servicer 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="TumblingTarget"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>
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
    <!-- index 1 -->
    <ScalarVariable name="tumble.axis[1]" valueReference="0" description="Tumble axis in the inertial frame (normalized by the model)" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="tumble.axis[2]" valueReference="1" description="Tumble axis in the inertial frame (normalized by the model)" causality="parameter" variability="fixed">
      <Real start="0.6"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="tumble.axis[3]" valueReference="2" description="Tumble axis in the inertial frame (normalized by the model)" causality="parameter" variability="fixed">
      <Real start="0.8"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="tumble.rate" valueReference="3" description="Tumble rate about tumble.axis" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.03490658503988659"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="spin.axis[1]" valueReference="4" description="Spin axis in the target body frame (normalized by the model)" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="spin.axis[2]" valueReference="5" description="Spin axis in the target body frame (normalized by the model)" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="spin.axis[3]" valueReference="6" description="Spin axis in the target body frame (normalized by the model)" causality="parameter" variability="fixed">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="spin.rate" valueReference="7" description="Spin rate about spin.axis (0: rotation at constant angular velocity)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="center[1]" valueReference="8" description="Centre of the target in the inertial frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="center[2]" valueReference="9" description="Centre of the target in the inertial frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="center[3]" valueReference="10" description="Centre of the target in the inertial frame" causality="parameter" variability="fixed">
      <Real unit="m" start="1.4"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="graspOffset[1]" valueReference="11" description="Grasp point from the centre, in the target body frame" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="graspOffset[2]" valueReference="12" description="Grasp point from the centre, in the target body frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="graspOffset[3]" valueReference="13" description="Grasp point from the centre, in the target body frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="grasp.position[1]" valueReference="14" description="Grasp point position in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="grasp.position[2]" valueReference="15" description="Grasp point position in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="grasp.position[3]" valueReference="16" description="Grasp point position in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="grasp.orientation[1]" valueReference="17" description="Grasp frame attitude, unit quaternion (w, x, y, z), inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="grasp.orientation[2]" valueReference="18" description="Grasp frame attitude, unit quaternion (w, x, y, z), inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="grasp.orientation[3]" valueReference="19" description="Grasp frame attitude, unit quaternion (w, x, y, z), inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="grasp.orientation[4]" valueReference="20" description="Grasp frame attitude, unit quaternion (w, x, y, z), inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="grasp.velocity[1]" valueReference="21" description="Grasp point linear velocity in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="grasp.velocity[2]" valueReference="22" description="Grasp point linear velocity in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="grasp.velocity[3]" valueReference="23" description="Grasp point linear velocity in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="grasp.angularVelocity[1]" valueReference="24" description="Grasp frame angular velocity in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="grasp.angularVelocity[2]" valueReference="25" description="Grasp frame angular velocity in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="grasp.angularVelocity[3]" valueReference="26" description="Grasp frame angular velocity in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="grasp.acceleration[1]" valueReference="27" description="Grasp point linear acceleration in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="grasp.acceleration[2]" valueReference="28" description="Grasp point linear acceleration in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="grasp.acceleration[3]" valueReference="29" description="Grasp point linear acceleration in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="grasp.angularAcceleration[1]" valueReference="30" description="Grasp frame angular acceleration in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="grasp.angularAcceleration[2]" valueReference="31" description="Grasp frame angular acceleration in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="grasp.angularAcceleration[3]" valueReference="32" description="Grasp frame angular acceleration in the inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="graspOrientation[1]" valueReference="33" description="Attitude of the grasp frame in the target body frame, w x y z (normalized by the model): the grasp frame&apos;s attitude is the body&apos;s turned by it" causality="parameter" variability="fixed">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="graspOrientation[2]" valueReference="34" description="Attitude of the grasp frame in the target body frame, w x y z (normalized by the model): the grasp frame&apos;s attitude is the body&apos;s turned by it" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="graspOrientation[3]" valueReference="35" description="Attitude of the grasp frame in the target body frame, w x y z (normalized by the model): the grasp frame&apos;s attitude is the body&apos;s turned by it" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="graspOrientation[4]" valueReference="36" description="Attitude of the grasp frame in the target body frame, w x y z (normalized by the model): the grasp frame&apos;s attitude is the body&apos;s turned by it" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
