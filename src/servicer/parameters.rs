//! The parameters of the closed loop, declared once: each is one row of [`parameter_table`]
//! (name, start value, range, unit, tunability, description). The FMU's variable table lifts
//! these rows as they are; [`ServicerParameters::default`] applies their start values and
//! [`ServicerParameters::validate`] checks their ranges, so the FMI layer and a user of the Rust
//! API enforce the same rules. Model and conventions: `docs/model.md`.

use nalgebra::{Vector3, Vector6};

use crate::control::trajectory::ManeuverParameters;
use crate::control::{ControlLaw, InverseDynamicsGains, JacobianTransposeGains};
use crate::error::{Error, Result};
use crate::fmu::variables::{Value, Var, Variability};
use crate::plant::flexible_joint::JointElasticity;
use crate::plant::friction::JointFriction;
use crate::plant::{BaseMode, Integrator, PlantConfig};
use crate::robot::Vector7;

/// Which torque reaches the motors (`controller` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControllerKind {
    /// 0: τ_m = `tauCommand`.
    External = 0,
    /// 1: generalized Jacobian transpose (eq. 8–11).
    JacobianTranspose = 1,
    /// 2: inverse-dynamics linearization (eq. 12–16).
    InverseDynamics = 2,
}

impl ControllerKind {
    pub fn from_index(i: i64) -> Result<Self> {
        match i {
            0 => Ok(Self::External),
            1 => Ok(Self::JacobianTranspose),
            2 => Ok(Self::InverseDynamics),
            other => Err(Error::invalid(
                "controller",
                other,
                "expected 0 (external), 1 (Jacobian transpose) or 2 (inverse dynamics)",
            )),
        }
    }
}

/// Where the target comes from (`trajectory` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrajectoryMode {
    /// 0: the `target.*` inputs.
    Inputs = 0,
    /// 1: the built-in quintic manoeuvre (`docs/model.md` §4).
    BuiltIn = 1,
}

impl TrajectoryMode {
    pub fn from_index(i: i64) -> Result<Self> {
        match i {
            0 => Ok(Self::Inputs),
            1 => Ok(Self::BuiltIn),
            other => Err(Error::invalid("trajectory", other, "expected 0 (inputs) or 1 (built-in manoeuvre)")),
        }
    }
}

/// Which method integrates the plant (`integrator` parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntegratorChoice {
    /// 0: the cheapest method that meets the accuracy criterion at its automatic step: RK4 at
    /// 1 ms with rigid joints, RK4 with the joint-mode term at 1 ms with flexible joints.
    Automatic = 0,
    /// 1: classical RK4, the reference.
    Rk4 = 1,
    /// 2: Butcher's RK5 (automatic step 1 ms).
    Rk5 = 2,
    /// 3: the five-stage fourth-order method of `docs/model.md` §3 (automatic step 1 ms).
    Rk4FiveStage = 3,
    /// 4: RK4 with the fifth-order term of the linearized joint modes (`docs/model.md` §3;
    /// automatic step 1 ms).
    Rk4JointModes = 4,
}

impl IntegratorChoice {
    pub fn from_index(i: i64) -> Result<Self> {
        match i {
            0 => Ok(Self::Automatic),
            1 => Ok(Self::Rk4),
            2 => Ok(Self::Rk5),
            3 => Ok(Self::Rk4FiveStage),
            4 => Ok(Self::Rk4JointModes),
            other => Err(Error::invalid(
                "integrator",
                other,
                "expected 0 (automatic), 1 (RK4), 2 (RK5), 3 (five-stage RK4) or 4 (RK4 with the joint-mode term)",
            )),
        }
    }
}

/// The `baseMode` parameter: 0 free-floating, 1 prescribed (`docs/model.md` §8).
pub fn base_mode_from_index(i: i64) -> Result<BaseMode> {
    match i {
        0 => Ok(BaseMode::FreeFloating),
        1 => Ok(BaseMode::Prescribed),
        other => {
            Err(Error::invalid("baseMode", other, "expected 0 (free-floating) or 1 (prescribed: baseMotion.* inputs)"))
        }
    }
}

