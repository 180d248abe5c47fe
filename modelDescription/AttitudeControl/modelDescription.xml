<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in the source code. Do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="AttitudeControl"
  guid="{bb64d27f-a76d-ae77-821a-131583092e25}"
  description="PD attitude control of the servicer&apos;s base by reaction wheels with torque and momentum limits (docs/model.md section 12)"
  generationTool="free-floating-servicer 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="AttitudeControl"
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg.m2/s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps, resets, state save and restore"/>
    <Category name="logWarnings" description="Conditions that do not stop the simulation"/>
    <Category name="logErrors" description="Errors: illegal calls, bad arguments, failed steps"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="60" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="kp[1]" valueReference="0" description="Attitude gain per base axis" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="kp[2]" valueReference="1" description="Attitude gain per base axis" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="kp[3]" valueReference="2" description="Attitude gain per base axis" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="0" start="20"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="kd[1]" valueReference="3" description="Rate gain per base axis" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="60"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="kd[2]" valueReference="4" description="Rate gain per base axis" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="60"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="kd[3]" valueReference="5" description="Rate gain per base axis" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" start="60"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="referenceAttitude[1]" valueReference="6" description="Attitude to hold, quaternion (w, x, y, z), base to inertial, normalized on use" causality="parameter" variability="fixed">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="referenceAttitude[2]" valueReference="7" description="Attitude to hold, quaternion (w, x, y, z), base to inertial, normalized on use" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="referenceAttitude[3]" valueReference="8" description="Attitude to hold, quaternion (w, x, y, z), base to inertial, normalized on use" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="referenceAttitude[4]" valueReference="9" description="Attitude to hold, quaternion (w, x, y, z), base to inertial, normalized on use" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="wheel.maxTorque" valueReference="10" description="Torque limit of each wheel axis" causality="parameter" variability="fixed">
      <Real unit="N.m" min="1e-9" max="1000000" start="1"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="wheel.maxMomentum" valueReference="11" description="Momentum limit of each wheel axis: a saturated wheel takes no torque that would load it further" causality="parameter" variability="fixed">
      <Real unit="kg.m2/s" min="1e-9" max="1000000" start="12"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="base.orientation[1]" valueReference="12" description="Measured base attitude, quaternion (w, x, y, z), base to inertial (the servicer&apos;s base.orientation)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="base.orientation[2]" valueReference="13" description="Measured base attitude, quaternion (w, x, y, z), base to inertial (the servicer&apos;s base.orientation)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="base.orientation[3]" valueReference="14" description="Measured base attitude, quaternion (w, x, y, z), base to inertial (the servicer&apos;s base.orientation)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="base.orientation[4]" valueReference="15" description="Measured base attitude, quaternion (w, x, y, z), base to inertial (the servicer&apos;s base.orientation)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="base.angularVelocity[1]" valueReference="16" description="Measured base angular velocity, inertial frame (the servicer&apos;s base.angularVelocity)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="base.angularVelocity[2]" valueReference="17" description="Measured base angular velocity, inertial frame (the servicer&apos;s base.angularVelocity)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="base.angularVelocity[3]" valueReference="18" description="Measured base angular velocity, inertial frame (the servicer&apos;s base.angularVelocity)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="actuation.torque[1]" valueReference="19" description="Reaction-wheel torque on the base, base frame: the PD command of the previous step&apos;s sample, limited (one step of computation delay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="actuation.torque[2]" valueReference="20" description="Reaction-wheel torque on the base, base frame: the PD command of the previous step&apos;s sample, limited (one step of computation delay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="actuation.torque[3]" valueReference="21" description="Reaction-wheel torque on the base, base frame: the PD command of the previous step&apos;s sample, limited (one step of computation delay)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="wheel.momentum[1]" valueReference="22" description="Angular momentum stored in the wheels, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="wheel.momentum[2]" valueReference="23" description="Angular momentum stored in the wheels, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="wheel.momentum[3]" valueReference="24" description="Angular momentum stored in the wheels, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="attitudeError[1]" valueReference="25" description="Rotation from the reference attitude to the base at the last sample, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="attitudeError[2]" valueReference="26" description="Rotation from the reference attitude to the base at the last sample, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="attitudeError[3]" valueReference="27" description="Rotation from the reference attitude to the base at the last sample, base frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
