//! RK4 with the exponential joint-mode term (`integrator = 5`, `docs/model.md` §3) and the
//! linearly implicit method (`integrator = 6`): the accuracy gate of the default 12 s run against
//! RK4 at 1/20 of the automatic step, the error guard's margin on the default runs, and the
//! guard on the violent transient of issue 34.
//!
//! `cargo test --release --test exponential_modes -- --nocapture` prints the figures.

use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Model, NJ};
use free_floating_servicer::servicer::{
    ControllerKind, IntegratorChoice, Servicer, ServicerParameters, TrajectoryMode,
};
use nalgebra::{Vector3, Vector6};

/// What the gate compares, every `every` seconds: q, τ_J and the momentum.
struct Run {
    q: Vec<Vec<f64>>,
    tau_joint: Vec<Vec<f64>>,
    momentum: Vec<[f64; 6]>,
    messages: Vec<String>,
}

fn record(s: &mut Servicer, steps: usize, every: f64, mut at: impl FnMut(usize, &mut Servicer)) -> Run {
    let mut run = Run { q: vec![], tau_joint: vec![], momentum: vec![], messages: vec![] };
    let push = |s: &mut Servicer, run: &mut Run| {
        let o = s.outputs().unwrap();
        run.q.push(o.q.as_slice().to_vec());
        run.tau_joint.push(o.tau_joint.as_slice().to_vec());
        let m = [o.momentum_linear.as_slice(), o.momentum_angular.as_slice()].concat();
        run.momentum.push(core::array::from_fn(|i| m[i]));
    };
    push(s, &mut run);
    for k in 0..steps {
        at(k, s);
        s.advance(every).unwrap();
        push(s, &mut run);
        run.messages.extend(s.take_messages());
    }
    run
}

fn parameters(integrator: IntegratorChoice, h: f64) -> ServicerParameters {
    ServicerParameters { integrator, integration_step: h, ..ServicerParameters::for_arm(&ARM) }
}

/// The default 12 s run (JT, flexible joints), outputs every 10 ms.
fn default_run(p: ServicerParameters) -> Run {
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    record(&mut s, 1200, 1e-2, |_, _| {})
}

fn largest_difference(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    a.iter().zip(b).flat_map(|(x, y)| x.iter().zip(y).map(|(u, v)| (u - v).abs())).fold(0.0, f64::max)
}

fn largest(a: &[Vec<f64>]) -> f64 {
    a.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The largest change of any momentum component from its start value.
fn drift(run: &Run) -> f64 {
    let m0 = run.momentum[0];
    run.momentum.iter().flat_map(|m| (0..6).map(move |i| (m[i] - m0[i]).abs())).fold(0.0, f64::max)
}

/// The largest change of any momentum component from one sample to the next.
fn drift_per_sample(run: &Run) -> f64 {
    run.momentum.windows(2).flat_map(|w| (0..6).map(move |i| (w[1][i] - w[0][i]).abs())).fold(0.0, f64::max)
}

/// The explicit automatic choice (`ServicerParameters::explicit_automatic`: the automatic
/// integrator before the linearly implicit method became its choice where the explicit one needs
/// a step below 1 ms) at its step: what issue 34's gate calls "today's automatic integrator".
fn explicit_automatic() -> ServicerParameters {
    use free_floating_servicer::plant::Integrator;
    let p = parameters(IntegratorChoice::Automatic, 0.0);
    let method = p.explicit_automatic();
    let choice = match method {
        Integrator::Rk4 => IntegratorChoice::Rk4,
        Integrator::Rk4JointModes => IntegratorChoice::Rk4JointModes,
        other => panic!("{other:?} is not an explicit automatic choice"),
    };
    parameters(choice, p.step_of(method))
}

/// RK4 at 1/20 of the explicit automatic integrator's step over the default run: the reference
/// of the gates, computed once for the tests of this file that compare with it.
fn reference() -> &'static Run {
    static REFERENCE: std::sync::OnceLock<Run> = std::sync::OnceLock::new();
    REFERENCE.get_or_init(|| {
        let today = explicit_automatic().effective_integration_step();
        default_run(parameters(IntegratorChoice::Rk4, today / 20.0))
    })
}

/// The explicit automatic integrator's default run, for the gates' momentum bound.
fn automatic() -> &'static Run {
    static AUTOMATIC: std::sync::OnceLock<Run> = std::sync::OnceLock::new();
    AUTOMATIC.get_or_init(|| default_run(explicit_automatic()))
}

