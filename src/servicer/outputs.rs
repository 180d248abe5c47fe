//! The outputs of the closed loop at the current time (`docs/model.md` §5).

use nalgebra::{Matrix3, UnitQuaternion, Vector3, Vector6};

use super::{GridStart, Servicer, TrajectoryMode, TARGET_INPUTS};
use crate::control::{pose_error, sigma_min};
use crate::dynamics::motion::Motion;
use crate::error::{Error, Result};
use crate::plant::prescribed_base::plant_mount_wrench;
use crate::plant::{Kinematics, PlantInput, PlantState, StepStart};
use crate::robot::{Matrix6xJ, Payload, VectorJ, VectorV, NJ};
use crate::spatial::{spatial, SpatialInertia};

/// Outputs at the current time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// Commanded motor torque τ_m (held; at a pending control instant, the sample the current
    /// inputs give).
    pub tau: VectorJ,
    /// Measured joint torque: spring torque K(θ − q) when flexible, τ_m when rigid.
    pub tau_joint: VectorJ,
    pub q: VectorJ,
    pub qd: VectorJ,
    pub base_position: Vector3<f64>,
    pub base_orientation: UnitQuaternion<f64>,
    pub base_velocity: Vector3<f64>,
    pub base_angular_velocity: Vector3<f64>,
    pub ee_position: Vector3<f64>,
    pub ee_orientation: UnitQuaternion<f64>,
    /// Δp = p_c − p_t against the reference at the current time.
    pub error_position: Vector3<f64>,
    /// Δφ = −2ηê against the reference at the current time.
    pub error_orientation: Vector3<f64>,
    pub momentum_linear: Vector3<f64>,
    /// About the inertial origin.
    pub momentum_angular: Vector3<f64>,
    pub reference_position: Vector3<f64>,
    pub reference_orientation: UnitQuaternion<f64>,
    /// J* at this state; its smallest singular value σ_min, the output
    /// `singularity.sigmaMin`, is computed when asked for ([`Outputs::sigma_min`]: a 6×6
    /// symmetric eigenproblem, as much work as a sixth of a control period, that an importer
    /// not reading it does not pay).
    pub j_star: Matrix6xJ,
    /// Wrench the arm exerts on its base at the arm mount, [force; torque about the mount
    /// origin] in the arm-mount frame (`docs/model.md` §8).
    pub base_wrench: nalgebra::Vector6<f64>,
    /// The motor torque applied: `tau` clipped to the effort limits with `torqueSaturation`.
    pub tau_applied: VectorJ,
    /// The target is fixed to the flange (`docs/model.md` §11).
    pub grasped: bool,
    /// The wrench the flange exerts on the grasped payload, [force; torque about the flange
    /// origin] in the flange frame (zero before the grasp).
    pub grasp_wrench: Vector6<f64>,
    /// Momentum of servicer and target [P; L about the inertial origin]: before the grasp the
    /// target's from the `target.*` inputs and the payload parameters.
    pub combined_momentum: Vector6<f64>,
    /// The grasp's impulse on the target in the last step ([N·s; N·m·s about the flange
    /// origin], inertial), zero in any other step.
    pub impulse: Vector6<f64>,
    /// The system's centre of mass (m, inertial): base and arm, and the target once grasped.
    pub center_of_mass: Vector3<f64>,
    /// The target's centre of mass (m, inertial) and its grasp frame's attitude: once grasped,
    /// carried by the flange (the grasp frame is the flange frame); before, at the pose of the
    /// `target.*` inputs (`trajectory = 0`), or on the flange as a grasp now would put it (the
    /// built-in manoeuvre has no target).
    pub target_body_position: Vector3<f64>,
    pub target_body_orientation: UnitQuaternion<f64>,
}

/// The loop's output quantities, in the order the FMU declares them. Each is declared here once:
/// its length, its values ([`Outputs::get`]) and its finiteness check ([`Outputs::is_finite`])
/// follow from the variant, and the FMU's row names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Output {
    MotorTorque,
    JointTorque,
    JointAngles,
    JointRates,
    BasePosition,
    BaseOrientation,
    BaseVelocity,
    BaseAngularVelocity,
    FlangePosition,
    FlangeOrientation,
    PositionError,
    OrientationError,
    LinearMomentum,
    AngularMomentum,
    ReferencePosition,
    ReferenceOrientation,
    SigmaMin,
    MountForce,
    MountTorque,
    AppliedTorque,
    GraspForce,
    GraspTorque,
    CombinedLinearMomentum,
    CombinedAngularMomentum,
    ImpulseLinear,
    ImpulseAngular,
    CenterOfMass,
    TargetBodyPosition,
    TargetBodyOrientation,
}

