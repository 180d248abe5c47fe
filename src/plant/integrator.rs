//! Time integration of the plant: explicit Runge–Kutta steps with their tableaux, the
//! joint-mode terms of [`Integrator::Rk4JointModes`] and [`Integrator::Rk4ExponentialModes`],
//! and the latter's error guard (`docs/model.md` §3).

use crate::error::{Error, Reason, Result};
use crate::plant::spring_modes::{Motors, Rows, SpringModes};
use crate::plant::state::{NU, Q, THETA, THETA_DOT};
use crate::plant::Setting;
use crate::plant::{FactoredInertia, Kinematics, Plant, PlantInput, PlantState, StateVector, StepStart};
use crate::robot::{VectorJ, NJ};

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
    /// Classical RK4 with the whole exponential of the joint springs' linear subsystem: the
    /// forcing of [`Integrator::Rk4JointModes`] carried to every order
    /// ([`SpringModes::exponential_forcing`]), so that on the joint modes the one-step map is
    /// e^{hA}, exact (to the series' cut-off) and stable for every damped mode, and the modes'
    /// accuracy no longer sets the step (1 ms). A step whose series does not converge (‖hA‖
    /// above about 5) is cut into up to [`GUARD_PIECES`] substeps; with [`Plant::tolerance`] > 0
    /// every step also carries a local error estimate and is cut to hold it ([`StepReport`],
    /// `docs/model.md` §3, *The error guard*). With rigid joints it is RK4 (with the guard).
    Rk4ExponentialModes,
    /// A linearly implicit Runge–Kutta method, the Rosenbrock-W method ROS34PW2 (Rang and
    /// Angermann 2005: 4 stages, order 3 for any approximation of the Jacobian, L-stable), 4
    /// evaluations per step, with W = I − γhA, A the joint springs' linear subsystem at the step's
    /// start ([`SpringModes`], the link inertia held, with the base's reaction at fixed momentum)
    /// and its solve [`LinearlyImplicit`]: one n × n Cholesky factorization per step, one
    /// solve and one application of A per stage. Every decaying joint mode decays in the step,
    /// whatever ‖hA‖ (R(−∞) = 0), so the modes neither limit the step nor are cut into substeps:
    /// the step is the rigid-body part's, 1 ms (`docs/model.md` §3, *The linearly implicit
    /// method*). When the momentum is conserved, the step ends with its projection
    /// ([`crate::dynamics::centroidal::base_rates_to_momentum`]). With rigid joints there are no
    /// springs and it is RK4.
    RosenbrockW,
}

/// The most substeps the error guard cuts one step into (1, 2, 4, … up to this: at most
/// 2·`GUARD_PIECES` − 1 guarded substeps of work per step).
pub const GUARD_PIECES: u32 = 8;

/// What a step of [`Plant::step_guarded`] reports: its local error estimate (the largest of its
/// substeps', rad and rad/s on the joints' rows; NaN when the method or the guard is off), the
/// substeps it took, and whether they held: every substep's exponential series converged and,
/// with the guard, its estimate is within the tolerance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepReport {
    pub estimate: f64,
    pub pieces: u32,
    pub held: bool,
}

impl StepReport {
    /// A step without an error estimate.
    const UNCHECKED: StepReport = StepReport { estimate: f64::NAN, pieces: 1, held: true };
}

/// Which motor forcing the RK4 stages get.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Forcing {
    None,
    /// The fifth-order term ([`Integrator::Rk4JointModes`]).
    FifthOrder,
    /// The whole exponential ([`Integrator::Rk4ExponentialModes`]).
    Exponential,
}

/// What the error guard keeps of a step: the last stage's point and its derivative without the
/// forcing, and the linear subsystem at the start (absent with rigid joints).
struct LastStage {
    point: StateVector,
    derivative: StateVector,
    modes: Option<(SpringModes, Motors)>,
    /// Whether the exponential series converged.
    converged: bool,
}

