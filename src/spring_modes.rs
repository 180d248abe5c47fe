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
