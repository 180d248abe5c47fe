//! The plant: free-floating base, rigid-body arm and (optionally) flexible joints, integrated
//! over the whole 13-dof system (eq. 1) — never the reduced one — so that the conservation of
//! momentum is a test, not an assumption.

pub mod flexible_joint;
pub mod friction;
pub mod prescribed_base;
pub mod spring_modes;

use nalgebra::{Quaternion, SVector, UnitQuaternion, Vector3, Vector6};

use crate::dynamics::aba::{aba, FloatingBase, PrescribedBase};
use crate::dynamics::kinematics::{forward_kinematics, forward_velocities};
use crate::dynamics::reduced::BaseElimination;
use crate::dynamics::rnea::rnea;
use crate::error::{Error, Result};
use crate::plant::flexible_joint::JointElasticity;
use crate::plant::friction::JointFriction;
use crate::plant::spring_modes::SpringModes;
use crate::robot::{Data, Model, VectorJ, VectorV, NJ, NV};

/// Length of the flat state vector.
pub const NX: usize = 3 + 4 + NJ + NJ + NV + NJ;
/// Flat state: `[c (3), quaternion w,x,y,z (4), q (NJ), θ (NJ), ν (NV), θ̇ (NJ)]`, with c the
/// base COM, the quaternion the base attitude (body → inertial), ν = [v_com; ω_b; q̇] in
/// inertial coordinates, θ the motor angles. In rigid mode θ ≡ q and θ̇ ≡ q̇.
pub type StateVector = SVector<f64, NX>;

const C: usize = 0;
const QUAT: usize = 3;
const Q: usize = 7;
const THETA: usize = Q + NJ;
const NU: usize = THETA + NJ;
const THETA_DOT: usize = NU + NV;

/// The plant state with named access to the flat vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantState(pub StateVector);

impl PlantState {
    /// Base at `base_position` with attitude `base_orientation`, joints at `q`, motors at θ = q,
    /// everything at rest.
    pub fn at_rest(base_position: Vector3<f64>, base_orientation: UnitQuaternion<f64>, q: VectorJ) -> Self {
        let mut s = PlantState(StateVector::zeros());
        s.0.fixed_rows_mut::<3>(C).copy_from(&base_position);
        s.set_base_orientation(&base_orientation);
        s.0.fixed_rows_mut::<NJ>(Q).copy_from(&q);
        s.0.fixed_rows_mut::<NJ>(THETA).copy_from(&q);
        s
    }

    pub fn base_position(&self) -> Vector3<f64> {
        self.0.fixed_rows::<3>(C).into_owned()
    }
    /// Base attitude, normalized.
    pub fn base_orientation(&self) -> UnitQuaternion<f64> {
        let v = self.0.fixed_rows::<4>(QUAT);
        UnitQuaternion::from_quaternion(Quaternion::new(v[0], v[1], v[2], v[3]))
    }
    pub fn set_base_orientation(&mut self, r: &UnitQuaternion<f64>) {
        let (w, i, j, k) = (r.w, r.i, r.j, r.k);
        self.0.fixed_rows_mut::<4>(QUAT).copy_from_slice(&[w, i, j, k]);
    }
    pub fn q(&self) -> VectorJ {
        self.0.fixed_rows::<NJ>(Q).into_owned()
    }
    pub fn theta(&self) -> VectorJ {
        self.0.fixed_rows::<NJ>(THETA).into_owned()
    }
    /// Generalized velocity ν = [v_com; ω_b; q̇].
    pub fn nu(&self) -> VectorV {
        self.0.fixed_rows::<NV>(NU).into_owned()
    }
    pub fn set_nu(&mut self, nu: &VectorV) {
        self.0.fixed_rows_mut::<NV>(NU).copy_from(nu);
    }
    pub fn q_dot(&self) -> VectorJ {
        self.0.fixed_rows::<NJ>(NU + 6).into_owned()
    }
    pub fn theta_dot(&self) -> VectorJ {
        self.0.fixed_rows::<NJ>(THETA_DOT).into_owned()
    }
    pub fn set_theta(&mut self, theta: &VectorJ, theta_dot: &VectorJ) {
        self.0.fixed_rows_mut::<NJ>(THETA).copy_from(theta);
        self.0.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(theta_dot);
    }
    /// Base COM velocity and angular velocity (inertial).
    pub fn base_twist(&self) -> Vector6<f64> {
        self.0.fixed_rows::<6>(NU).into_owned()
    }
    /// Sets the base COM, attitude and twist [v_com; ω_b], keeping the joints and motors (a
    /// prescribed base, `docs/model.md` §8).
    pub fn set_base(&mut self, position: &Vector3<f64>, orientation: &UnitQuaternion<f64>, twist: &Vector6<f64>) {
        self.0.fixed_rows_mut::<3>(C).copy_from(position);
        self.set_base_orientation(orientation);
        self.0.fixed_rows_mut::<6>(NU).copy_from(twist);
    }
}

/// Fixed plant parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantConfig {
    /// Flexible joints (true) or rigid joints τ_J = τ_m (false).
    pub flexible: bool,
    pub elasticity: JointElasticity,
    /// Uniform gravity field (m/s², inertial); zero in orbit.
    pub gravity: Vector3<f64>,
}

