//! The linearly implicit method [`crate::plant::Integrator::RosenbrockW`] (ROS34PW2 on the joint modes) and
//! its momentum projection (`docs/model.md` §3, *The linearly implicit method*, *The momentum
//! projection*).

use crate::error::{Error, Result};
use crate::plant::integrator::{diverged, non_finite_state};
use crate::plant::spring_modes::{LinearlyImplicit, Motors, Rows};
use crate::plant::state::{NU, Q, THETA, THETA_DOT};
use crate::plant::{FactoredInertia, Kinematics, Plant, PlantInput, PlantState, StateVector, StepStart};
use crate::robot::{VectorJ, NJ};
use nalgebra::Vector6;

impl Plant {
    /// One step of [`crate::plant::Integrator::RosenbrockW`] with flexible joints (`docs/model.md` §3, *The
    /// linearly implicit method*): with the state's derivative f, A the joint springs' linear
    /// subsystem at `state` (H factored there: `start.factored`, or factored here) and
    /// W = I − γhA,
    ///
    /// ```text
    /// W κᵢ = f(x₀ + h Σⱼ αᵢⱼ κⱼ) + h A Σⱼ γᵢⱼ κⱼ   (j < i),   x₁ = x₀ + h Σᵢ bᵢ κᵢ,
    /// ```
    ///
    /// the coefficients of [`ROS34PW2`]. A acts on the joints' rows (q, θ, q̇, θ̇) and, free
    /// floating, meets a link acceleration δ with the base's reaction −H_b⁻¹ H_bm δ (the base
    /// acceleration of eq. 1 at fixed momentum, with which M = H*), so that every A term and
    /// every solve leaves the momentum of the start's configuration as the plant's evaluations
    /// left it; the base pose rows are not in A. The stages' configurations are not the start's,
    /// so that keeps the momentum to the method's error only (3.2e-10 over the default run of the
    /// shipped arm); when nothing outside the system acts, the end state's base rates are
    /// projected onto the start's momentum (`docs/model.md` §3, *The momentum projection*) and
    /// the forward kinematics of the end state are returned. The first stage is the plant's derivative at
    /// `state` (the one handed over as [`StepStart::derivative`], if any). The base quaternion is
    /// re-normalized at the end of the step. No heap allocation.
    pub(super) fn step_rosenbrock_w(
        &mut self,
        state: &mut PlantState,
        input: &PlantInput,
        h: f64,
        start: &StepStart,
    ) -> Result<Option<Kinematics>> {
        let x = state.0;
        let diverged = |e: Error| diverged(e, h);
        let mut own = None;
        let handed = self.factor_for(state, start.factored);
        let (kinematics, factored) = match handed {
            Some(f) => (start.kinematics, f),
            None => {
                let kinematics = self.kinematics_of(state, start.kinematics.as_ref());
                let factored: &FactoredInertia = self.factor_inertia_into(&kinematics, &mut own).map_err(diverged)?;
                (Some(kinematics), factored)
            }
        };
        let method = &ROS34PW2;
        let mut k = [StateVector::zeros(); 4];
        self.checked_start_derivative_into(
            state,
            input,
            start.derivative,
            kinematics.as_ref(),
            Some(factored),
            &mut None,
            &mut k[0],
        )
        .map_err(diverged)?;
        let modes = factored.spring_modes();
        let theta_dot = crate::plant::state::rows::<NJ>(&k[0], THETA);
        // docs/model.md §7: the motors' friction slope at the start (exactly zero without friction).
        let slope = if self.friction_active { self.friction.slope(&theta_dot) } else { VectorJ::zeros() };
        let el = self.config.elasticity;
        let motors = Motors::of(&el, self.config.torque_control.as_ref(), &slope);
        let solve = LinearlyImplicit::new(modes, &el, &motors, method.gamma * h)
            .ok_or_else(|| diverged(not_positive_iteration_matrix()))?;
        let base = match factored {
            FactoredInertia::FreeFloating { base, .. } => Some(base),
            FactoredInertia::Prescribed { .. } => None,
        };
        // docs/model.md §3, *The momentum projection*: the momentum the step must keep, when
        // nothing outside the system acts on it over the step.
        let conserved = base.is_some()
            && self.config.gravity == nalgebra::Vector3::zeros()
            && input.base_wrench == Vector6::zeros()
            && input.flange_wrench == Vector6::zeros();
        let kept = match kinematics {
            Some(k) if conserved && self.holds(&k) => {
                Some(self.velocities(&k, &state.nu()).map_err(diverged)?.momentum())
            }
            _ if conserved => Some(self.momentum(state)),
            _ => None,
        };
        let joint_rows = |x: &StateVector| -> Rows {
            let part = |at: usize| crate::plant::state::rows::<NJ>(x, at);
            (part(Q), part(THETA), part(NU + 6), part(THETA_DOT))
        };
        for i in 0..4 {
            let (done, rest) = k.split_at_mut(i);
            let r = &mut rest[0];
            if i > 0 {
                self.evaluate_stage(&x, done, &method.alpha[i], h, input, r).map_err(diverged)?;
                // r += h A Σⱼ γᵢⱼ κⱼ.
                let mut c = StateVector::zeros();
                for (kj, &g) in done.iter().zip(&method.gamma_off[i]) {
                    c.axpy(g, kj, 1.0);
                }
                let ac = modes.apply_with(&el, &motors, &joint_rows(&c));
                let reaction = base.map(|b| b.reaction(&ac.2));
                add_rows(r, &ac, reaction.as_ref(), h);
            }
            // κᵢ = W⁻¹ r: the joints' rows by the solve, the base rates with the reaction to δ.
            let (y, delta) = solve.solve(&joint_rows(r));
            let reaction = base.map(|b| b.reaction(&delta));
            set_rows(r, &y, reaction.as_ref());
        }
        let mut next = x;
        for (ki, &b) in k.iter().zip(&method.b) {
            next.axpy(b * h, ki, 1.0);
        }
        // Committed only whole: a failed projection leaves `state` as it was.
        let mut out = *state;
        self.finish_step(&mut out, next, h)?;
        let end = match kept {
            Some(momentum) => Some(self.project_momentum(&mut out, &momentum, h)?),
            None => None,
        };
        *state = out;
        Ok(end)
    }

