//! The joint springs' linear subsystem at a configuration (`docs/model.md` §3): the joint-side
//! flexible-joint model with the link inertia held,
//!
//! ```text
//! M q̈ = τ_J,   B θ̈ = −τ_J − F θ̇,   τ_J = K(θ − q) + D(θ̇ − q̇),
//! ```
//!
//! M = H* (eq. 2) with a free-floating base, H_m with a prescribed one, F the slope of the motor
//! friction at the step's start (§7; zero without friction). Its joint modes (32–141 Hz for the
//! default arm) are what an RK4 step of 1 ms misses: RK4's stability polynomial stops at z⁴/24.
//! [`SpringModes::fifth_order_forcing`] gives the missing term z⁵/120 as a forcing of the motors,
//! which [`crate::plant::Integrator::Rk4JointModes`] adds to RK4's stages.

use nalgebra::{Cholesky, Const};

use crate::plant::flexible_joint::{JointElasticity, TorqueControl};
use crate::robot::{MatrixJ, VectorJ, NJ};

/// The factored link inertia M = L Lᵀ that the joint springs drive.
#[derive(Clone, Copy, Debug)]
pub struct SpringModes {
    /// The lower Cholesky factor L.
    factor: MatrixJ,
    /// 1 / L_ii: the substitutions multiply (a division's latency, ×14 per solve, would set the
    /// pace of the forcing's three dependent solves).
    inverse_diagonal: VectorJ,
}

impl crate::dynamics::JointInertiaSolve for SpringModes {
    #[inline]
    fn solve(&self, tau: &VectorJ) -> VectorJ {
        SpringModes::solve(self, tau)
    }
}

/// Rows (q, θ, q̇, θ̇) of a vector of the subsystem.
pub type Rows = (VectorJ, VectorJ, VectorJ, VectorJ);

/// The motors' rows of the subsystem for [`SpringModes::exponential_forcing`]:
/// B̃ θ̈ = −τ_J − D_θ(θ̇ − q̇) − F̃ θ̇. Passive joints: B̃ = B, D_θ = 0, F̃ = F; with the joint
/// torque controller (`docs/model.md` §3) the shaped motor B̃ = B_θ, its damping D_θ, and the
/// friction felt B_θ/B as strongly, F̃ = (B_θ/B) F.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motors {
    pub inertia: VectorJ,
    pub damping: VectorJ,
    pub friction_slope: VectorJ,
}

impl Motors {
    /// The motors of `elasticity`, with the torque controller `control` if any, and the
    /// friction slope F at the step's start.
    pub fn of(elasticity: &JointElasticity, control: Option<&TorqueControl>, friction_slope: &VectorJ) -> Self {
        match control {
            None => {
                Motors { inertia: elasticity.motor_inertia, damping: VectorJ::zeros(), friction_slope: *friction_slope }
            }
            Some(tc) => Motors {
                inertia: tc.shaped_inertia,
                damping: tc.damping,
                friction_slope: friction_slope
                    .component_mul(&tc.shaped_inertia)
                    .component_div(&elasticity.motor_inertia),
            },
        }
    }
}

/// The most terms of the series of [`SpringModes::exponential_forcing`] (each one solve): enough
/// to sum it to round-off for ‖hA‖ up to ≈ 5 (the j-th term is about ‖hA‖ʲ/(j+5)! × 120 of the
/// first), where a decaying mode's terms cancel by no more than e⁵ ≈ 150. A step whose series has
/// not converged by then is cut into substeps ([`crate::plant::Integrator::Rk4ExponentialModes`]).
pub const EXPONENTIAL_TERMS: usize = 30;

/// The series of [`SpringModes::exponential_forcing`] stops at a term below this fraction of the
/// sum: the tail left out is about 1e-10 of the correction T, itself below 1 % of what the step
/// adds while ‖hA‖ ≤ 1, so below 1e-12 of the step's increment — far below the method's error on
/// the rigid-body part (at the shipped arm's fastest mode, ωh = 0.9, the series stops after
/// about 10 terms; the fifth-order term of integrator 4 leaves out 7e-4 of the increment there).
pub const EXPONENTIAL_CUTOFF: f64 = 1e-10;

