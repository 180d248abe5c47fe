//! Timings of the kernels and of one control period, for the comparison benchmark
//! (`bash benches/compare.sh`), as one JSON object on stdout:
//!
//!     cargo bench --bench kernels -- --json            # all timings (fastest of batches), µs
//!     cargo bench --bench kernels -- --run NAME N      # run workload NAME N times (for callgrind)
//!
//! A dedicated binary rather than criterion's estimates: one process times everything in the same
//! conditions in about 10 s, and the same workloads run under `valgrind --tool=callgrind`, where
//! instruction counts per call come from the difference of two runs of different length.
//! `cargo bench --bench dynamics` / `--bench closed_loop` (criterion) remain for statistics.

use std::hint::black_box;
use std::time::Instant;

use free_floating_servicer::control::OperationalSpace;
use free_floating_servicer::dynamics::aba::{aba, FloatingBase};
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::{forward_kinematics, forward_velocities};
use free_floating_servicer::dynamics::reduced::reduced_dynamics;
use free_floating_servicer::dynamics::rnea::nonlinear_effects;
use free_floating_servicer::plant::{Integrator, Plant, PlantConfig, PlantInput, PlantState};
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Data, Model, VectorJ, VectorV};
use free_floating_servicer::servicer::{ControllerKind, IntegratorChoice, Servicer, ServicerParameters};
use nalgebra::{UnitQuaternion, Vector3, Vector6};

/// A moving state of the default arm (the dynamics benches' state).
fn state() -> (Vector3<f64>, UnitQuaternion<f64>, VectorJ, VectorV) {
    // The shipped arm's values, repeated for an arm of other size (`FFS_ARM`, benches/profile.sh).
    const Q: [f64; 7] = [0.1, 0.6, -0.2, -1.2, 0.3, 0.6, -0.1];
    const NU: [f64; 13] = [0.02, -0.01, 0.015, 0.05, -0.03, 0.04, 1.0, -0.8, 1.2, 0.9, -1.1, 1.0, -0.7];
    let q = VectorJ::from_fn(|i, _| Q[i % 7]);
    let nu = VectorV::from_fn(|i, _| if i < 6 { NU[i] } else { NU[6 + (i - 6) % 7] });
    (Vector3::new(0.1, -0.2, 0.3), UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3), q, nu)
}

/// The external torque command of period `k` in the external-torque workloads: small and slow
/// (0.05 N·m, 1.1 Hz), so that the arm moves without running away.
fn torque_command(k: u32) -> VectorJ {
    VectorJ::repeat(0.05 * (f64::from(k) * 7e-3).sin())
}

/// One workload: a closure doing one unit of work (one call, one step, one period).
type Work = Box<dyn FnMut()>;

/// Forward kinematics and twists of the benchmark state in a fresh workspace.
fn kinematics_data(model: &Model) -> Data {
    let (pos, rot, q, nu) = state();
    let mut d: Data = Data::default();
    forward_kinematics(model, &mut d, &pos, &rot, &q);
    forward_velocities(&mut d, &nu);
    d
}

/// The 1 ms periods of the default manoeuvre, which runs from t = 1 s to 9 s.
const MANEUVER_PERIODS: u32 = 8000;

/// A workload of 1 ms periods of `s` (at t = 1 s, the manoeuvre's start): `period(s, k)` runs
/// period k = 1, 2, …, and after [`MANEUVER_PERIODS`] the loop starts over from a copy of `s`,
/// so that every timed period is one of a moving arm. A timing takes tens of thousands of
/// periods; past the manoeuvre the Cartesian laws bring the arm to rest until its state stops
/// changing (the velocities underflow to zero), and a period that finds every stage at the
/// configuration of the last one costs less than any real one.
fn through_maneuver(s: Servicer, mut period: impl FnMut(&mut Servicer, u32) + 'static) -> Work {
    let start = s.clone();
    let mut s = s;
    let mut k = 0u32;
    Box::new(move || {
        if k == MANEUVER_PERIODS {
            s = start.clone();
            k = 0;
        }
        k += 1;
        period(&mut s, k);
    })
}