/// Issue 34's gate on the arm of the build (the shipped arm in `cargo test`; the test arms with
/// `scripts/integrator_gate.sh`): over the default 12 s run, integrator 5 at its automatic step
/// (1 ms) against RK4 at 1/20 of the automatic integrator's step (the shipped arm: 50 µs): q
/// within 1e-6 rad, τ_J within 1e-4 of its largest magnitude, momentum drift no larger than the
/// automatic integrator's (on the shipped arm RK4 with the fifth-order joint-mode term at 1 ms).
#[test]
fn the_exponential_term_meets_the_gate() {
    let today = explicit_automatic().effective_integration_step();
    assert_eq!(parameters(IntegratorChoice::Rk4ExponentialModes, 0.0).effective_integration_step(), 1e-3);
    let (reference, automatic) = (reference(), automatic());
    let exponential = default_run(parameters(IntegratorChoice::Rk4ExponentialModes, 0.0));
    let scale = largest(&reference.tau_joint);
    eprintln!("{NJ} joints: the automatic step {today:e} s, the reference RK4 at {:e} s", today / 20.0);
    for (name, run) in [("automatic", automatic), ("exponential", &exponential)] {
        eprintln!(
            "{name}: q {:.2e} rad, tau_J {:.2e} of its largest ({scale:.1} N.m), momentum drift {:.2e} (reference {:.2e})",
            largest_difference(&run.q, &reference.q),
            largest_difference(&run.tau_joint, &reference.tau_joint) / scale,
            drift(run),
            drift(reference),
        );
    }
    assert!(largest_difference(&exponential.q, &reference.q) < 1e-6);
    assert!(largest_difference(&exponential.tau_joint, &reference.tau_joint) < 1e-4 * scale);
    // Above round-off: on the shipped arm both drifts (2.9e-14, 2.5e-14) are below the
    // reference's own (4.9e-14).
    assert!(drift(&exponential) <= drift(automatic).max(1e-12), "{:e}", drift(&exponential));
    assert!(exponential.messages.is_empty(), "{:?}", exponential.messages);
}

/// The gate for the linearly implicit method (`integrator = 6`, ROS34PW2 on the joint modes,
/// `docs/model.md` §3) at its automatic step, 1 ms on every arm: q within 1e-6 rad, τ_J within
/// 1e-4 of its largest magnitude and the momentum drift no larger than the explicit automatic
/// integrator's, above the floor of 1e-12 (both are round-off, below the RK4 reference's own:
/// printed). The momentum is kept by its projection (`docs/model.md` §3, *The momentum
/// projection*); without it the drift was 1.7e-10 to 1.05e-9 on the four test arms.
#[test]
fn the_linearly_implicit_method_meets_the_gate() {
    let p = parameters(IntegratorChoice::RosenbrockW, 0.0);
    assert_eq!(p.effective_integration_step(), 1e-3);
    let (reference, automatic) = (reference(), automatic());
    let implicit = default_run(p);
    let scale = largest(&reference.tau_joint);
    let (q, tau) =
        (largest_difference(&implicit.q, &reference.q), largest_difference(&implicit.tau_joint, &reference.tau_joint));
    eprintln!(
        "{NJ} joints, linearly implicit at 1 ms: q {q:.2e} rad, tau_J {:.2e} of its largest ({scale:.1} N.m), \
         momentum drift {:.2e} (automatic {:.2e}, reference {:.2e})",
        tau / scale,
        drift(&implicit),
        drift(automatic),
        drift(reference),
    );
    assert!(q < 1e-6, "q {q:e}");
    assert!(tau < 1e-4 * scale, "tau_J {:e}", tau / scale);
    assert!(drift(&implicit) <= drift(automatic).max(1e-12), "momentum drift {:e}", drift(&implicit));
    assert!(implicit.messages.is_empty(), "{:?}", implicit.messages);
}

