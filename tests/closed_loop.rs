//! Tests of the closed-loop servicer (controllers, trajectory, sampled-data loop, snapshots).

mod common;

use free_floating_servicer::codec::{StateReader, StateWriter};
use free_floating_servicer::control::OperationalSpace;
use free_floating_servicer::dynamics::aba::{aba, FloatingBase};
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::jacobian::flange_jacobian;
use free_floating_servicer::dynamics::kinematics::flange_acceleration;
use free_floating_servicer::dynamics::motion::Motion;
use free_floating_servicer::dynamics::reduced::reduced_dynamics;
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Model, VectorJ};
use free_floating_servicer::servicer::{
    initial_flange_pose, ControllerKind, Input, MotionInputs, Parameter, Servicer, ServicerParameters, TrajectoryMode,
};
use free_floating_servicer::Error;
use nalgebra::{UnitQuaternion, Vector3, Vector6};

fn params(controller: ControllerKind, flexible: bool) -> ServicerParameters {
    ServicerParameters { controller, flexible_joints: flexible, ..ServicerParameters::for_arm(&ARM) }
}

/// Runs the default 12 s manoeuvre at 1 ms output steps; returns the largest position and
/// orientation errors during tracking, the largest after the manoeuvre (t ≥ 9.5 s) and the
/// largest momentum norm.
struct RunSummary {
    max_position: f64,
    max_orientation: f64,
    steady_position: f64,
    steady_orientation: f64,
    max_momentum: f64,
}

fn run_default(p: ServicerParameters) -> RunSummary {
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    let mut r = RunSummary {
        max_position: 0.0,
        max_orientation: 0.0,
        steady_position: 0.0,
        steady_orientation: 0.0,
        max_momentum: 0.0,
    };
    for k in 1..=12000 {
        s.advance(1e-3).unwrap();
        let o = s.outputs().unwrap();
        let (ep, eo) = (o.error_position.norm(), o.error_orientation.norm());
        r.max_position = r.max_position.max(ep);
        r.max_orientation = r.max_orientation.max(eo);
        if k >= 9500 {
            r.steady_position = r.steady_position.max(ep);
            r.steady_orientation = r.steady_orientation.max(eo);
        }
        r.max_momentum = r.max_momentum.max(o.momentum_linear.norm()).max(o.momentum_angular.norm());
    }
    r
}

/// Tests 1 and 9: the paper's §4.2 steady state for ID (≤ 1e-6 m, ≤ 0.001°), and the ranking
/// ID rigid < JT rigid, ID flexible worse than ID rigid. Momentum stays at zero throughout.
#[test]
fn paper_ranking_and_inverse_dynamics_steady_state() {
    let jt_rigid = run_default(params(ControllerKind::JacobianTranspose, false));
    let id_rigid = run_default(params(ControllerKind::InverseDynamics, false));
    let id_flex = run_default(params(ControllerKind::InverseDynamics, true));
    let jt_flex = run_default(params(ControllerKind::JacobianTranspose, true));
    for (name, r) in
        [("JT rigid", &jt_rigid), ("ID rigid", &id_rigid), ("ID flexible", &id_flex), ("JT flexible", &jt_flex)]
    {
        eprintln!(
            "{name}: max {:.3e} m / {:.3e}°, steady {:.3e} m / {:.3e}°, |h| ≤ {:.1e}",
            r.max_position,
            r.max_orientation.to_degrees(),
            r.steady_position,
            r.steady_orientation.to_degrees(),
            r.max_momentum
        );
        // Zero initial momentum; RK4 conserves it to ~1e-12 of the momentum scale (~1 kg·m/s).
        assert!(r.max_momentum < 1e-10, "{name}: momentum reached {:e}", r.max_momentum);
    }
    assert!(id_rigid.steady_position <= 1e-6, "ID steady-state position error {:e} m", id_rigid.steady_position);
    assert!(
        id_rigid.steady_orientation.to_degrees() <= 1e-3,
        "ID steady-state orientation error {:e}°",
        id_rigid.steady_orientation.to_degrees()
    );
    assert!(
        id_rigid.max_position < jt_rigid.max_position,
        "ranking: ID rigid {:e} m should beat JT rigid {:e} m",
        id_rigid.max_position,
        jt_rigid.max_position
    );
    assert!(
        id_flex.max_position > id_rigid.max_position,
        "flexible joints should degrade ID: {:e} vs {:e}",
        id_flex.max_position,
        id_rigid.max_position
    );
    assert!(id_flex.max_orientation > id_rigid.max_orientation);
}