impl Output {
    pub const ALL: [Output; 29] = [
        Output::MotorTorque,
        Output::JointTorque,
        Output::JointAngles,
        Output::JointRates,
        Output::BasePosition,
        Output::BaseOrientation,
        Output::BaseVelocity,
        Output::BaseAngularVelocity,
        Output::FlangePosition,
        Output::FlangeOrientation,
        Output::PositionError,
        Output::OrientationError,
        Output::LinearMomentum,
        Output::AngularMomentum,
        Output::ReferencePosition,
        Output::ReferenceOrientation,
        Output::SigmaMin,
        Output::MountForce,
        Output::MountTorque,
        Output::AppliedTorque,
        Output::GraspForce,
        Output::GraspTorque,
        Output::CombinedLinearMomentum,
        Output::CombinedAngularMomentum,
        Output::ImpulseLinear,
        Output::ImpulseAngular,
        Output::CenterOfMass,
        Output::TargetBodyPosition,
        Output::TargetBodyOrientation,
    ];

    /// Number of elements (quaternions as w, x, y, z).
    #[allow(clippy::len_without_is_empty)] // a quantity's element count: never empty
    pub fn len(self) -> usize {
        match self {
            Output::MotorTorque
            | Output::JointTorque
            | Output::JointAngles
            | Output::JointRates
            | Output::AppliedTorque => NJ,
            Output::BaseOrientation
            | Output::FlangeOrientation
            | Output::ReferenceOrientation
            | Output::TargetBodyOrientation => 4,
            Output::SigmaMin => 1,
            Output::BasePosition
            | Output::BaseVelocity
            | Output::BaseAngularVelocity
            | Output::FlangePosition
            | Output::PositionError
            | Output::OrientationError
            | Output::LinearMomentum
            | Output::AngularMomentum
            | Output::ReferencePosition
            | Output::MountForce
            | Output::MountTorque
            | Output::GraspForce
            | Output::GraspTorque
            | Output::CombinedLinearMomentum
            | Output::CombinedAngularMomentum
            | Output::ImpulseLinear
            | Output::ImpulseAngular
            | Output::CenterOfMass
            | Output::TargetBodyPosition => 3,
        }
    }
}

/// An output in the model's words (errors name it so; the FMU names its variable).
impl crate::error::Quantity for Output {
    fn words(&self) -> &'static str {
        match self {
            Output::MotorTorque => "the commanded motor torque",
            Output::JointTorque => "the measured joint torque",
            Output::JointAngles => "the joint angles",
            Output::JointRates => "the joint rates",
            Output::BasePosition => "the base position",
            Output::BaseOrientation => "the base attitude",
            Output::BaseVelocity => "the base velocity",
            Output::BaseAngularVelocity => "the base angular velocity",
            Output::FlangePosition => "the flange position",
            Output::FlangeOrientation => "the flange orientation",
            Output::PositionError => "the position error",
            Output::OrientationError => "the orientation error",
            Output::LinearMomentum => "the linear momentum",
            Output::AngularMomentum => "the angular momentum",
            Output::ReferencePosition => "the reference position",
            Output::ReferenceOrientation => "the reference orientation",
            Output::SigmaMin => "the smallest singular value of J*",
            Output::MountForce => "the force at the arm mount",
            Output::MountTorque => "the torque at the arm mount",
            Output::AppliedTorque => "the applied motor torque",
            Output::GraspForce => "the grasp force",
            Output::GraspTorque => "the grasp torque",
            Output::CombinedLinearMomentum => "the combined linear momentum",
            Output::CombinedAngularMomentum => "the combined angular momentum",
            Output::ImpulseLinear => "the grasp impulse",
            Output::ImpulseAngular => "the grasp angular impulse",
            Output::CenterOfMass => "the system's centre of mass",
            Output::TargetBodyPosition => "the target's centre of mass",
            Output::TargetBodyOrientation => "the target's attitude",
        }
    }

    fn to_static(&self) -> &'static dyn crate::error::Quantity {
        static ALL: [Output; 29] = Output::ALL;
        &ALL[*self as usize]
    }
}

fn wxyz(r: &UnitQuaternion<f64>) -> [f64; 4] {
    [r.w, r.i, r.j, r.k]
}

impl Outputs {
    /// σ_min(J*), the output [`Output::SigmaMin`]: the distance to a dynamic singularity.
    pub fn sigma_min(&self) -> f64 {
        sigma_min(&self.j_star)
    }

