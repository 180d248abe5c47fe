//! The joint springs' linear subsystem at a configuration (`docs/model.md` §3): the joint-side
//! flexible-joint model with the link inertia held,
//!
//! ```text
//! M q̈ = τ_J,   B θ̈ = −τ_J,   τ_J = K(θ − q) + D(θ̇ − q̇),
//! ```
//!
//! M = H* (eq. 2) with a free-floating base, H_m with a prescribed one. Its joint modes (32–141 Hz
//! for the default arm) are what an RK4 step of 1 ms misses: RK4's stability polynomial stops at
//! z⁴/24. [`SpringModes::fifth_order_forcing`] gives the missing term z⁵/120 as a forcing of the
//! motor angles, which [`crate::plant::Integrator::Rk4JointModes`] adds to RK4's stages.

use nalgebra::{Cholesky, U7};

use crate::flexible_joint::JointElasticity;
use crate::multibody::Vector7;

/// The factored link inertia M that the joint springs drive.
#[derive(Clone, Copy, Debug)]
pub struct SpringModes {
    link_inertia: Cholesky<f64, U7>,
}

impl SpringModes {
    /// `link_inertia`: the Cholesky factor of H* = H_m − H_bmᵀ H_b⁻¹ H_bm (free-floating base: the
    /// base reacts at fixed momentum) or of H_m (prescribed base).
    pub fn new(link_inertia: Cholesky<f64, U7>) -> Self {
        Self { link_inertia }
    }

    /// The fifth-order term of one step of size h as a forcing of the motor angles.
    ///
    /// Write the subsystem as x' = A x on x = (q, θ, q̇, θ̇), and let Q f = (0, f, 0, 0) inject a
    /// motor-angle rate f. The term that RK4 leaves out of a step, (h⁵/120) A⁴ k₁ with k₁ = x' the
    /// derivative at the step's start (rates `q_dot`, `theta_dot`, accelerations `q_ddot`,
    /// `theta_ddot`), is exactly `A Q w₁ + A² Q w₂` with the returned (w₁, w₂):
    ///
    /// ```text
    /// w₂ = (h⁵/120) K⁻¹ d₃,   w₁ = (h⁵/120) K⁻¹ (d₄ + D c₃),   cᵢ = (B⁻¹ + M⁻¹) dᵢ,
    /// d₁ = K(θ̇ − q̇) + D(θ̈ − q̈),   d₂ = K(θ̈ − q̈) − D c₁,   d₃ = −K c₁ − D c₂,   d₄ = −K c₂ − D c₃,
    /// ```
    ///
    /// where dᵢ = δτ_J(Aⁱ⁻¹k₁), the i-th derivative of τ_J in the linear model, and cᵢ the
    /// deflection acceleration θ̈ − q̈ it causes. The rows of A⁴k₁ are q: M⁻¹d₃, θ: −B⁻¹d₃,
    /// q̇: M⁻¹d₄, θ̇: −B⁻¹d₄; those of A Q w₁ + A² Q w₂ are q: M⁻¹K w₂, θ: −B⁻¹K w₂,
    /// q̇: M⁻¹(K w₁ − D(B⁻¹ + M⁻¹)K w₂), θ̇: −B⁻¹(K w₁ − D(B⁻¹ + M⁻¹)K w₂); they agree row by row.
    /// Three solves with the factor of M.
    pub fn fifth_order_forcing(
        &self,
        elasticity: &JointElasticity,
        h: f64,
        q_dot: &Vector7,
        theta_dot: &Vector7,
        q_ddot: &Vector7,
        theta_ddot: &Vector7,
    ) -> (Vector7, Vector7) {
        let JointElasticity { stiffness: k, damping: d, motor_inertia: b } = elasticity;
        // (B⁻¹ + M⁻¹) τ: the deflection acceleration θ̈ − q̈ a spring torque τ causes.
        let compliance = |tau: &Vector7| tau.component_div(b) + self.link_inertia.solve(tau);
        let d1 = k.component_mul(&(theta_dot - q_dot)) + d.component_mul(&(theta_ddot - q_ddot));
        let c1 = compliance(&d1);
        let d2 = k.component_mul(&(theta_ddot - q_ddot)) - d.component_mul(&c1);
        let c2 = compliance(&d2);
        let d3 = -(k.component_mul(&c1) + d.component_mul(&c2));
        let c3 = compliance(&d3);
        let d4 = -(k.component_mul(&c2) + d.component_mul(&c3));
        let s = h.powi(5) / 120.0;
        let w2 = d3.component_div(k) * s;
        let w1 = (d4 + d.component_mul(&c3)).component_div(k) * s;
        (w1, w2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::multibody::Matrix7;
    use nalgebra::{DMatrix, DVector};

    /// The forcing reproduces (h⁵/120) A⁴ k₁ of the explicit 28×28 subsystem matrix to round-off,
    /// for a full SPD M and joint parameters that differ per joint (damping included, D ≠ 0).
    #[test]
    fn forcing_is_the_fifth_order_term() {
        let x = Matrix7::from_fn(|i, j| ((i * 7 + j) as f64 * 0.37).sin());
        let m = x * x.transpose() + Matrix7::identity() * 0.5;
        let el = JointElasticity {
            stiffness: Vector7::from_fn(|i, _| 1.0e4 + 2.0e3 * i as f64),
            damping: Vector7::from_fn(|i, _| 8.0 + 3.0 * i as f64),
            motor_inertia: Vector7::from_fn(|i, _| 0.1 + 0.02 * i as f64),
        };
        let modes = SpringModes::new(m.cholesky().unwrap());
        let n = m.try_inverse().unwrap();
        let (k, d, b) = (Matrix7::from_diagonal(&el.stiffness), Matrix7::from_diagonal(&el.damping), {
            Matrix7::from_diagonal(&el.motor_inertia.map(|v| 1.0 / v))
        });
        // Rows and columns (q, θ, q̇, θ̇).
        let mut a = DMatrix::<f64>::zeros(28, 28);
        let mut put = |r: usize, c: usize, blk: &Matrix7| a.view_mut((7 * r, 7 * c), (7, 7)).copy_from(blk);
        put(0, 2, &Matrix7::identity());
        put(1, 3, &Matrix7::identity());
        put(2, 0, &(-n * k));
        put(2, 1, &(n * k));
        put(2, 2, &(-n * d));
        put(2, 3, &(n * d));
        put(3, 0, &(b * k));
        put(3, 1, &(-b * k));
        put(3, 2, &(b * d));
        put(3, 3, &(-b * d));
        let state = DVector::from_fn(28, |i, _| 1e-3 * ((i as f64) * 1.3).cos());
        let k1 = &a * &state;
        let h: f64 = 1e-3;
        let expected = &a * &a * &a * &a * &k1 * (h.powi(5) / 120.0);
        let part = |v: &DVector<f64>, r: usize| Vector7::from_fn(|i, _| v[7 * r + i]);
        let (w1, w2) = modes.fifth_order_forcing(&el, h, &part(&k1, 0), &part(&k1, 1), &part(&k1, 2), &part(&k1, 3));
        let inject = |w: &Vector7| DVector::from_fn(28, |i, _| if (7..14).contains(&i) { w[i - 7] } else { 0.0 });
        let got = &a * inject(&w1) + &a * &a * inject(&w2);
        let err = (&got - &expected).amax() / expected.amax();
        // The same sums in another order: round-off, a few ulp of the largest term (measured 5e-16).
        assert!(err < 1e-14, "relative difference {err:e}");
        assert!(expected.amax() > 0.0);
    }
}
