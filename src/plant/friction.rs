//! Joint friction (`docs/model.md` §7): per joint, Coulomb plus viscous friction with a smooth
//! zero-velocity regularization by tanh,
//!
//! τ_f,i(v) = F_c,i · tanh(v / v_s) + F_v,i · v,
//!
//! acting against the rate v of the friction surface: the motor rate θ̇ with flexible joints
//! (`B θ̈ + τ_J + τ_f(θ̇) = τ_m`), the joint rate q̇ with rigid joints (`τ_J = τ_m − τ_f(q̇)`).
//!
//! Why tanh and not a Stribeck curve: tanh is smooth (the RK4 plant needs a smooth right-hand
//! side), monotone and odd, so τ_f(v)·v ≥ 0 for every v and every slope dτ_f/dv is ≥ 0: the
//! friction only ever dissipates and never destabilizes a rest point. A Stribeck curve adds a
//! velocity-weakening dip (negative slope between stiction and Coulomb level) that feeds energy
//! into small oscillations (stick–slip) and needs two more parameters per joint that the paper
//! does not give; the paper's explanation of its measured errors (§5) only needs a Coulomb level
//! that the impedance controller must overcome. The price of any smooth law: no true sticking —
//! under a load below F_c a joint creeps at v_s · artanh(τ/F_c), so v_s must be small against the
//! rates of the manoeuvre.

use crate::error::{Domain, Quantity, Result};
use crate::robot::VectorJ;

/// The fields of [`JointFriction`], as its check names them (the servicer names each by its
/// parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrictionField {
    Coulomb,
    Viscous,
    SmoothingVelocity,
}

impl FrictionField {
    pub const ALL: [FrictionField; 3] =
        [FrictionField::Coulomb, FrictionField::Viscous, FrictionField::SmoothingVelocity];

    /// What the law admits: F_c ≥ 0, F_v ≥ 0, v_s > 0.
    pub fn domain(self) -> Domain {
        match self {
            FrictionField::Coulomb | FrictionField::Viscous => Domain::NonNegative,
            FrictionField::SmoothingVelocity => Domain::Positive,
        }
    }
}

impl Quantity for FrictionField {
    fn words(&self) -> &'static str {
        match self {
            FrictionField::Coulomb => "Coulomb friction",
            FrictionField::Viscous => "viscous friction",
            FrictionField::SmoothingVelocity => "friction smoothing velocity",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [FrictionField; 3] = FrictionField::ALL;
        &ALL[*self as usize]
    }
}

/// Coulomb and viscous coefficients per joint and the regularization velocity. Zero friction
/// (the default of the variable table) gives a torque of exactly +0.0, so that every result
/// without friction is the same, bit for bit, as without this module.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct JointFriction {
    /// F_c (N·m), ≥ 0.
    pub coulomb: VectorJ,
    /// F_v (N·m·s/rad), ≥ 0.
    pub viscous: VectorJ,
    /// v_s (rad/s), > 0: the rate at which the Coulomb term reaches tanh(1) = 76 % of F_c.
    pub smoothing_velocity: f64,
}

impl JointFriction {
    /// No friction (v_s = 1e-3 rad/s, the table's start value, for when coefficients are set).
    pub fn none() -> Self {
        JointFriction { coulomb: VectorJ::zeros(), viscous: VectorJ::zeros(), smoothing_velocity: 1e-3 }
    }

    /// Checks each field against its [`FrictionField::domain`]: F_c ≥ 0, F_v ≥ 0, v_s > 0, all
    /// finite.
    pub fn validate(&self) -> Result<()> {
        FrictionField::ALL.into_iter().try_for_each(|f| {
            let domain = f.domain();
            match f {
                FrictionField::Coulomb => domain.check_each(f, self.coulomb.as_slice()),
                FrictionField::Viscous => domain.check_each(f, self.viscous.as_slice()),
                FrictionField::SmoothingVelocity => domain.check(f, self.smoothing_velocity),
            }
        })
    }

    /// Whether any coefficient is non-zero.
    pub fn is_active(&self) -> bool {
        // Over slices, without short-circuit: this is asked at every plant evaluation.
        let (c, v) = (self.coulomb.as_slice(), self.viscous.as_slice());
        c.iter().zip(v).fold(false, |any, (&c, &v)| any | (c != 0.0) | (v != 0.0))
    }

    /// Friction torque τ_f(v) = F_c tanh(v/v_s) + F_v v (N·m) at rates `rate`, to be subtracted
    /// from the torque that drives the friction surface. Exactly +0.0 when inactive.
    #[inline]
    pub fn torque(&self, rate: &VectorJ) -> VectorJ {
        if !self.is_active() {
            return VectorJ::zeros();
        }
        let inv_vs = 1.0 / self.smoothing_velocity;
        VectorJ::from_fn(|i, _| self.coulomb[i] * (rate[i] * inv_vs).tanh() + self.viscous[i] * rate[i])
    }

