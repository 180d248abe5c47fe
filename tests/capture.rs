//! The capture (docs/model.md §11): base actuation, the initial motion, and the grasp of a
//! payload, against conservation laws and Pinocchio (tests/reference/capture_reference.json).

mod common;

use common::{json_fixed, json_matrix};
use free_floating_servicer::codec::{StateReader, StateWriter};
use free_floating_servicer::dynamics::centroidal::kinetic_energy;
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::impact::grasp_impact;
use free_floating_servicer::dynamics::kinematics::{forward_kinematics, forward_velocities};
use free_floating_servicer::plant::{BaseMode, Plant, PlantConfig, PlantInput, PlantState};
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Data, Model, Payload, VectorJ, VectorV};
use free_floating_servicer::servicer::{ControllerKind, Input, Outputs, Servicer, ServicerParameters, TrajectoryMode};
use nalgebra::{Matrix3, UnitQuaternion, Vector3, Vector6};

fn reference() -> serde_json::Value {
    serde_json::from_str(
        &std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/tests/reference/capture_reference.json"))
            .unwrap(),
    )
    .unwrap()
}

fn reference_payload(r: &serde_json::Value) -> Payload {
    let p = &r["payload"];
    Payload {
        mass: p["mass"].as_f64().unwrap(),
        com: json_fixed::<3>(&p["com"]),
        inertia: Payload::inertia_from_moments(&json_fixed::<6>(&p["inertia"]).into()),
    }
}

fn state_of(s: &serde_json::Value) -> (Vector3<f64>, UnitQuaternion<f64>, VectorJ, VectorV) {
    let w = json_fixed::<4>(&s["base_orientation_wxyz"]);
    (
        json_fixed::<3>(&s["base_position"]),
        UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(w[0], w[1], w[2], w[3])),
        json_fixed::<7>(&s["q"]),
        json_fixed::<13>(&s["nu"]),
    )
}

/// The arm with the payload lumped into its last link is Pinocchio's model with the payload
/// appended (appendBodyToJoint): CRBA and ABA agree to round-off, 1e-12 relative to the
/// largest element (the sums run over terms of that size).
#[test]
fn the_combined_model_is_pinocchios_with_the_payload_appended() {
    let r = reference();
    let combined = Model::built_arm().with_payload(&reference_payload(&r));
    let config = PlantConfig { flexible: false, ..ServicerParameters::for_arm(&ARM).plant_config() };
    let mut plant = Plant::new(combined.clone(), config).unwrap();
    for (i, s) in r["samples"].as_array().unwrap().iter().enumerate() {
        let (c, q_b, q, nu) = state_of(s);
        let mut data = Data::default();
        forward_kinematics(&combined, &mut data, &c, &q_b, &q);
        let h = crba(&mut data);
        let expected = json_matrix::<13, 13>(&s["mass_matrix"]);
        let err = (h - expected).amax() / expected.amax();
        assert!(err < 1e-12, "sample {i}: CRBA differs by {err:e}");
        let mut state = PlantState::at_rest(c, q_b, q);
        state.set_nu(&nu);
        let input = PlantInput { motor_torque: json_fixed::<7>(&s["tau"]), ..PlantInput::default() };
        let dx = plant.derivative(&state, &input).unwrap();
        let nu_dot = PlantState(dx).nu();
        let expected = json_fixed::<13>(&s["nu_dot"]);
        let err = (nu_dot - expected).amax() / expected.amax();
        assert!(err < 1e-10, "sample {i}: ABA differs by {err:e}");
    }
}