/// Time integration of the plant (one step of size h, inputs held constant over it).
///
/// Measured on the default 12 s closed loop (`tests/integrators.rs`). The joint modes of the default arm at q0 lie at 32–141 Hz (ωh ≤ 0.9 at 1 ms):
/// resolved, so the step is limited by accuracy, not stability. They are mostly link motion (the
/// wrist links' effective inertias, 0.007–0.014 kg·m², are 7–13× below the motors' 0.1), which is
/// why integrating the motor–spring subsystem apart does not help (a Lawson RK4 with the exact
/// motor flow is 500× less accurate than RK4 at 1 ms, `docs/model.md` §3).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Integrator {
    /// Classical fourth-order Runge–Kutta, 4 evaluations of the dynamics per step: the reference.
    #[default]
    Rk4,
    /// Butcher's fifth-order Runge–Kutta method, 6 evaluations per step. At 1 ms it meets the
    /// step-halving criterion of the default closed loop with both impedance controllers
    /// (≤ 2e-10, the round-off of the run), where RK4 needs 0.5 ms (8 evaluations).
    Rk5,
    /// A five-stage fourth-order method (`RK4_FIVE_STAGE`), 5 evaluations per step, whose
    /// stability polynomial is the fifth-degree Taylor polynomial of eˣ — the same as
    /// [`Integrator::Rk5`]'s, so on the (nearly linear) joint modes it is as accurate as RK5 —
    /// with its other fifth-order error coefficients made small (`docs/model.md` §3).
    Rk4FiveStage,
    /// Classical RK4 with the fifth-order term of the joint springs' linear subsystem, 4
    /// evaluations per step: on the joint modes its stability polynomial is the degree-5 Taylor
    /// polynomial, like [`Integrator::Rk4FiveStage`]'s, at one evaluation less. The term
    /// (h⁵/120) A⁴ k₁ (A the subsystem of [`SpringModes`] at the step's start) enters as a
    /// forcing of the motor angles in stages 2–4, so every stage is the plant's own dynamics and
    /// the links' momentum is conserved as by RK4 (`docs/model.md` §3). With rigid joints there
    /// are no springs and it is RK4.
    Rk4JointModes,
}

/// How the derivative at a step's start (the first stage, and [`Plant::derivative`]) gets ν̇.
/// With the joint-mode term it is always [`FirstStage::FromFactor`]: H is factored there anyway.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FirstStage {
    /// The ABA: nothing needs H factored.
    #[default]
    Aba,
    /// Eq. 1 solved with H factored at the state ([`FactoredInertia`]; `docs/model.md` §3, *The
    /// first stage*): RNEA and substitutions, cheaper than the ABA when a controller hands the
    /// factor over; otherwise the plant factors H itself (CRBA, reduced dynamics, Cholesky).
    FromFactor,
}

/// Eq. 1's H factored at one configuration, what a step with the joint-mode term starts from:
/// the link inertia M = L Lᵀ that the joint springs drive ([`SpringModes`]) and, with a
/// free-floating base, the base's elimination. Its first stage solves eq. 1 with it
/// (`docs/model.md` §3, *The first stage*).
#[derive(Clone, Copy, Debug)]
pub enum FactoredInertia {
    /// M = H* (eq. 2) and the factor of H_b with H_b⁻¹ H_bm.
    FreeFloating { h_star: SpringModes, base: BaseElimination },
    /// M = H_m: the base's acceleration is given (`docs/model.md` §8).
    Prescribed { h_m: SpringModes },
}

impl FactoredInertia {
    /// The free-floating factor from the reduced dynamics of eq. 2–4 and H*'s Cholesky factor
    /// ([`crate::dynamics::reduced::ReducedDynamics::h_star_factor`]).
    pub fn free_floating(
        reduced: &crate::dynamics::reduced::ReducedDynamics,
        h_star: nalgebra::Cholesky<f64, nalgebra::Const<NJ>>,
    ) -> Self {
        FactoredInertia::FreeFloating { h_star: SpringModes::new(h_star), base: reduced.base_elimination() }
    }

    /// The factored link inertia that the joint springs drive.
    pub fn spring_modes(&self) -> &SpringModes {
        match self {
            FactoredInertia::FreeFloating { h_star, .. } => h_star,
            FactoredInertia::Prescribed { h_m } => h_m,
        }
    }

    fn base_mode(&self) -> BaseMode {
        match self {
            FactoredInertia::FreeFloating { .. } => BaseMode::FreeFloating,
            FactoredInertia::Prescribed { .. } => BaseMode::Prescribed,
        }
    }
}

/// Inputs held constant over an integration step.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PlantInput {
    /// Motor torque τ_m (N·m); applied to the links directly when joints are rigid.
    pub motor_torque: VectorJ,
    /// Base wrench F_b = [force; torque about the base COM] (inertial).
    pub base_wrench: Vector6<f64>,
    /// Flange wrench F_e = [force; torque about the flange origin] (inertial).
    pub flange_wrench: Vector6<f64>,
    /// Base acceleration ν̇_b = [a_com; α_b] (inertial), used with [`BaseMode::Prescribed`]
    /// only (`docs/model.md` §8).
    pub base_acceleration: Vector6<f64>,
}

/// How the base moves (`docs/model.md` §8).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum BaseMode {
    /// Free floating: both rows of eq. 1, the base driven by F_b (zero for the servicer).
    #[default]
    FreeFloating,
    /// Prescribed: the base follows [`PlantInput::base_acceleration`] and the arm obeys the
    /// second row of eq. 1 (the arm on the facility's emulating robot).
    Prescribed,
}