/// The workload `name`, with its label, or None if there is none of that name.
fn workload(name: &str) -> Option<(&'static str, Work)> {
    let model = Model::built_arm();
    let (pos, rot, q, nu) = state();
    let tau = VectorJ::repeat(1.0);
    let g = Vector3::zeros();
    let mut d = kinematics_data(&model);
    let plant_1ms = |integrator: Integrator, n: usize| -> Work {
        let mut plant = Plant::new(Model::built_arm(), ServicerParameters::for_arm(&ARM).plant_config())
            .unwrap()
            .with_integrator(integrator);
        let mut start = PlantState::at_rest(pos, rot, q);
        start.set_nu(&nu);
        let input = PlantInput { motor_torque: VectorJ::repeat(0.01), ..Default::default() };
        let h = 1e-3 / n as f64;
        Box::new(move || {
            let mut s = start;
            for _ in 0..n {
                plant.step(&mut s, black_box(&input), h).ok();
            }
            black_box(s);
        })
    };
    let plant_step = |flexible: bool| -> Work {
        let mut plant = Plant::new(
            Model::built_arm(),
            PlantConfig { flexible, ..ServicerParameters::for_arm(&ARM).plant_config() },
        )
        .unwrap();
        let mut start = PlantState::at_rest(pos, rot, q);
        start.set_nu(&nu);
        let input = PlantInput { motor_torque: VectorJ::repeat(0.01), ..Default::default() };
        Box::new(move || {
            let mut s = start;
            plant.step(&mut s, black_box(&input), 2.5e-4).ok();
            black_box(s);
        })
    };
    // docs/model.md §3: with `integrator` and the error guard's tolerance (None: the default).
    let period_with = |controller: ControllerKind, flexible: bool, integrator, tolerance: Option<f64>| -> Work {
        let default = ServicerParameters::for_arm(&ARM);
        // FFS_BENCH_STEP (s): an integration step instead of the automatic one, for the
        // error–cost curve of docs/model.md §3 (scripts/integrator_cost.sh).
        let step = std::env::var("FFS_BENCH_STEP").ok().and_then(|v| v.parse().ok());
        let p = ServicerParameters {
            controller,
            flexible_joints: flexible,
            integrator,
            integration_tolerance: tolerance.unwrap_or(default.integration_tolerance),
            integration_step: step.unwrap_or(default.integration_step),
            ..default
        };
        let mut s = Servicer::new(Model::built_arm(), p).unwrap();
        s.advance(1.0).unwrap();
        // External torques: a slow, small sinusoidal command (as `do_step_1ms_new_torque`), so
        // that the arm moves; at rest under zero torque every stage would find the kinematics and
        // the joint modes of the last one and the period would cost less than any real one.
        through_maneuver(s, move |s, k| {
            if controller == ControllerKind::External {
                s.inputs_mut().tau_command = torque_command(k);
            }
            s.advance(1e-3).unwrap()
        })
    };
    let period = |controller: ControllerKind, flexible: bool| -> Work {
        period_with(controller, flexible, IntegratorChoice::Automatic, None)
    };
    Some(match name {
        "forward_kinematics" => (
            "forward kinematics (poses, inertias, motion subspaces)",
            Box::new(move || forward_kinematics(&model, &mut d, black_box(&pos), &rot, black_box(&q))),
        ),
        "forward_dynamics" => (
            "forward dynamics: FK + ABA",
            Box::new(move || {
                forward_kinematics(&model, &mut d, black_box(&pos), &rot, black_box(&q));
                black_box(aba(&mut d, black_box(&nu), &FloatingBase::default(), &tau, &g, &Vector6::zeros()).ok());
            }),
        ),
        "aba" => (
            "ABA alone (twists + 3 passes; FK given)",
            Box::new(move || {
                black_box(aba(&mut d, black_box(&nu), &FloatingBase::default(), &tau, &g, &Vector6::zeros()).ok());
            }),
        ),
        "crba" => (
            "CRBA, 13×13 mass matrix (FK given)",
            Box::new(move || {
                black_box(crba(black_box(&mut d)));
            }),
        ),
        "rnea" => (
            "RNEA bias forces (FK given)",
            Box::new(move || {
                black_box(nonlinear_effects(&mut d, black_box(&nu), &g));
            }),
        ),
        "jacobian" => (
            "flange Jacobian (FK given)",
            Box::new(move || {
                black_box(flange_jacobian(black_box(&d)));
            }),
        ),
        "reduced" | "operational_space" => {
            let (h, jac) = (crba(&mut d), flange_jacobian(&d));
            if name == "reduced" {
                (
                    "reduced dynamics H*, J* (H, J given)",
                    Box::new(move || {
                        black_box(reduced_dynamics(black_box(&h), &jac).ok());
                    }),
                )
            } else {
                let reduced = reduced_dynamics(&h, &jac).unwrap();
                (
                    "Λ: operational space (Cholesky of H*, Λ⁻¹, singularity measure)",
                    Box::new(move || {
                        black_box(OperationalSpace::new(black_box(&reduced)).ok());
                    }),
                )
            }
        }
        "plant_step_rigid" => ("one RK4 plant step, rigid", plant_step(false)),
        "plant_step_flexible" => ("one RK4 plant step, flexible", plant_step(true)),
        "plant_1ms_rk4_2x" => {
            ("plant over 1 ms, flexible: RK4, 2 × 0.5 ms (the former automatic step)", plant_1ms(Integrator::Rk4, 2))
        }
        "plant_1ms_rk4_1x" => ("plant over 1 ms, flexible: RK4, 1 × 1 ms", plant_1ms(Integrator::Rk4, 1)),
        "plant_1ms_rk5_1x" => ("plant over 1 ms, flexible: RK5, 1 × 1 ms", plant_1ms(Integrator::Rk5, 1)),
        "plant_1ms_rk4_5stage_1x" => (
            "plant over 1 ms, flexible: five-stage RK4, 1 × 1 ms (the former automatic choice)",
            plant_1ms(Integrator::Rk4FiveStage, 1),
        ),
        "plant_1ms_rk4_joint_modes_1x" => (
            "plant over 1 ms, flexible: RK4 with the joint-mode term, 1 × 1 ms (the automatic choice; the same start every call, so H* is factored once and kept, as when a controller hands it over)",
            plant_1ms(Integrator::Rk4JointModes, 1),
        ),
        "period_external_rigid" => {
            ("1 ms control period, external torques, rigid", period(ControllerKind::External, false))
        }
        "period_external_flexible" => {
            ("1 ms control period, external torques, flexible", period(ControllerKind::External, true))
        }
        "period_jt_rigid" => {
            ("1 ms control period, Jacobian transpose, rigid", period(ControllerKind::JacobianTranspose, false))
        }
        "period_jt_flexible" => {
            ("1 ms control period, Jacobian transpose, flexible", period(ControllerKind::JacobianTranspose, true))
        }
        "period_jt_flexible_exponential" => (
            "1 ms control period, Jacobian transpose, flexible, RK4 with the exponential joint-mode term and the error guard",
            period_with(ControllerKind::JacobianTranspose, true, IntegratorChoice::Rk4ExponentialModes, None),
        ),
        "period_jt_flexible_exponential_unguarded" => (
            "1 ms control period, Jacobian transpose, flexible, RK4 with the exponential joint-mode term, no guard",
            period_with(ControllerKind::JacobianTranspose, true, IntegratorChoice::Rk4ExponentialModes, Some(0.0)),
        ),
        "period_jt_flexible_rk4" => (
            "1 ms control period, Jacobian transpose, flexible, RK4 (integrator 1)",
            period_with(ControllerKind::JacobianTranspose, true, IntegratorChoice::Rk4, None),
        ),
        "period_jt_flexible_joint_modes" => (
            "1 ms control period, Jacobian transpose, flexible, RK4 with the joint-mode term (integrator 4)",
            period_with(ControllerKind::JacobianTranspose, true, IntegratorChoice::Rk4JointModes, None),
        ),
        "period_jt_flexible_rosenbrock_w" => (
            "1 ms control period, Jacobian transpose, flexible, the linearly implicit method (integrator 6, ROS34PW2 on the joint modes)",
            period_with(ControllerKind::JacobianTranspose, true, IntegratorChoice::RosenbrockW, None),
        ),
        "period_jt_rigid_guarded" => (
            "1 ms control period, Jacobian transpose, rigid, RK4 with the error guard (integrator 5)",
            period_with(ControllerKind::JacobianTranspose, false, IntegratorChoice::Rk4ExponentialModes, None),
        ),
        "period_id_rigid" => {
            ("1 ms control period, inverse dynamics, rigid", period(ControllerKind::InverseDynamics, false))
        }
        "period_id_flexible" => {
            ("1 ms control period, inverse dynamics, flexible", period(ControllerKind::InverseDynamics, true))
        }
        "outputs" => {
            let mut s = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
            s.advance(4.0).unwrap();
            (
                "all outputs (one Servicer::outputs call)",
                Box::new(move || {
                    black_box(s.outputs().ok());
                }),
            )
        }
        "do_step_1ms" => {
            let mut s = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
            s.advance(1.0).unwrap();
            let mut out = s.outputs().unwrap();
            (
                "one 1 ms fmi2DoStep of the default loop: the period and every output, kept where the FMU keeps them (Servicer::advance_to_outputs_into)",
                through_maneuver(s, move |s, _| {
                    black_box(s.advance_to_outputs_into(1e-3, &mut out).ok());
                    black_box(&out);
                }),
            )
        }
        "do_step_1ms_new_torque" => {
            // A master that sets a new torque command after reading the outputs (flexible
            // joints, external torques): the kept link accelerations are reused, the motor
            // accelerations recomputed.
            let p = ServicerParameters { controller: ControllerKind::External, ..ServicerParameters::for_arm(&ARM) };
            let mut s = Servicer::new(Model::built_arm(), p).unwrap();
            s.advance(1.0).unwrap();
            let mut out = s.outputs().unwrap();
            (
                "one 1 ms fmi2DoStep, external torques, flexible, a new tauCommand set after each read",
                through_maneuver(s, move |s, k| {
                    s.inputs_mut().tau_command = torque_command(k);
                    black_box(s.advance_to_outputs_into(1e-3, &mut out).ok());
                    black_box(&out);
                }),
            )
        }
        "run_default_10ms" => (
            "the default 12 s run in Rust, 10 ms steps, outputs read per step (per simulated ms)",
            Box::new(move || {
                let mut s = Servicer::new(model.clone(), ServicerParameters::for_arm(&ARM)).unwrap();
                for _ in 0..1200 {
                    s.advance(1e-2).unwrap();
                    black_box(s.outputs().ok());
                }
            }),
        ),
        _ => return None,
    })
}