    /// Brings the momentum of `state` back to `momentum` by its base rates alone
    /// ([`base_rates_to_momentum`], `docs/model.md` §3, *The momentum projection*): the
    /// configuration and the joints' rates stay as the step left them.
    /// Returns the forward kinematics of `state`, which the projection leaves in the workspace.
    fn project_momentum(&mut self, state: &mut PlantState, momentum: &Vector6<f64>, h: f64) -> Result<Kinematics> {
        let kinematics = self.forward_kinematics(state);
        let delta = {
            let velocities = self.velocities(&kinematics, &state.nu())?;
            velocities.base_rates_to_momentum(momentum).ok_or_else(|| non_finite_state(h))?
        };
        if !delta.iter().all(|v| v.is_finite()) {
            return Err(non_finite_state(h));
        }
        let mut rates = state.0.fixed_rows_mut::<6>(NU);
        rates += delta;
        Ok(kinematics)
    }
}

/// Adds `scale` × (rows `y` (q, θ, q̇, θ̇) and, free floating, the base acceleration `base`) to
/// the state vector `x`.
#[inline(always)]
fn add_rows(x: &mut StateVector, y: &Rows, base: Option<&Vector6<f64>>, scale: f64) {
    let mut add = |at: usize, v: &VectorJ| {
        let mut rows = x.fixed_rows_mut::<NJ>(at);
        rows.axpy(scale, v, 1.0);
    };
    add(Q, &y.0);
    add(THETA, &y.1);
    add(NU + 6, &y.2);
    add(THETA_DOT, &y.3);
    if let Some(b) = base {
        let mut rows = x.fixed_rows_mut::<6>(NU);
        rows.axpy(scale, b, 1.0);
    }
}

/// Writes rows `y` (q, θ, q̇, θ̇) into the state vector `x` and, free floating, adds the base
/// acceleration `base` to its base rates.
#[inline(always)]
fn set_rows(x: &mut StateVector, y: &Rows, base: Option<&Vector6<f64>>) {
    x.fixed_rows_mut::<NJ>(Q).copy_from(&y.0);
    x.fixed_rows_mut::<NJ>(THETA).copy_from(&y.1);
    x.fixed_rows_mut::<NJ>(NU + 6).copy_from(&y.2);
    x.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(&y.3);
    if let Some(b) = base {
        let mut rows = x.fixed_rows_mut::<6>(NU);
        rows += b;
    }
}

/// The error of a linearly implicit step whose iteration matrix is not positive definite (not
/// reached: M is, and the added diagonal is nonnegative).
#[cold]
fn not_positive_iteration_matrix() -> Error {
    Error::Numerical {
        context: "plant".into(),
        reason: "the iteration matrix M + γh(…) is not positive definite".into(),
    }
}

/// Coefficients of a Rosenbrock-W method with 4 stages in the form of Hairer and Wanner
/// (IV.7.4) with κ = k/h: W κᵢ = f(x₀ + h Σⱼ αᵢⱼ κⱼ) + h A Σⱼ γᵢⱼ κⱼ, W = I − γhA,
/// x₁ = x₀ + h Σ bᵢ κᵢ.
pub(crate) struct RosenbrockTableau {
    pub(crate) gamma: f64,
    pub(crate) alpha: [[f64; 4]; 4],
    /// γᵢⱼ, j < i (the diagonal is `gamma`).
    pub(crate) gamma_off: [[f64; 4]; 4],
    pub(crate) b: [f64; 4],
}