/// The velocities after the grasp equal the independent solve of the constrained momentum
/// balance with Pinocchio's matrices; the impact does not create energy.
#[test]
fn the_impact_matches_pinocchios_momentum_balance() {
    let r = reference();
    let payload = reference_payload(&r);
    let free = Model::built_arm();
    let combined = free.with_payload(&payload);
    let mut worst = 0.0f64;
    for (i, s) in r["samples"].as_array().unwrap().iter().enumerate() {
        let (c, q_b, q, nu) = state_of(s);
        let twist = json_fixed::<6>(&s["grasp_twist"]);
        let mut data = Data::default();
        let impact = grasp_impact(&free, &combined, &mut data, &c, &q_b, &q, &nu, &payload, &twist).unwrap();
        let expected = json_fixed::<13>(&s["nu_after_grasp"]);
        let err = (impact.nu - expected).amax() / expected.amax();
        worst = worst.max(err);
        assert!(err < 1e-11, "sample {i}: nu+ differs by {err:e}");
        forward_velocities(&mut data, &impact.nu);
        let after = kinetic_energy(&data);
        let (e_after, e_before) = (s["energy_after"].as_f64().unwrap(), s["energy_before"].as_f64().unwrap());
        assert!((after - e_after).abs() < 1e-12 * e_after, "sample {i}: energy {after} vs {e_after}");
        assert!(after < e_before, "sample {i}: the impact created energy");
    }
    println!("impact: nu+ within {worst:.1e} of Pinocchio's (relative to the largest element)");
}

/// The parameters of the closed-loop reference: rigid joints, external torques, the target from
/// the inputs, and the reference's payload.
fn capture_parameters(r: &serde_json::Value) -> ServicerParameters {
    ServicerParameters {
        controller: ControllerKind::External,
        flexible_joints: false,
        trajectory: TrajectoryMode::Inputs,
        payload: reference_payload(r),
        ..ServicerParameters::for_arm(&ARM)
    }
}

fn set_target_twist(s: &mut Servicer, twist: &Vector6<f64>) {
    let inputs = s.inputs_mut();
    inputs.target.velocity = [twist[0], twist[1], twist[2]];
    inputs.target.angular_velocity = [twist[3], twist[4], twist[5]];
}

/// Grasp at t = 0, then torques held over each 1 ms communication step for 2 s: the joints
/// follow Pinocchio's integration of its combined model (RK4 at 0.1 ms) to 1e-6 rad, the
/// tolerance of the held-torque reference without a payload (RK4's truncation at 1 ms).
#[test]
fn the_closed_loop_after_the_grasp_follows_pinocchio() {
    let r = reference();
    let mut s = Servicer::new(Model::built_arm(), capture_parameters(&r)).unwrap();
    let twist = json_fixed::<6>(&r["grasp_twist"]);
    set_target_twist(&mut s, &twist);
    s.inputs_mut().grasp = true;
    let tau = &r["tau_command"];
    let (a, f, phi) =
        (json_fixed::<7>(&tau["amplitude"]), json_fixed::<7>(&tau["frequency_hz"]), json_fixed::<7>(&tau["phase"]));
    let h = r["communication_step"].as_f64().unwrap();
    let records = r["closed_loop"]["records"].as_array().unwrap();
    let mut worst = 0.0f64;
    let mut k = 0usize;
    for rec in records {
        let t_end = rec["time"].as_f64().unwrap();
        while (k as f64) * h < t_end - h / 2.0 {
            let t = k as f64 * h;
            s.inputs_mut().tau_command =
                VectorJ::from_fn(|i, _| a[i] * (2.0 * std::f64::consts::PI * f[i] * t + phi[i]).sin());
            assert!(s.advance_to_outputs(h).unwrap().grasped);
            k += 1;
        }
        let q = s.grid_state().q();
        let expected = json_fixed::<7>(&rec["q"]);
        worst = worst.max((q - expected).amax());
    }
    println!("closed loop after the grasp: joints within {worst:.1e} rad of Pinocchio's over 2 s");
    assert!(worst < 1e-6, "joints differ from Pinocchio by {worst:e} rad");
}

fn outputs(s: &mut Servicer) -> Outputs {
    s.outputs().unwrap()
}

/// A loop at 0.1 s into the default run with the target's grasp frame at the flange, tumbling
/// with `twist`, and the grasp asked for.
fn about_to_grasp(p: ServicerParameters, twist: &Vector6<f64>) -> Servicer {
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    for _ in 0..100 {
        s.advance(1e-3).unwrap();
    }
    let o = outputs(&mut s);
    let inputs = s.inputs_mut();
    inputs.target.position = [o.ee_position.x, o.ee_position.y, o.ee_position.z];
    let r = o.ee_orientation;
    inputs.target.orientation = [r.w, r.i, r.j, r.k];
    set_target_twist(&mut s, twist);
    s
}

