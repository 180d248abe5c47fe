//! Test 7 of the dynamics core: agreement with an independent rigid-body library.
//!
//! `tests/reference/pinocchio_reference.json` was produced by Pinocchio 4.1.0 loading the same
//! `resources/servicer.urdf` (script and README beside it), converted into our coordinates.
//! Bound: 1e-9 of each quantity's own scale. Two exact O(n) algorithms in double precision on
//! a mass matrix of condition ~1e4 agree to ~1e-12; 1e-9 leaves room for that and nothing else.

mod common;

use common::{json_matrix, json_vector, rel_err};
use free_floating_servicer::dynamics::aba::{aba, FloatingBase};
use free_floating_servicer::dynamics::centroidal::{center_of_mass, kinetic_energy, momentum};
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::{forward_kinematics, forward_velocities};
use free_floating_servicer::dynamics::rnea::nonlinear_effects;
use free_floating_servicer::robot::{Data, Matrix6xV, MatrixV, Model, VectorJ, VectorV};
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};
use serde_json::Value;

const TOL: f64 = 1e-9;

#[test]
fn dynamics_match_pinocchio_on_the_same_urdf() {
    let text =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/pinocchio_reference.json"))
            .unwrap();
    let json: Value = serde_json::from_str(&text).unwrap();
    let samples = json["samples"].as_array().unwrap();
    assert!(samples.len() >= 20, "need at least 20 reference states, file has {}", samples.len());
    let model =
        Model::from_urdf_file(&std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("resources/servicer.urdf"))
            .unwrap();
    let mut worst = [0.0f64; 8];
    for s in samples {
        let idx = s["index"].as_i64().unwrap();
        let c = Vector3::from_column_slice(json_vector(&s["base_position"]).as_slice());
        let qw = json_vector(&s["base_orientation_wxyz"]);
        let rot = UnitQuaternion::from_quaternion(Quaternion::new(qw[0], qw[1], qw[2], qw[3]));
        let q = VectorJ::from_column_slice(json_vector(&s["q"]).as_slice());
        let nu = VectorV::from_column_slice(json_vector(&s["nu"]).as_slice());
        let tau = VectorJ::from_column_slice(json_vector(&s["tau"]).as_slice());
        let wrench = Vector6::from_column_slice(json_vector(&s["base_wrench"]).as_slice());
        let g = Vector3::from_column_slice(json_vector(&s["gravity"]).as_slice());

        let mut data: Data = Data::default();
        forward_kinematics(&model, &mut data, &c, &rot, &q);
        let h = crba(&mut data);
        let b = nonlinear_effects(&mut data, &nu, &g);
        let mut force = VectorV::zeros();
        force.fixed_rows_mut::<6>(0).copy_from(&wrench);
        force.fixed_rows_mut::<7>(6).copy_from(&tau);
        let nu_dot = aba(&mut data, &nu, &FloatingBase { wrench }, &tau, &g, &Vector6::zeros()).unwrap();
        let nu_dot_crba = h.cholesky().unwrap().solve(&(force - b));
        let jac = flange_jacobian(&data);
        forward_velocities(&mut data, &nu);

        let h_ref: MatrixV = json_matrix::<13, 13>(&s["mass_matrix"]);
        let j_ref: Matrix6xV = json_matrix::<6, 13>(&s["flange_jacobian"]);
        let b_ref = VectorV::from_column_slice(json_vector(&s["bias"]).as_slice());
        let a_ref = VectorV::from_column_slice(json_vector(&s["nu_dot"]).as_slice());
        let p_ref = Vector3::from_column_slice(json_vector(&s["flange_position"]).as_slice());
        let fq = json_vector(&s["flange_orientation_wxyz"]);
        let r_ref = UnitQuaternion::from_quaternion(Quaternion::new(fq[0], fq[1], fq[2], fq[3]));
        let m_ref = Vector6::from_column_slice(json_vector(&s["momentum"]).as_slice());
        let com_ref = Vector3::from_column_slice(json_vector(&s["com"]).as_slice());
        let ke_ref = s["kinetic_energy"].as_f64().unwrap();
        let r_ours = UnitQuaternion::from_matrix(&data.flange_rotation);

        let errs = [
            rel_err(&h, &h_ref),
            rel_err(&b, &b_ref),
            rel_err(&nu_dot, &a_ref),
            rel_err(&nu_dot_crba, &a_ref),
            rel_err(&jac, &j_ref),
            rel_err(&data.flange_position, &p_ref)
                .max(r_ours.angle_to(&r_ref))
                .max(rel_err(&center_of_mass(&data), &com_ref)),
            rel_err(&momentum(&data), &m_ref),
            (kinetic_energy(&data) - ke_ref).abs() / ke_ref.abs().max(1.0),
        ];
        let names = [
            "mass matrix",
            "bias",
            "ABA ν̇",
            "CRBA ν̇",
            "flange Jacobian",
            "flange pose/COM",
            "momentum",
            "kinetic energy",
        ];
        for (k, e) in errs.iter().enumerate() {
            assert!(*e < TOL, "sample {idx}: {} differs from Pinocchio by {e:.3e} (relative), bound {TOL:e}", names[k]);
            worst[k] = worst[k].max(*e);
        }
    }
    eprintln!("worst relative differences vs Pinocchio over {} states: {:?}", samples.len(), worst);
}
