<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in the source code. Do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="BaseEmulator"
  guid="{281e38db-473d-faf4-9cd6-7ac7b3f03c21}"
  description="Base emulator of the ground facility (De Stefano et al., Fig. 8): integrates the free-floating base motion of the servicer from its measured joint positions and rates (momentum conservation, same URDF) and models the emulating robot&apos;s delay and tracking bandwidth"
  generationTool="free-floating-servicer 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="BaseEmulator"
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
    <!-- index 1 -->
    <ScalarVariable name="urdf" valueReference="0" description="Robot description of the servicer, relative to the FMU&apos;s resources/ folder (the same file as FreeFloatingServicer&apos;s)" causality="parameter" variability="fixed">
      <String start="servicer.urdf"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="samplePeriod" valueReference="1" description="Sampling period T of the joint measurements and of the base command (use it as the communication step)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.00001" max="1" start="0.001"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="initial.position[1]" valueReference="2" description="Base centre of mass at t = 0, inertial frame (FreeFloatingServicer starts at the origin)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="initial.position[2]" valueReference="3" description="Base centre of mass at t = 0, inertial frame (FreeFloatingServicer starts at the origin)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="initial.position[3]" valueReference="4" description="Base centre of mass at t = 0, inertial frame (FreeFloatingServicer starts at the origin)" causality="parameter" variability="fixed">
      <Real unit="m" min="-1000000" max="1000000" start="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="initial.orientation[1]" valueReference="5" description="Base attitude at t = 0, quaternion (w, x, y, z), normalized on use" causality="parameter" variability="fixed">
      <Real min="-1" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="initial.orientation[2]" valueReference="6" description="Base attitude at t = 0, quaternion (w, x, y, z), normalized on use" causality="parameter" variability="fixed">
      <Real min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="initial.orientation[3]" valueReference="7" description="Base attitude at t = 0, quaternion (w, x, y, z), normalized on use" causality="parameter" variability="fixed">
      <Real min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="initial.orientation[4]" valueReference="8" description="Base attitude at t = 0, quaternion (w, x, y, z), normalized on use" causality="parameter" variability="fixed">
      <Real min="-1" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="tracking.delay" valueReference="9" description="Pure delay of the emulating robot, a whole number of samplePeriod (0 = none)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="tracking.bandwidth" valueReference="10" description="Bandwidth of the emulating robot&apos;s second-order position and attitude tracking (0 = ideal)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" max="10000" start="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="tracking.damping" valueReference="11" description="Damping ratio of the emulating robot&apos;s second-order tracking" causality="parameter" variability="fixed">
      <Real min="0.01" max="10" start="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="q[1]" valueReference="12" description="Measured joint angles of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="q[2]" valueReference="13" description="Measured joint angles of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad" start="0.6"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="q[3]" valueReference="14" description="Measured joint angles of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="q[4]" valueReference="15" description="Measured joint angles of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad" start="-1.2"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="q[5]" valueReference="16" description="Measured joint angles of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="q[6]" valueReference="17" description="Measured joint angles of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad" start="0.6"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="q[7]" valueReference="18" description="Measured joint angles of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="qd[1]" valueReference="19" description="Measured joint rates of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="qd[2]" valueReference="20" description="Measured joint rates of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="qd[3]" valueReference="21" description="Measured joint rates of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="qd[4]" valueReference="22" description="Measured joint rates of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="qd[5]" valueReference="23" description="Measured joint rates of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="qd[6]" valueReference="24" description="Measured joint rates of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="qd[7]" valueReference="25" description="Measured joint rates of the arm (link side), sampled every samplePeriod" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="base.position[1]" valueReference="26" description="Base centre of mass imposed by the emulating robot, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="base.position[2]" valueReference="27" description="Base centre of mass imposed by the emulating robot, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="base.position[3]" valueReference="28" description="Base centre of mass imposed by the emulating robot, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="base.orientation[1]" valueReference="29" description="Base attitude imposed by the emulating robot, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="base.orientation[2]" valueReference="30" description="Base attitude imposed by the emulating robot, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="base.orientation[3]" valueReference="31" description="Base attitude imposed by the emulating robot, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="base.orientation[4]" valueReference="32" description="Base attitude imposed by the emulating robot, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="base.velocity[1]" valueReference="33" description="Base centre-of-mass velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="base.velocity[2]" valueReference="34" description="Base centre-of-mass velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="base.velocity[3]" valueReference="35" description="Base centre-of-mass velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="base.angularVelocity[1]" valueReference="36" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="base.angularVelocity[2]" valueReference="37" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="base.angularVelocity[3]" valueReference="38" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="base.acceleration[1]" valueReference="39" description="Base centre-of-mass acceleration, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="base.acceleration[2]" valueReference="40" description="Base centre-of-mass acceleration, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="base.acceleration[3]" valueReference="41" description="Base centre-of-mass acceleration, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="base.angularAcceleration[1]" valueReference="42" description="Base angular acceleration, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="base.angularAcceleration[2]" valueReference="43" description="Base angular acceleration, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="base.angularAcceleration[3]" valueReference="44" description="Base angular acceleration, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="command.position[1]" valueReference="45" description="Free-floating base centre of mass integrated from the joints (the command, before the robot&apos;s delay and tracking)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="command.position[2]" valueReference="46" description="Free-floating base centre of mass integrated from the joints (the command, before the robot&apos;s delay and tracking)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="command.position[3]" valueReference="47" description="Free-floating base centre of mass integrated from the joints (the command, before the robot&apos;s delay and tracking)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="command.orientation[1]" valueReference="48" description="Free-floating base attitude integrated from the joints, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="command.orientation[2]" valueReference="49" description="Free-floating base attitude integrated from the joints, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="command.orientation[3]" valueReference="50" description="Free-floating base attitude integrated from the joints, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="command.orientation[4]" valueReference="51" description="Free-floating base attitude integrated from the joints, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