impl Plant {
    /// The motor forcing added to RK4's four stages (rates of the motor angles, motor
    /// accelerations) that makes up the fifth-order term of `modes`
    /// ([`SpringModes::fifth_order_forcing`]: Q w₀ + P u₀ + A Q w₁ + A² Q w₂) for a step of size `h`
    /// whose first stage is `k1`. With RK4's stages k_i = A x_i + g_i, a forcing adds to the step
    /// (h/6)(g₁ + 2g₂ + 2g₃ + g₄) + (h²/6) A(g₁ + g₂ + g₃) + (h³/12) A²(g₁ + g₂) + (h⁴/24) A³g₁ on the
    /// linear subsystem, so g₁ = 0, g₂ = 12 Q w₂/h³, g₃ = 6 Q w₁/h² − g₂ and
    /// g₄ = 6 (Q w₀ + P u₀)/h − 12 Q w₁/h². The first stage stays the derivative at the state (the
    /// one handed over as [`StepStart::derivative`], if any).
    /// With `exponential`, the forcing of the whole exponential
    /// ([`SpringModes::exponential_forcing`], with the torque controller's motors if it is on)
    /// the same way. Also returns the motors' rows of the subsystem.
    fn joint_mode_forcing(
        &self,
        modes: &SpringModes,
        k1: &StateVector,
        h: f64,
        exponential: bool,
    ) -> ([StageForcing; 4], Motors, bool) {
        let part = |at: usize| -> VectorJ { crate::plant::state::rows::<NJ>(k1, at) };
        let theta_dot = part(THETA);
        // docs/model.md §7: the motors' friction slope at the start (exactly zero without friction).
        let slope = if self.friction_active { self.friction.slope(&theta_dot) } else { VectorJ::zeros() };
        let el = &self.config.elasticity;
        let (q_dot, q_ddot, theta_ddot) = (part(Q), part(NU + 6), part(THETA_DOT));
        let motors = Motors::of(el, self.config.torque_control.as_ref(), &slope);
        let (f, converged) = if exponential {
            let (f, terms) = modes.exponential_forcing(el, &motors, h, &(q_dot, theta_dot, q_ddot, theta_ddot));
            (f, terms < crate::plant::spring_modes::EXPONENTIAL_TERMS)
        } else {
            (modes.fifth_order_forcing(el, &slope, h, &q_dot, &theta_dot, &q_ddot, &theta_ddot), true)
        };
        let [w0, w1, w2] = f.rate;
        let g2 = w2 * (12.0 / h.powi(3));
        let zero = VectorJ::zeros();
        let stages = [
            StageForcing { rate: zero, acceleration: zero },
            StageForcing { rate: g2, acceleration: zero },
            StageForcing { rate: w1 * (6.0 / (h * h)) - g2, acceleration: zero },
            StageForcing { rate: w0 * (6.0 / h) - w1 * (12.0 / (h * h)), acceleration: f.acceleration * (6.0 / h) },
        ];
        (stages, motors, converged)
    }

    /// One classical Runge–Kutta step of size `h` with inputs held constant, whatever
    /// [`Plant::integrator`] says (the reference; its first stage is the plant's derivative at
    /// `state`, [`Plant::derivative`]); the base quaternion is re-normalized at the end of the
    /// step. No heap allocation.
    pub fn step_rk4(&mut self, state: &mut PlantState, input: &PlantInput, h: f64) -> Result<()> {
        self.step_explicit(state, input, h, &RK4, Forcing::None, &StepStart::default(), None)
    }

    /// One step of size `h` of the selected [`Integrator`], inputs held constant; the base
    /// quaternion is re-normalized at the end of the step. No heap allocation.
    pub fn step(&mut self, state: &mut PlantState, input: &PlantInput, h: f64) -> Result<()> {
        self.step_from(state, input, h, &StepStart::default())
    }

    /// [`Plant::step`] with what the caller computed at `state` ([`StepStart`]). The other
    /// methods than [`Integrator::Rk4ExponentialModes`] are called directly: no report is made
    /// on their path.
    pub fn step_from(&mut self, state: &mut PlantState, input: &PlantInput, h: f64, start: &StepStart) -> Result<()> {
        self.step_and_kinematics(state, input, h, start).map(|_| ())
    }

