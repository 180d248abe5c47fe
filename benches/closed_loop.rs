//! Criterion benchmarks of one control period (controller + plant) of the closed loop:
//! `cargo bench --bench closed_loop`. Each iteration advances the loop by 1 ms, starting at the
//! beginning of the default manoeuvre (automatic integration step: 1 ms rigid, 0.5 ms
//! flexible).

use criterion::{criterion_group, criterion_main, Criterion};
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::Model;
use free_floating_servicer::servicer::{ControllerKind, Servicer, ServicerParameters};

fn control_period(c: &mut Criterion) {
    for controller in [ControllerKind::External, ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
        for flexible in [false, true] {
            let p = ServicerParameters { controller, flexible_joints: flexible, ..ServicerParameters::for_arm(&ARM) };
            let mut s = Servicer::new(Model::built_arm(), p).unwrap();
            s.advance(1.0).unwrap();
            let name = format!("control_period {:?} {}", controller, if flexible { "flexible" } else { "rigid" });
            // The loop runs on (through the manoeuvre and the hold after it): the cost of a
            // period does not depend on where the arm is.
            c.bench_function(&name, |b| b.iter(|| s.advance(1e-3).unwrap()));
        }
    }
    let mut s = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
    s.advance(4.0).unwrap();
    c.bench_function("outputs (all of docs/model.md §5)", |b| b.iter(|| s.outputs().unwrap()));
}

criterion_group!(benches, control_period);
criterion_main!(benches);