fn regulation(controller: ControllerKind, offset: Vector3<f64>, rotation: UnitQuaternion<f64>) -> (Servicer, Motion) {
    let p = ServicerParameters {
        controller,
        flexible_joints: false,
        trajectory: TrajectoryMode::Inputs,
        ..ServicerParameters::for_arm(&ARM)
    };
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    let (p0, r0) = initial_flange_pose(s.model(), &p.q0);
    let target = Motion::at_rest(p0 + offset, rotation * r0);
    let mut inputs = *s.inputs();
    inputs.target = MotionInputs::from_motion(&target);
    s.set_inputs(inputs);
    (s, target)
}

/// Test 2: with M = I and a target step, the linearized loop obeys eq. 16,
/// Δẍ + K_d Δẋ + K_p Δx = 0 (poles −5 and −8 for K_p = 40, K_d = 13), whose solution from rest
/// is Δx = x0 (8/3 e^{−5t} − 5/3 e^{−8t}). The controller holds its torque over T = 1 ms, which
/// delays the loop by ~T/2: a relative error of order |s|·T/2 ≤ 0.4 %. Bound: 1 % of the step.
#[test]
fn inverse_dynamics_error_follows_equation_16() {
    let x0 = -0.01; // Δp_x = p_c − p_t = −1 cm: the target is 1 cm ahead in +x
    let (mut s, _) =
        regulation(ControllerKind::InverseDynamics, Vector3::new(-x0, 0.0, 0.0), UnitQuaternion::identity());
    let t = 1e-3;
    let mut worst_continuous = 0.0f64;
    for k in 1..=2000 {
        s.advance(t).unwrap();
        let o = s.outputs().unwrap();
        let time = k as f64 * t;
        let continuous = x0 * (8.0 / 3.0 * (-5.0 * time).exp() - 5.0 / 3.0 * (-8.0 * time).exp());
        worst_continuous = worst_continuous.max((o.error_position.x - continuous).abs());
        // The other axes stay decoupled.
        assert!(o.error_position.y.abs().max(o.error_position.z.abs()) < 1e-3 * x0.abs());
        assert!(o.error_orientation.norm() < 1e-3 * x0.abs());
    }
    eprintln!("eq. 16: |Δx − analytic solution| ≤ {worst_continuous:.3e} m (step {} m)", x0.abs());
    assert!(worst_continuous < 1e-2 * x0.abs(), "mismatch with eq. 16: {worst_continuous:e} m");
}

/// Test 3: the null-space torque (I − J*ᵀJ̄*ᵀ)Γ changes no flange acceleration.
#[test]
fn null_space_torque_produces_no_flange_acceleration() {
    let model = Model::built_arm();
    let mut r = common::rng(31);
    let mut checked = 0;
    for _ in 0..40 {
        let st = common::random_state(&mut r);
        let mut data = common::kinematics_at(&model, &st);
        let h = crba(&mut data);
        let jac = flange_jacobian(&data);
        let red = reduced_dynamics(&h, &jac).unwrap();
        let os = OperationalSpace::new(&red).unwrap();
        if os.is_regularized() {
            // Near a singularity Λ is damped and the projection is only approximate.
            continue;
        }
        checked += 1;
        let gamma = common::uniform::<7>(&mut r, 10.0);
        let tau0 = common::uniform::<7>(&mut r, 5.0);
        let accel = |tau: &VectorJ, data: &mut free_floating_servicer::robot::Data| {
            let a = aba(data, &st.nu, &FloatingBase::default(), tau, &Vector3::zeros(), &Vector6::zeros()).unwrap();
            (flange_acceleration(data, &st.nu, &a), a)
        };
        let (a0, _) = accel(&tau0, &mut data);
        let null = os.null_space_torque(&gamma);
        let (a1, full) = accel(&(tau0 + null), &mut data);
        let scale = a0.norm().max(1.0);
        assert!((a1 - a0).norm() < 1e-9 * scale, "null-space torque moved the flange by {:e}", (a1 - a0).norm());
        // It is not trivially zero: the joints do accelerate.
        let (_, base) = accel(&tau0, &mut data);
        assert!((full - base).norm() > 1e-3, "null-space torque should move the joints");
        // And the projector agrees with the matrix form.
        assert!((os.null_space_projector() * gamma - null).norm() < 1e-10 * gamma.norm());
    }
    assert!(checked >= 25, "only {checked} of 40 random states were away from singularities");
}