    /// [`Plant::step_from`], which also returns the forward kinematics of the end state when
    /// the step computed them and the workspace holds them (the momentum projection of
    /// [`Integrator::RosenbrockW`]): the next grid point may start from them
    /// ([`Plant::kinematics_of`] checks that they are of its state).
    pub fn step_and_kinematics(
        &mut self,
        state: &mut PlantState,
        input: &PlantInput,
        h: f64,
        start: &StepStart,
    ) -> Result<Option<Kinematics>> {
        let joint_modes = self.uses_spring_modes();
        if let (Integrator::RosenbrockW, true) = (self.integrator, joint_modes) {
            return self.step_rosenbrock_w(state, input, h, start);
        }
        match self.integrator {
            Integrator::Rk4 => self.step_explicit(state, input, h, &RK4, Forcing::None, start, None),
            Integrator::Rk5 => self.step_explicit(state, input, h, &BUTCHER_RK5, Forcing::None, start, None),
            Integrator::Rk4FiveStage => {
                self.step_explicit(state, input, h, &RK4_FIVE_STAGE, Forcing::None, start, None)
            }
            Integrator::Rk4JointModes => {
                let forcing = if joint_modes { Forcing::FifthOrder } else { Forcing::None };
                self.step_explicit(state, input, h, &RK4, forcing, start, None)
            }
            Integrator::Rk4ExponentialModes => self.step_in_pieces(state, input, h, start).map(|_| ()),
            // With flexible joints: above.
            Integrator::RosenbrockW => self.step_explicit(state, input, h, &RK4, Forcing::None, start, None),
        }
        .map(|()| None)
    }

    /// [`Plant::step_from`], with the report of [`Integrator::Rk4ExponentialModes`]'s substeps
    /// and error guard ([`StepReport::UNCHECKED`] for the other methods).
    pub fn step_guarded(
        &mut self,
        state: &mut PlantState,
        input: &PlantInput,
        h: f64,
        start: &StepStart,
    ) -> Result<StepReport> {
        match self.integrator {
            Integrator::Rk4ExponentialModes => self.step_in_pieces(state, input, h, start),
            _ => self.step_from(state, input, h, start).map(|()| StepReport::UNCHECKED),
        }
    }

    /// [`Integrator::Rk4ExponentialModes`] (`docs/model.md` §3): the step as 1, 2, 4, …
    /// [`GUARD_PIECES`] equal substeps, the first count whose every substep's exponential series
    /// converged ([`SpringModes::exponential_forcing`]) and, with the error guard on
    /// ([`Plant::tolerance`] > 0), whose every substep's estimate ([`Plant::exponential_substep`])
    /// is within the tolerance. At [`GUARD_PIECES`] the substeps are kept whatever their
    /// estimates, and the report says they did not hold. A try is abandoned at its first
    /// substep that fails.
    fn step_in_pieces(
        &mut self,
        state: &mut PlantState,
        input: &PlantInput,
        h: f64,
        start: &StepStart,
    ) -> Result<StepReport> {
        let tolerance = self.tolerance;
        let guard = tolerance > 0.0;
        let mut pieces = 1;
        loop {
            let mut s = *state;
            let mut worst = if guard { 0.0f64 } else { f64::NAN };
            let last_try = pieces >= GUARD_PIECES;
            let mut held = true;
            for i in 0..pieces {
                let from = if i == 0 { *start } else { StepStart::default() };
                let (estimate, converged) =
                    self.exponential_substep(&mut s, input, h / f64::from(pieces), &from, guard)?;
                worst = worst.max(estimate);
                // NaN (not finite rows) fails as well.
                if !converged || (guard && !(worst <= tolerance)) {
                    held = false;
                    if !last_try {
                        break;
                    }
                }
            }
            if held || last_try {
                *state = s;
                return Ok(StepReport { estimate: worst, pieces, held });
            }
            pieces *= 2;
        }
    }