/// τ_J of rows y = (q, θ, q̇, θ̇): K(θ − q) + D(θ̇ − q̇).
#[inline]
fn torque(elasticity: &JointElasticity, y: &Rows) -> VectorJ {
    elasticity.stiffness.component_mul(&(y.1 - y.0)) + elasticity.damping.component_mul(&(y.3 - y.2))
}

/// A forcing of the motors that stands for the state increment Q w₀ + P u₀ + A Q w₁ + A² Q w₂,
/// with Q w = (0, w, 0, 0) in the motor-angle rows and P u = (0, 0, 0, u) in the motor-rate rows
/// (the plant turns it into rates and accelerations added to its stages).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MotorForcing {
    /// w₀ (rad), w₁ (rad·s), w₂ (rad·s²): A has units of 1/s.
    pub rate: [VectorJ; 3],
    /// u₀ (rad/s).
    pub acceleration: VectorJ,
}

impl SpringModes {
    /// `link_inertia`: the Cholesky factor of H* = H_m − H_bmᵀ H_b⁻¹ H_bm (free-floating base: the
    /// base reacts at fixed momentum) or of H_m (prescribed base).
    pub fn new(link_inertia: Cholesky<f64, Const<NJ>>) -> Self {
        let factor = link_inertia.unpack();
        Self { inverse_diagonal: factor.diagonal().map(|d| 1.0 / d), factor }
    }

    /// M⁻¹ τ by forward and backward substitution with L.
    #[inline]
    pub fn solve(&self, tau: &VectorJ) -> VectorJ {
        let (l, r) = (&self.factor, &self.inverse_diagonal);
        let mut y = VectorJ::zeros();
        for i in 0..NJ {
            let mut sum = tau[i];
            for j in 0..i {
                sum -= l[(i, j)] * y[j];
            }
            y[i] = sum * r[i];
        }
        let mut x = VectorJ::zeros();
        for i in (0..NJ).rev() {
            let mut sum = y[i];
            for j in i + 1..NJ {
                sum -= l[(j, i)] * x[j];
            }
            x[i] = sum * r[i];
        }
        x
    }

    /// A y: the subsystem's matrix applied to rows y = (q, θ, q̇, θ̇), one solve with the factor
    /// of M.
    #[inline]
    pub fn apply(&self, elasticity: &JointElasticity, friction_slope: &VectorJ, y: &Rows) -> Rows {
        let tau = torque(elasticity, y);
        (
            y.2,
            y.3,
            self.solve(&tau),
            -(tau + friction_slope.component_mul(&y.3)).component_div(&elasticity.motor_inertia),
        )
    }

    /// A y with the motors' rows of `motors`: rows y = (q, θ, q̇, θ̇), one solve.
    #[inline]
    pub fn apply_with(&self, elasticity: &JointElasticity, motors: &Motors, y: &Rows) -> Rows {
        let tau = torque(elasticity, y);
        let sigma = tau + motors.damping.component_mul(&(y.3 - y.2)) + motors.friction_slope.component_mul(&y.3);
        (y.2, y.3, self.solve(&tau), -sigma.component_div(&motors.inertia))
    }

