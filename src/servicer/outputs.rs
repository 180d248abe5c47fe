//! The outputs of the closed loop at the current time (`docs/model.md` §5).

use nalgebra::{UnitQuaternion, Vector3};

use super::{Servicer, TrajectoryMode};
use crate::control::{pose_error, sigma_min};
use crate::dynamics::centroidal::momentum;
use crate::dynamics::crba::crba;
use crate::dynamics::jacobian::flange_jacobian;
use crate::dynamics::kinematics::flange_pose;
use crate::dynamics::reduced::reduced_dynamics;
use crate::error::{Error, Result};
use crate::plant::prescribed_base::plant_mount_wrench;
use crate::plant::PlantInput;
use crate::robot::{Matrix6x7, Vector7};

/// Outputs at the current time.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Outputs {
    /// Commanded motor torque τ_m (held; at a pending control instant, the sample the current
    /// inputs give).
    pub tau: Vector7,
    /// Measured joint torque: spring torque K(θ − q) when flexible, τ_m when rigid.
    pub tau_joint: Vector7,
    pub q: Vector7,
    pub qd: Vector7,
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
    pub j_star: Matrix6x7,
    /// Wrench the arm exerts on its base at the arm mount, [force; torque about the mount
    /// origin] in the arm-mount frame (`docs/model.md` §8).
    pub base_wrench: nalgebra::Vector6<f64>,
}

impl Outputs {
    /// σ_min(J*), the output `singularity.sigmaMin`: the distance to a dynamic singularity.
    pub fn sigma_min(&self) -> f64 {
        sigma_min(&self.j_star)
    }

    /// The name of the first output that is not finite, if any (no allocation: the loop's
    /// outputs are checked every step, `docs/model.md` §6).
    pub fn first_non_finite(&self) -> Option<&'static str> {
        // Without short-circuit: a vectorized pass per group (they are all finite but once).
        let finite = |x: &[f64]| x.iter().fold(true, |ok, v| ok & v.is_finite());
        let q = |r: &UnitQuaternion<f64>| [r.w, r.i, r.j, r.k];
        let named: [(&'static str, bool); 19] = [
            ("tau", finite(self.tau.as_slice())),
            ("tauJoint", finite(self.tau_joint.as_slice())),
            ("q", finite(self.q.as_slice())),
            ("qd", finite(self.qd.as_slice())),
            ("base.position", finite(self.base_position.as_slice())),
            ("base.orientation", finite(&q(&self.base_orientation))),
            ("base.velocity", finite(self.base_velocity.as_slice())),
            ("base.angularVelocity", finite(self.base_angular_velocity.as_slice())),
            ("ee.position", finite(self.ee_position.as_slice())),
            ("ee.orientation", finite(&q(&self.ee_orientation))),
            ("error.position", finite(self.error_position.as_slice())),
            ("error.orientation", finite(self.error_orientation.as_slice())),
            ("momentum.linear", finite(self.momentum_linear.as_slice())),
            ("momentum.angular", finite(self.momentum_angular.as_slice())),
            ("reference.position", finite(self.reference_position.as_slice())),
            ("reference.orientation", finite(&q(&self.reference_orientation))),
            // Finite and below 1e100 (so that J*J*ᵀ cannot overflow), its eigenvalues and σ_min
            // are finite; NaN fails the comparison.
            ("singularity.sigmaMin", self.j_star.as_slice().iter().fold(true, |ok, v| ok & (v.abs() < 1e100))),
            ("baseWrench.force", finite(&self.base_wrench.as_slice()[..3])),
            ("baseWrench.torque", finite(&self.base_wrench.as_slice()[3..])),
        ];
        named.iter().find(|(_, ok)| !ok).map(|(name, _)| *name)
    }

    /// Every output as one vector in a fixed order (joint vectors, then 3-vectors, quaternions
    /// as w, x, y, z, σ_min, the mount wrench): for comparisons in tests and tools, not the loop.
    pub fn values(&self) -> Vec<f64> {
        let wxyz = |r: &UnitQuaternion<f64>| [r.w, r.i, r.j, r.k];
        let mut v = Vec::with_capacity(72);
        for x in [&self.tau, &self.tau_joint, &self.q, &self.qd] {
            v.extend_from_slice(x.as_slice());
        }
        for x in [
            &self.base_position,
            &self.base_velocity,
            &self.base_angular_velocity,
            &self.ee_position,
            &self.error_position,
            &self.error_orientation,
            &self.momentum_linear,
            &self.momentum_angular,
            &self.reference_position,
        ] {
            v.extend_from_slice(x.as_slice());
        }
        for r in [&self.base_orientation, &self.ee_orientation, &self.reference_orientation] {
            v.extend_from_slice(&wxyz(r));
        }
        v.push(self.sigma_min());
        v.extend_from_slice(self.base_wrench.as_slice());
        v
    }
}

impl Servicer {
    /// The outputs at the current time. At a grid point whose sample is pending (the end of a
    /// step), `tau`, `error.*` and `reference.*` show the sample that the current inputs give:
    /// the torque that will be applied from now on.
    pub fn outputs(&mut self) -> Result<Outputs> {
        let t = self.time();
        let (held, j_star) = if self.sample_pending() && self.is_control_instant() {
            self.provisional_sample()?
        } else {
            (self.state.held, None)
        };
        // The plant state at t (with a prescribed base, the base as integrated with the held
        // acceleration: the sample at a pending control instant sets it to the inputs only when
        // it is taken, docs/model.md §8; the outputs depend on the state, not on those inputs).
        // σ_min(J*) does not depend on the base pose, so the pending sample's J* serves.
        let s = self.current_state()?;
        let input =
            PlantInput { motor_torque: held.torque, base_acceleration: held.base_acceleration, ..self.held_input() };
        let base_wrench = plant_mount_wrench(&mut self.plant, &s, &input)?;
        let reference = match self.params.trajectory {
            TrajectoryMode::BuiltIn => self.trajectory.sample(t)?,
            TrajectoryMode::Inputs => held.target,
        };
        let plant = &mut self.plant;
        plant.update_kinematics(&s);
        let h = momentum(&plant.data);
        let pose = flange_pose(&plant.data);
        let (p, r) = (pose.translation.vector, pose.rotation);
        let nu = s.nu();
        let j_star = match j_star {
            // The pending sample's controller computed J* of this very (grid) state.
            Some(j) => j,
            None => {
                let mass = crba(&mut plant.data);
                let jac = flange_jacobian(&plant.data);
                reduced_dynamics(&mass, &jac)?.j_star
            }
        };
        let tau = held.torque;
        let tau_joint = match self.params.flexible_joints {
            true => self.params.elasticity.spring_torque(&s.theta(), &s.q()),
            false => tau - plant.friction_torque(&s),
        };
        let e = pose_error(&p, &r, &reference.position, &reference.orientation);
        let out = Outputs {
            tau,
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
        };
        // NaN never leaves unnoticed: a finite state can still overflow an output (e.g. the
        // mount wrench of a forged, enormous velocity).
        match out.first_non_finite() {
            None => Ok(out),
            Some(name) => Err(Error::Numerical {
                context: "outputs".into(),
                reason: format!("{name} is not finite at t = {t} s"),
            }),
        }
    }
}
