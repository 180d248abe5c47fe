<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in the source code. Do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="AttitudeControl"
  instantiationToken="{16a2d5d9-a39f-891a-7d34-cc5a947548d9}"
  description="PD attitude control of the servicer&apos;s base by reaction wheels with torque and momentum limits (docs/model.md section 12)"
  generationTool="free-floating-servicer 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="AttitudeControl"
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
    <Float64 name="time" valueReference="2147483647" causality="independent" variability="continuous" description="Simulation time (the independent variable of FMI 3.0)"/>
    <Float64 name="kp" valueReference="0" description="Attitude gain per base axis" causality="parameter" variability="fixed" unit="N.m/rad" min="0" start="20 20 20">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="kd" valueReference="3" description="Rate gain per base axis" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" start="60 60 60">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="referenceAttitude" valueReference="6" description="Attitude to hold, quaternion (w, x, y, z), base to inertial, normalized on use" causality="parameter" variability="fixed" start="1 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheel.maxTorque" valueReference="10" description="Torque limit of each wheel axis" causality="parameter" variability="fixed" unit="N.m" min="1e-9" max="1000000" start="1"/>
    <Float64 name="wheel.maxMomentum" valueReference="11" description="Momentum limit of each wheel axis: a saturated wheel takes no torque that would load it further" causality="parameter" variability="fixed" unit="kg.m2/s" min="1e-9" max="1000000" start="12"/>
    <Float64 name="base.orientation" valueReference="12" description="Measured base attitude, quaternion (w, x, y, z), base to inertial (the servicer&apos;s base.orientation)" causality="input" variability="continuous" start="1 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="base.angularVelocity" valueReference="16" description="Measured base angular velocity, inertial frame (the servicer&apos;s base.angularVelocity)" causality="input" variability="continuous" unit="rad/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="actuation.torque" valueReference="19" description="Reaction-wheel torque on the base, base frame: the PD command of the previous step&apos;s sample, limited (one step of computation delay)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="wheel.momentum" valueReference="22" description="Angular momentum stored in the wheels, base frame" causality="output" variability="continuous" initial="calculated" unit="kg.m2/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="attitudeError" valueReference="25" description="Rotation from the reference attitude to the base at the last sample, base frame" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="3"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
      <Output valueReference="19" dependencies=""/>
      <Output valueReference="22" dependencies=""/>
      <Output valueReference="25" dependencies=""/>
      <InitialUnknown valueReference="19" dependencies="0 3 6 10 11" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="22" dependencies="0 3 6 10 11" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="25" dependencies="0 3 6 10 11" dependenciesKind="dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