/// Every parameter of the closed loop. The values of [`Default`] are the start values of
/// [`parameter_table`]; nothing else holds them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ServicerParameters {
    pub controller: ControllerKind,
    pub flexible_joints: bool,
    pub trajectory: TrajectoryMode,
    /// Controller sampling period T (s).
    pub control_period: f64,
    pub jt: JacobianTransposeGains,
    pub id: InverseDynamicsGains,
    /// D_n of Γ = −D_n q̇ (N·m·s/rad).
    pub null_space_damping: f64,
    pub elasticity: JointElasticity,
    /// Initial joint angles (rad).
    pub q0: Vector7,
    /// Uniform gravity (m/s², inertial).
    pub gravity: Vector3<f64>,
    /// The plant's integration method.
    pub integrator: IntegratorChoice,
    /// Integration step (s), a divisor of the control period; 0 = automatic
    /// ([`ServicerParameters::effective_integration_step`]).
    pub integration_step: f64,
    pub maneuver: ManeuverParameters,
    /// Joint friction (`docs/model.md` §7); zero by default.
    pub friction: JointFriction,
    /// Free-floating (default) or prescribed base (`docs/model.md` §8).
    pub base: BaseMode,
    /// Scale of the gravity torque the Cartesian laws add (1 = exact; `docs/model.md` §8).
    pub gravity_compensation: f64,
}

/// Automatic integration steps (`integrationStep = 0`, see
/// [`ServicerParameters::effective_integration_step`]). Halving them changes every output of the
/// default 12 s run by less than the 1e-8 of `docs/model.md` §3 (tests
/// `automatic_integration_step_is_converged`, `tests/integrators.rs`).
pub const AUTO_STEP: f64 = 1e-3;
pub const AUTO_STEP_RK4_FLEXIBLE: f64 = 5e-4;
/// With friction on flexible joints the automatic step is at most this fraction of the
/// fastest friction time constant min_i B_i / (F_c,i/v_s + F_v,i) (`docs/model.md` §7): the
/// measured bound for halving the step to change every output of the default 12 s run by
/// < 1e-8 (F_c = 1 N·m at v_s = 0.01 rad/s needs 0.25 ms, at 3 N·m 0.125 ms).
pub const FRICTION_STEP_FRACTION: f64 = 0.25;
/// At most this many integration steps per control period (bounds the work of one period).
pub const MAX_SUBSTEPS: u64 = 1000;

type P = ServicerParameters;

