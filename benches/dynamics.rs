//! Criterion benchmarks of the dynamics kernels: `cargo bench --bench dynamics`.
//! Forward dynamics is measured both ways (ABA; CRBA + RNEA + Cholesky) to justify the choice.

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use free_floating_servicer::dynamics::aba::{aba, FloatingBase};
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::forward_kinematics;
use free_floating_servicer::dynamics::reduced::reduced_dynamics;
use free_floating_servicer::dynamics::rnea::nonlinear_effects;
use free_floating_servicer::plant::{Plant, PlantConfig, PlantInput, PlantState};
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Data, Model, VectorJ, VectorV};
use nalgebra::{UnitQuaternion, Vector3, Vector6};

fn state() -> (Vector3<f64>, UnitQuaternion<f64>, VectorJ, VectorV) {
    let q = VectorJ::from([0.1, 0.6, -0.2, -1.2, 0.3, 0.6, -0.1]);
    let nu = VectorV::from_column_slice(&[0.02, -0.01, 0.015, 0.05, -0.03, 0.04, 1.0, -0.8, 1.2, 0.9, -1.1, 1.0, -0.7]);
    (Vector3::new(0.1, -0.2, 0.3), UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3), q, nu)
}

fn kernels(c: &mut Criterion) {
    let model = Model::built_arm();
    let (pos, rot, q, nu) = state();
    let mut data: Data = Data::default();
    let g = Vector3::zeros();
    let mut force = VectorV::zeros();
    force.fixed_rows_mut::<7>(6).copy_from(&VectorJ::repeat(1.0));

    c.bench_function("forward_kinematics", |b| {
        b.iter(|| forward_kinematics(&model, &mut data, black_box(&pos), &rot, black_box(&q)))
    });
    forward_kinematics(&model, &mut data, &pos, &rot, &q);
    let (root, tau) = FloatingBase::split(&force);
    c.bench_function("forward_dynamics_aba (FK + ABA)", |b| {
        b.iter(|| {
            forward_kinematics(&model, &mut data, black_box(&pos), &rot, black_box(&q));
            aba(&mut data, black_box(&nu), &root, &tau, &g, &Vector6::zeros()).unwrap()
        })
    });
    c.bench_function("forward_dynamics_crba (FK + CRBA + RNEA + Cholesky)", |b| {
        b.iter(|| {
            forward_kinematics(&model, &mut data, black_box(&pos), &rot, black_box(&q));
            let h = crba(&mut data);
            let bias = nonlinear_effects(&mut data, black_box(&nu), &g);
            h.cholesky().unwrap().solve(&(force - bias))
        })
    });
    c.bench_function("crba (mass matrix)", |b| b.iter(|| crba(black_box(&mut data))));
    c.bench_function("rnea (bias forces)", |b| b.iter(|| nonlinear_effects(&mut data, black_box(&nu), &g)));
    c.bench_function("reduced (FK, H, b, J, H*, C*, J*, Λ)", |b| {
        b.iter(|| {
            forward_kinematics(&model, &mut data, black_box(&pos), &rot, black_box(&q));
            let h = crba(&mut data);
            let bias = nonlinear_effects(&mut data, black_box(&nu), &g);
            let jac = flange_jacobian(&data);
            let red = reduced_dynamics(&h, &jac).unwrap();
            black_box(red.reduced_force(&bias));
            let hinv_jt = red.h_star.cholesky().unwrap().solve(&red.j_star.transpose());
            let lambda_inv = red.j_star * hinv_jt;
            lambda_inv.cholesky().unwrap().inverse()
        })
    });
    for flexible in [false, true] {
        let elasticity = free_floating_servicer::servicer::ServicerParameters::for_arm(&ARM).elasticity;
        let mut plant = Plant::new(
            model.clone(),
            PlantConfig { flexible, elasticity, gravity: Vector3::zeros(), torque_control: None },
        )
        .unwrap();
        let mut s = PlantState::at_rest(pos, rot, q);
        s.set_nu(&nu);
        let input = PlantInput { motor_torque: VectorJ::repeat(0.01), ..Default::default() };
        let name = if flexible { "plant_rk4_step (flexible)" } else { "plant_rk4_step (rigid)" };
        let start = s;
        c.bench_function(name, |b| {
            b.iter(|| {
                s = start;
                plant.step_rk4(&mut s, black_box(&input), 2.5e-4).unwrap();
            })
        });
    }
}

criterion_group!(benches, kernels);
criterion_main!(benches);
