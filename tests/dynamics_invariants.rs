//! Invariants of the floating-base algorithms (tests 1, 4, 5, 6 of the dynamics core) and
//! cross-checks of the algorithms against each other, Pinocchio style.

mod common;

use common::{kinematics_at, random_state, rel_err, rng, uniform};
use free_floating_servicer::dynamics::aba::{aba, FloatingBase};
use free_floating_servicer::dynamics::centroidal::{kinetic_energy, momentum};
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::{flange_twist, forward_kinematics, forward_velocities};
use free_floating_servicer::dynamics::reduced::{base_momentum, reduced_dynamics};
use free_floating_servicer::dynamics::rnea::{nonlinear_effects, rnea};
use free_floating_servicer::robot::{Data, MatrixV, Model, VectorJ, VectorV};
use nalgebra::{UnitQuaternion, Vector3, Vector6};

const STATES: u64 = 50;

fn is_spd(m: &nalgebra::SMatrix<f64, 13, 13>) -> bool {
    (m - m.transpose()).amax() <= 1e-12 * m.amax() && m.cholesky().is_some()
}

/// Test 1: H symmetric positive definite, H* symmetric positive definite.
#[test]
fn mass_matrices_are_symmetric_positive_definite() {
    let model = Model::built_arm();
    let mut r = rng(1);
    for _ in 0..STATES {
        let s = random_state(&mut r);
        let mut data = kinematics_at(&model, &s);
        let h = crba(&mut data);
        assert!(is_spd(&h), "H not SPD at q = {:?}", s.q.as_slice());
        let min_eig = h.symmetric_eigenvalues().min();
        assert!(min_eig > 0.0, "smallest eigenvalue of H is {min_eig}");
        let red = reduced_dynamics(&h, &flange_jacobian(&data)).unwrap();
        let hs = red.h_star;
        assert!((hs - hs.transpose()).amax() <= 1e-14 * hs.amax());
        let eig = hs.symmetric_eigenvalues();
        assert!(eig.min() > 0.0, "H* not positive definite, eigenvalues {:?}", eig.as_slice());
        // H* is the Schur complement: it can only be lighter than the fixed-base H_m.
        let hm = h.fixed_view::<7, 7>(6, 6).into_owned();
        assert!((hm - hs).symmetric_eigenvalues().min() > -1e-12);
    }
}

/// Every column of the CRBA mass matrix equals rnea(e_i) − rnea(0), ½νᵀHν equals the kinetic
/// energy of the bodies, and ABA equals the CRBA solve.
#[test]
fn crba_rnea_aba_and_energy_agree() {
    let model = Model::built_arm();
    let mut r = rng(2);
    for _ in 0..STATES {
        let s = random_state(&mut r);
        let g = uniform::<3>(&mut r, 10.0);
        let fe = uniform::<6>(&mut r, 20.0);
        let mut data = kinematics_at(&model, &s);
        let h = crba(&mut data);
        let b0 = rnea(&mut data, &s.nu, &VectorV::zeros(), &g, &fe);
        let mut h_rnea = MatrixV::zeros();
        for i in 0..13 {
            let col = rnea(&mut data, &s.nu, &VectorV::ith(i, 1.0), &g, &fe) - b0;
            h_rnea.set_column(i, &col);
        }
        assert!(rel_err(&h_rnea, &h) < 1e-12, "CRBA vs RNEA columns: {:e}", rel_err(&h_rnea, &h));
        forward_velocities(&mut data, &s.nu);
        let ke = kinetic_energy(&data);
        assert!((0.5 * s.nu.dot(&(h * s.nu)) - ke).abs() < 1e-12 * ke.max(1.0));
        let force = uniform::<13>(&mut r, 20.0);
        let (root, tau) = FloatingBase::split(&force);
        let a = aba(&mut data, &s.nu, &root, &tau, &g, &fe).unwrap();
        // rnea(a) must give back the applied generalized force.
        let back = rnea(&mut data, &s.nu, &a, &g, &fe);
        assert!(rel_err(&back, &force) < 1e-11, "rnea(aba(Q)) vs Q: {:e}", rel_err(&back, &force));
        // With F_e, the generalized force is Q + Jᵀ F_e.
        let jac = flange_jacobian(&data);
        let a_crba =
            h.cholesky().unwrap().solve(&(force + jac.transpose() * fe - nonlinear_effects(&mut data, &s.nu, &g)));
        assert!(rel_err(&a, &a_crba) < 1e-11, "ABA vs CRBA solve: {:e}", rel_err(&a, &a_crba));
    }
}