/// The plant with its model and workspace.
#[derive(Clone, Debug)]
pub struct Plant {
    /// The robot; `pub(crate)` like the workspace, whose poses depend on it.
    pub(crate) model: Model,
    /// Workspace; `pub(crate)` so that poses are only computed through the plant.
    pub(crate) data: Data,
    pub config: PlantConfig,
    /// Joint friction (`docs/model.md` §7; none unless set with [`Plant::with_friction`]).
    friction: JointFriction,
    /// `friction.is_active()`, decided when the friction is set: without friction the motor
    /// torque is used as it is (the same bits as subtracting the friction torque, +0.0).
    friction_active: bool,
    /// Free-floating or prescribed base (`docs/model.md` §8; set with [`Plant::with_base`]).
    base: BaseMode,
    /// The method of [`Plant::step`] ([`Plant::step_rk4`] is always RK4).
    integrator: Integrator,
    /// How the first stage gets ν̇ (set with [`Plant::with_first_stage`]).
    first_stage: FirstStage,
}

/// What a caller already computed at the state that a step (or a derivative) starts from, handed
/// to [`Plant::step_from`] and [`Plant::derivative_from`]: the plant keeps nothing between calls
/// (`docs/model.md` §3, *The first stage*). The default is nothing: the plant computes it all.
/// Each part must be what the plant computes there itself, bit for bit, so that where it came
/// from does not change a bit of the step.
#[derive(Clone, Copy, Debug, Default)]
pub struct StepStart<'a> {
    /// The workspace ([`Plant::data`]) holds the forward kinematics of the state's configuration:
    /// the caller computed them through the plant just before (a controller sampling this state).
    pub kinematics: bool,
    /// H factored at the state (a controller's H* free floating, from the same kinematics and
    /// CRBA; [`Plant::factor_inertia`]): used by the first stage and the joint-mode term.
    pub factored: Option<&'a FactoredInertia>,
    /// The derivative at the state and the input it was computed for ([`Plant::derivative_from`]):
    /// the first stage, if it holds for the step's input ([`Plant::step_from`]).
    pub derivative: Option<&'a Derivative>,
}

/// A derivative of the state with the input it was computed for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Derivative {
    pub input: PlantInput,
    pub value: StateVector,
}

impl Plant {
    pub fn new(model: Model, config: PlantConfig) -> Result<Self> {
        config.elasticity.validate()?;
        if !config.gravity.iter().all(|g| g.is_finite()) {
            let g = config.gravity;
            return Err(Error::invalid("gravity", format!("({}, {}, {})", g.x, g.y, g.z), "must be finite"));
        }
        Ok(Self {
            model,
            data: Data::default(),
            config,
            friction: JointFriction::none(),
            friction_active: false,
            base: BaseMode::FreeFloating,
            integrator: Integrator::Rk4,
            first_stage: FirstStage::Aba,
        })
    }

    /// The same plant integrated by `integrator` in [`Plant::step`].
    pub fn with_integrator(mut self, integrator: Integrator) -> Self {
        self.integrator = integrator;
        self
    }