    /// One RK4 step with the exponential forcing (none with rigid joints); returns, if
    /// `estimate`, its local error estimate (else NaN) and whether its series converged. With k₅
    /// the derivative at the end (same input), the difference of RK4 and its embedded
    /// third-order solution (b̂ = (1/6, 1/3, 1/3, 0, 1/6)) is (h/6)(k₄ − k₅); the estimate takes
    /// out of it what the linear subsystem at the start gives, which the forcing integrates
    /// exactly: e = (h/6)[(k₄ − g₄ − A x₄) − (k₅ − A x₅)] = (h/6)[N(x₄) − N(x₅)], N = f − A x the
    /// part RK4 integrates (the rigid-body terms and the change of M over the step), its largest
    /// element on the joints' rows (q, θ, q̇, θ̇). With rigid joints A = 0: RK4's own estimate.
    fn exponential_substep(
        &mut self,
        state: &mut PlantState,
        input: &PlantInput,
        h: f64,
        start: &StepStart,
        estimate: bool,
    ) -> Result<(f64, bool)> {
        let forcing = if self.uses_spring_modes() { Forcing::Exponential } else { Forcing::None };
        let mut last =
            LastStage { point: StateVector::zeros(), derivative: StateVector::zeros(), modes: None, converged: true };
        self.step_explicit(state, input, h, &RK4, forcing, start, Some(&mut last))?;
        if !estimate {
            return Ok((f64::NAN, last.converged));
        }
        let mut k5 = StateVector::zeros();
        self.fill_kinematics(state);
        self.evaluate(state, input, &mut k5).map_err(|e| diverged(e, h))?;
        let joint_rows = |x: &StateVector| -> Rows {
            let part = |at: usize| crate::plant::state::rows::<NJ>(x, at);
            (part(Q), part(THETA), part(NU + 6), part(THETA_DOT))
        };
        let mut e = joint_rows(&(last.derivative - k5));
        if let Some((modes, motors)) = &last.modes {
            let a = modes.apply_with(&self.config.elasticity, motors, &joint_rows(&(last.point - state.0)));
            e = (e.0 - a.0, e.1 - a.1, e.2 - a.2, e.3 - a.3);
        }
        let largest = e.0.amax().max(e.1.amax()).max(e.2.amax()).max(e.3.amax());
        Ok((largest * h / 6.0, last.converged))
    }

