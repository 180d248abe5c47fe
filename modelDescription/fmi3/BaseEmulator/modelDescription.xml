<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in the source code. Do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="BaseEmulator"
  instantiationToken="{ab7c9632-f38b-c78b-abdb-078854352b14}"
  description="Base emulator of the ground facility (De Stefano et al., Fig. 8): integrates the free-floating base motion of the servicer from its measured joint positions and rates (momentum conservation, same URDF) and models the emulating robot&apos;s delay and tracking bandwidth"
  generationTool="free-floating-servicer 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="BaseEmulator"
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
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps, resets, state save and restore"/>
    <Category name="logWarnings" description="Conditions that do not stop the simulation"/>
    <Category name="logErrors" description="Errors: illegal calls, bad arguments, failed steps"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="12" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="2147483647" causality="independent" variability="continuous" description="Simulation time (the independent variable of FMI 3.0)"/>
    <String name="urdf" valueReference="0" description="Robot description of the servicer, relative to the FMU&apos;s resources/ folder (the same file as FreeFloatingServicer&apos;s)" causality="parameter" variability="fixed">
      <Start value="servicer.urdf"/>
    </String>
    <Float64 name="samplePeriod" valueReference="1" description="Sampling period T of the joint measurements and of the base command (use it as the communication step)" causality="parameter" variability="fixed" unit="s" min="0.00001" max="1" start="0.001"/>
    <Float64 name="initial.position" valueReference="2" description="Base centre of mass at t = 0, inertial frame (FreeFloatingServicer starts at the origin)" causality="parameter" variability="fixed" unit="m" min="-1000000" max="1000000" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="initial.orientation" valueReference="5" description="Base attitude at t = 0, quaternion (w, x, y, z), normalized on use" causality="parameter" variability="fixed" min="-1" max="1" start="1 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="tracking.delay" valueReference="9" description="Pure delay of the emulating robot, a whole number of samplePeriod (0 = none)" causality="parameter" variability="fixed" unit="s" min="0" max="1" start="0"/>
    <Float64 name="tracking.bandwidth" valueReference="10" description="Bandwidth of the emulating robot&apos;s second-order position and attitude tracking (0 = ideal)" causality="parameter" variability="fixed" unit="Hz" min="0" max="10000" start="0"/>
    <Float64 name="tracking.damping" valueReference="11" description="Damping ratio of the emulating robot&apos;s second-order tracking" causality="parameter" variability="fixed" min="0.01" max="10" start="1"/>
    <Float64 name="q" valueReference="12" description="Measured joint angles of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous" unit="rad" start="0 0.6 0 -1.2 0 0.6 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="qd" valueReference="19" description="Measured joint rates of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous" unit="rad/s" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="base.position" valueReference="26" description="Base centre of mass imposed by the emulating robot, inertial frame" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.orientation" valueReference="29" description="Base attitude imposed by the emulating robot, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="base.velocity" valueReference="33" description="Base centre-of-mass velocity, inertial frame" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.angularVelocity" valueReference="36" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.acceleration" valueReference="39" description="Base centre-of-mass acceleration, inertial frame" causality="output" variability="continuous" initial="calculated" unit="m/s2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.angularAcceleration" valueReference="42" description="Base angular acceleration, inertial frame" causality="output" variability="continuous" initial="calculated" unit="rad/s2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="command.position" valueReference="45" description="Free-floating base centre of mass integrated from the joints (the command, before the robot&apos;s delay and tracking)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="command.orientation" valueReference="48" description="Free-floating base attitude integrated from the joints, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
      <Output valueReference="26" dependencies=""/>
      <Output valueReference="29" dependencies=""/>
      <Output valueReference="33" dependencies=""/>
      <Output valueReference="36" dependencies=""/>
      <Output valueReference="39" dependencies=""/>
      <Output valueReference="42" dependencies=""/>
      <Output valueReference="45" dependencies=""/>
      <Output valueReference="48" dependencies=""/>
      <InitialUnknown valueReference="26" dependencies="0 1 2 5 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="29" dependencies="0 1 2 5 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="33" dependencies="0 1 2 5 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="36" dependencies="0 1 2 5 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="39" dependencies="0 1 2 5 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="42" dependencies="0 1 2 5 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="45" dependencies="0 1 2 5 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="48" dependencies="0 1 2 5 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