/// Test 4: the Jacobian-transpose controller regulates to a fixed target from a 2.4 cm / 5°
/// offset (error below 1e-3 of the start after 10 s and still falling), and the closed loop
/// keeps the zero momentum it started with, to 1e-9 of the momentum scale of the motion
/// (total mass × largest flange speed: there is no initial momentum to be relative to).
#[test]
fn jacobian_transpose_regulates_and_conserves_momentum() {
    let rot = UnitQuaternion::from_euler_angles(0.05, -0.06, 0.04);
    let (mut s, _) = regulation(ControllerKind::JacobianTranspose, Vector3::new(0.02, -0.01, 0.01), rot);
    let first = {
        s.advance(1e-3).unwrap();
        s.outputs().unwrap()
    };
    let (mut worst_h, mut top_speed, mut at_5s) = (0.0f64, 0.0f64, 0.0f64);
    let mut last = first.ee_position;
    for k in 0..10000 {
        s.advance(1e-3).unwrap();
        let o = s.outputs().unwrap();
        worst_h = worst_h.max(o.momentum_linear.norm()).max(o.momentum_angular.norm());
        top_speed = top_speed.max((o.ee_position - last).norm() / 1e-3);
        last = o.ee_position;
        if k == 5000 {
            at_5s = o.error_position.norm();
        }
    }
    let o = s.outputs().unwrap();
    let scale = s.model().total_mass() * top_speed;
    eprintln!(
        "JT regulation: error {:.3e} m / {:.3e}° after 10 s (from {:.3e} m), |h| ≤ {worst_h:.1e}",
        o.error_position.norm(),
        o.error_orientation.norm().to_degrees(),
        first.error_position.norm()
    );
    assert!(first.error_position.norm() > 0.02);
    assert!(
        o.error_position.norm() < 1e-3 * first.error_position.norm(),
        "JT did not converge: {:e} m",
        o.error_position.norm()
    );
    assert!(
        o.error_position.norm() < 0.5 * at_5s,
        "JT stopped converging: {:e} m at 5 s, {:e} m at 10 s",
        at_5s,
        o.error_position.norm()
    );
    assert!(
        o.error_orientation.norm() < 1e-3 * 0.1,
        "JT did not converge in orientation: {:e} rad",
        o.error_orientation.norm()
    );
    assert!(worst_h < 1e-9 * scale, "momentum {worst_h:e}, scale {scale:e} kg·m/s");
    // The base moved (the reaction is real) while the momentum stayed zero.
    assert!(o.base_position.norm() > 1e-4);
}