const TUMBLE: Vector6<f64> = Vector6::new(0.01, -0.005, 0.0, 0.0, 0.02, 0.03);

/// Without actuation the momentum of servicer and target is constant through the grasp and
/// after it (the Jacobian-transpose law holding the target, flexible joints): 1e-10 relative,
/// the round-off of the momentum sums over 2000 steps.
#[test]
fn momentum_is_conserved_through_the_grasp() {
    let p = ServicerParameters { trajectory: TrajectoryMode::Inputs, ..ServicerParameters::for_arm(&ARM) };
    let mut s = about_to_grasp(p, &TUMBLE);
    let before = outputs(&mut s).combined_momentum;
    assert!(before.norm() > 0.1, "the target carries momentum: {before:?}");
    s.inputs_mut().grasp = true;
    let o = s.advance_to_outputs(1e-3).unwrap();
    assert!(o.grasped && o.impulse.norm() > 0.0);
    let mut worst = (o.combined_momentum - before).norm() / before.norm();
    let own = Vector6::new(
        o.momentum_linear.x,
        o.momentum_linear.y,
        o.momentum_linear.z,
        o.momentum_angular.x,
        o.momentum_angular.y,
        o.momentum_angular.z,
    );
    assert_eq!(o.combined_momentum, own, "after the grasp the plant carries the target");
    for _ in 0..2000 {
        let o = s.advance_to_outputs(1e-3).unwrap();
        assert_eq!(o.impulse, Vector6::zeros(), "the impulse holds for the grasp's step only");
        worst = worst.max((o.combined_momentum - before).norm() / before.norm());
    }
    println!("grasp: combined momentum constant to {worst:.1e} relative over 2 s");
    assert!(worst < 1e-10, "momentum changed by {worst:e}");
}

/// With a PD attitude controller on the base (reaction-wheel torque through actuation.torque)
/// the stack stops turning and the inverse-dynamics law, which knows the payload (its Λ includes
/// it), brings the target to rest relative to it: the joint and base rates fall by 1e4 from
/// their peak in 30 s. (The Jacobian transpose with the shipped arm's rotational damping,
/// 4 N·m·s/rad, is lightly damped with a 30 kg target of ~10 kg·m² about the flange:
/// docs/model.md §11.)
#[test]
fn with_attitude_control_the_target_comes_to_rest() {
    {
        let (controller, settled) = (ControllerKind::InverseDynamics, 1e-4);
        let p =
            ServicerParameters { trajectory: TrajectoryMode::Inputs, controller, ..ServicerParameters::for_arm(&ARM) };
        let mut s = about_to_grasp(p, &TUMBLE);
        s.inputs_mut().grasp = true;
        let attitude = s.grid_state().base_orientation();
        let mut peak = 0.0f64;
        let mut last = None;
        for _ in 0..30_000 {
            let o = s.advance_to_outputs(1e-3).unwrap();
            peak = peak.max(o.qd.amax());
            // Attitude error and rate in the base frame: τ = −Kp φ − Kd ω (Kp = 20 N·m/rad,
            // Kd = 60 N·m·s/rad on a stack of ~20 kg·m² about its centre of mass).
            let r = o.base_orientation;
            let error = (attitude.inverse() * r).scaled_axis();
            let rate = r.inverse() * o.base_angular_velocity;
            let torque = -error * 20.0 - rate * 60.0;
            s.inputs_mut().actuation = Vector6::new(0.0, 0.0, 0.0, torque.x, torque.y, torque.z);
            last = Some(o);
        }
        let o = last.unwrap();
        println!(
            "{controller:?}: joint rates {:.1e} rad/s (peak {peak:.1e}), base rate {:.1e} rad/s 30 s after the grasp",
            o.qd.amax(),
            o.base_angular_velocity.norm()
        );
        assert!(o.qd.amax() < settled * peak, "{controller:?}: joint rates {:?}", o.qd);
        assert!(
            o.base_angular_velocity.norm() < settled * peak,
            "{controller:?}: base rate {:?}",
            o.base_angular_velocity
        );
    }
}