    /// Element `i` of `output`.
    pub fn get(&self, output: Output, i: usize) -> f64 {
        match output {
            Output::MotorTorque => self.tau[i],
            Output::JointTorque => self.tau_joint[i],
            Output::JointAngles => self.q[i],
            Output::JointRates => self.qd[i],
            Output::BasePosition => self.base_position[i],
            Output::BaseOrientation => wxyz(&self.base_orientation)[i],
            Output::BaseVelocity => self.base_velocity[i],
            Output::BaseAngularVelocity => self.base_angular_velocity[i],
            Output::FlangePosition => self.ee_position[i],
            Output::FlangeOrientation => wxyz(&self.ee_orientation)[i],
            Output::PositionError => self.error_position[i],
            Output::OrientationError => self.error_orientation[i],
            Output::LinearMomentum => self.momentum_linear[i],
            Output::AngularMomentum => self.momentum_angular[i],
            Output::ReferencePosition => self.reference_position[i],
            Output::ReferenceOrientation => wxyz(&self.reference_orientation)[i],
            Output::SigmaMin => self.sigma_min(),
            Output::MountForce => self.base_wrench[i],
            Output::MountTorque => self.base_wrench[3 + i],
            Output::AppliedTorque => self.tau_applied[i],
            Output::GraspForce => self.grasp_wrench[i],
            Output::GraspTorque => self.grasp_wrench[3 + i],
            Output::CombinedLinearMomentum => self.combined_momentum[i],
            Output::CombinedAngularMomentum => self.combined_momentum[3 + i],
            Output::ImpulseLinear => self.impulse[i],
            Output::ImpulseAngular => self.impulse[3 + i],
            Output::CenterOfMass => self.center_of_mass[i],
            Output::TargetBodyPosition => self.target_body_position[i],
            Output::TargetBodyOrientation => wxyz(&self.target_body_orientation)[i],
        }
    }

    /// Whether every element of `output` is finite (no allocation, no short-circuit: a
    /// vectorized pass per group, checked every step, `docs/model.md` §6).
    #[inline(always)]
    pub fn is_finite(&self, output: Output) -> bool {
        let finite = |x: &[f64]| x.iter().fold(true, |ok, v| ok & v.is_finite());
        match output {
            Output::MotorTorque => finite(self.tau.as_slice()),
            Output::JointTorque => finite(self.tau_joint.as_slice()),
            Output::JointAngles => finite(self.q.as_slice()),
            Output::JointRates => finite(self.qd.as_slice()),
            Output::BasePosition => finite(self.base_position.as_slice()),
            Output::BaseOrientation => finite(&wxyz(&self.base_orientation)),
            Output::BaseVelocity => finite(self.base_velocity.as_slice()),
            Output::BaseAngularVelocity => finite(self.base_angular_velocity.as_slice()),
            Output::FlangePosition => finite(self.ee_position.as_slice()),
            Output::FlangeOrientation => finite(&wxyz(&self.ee_orientation)),
            Output::PositionError => finite(self.error_position.as_slice()),
            Output::OrientationError => finite(self.error_orientation.as_slice()),
            Output::LinearMomentum => finite(self.momentum_linear.as_slice()),
            Output::AngularMomentum => finite(self.momentum_angular.as_slice()),
            Output::ReferencePosition => finite(self.reference_position.as_slice()),
            Output::ReferenceOrientation => finite(&wxyz(&self.reference_orientation)),
            // J* finite and below 1e100 (so that J*J*ᵀ cannot overflow): its eigenvalues and
            // σ_min are finite; NaN fails the comparison.
            Output::SigmaMin => self.j_star.as_slice().iter().fold(true, |ok, v| ok & (v.abs() < 1e100)),
            Output::MountForce => finite(&self.base_wrench.as_slice()[..3]),
            Output::MountTorque => finite(&self.base_wrench.as_slice()[3..]),
            Output::AppliedTorque => finite(self.tau_applied.as_slice()),
            Output::GraspForce => finite(&self.grasp_wrench.as_slice()[..3]),
            Output::GraspTorque => finite(&self.grasp_wrench.as_slice()[3..]),
            Output::CombinedLinearMomentum => finite(&self.combined_momentum.as_slice()[..3]),
            Output::CombinedAngularMomentum => finite(&self.combined_momentum.as_slice()[3..]),
            Output::ImpulseLinear => finite(&self.impulse.as_slice()[..3]),
            Output::ImpulseAngular => finite(&self.impulse.as_slice()[3..]),
            Output::CenterOfMass => finite(self.center_of_mass.as_slice()),
            Output::TargetBodyPosition => finite(self.target_body_position.as_slice()),
            Output::TargetBodyOrientation => finite(&wxyz(&self.target_body_orientation)),
        }
    }

