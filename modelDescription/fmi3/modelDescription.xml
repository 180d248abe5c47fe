<?xml version="1.0" encoding="UTF-8"?>
<!-- Generated from the variable table in the source code. Do not edit. -->
<fmiModelDescription
  fmiVersion="3.0"
  modelName="FreeFloatingServicer"
  instantiationToken="{7ddbc2af-61c2-f32b-483d-a728b69131da}"
  description="Free-floating servicer satellite with a 7-dof torque-controlled arm (flexible joints) and a Cartesian impedance controller, after De Stefano et al. (DLR)"
  generationTool="free-floating-servicer 0.1.0"
  variableNamingConvention="structured">
  <CoSimulation
    modelIdentifier="FreeFloatingServicer"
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
  <TypeDefinitions>
    <EnumerationType name="ControllerKind">
      <Item name="externalTorques" value="0"/>
      <Item name="jacobianTranspose" value="1"/>
      <Item name="inverseDynamics" value="2"/>
    </EnumerationType>
    <EnumerationType name="TrajectoryMode">
      <Item name="inputs" value="0"/>
      <Item name="builtIn" value="1"/>
    </EnumerationType>
    <EnumerationType name="IntegratorChoice">
      <Item name="automatic" value="0"/>
      <Item name="rk4" value="1"/>
      <Item name="rk5" value="2"/>
      <Item name="rk4FiveStage" value="3"/>
      <Item name="rk4JointModes" value="4"/>
      <Item name="rk4ExponentialModes" value="5"/>
      <Item name="rosenbrockW" value="6"/>
    </EnumerationType>
    <EnumerationType name="BaseMode">
      <Item name="freeFloating" value="0"/>
      <Item name="prescribed" value="1"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialization, steps, resets, state save and restore"/>
    <Category name="logWarnings" description="Conditions that do not stop the simulation"/>
    <Category name="logErrors" description="Errors: illegal calls, bad arguments, failed steps"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="12" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="2147483647" causality="independent" variability="continuous" description="Simulation time (the independent variable of FMI 3.0)"/>
    <Enumeration name="controller" valueReference="0" description="0: external torques tauCommand; 1: generalized Jacobian transpose (eq. 8-11); 2: inverse-dynamics linearization (eq. 12-16)" causality="parameter" variability="fixed" declaredType="ControllerKind" min="0" max="2" start="1"/>
    <Boolean name="flexibleJoints" valueReference="1" description="Flexible joints (motor inertia, joint stiffness and damping) or rigid joints" causality="parameter" variability="fixed" start="true"/>
    <Enumeration name="trajectory" valueReference="2" description="0: the target comes from the target.* inputs; 1: built-in quintic manoeuvre from the initial flange pose" causality="parameter" variability="fixed" declaredType="TrajectoryMode" min="0" max="1" start="1"/>
    <Float64 name="controlPeriod" valueReference="3" description="Sampling period of the controller (zero-order hold between samples)" causality="parameter" variability="fixed" unit="s" min="0.00001" max="1" start="0.001"/>
    <Float64 name="jt.Kp" valueReference="4" description="Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)" causality="parameter" variability="tunable" min="0" start="1000 1000 1000 200 200 200">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="jt.Kd" valueReference="10" description="Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)" causality="parameter" variability="tunable" min="0" start="25 25 25 4 4 4">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="id.Kp" valueReference="16" description="Inverse-dynamics stiffness per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable" unit="1/s2" min="0" start="40 40 40 40 40 40">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="id.Kd" valueReference="22" description="Inverse-dynamics damping per unit mass (eq. 15; the paper&apos;s table value)" causality="parameter" variability="tunable" unit="1/s" min="0" start="13 13 13 13 13 13">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="id.M" valueReference="28" description="Inverse-dynamics target-acceleration weight M (eq. 15)" causality="parameter" variability="tunable" min="0" start="1 1 1 1 1 1">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="nullSpaceDamping" valueReference="34" description="D_n of the null-space damping torque Gamma = -D_n qd (eq. 8)" causality="parameter" variability="tunable" unit="N.m.s/rad" min="0" start="1"/>
    <Float64 name="joint.stiffness" valueReference="35" description="Joint stiffness K of the flexible joints (assumed values: the paper gives none)" causality="parameter" variability="fixed" unit="N.m/rad" min="1" max="10000000000" start="15000 15000 10000 10000 5000 5000 5000">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="joint.damping" valueReference="42" description="Joint damping D of the flexible joints (assumed values)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" max="1000000" start="15 15 10 10 5 5 5">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="motor.inertia" valueReference="49" description="Motor inertia B of the flexible joints, link side (assumed values)" causality="parameter" variability="fixed" unit="kg.m2" min="1e-6" max="1000" start="0.4 0.4 0.3 0.3 0.1 0.1 0.1">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="q0" valueReference="56" description="Initial joint angles (motors start at the same angles, everything at rest)" causality="parameter" variability="fixed" unit="rad" min="-100" max="100" start="0 0.6 0 -1.2 0 0.6 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="gravity" valueReference="63" description="Uniform gravity in the inertial frame (0 in orbit)" causality="parameter" variability="fixed" unit="m/s2" min="-100" max="100" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Enumeration name="integrator" valueReference="66" description="Plant integration method: 0 automatic (RK4 at 1 ms with rigid joints; with flexible joints RK4 with the joint-mode term at 1 ms, or 6 at 1 ms where that needs a shorter step), 1 RK4 (the reference), 2 RK5, 3 five-stage RK4, 4 RK4 with the fifth-order term of the linearized joint modes, 5 RK4 with their whole exponential and the error guard of integrationTolerance, 6 the linearly implicit Rosenbrock-W method ROS34PW2 on them (docs/model.md section 3)" causality="parameter" variability="fixed" declaredType="IntegratorChoice" min="0" max="6" start="0"/>
    <Float64 name="integrationStep" valueReference="67" description="Integration step, a divisor of controlPeriod into at most 1000 steps; 0 = automatic (1 ms; 0.5 ms for RK4 with flexible joints; shorter with friction on flexible joints: docs/model.md section 7)" causality="parameter" variability="fixed" unit="s" min="0" max="1" start="0"/>
    <Float64 name="maneuver.start" valueReference="68" description="Start time of the built-in manoeuvre" causality="parameter" variability="fixed" unit="s" min="0" max="1000000000" start="1"/>
    <Float64 name="maneuver.duration" valueReference="69" description="Duration of the built-in rest-to-rest quintic manoeuvre" causality="parameter" variability="fixed" unit="s" min="0.001" max="1000000000" start="8"/>
    <Float64 name="maneuver.displacement" valueReference="70" description="Flange displacement of the built-in manoeuvre, inertial frame" causality="parameter" variability="fixed" unit="m" min="-10" max="10" start="0.15 0.1 -0.1">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="maneuver.rotation" valueReference="73" description="Flange rotation of the built-in manoeuvre about the inertial y axis" causality="parameter" variability="fixed" unit="rad" min="-6.283185307179586" max="6.283185307179586" start="0.349"/>
    <Float64 name="friction.coulomb" valueReference="74" description="Coulomb friction level F_c per joint, on the motor (flexible joints) or the joint (rigid), regularized by tanh(v/friction.smoothingVelocity) (docs/model.md section 7)" causality="parameter" variability="fixed" unit="N.m" min="0" max="1000" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="friction.viscous" valueReference="81" description="Viscous friction coefficient F_v per joint, on the motor (flexible joints) or the joint (rigid)" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" max="10000" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="friction.smoothingVelocity" valueReference="88" description="Rate v_s of the tanh regularization of Coulomb friction: F_c tanh(v/v_s); no effect while friction.coulomb = 0" causality="parameter" variability="fixed" unit="rad/s" min="1e-6" max="10" start="0.001"/>
    <Enumeration name="baseMode" valueReference="89" description="0: free-floating base (eq. 1); 1: prescribed base, moved by the baseMotion.* inputs (the ground facility&apos;s emulating robot, second row of eq. 1; docs/model.md section 8)" causality="parameter" variability="fixed" declaredType="BaseMode" min="0" max="1" start="0"/>
    <Float64 name="gravityCompensation" valueReference="90" description="Scale of the gravity torque the Cartesian controllers add, computed by RNEA on the current base attitude: 1 = exact (g* free-floating, g(q) on a prescribed base)" causality="parameter" variability="fixed" min="0" max="2" start="1"/>
    <String name="urdf" valueReference="91" description="Robot description, relative to the FMU&apos;s resources/ folder. The shipped servicer.urdf keeps the paper&apos;s link-4 inertia, which violates the triangle inequality (positive definite, not physically realizable): accepted as documented, a user URDF doing the same gets a warning" causality="parameter" variability="fixed">
      <Start value="servicer.urdf"/>
    </String>
    <Float64 name="target.position" valueReference="92" description="Target flange position, inertial frame (trajectory = 0)" causality="input" variability="continuous" unit="m" start="0.005646424733950392 0 1.6400151357786457">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="target.orientation" valueReference="95" description="Target flange orientation, quaternion (w, x, y, z), normalized on use (trajectory = 0)" causality="input" variability="continuous" start="1 0 5.551115123125783e-17 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="target.velocity" valueReference="99" description="Target flange linear velocity, inertial frame (trajectory = 0)" causality="input" variability="continuous" unit="m/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="target.angularVelocity" valueReference="102" description="Target flange angular velocity, inertial frame (trajectory = 0)" causality="input" variability="continuous" unit="rad/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="target.acceleration" valueReference="105" description="Target flange linear acceleration, inertial frame (trajectory = 0; used by controller 2)" causality="input" variability="continuous" unit="m/s2" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="target.angularAcceleration" valueReference="108" description="Target flange angular acceleration, inertial frame (trajectory = 0; used by controller 2)" causality="input" variability="continuous" unit="rad/s2" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="tauCommand" valueReference="111" description="Motor torque command (controller = 0), sampled every controlPeriod" causality="input" variability="continuous" unit="N.m" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="Fe" valueReference="118" description="External flange wrench [N x3; N.m x3 about the flange origin], inertial frame, sampled on the integration grid" causality="input" variability="continuous" start="0 0 0 0 0 0">
      <Dimension start="6"/>
    </Float64>
    <Float64 name="baseMotion.position" valueReference="124" description="Prescribed base (baseMode = 1): base centre of mass, inertial frame, sampled every controlPeriod" causality="input" variability="continuous" unit="m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="baseMotion.orientation" valueReference="127" description="Prescribed base (baseMode = 1): base attitude, quaternion (w, x, y, z), base to inertial, normalized on use" causality="input" variability="continuous" start="1 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="baseMotion.velocity" valueReference="131" description="Prescribed base (baseMode = 1): base centre-of-mass velocity, inertial frame" causality="input" variability="continuous" unit="m/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="baseMotion.angularVelocity" valueReference="134" description="Prescribed base (baseMode = 1): base angular velocity, inertial frame" causality="input" variability="continuous" unit="rad/s" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="baseMotion.acceleration" valueReference="137" description="Prescribed base (baseMode = 1): base centre-of-mass acceleration, inertial frame, held over the control period" causality="input" variability="continuous" unit="m/s2" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="baseMotion.angularAcceleration" valueReference="140" description="Prescribed base (baseMode = 1): base angular acceleration, inertial frame, held over the control period" causality="input" variability="continuous" unit="rad/s2" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="tau" valueReference="143" description="Commanded motor torque tau_m (held between control samples)" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="tauJoint" valueReference="150" description="Measured joint torque: spring torque K(theta - q), or tau_m with rigid joints" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="q" valueReference="157" description="Joint angles (link side)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="qd" valueReference="164" description="Joint rates (link side)" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="base.position" valueReference="171" description="Base centre of mass, inertial frame" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.orientation" valueReference="174" description="Base attitude, quaternion (w, x, y, z), base to inertial" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="base.velocity" valueReference="178" description="Base centre-of-mass velocity, inertial frame" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base.angularVelocity" valueReference="181" description="Base angular velocity, inertial frame" causality="output" variability="continuous" initial="calculated" unit="rad/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee.position" valueReference="184" description="Flange position, inertial frame" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ee.orientation" valueReference="187" description="Flange orientation, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="error.position" valueReference="191" description="Position error p_c - p_t (eq. 6)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="error.orientation" valueReference="194" description="Orientation error -2 eta e of R_t R_c^T (eq. 5, restoring sign)" causality="output" variability="continuous" initial="calculated" unit="rad">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="momentum.linear" valueReference="197" description="Total linear momentum (with a prescribed base: of the arm and a base of the URDF&apos;s mass moving as prescribed; zero for a faithful emulation)" causality="output" variability="continuous" initial="calculated" unit="kg.m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="momentum.angular" valueReference="200" description="Total angular momentum about the inertial origin" causality="output" variability="continuous" initial="calculated" unit="kg.m2/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="reference.position" valueReference="203" description="Target position actually tracked" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="reference.orientation" valueReference="206" description="Target orientation actually tracked, quaternion (w, x, y, z)" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="singularity.sigmaMin" valueReference="210" description="Smallest singular value of the generalized Jacobian J*: distance to a dynamic singularity" causality="output" variability="continuous" initial="calculated"/>
    <Float64 name="baseWrench.force" valueReference="211" description="Force the arm exerts on its base at the arm mount, arm-mount frame (a force-torque sensor at the mount; docs/model.md section 8)" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="baseWrench.torque" valueReference="214" description="Torque the arm exerts on its base about the arm-mount origin, arm-mount frame" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base0.position" valueReference="217" description="Initial base centre of mass, inertial frame (free-floating base only)" causality="parameter" variability="fixed" unit="m" min="-1000000" max="1000000" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base0.orientation" valueReference="220" description="Initial base attitude, quaternion (w, x, y, z), base to inertial, normalized on use (free-floating base only)" causality="parameter" variability="fixed" min="-1" max="1" start="1 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="base0.velocity" valueReference="224" description="Initial base centre-of-mass velocity, inertial frame (free-floating base only)" causality="parameter" variability="fixed" unit="m/s" min="-1000" max="1000" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="base0.angularVelocity" valueReference="227" description="Initial base angular velocity, inertial frame (free-floating base only)" causality="parameter" variability="fixed" unit="rad/s" min="-100" max="100" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="qd0" valueReference="230" description="Initial joint rates (the motors move with the links; the momentum outputs start from the momentum they give)" causality="parameter" variability="fixed" unit="rad/s" min="-100" max="100" start="0 0 0 0 0 0 0">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="payload.mass" valueReference="237" description="Mass of the target, fixed to the flange once grasped" causality="parameter" variability="fixed" unit="kg" min="1e-6" max="1000000" start="30"/>
    <Float64 name="payload.com" valueReference="238" description="Centre of mass of the target in the grasp frame, which is the flange frame once grasped (TumblingTarget: -graspOffset turned into the grasp frame)" causality="parameter" variability="fixed" unit="m" min="-100" max="100" start="0.5 0 -0.2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="payload.inertia" valueReference="241" description="Inertia of the target about its centre of mass, grasp-frame axes: [Ixx, Iyy, Izz, Ixy, Ixz, Iyz], symmetric positive definite" causality="parameter" variability="fixed" unit="kg.m2" min="-1000000" max="1000000" start="1.2 1.5 0.9 0 0 0">
      <Dimension start="6"/>
    </Float64>
    <Boolean name="torqueSaturation" valueReference="247" description="Clip the motor torque to the URDF&apos;s &lt;limit effort&gt; of each joint that gives one (tauApplied)" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="actuation.force" valueReference="248" description="Force on the base at its centre of mass, base frame (thrusters; free-floating base only), sampled on the integration grid and held in the inertial frame over each integration step" causality="input" variability="continuous" unit="N" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="actuation.torque" valueReference="251" description="Torque on the base, base frame (reaction wheels, thrusters; free-floating base only), sampled like actuation.force" causality="input" variability="continuous" unit="N.m" start="0 0 0">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="grasp" valueReference="254" description="When it turns true the target (payload.*) becomes fixed to the flange, moving as target.velocity and target.angularVelocity say; turning it back to false (a release) is refused" causality="input" variability="discrete" start="false"/>
    <Float64 name="tauApplied" valueReference="255" description="Motor torque applied: tau clipped to the URDF&apos;s effort limits with torqueSaturation, else tau" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="graspWrench.force" valueReference="262" description="Force the flange exerts on the grasped target, flange frame (a wrist force-torque sensor; zero before the grasp)" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="graspWrench.torque" valueReference="265" description="Torque the flange exerts on the grasped target about the flange origin, flange frame" causality="output" variability="continuous" initial="calculated" unit="N.m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="combinedMomentum.linear" valueReference="268" description="Linear momentum of servicer and target: before the grasp the target&apos;s from target.* and payload.* (trajectory = 0; none with the built-in manoeuvre)" causality="output" variability="continuous" initial="calculated" unit="kg.m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="combinedMomentum.angular" valueReference="271" description="Angular momentum of servicer and target about the inertial origin" causality="output" variability="continuous" initial="calculated" unit="kg.m2/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="impact.linear" valueReference="274" description="Impulse the flange gave the target at the grasp, inertial frame: non-zero after the step that took the grasp only" causality="output" variability="continuous" initial="calculated" unit="kg.m/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="impact.angular" valueReference="277" description="Angular impulse the flange gave the target at the grasp, about the flange origin, inertial frame" causality="output" variability="continuous" initial="calculated" unit="kg.m2/s">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="grasped" valueReference="280" description="The target is fixed to the flange (after the step that took the grasp)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="jointTorqueControl" valueReference="281" description="Joint torque control on the motors of flexible joints (the LWR&apos;s inner loop): tau is its command, the motor is shaped to torqueControl.motorInertia and the joint damped by torqueControl.damping (docs/model.md section 3); no effect on rigid joints" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="torqueControl.motorInertia" valueReference="282" description="Shaped motor inertia B_theta of the joint torque controller: the torque feedback gain is motor.inertia / B_theta - 1" causality="parameter" variability="fixed" unit="kg.m2" min="1e-6" max="1000" start="0.08 0.08 0.06 0.06 0.0201 0.0204 0.02">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="torqueControl.damping" valueReference="289" description="Joint damping D_theta that the joint torque controller injects on the motor, against the joint&apos;s relative rate" causality="parameter" variability="fixed" unit="N.m.s/rad" min="0" max="1000000" start="27 33 23.3 23.4 6.01 3.5 5.34">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="centerOfMass" valueReference="296" description="Centre of mass of the system (base, arm, and the target once grasped), inertial frame" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="targetBody.position" valueReference="299" description="Centre of mass of the target, inertial frame: once grasped carried by the flange (the grasp frame is the flange frame); before, at the target.* inputs&apos; pose (trajectory = 0), or on the flange where a grasp would put it (built-in manoeuvre: no target)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="targetBody.orientation" valueReference="302" description="Attitude of the target&apos;s grasp frame, quaternion (w, x, y, z), grasp frame to inertial: the flange&apos;s once grasped, before it as targetBody.position says" causality="output" variability="continuous" initial="calculated">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="integrationTolerance" valueReference="306" description="Error guard of integrator 5: each integration step is cut into up to 8 substeps so that its local error estimate (rad and rad/s on the joints) stays within this; a warning is logged once per episode when 8 cannot hold it; 0 = no guard (docs/model.md section 3)" causality="parameter" variability="fixed" min="0" max="1" start="1e-9"/>
  </ModelVariables>
  <ModelStructure>
      <Output valueReference="143" dependencies="92 95 99 102 105 108 111 118 124 127 131 134 137 140 254" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Output valueReference="150" dependencies="92 95 99 102 105 108 111 118 124 127 131 134 137 140 254" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Output valueReference="157" dependencies=""/>
      <Output valueReference="164" dependencies=""/>
      <Output valueReference="171" dependencies=""/>
      <Output valueReference="174" dependencies=""/>
      <Output valueReference="178" dependencies=""/>
      <Output valueReference="181" dependencies=""/>
      <Output valueReference="184" dependencies=""/>
      <Output valueReference="187" dependencies=""/>
      <Output valueReference="191" dependencies="92 254" dependenciesKind="dependent dependent"/>
      <Output valueReference="194" dependencies="95 254" dependenciesKind="dependent dependent"/>
      <Output valueReference="197" dependencies=""/>
      <Output valueReference="200" dependencies=""/>
      <Output valueReference="203" dependencies="92 254" dependenciesKind="dependent dependent"/>
      <Output valueReference="206" dependencies="95 254" dependenciesKind="dependent dependent"/>
      <Output valueReference="210" dependencies=""/>
      <Output valueReference="211" dependencies="92 95 99 102 105 108 111 118 124 127 131 134 137 140 254" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Output valueReference="214" dependencies="92 95 99 102 105 108 111 118 124 127 131 134 137 140 254" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Output valueReference="255" dependencies="92 95 99 102 105 108 111 118 124 127 131 134 137 140 254" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Output valueReference="262" dependencies="92 95 99 102 105 108 111 118 124 127 131 134 137 140 254" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Output valueReference="265" dependencies="92 95 99 102 105 108 111 118 124 127 131 134 137 140 254" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Output valueReference="268" dependencies="92 95 99 102" dependenciesKind="dependent dependent dependent dependent"/>
      <Output valueReference="271" dependencies="92 95 99 102" dependenciesKind="dependent dependent dependent dependent"/>
      <Output valueReference="274" dependencies=""/>
      <Output valueReference="277" dependencies=""/>
      <Output valueReference="280" dependencies=""/>
      <Output valueReference="296" dependencies=""/>
      <Output valueReference="299" dependencies="92 95" dependenciesKind="dependent dependent"/>
      <Output valueReference="302" dependencies="95" dependenciesKind="dependent"/>
      <InitialUnknown valueReference="143" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 105 108 111 118 124 127 131 134 137 140 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="150" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 105 108 111 118 124 127 131 134 137 140 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="157" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="164" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="171" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="174" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="178" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="181" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="184" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="187" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="191" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="194" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 95 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="197" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="200" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="203" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="206" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 95 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="210" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="211" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 105 108 111 118 124 127 131 134 137 140 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="214" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 105 108 111 118 124 127 131 134 137 140 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="255" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 105 108 111 118 124 127 131 134 137 140 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="262" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 105 108 111 118 124 127 131 134 137 140 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="265" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 105 108 111 118 124 127 131 134 137 140 217 220 224 227 230 237 238 241 247 254 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="268" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="271" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 99 102 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="274" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="277" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="280" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="296" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="299" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 92 95 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <InitialUnknown valueReference="302" dependencies="0 1 2 3 4 10 16 22 28 34 35 42 49 56 63 66 67 68 69 70 73 74 81 88 89 90 91 95 217 220 224 227 230 237 238 241 247 281 282 289 306" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
