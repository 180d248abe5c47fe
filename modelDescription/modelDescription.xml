<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in the source code. Do not edit. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="FreeFloatingServicer"
  guid="{3f4c9d2e-8178-6263-d204-4d1b3c541858}"
  description="Free-floating servicer satellite with a 7-dof torque-controlled arm (flexible joints) and a Cartesian impedance controller, after De Stefano et al. (DLR)"
  generationTool="free-floating-servicer 0.1.0"
  variableNamingConvention="structured"
  numberOfEventIndicators="0">
  <CoSimulation
    modelIdentifier="FreeFloatingServicer"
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
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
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
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg.m/s">
      <BaseUnit kg="1" m="1" s="-1"/>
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
  <DefaultExperiment startTime="0" stopTime="12" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="controller" valueReference="0" description="0: external torques tauCommand; 1: generalized Jacobian transpose (eq. 8-11); 2: inverse-dynamics linearization (eq. 12-16)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="flexibleJoints" valueReference="1" description="Flexible joints (motor inertia, joint stiffness and damping) or rigid joints" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="trajectory" valueReference="2" description="0: the target comes from the target.* inputs; 1: built-in quintic manoeuvre from the initial flange pose" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="1"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="controlPeriod" valueReference="3" description="Sampling period of the controller (zero-order hold between samples)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.00001" max="1" start="0.001"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="jt.Kp[1]" valueReference="4" description="Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="1000"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="jt.Kp[2]" valueReference="5" description="Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="1000"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="jt.Kp[3]" valueReference="6" description="Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="1000"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="jt.Kp[4]" valueReference="7" description="Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="200"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="jt.Kp[5]" valueReference="8" description="Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="200"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="jt.Kp[6]" valueReference="9" description="Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="200"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="jt.Kd[1]" valueReference="10" description="Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="25"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="jt.Kd[2]" valueReference="11" description="Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="25"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="jt.Kd[3]" valueReference="12" description="Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="25"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="jt.Kd[4]" valueReference="13" description="Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="4"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="jt.Kd[5]" valueReference="14" description="Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="4"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="jt.Kd[6]" valueReference="15" description="Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)" causality="parameter" variability="tunable">
      <Real min="0" start="4"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="id.Kp[1]" valueReference="16" description="Inverse-dynamics stiffness per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" start="40"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="id.Kp[2]" valueReference="17" description="Inverse-dynamics stiffness per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" start="40"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="id.Kp[3]" valueReference="18" description="Inverse-dynamics stiffness per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" start="40"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="id.Kp[4]" valueReference="19" description="Inverse-dynamics stiffness per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" start="40"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="id.Kp[5]" valueReference="20" description="Inverse-dynamics stiffness per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" start="40"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="id.Kp[6]" valueReference="21" description="Inverse-dynamics stiffness per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s2" min="0" start="40"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="id.Kd[1]" valueReference="22" description="Inverse-dynamics damping per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" start="13"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="id.Kd[2]" valueReference="23" description="Inverse-dynamics damping per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" start="13"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="id.Kd[3]" valueReference="24" description="Inverse-dynamics damping per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" start="13"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="id.Kd[4]" valueReference="25" description="Inverse-dynamics damping per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" start="13"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="id.Kd[5]" valueReference="26" description="Inverse-dynamics damping per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" start="13"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="id.Kd[6]" valueReference="27" description="Inverse-dynamics damping per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable">
      <Real unit="1/s" min="0" start="13"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="id.M[1]" valueReference="28" description="Inverse-dynamics target-acceleration weight M (eq. 15)" causality="parameter" variability="tunable">
      <Real min="0" start="1"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="id.M[2]" valueReference="29" description="Inverse-dynamics target-acceleration weight M (eq. 15)" causality="parameter" variability="tunable">
      <Real min="0" start="1"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="id.M[3]" valueReference="30" description="Inverse-dynamics target-acceleration weight M (eq. 15)" causality="parameter" variability="tunable">
      <Real min="0" start="1"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="id.M[4]" valueReference="31" description="Inverse-dynamics target-acceleration weight M (eq. 15)" causality="parameter" variability="tunable">
      <Real min="0" start="1"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="id.M[5]" valueReference="32" description="Inverse-dynamics target-acceleration weight M (eq. 15)" causality="parameter" variability="tunable">
      <Real min="0" start="1"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="id.M[6]" valueReference="33" description="Inverse-dynamics target-acceleration weight M (eq. 15)" causality="parameter" variability="tunable">
      <Real min="0" start="1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="nullSpaceDamping" valueReference="34" description="D_n of the null-space damping torque Gamma = -D_n qd (eq. 8)" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0" start="1"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="joint.stiffness[1]" valueReference="35" description="Joint stiffness K of the flexible joints (assumed values: the paper gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="10000000000" start="15000"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="joint.stiffness[2]" valueReference="36" description="Joint stiffness K of the flexible joints (assumed values: the paper gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="10000000000" start="15000"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="joint.stiffness[3]" valueReference="37" description="Joint stiffness K of the flexible joints (assumed values: the paper gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="10000000000" start="10000"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="joint.stiffness[4]" valueReference="38" description="Joint stiffness K of the flexible joints (assumed values: the paper gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="10000000000" start="10000"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="joint.stiffness[5]" valueReference="39" description="Joint stiffness K of the flexible joints (assumed values: the paper gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="10000000000" start="5000"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="joint.stiffness[6]" valueReference="40" description="Joint stiffness K of the flexible joints (assumed values: the paper gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="10000000000" start="5000"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="joint.stiffness[7]" valueReference="41" description="Joint stiffness K of the flexible joints (assumed values: the paper gives none)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" min="1" max="10000000000" start="5000"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="joint.damping[1]" valueReference="42" description="Joint damping D of the flexible joints (assumed values)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="15"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="joint.damping[2]" valueReference="43" description="Joint damping D of the flexible joints (assumed values)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="15"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="joint.damping[3]" valueReference="44" description="Joint damping D of the flexible joints (assumed values)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="10"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="joint.damping[4]" valueReference="45" description="Joint damping D of the flexible joints (assumed values)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="10"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="joint.damping[5]" valueReference="46" description="Joint damping D of the flexible joints (assumed values)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="joint.damping[6]" valueReference="47" description="Joint damping D of the flexible joints (assumed values)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="joint.damping[7]" valueReference="48" description="Joint damping D of the flexible joints (assumed values)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="5"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="motor.inertia[1]" valueReference="49" description="Motor inertia B of the flexible joints, link side (assumed values)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-6" max="1000" start="0.4"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="motor.inertia[2]" valueReference="50" description="Motor inertia B of the flexible joints, link side (assumed values)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-6" max="1000" start="0.4"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="motor.inertia[3]" valueReference="51" description="Motor inertia B of the flexible joints, link side (assumed values)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-6" max="1000" start="0.3"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="motor.inertia[4]" valueReference="52" description="Motor inertia B of the flexible joints, link side (assumed values)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-6" max="1000" start="0.3"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="motor.inertia[5]" valueReference="53" description="Motor inertia B of the flexible joints, link side (assumed values)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-6" max="1000" start="0.1"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="motor.inertia[6]" valueReference="54" description="Motor inertia B of the flexible joints, link side (assumed values)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-6" max="1000" start="0.1"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="motor.inertia[7]" valueReference="55" description="Motor inertia B of the flexible joints, link side (assumed values)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1e-6" max="1000" start="0.1"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="q0[1]" valueReference="56" description="Initial joint angles (motors start at the same angles, everything at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="q0[2]" valueReference="57" description="Initial joint angles (motors start at the same angles, everything at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-100" max="100" start="0.6"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="q0[3]" valueReference="58" description="Initial joint angles (motors start at the same angles, everything at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="q0[4]" valueReference="59" description="Initial joint angles (motors start at the same angles, everything at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-100" max="100" start="-1.2"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="q0[5]" valueReference="60" description="Initial joint angles (motors start at the same angles, everything at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="q0[6]" valueReference="61" description="Initial joint angles (motors start at the same angles, everything at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-100" max="100" start="0.6"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="q0[7]" valueReference="62" description="Initial joint angles (motors start at the same angles, everything at rest)" causality="parameter" variability="fixed">
      <Real unit="rad" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="gravity[1]" valueReference="63" description="Uniform gravity in the inertial frame (0 in orbit)" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="gravity[2]" valueReference="64" description="Uniform gravity in the inertial frame (0 in orbit)" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="gravity[3]" valueReference="65" description="Uniform gravity in the inertial frame (0 in orbit)" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="integrator" valueReference="66" description="Plant integration method: 0 automatic (RK4 at 1 ms with rigid joints or controller 1, else RK5 at 1 ms), 1 RK4 (the reference), 2 RK5" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="integrationStep" valueReference="67" description="Integration step, a divisor of controlPeriod into at most 1000 steps; 0 = automatic (1 ms; 0.5 ms for RK4 with flexible joints and controller 0 or 2)" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="maneuver.start" valueReference="68" description="Start time of the built-in manoeuvre" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1000000000" start="1"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="maneuver.duration" valueReference="69" description="Duration of the built-in rest-to-rest quintic manoeuvre" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="1000000000" start="8"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="maneuver.displacement[1]" valueReference="70" description="Flange displacement of the built-in manoeuvre, inertial frame" causality="parameter" variability="fixed">
      <Real unit="m" min="-10" max="10" start="0.15"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="maneuver.displacement[2]" valueReference="71" description="Flange displacement of the built-in manoeuvre, inertial frame" causality="parameter" variability="fixed">
      <Real unit="m" min="-10" max="10" start="0.1"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="maneuver.displacement[3]" valueReference="72" description="Flange displacement of the built-in manoeuvre, inertial frame" causality="parameter" variability="fixed">
      <Real unit="m" min="-10" max="10" start="-0.1"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="maneuver.rotation" valueReference="73" description="Flange rotation of the built-in manoeuvre about the inertial y axis" causality="parameter" variability="fixed">
      <Real unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.349"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="urdf" valueReference="74" description="Robot description, relative to the FMU&apos;s resources/ folder. The shipped servicer.urdf keeps the paper&apos;s link-4 inertia, which violates the triangle inequality (positive definite, not physically realizable): accepted as documented, a user URDF doing the same gets a warning" causality="parameter" variability="fixed">
      <String start="servicer.urdf"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="target.position[1]" valueReference="75" description="Target flange position, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0.005646424733950392"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="target.position[2]" valueReference="76" description="Target flange position, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="target.position[3]" valueReference="77" description="Target flange position, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="m" start="1.6400151357786457"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="target.orientation[1]" valueReference="78" description="Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="target.orientation[2]" valueReference="79" description="Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="target.orientation[3]" valueReference="80" description="Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)" causality="input" variability="continuous">
      <Real start="5.551115123125783e-17"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="target.orientation[4]" valueReference="81" description="Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="target.velocity[1]" valueReference="82" description="Target flange linear velocity, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="target.velocity[2]" valueReference="83" description="Target flange linear velocity, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="target.velocity[3]" valueReference="84" description="Target flange linear velocity, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="target.angularVelocity[1]" valueReference="85" description="Target flange angular velocity, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="target.angularVelocity[2]" valueReference="86" description="Target flange angular velocity, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="target.angularVelocity[3]" valueReference="87" description="Target flange angular velocity, inertial frame (trajectory = 0)" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="target.acceleration[1]" valueReference="88" description="Target flange linear acceleration, inertial frame (trajectory = 0; used by controller 2)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="target.acceleration[2]" valueReference="89" description="Target flange linear acceleration, inertial frame (trajectory = 0; used by controller 2)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="target.acceleration[3]" valueReference="90" description="Target flange linear acceleration, inertial frame (trajectory = 0; used by controller 2)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="target.angularAcceleration[1]" valueReference="91" description="Target flange angular acceleration, inertial frame (trajectory = 0; used by controller 2)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="target.angularAcceleration[2]" valueReference="92" description="Target flange angular acceleration, inertial frame (trajectory = 0; used by controller 2)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="target.angularAcceleration[3]" valueReference="93" description="Target flange angular acceleration, inertial frame (trajectory = 0; used by controller 2)" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="tauCommand[1]" valueReference="94" description="Motor torque command (controller = 0), sampled every controlPeriod" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="tauCommand[2]" valueReference="95" description="Motor torque command (controller = 0), sampled every controlPeriod" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="tauCommand[3]" valueReference="96" description="Motor torque command (controller = 0), sampled every controlPeriod" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="tauCommand[4]" valueReference="97" description="Motor torque command (controller = 0), sampled every controlPeriod" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="tauCommand[5]" valueReference="98" description="Motor torque command (controller = 0), sampled every controlPeriod" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="tauCommand[6]" valueReference="99" description="Motor torque command (controller = 0), sampled every controlPeriod" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="tauCommand[7]" valueReference="100" description="Motor torque command (controller = 0), sampled every controlPeriod" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="Fe[1]" valueReference="101" description="External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="Fe[2]" valueReference="102" description="External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="Fe[3]" valueReference="103" description="External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="Fe[4]" valueReference="104" description="External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="Fe[5]" valueReference="105" description="External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="Fe[6]" valueReference="106" description="External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="tau[1]" valueReference="107" description="Commanded motor torque tau_m (held between control samples)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="tau[2]" valueReference="108" description="Commanded motor torque tau_m (held between control samples)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="tau[3]" valueReference="109" description="Commanded motor torque tau_m (held between control samples)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="tau[4]" valueReference="110" description="Commanded motor torque tau_m (held between control samples)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="tau[5]" valueReference="111" description="Commanded motor torque tau_m (held between control samples)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="tau[6]" valueReference="112" description="Commanded motor torque tau_m (held between control samples)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="tau[7]" valueReference="113" description="Commanded motor torque tau_m (held between control samples)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="tauJoint[1]" valueReference="114" description="Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="tauJoint[2]" valueReference="115" description="Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="tauJoint[3]" valueReference="116" description="Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="tauJoint[4]" valueReference="117" description="Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="tauJoint[5]" valueReference="118" description="Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="tauJoint[6]" valueReference="119" description="Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="tauJoint[7]" valueReference="120" description="Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="q[1]" valueReference="121" description="Joint angles (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="q[2]" valueReference="122" description="Joint angles (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="q[3]" valueReference="123" description="Joint angles (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="q[4]" valueReference="124" description="Joint angles (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="q[5]" valueReference="125" description="Joint angles (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="q[6]" valueReference="126" description="Joint angles (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="q[7]" valueReference="127" description="Joint angles (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="qd[1]" valueReference="128" description="Joint rates (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="qd[2]" valueReference="129" description="Joint rates (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="qd[3]" valueReference="130" description="Joint rates (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="qd[4]" valueReference="131" description="Joint rates (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="qd[5]" valueReference="132" description="Joint rates (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="qd[6]" valueReference="133" description="Joint rates (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="qd[7]" valueReference="134" description="Joint rates (link side)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="base.position[1]" valueReference="135" description="Base centre of mass, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="base.position[2]" valueReference="136" description="Base centre of mass, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="base.position[3]" valueReference="137" description="Base centre of mass, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="base.orientation[1]" valueReference="138" description="Base attitude, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="base.orientation[2]" valueReference="139" description="Base attitude, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="base.orientation[3]" valueReference="140" description="Base attitude, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="base.orientation[4]" valueReference="141" description="Base attitude, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="base.velocity[1]" valueReference="142" description="Base centre-of-mass velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="base.velocity[2]" valueReference="143" description="Base centre-of-mass velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="base.velocity[3]" valueReference="144" description="Base centre-of-mass velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="base.angularVelocity[1]" valueReference="145" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="base.angularVelocity[2]" valueReference="146" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="base.angularVelocity[3]" valueReference="147" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="ee.position[1]" valueReference="148" description="Flange position, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="ee.position[2]" valueReference="149" description="Flange position, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="ee.position[3]" valueReference="150" description="Flange position, inertial frame" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="ee.orientation[1]" valueReference="151" description="Flange orientation, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="ee.orientation[2]" valueReference="152" description="Flange orientation, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="ee.orientation[3]" valueReference="153" description="Flange orientation, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="ee.orientation[4]" valueReference="154" description="Flange orientation, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="error.position[1]" valueReference="155" description="Position error p_c - p_t (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="error.position[2]" valueReference="156" description="Position error p_c - p_t (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="error.position[3]" valueReference="157" description="Position error p_c - p_t (eq. 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="error.orientation[1]" valueReference="158" description="Orientation error -2 eta e of R_t R_c^T (eq. 5, restoring sign)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="error.orientation[2]" valueReference="159" description="Orientation error -2 eta e of R_t R_c^T (eq. 5, restoring sign)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="error.orientation[3]" valueReference="160" description="Orientation error -2 eta e of R_t R_c^T (eq. 5, restoring sign)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="momentum.linear[1]" valueReference="161" description="Total linear momentum" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="momentum.linear[2]" valueReference="162" description="Total linear momentum" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="momentum.linear[3]" valueReference="163" description="Total linear momentum" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="momentum.angular[1]" valueReference="164" description="Total angular momentum about the inertial origin" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="momentum.angular[2]" valueReference="165" description="Total angular momentum about the inertial origin" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="momentum.angular[3]" valueReference="166" description="Total angular momentum about the inertial origin" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="reference.position[1]" valueReference="167" description="Target position actually tracked" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="reference.position[2]" valueReference="168" description="Target position actually tracked" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="reference.position[3]" valueReference="169" description="Target position actually tracked" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="reference.orientation[1]" valueReference="170" description="Target orientation actually tracked, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="reference.orientation[2]" valueReference="171" description="Target orientation actually tracked, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="reference.orientation[3]" valueReference="172" description="Target orientation actually tracked, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="reference.orientation[4]" valueReference="173" description="Target orientation actually tracked, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="singularity.sigmaMin" valueReference="174" description="Smallest singular value of the generalized Jacobian J*: distance to a dynamic singularity" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="108" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies="76 77 78" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="157" dependencies="76 77 78" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="158" dependencies="76 77 78" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="159" dependencies="79 80 81 82" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="79 80 81 82" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="79 80 81 82" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies="76 77 78" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="169" dependencies="76 77 78" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="170" dependencies="76 77 78" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="171" dependencies="79 80 81 82" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="79 80 81 82" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="79 80 81 82" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="79 80 81 82" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="156" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="157" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="158" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="159" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="160" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="163" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="164" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 79 80 81 82" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
