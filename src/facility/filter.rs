//! The emulating robot's second-order tracking filter, integrated by RK4 substeps over a period.

use nalgebra::{SVector, UnitQuaternion, Vector3};

use super::extrapolation::{extrapolate, pose_of, quaternion_of, quaternion_rate};
use super::BaseEmulator;
use crate::dynamics::motion::Motion;
use crate::error::{Error, Result};

/// RK4 substeps of the filter per period: ω_n·T/n ≤ this (RK4's error per substep in the
/// filter mode ~ (ω_n T/n)⁵/120 ≤ 3e-6 relative).
const FILTER_STEP: f64 = 0.1;

/// Filter state [p (3), quaternion (4), v (3), ω (3)].
pub(super) type FilterState = SVector<f64, 13>;

pub(super) fn filter_substeps(omega: f64, period: f64) -> usize {
    ((omega * period / FILTER_STEP).ceil() as usize).max(1)
}

/// Rotation vector of `a · bᵀ` (inertial), robust for small angles.
fn rotation_vector(a: &UnitQuaternion<f64>, b: &UnitQuaternion<f64>) -> Vector3<f64> {
    (a * b.inverse()).scaled_axis()
}

impl BaseEmulator {
    /// The robot's filter over one period with the reference `r` extrapolated.
    pub(super) fn filter(&self, r: &Motion, omega: f64, zeta: f64) -> Result<FilterState> {
        let t = self.params.sample_period;
        let n = filter_substeps(omega, t);
        let h = t / n as f64;
        let s = &self.state.robot;
        let mut x = FilterState::zeros();
        x.fixed_rows_mut::<7>(0).copy_from(&pose_of(&s.position, &s.orientation));
        x.fixed_rows_mut::<3>(7).copy_from(&s.velocity);
        x.fixed_rows_mut::<3>(10).copy_from(&s.angular_velocity);
        let f = |x: &FilterState, tau: f64| -> FilterState {
            let m = filter_motion(x, &extrapolate(r, tau), omega, zeta);
            let dq = quaternion_rate(&x.as_slice()[3..7], &m.angular_velocity);
            let mut d = FilterState::zeros();
            d.fixed_rows_mut::<3>(0).copy_from(&m.velocity);
            d.fixed_rows_mut::<4>(3).copy_from_slice(&dq);
            d.fixed_rows_mut::<3>(7).copy_from(&m.acceleration);
            d.fixed_rows_mut::<3>(10).copy_from(&m.angular_acceleration);
            d
        };
        for i in 0..n {
            let tau = i as f64 * h;
            let k1 = f(&x, tau);
            let k2 = f(&(x + k1 * (0.5 * h)), tau + 0.5 * h);
            let k3 = f(&(x + k2 * (0.5 * h)), tau + 0.5 * h);
            let k4 = f(&(x + k3 * h), tau + h);
            x += (k1 + (k2 + k3) * 2.0 + k4) * (h / 6.0);
            let q = quaternion_of(&x.as_slice()[3..7]);
            x.fixed_rows_mut::<4>(3).copy_from_slice(&[q.w, q.i, q.j, q.k]);
        }
        if !x.iter().all(|v| v.is_finite()) {
            return Err(Error::Numerical {
                context: "base emulator".into(),
                reason: "the tracking filter diverged".into(),
            });
        }
        Ok(x)
    }
}

/// The robot's motion from the filter state `x` and the reference `r` at the same time:
/// pose and twist from the state, acceleration from the filter equation.
pub(super) fn filter_motion(x: &FilterState, r: &Motion, omega: f64, zeta: f64) -> Motion {
    let position = Vector3::new(x[0], x[1], x[2]);
    let orientation = quaternion_of(&x.as_slice()[3..7]);
    let velocity: Vector3<f64> = x.fixed_rows::<3>(7).into_owned();
    let angular_velocity: Vector3<f64> = x.fixed_rows::<3>(10).into_owned();
    let w2 = omega * omega;
    let acceleration = (r.position - position) * w2 - velocity * (2.0 * zeta * omega);
    let angular_acceleration =
        rotation_vector(&r.orientation, &orientation) * w2 - angular_velocity * (2.0 * zeta * omega);
    Motion { position, orientation, velocity, angular_velocity, acceleration, angular_acceleration }
}