/// The one declaration of every parameter (the FMU lifts these rows into its variable table).
/// Ranges are physical bounds, enforced when a value is set and when a state is restored.
pub fn parameter_table() -> Vec<Var<ServicerParameters>> {
    let v6 = |a: [f64; 6]| a;
    let v7 = |a: [f64; 7]| a;
    vec![
        Var::integer("controller", |p: &P, _| p.controller as i32)
            .try_set_integer(|p, _, v| {
                p.controller = ControllerKind::from_index(v.into()).map_err(|e| e.to_string())?;
                Ok(())
            })
            .fixed()
            .start(1)
            .range(0.0, 2.0)
            .describe("0: external torques tauCommand; 1: generalized Jacobian transpose (eq. 8-11); 2: inverse-dynamics linearization (eq. 12-16)"),
        Var::boolean("flexibleJoints", |p: &P, _| p.flexible_joints)
            .set_boolean(|p, _, v| p.flexible_joints = v)
            .fixed()
            .start(true)
            .describe("Flexible joints (motor inertia, joint stiffness and damping) or rigid joints"),
        Var::integer("trajectory", |p: &P, _| p.trajectory as i32)
            .try_set_integer(|p, _, v| {
                p.trajectory = TrajectoryMode::from_index(v.into()).map_err(|e| e.to_string())?;
                Ok(())
            })
            .fixed()
            .start(1)
            .range(0.0, 1.0)
            .describe("0: the target comes from the target.* inputs; 1: built-in quintic manoeuvre from the initial flange pose"),
        Var::real("controlPeriod", |p: &P, _| p.control_period)
            .set_real(|p, _, v| p.control_period = v)
            .fixed()
            .start(1e-3)
            .range(1e-5, 1.0)
            .unit("s")
            .describe("Sampling period of the controller (zero-order hold between samples)"),
        Var::real("jt.Kp", |p: &P, i| p.jt.kp[i])
            .set_real(|p, i, v| p.jt.kp[i] = v)
            .tunable()
            .array(6)
            .starts(&v6([1000.0, 1000.0, 1000.0, 200.0, 200.0, 200.0]))
            .min(0.0)
            .describe("Jacobian-transpose stiffness [N/m x3; N.m/rad x3] (eq. 11)"),
        Var::real("jt.Kd", |p: &P, i| p.jt.kd[i])
            .set_real(|p, i, v| p.jt.kd[i] = v)
            .tunable()
            .array(6)
            .starts(&v6([25.0, 25.0, 25.0, 4.0, 4.0, 4.0]))
            .min(0.0)
            .describe("Jacobian-transpose damping [N.s/m x3; N.m.s/rad x3] (eq. 11)"),
        Var::real("id.Kp", |p: &P, i| p.id.kp[i])
            .set_real(|p, i, v| p.id.kp[i] = v)
            .tunable()
            .array(6)
            .start(40.0)
            .min(0.0)
            .unit("1/s2")
            .describe("Inverse-dynamics stiffness per unit mass (eq. 15; the paper's table value)"),
        Var::real("id.Kd", |p: &P, i| p.id.kd[i])
            .set_real(|p, i, v| p.id.kd[i] = v)
            .tunable()
            .array(6)
            .start(13.0)
            .min(0.0)
            .unit("1/s")
            .describe("Inverse-dynamics damping per unit mass (eq. 15; the paper's table value)"),
        Var::real("id.M", |p: &P, i| p.id.m[i])
            .set_real(|p, i, v| p.id.m[i] = v)
            .tunable()
            .array(6)
            .start(1.0)
            .min(0.0)
            .describe("Inverse-dynamics target-acceleration weight M (eq. 15)"),
        Var::real("nullSpaceDamping", |p: &P, _| p.null_space_damping)
            .set_real(|p, _, v| p.null_space_damping = v)
            .tunable()
            .start(1.0)
            .min(0.0)
            .unit("N.m.s/rad")
            .describe("D_n of the null-space damping torque Gamma = -D_n qd (eq. 8)"),
        Var::real("joint.stiffness", |p: &P, i| p.elasticity.stiffness[i])
            .set_real(|p, i, v| p.elasticity.stiffness[i] = v)
            .fixed()
            .array(7)
            .starts(&v7([15000.0, 15000.0, 10000.0, 10000.0, 5000.0, 5000.0, 5000.0]))
            .range(1.0, 1e10)
            .unit("N.m/rad")
            .describe("Joint stiffness K of the flexible joints (assumed values: the paper gives none)"),
        Var::real("joint.damping", |p: &P, i| p.elasticity.damping[i])
            .set_real(|p, i, v| p.elasticity.damping[i] = v)
            .fixed()
            .array(7)
            .starts(&v7([15.0, 15.0, 10.0, 10.0, 5.0, 5.0, 5.0]))
            .range(0.0, 1e6)
            .unit("N.m.s/rad")
            .describe("Joint damping D of the flexible joints (assumed values)"),
        Var::real("motor.inertia", |p: &P, i| p.elasticity.motor_inertia[i])
            .set_real(|p, i, v| p.elasticity.motor_inertia[i] = v)
            .fixed()
            .array(7)
            .starts(&v7([0.4, 0.4, 0.3, 0.3, 0.1, 0.1, 0.1]))
            .range(1e-6, 1e3)
            .unit("kg.m2")
            .describe("Motor inertia B of the flexible joints, link side (assumed values)"),
        Var::real("q0", |p: &P, i| p.q0[i])
            .set_real(|p, i, v| p.q0[i] = v)
            .fixed()
            .array(7)
            .starts(&v7([0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0]))
            .range(-100.0, 100.0)
            .unit("rad")
            .describe("Initial joint angles (motors start at the same angles, everything at rest)"),
        Var::real("gravity", |p: &P, i| p.gravity[i])
            .set_real(|p, i, v| p.gravity[i] = v)
            .fixed()
            .array(3)
            .start(0.0)
            .range(-100.0, 100.0)
            .unit("m/s2")
            .describe("Uniform gravity in the inertial frame (0 in orbit)"),
        Var::integer("integrator", |p: &P, _| p.integrator as i32)
            .try_set_integer(|p, _, v| {
                p.integrator = IntegratorChoice::from_index(v.into()).map_err(|e| e.to_string())?;
                Ok(())
            })
            .fixed()
            .start(0)
            .range(0.0, 4.0)
            .describe("Plant integration method: 0 automatic (RK4 at 1 ms with rigid joints, RK4 with the joint-mode term at 1 ms with flexible joints), 1 RK4 (the reference), 2 RK5, 3 five-stage RK4, 4 RK4 with the fifth-order term of the linearized joint modes (docs/model.md section 3)"),
        Var::real("integrationStep", |p: &P, _| p.integration_step)
            .set_real(|p, _, v| p.integration_step = v)
            .fixed()
            .start(0.0)
            .range(0.0, 1.0)
            .unit("s")
            .describe("Integration step, a divisor of controlPeriod into at most 1000 steps; 0 = automatic (1 ms; 0.5 ms for RK4 with flexible joints; shorter with friction on flexible joints: docs/model.md section 7)"),
        Var::real("maneuver.start", |p: &P, _| p.maneuver.start)
            .set_real(|p, _, v| p.maneuver.start = v)
            .fixed()
            .start(1.0)
            .range(0.0, 1e9)
            .unit("s")
            .describe("Start time of the built-in manoeuvre"),
        Var::real("maneuver.duration", |p: &P, _| p.maneuver.duration)
            .set_real(|p, _, v| p.maneuver.duration = v)
            .fixed()
            .start(8.0)
            .range(1e-3, 1e9)
            .unit("s")
            .describe("Duration of the built-in rest-to-rest quintic manoeuvre"),
        Var::real("maneuver.displacement", |p: &P, i| p.maneuver.displacement[i])
            .set_real(|p, i, v| p.maneuver.displacement[i] = v)
            .fixed()
            .array(3)
            .starts(&[0.15, 0.10, -0.10])
            .range(-10.0, 10.0)
            .unit("m")
            .describe("Flange displacement of the built-in manoeuvre, inertial frame"),
        Var::real("maneuver.rotation", |p: &P, _| p.maneuver.rotation)
            .set_real(|p, _, v| p.maneuver.rotation = v)
            .fixed()
            .start(0.349)
            .range(-2.0 * std::f64::consts::PI, 2.0 * std::f64::consts::PI)
            .unit("rad")
            .describe("Flange rotation of the built-in manoeuvre about the inertial y axis"),
        Var::real("friction.coulomb", |p: &P, i| p.friction.coulomb[i])
            .set_real(|p, i, v| p.friction.coulomb[i] = v)
            .fixed()
            .array(7)
            .start(0.0)
            .range(0.0, 1e3)
            .unit("N.m")
            .describe("Coulomb friction level F_c per joint, on the motor (flexible joints) or the joint (rigid), regularized by tanh(v/friction.smoothingVelocity) (docs/model.md section 7)"),
        Var::real("friction.viscous", |p: &P, i| p.friction.viscous[i])
            .set_real(|p, i, v| p.friction.viscous[i] = v)
            .fixed()
            .array(7)
            .start(0.0)
            .range(0.0, 1e4)
            .unit("N.m.s/rad")
            .describe("Viscous friction coefficient F_v per joint, on the motor (flexible joints) or the joint (rigid)"),
        Var::real("friction.smoothingVelocity", |p: &P, _| p.friction.smoothing_velocity)
            .set_real(|p, _, v| p.friction.smoothing_velocity = v)
            .fixed()
            .start(1e-3)
            .range(1e-6, 10.0)
            .unit("rad/s")
            .describe("Rate v_s of the tanh regularization of Coulomb friction: F_c tanh(v/v_s); no effect while friction.coulomb = 0"),
        Var::integer("baseMode", |p: &P, _| p.base as i32)
            .try_set_integer(|p, _, v| {
                p.base = base_mode_from_index(v.into()).map_err(|e| e.to_string())?;
                Ok(())
            })
            .fixed()
            .start(0)
            .range(0.0, 1.0)
            .describe("0: free-floating base (eq. 1); 1: prescribed base, moved by the baseMotion.* inputs (the ground facility's emulating robot, second row of eq. 1; docs/model.md section 8)"),
        Var::real("gravityCompensation", |p: &P, _| p.gravity_compensation)
            .set_real(|p, _, v| p.gravity_compensation = v)
            .fixed()
            .start(1.0)
            .range(0.0, 2.0)
            .describe("Scale of the gravity torque the Cartesian controllers add, computed by RNEA on the current base attitude: 1 = exact (g* free-floating, g(q) on a prescribed base)"),
    ]
}

