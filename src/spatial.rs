//! Spatial (6D) algebra in inertial coordinates, Featherstone ch. 2, ordered **[v; ω]**.
//!
//! A motion vector `[v; ω]` holds the angular velocity ω and the linear velocity v of the body
//! point that currently coincides with the inertial origin. A force vector `[f; n]` holds the
//! force f and the moment n about the inertial origin. Expressing every body in the one
//! inertial frame keeps the recursions free of frame transforms: a serial chain needs only sums.

use nalgebra::{Matrix3, Matrix6, Vector3, Vector6};

/// Skew-symmetric matrix `[a]×` with `[a]× b = a × b`.
#[inline]
pub fn skew(a: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(0.0, -a.z, a.y, a.z, 0.0, -a.x, -a.y, a.x, 0.0)
}

/// Linear part of a spatial vector (rows 0..3).
#[inline]
pub fn linear(m: &Vector6<f64>) -> Vector3<f64> {
    m.fixed_rows::<3>(0).into_owned()
}

/// Angular part of a spatial vector (rows 3..6).
#[inline]
pub fn angular(m: &Vector6<f64>) -> Vector3<f64> {
    m.fixed_rows::<3>(3).into_owned()
}

/// Builds `[a; b]`.
#[inline]
pub fn spatial(a: Vector3<f64>, b: Vector3<f64>) -> Vector6<f64> {
    Vector6::new(a.x, a.y, a.z, b.x, b.y, b.z)
}

/// Motion cross product `m1 ×ₘ m2` (Featherstone eq. 2.31, [v; ω] order).
#[inline]
pub fn cross_motion(m1: &Vector6<f64>, m2: &Vector6<f64>) -> Vector6<f64> {
    let (v1, w1, v2, w2) = (linear(m1), angular(m1), linear(m2), angular(m2));
    spatial(w1.cross(&v2) + v1.cross(&w2), w1.cross(&w2))
}

/// Force cross product `m ×* f` (Featherstone eq. 2.32, [f; n] order).
#[inline]
pub fn cross_force(m: &Vector6<f64>, f: &Vector6<f64>) -> Vector6<f64> {
    let (v, w, fl, n) = (linear(m), angular(m), linear(f), angular(f));
    spatial(w.cross(&fl), w.cross(&n) + v.cross(&fl))
}

/// Moves the reference point of a motion vector from the origin to point `p`:
/// `[v_O; ω] → [v_O + ω × p; ω]` (velocity of the body point at `p`).
#[inline]
pub fn motion_at_point(m: &Vector6<f64>, p: &Vector3<f64>) -> Vector6<f64> {
    spatial(linear(m) + angular(m).cross(p), angular(m))
}

/// A wrench `[f; n_p]` with moment about point `p`, re-expressed about the origin: `[f; n_p + p × f]`.
#[inline]
pub fn force_from_point(f: &Vector6<f64>, p: &Vector3<f64>) -> Vector6<f64> {
    spatial(linear(f), angular(f) + p.cross(&linear(f)))
}

/// Rigid-body spatial inertia about the inertial origin, in inertial coordinates:
/// `I = [[m·1, −[h]×], [[h]×, I_O]]` with `h = m c` and `I_O = I_c − m [c]×²`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia {
    pub mass: f64,
    /// First mass moment `m c` (kg·m).
    pub first_moment: Vector3<f64>,
    /// Rotational inertia about the origin (kg·m²).
    pub rotational: Matrix3<f64>,
}

impl SpatialInertia {
    pub fn zero() -> Self {
        Self { mass: 0.0, first_moment: Vector3::zeros(), rotational: Matrix3::zeros() }
    }

    /// From mass, centre of mass `com` and rotational inertia `inertia_com` about the COM,
    /// all in inertial coordinates (parallel-axis theorem).
    pub fn from_com(mass: f64, com: &Vector3<f64>, inertia_com: &Matrix3<f64>) -> Self {
        // −m [c]×² = m (|c|² 1 − c cᵀ)
        let parallel_axis = (Matrix3::identity() * com.norm_squared() - com * com.transpose()) * mass;
        Self { mass, first_moment: com * mass, rotational: inertia_com + parallel_axis }
    }

    /// Centre of mass `h / m`.
    pub fn com(&self) -> Vector3<f64> {
        self.first_moment / self.mass
    }

    /// `I · m` — momentum of a body moving with twist `m`.
    #[inline]
    pub fn apply(&self, m: &Vector6<f64>) -> Vector6<f64> {
        let (v, w) = (linear(m), angular(m));
        spatial(v * self.mass + w.cross(&self.first_moment), self.rotational * w + self.first_moment.cross(&v))
    }

    /// The 6×6 matrix.
    pub fn matrix(&self) -> Matrix6<f64> {
        // Element by element: nalgebra's block views copy through iterators, and this is built
        // for every body in every ABA call.
        let (m, h, r) = (self.mass, &self.first_moment, &self.rotational);
        #[rustfmt::skip]
        let x = Matrix6::new(
            m,    0.0,  0.0,  0.0,       h.z,       -h.y,
            0.0,  m,    0.0,  -h.z,      0.0,       h.x,
            0.0,  0.0,  m,    h.y,       -h.x,      0.0,
            0.0,  -h.z, h.y,  r[(0, 0)], r[(0, 1)], r[(0, 2)],
            h.z,  0.0,  -h.x, r[(1, 0)], r[(1, 1)], r[(1, 2)],
            -h.y, h.x,  0.0,  r[(2, 0)], r[(2, 1)], r[(2, 2)],
        );
        x
    }
}

impl core::ops::Add for SpatialInertia {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Self {
            mass: self.mass + o.mass,
            first_moment: self.first_moment + o.first_moment,
            rotational: self.rotational + o.rotational,
        }
    }
}

impl core::ops::AddAssign for SpatialInertia {
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn apply_equals_matrix_and_cross_products_are_dual() {
        let inertia = SpatialInertia::from_com(
            2.5,
            &Vector3::new(0.3, -0.2, 0.9),
            &Matrix3::new(0.2, 0.01, 0.0, 0.01, 0.3, 0.02, 0.0, 0.02, 0.1),
        );
        let m = Vector6::new(0.1, -0.4, 0.7, 1.1, -0.3, 0.5);
        let m2 = Vector6::new(-0.6, 0.2, 0.3, 0.4, 0.8, -0.9);
        assert!((inertia.apply(&m) - inertia.matrix() * m).norm() < 1e-14);
        // Duality of ×ₘ and ×*: (m ×ₘ m2)·f = −m2·(m ×* f)
        let f = inertia.apply(&m2);
        let lhs = cross_motion(&m, &m2).dot(&f);
        let rhs = -m2.dot(&cross_force(&m, &f));
        assert!((lhs - rhs).abs() < 1e-14, "{lhs} vs {rhs}");
        // Momentum of a body with twist m, seen about its COM, is m v_com and I_c ω.
        let com = inertia.com();
        let mom = inertia.apply(&m);
        let v_com = motion_at_point(&m, &com);
        assert!((linear(&mom) - linear(&v_com) * inertia.mass).norm() < 1e-14);
    }
}