/// The generalized momentum H ν, moved to the origin, is the total momentum.
#[test]
fn base_rows_of_generalized_momentum_are_the_total_momentum() {
    let model = Model::built_arm();
    let mut r = rng(3);
    for _ in 0..STATES {
        let s = random_state(&mut r);
        let mut data = kinematics_at(&model, &s);
        let h = crba(&mut data);
        forward_velocities(&mut data, &s.nu);
        let hnu = h * s.nu;
        let pb = base_momentum(&data);
        assert!(rel_err(&hnu.fixed_rows::<6>(0).into_owned(), &pb) < 1e-13);
        let total = momentum(&data);
        let c = s.base_position;
        let l_origin = Vector3::new(pb[3], pb[4], pb[5]) + c.cross(&Vector3::new(pb[0], pb[1], pb[2]));
        assert!((l_origin - Vector3::new(total[3], total[4], total[5])).norm() < 1e-12 * total.norm().max(1.0));
    }
}

/// Test 4: the flange twist from the full state equals J* q̇ (zero momentum) and J* q̇ + drift.
#[test]
fn generalized_jacobian_gives_the_flange_twist() {
    let model = Model::built_arm();
    let mut r = rng(4);
    for case in 0..STATES {
        let mut s = random_state(&mut r);
        let mut data = kinematics_at(&model, &s);
        let h = crba(&mut data);
        let jac = flange_jacobian(&data);
        let qd: VectorJ = s.nu.fixed_rows::<7>(6).into_owned();
        if case % 2 == 0 {
            // Zero momentum: ν_b = −H_b⁻¹ H_bm q̇.
            let hb = h.fixed_view::<6, 6>(0, 0).into_owned();
            let nub = -hb.cholesky().unwrap().solve(&(h.fixed_view::<6, 7>(0, 6) * qd));
            s.nu.fixed_rows_mut::<6>(0).copy_from(&nub);
        }
        forward_velocities(&mut data, &s.nu);
        let pb = base_momentum(&data);
        let red = reduced_dynamics(&h, &jac).unwrap();
        forward_velocities(&mut data, &s.nu);
        let twist = flange_twist(&data);
        let drift = red.drift(&pb);
        let predicted = red.j_star * qd + drift;
        if case % 2 == 0 {
            assert!(pb.norm() < 1e-12, "momentum should be zero, is {:e}", pb.norm());
            assert!((twist - red.j_star * qd).norm() < 1e-10, "zero momentum: {:e}", (twist - red.j_star * qd).norm());
        } else {
            assert!(drift.norm() > 1e-3, "drift should matter in this case");
            assert!((twist - predicted).norm() < 1e-10, "with momentum: {:e}", (twist - predicted).norm());
        }
        // The Jacobian itself: J ν is the flange twist.
        assert!((jac * s.nu - twist).norm() < 1e-12);
    }
}

/// Test 5: the reduced dynamics H* q̈ + C* = τ + J*ᵀ F_e hold for the q̈ of the full system.
#[test]
fn reduced_dynamics_reproduce_full_forward_dynamics() {
    let model = Model::built_arm();
    let mut r = rng(5);
    for case in 0..STATES {
        let s = random_state(&mut r);
        let g = if case % 2 == 0 { Vector3::zeros() } else { uniform::<3>(&mut r, 10.0) };
        let fe = if case % 3 == 0 { uniform::<6>(&mut r, 20.0) } else { Vector6::zeros() };
        let tau = uniform::<7>(&mut r, 20.0);
        let mut data = kinematics_at(&model, &s);
        let h = crba(&mut data);
        let jac = flange_jacobian(&data);
        let b = nonlinear_effects(&mut data, &s.nu, &g);
        let red = reduced_dynamics(&h, &jac).unwrap();
        let mut force = VectorV::zeros();
        force.fixed_rows_mut::<7>(6).copy_from(&tau);
        let a = aba(&mut data, &s.nu, &FloatingBase::default(), &tau, &g, &fe).unwrap();
        let qdd: VectorJ = a.fixed_rows::<7>(6).into_owned();
        let lhs = red.h_star * qdd + red.reduced_force(&b);
        let rhs = tau + red.j_star.transpose() * fe;
        let scale = rhs.amax().max(1.0);
        assert!((lhs - rhs).amax() < 1e-10 * scale, "case {case}: |H*q̈ + C* − τ − J*ᵀF_e| = {:e}", (lhs - rhs).amax());
    }
}