    /// The method of [`Plant::step`].
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }

    /// The same plant with its first stage computed as `first_stage` says (the joint-mode term
    /// always starts from the factor).
    pub fn with_first_stage(mut self, first_stage: FirstStage) -> Self {
        self.first_stage = first_stage;
        self
    }

    /// Whether the derivative at a step's start solves eq. 1 with H factored there
    /// ([`FirstStage::FromFactor`], or the joint-mode term), so that a caller that factors H*
    /// anyway may hand the factor over ([`StepStart::factored`]).
    pub fn starts_from_factor(&self) -> bool {
        self.uses_spring_modes() || self.first_stage == FirstStage::FromFactor
    }

    /// The plant with joint friction (validated).
    pub fn with_friction(mut self, friction: JointFriction) -> Result<Self> {
        friction.validate()?;
        self.friction = friction;
        self.friction_active = friction.is_active();
        Ok(self)
    }

    /// The plant with a free-floating or prescribed base.
    pub fn with_base(mut self, base: BaseMode) -> Self {
        self.base = base;
        self
    }

    pub fn friction(&self) -> &JointFriction {
        &self.friction
    }

    pub fn base_mode(&self) -> BaseMode {
        self.base
    }

    /// Friction torque τ_f at `state`: of the motor rate θ̇ (flexible joints) or of the joint
    /// rate q̇ (rigid), `docs/model.md` §7; exactly zero without friction.
    pub fn friction_torque(&self, state: &PlantState) -> VectorJ {
        let rate = if self.config.flexible { state.theta_dot() } else { state.q_dot() };
        self.friction.torque(&rate)
    }

    /// Forward kinematics and twists of `state` into the workspace ([`Plant::data`]).
    pub fn update_kinematics(&mut self, state: &PlantState) {
        self.forward_kinematics(state);
        forward_velocities(&mut self.data, &state.nu());
    }

    /// The twists of `state` into the workspace, which holds the forward kinematics of its
    /// configuration: the caller computed them through the plant just before.
    pub fn update_velocities(&mut self, state: &PlantState) {
        forward_velocities(&mut self.data, &state.nu());
    }

    /// Forward kinematics of the configuration of `state` into the workspace.
    pub fn forward_kinematics(&mut self, state: &PlantState) {
        forward_kinematics(&self.model, &mut self.data, &state.base_position(), &state.base_orientation(), &state.q());
    }

    /// The robot model.
    /// Exchanges the plant's model with `other` (a grasp: the arm with its payload, or back),
    /// without allocating. The state keeps its meaning: the joints and the base are the same.
    pub fn swap_model(&mut self, other: &mut Model) {
        std::mem::swap(&mut self.model, other);
    }

    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The workspace filled by the last call (read-only: poses are only computed by the plant,
    /// which tracks the configuration they belong to).
    pub fn data(&self) -> &Data {
        &self.data
    }

    /// Link-side joint torque τ_J (flexible: spring and damper; rigid: `motor_torque`, which
    /// [`Plant::derivative`] passes net of friction).
    pub fn joint_torque(&self, state: &PlantState, motor_torque: &VectorJ) -> VectorJ {
        if self.config.flexible {
            self.config.elasticity.joint_torque(&state.theta(), &state.q(), &state.theta_dot(), &state.q_dot())
        } else {
            *motor_torque
        }
    }

    /// Whether [`Plant::step`] uses the joint springs' linear subsystem ([`Integrator::Rk4JointModes`]
    /// with flexible joints), which needs H factored at the step's start; then the first stage
    /// starts from that factor too ([`Plant::starts_from_factor`]).
    pub fn uses_spring_modes(&self) -> bool {
        self.config.flexible && self.integrator == Integrator::Rk4JointModes
    }

    /// Whether a free-floating factor handed over as [`StepStart::factored`] is used:
    /// the plant starts from the factor and its base floats (on a prescribed base its arm sees
    /// H_m, not a controller's H*).
    pub fn takes_free_floating_factor(&self) -> bool {
        self.starts_from_factor() && self.base == BaseMode::FreeFloating
    }

    /// H factored at the configuration of `state` from the CRBA (H* and the base elimination
    /// free floating, H_m on a prescribed base), with the forward kinematics computed unless
    /// `kinematics` says the workspace holds them.
    pub fn factor_inertia(&mut self, state: &PlantState, kinematics: bool) -> Result<FactoredInertia> {
        if !kinematics {
            self.forward_kinematics(state);
        }
        let h = crate::dynamics::crba::crba(&mut self.data);
        let factored = match self.base {
            // H* and the base elimination do not depend on the flange Jacobian: the reduced
            // dynamics with a zero one.
            BaseMode::FreeFloating => {
                let reduced = crate::dynamics::reduced::reduced_dynamics(&h, &crate::robot::Matrix6xV::zeros())?;
                FactoredInertia::free_floating(&reduced, reduced.h_star_factor()?)
            }
            BaseMode::Prescribed => {
                let h_m: crate::robot::MatrixJ = crate::robot::block(&h, 6, 6);
                FactoredInertia::Prescribed {
                    h_m: SpringModes::new(h_m.cholesky().ok_or_else(|| Error::Numerical {
                        context: "joint modes".into(),
                        reason: "H_m is not positive definite".into(),
                    })?),
                }
            }
        };
        Ok(factored)
    }

    /// The motor forcing added to RK4's four stages (rates of the motor angles, motor
    /// accelerations) that makes up the fifth-order term of `modes`
    /// ([`SpringModes::fifth_order_forcing`]: Q w₀ + P u₀ + A Q w₁ + A² Q w₂) for a step of size `h`
    /// whose first stage is `k1`. With RK4's stages k_i = A x_i + g_i, a forcing adds to the step
    /// (h/6)(g₁ + 2g₂ + 2g₃ + g₄) + (h²/6) A(g₁ + g₂ + g₃) + (h³/12) A²(g₁ + g₂) + (h⁴/24) A³g₁ on the
    /// linear subsystem, so g₁ = 0, g₂ = 12 Q w₂/h³, g₃ = 6 Q w₁/h² − g₂ and
    /// g₄ = 6 (Q w₀ + P u₀)/h − 12 Q w₁/h². The first stage stays the derivative at the state (the
    /// one handed over as [`StepStart::derivative`], if any).
    fn joint_mode_forcing(&self, modes: &SpringModes, k1: &StateVector, h: f64) -> [StageForcing; 4] {
        let part = |at: usize| -> VectorJ { k1.fixed_rows::<NJ>(at).into_owned() };
        let theta_dot = part(THETA);
        // docs/model.md §7: the motors' friction slope at the start (exactly zero without friction).
        let slope = if self.friction_active { self.friction.slope(&theta_dot) } else { VectorJ::zeros() };
        let f = modes.fifth_order_forcing(
            &self.config.elasticity,
            &slope,
            h,
            &part(Q),
            &theta_dot,
            &part(NU + 6),
            &part(THETA_DOT),
        );
        let [w0, w1, w2] = f.rate;
        let g2 = w2 * (12.0 / h.powi(3));
        let zero = VectorJ::zeros();
        [
            StageForcing { rate: zero, acceleration: zero },
            StageForcing { rate: g2, acceleration: zero },
            StageForcing { rate: w1 * (6.0 / (h * h)) - g2, acceleration: zero },
            StageForcing { rate: w0 * (6.0 / h) - w1 * (12.0 / (h * h)), acceleration: f.acceleration * (6.0 / h) },
        ]
    }

    /// Time derivative of the state: the first stage of a step from `state` (from H factored
    /// there if [`Plant::starts_from_factor`]), everything computed here.
    pub fn derivative(&mut self, state: &PlantState, input: &PlantInput) -> Result<StateVector> {
        self.derivative_from(state, input, &StepStart::default())
    }

    /// [`Plant::derivative`] with what the caller computed at `state` ([`StepStart`]): the first
    /// stage of a step from `state` with `start`. Unless it took `start.derivative`, it leaves
    /// the forward kinematics of `state` in the workspace.
    pub fn derivative_from(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        start: &StepStart,
    ) -> Result<StateVector> {
        let mut dx = StateVector::zeros();
        self.start_derivative_into(state, input, start, &mut None, &mut dx)?;
        Ok(dx)
    }

    /// The derivative at a step's start written into `dx` (every row), so that the first stage
    /// is filled in place rather than returned and copied: `start.derivative` if it holds, else
    /// from H factored at `state` if [`Plant::starts_from_factor`] (`start.factored`, or factored
    /// here into `own`), or by the ABA. Inlined into the step, with the rarely used
    /// [`Plant::first_stage_from`] kept out of line: the stage is not copied.
    #[inline(always)]
    fn start_derivative_into(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        start: &StepStart,
        own: &mut Option<FactoredInertia>,
        dx: &mut StateVector,
    ) -> Result<()> {
        if let Some(derivative) = start.derivative {
            if self.first_stage_from(state, input, derivative, dx) {
                return Ok(());
            }
        }
        match (self.starts_from_factor(), self.factor_of_this_base(start)) {
            (true, Some(factored)) => self.evaluate_factored(state, input, start.kinematics, factored, dx),
            (true, None) => {
                let factored = own.insert(self.factor_inertia(state, start.kinematics)?);
                self.evaluate_factored(state, input, true, factored, dx)
            }
            (false, _) => self.evaluate(state, input, start.kinematics, dx),
        }
    }

    /// The factor handed over in `start`, if it is of this plant's base mode (a controller's H*
    /// is not the H_m of an arm on a prescribed base).
    #[inline(always)]
    fn factor_of_this_base<'a>(&self, start: &StepStart<'a>) -> Option<&'a FactoredInertia> {
        start.factored.filter(|f| f.base_mode() == self.base)
    }

    /// Writes `derivative` (computed at `state`) into `dx` and returns true if it holds for
    /// `input`: computed with the same input bits, or, with flexible joints, with only another
    /// motor torque. The links feel the springs, not the motor torque, so a new motor torque
    /// (the next control sample) changes only the motor accelerations, recomputed by the same
    /// code as in a full evaluation (so the result has the same bits).
    #[inline(never)]
    fn first_stage_from(
        &self,
        state: &PlantState,
        input: &PlantInput,
        derivative: &Derivative,
        dx: &mut StateVector,
    ) -> bool {
        let u = &derivative.input;
        let same = same_input(u, input);
        let usable =
            same || (self.config.flexible && same_input(&PlantInput { motor_torque: input.motor_torque, ..*u }, input));
        if usable {
            dx.copy_from(&derivative.value);
            if !same {
                let (motor_torque, tau_joint) = self.drive_torques(state, input);
                let theta_ddot = self.config.elasticity.motor_acceleration(&motor_torque, &tau_joint);
                dx.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(&theta_ddot);
            }
        }
        usable
    }

    /// The motor torque net of friction (`docs/model.md` §7: what drives the motor when flexible,
    /// the link when rigid; exactly τ_m without friction) and the joint torque on the link side.
    fn drive_torques(&self, state: &PlantState, input: &PlantInput) -> (VectorJ, VectorJ) {
        let motor_torque =
            if self.friction_active { input.motor_torque - self.friction_torque(state) } else { input.motor_torque };
        let tau_joint = self.joint_torque(state, &motor_torque);
        (motor_torque, tau_joint)
    }

    /// A full evaluation of the derivative into `dx` (every row is written), ν̇ by the ABA; the
    /// forward kinematics are computed unless `kinematics` says the workspace holds them.
    #[inline(always)]
    fn evaluate(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        kinematics: bool,
        dx: &mut StateVector,
    ) -> Result<()> {
        let nu = state.nu();
        if !kinematics {
            self.forward_kinematics(state);
        }
        let (motor_torque, tau_joint) = self.drive_torques(state, input);
        let (gravity, fe) = (&self.config.gravity, &input.flange_wrench);
        let nu_dot = match self.base {
            BaseMode::FreeFloating => {
                aba(&mut self.data, &nu, &FloatingBase { wrench: input.base_wrench }, &tau_joint, gravity, fe)?
            }
            // docs/model.md §8: the base moves with the held acceleration, the arm follows the
            // second row of eq. 1.
            BaseMode::Prescribed => {
                let root = PrescribedBase { acceleration: input.base_acceleration };
                aba(&mut self.data, &nu, &root, &tau_joint, gravity, fe)?
            }
        };
        self.assemble(state, &nu_dot, &motor_torque, &tau_joint, dx);
        Ok(())
    }

    /// [`Plant::evaluate`] with ν̇ from eq. 1 solved with H `factored` at `state` (`docs/model.md`
    /// §3, *The first stage*): the RNEA's generalized force at zero joint acceleration
    /// (free floating: b(ν, g) − Jᵀ F_e; prescribed: with the given base acceleration), then
    /// [`BaseElimination::solve`] or H_m⁻¹. The same ν̇ to round-off, and cheaper than the ABA
    /// when the factor is at hand.
    #[inline(never)]
    fn evaluate_factored(
        &mut self,
        state: &PlantState,
        input: &PlantInput,
        kinematics: bool,
        factored: &FactoredInertia,
        dx: &mut StateVector,
    ) -> Result<()> {
        let nu = state.nu();
        if !kinematics {
            self.forward_kinematics(state);
        }
        let (motor_torque, tau_joint) = self.drive_torques(state, input);
        let gravity = self.config.gravity;
        let nu_dot = match factored {
            FactoredInertia::FreeFloating { h_star, base } => {
                let bias = rnea(&mut self.data, &nu, &VectorV::zeros(), &gravity, &input.flange_wrench);
                let mut force = VectorV::zeros();
                force.fixed_rows_mut::<6>(0).copy_from(&input.base_wrench);
                force.fixed_rows_mut::<NJ>(6).copy_from(&tau_joint);
                base.solve(h_star, &(force - bias))
            }
            FactoredInertia::Prescribed { h_m } => {
                let mut nu_dot = VectorV::zeros();
                nu_dot.fixed_rows_mut::<6>(0).copy_from(&input.base_acceleration);
                let bias = rnea(&mut self.data, &nu, &nu_dot, &gravity, &input.flange_wrench);
                let q_ddot = h_m.solve(&(tau_joint - bias.fixed_rows::<NJ>(6)));
                nu_dot.fixed_rows_mut::<NJ>(6).copy_from(&q_ddot);
                nu_dot
            }
        };
        self.assemble(state, &nu_dot, &motor_torque, &tau_joint, dx);
        Ok(())
    }

    /// Writes the derivative with link accelerations `nu_dot` into `dx` (every row).
    #[inline(always)]
    fn assemble(
        &self,
        state: &PlantState,
        nu_dot: &VectorV,
        motor_torque: &VectorJ,
        tau_joint: &VectorJ,
        dx: &mut StateVector,
    ) {
        let nu = state.nu();
        dx.fixed_rows_mut::<3>(C).copy_from(&nu.fixed_rows::<3>(0));
        // q̇_b = ½ [0; ω] ⊗ q_b with ω in inertial coordinates. Uses the stored (not re-normalized)
        // quaternion so that the flow is smooth in the state.
        let qv = state.0.fixed_rows::<4>(QUAT);
        let qb = Quaternion::new(qv[0], qv[1], qv[2], qv[3]);
        let dq = Quaternion::new(0.0, nu[3], nu[4], nu[5]) * qb * 0.5;
        dx.fixed_rows_mut::<4>(QUAT).copy_from_slice(&[dq.w, dq.i, dq.j, dq.k]);
        dx.fixed_rows_mut::<NJ>(Q).copy_from(&nu.fixed_rows::<NJ>(6));
        dx.fixed_rows_mut::<NV>(NU).copy_from(nu_dot);
        if self.config.flexible {
            dx.fixed_rows_mut::<NJ>(THETA).copy_from(&state.theta_dot());
            let theta_ddot = self.config.elasticity.motor_acceleration(motor_torque, tau_joint);
            dx.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(&theta_ddot);
        } else {
            // Rigid: the motor is the link.
            dx.fixed_rows_mut::<NJ>(THETA).copy_from(&nu.fixed_rows::<NJ>(6));
            dx.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(&nu_dot.fixed_rows::<NJ>(6));
        }
    }

    /// One classical Runge–Kutta step of size `h` with inputs held constant, whatever
    /// [`Plant::integrator`] says (the reference; its first stage is the plant's derivative at
    /// `state`, [`Plant::derivative`]); the base quaternion is re-normalized at the end of the
    /// step. No heap allocation.
    pub fn step_rk4(&mut self, state: &mut PlantState, input: &PlantInput, h: f64) -> Result<()> {
        self.step_explicit(state, input, h, &RK4, false, &StepStart::default())
    }

    /// One step of size `h` of the selected [`Integrator`], inputs held constant; the base
    /// quaternion is re-normalized at the end of the step. No heap allocation.
    pub fn step(&mut self, state: &mut PlantState, input: &PlantInput, h: f64) -> Result<()> {
        self.step_from(state, input, h, &StepStart::default())
    }

    /// [`Plant::step`] with what the caller computed at `state` ([`StepStart`]).
    pub fn step_from(&mut self, state: &mut PlantState, input: &PlantInput, h: f64, start: &StepStart) -> Result<()> {
        match self.integrator {
            Integrator::Rk4 => self.step_explicit(state, input, h, &RK4, false, start),
            Integrator::Rk5 => self.step_explicit(state, input, h, &BUTCHER_RK5, false, start),
            Integrator::Rk4FiveStage => self.step_explicit(state, input, h, &RK4_FIVE_STAGE, false, start),
            Integrator::Rk4JointModes if self.uses_spring_modes() => {
                self.step_explicit(state, input, h, &RK4, true, start)
            }
            Integrator::Rk4JointModes => self.step_explicit(state, input, h, &RK4, false, start),
        }
    }

    /// One step of the explicit Runge–Kutta method `tableau` (size `h`, inputs held constant),
    /// with, if `joint_mode_forcing` (RK4 only: [`Integrator::Rk4JointModes`]), the joint-mode
    /// forcing of its springs' linear subsystem from H factored at `state` (`start.factored`, or
    /// factored here); the first stage is the plant's derivative at `state`
    /// ([`Plant::derivative_from`]: from H factored there if [`Plant::starts_from_factor`],
    /// whatever `tableau` is, so that a derivative handed over is always that one). The base
    /// quaternion is re-normalized at the end of the step. No heap allocation.
    fn step_explicit<const S: usize>(
        &mut self,
        state: &mut PlantState,
        input: &PlantInput,
        h: f64,
        tableau: &Tableau<S>,
        joint_mode_forcing: bool,
        start: &StepStart,
    ) -> Result<()> {
        let x = state.0;
        let diverged = |e: Error| diverged(e, h);
        // The joint-mode term needs H factored at the start even when the first stage is handed
        // over: factored here (into a local, read in place: a copy is ~1 kB) unless it was.
        let mut own = None;
        let start = match (joint_mode_forcing, self.factor_of_this_base(start)) {
            (true, None) => {
                let factored: &FactoredInertia =
                    own.insert(self.factor_inertia(state, start.kinematics).map_err(diverged)?);
                StepStart { kinematics: true, factored: Some(factored), derivative: start.derivative }
            }
            (true, Some(_)) | (false, _) => *start,
        };
        let mut k = [StateVector::zeros(); S];
        // The stages' motor-angle forcing of the joint-mode term (RK4's stages only).
        let mut forcing: Option<[StageForcing; 4]> = None;
        for i in 0..S {
            // Each stage is written into its slot of `k` (no copy of a returned derivative).
            let (done, rest) = k.split_at_mut(i);
            if i == 0 {
                self.start_derivative_into(state, input, &start, &mut None, &mut rest[0]).map_err(diverged)?;
                if joint_mode_forcing {
                    debug_assert!(S == 4, "the joint-mode forcing is RK4's");
                    let modes = start.factored.ok_or_else(|| diverged(not_factored()))?.spring_modes();
                    forcing = Some(self.joint_mode_forcing(modes, &rest[0], h));
                }
                continue;
            }
            let mut xi = x;
            for (kj, &a) in done.iter().zip(&tableau.a[i]) {
                if a != 0.0 {
                    xi.axpy(a * h, kj, 1.0);
                }
            }
            self.evaluate(&PlantState(xi), input, false, &mut rest[0]).map_err(diverged)?;
            if let Some(g) = &forcing {
                let mut theta_rate = rest[0].fixed_rows_mut::<NJ>(THETA);
                theta_rate += g[i].rate;
                let mut theta_acceleration = rest[0].fixed_rows_mut::<NJ>(THETA_DOT);
                theta_acceleration += g[i].acceleration;
            }
        }
        let mut next = x;
        for (ki, &b) in k.iter().zip(&tableau.b) {
            if b != 0.0 {
                next.axpy(b * h, ki, 1.0);
            }
        }
        self.finish_step(state, next, h)
    }

    /// Re-normalizes the base quaternion of `next` and commits it, unless it is not finite.
    fn finish_step(&mut self, state: &mut PlantState, next: StateVector, h: f64) -> Result<()> {
        let mut next = PlantState(next);
        let r = next.base_orientation();
        next.set_base_orientation(&r);
        // Without short-circuit: one vectorized pass over the state.
        if !next.0.as_slice().iter().fold(true, |ok, v| ok & v.is_finite()) {
            return Err(diverged(
                Error::Numerical { context: "plant step".into(), reason: "state became non-finite".into() },
                h,
            ));
        }
        *state = next;
        Ok(())
    }

    /// Total energy: kinetic energy of the rigid bodies, plus motor kinetic and spring energy when
    /// joints are flexible, plus the potential of uniform gravity (−m g·c_sys) (J).
    pub fn energy(&mut self, state: &PlantState) -> f64 {
        self.update_kinematics(state);
        let mut e = crate::dynamics::centroidal::kinetic_energy(&self.data);
        if self.config.flexible {
            e += self.config.elasticity.energy(&state.theta(), &state.q(), &state.theta_dot());
        }
        e - self.model.total_mass() * self.config.gravity.dot(&crate::dynamics::centroidal::center_of_mass(&self.data))
    }
}