/// The error side of the error–cost curve of `docs/model.md` §3 (*The linearly implicit
/// method*; the cost side is `scripts/integrator_cost.sh`): over the default run, q, τ_J / its
/// largest and the momentum drift against the reference, for the integrators 0, 1, 4, 5 and 6 at
/// the curve's steps (0: the automatic step). Prints "refused" for a method the arm's parameters
/// refuse and "diverged" for a run that does not finish (`cargo test --release --test
/// exponential_modes error_cost_curve -- --nocapture`; a few seconds). On the shipped arm every
/// point runs and is within the gate, integrator 6's q error falls at least 4× per halved step
/// (its order is 3, a ratio of 8, and 4 leaves room for the round-off floor that its 0.25 ms
/// point approaches: measured 7.0 and 7.7), and its momentum drift is round-off at every step.
#[test]
fn error_cost_curve() {
    use IntegratorChoice::*;
    let reference = reference();
    let scale = largest(&reference.tau_joint);
    let rows = [
        (Automatic, 0.0),
        (Rk4, 1e-4),
        (Rk4, 2.5e-4),
        (Rk4, 5e-4),
        (Rk4, 1e-3),
        (Rk4JointModes, 1e-3),
        (Rk4ExponentialModes, 1e-3),
        (RosenbrockW, 2.5e-4),
        (RosenbrockW, 5e-4),
        (RosenbrockW, 1e-3),
    ];
    let mut points = Vec::new();
    for (integrator, h) in rows {
        let p = ServicerParameters { integration_tolerance: 0.0, ..parameters(integrator, h) };
        let name = format!("{} {h:e}", free_floating_servicer::mode::Mode::value(integrator));
        let Ok(mut s) = Servicer::new(Model::built_arm(), p) else {
            eprintln!("{name}: refused");
            continue;
        };
        let run = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| record(&mut s, 1200, 1e-2, |_, _| {})));
        match run {
            Ok(run) => {
                let q = largest_difference(&run.q, &reference.q);
                let tau = largest_difference(&run.tau_joint, &reference.tau_joint) / scale;
                eprintln!("{name}: q {q:.2e} rad, tau_J {tau:.2e}, momentum drift {:.2e}", drift(&run));
                points.push((integrator, h, q, tau, drift(&run)));
            }
            Err(_) => eprintln!("{name}: diverged"),
        }
    }
    // On the test arms (`scripts/integrator_gate.sh`) the curve is printed: some of its points
    // are refused (integrator 4 with the torque controller) or diverge (RK4 at 1 ms).
    if ARM.model_name != "FreeFloatingServicer" {
        return;
    }
    assert_eq!(points.len(), rows.len(), "every point of the curve runs on the shipped arm");
    for &(integrator, h, q, tau, _) in &points {
        assert!(q <= 1e-6 && tau <= 1e-4, "{integrator:?} at {h:e}: q {q:e}, tau_J {tau:e}");
    }
    let implicit: Vec<_> = points.iter().filter(|p| p.0 == RosenbrockW).collect();
    for pair in implicit.windows(2) {
        let (fine, coarse) = (pair[0], pair[1]);
        assert!(
            coarse.2 >= 4.0 * fine.2,
            "q error {:e} at {:e} against {:e} at {:e}",
            coarse.2,
            coarse.1,
            fine.2,
            fine.1
        );
    }
    // The momentum projection keeps integrator 6's momentum to round-off at every step (the
    // gate's floor; without it the drift fell 11× per halving from 3.2e-10 at 1 ms).
    for p in &implicit {
        assert!(p.4 <= 1e-12, "drift {:e} at {:e}", p.4, p.1);
    }
}

/// The default tolerance takes no extra substep in the default runs (JT and ID): the outputs
/// are those of the run without the guard, bit for bit; the margin is the factor by which the
/// tolerance may fall before the guard first cuts a step (printed).
#[test]
fn the_default_tolerance_takes_no_extra_substep() {
    for controller in [ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
        let p = ServicerParameters { controller, ..parameters(IntegratorChoice::Rk4ExponentialModes, 0.0) };
        let unguarded = default_run(ServicerParameters { integration_tolerance: 0.0, ..p });
        let guarded = default_run(p);
        assert_eq!(guarded.q, unguarded.q, "{controller:?}");
        assert_eq!(guarded.tau_joint, unguarded.tau_joint, "{controller:?}");
        assert!(guarded.messages.is_empty(), "{:?}", guarded.messages);
        // The margin, to a factor of 2.
        let mut tolerance = p.integration_tolerance;
        while tolerance > 1e-20 {
            let run = default_run(ServicerParameters { integration_tolerance: tolerance / 2.0, ..p });
            if run.q != unguarded.q {
                break;
            }
            tolerance /= 2.0;
        }
        eprintln!(
            "{controller:?}: the guard first cuts a step below a tolerance of {:.1e}: margin {:.0}x",
            tolerance,
            p.integration_tolerance / tolerance
        );
        assert!(p.integration_tolerance / tolerance >= 10.0, "{controller:?}: margin below 10");
    }
}