    /// One step of the explicit Runge–Kutta method `tableau` (size `h`, inputs held constant),
    /// with, unless `forcing` is [`Forcing::None`] (RK4 only), the joint-mode forcing of its
    /// springs' linear subsystem from H factored at `state` (`start.factored`, or factored here);
    /// `last`, if given, receives the last stage for the error guard. The first stage is the
    /// plant's derivative at `state`
    /// ([`Plant::derivative_from`]: from H factored there if [`Plant::starts_from_factor`],
    /// whatever `tableau` is, so that a derivative handed over is always that one). The base
    /// quaternion is re-normalized at the end of the step. No heap allocation.
    fn step_explicit<const S: usize>(
        &mut self,
        state: &mut PlantState,
        input: &PlantInput,
        h: f64,
        tableau: &Tableau<S>,
        forcing_kind: Forcing,
        start: &StepStart,
        mut last: Option<&mut LastStage>,
    ) -> Result<()> {
        let joint_mode_forcing = forcing_kind != Forcing::None;
        let x = state.0;
        let diverged = |e: Error| diverged(e, h);
        // The joint-mode term needs H factored at the start even when the first stage is handed
        // over: factored here (into a local, read in place: a copy is ~1 kB) unless it was.
        // The factor handed over is checked once, here (and is then the one the first stage and
        // the joint-mode term take).
        let mut own = None;
        let handed = self.factor_for(state, start.factored);
        let (kinematics, factored) = match (joint_mode_forcing, handed) {
            (true, None) => {
                let kinematics = self.kinematics_of(state, start.kinematics.as_ref());
                let factored: &FactoredInertia = self.factor_inertia_into(&kinematics, &mut own).map_err(diverged)?;
                (Some(kinematics), Some(factored))
            }
            (true, Some(_)) | (false, _) => (start.kinematics, handed),
        };
        let mut k = [StateVector::zeros(); S];
        // The stages' motor-angle forcing of the joint-mode term (RK4's stages only).
        let mut forcing: Option<[StageForcing; 4]> = None;
        for i in 0..S {
            // Each stage is written into its slot of `k` (no copy of a returned derivative).
            let (done, rest) = k.split_at_mut(i);
            if i == 0 {
                self.checked_start_derivative_into(
                    state,
                    input,
                    start.derivative,
                    kinematics.as_ref(),
                    factored,
                    &mut None,
                    &mut rest[0],
                )
                .map_err(diverged)?;
                if joint_mode_forcing {
                    debug_assert!(S == 4, "the joint-mode forcing is RK4's");
                    let modes = match factored {
                        Some(f) => f.spring_modes(),
                        None => return Err(diverged(not_factored())),
                    };
                    let (stages, motors, converged) =
                        self.joint_mode_forcing(modes, &rest[0], h, forcing_kind == Forcing::Exponential);
                    forcing = Some(stages);
                    if let Some(last) = last.as_deref_mut() {
                        last.modes = Some((*modes, motors));
                        last.converged = converged;
                    }
                }
                continue;
            }
            let xi = self.evaluate_stage(&x, done, &tableau.a[i], h, input, &mut rest[0]).map_err(diverged)?;
            if i == S - 1 {
                if let Some(last) = last.as_deref_mut() {
                    last.point = xi;
                    last.derivative = rest[0];
                }
            }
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

    /// The derivative at the stage point x + h Σⱼ aⱼ kⱼ (the stages `done` so far, weights `a`)
    /// written into `out`, on the forward kinematics of that point; returns the point.
    #[inline(always)]
    pub(super) fn evaluate_stage(
        &mut self,
        x: &StateVector,
        done: &[StateVector],
        a: &[f64],
        h: f64,
        input: &PlantInput,
        out: &mut StateVector,
    ) -> Result<StateVector> {
        let mut xi = *x;
        for (kj, &a) in done.iter().zip(a) {
            if a != 0.0 {
                xi.axpy(a * h, kj, 1.0);
            }
        }
        let xi = PlantState(xi);
        self.fill_kinematics(&xi);
        self.evaluate(&xi, input, out)?;
        Ok(xi.0)
    }

    /// Re-normalizes the base quaternion of `next` and commits it, unless it is not finite.
    pub(super) fn finish_step(&mut self, state: &mut PlantState, next: StateVector, h: f64) -> Result<()> {
        let mut next = PlantState(next);
        let r = next.base_orientation();
        next.set_base_orientation(&r);
        // Without short-circuit: one vectorized pass over the state.
        if !next.0.as_slice().iter().fold(true, |ok, v| ok & v.is_finite()) {
            return Err(non_finite_state(h));
        }
        *state = next;
        Ok(())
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
#[cold]
fn not_factored() -> Error {
    Error::Numerical { context: "plant".into(), reason: "H was not factored".into() }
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

/// The error of a step whose result is not finite.
#[cold]
pub(super) fn non_finite_state(h: f64) -> Error {
    diverged(Error::Numerical { context: "plant step".into(), reason: "state became non-finite".into() }, h)
}

/// The error of a step whose evaluation failed or whose result is not finite.
#[cold]
pub(super) fn diverged(e: Error, h: f64) -> Error {
    Error::Numerical {
        context: "plant step".into(),
        reason: Reason::new(format!(
            "the state diverged ({e}): either the closed loop is unstable for these gains, joint parameters and \
             torques, or "
        ))
        .mention(Setting::IntegrationStep)
        .then(format!(" ({h:e} s) is too coarse for the joint stiffness/damping (reduce it)")),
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