/// What [`Integrator::Rk4JointModes`] adds to one RK4 stage: to the rates of the motor angles
/// (the θ rows of the stage) and to the motor accelerations (the θ̇ rows).
#[derive(Clone, Copy, Debug)]
struct StageForcing {
    rate: VectorJ,
    acceleration: VectorJ,
}

/// The error of a joint-mode step without H factored at its start (not reached: the step factors
/// it when it is not handed over).
fn not_factored() -> Error {
    Error::Numerical { context: "plant".into(), reason: "H was not factored".into() }
}

/// Whether two slices hold the same bits (so +0 and −0 differ, and NaN equals itself).
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

fn same_input(a: &PlantInput, b: &PlantInput) -> bool {
    same_bits(a.motor_torque.as_slice(), b.motor_torque.as_slice())
        && same_bits(a.base_wrench.as_slice(), b.base_wrench.as_slice())
        && same_bits(a.flange_wrench.as_slice(), b.flange_wrench.as_slice())
        && same_bits(a.base_acceleration.as_slice(), b.base_acceleration.as_slice())
}

/// Butcher tableau of an explicit Runge–Kutta method with `S` stages.
struct Tableau<const S: usize> {
    a: [[f64; S]; S],
    b: [f64; S],
}

/// The classical fourth-order method.
const RK4: Tableau<4> = Tableau {
    a: [[0.0; 4], [0.5, 0.0, 0.0, 0.0], [0.0, 0.5, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]],
    b: [1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0],
};