/// Issue 34's violent transient: the servicer started away from its target, with a base twist
/// and joint rates qd0[k] = 0.1 sin k, the JT law on flexible joints with the target from the
/// (default) inputs; with the grasp of a 17 kg payload at 0.2 s when `grasp`.
fn violent(integrator: IntegratorChoice, h: f64, tolerance: f64, grasp: bool) -> Run {
    let mut p = parameters(integrator, h);
    p.trajectory = TrajectoryMode::Inputs;
    p.integration_tolerance = tolerance;
    p.initial.base_position = Vector3::new(0.1, -0.2, 0.05);
    p.initial.base_orientation = [0.95, 0.1, -0.2, 0.15];
    p.initial.base_velocity = Vector3::new(0.01, -0.02, 0.005);
    p.initial.base_angular_velocity = Vector3::new(0.02, -0.01, 0.03);
    p.initial.qd0 = nalgebra::SVector::<f64, NJ>::from_fn(|k, _| 0.1 * ((k + 1) as f64).sin());
    p.payload.mass = 17.0;
    p.payload.com = Vector3::new(0.3, 0.1, -0.15);
    p.payload.inertia =
        free_floating_servicer::robot::payload::Payload::inertia_from_moments(&[0.8, 1.1, 0.6, 0.05, -0.03, 0.02]);
    // The default target inputs: the flange pose of the default start (the FMU's start values).
    let target = Servicer::new(Model::built_arm(), parameters(integrator, h)).unwrap().inputs().target;
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    s.inputs_mut().target = target;
    // 0.5 s in 1 ms steps; the grasp at 0.2 s.
    record(&mut s, 500, 1e-3, |k, s| {
        if grasp && k == 200 {
            let twist = Vector6::new(0.03, -0.01, 0.02, 0.05, 0.08, -0.04);
            let inputs = s.inputs_mut();
            inputs.target.velocity = [twist[0], twist[1], twist[2]];
            inputs.target.angular_velocity = [twist[3], twist[4], twist[5]];
            inputs.grasp = true;
        }
    })
}

/// The error guard on the violent transient: either the joints stay within 1e-6 rad of RK4 at
/// 20 µs and the momentum moves by less than 1e-9 per 1 ms step, or the guard's warning is
/// logged (once per episode). Printed: the errors and warnings of the automatic integrator, of
/// integrator 5 without the guard and with the default tolerance.
#[test]
fn the_guard_holds_or_warns_on_the_violent_transient() {
    let tolerance = ServicerParameters::for_arm(&ARM).integration_tolerance;
    for grasp in [false, true] {
        let reference = violent(IntegratorChoice::Rk4, 2e-5, 0.0, grasp);
        // Before the grasp: the grasp's impulse moves the momentum by design.
        let before = |run: &Run| Run {
            q: run.q.clone(),
            tau_joint: vec![],
            momentum: run.momentum[..=200].to_vec(),
            messages: vec![],
        };
        let after =
            |run: &Run| Run { q: vec![], tau_joint: vec![], momentum: run.momentum[201..].to_vec(), messages: vec![] };
        let per_step = |run: &Run| {
            if grasp {
                drift_per_sample(&before(run)).max(drift_per_sample(&after(run)))
            } else {
                drift_per_sample(run)
            }
        };
        for (name, integrator, tol) in [
            ("automatic", IntegratorChoice::Automatic, 0.0),
            ("exponential, no guard", IntegratorChoice::Rk4ExponentialModes, 0.0),
            ("exponential, guarded", IntegratorChoice::Rk4ExponentialModes, tolerance),
        ] {
            let clock = std::time::Instant::now();
            let run = violent(integrator, 0.0, tol, grasp);
            let wall = clock.elapsed().as_secs_f64();
            let q = largest_difference(&run.q, &reference.q);
            let momentum = per_step(&run);
            eprintln!(
                "grasp={grasp} {name}: q {q:.2e} rad from RK4 at 20 us, momentum {momentum:.2e} per step \
                 (reference {:.2e}), {} warning(s) {:?}; {wall:.3} s wall",
                per_step(&reference),
                run.messages.len(),
                run.messages.first()
            );
            if tol > 0.0 {
                let accurate = q < 1e-6 && momentum < 1e-9;
                assert!(accurate || !run.messages.is_empty(), "grasp={grasp}: silent error q {q:e}, {momentum:e}");
            }
        }
    }
}