    /// The whole remainder of the exponential beyond RK4's polynomial as a forcing of the motors:
    /// T = (e^{hA} − Σ_{m≤4} (hA)^m/m!) A⁻¹ k₁ = Σ_{m≥5} (h^m/m!) A^{m−1} k₁, with which RK4's
    /// one-step map on the subsystem is e^{hA} (`docs/model.md` §3, *The exponential joint-mode
    /// term*). T = A² y with y = Σ_{j≥2} (h^{j+3}/(j+3)!) A^j k₁, and any A² y is the forcing
    /// w₂ = K⁻¹ τ_J(y), w₁ = K⁻¹ (τ_J(Ay) + D c), c = B̃⁻¹ τ_J(y) + q̇(Ay),
    /// w₀ = −B̃⁻¹ (D_θ (θ̇ − q̇)(y) + F̃ θ̇(y)), u₀ = −B̃⁻¹ (D_θ + F̃) w₀, with the motors' rows of
    /// `motors` (passive: the rows of [`Self::fifth_order_forcing`] with a₂ = y, a₃ = A y, s = 1).
    /// The series is summed until a term falls below [`EXPONENTIAL_CUTOFF`] of the sum (positions
    /// and h × rates), at most [`EXPONENTIAL_TERMS`] terms: one solve each. Returns the forcing and the number of
    /// terms, [`EXPONENTIAL_TERMS`] if the series had not converged (the step is too long for
    /// the modes: the caller cuts it). `k1` is the derivative at the step's start on the rows (q, θ, q̇, θ̇): (q̇, θ̇, q̈, θ̈).
    pub fn exponential_forcing(
        &self,
        elasticity: &JointElasticity,
        motors: &Motors,
        h: f64,
        k1: &Rows,
    ) -> (MotorForcing, usize) {
        let (k, d, b) = (&elasticity.stiffness, &elasticity.damping, &motors.inertia);
        let apply = |y: &Rows| self.apply_with(elasticity, motors, y);
        let scale = |y: &Rows, c: f64| (y.0 * c, y.1 * c, y.2 * c, y.3 * c);
        let add = |x: &mut Rows, y: &Rows| {
            x.0 += y.0;
            x.1 += y.1;
            x.2 += y.2;
            x.3 += y.3;
        };
        // The size of a term: positions, and rates over one step.
        let size = |y: &Rows| y.0.amax().max(y.1.amax()).max(h * y.2.amax()).max(h * y.3.amax());
        let a1 = apply(k1);
        // t = (h^{j+3}/(j+3)!) A^j k₁ from j = 2.
        let mut t = scale(&apply(&a1), h.powi(5) / 120.0);
        let mut y = t;
        let mut at = apply(&t);
        let mut ay = at;
        let mut terms = 1;
        while terms < EXPONENTIAL_TERMS {
            let next = scale(&at, h / (terms + 5) as f64);
            if !(size(&next) > size(&y) * EXPONENTIAL_CUTOFF) {
                break;
            }
            t = next;
            add(&mut y, &t);
            at = apply(&t);
            add(&mut ay, &at);
            terms += 1;
        }
        let (dy, day) = (torque(elasticity, &y), torque(elasticity, &ay));
        let c = dy.component_div(b) + ay.2;
        let (d_theta, f) = (&motors.damping, &motors.friction_slope);
        let w0 = -(d_theta.component_mul(&(y.3 - y.2)) + f.component_mul(&y.3)).component_div(b);
        let forcing = MotorForcing {
            rate: [w0, (day + d.component_mul(&c)).component_div(k), dy.component_div(k)],
            acceleration: -(d_theta + f).component_mul(&w0).component_div(b),
        };
        (forcing, terms)
    }