/// Every workload, in the order of the table.
const WORKLOADS: [&str; 31] = [
    "forward_kinematics",
    "forward_dynamics",
    "aba",
    "crba",
    "rnea",
    "jacobian",
    "reduced",
    "operational_space",
    "plant_step_rigid",
    "plant_step_flexible",
    "plant_1ms_rk4_2x",
    "plant_1ms_rk4_1x",
    "plant_1ms_rk5_1x",
    "plant_1ms_rk4_5stage_1x",
    "plant_1ms_rk4_joint_modes_1x",
    "period_external_rigid",
    "period_external_flexible",
    "period_jt_rigid",
    "period_jt_flexible",
    "period_jt_flexible_exponential",
    "period_jt_flexible_exponential_unguarded",
    "period_jt_flexible_rk4",
    "period_jt_flexible_joint_modes",
    "period_jt_flexible_rosenbrock_w",
    "period_jt_rigid_guarded",
    "period_id_rigid",
    "period_id_flexible",
    "outputs",
    "do_step_1ms",
    "do_step_1ms_new_torque",
    "run_default_10ms",
];

/// Fastest of `batches` batches of the time per call (µs), each batch ≈ 10 ms: on a shared,
/// noisy machine the least disturbed batch is the most repeatable figure.
fn time(work: &mut Work, batches: usize) -> f64 {
    let t = Instant::now();
    let mut n = 0usize;
    while t.elapsed().as_secs_f64() < 0.01 {
        work();
        n += 1;
    }
    let mut samples: Vec<f64> = (0..batches)
        .map(|_| {
            let t = Instant::now();
            for _ in 0..n {
                work();
            }
            t.elapsed().as_secs_f64() / n as f64 * 1e6
        })
        .collect();
    samples.sort_by(f64::total_cmp);
    samples[0]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--run") {
        let name = args.get(i + 1).expect("--run NAME N");
        let n: usize = args.get(i + 2).and_then(|v| v.parse().ok()).expect("--run NAME N");
        let (_, mut work) = workload(name).expect("unknown workload");
        for _ in 0..n {
            work();
        }
        return;
    }
    let json = args.iter().any(|a| a == "--json");
    let mut rows = Vec::new();
    for name in WORKLOADS {
        let (label, mut work) = workload(name).expect("listed workload");
        let us = match name {
            // One call is the whole 12 s run: per simulated ms, like the fmpy rows.
            "run_default_10ms" => time(&mut work, 5) / 12_000.0,
            _ => time(&mut work, 31),
        };
        if json {
            rows.push(format!("  \"{name}\": {{\"label\": {label:?}, \"us\": {us:.5}}}"));
        } else {
            // `cargo bench` without arguments: a readable list.
            println!("{name:<26} {us:>9.3} µs  {label}");
        }
    }
    if json {
        println!("{{\n{}\n}}", rows.join(",\n"));
    }
}