/// Actuation changes the momentum by exactly the applied impulse: the force held in the
/// inertial frame over each integration step (ΔP = Σ h R_k F), the torque too (ΔL = Σ h R_k τ
/// with no force).
#[test]
fn actuation_changes_momentum_by_the_impulse() {
    for (force, torque) in
        [(Vector3::new(2.0, -1.0, 0.5), Vector3::zeros()), (Vector3::zeros(), Vector3::new(0.3, 0.2, -0.4))]
    {
        let mut s = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
        s.inputs_mut().actuation = Vector6::new(force.x, force.y, force.z, torque.x, torque.y, torque.z);
        let h = s.integration_step();
        let start = outputs(&mut s);
        let (mut dp, mut dl) = (Vector3::zeros(), Vector3::zeros());
        for _ in 0..3000 {
            let r = s.grid_state().base_orientation();
            dp += r * force * h;
            dl += r * torque * h;
            s.advance(h).unwrap();
        }
        let end = outputs(&mut s);
        let p_err = (end.momentum_linear - start.momentum_linear - dp).norm();
        assert!(p_err < 1e-10 * dp.norm().max(dl.norm()), "linear momentum off by {p_err:e}");
        if force == Vector3::zeros() {
            let l_err = (end.momentum_angular - start.momentum_angular - dl).norm();
            assert!(l_err < 1e-10 * dl.norm(), "angular momentum off by {l_err:e}");
            // The base turned: the impulse is not just h·τ·steps in one frame.
            assert!(end.base_orientation.angle() > 1e-3);
        }
    }
}

/// The initial base twist and joint rates give the momentum outputs their start, which stays.
#[test]
fn the_initial_motion_sets_the_momentum() {
    let mut p = ServicerParameters { controller: ControllerKind::External, ..ServicerParameters::for_arm(&ARM) };
    p.initial.base_position = Vector3::new(1.0, -2.0, 0.5);
    p.initial.base_orientation = [0.9, 0.1, -0.2, 0.3];
    p.initial.base_velocity = Vector3::new(0.01, 0.02, -0.03);
    p.initial.base_angular_velocity = Vector3::new(0.02, -0.01, 0.03);
    p.initial.qd0 = VectorJ::from_fn(|i, _| 0.05 * (i as f64 - 3.0));
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    let o = outputs(&mut s);
    assert_eq!(o.base_position, p.initial.base_position);
    assert_eq!(o.qd, p.initial.qd0);
    // H ν from the CRBA at the initial state, against the momentum output (independent sums).
    let mut data = Data::default();
    let q_b = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(0.9, 0.1, -0.2, 0.3));
    forward_kinematics(s.model(), &mut data, &p.initial.base_position, &q_b, &p.q0);
    let h = crba(&mut data);
    let nu = s.grid_state().nu();
    let generalized = h * nu;
    // The base rows of H ν are [P; L about the base COM].
    let p_lin = Vector3::new(generalized[0], generalized[1], generalized[2]);
    let l_com = Vector3::new(generalized[3], generalized[4], generalized[5]);
    assert!((o.momentum_linear - p_lin).norm() < 1e-12 * p_lin.norm());
    let l_origin = l_com + p.initial.base_position.cross(&p_lin);
    assert!((o.momentum_angular - l_origin).norm() < 1e-12 * l_origin.norm());
    for _ in 0..1000 {
        s.advance(1e-3).unwrap();
    }
    let end = outputs(&mut s);
    assert!((end.momentum_linear - o.momentum_linear).norm() < 1e-12 * p_lin.norm());
    assert!((end.momentum_angular - o.momentum_angular).norm() < 1e-10 * l_origin.norm());
}