/// Butcher's fifth-order method with six stages (Butcher 2008, §236).
const BUTCHER_RK5: Tableau<6> = Tableau {
    a: [
        [0.0; 6],
        [0.25, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.125, 0.125, 0.0, 0.0, 0.0, 0.0],
        [0.0, -0.5, 1.0, 0.0, 0.0, 0.0],
        [3.0 / 16.0, 0.0, 0.0, 9.0 / 16.0, 0.0, 0.0],
        [-3.0 / 7.0, 2.0 / 7.0, 12.0 / 7.0, -12.0 / 7.0, 8.0 / 7.0, 0.0],
    ],
    b: [7.0 / 90.0, 0.0, 32.0 / 90.0, 12.0 / 90.0, 32.0 / 90.0, 7.0 / 90.0],
};

/// A five-stage, fourth-order explicit method with `b·A³c = 1/120` (the tall tree of order 5,
/// so that its stability polynomial is 1 + z + … + z⁵/120, like Butcher's RK5: fifth order on
/// linear dynamics), and the other eight fifth-order error coefficients minimized: principal
/// error norm ‖τ⁽⁵⁾‖₂ = 9.2e-5, against 1.45e-2 for classical RK4. Coefficients from
/// `scripts/derive_tableau.py` (constrained least squares, then Newton on the order conditions
/// to round-off); `tests::five_stage_method_meets_its_order_conditions` checks them.
const RK4_FIVE_STAGE: Tableau<5> = Tableau {
    a: [
        [0.0; 5],
        [0.331972534694127, 0.0, 0.0, 0.0, 0.0],
        [-0.5105286217684858, 1.054677149850855, 0.0, 0.0, 0.0],
        [0.9027097705917526, -0.834967689844304, 0.8929393940869531, 0.0, 0.0],
        [1.2637424836977837, -1.4447746718993781, 1.246011540293045, -0.06545845127735962, 0.0],
    ],
    b: [0.11433592628980617, 0.3830985511065134, 0.22607602421248735, 0.6836909837417173, -0.4072014853505243],
};