    /// Slope dτ_f/dv = F_c (1 − tanh²(v/v_s))/v_s + F_v (N·m·s/rad) at rates `rate`: the damping
    /// the friction adds to the rate dynamics there (`docs/model.md` §3, the joint-mode term).
    pub fn slope(&self, rate: &VectorJ) -> VectorJ {
        let inv_vs = 1.0 / self.smoothing_velocity;
        VectorJ::from_fn(|i, _| {
            let t = (rate[i] * inv_vs).tanh();
            self.coulomb[i] * (1.0 - t * t) * inv_vs + self.viscous[i]
        })
    }

    /// Largest slope dτ_f/dv at v = 0 over the joints, F_c/v_s + F_v (N·m·s/rad): the stiffness
    /// the regularization adds to the rate dynamics of a joint.
    pub fn max_slope(&self) -> VectorJ {
        VectorJ::from_fn(|i, _| self.coulomb[i] / self.smoothing_velocity + self.viscous[i])
    }
}

impl Default for JointFriction {
    fn default() -> Self {
        Self::none()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn some() -> JointFriction {
        JointFriction {
            coulomb: VectorJ::from([1.0, 0.8, 0.6, 0.5, 0.3, 0.2, 0.1]),
            viscous: VectorJ::from([0.2, 0.0, 0.1, 0.0, 0.05, 0.0, 0.01]),
            smoothing_velocity: 0.01,
        }
    }

    /// The slope is the derivative of the torque: central differences with a step e = 1e-6 v_s,
    /// at rates inside and well outside the regularization. Their truncation error is ~(e/v_s)² =
    /// 1e-12 of the slope, their rounding ~2e-16·|τ|/e ≈ 2e-8 N·m·s/rad; the bound is 1e-7 of
    /// max(slope, 1 N·m·s/rad).
    #[test]
    fn slope_is_the_derivative_of_the_torque() {
        let f = some();
        for v in [-0.05, -0.003, 0.0, 0.004, 0.02, 1.5] {
            let rate = VectorJ::repeat(v);
            let e = 1e-6 * f.smoothing_velocity;
            let fd = (f.torque(&rate.add_scalar(e)) - f.torque(&rate.add_scalar(-e))) / (2.0 * e);
            let slope = f.slope(&rate);
            for i in 0..7 {
                assert!(
                    (fd[i] - slope[i]).abs() <= 1e-7 * slope[i].abs().max(1.0),
                    "v = {v}, joint {i}: {} vs {}",
                    fd[i],
                    slope[i]
                );
            }
        }
    }

    #[test]
    fn the_law_only_dissipates_and_is_odd_and_monotone() {
        let f = some();
        for k in -2000..=2000 {
            let v = VectorJ::repeat(k as f64 * 1e-3);
            let t = f.torque(&v);
            let t_neg = f.torque(&-v);
            for i in 0..7 {
                assert!(t[i] * v[i] >= 0.0, "power τ_f·v = {} < 0 at v = {}", t[i] * v[i], v[i]);
                assert_eq!(t[i], -t_neg[i], "odd");
            }
            let t_next = f.torque(&VectorJ::repeat((k + 1) as f64 * 1e-3));
            assert!((0..7).all(|i| t_next[i] >= t[i]), "monotone at v = {}", v[0]);
        }
        // Coulomb level reached well above v_s, slope F_c/v_s + F_v at zero.
        let big = f.torque(&VectorJ::repeat(1.0));
        assert!((big - (f.coulomb + f.viscous)).amax() < 1e-12);
        let h = 1e-7;
        let slope = (f.torque(&VectorJ::repeat(h)) - f.torque(&VectorJ::repeat(-h))) / (2.0 * h);
        assert!((slope - f.max_slope()).amax() < 1e-6);
    }

    #[test]
    fn zero_friction_is_exactly_positive_zero() {
        let f = JointFriction::none();
        assert!(!f.is_active());
        for v in [-3.0, -0.0, 0.0, 1e-300, 2.0] {
            let t = f.torque(&VectorJ::repeat(v));
            assert!(t.iter().all(|x| x.to_bits() == 0), "{t:?}");
        }
    }

    #[test]
    fn bad_coefficients_are_named() {
        let mut f = some();
        f.coulomb[2] = -1.0;
        assert!(f.validate().unwrap_err().to_string().contains("Coulomb friction[3]"));
        f = some();
        f.viscous[6] = f64::NAN;
        assert!(f.validate().unwrap_err().to_string().contains("viscous friction[7]"));
        f = some();
        f.smoothing_velocity = 0.0;
        assert!(f.validate().unwrap_err().to_string().contains("friction smoothing velocity"));
    }
}
