//! A grasped payload: a rigid body fixed to the flange (`docs/model.md` §11). After a grasp the
//! plant carries the arm's model with the payload lumped into its last link
//! ([`Model::with_payload`]), which is what Pinocchio's `appendBodyToJoint` does.

use nalgebra::{Matrix3, Vector3};

use super::{Body, Model};
use crate::error::{Domain, Error, Quantity, Result};

/// The fields of [`Payload`], as its check names them (the servicer names each by its parameter).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PayloadField {
    Mass,
    CentreOfMass,
    Inertia,
}

impl Quantity for PayloadField {
    fn words(&self) -> &'static str {
        match self {
            PayloadField::Mass => "payload mass",
            PayloadField::CentreOfMass => "payload centre of mass",
            PayloadField::Inertia => "payload inertia",
        }
    }
    fn to_static(&self) -> &'static dyn Quantity {
        static ALL: [PayloadField; 3] = [PayloadField::Mass, PayloadField::CentreOfMass, PayloadField::Inertia];
        &ALL[*self as usize]
    }
}

/// A payload's inertial parameters in the grasp frame, which is the flange frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Payload {
    /// Mass (kg), > 0.
    pub mass: f64,
    /// Centre of mass in the flange frame (m).
    pub com: Vector3<f64>,
    /// Rotational inertia about the centre of mass, flange axes (kg·m²), symmetric positive
    /// definite.
    pub inertia: Matrix3<f64>,
}

impl Payload {
    /// The inertia from its six moments `[Ixx, Iyy, Izz, Ixy, Ixz, Iyz]` (the URDF's order).
    pub fn inertia_from_moments(m: &[f64; 6]) -> Matrix3<f64> {
        Matrix3::new(m[0], m[3], m[4], m[3], m[1], m[5], m[4], m[5], m[2])
    }

    /// Checks what the dynamics need: a finite positive mass, a finite centre of mass, a
    /// symmetric positive-definite inertia (the triangle inequality is not required: the arm's
    /// own links need not meet it either, `docs/model.md` §1).
    pub fn validate(&self) -> Result<()> {
        Domain::Positive.check(PayloadField::Mass, self.mass)?;
        Domain::Finite.check_each(PayloadField::CentreOfMass, self.com.as_slice())?;
        let i = &self.inertia;
        let shown =
            format!("[{}, {}, {}, {}, {}, {}]", i[(0, 0)], i[(1, 1)], i[(2, 2)], i[(0, 1)], i[(0, 2)], i[(1, 2)]);
        if !i.iter().all(|v| v.is_finite()) {
            return Err(Error::invalid(PayloadField::Inertia, shown, "must be finite"));
        }
        // Sylvester's criterion on the leading minors: exact for a symmetric 3×3.
        let minors = [i[(0, 0)], i[(0, 0)] * i[(1, 1)] - i[(0, 1)] * i[(1, 0)], i.determinant()];
        if minors.iter().any(|&m| !(m > 0.0)) {
            return Err(Error::invalid(
                PayloadField::Inertia,
                shown,
                "must be symmetric positive definite ([Ixx, Iyy, Izz, Ixy, Ixz, Iyz] about the centre of mass)",
            ));
        }
        Ok(())
    }
}

/// The body of masses `a` and `b`, both in the same frame, as one (parallel-axis theorem).
fn lumped(name: String, a: &Body, b: (f64, Vector3<f64>, Matrix3<f64>)) -> Body {
    let (mb, cb, ib) = b;
    let mass = a.mass + mb;
    let com = (a.com * a.mass + cb * mb) / mass;
    let shift = |m: f64, d: Vector3<f64>| (Matrix3::identity() * d.norm_squared() - d * d.transpose()) * m;
    let inertia = a.inertia() + shift(a.mass, a.com - com) + ib + shift(mb, cb - com);
    // Exactly symmetric, as the loader's inertias are.
    let inertia = (inertia + inertia.transpose()) * 0.5;
    Body::new(name, mass, com, inertia)
}

impl<const N: usize> Model<N> {
    /// This model with `payload` fixed to the flange: lumped into the last link, its centre of
    /// mass and inertia carried from the flange frame into the link's. The joints, the flange and
    /// the base are unchanged, so the state of the arm means the same before and after.
    pub fn with_payload(&self, payload: &Payload) -> Self {
        let mut model = self.clone();
        let r = self.flange_rotation;
        let com = r * payload.com + self.flange_translation;
        let inertia = r * payload.inertia * r.transpose();
        let last = &self.links[N - 1];
        model.links[N - 1] = lumped(last.name.clone(), last, (payload.mass, com, inertia));
        model
    }
}

/// A general payload for the unit tests: off-diagonal inertia, centre of mass off every axis.
#[cfg(test)]
pub(crate) fn test_payload() -> Payload {
    Payload {
        mass: 20.0,
        com: Vector3::new(0.02, -0.01, 0.25),
        inertia: Payload::inertia_from_moments(&[0.5, 0.6, 0.3, 0.01, -0.02, 0.03]),
    }
}

#[cfg(test)]
mod tests {
    use super::test_payload as payload;
    use super::*;
    use crate::robot::NJ;

    #[test]
    fn the_lumped_link_has_the_sum_of_masses_and_moments() {
        let model = Model::built_arm();
        let p = payload();
        let with = model.with_payload(&p);
        let (a, b) = (&model.links[NJ - 1], &with.links[NJ - 1]);
        assert_eq!(b.mass, a.mass + p.mass);
        let c_p = model.flange_rotation * p.com + model.flange_translation;
        assert!((b.com * b.mass - (a.com * a.mass + c_p * p.mass)).norm() < 1e-13);
        // The inertia about the link origin is the sum of the two about the link origin.
        let about_origin = |m: f64, c: Vector3<f64>, i: &Matrix3<f64>| {
            i + (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m
        };
        let r = model.flange_rotation;
        let expected =
            about_origin(a.mass, a.com, a.inertia()) + about_origin(p.mass, c_p, &(r * p.inertia * r.transpose()));
        assert!((about_origin(b.mass, b.com, b.inertia()) - expected).amax() < 1e-12);
        assert_eq!(with.joints, model.joints);
        assert_eq!((with.base.clone(), with.flange_translation), (model.base.clone(), model.flange_translation));
    }

    #[test]
    fn bad_payloads_are_refused_naming_the_quantity() {
        let cases = [
            (Payload { mass: -1.0, ..payload() }, PayloadField::Mass),
            (Payload { mass: 0.0, ..payload() }, PayloadField::Mass),
            (Payload { com: Vector3::new(f64::NAN, 0.0, 0.0), ..payload() }, PayloadField::CentreOfMass),
            (
                Payload { inertia: Payload::inertia_from_moments(&[1.0, 1.0, -1.0, 0.0, 0.0, 0.0]), ..payload() },
                PayloadField::Inertia,
            ),
            // Positive diagonal, not positive definite.
            (
                Payload { inertia: Payload::inertia_from_moments(&[1.0, 1.0, 1.0, 2.0, 0.0, 0.0]), ..payload() },
                PayloadField::Inertia,
            ),
        ];
        for (p, name) in cases {
            let e = p.validate().unwrap_err();
            assert!(e.quantity().is_some_and(|q| q.is(name)), "{e}");
        }
        payload().validate().unwrap();
    }
}