/// The error of a step whose evaluation failed or whose result is not finite.
fn diverged(e: Error, h: f64) -> Error {
    Error::Numerical {
        context: "plant step".into(),
        reason: format!(
            "the state diverged ({e}): either the closed loop is unstable for these gains, joint parameters \
             and torques, or the integration step ({h:e} s) is too coarse for the joint stiffness/damping (reduce it)"
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::{Tableau, BUTCHER_RK5, RK4, RK4_FIVE_STAGE};

    /// The elementary weights Φ(t) of the rooted trees of order ≤ 5 with their densities γ(t)
    /// and symmetries σ(t) (Butcher 2008, §31): the order conditions are Φ(t) = 1/γ(t), the
    /// error coefficients (Φ(t) − 1/γ(t))/σ(t).
    fn trees<const S: usize>(m: &Tableau<S>) -> Vec<(usize, f64, f64, f64)> {
        let c: [f64; S] = core::array::from_fn(|i| m.a[i].iter().sum());
        let a_times = |v: &[f64; S]| -> [f64; S] { core::array::from_fn(|i| (0..S).map(|j| m.a[i][j] * v[j]).sum()) };
        let mul = |u: &[f64; S], v: &[f64; S]| -> [f64; S] { core::array::from_fn(|i| u[i] * v[i]) };
        let pow = |k: i32| -> [f64; S] { core::array::from_fn(|i| c[i].powi(k)) };
        let b = |v: &[f64; S]| -> f64 { (0..S).map(|i| m.b[i] * v[i]).sum() };
        let one = [1.0; S];
        let ac = a_times(&c);
        let a2c = a_times(&ac);
        vec![
            (1, b(&one), 1.0, 1.0),
            (2, b(&c), 2.0, 1.0),
            (3, b(&pow(2)), 3.0, 2.0),
            (3, b(&ac), 6.0, 1.0),
            (4, b(&pow(3)), 4.0, 6.0),
            (4, b(&mul(&c, &ac)), 8.0, 1.0),
            (4, b(&a_times(&pow(2))), 12.0, 2.0),
            (4, b(&a2c), 24.0, 1.0),
            (5, b(&pow(4)), 5.0, 24.0),
            (5, b(&mul(&pow(2), &ac)), 10.0, 2.0),
            (5, b(&mul(&c, &a_times(&pow(2)))), 15.0, 2.0),
            (5, b(&mul(&c, &a2c)), 30.0, 1.0),
            (5, b(&mul(&ac, &ac)), 20.0, 2.0),
            (5, b(&a_times(&pow(3))), 20.0, 6.0),
            (5, b(&a_times(&mul(&c, &ac))), 40.0, 1.0),
            (5, b(&a_times(&a_times(&pow(2)))), 60.0, 2.0),
            (5, b(&a_times(&a2c)), 120.0, 1.0),
        ]
    }

    /// Norm of the fifth-order error coefficients, and the largest residual of the conditions
    /// of order ≤ `order`.
    fn check<const S: usize>(m: &Tableau<S>, order: usize) -> (f64, f64) {
        let t = trees(m);
        let residual = t.iter().filter(|x| x.0 <= order).map(|x| (x.1 - 1.0 / x.2).abs()).fold(0.0, f64::max);
        let error = t.iter().filter(|x| x.0 == 5).map(|x| ((x.1 - 1.0 / x.2) / x.3).powi(2)).sum::<f64>().sqrt();
        (residual, error)
    }

    #[test]
    fn five_stage_method_meets_its_order_conditions() {
        let (residual, error) = check(&RK4_FIVE_STAGE, 4);
        // A few ulp: the coefficients are the nearest doubles of a solution.
        assert!(residual < 4e-16, "order-4 conditions off by {residual:e}");
        // The tall tree b·A³c = 1/120: the stability polynomial is the Taylor polynomial of degree 5.
        let tall = trees(&RK4_FIVE_STAGE).last().unwrap().1;
        assert!((tall - 1.0 / 120.0).abs() < 4e-17, "b·A³c = {tall}");
        let (_, rk4_error) = check(&RK4, 4);
        assert!((error - 9.19e-5).abs() < 1e-7, "principal error norm {error:e}");
        assert!((rk4_error - 1.4505e-2).abs() < 1e-6, "RK4's principal error norm {rk4_error:e}");
        // The references meet theirs (to a few ulp: the fractions are rounded to doubles).
        assert!(check(&RK4, 4).0 < 4e-16 && check(&BUTCHER_RK5, 5).0 < 4e-16);
    }
}