fn save(s: &Servicer) -> Vec<u8> {
    let mut w = StateWriter::new();
    s.save_loop(&mut w);
    w.into_bytes()
}

/// A loop restored from bytes saved before or after the grasp continues bit for bit.
#[test]
fn a_restored_loop_continues_bit_for_bit_across_the_grasp() {
    let p = ServicerParameters { trajectory: TrajectoryMode::Inputs, ..ServicerParameters::for_arm(&ARM) };
    let run = |s: &mut Servicer, steps: usize| -> Vec<Vec<f64>> {
        (0..steps).map(|_| s.advance_to_outputs(1e-3).unwrap().values()).collect()
    };
    let mut a = Servicer::new(Model::built_arm(), p).unwrap();
    set_target_twist(&mut a, &Vector6::new(0.0, 0.01, 0.0, 0.03, 0.0, -0.02));
    run(&mut a, 50);
    for grasp_first in [false, true] {
        let mut a = a.clone();
        a.inputs_mut().grasp = true;
        if grasp_first {
            run(&mut a, 10);
        }
        let bytes = save(&a);
        let mut b = Servicer::new(Model::built_arm(), p).unwrap();
        b.set_inputs(*a.inputs());
        b.load_loop(&mut StateReader::new(&bytes)).unwrap();
        assert_eq!(b.grasped(), grasp_first);
        assert_eq!(run(&mut a, 200), run(&mut b, 200), "grasped before saving: {grasp_first}");
    }
}

/// A bad payload, a grasp on a prescribed base, a release and actuation on a prescribed base
/// get clear errors, and nothing changes.
#[test]
fn bad_payloads_and_unsupported_grasps_are_refused() {
    let mut p = ServicerParameters::for_arm(&ARM);
    p.payload.mass = -1.0;
    let e = Servicer::new(Model::built_arm(), p).unwrap_err();
    assert!(e.to_string().contains("payload mass"), "{e}");
    let mut p = ServicerParameters::for_arm(&ARM);
    p.payload.inertia = Matrix3::new(1.0, 2.0, 0.0, 2.0, 1.0, 0.0, 0.0, 0.0, 1.0);
    let e = Servicer::new(Model::built_arm(), p).unwrap_err();
    assert!(e.to_string().contains("payload inertia") && e.to_string().contains("positive definite"), "{e}");

    let prescribed = ServicerParameters { base: BaseMode::Prescribed, ..ServicerParameters::for_arm(&ARM) };
    let mut s = Servicer::new(Model::built_arm(), prescribed).unwrap();
    s.advance(1e-3).unwrap();
    let before = save(&s);
    s.inputs_mut().grasp = true;
    let e = s.advance(1e-3).unwrap_err();
    assert!(e.quantity().is_some_and(|q| q.is(Input::Grasp)), "{e}");
    assert!(e.to_string().contains("free-floating"), "{e}");
    s.inputs_mut().grasp = false;
    s.inputs_mut().actuation[4] = 1.0;
    let e = s.advance(1e-3).unwrap_err();
    assert!(e.to_string().contains("base actuation torque"), "{e}");
    assert_eq!(save(&s), before, "nothing changed");
    let mut p = prescribed;
    p.initial.base_velocity.x = 0.1;
    let e = Servicer::new(Model::built_arm(), p).unwrap_err();
    assert!(e.to_string().contains("initial base velocity"), "{e}");

    let mut s = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
    s.inputs_mut().grasp = true;
    s.advance(1e-3).unwrap();
    let before = save(&s);
    s.inputs_mut().grasp = false;
    let e = s.advance(1e-3).unwrap_err();
    assert!(e.to_string().contains("releasing it is not supported"), "{e}");
    assert_eq!(save(&s), before, "nothing changed");
}