/// Test 5: the trajectory does not depend on the communication steps: 1 ms, 10 ms, 0.37 ms
/// and a random sequence of steps agree to 1e-12 at common time points.
#[test]
fn communication_step_does_not_change_the_trajectory() {
    let p = ServicerParameters {
        maneuver: free_floating_servicer::control::trajectory::ManeuverParameters {
            start: 0.1,
            duration: 1.5,
            ..ServicerParameters::for_arm(&ARM).maneuver
        },
        ..ServicerParameters::for_arm(&ARM)
    };
    let horizon = 1.85;
    let run = |steps: &mut dyn Iterator<Item = f64>| {
        let mut s = Servicer::new(Model::built_arm(), p).unwrap();
        let mut out = Vec::new();
        for h in steps {
            if s.time() + h > horizon + 1e-9 {
                break;
            }
            s.advance(h).unwrap();
            out.push((s.time(), s.outputs().unwrap().values()));
        }
        out
    };
    let reference = run(&mut std::iter::repeat(1e-3));
    let at = |t: f64| reference.iter().find(|(tr, _)| (tr - t).abs() < 1e-12).map(|(_, v)| v.clone());
    let mut r = common::rng(5);
    use rand::Rng;
    let random: Vec<f64> = (0..4000).map(|_| r.gen_range(1..=40) as f64 * 5e-5).collect();
    let schemes: [(&str, Box<dyn Iterator<Item = f64>>); 3] = [
        ("10 ms", Box::new(std::iter::repeat(1e-2))),
        ("0.37 ms", Box::new(std::iter::repeat(3.7e-4))),
        ("random", Box::new(random.into_iter())),
    ];
    for (name, mut steps) in schemes {
        let out = run(&mut steps);
        let mut compared = 0;
        let mut worst = 0.0f64;
        for (t, v) in &out {
            // Common time points: multiples of 1 ms (to within accumulated round-off of the time).
            let k = (t / 1e-3).round();
            if (t - k * 1e-3).abs() < 1e-12 && k > 0.0 {
                let rv = at(k * 1e-3).expect("reference point");
                let d = v.iter().zip(&rv).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
                worst = worst.max(d);
                compared += 1;
            }
        }
        eprintln!("{name}: {compared} common points, largest difference {worst:.3e}");
        assert!(compared >= 5, "{name}: too few common points ({compared})");
        assert!(worst < 1e-12, "{name}: outputs differ by {worst:e}");
    }
}

/// Test 6: a restored state continues bit for bit — as a value and through the loop's saved
/// part (`save_loop` / `load_loop`, what the FMU state holds beside the variables' values; the
/// whole FMU state through bytes and other instances is `tests/servicer_instance.rs`).
#[test]
fn restored_state_continues_bit_for_bit() {
    let mut a = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
    for _ in 0..1234 {
        a.advance(1e-3).unwrap();
    }
    a.advance(3.3e-4).unwrap(); // between grid points
    let value = a.clone();
    let mut w = StateWriter::new();
    a.save_loop(&mut w);
    let bytes = w.into_bytes();
    let mut from_bytes = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
    from_bytes.set_inputs(*a.inputs());
    let mut r = StateReader::new(&bytes);
    from_bytes.load_loop(&mut r).unwrap();
    r.finish().unwrap();
    let mut from_value = value;
    for s in [&mut a, &mut from_value, &mut from_bytes] {
        for _ in 0..700 {
            s.advance(1.1e-3).unwrap();
        }
    }
    let (oa, ov, ob) =
        (a.outputs().unwrap().values(), from_value.outputs().unwrap().values(), from_bytes.outputs().unwrap().values());
    let bits = |v: &Vec<f64>| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(&oa), bits(&ov), "restored value diverged");
    assert_eq!(bits(&oa), bits(&ob), "restored bytes diverged");
}

/// Test 6: a truncated loop part, one forged off the grid, or one saved with another robot is
/// rejected and changes nothing.
#[test]
fn corrupted_snapshots_are_rejected() {
    let mut a = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
    a.advance(0.05).unwrap();
    let mut w = StateWriter::new();
    a.save_loop(&mut w);
    let bytes = w.into_bytes();
    let before = a.outputs().unwrap().values();
    // The time, the third field after the fingerprint and the grid state (u64, length, values):
    // off the grid by half a step.
    let time_at = 8 + 8 + 8 * free_floating_servicer::plant::NX + 8;
    let mut off_grid = bytes.clone();
    let t = f64::from_le_bytes(off_grid[time_at..time_at + 8].try_into().unwrap()) + 5e-4;
    off_grid[time_at..time_at + 8].copy_from_slice(&t.to_le_bytes());
    for (name, b) in [("truncated", &bytes[..bytes.len() - 9]), ("off the grid", &off_grid[..]), ("empty", &[][..])] {
        let err = a.load_loop(&mut StateReader::new(b)).unwrap_err();
        assert!(matches!(err, Error::Snapshot(_)), "{name}: {err}");
        eprintln!("{name}: {err}");
    }
    assert_eq!(a.outputs().unwrap().values(), before);
    // Another robot model is refused.
    let other = Model::from_urdf_str(
        &include_str!("../resources/servicer.urdf").replace("<mass value=\"4.1\"/>", "<mass value=\"4.2\"/>"),
        "other.urdf",
    )
    .unwrap();
    let mut b = Servicer::new(other, ServicerParameters::for_arm(&ARM)).unwrap();
    let err = b.load_loop(&mut StateReader::new(&bytes)).unwrap_err();
    assert!(err.to_string().contains("different robot model"), "{err}");
}