    /// The first output that is not finite, if any.
    #[inline(always)]
    pub fn first_non_finite(&self) -> Option<Output> {
        let finite = Output::ALL.map(|o| self.is_finite(o));
        Output::ALL.into_iter().zip(finite).find(|(_, ok)| !ok).map(|(o, _)| o)
    }

    /// Every output as one vector, in the order of [`Output::ALL`]: for comparisons in tests
    /// and tools, not the loop.
    pub fn values(&self) -> Vec<f64> {
        let sigma_min = self.sigma_min();
        Output::ALL
            .iter()
            .flat_map(|&o| (0..o.len()).map(move |i| (o, i)))
            .map(|(o, i)| if o == Output::SigmaMin { sigma_min } else { self.get(o, i) })
            .collect()
    }
}

/// The target before the grasp: the grasp frame's motion (the `target.*` inputs), its attitude
/// as a matrix, and the target's centre of mass (inertial).
type TargetPose = (Motion, Matrix3<f64>, Vector3<f64>);

impl Servicer {
    /// The mount wrench and the momentum at the current state `s` under `input`
    /// ([`plant_mount_wrench`]), from the
    /// plant's derivative there, and the forward kinematics of `s` it leaves in the workspace
    /// (at a grid point those the sample kept there, if they are of `s`). At a grid point the
    /// derivative (and H
    /// factored for it) is also the first stage of the next step: it is kept for that step
    /// ([`GridStart`]), which takes it if its input is the same.
    fn mount_wrench(
        &mut self,
        s: &PlantState,
        input: &PlantInput,
    ) -> Result<(Vector6<f64>, Vector6<f64>, VectorV, Kinematics)> {
        let mut off_grid = None;
        let (kinematics, derivative) = if self.state.clock.since_grid() == 0.0 {
            let index = self.state.clock.grid_index();
            let plant = &mut self.plant;
            let GridStart { kinematics, factored, derivative, .. } = GridStart::at(&mut self.start, index);
            (plant.kept_derivative_into(s, input, kinematics.as_ref(), factored, derivative)?, derivative)
        } else {
            let given = StepStart::default();
            (self.plant.derivative_into(s, input, &given, &mut off_grid)?, &mut off_grid)
        };
        // Read where it is kept (no copy of it).
        let derivative = match derivative {
            Some(d) => d,
            None => return Err(no_derivative()),
        };
        let nu_dot = derivative.nu_dot();
        let (wrench, momentum) = plant_mount_wrench(&mut self.plant, &kinematics, s, input, derivative.value())?;
        Ok((wrench, momentum, nu_dot, kinematics))
    }

    /// The target's pose before the grasp when the `target.*` inputs describe it
    /// (`trajectory = 0`): the grasp frame at the inputs' pose, and the target's centre of mass
    /// in it, with the inputs' twist. None with the built-in manoeuvre (no target) and after
    /// the grasp (the plant carries it).
    fn target_pose(&self) -> Result<Option<TargetPose>> {
        if self.state.grasped || self.params.trajectory == TrajectoryMode::BuiltIn {
            return Ok(None);
        }
        let t = self.inputs.target.to_motion(&TARGET_INPUTS)?;
        let r = t.orientation.to_rotation_matrix().into_inner();
        let com = t.position + r * self.params.payload.com;
        Ok(Some((t, r, com)))
    }

    /// The target's momentum [P; L about the origin] of its pose before the grasp
    /// ([`Servicer::target_pose`]): the payload moving with the grasp frame's twist. Zero
    /// without one.
    fn target_momentum(pose: &Option<TargetPose>, payload: &Payload) -> Vector6<f64> {
        let Some((t, r, com)) = pose else {
            return Vector6::zeros();
        };
        let inertia = SpatialInertia::from_com(payload.mass, com, &(r * payload.inertia * r.transpose()));
        let omega = t.angular_velocity;
        inertia.apply(&spatial(t.velocity - omega.cross(&t.position), omega))
    }

    /// The outputs at the current time. At a grid point whose sample is pending (the end of a
    /// step), `tau`, `error.*` and `reference.*` show the sample that the current inputs give:
    /// the torque that will be applied from now on.
    pub fn outputs(&mut self) -> Result<Outputs> {
        self.outputs_then(|o| o)
    }