impl Default for ServicerParameters {
    /// The start values of [`parameter_table`].
    fn default() -> Self {
        let mut p = ServicerParameters::unset();
        for var in parameter_table() {
            for i in 0..var.len() {
                // Start values satisfy their rows (checked by the table tests), so this applies all.
                if let Some(start) = var.start_value(i).cloned() {
                    let _ = var.set_value(&mut p, i, &start);
                }
            }
        }
        p
    }
}

impl ServicerParameters {
    /// Every field at zero (or its first variant), before the start values are applied.
    fn unset() -> Self {
        let z6 = Vector6::zeros();
        ServicerParameters {
            controller: ControllerKind::External,
            flexible_joints: false,
            trajectory: TrajectoryMode::Inputs,
            control_period: 0.0,
            jt: JacobianTransposeGains { kp: z6, kd: z6 },
            id: InverseDynamicsGains { kp: z6, kd: z6, m: z6 },
            null_space_damping: 0.0,
            elasticity: JointElasticity {
                stiffness: Vector7::zeros(),
                damping: Vector7::zeros(),
                motor_inertia: Vector7::zeros(),
            },
            q0: Vector7::zeros(),
            gravity: Vector3::zeros(),
            integrator: IntegratorChoice::Automatic,
            integration_step: 0.0,
            maneuver: ManeuverParameters { start: 0.0, duration: 0.0, displacement: Vector3::zeros(), rotation: 0.0 },
            friction: JointFriction { coulomb: Vector7::zeros(), viscous: Vector7::zeros(), smoothing_velocity: 0.0 },
            base: BaseMode::FreeFloating,
            gravity_compensation: 0.0,
        }
    }