/// Test 6: J_m and J_b against central finite differences of forward kinematics.
/// Step 1e-6: truncation ~1e-12·|∂³x|, round-off ~1e-16/1e-6 = 1e-10, so 1e-8 is a safe bound
/// that a wrong column (error ≥ 1e-3) cannot pass.
#[test]
fn flange_jacobian_matches_finite_differences() {
    let model = Model::built_arm();
    let mut r = rng(6);
    let eps = 1e-6;
    for _ in 0..20 {
        let s = random_state(&mut r);
        let data = kinematics_at(&model, &s);
        let jac = flange_jacobian(&data);
        let pose = |c: &Vector3<f64>, rot: &UnitQuaternion<f64>, q: &VectorJ| {
            let mut d: Data = Data::default();
            forward_kinematics(&model, &mut d, c, rot, q);
            (d.flange_position, UnitQuaternion::from_matrix(&d.flange_rotation))
        };
        let fd = |plus: (Vector3<f64>, UnitQuaternion<f64>), minus: (Vector3<f64>, UnitQuaternion<f64>)| {
            let v = (plus.0 - minus.0) / (2.0 * eps);
            let w = (plus.1 * minus.1.inverse()).scaled_axis() / (2.0 * eps);
            Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
        };
        for i in 0..7 {
            let mut qp = s.q;
            qp[i] += eps;
            let mut qm = s.q;
            qm[i] -= eps;
            let col =
                fd(pose(&s.base_position, &s.base_orientation, &qp), pose(&s.base_position, &s.base_orientation, &qm));
            let e = (col - jac.column(6 + i)).amax();
            assert!(e < 1e-8, "J_m column {i}: finite difference differs by {e:e}");
        }
        for k in 0..3 {
            let dv = Vector3::ith(k, eps);
            let col = fd(
                pose(&(s.base_position + dv), &s.base_orientation, &s.q),
                pose(&(s.base_position - dv), &s.base_orientation, &s.q),
            );
            assert!((col - jac.column(k)).amax() < 1e-8, "J_b linear column {k}");
            // Rotation of the base about the inertial axis k, through the base COM.
            let rp = UnitQuaternion::from_scaled_axis(dv) * s.base_orientation;
            let rm = UnitQuaternion::from_scaled_axis(-dv) * s.base_orientation;
            let col = fd(pose(&s.base_position, &rp, &s.q), pose(&s.base_position, &rm, &s.q));
            let e = (col - jac.column(3 + k)).amax();
            assert!(e < 1e-8, "J_b angular column {k}: finite difference differs by {e:e}");
        }
    }
}

/// The initial flange pose of docs/model.md §5: ≈ (0.0056, 0, 1.6400) m, identity orientation.
#[test]
fn initial_flange_pose_is_the_design_value() {
    let model = Model::built_arm();
    let mut d: Data = Data::default();
    let q0 = VectorJ::from([0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0]);
    forward_kinematics(&model, &mut d, &Vector3::zeros(), &UnitQuaternion::identity(), &q0);
    // Closed form: joints 2, 4, 6 bend by 0.6, −1.2, 0.6 about y, so the upper arm (0.2 + 0.2 m
    // from joint 2 to 4) leans by 0.6 rad, the forearm (0.2 + 0.19 m) by −0.6 rad and the
    // flange (0.078 m) is upright again: x = 0.4 sin 0.6 − 0.39 sin 0.6, z = 0.91 + 0.79 cos 0.6 + 0.078.
    let (s6, c6) = 0.6f64.sin_cos();
    let expected = Vector3::new(0.4 * s6 - 0.39 * s6, 0.0, 0.6 + 0.31 + 0.4 * c6 + 0.39 * c6 + 0.078);
    assert!(
        (d.flange_position - expected).norm() < 1e-12,
        "flange at {:?}, expected {:?}",
        d.flange_position,
        expected
    );
    assert!(UnitQuaternion::from_matrix(&d.flange_rotation).angle() < 1e-12);
}