    /// [`Servicer::outputs`] written into `dst` (unchanged on error): where the FMU keeps them,
    /// without a copy through the result.
    pub fn outputs_into(&mut self, dst: &mut Outputs) -> Result<()> {
        self.outputs_then(|o| *dst = o)
    }

    /// The outputs, handed to `keep` once they are known to be finite.
    #[inline(always)]
    fn outputs_then<R>(&mut self, keep: impl FnOnce(Outputs) -> R) -> Result<R> {
        let t = self.time();
        let (held, j_star) = if self.sample_pending() && self.is_control_instant() {
            let p = self.provisional_sample()?;
            (p.sample, p.j_star)
        } else {
            (self.state.held, None)
        };
        // The plant state at t (with a prescribed base, the base as integrated with the held
        // acceleration: the sample at a pending control instant sets it to the inputs only when
        // it is taken, docs/model.md §8; the outputs depend on the state, not on those inputs).
        // σ_min(J*) does not depend on the base pose, so the pending sample's J* serves. The
        // sample's kinematics serve where they are of this state (free floating, at the grid
        // point): the plant checks.
        let s = self.current_state()?;
        let input =
            PlantInput { motor_torque: held.torque, base_acceleration: held.base_acceleration, ..self.held_input() };
        let (base_wrench, h, nu_dot, kinematics) = self.mount_wrench(&s, &input)?;
        let target = self.target_pose()?;
        let target_momentum = Self::target_momentum(&target, &self.params.payload);
        // After the grasp (or at the pending sample of one) the flange is held where it was.
        let pending_grasp = self.grasp_pending() && self.sample_pending() && self.is_control_instant();
        let reference = match self.params.trajectory {
            _ if self.state.grasped || pending_grasp => held.target,
            TrajectoryMode::BuiltIn => self.trajectory.sample(t)?,
            TrajectoryMode::Inputs => held.target,
        };
        let nu = s.nu();
        let pose = self.plant.flange_pose(&kinematics)?;
        let (p, r) = (pose.translation.vector, pose.rotation);
        let j_star = match j_star {
            // The pending sample's controller computed J* of this very (grid) state.
            Some(j) => j,
            None => self.plant.reduced_dynamics(&kinematics)?.j_star,
        };
        let tau = held.torque;
        let tau_joint = match self.params.flexible_joints {
            true => self.params.elasticity.spring_torque(&s.theta(), &s.q()),
            false => tau - self.plant.friction_torque(&s),
        };
        let grasp_wrench = if self.state.grasped {
            self.plant.payload_wrench(&kinematics, &nu, &nu_dot, &self.params.payload, &self.params.gravity)?
        } else {
            Vector6::zeros()
        };
        let impulse = self.state.impulse;
        let (target_body_position, target_body_orientation) = match &target {
            Some((t, _, com)) => (*com, t.orientation),
            None => (p + r * self.params.payload.com, r),
        };
        let center_of_mass = self.plant.center_of_mass(&kinematics)?;
        let e = pose_error(&p, &r, &reference.position, &reference.orientation);
        let out = Outputs {
            tau: held.commanded,
            tau_joint,
            q: s.q(),
            qd: s.q_dot(),
            base_position: s.base_position(),
            base_orientation: s.base_orientation(),
            base_velocity: Vector3::new(nu[0], nu[1], nu[2]),
            base_angular_velocity: Vector3::new(nu[3], nu[4], nu[5]),
            ee_position: p,
            ee_orientation: r,
            error_position: Vector3::new(e[0], e[1], e[2]),
            error_orientation: Vector3::new(e[3], e[4], e[5]),
            momentum_linear: Vector3::new(h[0], h[1], h[2]),
            momentum_angular: Vector3::new(h[3], h[4], h[5]),
            reference_position: reference.position,
            reference_orientation: reference.orientation,
            j_star,
            base_wrench,
            tau_applied: tau,
            grasped: self.state.grasped,
            grasp_wrench,
            combined_momentum: h + target_momentum,
            impulse,
            center_of_mass,
            target_body_position,
            target_body_orientation,
        };
        // NaN never leaves unnoticed: a finite state can still overflow an output (e.g. the
        // mount wrench of a forged, enormous velocity).
        match out.first_non_finite() {
            None => Ok(keep(out)),
            Some(output) => Err(Error::non_finite_output(output, t)),
        }
    }
}

#[cold]
fn no_derivative() -> Error {
    Error::Numerical { context: "outputs".into(), reason: "no derivative".into() }
}