    /// The fifth-order term of one step of size h as a forcing of the motors.
    ///
    /// Write the subsystem as x' = A x on x = (q, θ, q̇, θ̇), and let aᵢ = Aⁱ k₁ with k₁ = x' the
    /// derivative at the step's start (rates `q_dot`, `theta_dot`, accelerations `q_ddot`,
    /// `theta_ddot`); `friction_slope` is F. The term that RK4 leaves out of a step,
    /// T = (h⁵/120) A⁴ k₁ = s a₄, is exactly the returned forcing, with dᵢ = τ_J(aᵢ₋₁) and
    /// c₃ = (B⁻¹ + M⁻¹) d₃:
    ///
    /// ```text
    /// w₂ = s K⁻¹ d₃,   w₁ = s K⁻¹ (d₄ + D c₃),   w₀ = s (θ̇(a₃) + B⁻¹ d₃),   u₀ = −B⁻¹ F w₀.
    /// ```
    ///
    /// Row by row: q: M⁻¹K w₂ = s M⁻¹d₃; q̇: M⁻¹(K w₁ − D(B⁻¹ + M⁻¹)K w₂) = s M⁻¹d₄; θ: w₀ − B⁻¹K w₂
    /// = s θ̇(a₃); θ̇: u₀ − B⁻¹(K w₁ − D(B⁻¹ + M⁻¹)K w₂) + B⁻¹FB⁻¹K w₂ = −s B⁻¹(d₄ + F θ̇(a₃)).
    /// Without friction w₀ = u₀ = 0. Three solves with the factor of M.
    pub fn fifth_order_forcing(
        &self,
        elasticity: &JointElasticity,
        friction_slope: &VectorJ,
        h: f64,
        q_dot: &VectorJ,
        theta_dot: &VectorJ,
        q_ddot: &VectorJ,
        theta_ddot: &VectorJ,
    ) -> MotorForcing {
        let JointElasticity { stiffness: k, damping: d, motor_inertia: b } = elasticity;
        let torque = |y: &Rows| torque(elasticity, y);
        let apply = |y: &Rows| self.apply(elasticity, friction_slope, y);
        let a1 = apply(&(*q_dot, *theta_dot, *q_ddot, *theta_ddot));
        let a2 = apply(&a1);
        let a3 = apply(&a2);
        let (d3, d4) = (torque(&a2), torque(&a3));
        // a₃'s q̇ rows are M⁻¹ d₃.
        let c3 = d3.component_div(b) + a3.2;
        let s = h.powi(5) / 120.0;
        let w0 = (a3.3 + d3.component_div(b)) * s;
        MotorForcing {
            rate: [w0, (d4 + d.component_mul(&c3)).component_div(k) * s, d3.component_div(k) * s],
            acceleration: -friction_slope.component_mul(&w0).component_div(b),
        }
    }
}

/// The linear solve of a linearly implicit (Rosenbrock-W) step on the subsystem:
/// y = (I − a A)⁻¹ r on rows (q, θ, q̇, θ̇), a = γh, with the motors' rows of [`Motors`]
/// (`docs/model.md` §3, *The linearly implicit method*). With G = aK + D, E = G + D_θ and the
/// motors' diagonal Λ = B̃ + a(E + F̃), block elimination leaves one SPD solve with
///
/// ```text
/// S = M + diag(a G (B̃ + a F̃) / Λ)
/// ```
///
/// for the link-rate rows: with τ₀ = K(r_θ − r_q) and p = B̃ r_θ̇ − a τ₀,
/// δ = S⁻¹ a [τ₀ + G Λ⁻¹ (p − (B̃ + a F̃) r_q̇)], y_q̇ = r_q̇ + δ, y_θ̇ = Λ⁻¹(p + a E y_q̇),
/// y_q = r_q + a y_q̇, y_θ = r_θ + a y_θ̇. δ = a M⁻¹ τ_J(y) is the link-acceleration part of
/// a A y, which a free-floating base meets with the reaction −H_b⁻¹ H_bm δ (the plant adds it).
/// S is factored once per step (n × n, on the stack); each solve is two substitutions.
#[derive(Clone, Copy, Debug)]
pub struct LinearlyImplicit {
    /// S = M + diag(a G (B̃ + a F̃) / Λ), factored.
    s: SpringModes,
    a: f64,
    stiffness: VectorJ,
    /// G = aK + D.
    g: VectorJ,
    /// E = G + D_θ.
    e: VectorJ,
    /// B̃.
    inertia: VectorJ,
    /// B̃ + a F̃.
    motor_diagonal: VectorJ,
    /// 1 / Λ.
    inverse_lambda: VectorJ,
}