/// Test 7: target q and −q give identical torques; a non-normalized target is normalized; a
/// zero quaternion is rejected with an error and nothing changes.
#[test]
fn target_quaternion_handling() {
    let rot = UnitQuaternion::from_euler_angles(0.1, -0.2, 0.15);
    let torque_for = |w: [f64; 4]| {
        let (mut s, _) = regulation(ControllerKind::JacobianTranspose, Vector3::new(0.01, 0.0, 0.0), rot);
        let mut i = *s.inputs();
        i.target.orientation = w;
        s.set_inputs(i);
        s.advance(2e-3).unwrap();
        s.outputs().unwrap().tau
    };
    let (_, r0) = initial_flange_pose(&Model::built_arm(), &ServicerParameters::for_arm(&ARM).q0);
    let q = rot * r0;
    let w = [q.w, q.i, q.j, q.k];
    let t_pos = torque_for(w);
    let t_neg = torque_for(w.map(|x| -x));
    let t_big = torque_for(w.map(|x| 3.0 * x));
    assert_eq!(t_pos, t_neg, "q and −q must give identical torques");
    assert!((t_pos - t_big).norm() < 1e-12 * t_pos.norm(), "non-normalized target: {:e}", (t_pos - t_big).norm());
    assert!(t_pos.norm() > 1.0, "the target should produce a real torque");

    let (mut s, _) = regulation(ControllerKind::JacobianTranspose, Vector3::zeros(), UnitQuaternion::identity());
    s.advance(1e-3).unwrap();
    let before = (s.time(), s.outputs().unwrap().values());
    let good = *s.inputs();
    let mut i = good;
    i.target.orientation = [0.0; 4];
    s.set_inputs(i);
    let err = s.advance(1e-3).unwrap_err();
    let named = |e: &Error| e.quantity().is_some_and(|q| q.is(Input::TargetOrientation));
    assert!(named(&err) && err.to_string().contains("quaternion"), "{err}");
    // The pending sample reads the inputs now set (direct feedthrough): the outputs refuse them too.
    assert!(named(&s.outputs().unwrap_err()));
    s.set_inputs(good);
    assert_eq!((s.time(), s.outputs().unwrap().values()), before, "a rejected step changes nothing");
    i.target.orientation = [f64::NAN, 0.0, 0.0, 1.0];
    s.set_inputs(i);
    assert!(s.advance(1e-3).is_err());
}

/// Test 8: at a kinematic singularity (arm stretched, q = 0) both controllers give finite
/// torques, warn once, and the loop stays finite.
#[test]
fn singular_configuration_gives_finite_torques() {
    for controller in [ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
        let p = ServicerParameters {
            controller,
            flexible_joints: false,
            trajectory: TrajectoryMode::Inputs,
            q0: VectorJ::zeros(),
            ..ServicerParameters::for_arm(&ARM)
        };
        let mut s = Servicer::new(Model::built_arm(), p).unwrap();
        let mut i = *s.inputs();
        i.target.position[2] += 0.05; // beyond reach along the stretched arm
        i.target.position[0] += 0.02;
        s.set_inputs(i);
        let mut messages = s.take_messages();
        let o0 = s.outputs().unwrap();
        assert!(o0.sigma_min() < 1e-6, "q = 0 should be singular, σ_min = {}", o0.sigma_min());
        for _ in 0..300 {
            s.advance(1e-3).unwrap();
            let o = s.outputs().unwrap();
            assert!(o.values().iter().all(|v| v.is_finite()), "{controller:?}: non-finite output");
            messages.extend(s.take_messages());
        }
        eprintln!("{controller:?}: {messages:?}");
        assert_eq!(messages.len(), 1, "{controller:?}: the singularity is reported once, got {messages:?}");
        assert!(messages[0].contains("singularity"));
    }
}