/// With torqueSaturation the applied torque is clipped to the URDF's effort limits.
#[test]
fn torque_saturation_clips_to_the_effort_limits() {
    let model = Model::built_arm();
    let limits: Vec<f64> = model.joints.iter().map(|j| j.effort).collect();
    let p = ServicerParameters {
        controller: ControllerKind::External,
        torque_saturation: true,
        ..ServicerParameters::for_arm(&ARM)
    };
    let mut s = Servicer::new(model, p).unwrap();
    let command = VectorJ::from_fn(|i, _| if i % 2 == 0 { 1e4 } else { -1e4 });
    s.inputs_mut().tau_command = command;
    let o = s.advance_to_outputs(1e-3).unwrap();
    assert_eq!(o.tau, command);
    for i in 0..7 {
        if limits[i] > 0.0 {
            assert_eq!(o.tau_applied[i].abs(), limits[i], "joint {}", i + 1);
        } else {
            assert_eq!(o.tau_applied[i], command[i]);
        }
    }
}

/// The replay's outputs (docs/replay.md). `centerOfMass`: without actuation it moves with the
/// total momentum, P / m, by a path of its own (the spatial momentum of every body): fixed
/// through the built-in manoeuvre while the base moves, and at P / m with the target after the
/// grasp. `payload.*`: the target where the `target.*` inputs put it before the grasp, carried
/// by the flange after it (the grasp frame is the flange frame).
#[test]
fn the_centre_of_mass_moves_with_the_momentum_and_the_target_with_the_flange() {
    // The built-in manoeuvre from rest: zero momentum, the centre of mass stays.
    let p = ServicerParameters::for_arm(&ARM);
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    let o0 = outputs(&mut s);
    let (mut drift, mut base) = (0.0f64, 0.0f64);
    for _ in 0..3000 {
        let o = s.advance_to_outputs(1e-3).unwrap();
        drift = drift.max((o.center_of_mass - o0.center_of_mass).norm());
        base = base.max((o.base_position - o0.base_position).norm());
        let on_flange = o.ee_position + o.ee_orientation * p.payload.com;
        assert!((o.target_body_position - on_flange).norm() < 1e-15, "no target: it is on the flange");
    }
    println!("manoeuvre: the base moves {base:.2e} m, the centre of mass {drift:.1e} m");
    assert!(base > 1e-3 && drift < 1e-12, "base {base:e} m, centre of mass {drift:e} m");

    // A tumbling target at the flange, grasped: before, it is at its inputs' pose; after, on
    // the flange, and the centre of mass (the target's included) moves at P / m.
    let p = ServicerParameters { trajectory: TrajectoryMode::Inputs, ..ServicerParameters::for_arm(&ARM) };
    let mut s = about_to_grasp(p, &TUMBLE);
    let o = outputs(&mut s);
    let t = s.inputs().target;
    let r = UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(
        t.orientation[0],
        t.orientation[1],
        t.orientation[2],
        t.orientation[3],
    ));
    let at_inputs = Vector3::from(t.position) + r * p.payload.com;
    assert!((o.target_body_position - at_inputs).norm() < 1e-15 && o.target_body_orientation.angle_to(&r) < 1e-15);
    s.inputs_mut().grasp = true;
    let g = s.advance_to_outputs(1e-3).unwrap();
    let mass = Model::built_arm().total_mass() + p.payload.mass;
    let (mut worst, mut moved, mut carried) = (0.0f64, 0.0f64, 0.0f64);
    for k in 1..=1000 {
        let o = s.advance_to_outputs(1e-3).unwrap();
        let expected = g.center_of_mass + o.momentum_linear / mass * (k as f64 * 1e-3);
        worst = worst.max((o.center_of_mass - expected).norm());
        moved = moved.max((o.center_of_mass - g.center_of_mass).norm());
        let on_flange = o.ee_position + o.ee_orientation * p.payload.com;
        carried = carried
            .max((o.target_body_position - on_flange).norm())
            .max(o.target_body_orientation.angle_to(&o.ee_orientation));
    }
    println!("after the grasp: the centre of mass moves {moved:.2e} m in 1 s, at P / m to {worst:.1e} m");
    assert!(moved > 1e-5 && worst < 1e-12, "moved {moved:e} m, off P / m by {worst:e} m");
    assert!(carried < 1e-15, "the target is off the flange by {carried:e}");
}
