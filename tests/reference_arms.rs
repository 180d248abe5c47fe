//! Real arms of other sizes against Pinocchio: UR5 (6 joints), Franka Panda (7, fingers made
//! fixed), UFactory xArm7 (7) and a UR5 on a prismatic rail (7, one prismatic), each on a 150 kg
//! satellite base. `tests/reference/arms/` holds the URDFs both libraries read and Pinocchio
//! 4.1.0's values in our conventions (`generate_arm_references.py`, README beside it).
//!
//! Bound: 1e-12 of each quantity's own scale (max(1, largest entry)). Both libraries run exact
//! O(n) recursions in double precision on the same numbers; what separates them is the order of
//! a few hundred roundings, ~1e-14 of the scale. A wrong axis, origin or lumped inertia moves
//! entries by 1e-3 or more.

mod common;

use common::{json_fixed, json_matrix, json_vector, rel_err};
use free_floating_servicer::dynamics::aba::{aba, FloatingBase};
use free_floating_servicer::dynamics::centroidal::{kinetic_energy, momentum};
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::{forward_kinematics, forward_velocities};
use free_floating_servicer::dynamics::rnea::nonlinear_effects;
use free_floating_servicer::robot::urdf::Chain;
use free_floating_servicer::robot::{Data, JointKind, Model};
use nalgebra::{Quaternion, UnitQuaternion, Vector6};
use serde_json::Value;

const TOL: f64 = 1e-12;

/// The reference file, parsed once for all the tests of this file.
fn reference() -> &'static Value {
    static REFERENCE: std::sync::OnceLock<Value> = std::sync::OnceLock::new();
    REFERENCE.get_or_init(|| {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/arms/reference.json");
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
    })
}

fn model<const N: usize>(name: &str) -> Model<N> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("tests/reference/arms/{name}.urdf"));
    Model::<N>::from_urdf_file(&path).unwrap()
}

/// Kinematics, CRBA, RNEA, the flange Jacobian, momentum and energy of arm `name` (N joints)
/// against every sample; returns the worst relative error of each, for the message.
fn compare<const N: usize, const V: usize>(name: &str) -> [f64; 6] {
    let json = reference();
    let arm = &json["arms"][name];
    assert_eq!(arm["dof"].as_u64(), Some(N as u64), "{name}");
    let model = model::<N>(name);
    let mut worst = [0.0f64; 6];
    for s in arm["samples"].as_array().unwrap() {
        let c = json_fixed::<3>(&s["base_position"]);
        let w = json_vector(&s["base_orientation_wxyz"]);
        let rot = UnitQuaternion::from_quaternion(Quaternion::new(w[0], w[1], w[2], w[3]));
        let q = json_fixed::<N>(&s["q"]);
        let nu = json_fixed::<V>(&s["nu"]);
        let g = json_fixed::<3>(&s["gravity"]);
        let mut d = Data::<N, V>::default();
        forward_kinematics(&model, &mut d, &c, &rot, &q);
        let fw = json_vector(&s["flange_orientation_wxyz"]);
        let flange_rot = UnitQuaternion::from_quaternion(Quaternion::new(fw[0], fw[1], fw[2], fw[3]));
        let pose = rel_err(&d.flange_position, &json_fixed::<3>(&s["flange_position"]))
            .max(rel_err(&d.flange_rotation, flange_rot.to_rotation_matrix().matrix()));
        let h = crba(&mut d);
        let b = nonlinear_effects(&mut d, &nu, &g);
        let jac = flange_jacobian(&d);
        forward_velocities(&mut d, &nu);
        let errors = [
            pose,
            rel_err(&h, &json_matrix::<V, V>(&s["mass_matrix"])),
            rel_err(&b, &json_fixed::<V>(&s["bias"])),
            rel_err(&jac, &json_matrix::<6, V>(&s["flange_jacobian"])),
            rel_err(&momentum(&d), &json_fixed::<6>(&s["momentum"])),
            (kinetic_energy(&d) - s["kinetic_energy"].as_f64().unwrap()).abs()
                / s["kinetic_energy"].as_f64().unwrap().max(1.0),
        ];
        for (w, e) in worst.iter_mut().zip(errors) {
            *w = w.max(e);
        }
    }
    let labels = ["flange pose", "H (CRBA)", "b (RNEA)", "J", "momentum", "kinetic energy"];
    for (label, e) in labels.iter().zip(worst) {
        assert!(e < TOL, "{name}: {label} differs from Pinocchio by {e:e} of its scale");
    }
    worst
}

/// ν̇ of the ABA against Pinocchio's `aba` under the samples' joint torques, base wrenches and
/// gravity (the ABA is written for the shipped size, 7 joints).
fn compare_aba(name: &str) -> f64 {
    let json = reference();
    let model = model::<7>(name);
    let mut worst = 0.0f64;
    for s in json["arms"][name]["samples"].as_array().unwrap() {
        let w = json_vector(&s["base_orientation_wxyz"]);
        let rot = UnitQuaternion::from_quaternion(Quaternion::new(w[0], w[1], w[2], w[3]));
        let mut d: Data = Data::default();
        forward_kinematics(&model, &mut d, &json_fixed::<3>(&s["base_position"]), &rot, &json_fixed::<7>(&s["q"]));
        let root = FloatingBase { wrench: json_fixed::<6>(&s["base_wrench"]) };
        let nu_dot = aba(
            &mut d,
            &json_fixed::<13>(&s["nu"]),
            &root,
            &json_fixed::<7>(&s["tau"]),
            &json_fixed::<3>(&s["gravity"]),
            &Vector6::zeros(),
        )
        .unwrap();
        worst = worst.max(rel_err(&nu_dot, &json_fixed::<13>(&s["nu_dot"])));
    }
    assert!(worst < TOL, "{name}: ABA ν̇ differs from Pinocchio by {worst:e} of its scale");
    worst
}

#[test]
fn six_joint_arms_match_pinocchio() {
    for name in ["ur5", "ur10"] {
        let path = format!("{}/tests/reference/arms/{name}.urdf", env!("CARGO_MANIFEST_DIR"));
        let chain = Chain::from_urdf_str(&std::fs::read_to_string(path).unwrap(), name).unwrap();
        assert_eq!(chain.dof(), 6);
        assert_eq!(chain.flange_name, "flange");
        let worst = compare::<6, 12>(name);
        println!(
            "{name} worst relative errors (pose, H, b, J, momentum, energy): {:?}",
            worst.map(|e| format!("{e:.1e}"))
        );
    }
}

#[test]
fn seven_joint_arms_match_pinocchio_including_the_aba() {
    for name in ["panda", "xarm7", "rail_ur5", "iiwa"] {
        let worst = compare::<7, 13>(name);
        let aba = compare_aba(name);
        println!(
            "{name} worst relative errors (pose, H, b, J, momentum, energy): {:?}, ABA {aba:.1e}",
            worst.map(|e| format!("{e:.1e}"))
        );
    }
    let rail = model::<7>("rail_ur5");
    assert_eq!(rail.joints[0].kind, JointKind::Prismatic, "the rail slides");
    assert!(rail.joints[1..].iter().all(|j| j.kind == JointKind::Revolute));
    // The Panda's fingers were made fixed: their mass is lumped into the hand, the last body.
    assert!(model::<7>("panda").links[6].mass > 0.7);
}