    /// The plant these parameters describe (joints, elasticity, gravity).
    pub fn plant_config(&self) -> PlantConfig {
        PlantConfig { flexible: self.flexible_joints, elasticity: self.elasticity, gravity: self.gravity }
    }

    /// The control law selected by `controller`, with its gains.
    pub fn control_law(&self) -> ControlLaw {
        match self.controller {
            ControllerKind::External => ControlLaw::External,
            ControllerKind::JacobianTranspose => ControlLaw::JacobianTranspose(self.jt),
            ControllerKind::InverseDynamics => ControlLaw::InverseDynamics(self.id),
        }
    }

    /// The integration method actually used: the one asked for, or with `integrator = 0` the
    /// cheapest that meets the accuracy criterion at its automatic step
    /// ([`Self::effective_integration_step`]).
    pub fn effective_integrator(&self) -> Integrator {
        match self.integrator {
            IntegratorChoice::Rk4 => Integrator::Rk4,
            IntegratorChoice::Rk5 => Integrator::Rk5,
            IntegratorChoice::Rk4FiveStage => Integrator::Rk4FiveStage,
            IntegratorChoice::Rk4JointModes => Integrator::Rk4JointModes,
            // RK4 at 1 ms (4 evaluations) where it meets the accuracy criterion; else RK4 with
            // the joint-mode term at 1 ms (4 and the term), cheaper than the five-stage RK4 at
            // 1 ms (5), RK5 at 1 ms (6) or RK4 at 0.5 ms (8).
            IntegratorChoice::Automatic => match self.rk4_step() {
                AUTO_STEP => Integrator::Rk4,
                _ => Integrator::Rk4JointModes,
            },
        }
    }