impl LinearlyImplicit {
    /// The solve for a = `a` (γh) of the subsystem with link inertia `modes` (M = L Lᵀ) and the
    /// motors' rows `motors`; `None` if S is not positive definite (not reached for M SPD, a ≥ 0
    /// and nonnegative K, D, D_θ, F̃).
    pub fn new(modes: &SpringModes, elasticity: &JointElasticity, motors: &Motors, a: f64) -> Option<Self> {
        let (k, d) = (&elasticity.stiffness, &elasticity.damping);
        let g = k * a + d;
        let e = g + motors.damping;
        let motor_diagonal = motors.inertia + motors.friction_slope * a;
        let inverse_lambda = (motor_diagonal + e * a).map(|v| 1.0 / v);
        let added = g.component_mul(&motor_diagonal).component_mul(&inverse_lambda) * a;
        // S = L Lᵀ + diag(added), symmetric.
        let l = &modes.factor;
        let mut s = MatrixJ::zeros();
        for i in 0..NJ {
            for j in 0..=i {
                let mut sum = 0.0;
                for m in 0..=j {
                    sum += l[(i, m)] * l[(j, m)];
                }
                s[(i, j)] = sum;
                s[(j, i)] = sum;
            }
            s[(i, i)] += added[i];
        }
        Some(LinearlyImplicit {
            s: SpringModes::new(s.cholesky()?),
            a,
            stiffness: *k,
            g,
            e,
            inertia: motors.inertia,
            motor_diagonal,
            inverse_lambda,
        })
    }

    /// y = (I − a A)⁻¹ r on rows (q, θ, q̇, θ̇), and δ = y_q̇ − r_q̇ (= a M⁻¹ τ_J(y)): one solve
    /// with the factor of S.
    #[inline]
    pub fn solve(&self, r: &Rows) -> (Rows, VectorJ) {
        let a = self.a;
        let tau0 = self.stiffness.component_mul(&(r.1 - r.0));
        let p = self.inertia.component_mul(&r.3) - tau0 * a;
        let inner = p - self.motor_diagonal.component_mul(&r.2);
        let delta = self.s.solve(&((tau0 + self.g.component_mul(&inner).component_mul(&self.inverse_lambda)) * a));
        let v = r.2 + delta;
        let w = (p + self.e.component_mul(&v) * a).component_mul(&self.inverse_lambda);
        ((r.0 + v * a, r.1 + w * a, v, w), delta)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, DVector};

    /// Joints that differ per joint, with damping, on a full SPD M: their elasticity, M's
    /// factor and M⁻¹.
    fn subsystem() -> (JointElasticity, SpringModes, MatrixJ) {
        let x = MatrixJ::from_fn(|i, j| ((i * 7 + j) as f64 * 0.37).sin());
        let m = x * x.transpose() + MatrixJ::identity() * 0.5;
        let el = JointElasticity {
            stiffness: VectorJ::from_fn(|i, _| 1.0e4 + 2.0e3 * i as f64),
            damping: VectorJ::from_fn(|i, _| 8.0 + 3.0 * i as f64),
            motor_inertia: VectorJ::from_fn(|i, _| 0.1 + 0.02 * i as f64),
        };
        (el, SpringModes::new(m.cholesky().unwrap()), m.try_inverse().unwrap())
    }

    /// Passive motors without and with a friction slope, and the torque controller's shaped
    /// motors with it.
    fn test_motors(el: &JointElasticity) -> [Motors; 3] {
        let slope = VectorJ::from_fn(|i, _| 50.0 * (i as f64 + 1.0));
        let shaped =
            TorqueControl { shaped_inertia: el.motor_inertia * 0.3, damping: VectorJ::from_fn(|i, _| 20.0 + i as f64) };
        [Motors::of(el, None, &VectorJ::zeros()), Motors::of(el, None, &slope), Motors::of(el, Some(&shaped), &slope)]
    }

    /// The subsystem's explicit 4n × 4n matrix on rows and columns (q, θ, q̇, θ̇), with the
    /// motors' rows of `motors` and M⁻¹ = `inverse`.
    fn explicit_matrix(el: &JointElasticity, motors: &Motors, inverse: &MatrixJ) -> DMatrix<f64> {
        let n = NJ;
        let diag = |v: &VectorJ| MatrixJ::from_diagonal(v);
        let (k, d) = (diag(&el.stiffness), diag(&el.damping));
        let (b, dt, f) = (diag(&motors.inertia.map(|v| 1.0 / v)), diag(&motors.damping), diag(&motors.friction_slope));
        let mut a = DMatrix::<f64>::zeros(4 * n, 4 * n);
        let mut put = |r: usize, c: usize, blk: &MatrixJ| a.view_mut((n * r, n * c), (n, n)).copy_from(blk);
        put(0, 2, &MatrixJ::identity());
        put(1, 3, &MatrixJ::identity());
        put(2, 0, &(-inverse * k));
        put(2, 1, &(inverse * k));
        put(2, 2, &(-inverse * d));
        put(2, 3, &(inverse * d));
        put(3, 0, &(b * k));
        put(3, 1, &(-b * k));
        put(3, 2, &(b * (d + dt)));
        put(3, 3, &(-b * (d + dt + f)));
        a
    }