/// ROS34PW2 (Rang and Angermann, BIT 45 (2005) 761–787, Table 4.4): order 3 as a W-method
/// (for any A, so that the joint-mode subsystem stands in for the Jacobian), L-stable
/// (R(∞) = 0), γ the L-stable root of the order-3 condition; `tests::ros34pw2_is_a_w_method_of_order_3`
/// checks the W-method order conditions.
#[allow(clippy::excessive_precision)] // the published digits
pub(crate) const ROS34PW2: RosenbrockTableau = RosenbrockTableau {
    gamma: 4.3586652150845900e-1,
    alpha: [
        [0.0; 4],
        [8.7173304301691801e-1, 0.0, 0.0, 0.0],
        [8.4457060015369423e-1, -1.1299064236484185e-1, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
    ],
    gamma_off: [
        [0.0; 4],
        [-8.7173304301691801e-1, 0.0, 0.0, 0.0],
        [-9.0338057013044082e-1, 5.4180672388095326e-2, 0.0, 0.0],
        [2.4212380706095346e-1, -1.2232505839045147, 5.4526025533510214e-1, 0.0],
    ],
    b: [2.4212380706095346e-1, -1.2232505839045147, 1.5452602553351020, 4.3586652150845900e-1],
};

#[cfg(test)]
mod tests {
    use super::ROS34PW2;

    /// The order conditions of a Rosenbrock-W method up to order 3 (Hairer and Wanner IV.7,
    /// Table 7.1 with the W-method's extra trees; β = α + Γ, with γ on the diagonal): they hold
    /// for any A, not only for the Jacobian, which is why the joint subsystem may stand in for
    /// it. And its stability function R(z) = 1 + z bᵀ(I − zβ)⁻¹1 vanishes at infinity
    /// (L-stable), so a mode at ‖hA‖ = 18 (the 12-joint chain at 1 ms) is damped.
    #[test]
    fn ros34pw2_is_a_w_method_of_order_3() {
        let m = &ROS34PW2;
        let mut beta = m.gamma_off;
        for (i, row) in beta.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                *v += m.alpha[i][j];
            }
            row[i] = m.gamma;
        }
        let alpha_sum: [f64; 4] = core::array::from_fn(|i| m.alpha[i].iter().sum());
        let times = |a: &[[f64; 4]; 4], v: &[f64; 4]| -> [f64; 4] {
            core::array::from_fn(|i| (0..4).map(|j| a[i][j] * v[j]).sum())
        };
        let strictly = |a: &[[f64; 4]; 4]| -> [[f64; 4]; 4] {
            core::array::from_fn(|i| core::array::from_fn(|j| if j < i { a[i][j] } else { 0.0 }))
        };
        let dot = |u: &[f64; 4], v: &[f64; 4]| -> f64 { (0..4).map(|i| u[i] * v[i]).sum() };
        let (b, one, g) = (&m.b, [1.0; 4], m.gamma);
        let (a, bs) = (strictly(&m.alpha), strictly(&beta));
        let a1 = times(&a, &one);
        let b1 = times(&bs, &one);
        let sq: [f64; 4] = core::array::from_fn(|i| alpha_sum[i] * alpha_sum[i]);
        // Written with the strictly lower parts (β'ᵢⱼ = βᵢⱼ for j < i), as in Hairer–Wanner.
        let conditions = [
            (dot(b, &one), 1.0),
            (dot(b, &b1), 0.5 - g),
            (dot(b, &a1), 0.5),
            (dot(b, &sq), 1.0 / 3.0),
            (dot(b, &times(&bs, &b1)), 1.0 / 6.0 - g + g * g),
            (dot(b, &times(&bs, &a1)), 1.0 / 6.0 - g / 2.0),
            (dot(b, &times(&a, &b1)), 1.0 / 6.0 - g / 2.0),
            (dot(b, &times(&a, &a1)), 1.0 / 6.0),
        ];
        for (i, (got, want)) in conditions.iter().enumerate() {
            // The published 17 digits: a few ulp.
            assert!((got - want).abs() < 1e-15, "condition {i}: {got} against {want}");
        }
        // R(z) = 1 + z bᵀ(I − zβ)⁻¹ 1 at z = −18 and z → −∞ (forward substitution).
        let r = |z: f64| -> f64 {
            let mut y = [0.0; 4];
            for i in 0..4 {
                let sum: f64 = 1.0 + (0..i).map(|j| z * beta[i][j] * y[j]).sum::<f64>();
                y[i] = sum / (1.0 - z * g);
            }
            1.0 + z * dot(b, &y)
        };
        assert!(r(-18.0).abs() < 0.2, "R(-18) = {}", r(-18.0));
        assert!(r(-1e12).abs() < 1e-9, "R(-inf) = {}", r(-1e12));
    }
}