/// docs/model.md §3: halving the internal step changes every output by < 1e-8 of its scale (1 m,
/// 1 rad, 1 N·m) over the default 12 s run, for the automatic choice (1 ms: RK4 with rigid
/// joints, RK4 with the joint-mode term with flexible joints), both impedance controllers.
#[test]
fn automatic_integration_step_is_converged() {
    for (controller, flexible) in [
        (ControllerKind::JacobianTranspose, true),
        (ControllerKind::JacobianTranspose, false),
        (ControllerKind::InverseDynamics, false),
        (ControllerKind::InverseDynamics, true),
    ] {
        let base = params(controller, flexible);
        let fine = ServicerParameters { integration_step: base.effective_integration_step() / 2.0, ..base };
        let worst = common::largest_output_difference(base, fine, 1200, 1e-2);
        eprintln!("{controller:?}, flexible {flexible}: halving the step changes outputs by {worst:.3e}");
        assert!(worst < 1e-8, "{controller:?} flexible={flexible}: {worst:e}");
    }
}

/// Parameter validation names the parameter (in the model's words; the FMU's rows check their
/// ranges under the variables' names, `tests/python/test_servicer.py`).
#[test]
fn bad_parameters_are_named() {
    let d = ServicerParameters::for_arm(&ARM);
    let bad = [
        (ServicerParameters { control_period: 0.0, ..d }, Parameter::ControlPeriod, "control period"),
        (ServicerParameters { integration_step: 3e-4, ..d }, Parameter::IntegrationStep, "integration step"),
        (ServicerParameters { null_space_damping: f64::NAN, ..d }, Parameter::NullSpaceDamping, "null-space damping"),
        (
            ServicerParameters { q0: VectorJ::repeat(f64::INFINITY), ..d },
            Parameter::InitialJointAngles,
            "initial joint angles[1]",
        ),
        (
            ServicerParameters { gravity_compensation: -1.0, ..d },
            Parameter::GravityCompensation,
            "gravity-compensation scale",
        ),
    ];
    for (p, parameter, name) in bad {
        let e = Servicer::new(Model::built_arm(), p).unwrap_err();
        assert!(e.quantity().is_some_and(|q| q.is(parameter)), "{e} should be about {parameter:?}");
        assert!(e.to_string().contains(name), "{e} should name {name}");
    }
    let mut p = ServicerParameters::for_arm(&ARM);
    p.maneuver.duration = -1.0;
    assert!(Servicer::new(Model::built_arm(), p).unwrap_err().to_string().contains("manoeuvre duration"));
    p = ServicerParameters::for_arm(&ARM);
    p.elasticity.stiffness[4] = 0.0;
    assert!(Servicer::new(Model::built_arm(), p).unwrap_err().to_string().contains("joint stiffness[5]"));
}

/// Controller 0 passes tauCommand through (sampled and held) and a NaN command is rejected.
#[test]
fn external_torque_is_sampled_and_held() {
    let p = ServicerParameters {
        controller: ControllerKind::External,
        flexible_joints: false,
        ..ServicerParameters::for_arm(&ARM)
    };
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    let mut i = *s.inputs();
    i.tau_command = VectorJ::from([0.5, -0.2, 0.1, 0.3, 0.0, 0.01, -0.01]);
    s.set_inputs(i);
    s.advance(1.5e-3).unwrap();
    // The command set before the first step is the torque from t = 0 on (held at 1.5 ms).
    assert_eq!(s.outputs().unwrap().tau, i.tau_command);
    assert!(s.outputs().unwrap().qd.norm() > 0.0);
    // Target inputs are unused with the built-in trajectory: a zero quaternion there is no error.
    i.target.orientation = [0.0; 4];
    s.set_inputs(i);
    s.advance(1e-3).unwrap();
    i.tau_command[3] = f64::NAN;
    s.set_inputs(i);
    let e = s.advance(1e-3).unwrap_err().to_string();
    assert!(e.contains("motor torque command[4]"), "{e}");
}