    /// The exponential forcing reproduces Σ_{m≥5} (h^m/m!) A^{m−1} k₁ of the explicit 4n×4n
    /// subsystem matrix, for a full SPD M, passive motors with a friction slope and the torque
    /// controller's shaped motors, at steps where ‖hA‖ is ≈ 1.6 and ≈ 3.2, and says when the
    /// series does not converge (‖hA‖ ≈ 60).
    #[test]
    fn exponential_forcing_is_the_whole_remainder() {
        let n = NJ;
        let (el, modes, inverse) = subsystem();
        for motors in test_motors(&el) {
            let a = explicit_matrix(&el, &motors, &inverse);
            let state = DVector::from_fn(4 * n, |i, _| 1e-3 * ((i as f64) * 1.3).cos());
            let k1 = &a * &state;
            let part = |v: &DVector<f64>, r: usize| VectorJ::from_fn(|i, _| v[n * r + i]);
            // ‖hA‖ up to ≈ 1.6 and ≈ 3.2 (the largest rate: the friction slope over the motor
            // inertia, 1.6e3 /s).
            for h in [1e-3, 2e-3] {
                // The series to far below round-off.
                let mut expected = DVector::<f64>::zeros(4 * n);
                let mut term = &k1 * h; // (h^m/m!) A^{m−1} k₁ at m = 1
                for m in 2..=80 {
                    term = &a * term * (h / m as f64);
                    if m >= 5 {
                        expected += &term;
                    }
                }
                let rows = (part(&k1, 0), part(&k1, 1), part(&k1, 2), part(&k1, 3));
                let (forcing, terms) = modes.exponential_forcing(&el, &motors, h, &rows);
                let put_rows = |r: usize, w: &VectorJ| {
                    DVector::from_fn(4 * n, |i, _| if (n * r..n * r + n).contains(&i) { w[i - n * r] } else { 0.0 })
                };
                let [w0, w1, w2] = forcing.rate;
                let got = put_rows(1, &w0)
                    + put_rows(3, &forcing.acceleration)
                    + &a * put_rows(1, &w1)
                    + &a * &a * put_rows(1, &w2);
                // The tail left out (the cut-off, 1e-10 of the sum) and round-off.
                let err = (&got - &expected).amax() / expected.amax();
                assert!(err < 1e-9, "h = {h}, {motors:?}: relative difference {err:e} ({terms} terms)");
                assert!(terms < EXPONENTIAL_TERMS, "h = {h}: {terms} terms");
            }
            // At ‖hA‖ ≈ 20 the series does not converge within the terms: said so.
            let rows = (part(&k1, 0), part(&k1, 1), part(&k1, 2), part(&k1, 3));
            if motors.friction_slope != VectorJ::zeros() {
                assert_eq!(modes.exponential_forcing(&el, &motors, 4e-2, &rows).1, EXPONENTIAL_TERMS);
            }
        }
    }