    /// The largest step (a divisor of 1 ms) at which RK4 meets the accuracy criterion of
    /// `docs/model.md` §3 in the default runs (`tests/integrators.rs`): 1 ms with rigid joints
    /// (≤ 5e-12), 0.5 ms with flexible joints (at 1 ms `baseWrench` changes by 1.5e-8 N under the
    /// Jacobian transpose and `tauJoint` by 2.4e-8 N·m under inverse dynamics).
    fn rk4_step(&self) -> f64 {
        if self.flexible_joints {
            AUTO_STEP_RK4_FLEXIBLE
        } else {
            AUTO_STEP
        }
    }

    /// The integration step actually used: `integrationStep`, or with 0 the automatic step of
    /// the method (RK5: 1 ms; RK4: `Self::rk4_step`), never longer than the control period.
    pub fn effective_integration_step(&self) -> f64 {
        if self.integration_step > 0.0 {
            return self.integration_step;
        }
        let auto = match self.effective_integrator() {
            Integrator::Rk4 => self.rk4_step(),
            Integrator::Rk5 | Integrator::Rk4FiveStage | Integrator::Rk4JointModes => AUTO_STEP,
        };
        // Never longer than the control period.
        let auto = auto.min(self.control_period);
        // docs/model.md §7: friction on the motors adds the rate constant (F_c/v_s + F_v)/B,
        // which the step resolves, as a divisor of the period. With rigid joints that rate
        // depends on the configuration's joint-space inertia: the loop warns instead.
        if !(self.flexible_joints && self.friction.is_active()) {
            return auto;
        }
        let slope = self.friction.max_slope().component_div(&self.elasticity.motor_inertia).max();
        let bound = FRICTION_STEP_FRACTION / slope;
        if bound >= auto {
            auto
        } else {
            let n = (self.control_period / bound).ceil().min(MAX_SUBSTEPS as f64);
            self.control_period / n
        }
    }

    /// Number of integration steps per control period (1 ..= [`MAX_SUBSTEPS`]).
    pub fn substeps(&self) -> Result<u64> {
        let h = self.effective_integration_step();
        let n = (self.control_period / h).round();
        if !(n >= 1.0) || ((n * h - self.control_period).abs() > 1e-9 * self.control_period) {
            return Err(Error::invalid(
                "integrationStep",
                h,
                format!("must divide controlPeriod = {} s into a whole number of steps", self.control_period),
            ));
        }
        if n > MAX_SUBSTEPS as f64 {
            return Err(Error::invalid(
                "integrationStep",
                h,
                format!(
                    "divides controlPeriod = {} s into {n} steps, more than the {MAX_SUBSTEPS} allowed (bounded work per period)",
                    self.control_period
                ),
            ));
        }
        Ok(n as u64)
    }

    /// Checks every value against its row of [`parameter_table`] (finite, in range) and the
    /// relations between them; the error names the parameter as in the FMI interface.
    pub fn validate(&self) -> Result<()> {
        for var in parameter_table() {
            var.check(self).map_err(Error::Declaration)?;
        }
        self.maneuver.validate()?;
        self.friction.validate()?;
        self.substeps()?;
        Ok(())
    }

    /// The parameters that differ between `self` and `other` and are not tunable (empty if
    /// `other` only changes gains).
    pub fn fixed_differences(&self, other: &Self) -> Vec<String> {
        let mut out = Vec::new();
        for var in parameter_table().iter().filter(|v| v.variability_of() != Variability::Tunable) {
            for i in 0..var.len() {
                if !same(&var.value(self, i), &var.value(other, i)) {
                    out.push(var.element_name(i));
                }
            }
        }
        out
    }
}

/// Bit-for-bit equality of two values (so that −0.0 and 0.0 differ, as they may in results).
fn same(a: &Value, b: &Value) -> bool {
    match (a, b) {
        (Value::Real(x), Value::Real(y)) => x.to_bits() == y.to_bits(),
        _ => a == b,
    }
}