/// A step too large for the joint stiffness diverges: the error says so and nothing changes.
#[test]
fn unstable_integration_step_is_reported() {
    let mut p = ServicerParameters::for_arm(&ARM);
    p.elasticity.stiffness = VectorJ::repeat(1e8);
    p.maneuver.start = 0.0;
    p.maneuver.duration = 0.5;
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    let before = s.time();
    let e = s.advance(2.0).unwrap_err().to_string();
    assert!(e.contains("the integration step (1e-3 s) is too coarse"), "{e}");
    assert_eq!(s.time(), before, "a failed step changes nothing");
}

/// Reading the outputs changes nothing: the mount wrench's plant derivative, kept for the next
/// step's first stage, is that stage's derivative bit for bit, and is not used when the inputs
/// change after the read (a new `tauCommand`, `Fe` or base motion: another torque, flange
/// wrench or base state at the stage). Runs with outputs read after every 1 ms step, every 10
/// ms or never give the same bits, for the external, both impedance laws, flexible and rigid,
/// free-floating and prescribed base; and with only the torque command changed after the read
/// (with flexible joints the kept link accelerations are then reused, the motor accelerations
/// recomputed).
#[test]
fn reading_outputs_leaves_the_trajectory_unchanged() {
    use free_floating_servicer::plant::BaseMode;
    for (controller, flexible, base) in [
        (ControllerKind::External, true, BaseMode::FreeFloating),
        (ControllerKind::JacobianTranspose, true, BaseMode::FreeFloating),
        (ControllerKind::InverseDynamics, true, BaseMode::FreeFloating),
        (ControllerKind::JacobianTranspose, false, BaseMode::FreeFloating),
        (ControllerKind::JacobianTranspose, true, BaseMode::Prescribed),
    ] {
        let p = ServicerParameters { base, ..params(controller, flexible) };
        // What changes after a read: every input, or only the motor torque command (the kept
        // derivative then differs from the next stage only in the motor torque).
        for only_torque in [false, true] {
            let run = |read_every: Option<usize>| {
                let mut s = Servicer::new(Model::built_arm(), p).unwrap();
                let mut states = Vec::new();
                for k in 0..3000 {
                    s.advance(1e-3).unwrap();
                    if read_every.is_some_and(|n| k % n == 0) {
                        s.outputs().unwrap();
                    }
                    // Inputs of the next step, set after the read.
                    let t = k as f64 * 1e-3;
                    let inputs = s.inputs_mut();
                    inputs.tau_command = VectorJ::repeat(0.05 * (7.0 * t).sin());
                    if only_torque {
                        inputs.fe = Vector6::new(0.2, 0.0, 0.1, 0.0, 0.01, 0.0);
                    } else {
                        inputs.fe = Vector6::new(0.2 * (3.0 * t).cos(), 0.0, 0.1, 0.0, 0.01 * t, 0.0);
                        inputs.base_motion.position = [1e-3 * (2.0 * t).sin(), 0.0, 0.0];
                        inputs.base_motion.velocity = [2e-3 * (2.0 * t).cos(), 0.0, 0.0];
                        inputs.base_motion.acceleration = [-4e-3 * (2.0 * t).sin(), 0.0, 0.0];
                    }
                    if k % 100 == 99 {
                        states.push(s.current_state().unwrap().0);
                    }
                }
                states
            };
            let bits = |v: &Vec<free_floating_servicer::plant::StateVector>| -> Vec<u64> {
                v.iter().flat_map(|x| x.iter().map(|f| f.to_bits())).collect()
            };
            let never = bits(&run(None));
            let case = format!("{controller:?} flexible={flexible} {base:?} only_torque={only_torque}");
            assert_eq!(bits(&run(Some(1))), never, "{case}: read every step");
            assert_eq!(bits(&run(Some(10))), never, "{case}: read every 10 steps");
        }
    }
}