    /// The linearly implicit solve is (I − aA)⁻¹ of the explicit 4n × 4n subsystem matrix,
    /// passive with and without a friction slope and with the shaped motors, from a = 1e-5
    /// (‖aA‖ ≈ 0.02) to a = 1 (‖aA‖ ≈ 1e3, far beyond what an explicit method could take), and
    /// δ is the link-rate part of y − r.
    #[test]
    fn linearly_implicit_solve_inverts_i_minus_a_a() {
        let n = NJ;
        let (el, modes, inverse) = subsystem();
        for motors in test_motors(&el) {
            let a = explicit_matrix(&el, &motors, &inverse);
            let part = |v: &DVector<f64>, r: usize| VectorJ::from_fn(|i, _| v[n * r + i]);
            let r = DVector::from_fn(4 * n, |i, _| ((i as f64) * 0.9).sin() * 10f64.powi((i / n) as i32));
            for step in [1e-5, 1e-3, 1.0] {
                let w = DMatrix::<f64>::identity(4 * n, 4 * n) - &a * step;
                let solve = LinearlyImplicit::new(&modes, &el, &motors, step).unwrap();
                let (y, delta) = solve.solve(&(part(&r, 0), part(&r, 1), part(&r, 2), part(&r, 3)));
                let got = DVector::from_fn(4 * n, |i, _| [y.0, y.1, y.2, y.3][i / n][i % n]);
                // The residual of the explicit system, relative to its terms: round-off of the
                // elimination, a few ulp times the condition of S (≤ 1e3 here).
                let residual = (&w * &got - &r).amax() / (w.abs() * got.abs()).amax();
                assert!(residual < 1e-13, "a = {step}, {motors:?}: residual {residual:e}");
                // δ is y_q̇ − r_q̇ up to the rounding of that sum.
                assert!((delta - (y.2 - part(&r, 2))).amax() <= 1e-15 * y.2.amax().max(part(&r, 2).amax()));
            }
        }
    }

    /// The forcing reproduces (h⁵/120) A⁴ k₁ of the explicit 28×28 subsystem matrix to round-off,
    /// for a full SPD M and joint parameters that differ per joint, with damping and with and
    /// without a friction slope.
    #[test]
    fn forcing_is_the_fifth_order_term() {
        let (el, modes, n) = subsystem();
        let diag = |v: &VectorJ| MatrixJ::from_diagonal(v);
        let (k, d, b) = (diag(&el.stiffness), diag(&el.damping), diag(&el.motor_inertia.map(|v| 1.0 / v)));
        for slope in [VectorJ::zeros(), VectorJ::from_fn(|i, _| 50.0 * (i as f64 + 1.0))] {
            let f = diag(&slope);
            // Rows and columns (q, θ, q̇, θ̇).
            let mut a = DMatrix::<f64>::zeros(28, 28);
            let mut put = |r: usize, c: usize, blk: &MatrixJ| a.view_mut((7 * r, 7 * c), (7, 7)).copy_from(blk);
            put(0, 2, &MatrixJ::identity());
            put(1, 3, &MatrixJ::identity());
            put(2, 0, &(-n * k));
            put(2, 1, &(n * k));
            put(2, 2, &(-n * d));
            put(2, 3, &(n * d));
            put(3, 0, &(b * k));
            put(3, 1, &(-b * k));
            put(3, 2, &(b * d));
            put(3, 3, &(-b * (d + f)));
            let state = DVector::from_fn(28, |i, _| 1e-3 * ((i as f64) * 1.3).cos());
            let k1 = &a * &state;
            let h: f64 = 1e-3;
            let expected = &a * &a * &a * &a * &k1 * (h.powi(5) / 120.0);
            let part = |v: &DVector<f64>, r: usize| VectorJ::from_fn(|i, _| v[7 * r + i]);
            let forcing =
                modes.fifth_order_forcing(&el, &slope, h, &part(&k1, 0), &part(&k1, 1), &part(&k1, 2), &part(&k1, 3));
            let rows = |r: usize, w: &VectorJ| {
                DVector::from_fn(28, |i, _| if (7 * r..7 * r + 7).contains(&i) { w[i - 7 * r] } else { 0.0 })
            };
            let [w0, w1, w2] = forcing.rate;
            let got = rows(1, &w0) + rows(3, &forcing.acceleration) + &a * rows(1, &w1) + &a * &a * rows(1, &w2);
            let err = (&got - &expected).amax() / expected.amax();
            // The same sums in another order: round-off, a few ulp of the largest term (measured
            // 5e-16 and 7e-16).
            assert!(err < 1e-14, "friction slope {slope:?}: relative difference {err:e}");
            assert!(expected.amax() > 0.0);
            if slope == VectorJ::zeros() {
                assert_eq!((w0, forcing.acceleration), (VectorJ::zeros(), VectorJ::zeros()));
            }
        }
    }
}
