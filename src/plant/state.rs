//! The plant state: one flat vector with named access (`docs/model.md` §3).

use nalgebra::{Quaternion, SVector, UnitQuaternion, Vector3, Vector6};

use crate::robot::{VectorJ, VectorV, NJ, NV};

/// Length of the flat state vector.
pub const NX: usize = 3 + 4 + NJ + NJ + NV + NJ;
/// Flat state: `[c (3), quaternion w,x,y,z (4), q (NJ), θ (NJ), ν (NV), θ̇ (NJ)]`, with c the
/// base COM, the quaternion the base attitude (body → inertial), ν = [v_com; ω_b; q̇] in
/// inertial coordinates, θ the motor angles. In rigid mode θ ≡ q and θ̇ ≡ q̇.
pub type StateVector = SVector<f64, NX>;

pub(super) const C: usize = 0;
pub(super) const QUAT: usize = 3;
pub(super) const Q: usize = 7;
pub(super) const THETA: usize = Q + NJ;
pub(super) const NU: usize = THETA + NJ;
pub(super) const THETA_DOT: usize = NU + NV;

/// The plant state with named access to the flat vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlantState(pub StateVector);

/// Rows `at..at + N` of `x`, copied element by element (a view's `into_owned` goes through
/// nalgebra's iterator allocation, which the optimizer does not always inline: these are read
/// in every stage).
#[inline(always)]
pub(crate) fn rows<const N: usize>(x: &StateVector, at: usize) -> SVector<f64, N> {
    let x = x.as_slice();
    SVector::from(core::array::from_fn::<f64, N, _>(|i| x[at + i]))
}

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

    #[inline(always)]
    pub fn base_position(&self) -> Vector3<f64> {
        rows(&self.0, C)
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
    #[inline(always)]
    pub fn q(&self) -> VectorJ {
        rows(&self.0, Q)
    }
    #[inline(always)]
    pub fn theta(&self) -> VectorJ {
        rows(&self.0, THETA)
    }
    /// Generalized velocity ν = [v_com; ω_b; q̇].
    #[inline(always)]
    pub fn nu(&self) -> VectorV {
        rows(&self.0, NU)
    }
    pub fn set_nu(&mut self, nu: &VectorV) {
        self.0.fixed_rows_mut::<NV>(NU).copy_from(nu);
    }
    #[inline(always)]
    pub fn q_dot(&self) -> VectorJ {
        rows(&self.0, NU + 6)
    }
    #[inline(always)]
    pub fn theta_dot(&self) -> VectorJ {
        rows(&self.0, THETA_DOT)
    }
    pub fn set_theta(&mut self, theta: &VectorJ, theta_dot: &VectorJ) {
        self.0.fixed_rows_mut::<NJ>(THETA).copy_from(theta);
        self.0.fixed_rows_mut::<NJ>(THETA_DOT).copy_from(theta_dot);
    }
    /// Base COM velocity and angular velocity (inertial).
    #[inline(always)]
    pub fn base_twist(&self) -> Vector6<f64> {
        rows(&self.0, NU)
    }
    /// Sets the base COM, attitude and twist [v_com; ω_b], keeping the joints and motors (a
    /// prescribed base, `docs/model.md` §8).
    pub fn set_base(&mut self, position: &Vector3<f64>, orientation: &UnitQuaternion<f64>, twist: &Vector6<f64>) {
        self.0.fixed_rows_mut::<3>(C).copy_from(position);
        self.set_base_orientation(orientation);
        self.0.fixed_rows_mut::<6>(NU).copy_from(twist);
    }
}
