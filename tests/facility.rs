//! The ground facility as a twin (`docs/model.md` §7–10): joint friction, the prescribed-base
//! mode of the servicer, the base emulator, and their loop against the free-floating run.

mod common;

use common::{random_state, rng, uniform};
use free_floating_servicer::dynamics::aba::{aba, FloatingBase, PrescribedBase};
use free_floating_servicer::dynamics::kinematics::forward_kinematics;
use free_floating_servicer::dynamics::motion::Motion;
use free_floating_servicer::facility::{BaseEmulator, EmulatorParameters};
use free_floating_servicer::fmu::{StateReader, StateWriter};
use free_floating_servicer::plant::friction::JointFriction;
use free_floating_servicer::plant::prescribed_base::force_on_arm;
use free_floating_servicer::plant::{BaseMode, Plant, PlantConfig, PlantInput, PlantState};
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Data, Model, VectorJ, VectorV};
use free_floating_servicer::servicer::{ControllerKind, Servicer, ServicerParameters, TrajectoryMode};
use free_floating_servicer::spatial::{cross_force, spatial};
use nalgebra::{UnitQuaternion, Vector3, Vector6};

fn earth() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -9.81)
}

// ----------------------------------------------------------------------------- friction (§7)

/// The defaults add nothing: no friction, free-floating base, exact gravity compensation, the
/// automatic steps of docs/model.md §3; and the plant's derivative with friction rows at zero
/// (any smoothing velocity) is the frictionless one bit for bit at random states, rates of both
/// signs and signed zeros included (the friction torque is +0.0 exactly, and x − (+0.0) = x).
#[test]
fn zero_friction_changes_nothing_bit_for_bit() {
    let p = ServicerParameters::for_arm(&ARM);
    assert_eq!(p.friction.coulomb, VectorJ::zeros());
    assert_eq!(p.friction.viscous, VectorJ::zeros());
    assert_eq!(p.base, BaseMode::FreeFloating);
    assert_eq!(p.gravity_compensation, 1.0);
    assert_eq!(p.effective_integration_step(), 1e-3);
    assert_eq!(ServicerParameters { flexible_joints: false, ..p }.effective_integration_step(), 1e-3);

    let model = Model::built_arm();
    let mut r = rng(12);
    for flexible in [true, false] {
        let config = PlantConfig { flexible, elasticity: p.elasticity, gravity: earth(), torque_control: None };
        let mut plain = Plant::new(model.clone(), config).unwrap();
        let zero = JointFriction { smoothing_velocity: 1e-6, ..JointFriction::none() };
        let mut with_rows = Plant::new(model.clone(), config).unwrap().with_friction(zero).unwrap();
        for k in 0..50 {
            let rs = random_state(&mut r);
            let mut s = PlantState::at_rest(rs.base_position, rs.base_orientation, rs.q);
            s.set_nu(&rs.nu);
            let mut theta_dot: VectorJ = uniform(&mut r, 1.0);
            theta_dot[k % 7] = if k % 2 == 0 { -0.0 } else { 0.0 };
            s.set_theta(&(rs.q + uniform::<7>(&mut r, 1e-3)), &theta_dot);
            let mut tau: VectorJ = uniform(&mut r, 5.0);
            tau[(k + 3) % 7] = -0.0;
            let input = PlantInput { motor_torque: tau, flange_wrench: uniform(&mut r, 2.0), ..Default::default() };
            let (a, b) = (plain.derivative(&s, &input).unwrap(), with_rows.derivative(&s, &input).unwrap());
            assert!(a.iter().zip(b.iter()).all(|(x, y)| x.to_bits() == y.to_bits()), "flexible {flexible}, state {k}");
        }
    }
}

/// With rigid joints the automatic step does not resolve friction (its rate constant depends on
/// the configuration's joint-space inertia): the loop says so, naming the step to set; flexible
/// joints adapt the step and say nothing.
#[test]
fn rigid_joints_with_friction_warn_about_the_step() {
    let mut p = ServicerParameters { flexible_joints: false, ..ServicerParameters::for_arm(&ARM) };
    p.friction.coulomb = VectorJ::repeat(0.5);
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    let m = s.take_messages();
    assert!(m.len() == 1 && m[0].contains("set integrationStep"), "{m:?}");
    // the step it names: 0.25 · λ_min(H*(q0)) · v_s / (F_c/v_s) = 0.25 · 0.0068 · 1e-3 / 0.5
    assert!(m[0].contains("3.41e-6"), "{}", m[0]);
    let flexible = ServicerParameters { flexible_joints: true, ..p };
    assert!(Servicer::new(Model::built_arm(), flexible).unwrap().take_messages().is_empty());
}

/// A friction coefficient too small to matter takes the friction path and reproduces the
/// frictionless run of the default manoeuvre: the law is continuous at zero (1e-12 N·m gives
/// differences ~1e-12 of the outputs' scale, not a jump).
#[test]
fn vanishing_friction_is_continuous_with_none() {
    let p = ServicerParameters::for_arm(&ARM);
    let mut tiny = p;
    tiny.friction.coulomb = VectorJ::repeat(1e-12);
    assert!(tiny.friction.is_active());
    let worst = common::largest_output_difference(p, tiny, 300, 1e-2);
    assert!(worst > 0.0 && worst < 1e-9, "1e-12 N·m of friction changes the outputs by {worst:e}");
}

/// Friction only dissipates: torque-free motion (τ_m = 0, no joint damping, so friction is the
/// only loss) loses energy at every step, the loss equals the friction work ∫ τ_f·v dt, and
/// momentum is still conserved (friction is internal).
///
/// Tolerances: without friction the same motion conserves energy to ~1e-12 relative per step
/// (RK4, `tests/conservation.rs`), so a rise of more than 1e-10·E₀ in one step would be
/// friction feeding energy. The work is integrated by the trapezoidal rule on the steps, whose
/// error (h²/12 · max|P̈| · t) bounds the balance at 1e-5·E₀ here.
#[test]
fn friction_only_dissipates() {
    let friction = JointFriction {
        coulomb: VectorJ::from([0.5, 0.5, 0.4, 0.4, 0.2, 0.2, 0.2]),
        viscous: VectorJ::repeat(0.05),
        smoothing_velocity: 1e-3,
    };
    for (flexible, h, t_end) in [(true, 5e-5, 4.0_f64), (false, 1e-5, 2.0)] {
        let mut elasticity = ServicerParameters::for_arm(&ARM).elasticity;
        elasticity.damping = VectorJ::zeros();
        let config = PlantConfig { flexible, elasticity, gravity: Vector3::zeros(), torque_control: None };
        let mut plant = Plant::new(Model::built_arm(), config).unwrap().with_friction(friction).unwrap();
        let mut s =
            PlantState::at_rest(Vector3::zeros(), UnitQuaternion::identity(), ServicerParameters::for_arm(&ARM).q0);
        let nu = VectorV::from_column_slice(&[0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.8, -0.6, 0.9, 0.7, -0.8, 0.75, -0.5]);
        s.set_nu(&nu);
        s.set_theta(&s.q(), &nu.fixed_rows::<7>(6).into_owned());
        let p0 = plant.momentum(&s);
        let e0 = plant.energy(&s);
        let rate = |s: &PlantState| if flexible { s.theta_dot() } else { s.q_dot() };
        let power = |plant: &Plant, s: &PlantState| plant.friction_torque(s).dot(&rate(s));
        let (mut e, mut work, mut p_prev) = (e0, 0.0, power(&plant, &s));
        let (mut worst_rise, mut worst_balance) = (f64::NEG_INFINITY, 0.0f64);
        for _ in 0..(t_end / h).round() as usize {
            plant.step_rk4(&mut s, &PlantInput::default(), h).unwrap();
            let p = power(&plant, &s);
            assert!(p >= 0.0, "friction power τ_f·v = {p} < 0");
            work += 0.5 * (p + p_prev) * h;
            p_prev = p;
            let e_next = plant.energy(&s);
            worst_rise = worst_rise.max(e_next - e);
            worst_balance = worst_balance.max((e_next - e0 + work).abs());
            e = e_next;
        }
        let drift = (plant.momentum(&s) - p0).norm();
        eprintln!(
            "flexible {flexible}: E {e0:.4} J -> {e:.4} J, friction work {work:.4} J, balance {worst_balance:.2e} J, \
             largest rise in one step {worst_rise:.2e} J, momentum drift {drift:.2e}"
        );
        assert!(e < 0.5 * e0, "friction must dissipate: E went from {e0} to {e}");
        assert!(worst_rise < 1e-10 * e0, "energy rose by {worst_rise:e} J in one step");
        assert!(worst_balance < 1e-5 * e0, "energy balance off by {worst_balance:e} J");
        assert!(drift < 1e-10, "momentum drift {drift:e}");
    }
}

/// docs/model.md §7: with friction on flexible joints the automatic step resolves it, and
/// keeps the accuracy criterion of §3 — halving it changes every output of the default 12 s
/// run by < 1e-8 of its scale — for the Coulomb levels of the facility study (0.5 and 1 N·m at
/// v_s = 1e-3 rad/s: 50 and 25 µs) and a softer regularization (1 N·m at 0.01 rad/s: 0.25 ms,
/// where a 0.5 ms step gives 6.5e-8).
#[test]
fn automatic_step_with_friction_is_converged() {
    for (coulomb, vs, expected_step) in [(0.5, 1e-3, 5e-5), (1.0, 1e-3, 2.5e-5), (1.0, 0.01, 2.5e-4)] {
        let mut p = ServicerParameters::for_arm(&ARM);
        p.friction.coulomb = VectorJ::repeat(coulomb);
        p.friction.smoothing_velocity = vs;
        let h = p.effective_integration_step();
        assert!((h - expected_step).abs() < 1e-15, "automatic step {h} for F_c = {coulomb}, v_s = {vs}");
        let fine = ServicerParameters { integration_step: h / 2.0, ..p };
        let worst = common::largest_output_difference(p, fine, 1200, 1e-2);
        eprintln!(
            "F_c = {coulomb} N·m, v_s = {vs} rad/s: automatic step {h:e} s, halving it changes outputs by {worst:.3e}"
        );
        assert!(worst < 1e-8, "{worst:e}");
    }
}

// ----------------------------------------------------------------------------- prescribed base (§8)

/// The second row of eq. 1 with the base acceleration given is the free-floating arm when the
/// given acceleration is the free-floating one: at random states, torques, wrenches and
/// gravity, q̈ of the prescribed-base ABA equals q̈ of the floating-base ABA (same model, two
/// recursions: 1e-9 relative allows their round-off on the ~10⁴-conditioned joint inertia). And
/// the force across joint 1 balances the base body alone: −(force on the arm) = the base's
/// Newton–Euler I₀a₀ + v₀ ×* I₀v₀ (F_b = 0).
#[test]
fn prescribed_base_dynamics_is_the_second_row_of_eq_1() {
    let model = Model::built_arm();
    let mut r = rng(7);
    for _ in 0..32 {
        let rs = random_state(&mut r);
        let mut data: Data = Data::default();
        forward_kinematics(&model, &mut data, &rs.base_position, &rs.base_orientation, &rs.q);
        let tau: VectorJ = uniform(&mut r, 3.0);
        let fe: Vector6<f64> = uniform(&mut r, 2.0);
        let g: Vector3<f64> = uniform(&mut r, 10.0);
        let free = aba(&mut data, &rs.nu, &FloatingBase::default(), &tau, &g, &fe).unwrap();
        let base_acc: Vector6<f64> = free.fixed_rows::<6>(0).into_owned();
        let given = aba(&mut data, &rs.nu, &PrescribedBase { acceleration: base_acc }, &tau, &g, &fe).unwrap();
        let scale = free.amax().max(1.0);
        assert!((given - free).amax() < 1e-9 * scale, "q̈ differs by {:e}", (given - free).amax());
        let f = force_on_arm(&mut data, &rs.nu, &free, &g, &fe);
        let (v, w) = (Vector3::new(rs.nu[0], rs.nu[1], rs.nu[2]), Vector3::new(rs.nu[3], rs.nu[4], rs.nu[5]));
        // Spatial acceleration of the base at the origin, gravity as an upward acceleration.
        let a0 = data.base_subspace * base_acc + spatial(v.cross(&w) - g, Vector3::zeros());
        let base =
            data.inertia[0].apply(&a0) + cross_force(&data.velocity[0], &data.inertia[0].apply(&data.velocity[0]));
        assert!((base + f).amax() < 1e-9 * base.amax().max(1.0), "base balance off by {:e}", (base + f).amax());
    }
}

fn hold_still(flexible: bool, compensation: f64, attitude: UnitQuaternion<f64>) -> (f64, f64, Vector6<f64>) {
    let p = ServicerParameters {
        base: BaseMode::Prescribed,
        gravity: earth(),
        trajectory: TrajectoryMode::Inputs,
        flexible_joints: flexible,
        gravity_compensation: compensation,
        ..ServicerParameters::for_arm(&ARM)
    };
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    s.inputs_mut().base_motion.orientation = [attitude.w, attitude.i, attitude.j, attitude.k];
    // The target: the flange where it is on this base (the default target is for identity).
    let mut data: Data = Data::default();
    forward_kinematics(s.model(), &mut data, &Vector3::zeros(), &attitude, &p.q0);
    let pose = free_floating_servicer::dynamics::kinematics::flange_pose(&data);
    let t = pose.translation.vector;
    s.inputs_mut().target.position = [t.x, t.y, t.z];
    s.inputs_mut().target.orientation = [pose.rotation.w, pose.rotation.i, pose.rotation.j, pose.rotation.k];
    let (mut dq, mut ep) = (0.0f64, 0.0f64);
    for _ in 0..12000 {
        s.advance(1e-3).unwrap();
        let o = s.outputs().unwrap();
        dq = dq.max((o.q - p.q0).amax());
        ep = ep.max(o.error_position.norm());
    }
    (dq, ep, s.outputs().unwrap().base_wrench)
}

/// docs/model.md §8: on a base held still, in 1 g, the arm holds still when the controller adds
/// g(q) for the current base attitude (rigid and flexible joints; upright and tilted base).
/// Tolerance 1e-12 rad / 1e-12 m: the equilibrium is exact in exact arithmetic (τ = g(q) from
/// RNEA, the plant's ABA with the same model and field); the two recursions differ by round-off,
/// ~1e-15 of |g(q)| ≈ 25 N·m, which the impedance (~10² N·m/rad in joint space) turns into
/// ~1e-16 rad. The sensor at the mount then reads the arm's weight (17.43 kg · 9.81 m/s²).
/// Without compensation the arm falls (the test can fail).
#[test]
fn prescribed_base_holds_the_arm_still_under_gravity() {
    let weight = Model::built_arm().links.iter().map(|l| l.mass).sum::<f64>() * 9.81;
    for attitude in [UnitQuaternion::identity(), UnitQuaternion::from_euler_angles(0.5, -0.3, 0.2)] {
        for flexible in [false, true] {
            let (dq, ep, w) = hold_still(flexible, 1.0, attitude);
            eprintln!(
                "flexible {flexible}, attitude {:?}: max |q − q0| {dq:e} rad, max |Δp| {ep:e} m",
                attitude.euler_angles()
            );
            assert!(dq < 1e-12 && ep < 1e-12, "flexible {flexible}: {dq:e} rad, {ep:e} m");
            assert!((w.fixed_rows::<3>(0).norm() - weight).abs() < 1e-9 * weight, "sensor force {:?}", w.as_slice());
        }
    }
    let (dq, ep, _) = hold_still(true, 0.0, UnitQuaternion::identity());
    assert!(dq > 0.1 && ep > 0.05, "without g(q) the arm must sag: {dq} rad, {ep} m");
}

/// The outputs are a function of the state and the inputs: setting the same inputs again at a
/// pending control instant on a prescribed base gives the same bits (rigid and flexible joints,
/// both laws, friction, 1 g, a base pose away from the integrated one). The second read must not
/// combine the derivative kept for the next step with the kinematics of the sampled base, which
/// the control sample leaves in the workspace (it would move the mount wrench by ~4e-5).
#[test]
fn outputs_do_not_change_when_the_same_inputs_are_set_again() {
    for flexible in [false, true] {
        for law in [ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
            let p = ServicerParameters {
                base: BaseMode::Prescribed,
                gravity: earth(),
                flexible_joints: flexible,
                controller: law,
                friction: JointFriction {
                    coulomb: VectorJ::repeat(0.5),
                    viscous: VectorJ::repeat(0.2),
                    smoothing_velocity: 0.5,
                },
                ..ServicerParameters::for_arm(&ARM)
            };
            let mut s = Servicer::new(Model::built_arm(), p).unwrap();
            let set = |s: &mut Servicer| {
                let b = &mut s.inputs_mut().base_motion;
                b.position = [0.01, -0.02, 0.03];
                b.velocity = [0.001, 0.0, -0.002];
                b.angular_velocity = [0.0, 0.003, 0.001];
                b.acceleration = [0.01, 0.02, 0.0];
            };
            for step in 0..3 {
                set(&mut s);
                let first = s.outputs().unwrap().values();
                set(&mut s);
                let again = s.outputs().unwrap().values();
                let same = first.iter().zip(&again).all(|(a, b)| a.to_bits() == b.to_bits());
                assert!(same, "flexible {flexible}, {law:?}, step {step}: {first:?} vs {again:?}");
                s.advance(1e-3).unwrap();
            }
        }
    }
}

// ----------------------------------------------------------------------------- base emulator (§9)

/// The free-floating run of the default manoeuvre, recorded every `t`: (q, q̇, base pose).
fn free_floating_run(t: f64) -> (Vec<(VectorJ, VectorJ)>, Vec<Motion>) {
    let mut s = Servicer::new(Model::built_arm(), ServicerParameters::for_arm(&ARM)).unwrap();
    let (mut joints, mut base) = (Vec::new(), Vec::new());
    for _ in 0..=(12.0 / t).round() as usize {
        let o = s.outputs().unwrap();
        joints.push((o.q, o.qd));
        let mut m = Motion::at_rest(o.base_position, o.base_orientation);
        m.velocity = o.base_velocity;
        m.angular_velocity = o.base_angular_velocity;
        base.push(m);
        s.advance(t).unwrap();
    }
    (joints, base)
}

/// Largest position and attitude difference between the emulator fed with the run's joints and
/// the run's own base, and the largest base speed and rate of the run.
fn emulate(t: f64) -> (f64, f64, f64, f64) {
    let (joints, base) = free_floating_run(t);
    let params = EmulatorParameters { sample_period: t, ..Default::default() };
    let mut e = BaseEmulator::new(Model::built_arm(), params, joints[0].0).unwrap();
    let (mut dp, mut da, mut v, mut w) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    for k in 0..joints.len() - 1 {
        e.set_joints(&joints[k].0, &joints[k].1);
        e.advance(t).unwrap();
        let m = e.command();
        dp = dp.max((m.position - base[k + 1].position).norm());
        da = da.max((m.orientation * base[k + 1].orientation.inverse()).angle());
        v = v.max(base[k].velocity.norm());
        w = w.max(base[k].angular_velocity.norm());
    }
    (dp, da, v, w)
}

/// docs/model.md §9: from a free-floating run's joint trajectory sampled every 1 ms, the
/// emulator's base pose follows the run's base to 2e-9 m and 1e-8 rad over the 12 s (measured
/// 4.9e-10 m, 3.7e-9 rad), and the error is second order in the sample period (the joints are
/// extrapolated with the last two samples): ×4 smaller at 0.5 ms (±25 %). A first-order hold
/// would lag by T/2 (T/2 · max|v_b| = 1.3e-6 m), three orders of magnitude more.
#[test]
fn base_emulator_reproduces_the_free_floating_base_pose() {
    let (dp1, da1, v, w) = emulate(1e-3);
    let (dp2, da2, _, _) = emulate(5e-4);
    eprintln!("1 ms: {dp1:.3e} m, {da1:.3e} rad; 0.5 ms: {dp2:.3e} m, {da2:.3e} rad; T/2 max|v| {:.2e} m, T/2 max|ω| {:.2e} rad", 5e-4 * v, 5e-4 * w);
    assert!(dp1 < 2e-9 && da1 < 1e-8, "{dp1:e} m, {da1:e} rad");
    for ratio in [dp1 / dp2, da1 / da2] {
        assert!((3.0..5.0).contains(&ratio), "order of the error: ratio {ratio} for T -> T/2");
    }
    assert!(dp1 < 1e-2 * 5e-4 * v, "the pose must not lag like a first-order hold");
}

/// The emulating robot's pure delay shifts its motion by exactly n_d periods; its second-order
/// tracking lags a ramp by 2ζ/ω_n (the low-pass's steady error) and settles on the command.
#[test]
fn the_emulating_robot_is_delayed_and_filtered_as_declared() {
    let (joints, _) = free_floating_run(1e-3);
    let run = |params: EmulatorParameters| {
        let mut e = BaseEmulator::new(Model::built_arm(), params, joints[0].0).unwrap();
        let mut out = Vec::new();
        for (q, qd) in &joints[..joints.len() - 1] {
            e.set_joints(q, qd);
            e.advance(1e-3).unwrap();
            out.push((e.command(), e.motion()));
        }
        out
    };
    let ideal = run(EmulatorParameters::default());
    assert!(ideal.iter().all(|(c, m)| c == m), "ideal tracking is the command");
    let delayed = run(EmulatorParameters { delay: 0.02, ..Default::default() });
    for k in 20..delayed.len() {
        assert_eq!(delayed[k].1, ideal[k - 20].0, "robot at step {k} = command 20 ms before");
    }
    assert!(delayed[..19].iter().all(|(_, m)| *m == Motion::at_rest(Vector3::zeros(), UnitQuaternion::identity())));
    // 10 Hz, ζ = 1: during the quasi-steady middle of the manoeuvre the robot lags the command
    // by 2ζ/ω_n = 31.8 ms in position (to 10 %: the command's acceleration adds a small term).
    let filtered = run(EmulatorParameters { bandwidth: 10.0, damping: 1.0, ..Default::default() });
    let lag = 2.0 / (2.0 * std::f64::consts::PI * 10.0);
    let k = 5000; // t = 5 s, mid-manoeuvre
    let (c, m) = filtered[k];
    let expected = c.velocity * lag;
    let got = c.position - m.position;
    assert!((got - expected).norm() < 0.1 * expected.norm(), "lag {got:?}, expected {expected:?}");
    let (c_end, m_end) = filtered[filtered.len() - 1];
    assert!((c_end.position - m_end.position).norm() < 1e-6, "settles on the command at rest");
}

/// Saving and restoring the emulator (with its delay line and filter) continues bit for bit;
/// a state saved with another delay is refused.
#[test]
fn emulator_state_round_trips() {
    let (joints, _) = free_floating_run(1e-3);
    let params = EmulatorParameters { delay: 0.005, bandwidth: 20.0, ..Default::default() };
    let mut a = BaseEmulator::new(Model::built_arm(), params, joints[0].0).unwrap();
    for (q, qd) in &joints[..3000] {
        a.set_joints(q, qd);
        a.advance(1e-3).unwrap();
    }
    a.advance(4e-4).unwrap(); // between grid points, sample taken
    let mut w = StateWriter::new();
    a.save(&mut w);
    let bytes = w.into_bytes();
    let mut b = BaseEmulator::new(Model::built_arm(), params, joints[0].0).unwrap();
    b.set_joints(&a.joints().0, &a.joints().1);
    b.load(&mut StateReader::new(&bytes)).unwrap();
    for (q, qd) in &joints[3000..4000] {
        for e in [&mut a, &mut b] {
            e.set_joints(q, qd);
            e.advance(1e-3).unwrap();
        }
        assert_eq!(a.motion(), b.motion());
    }
    let mut other =
        BaseEmulator::new(Model::built_arm(), EmulatorParameters { delay: 0.002, ..params }, joints[0].0).unwrap();
    assert!(other.load(&mut StateReader::new(&bytes)).unwrap_err().to_string().contains("delay"));
}

// ----------------------------------------------------------------------------- the facility loop (§10)

/// The facility's loop, stepped by a Jacobi master at the communication step `t` (the outputs
/// at t_k of both models feed the inputs of the step from t_k), as the FMUs are in
/// `examples/facility_cosim.py`. Returns (flange error, base position, base attitude) at every
/// communication point.
fn facility(
    params: ServicerParameters,
    emulator: EmulatorParameters,
    t: f64,
) -> Vec<(Vector3<f64>, Vector3<f64>, UnitQuaternion<f64>)> {
    let mut s = Servicer::new(Model::built_arm(), ServicerParameters { base: BaseMode::Prescribed, ..params }).unwrap();
    let mut e = BaseEmulator::new(Model::built_arm(), emulator, params.q0).unwrap();
    let mut out = Vec::new();
    for _ in 0..(12.0 / t).round() as usize {
        let o = s.outputs().unwrap();
        let m = e.motion();
        e.set_joints(&o.q, &o.qd);
        let b = &mut s.inputs_mut().base_motion;
        b.position = m.position.into();
        b.orientation = [m.orientation.w, m.orientation.i, m.orientation.j, m.orientation.k];
        b.velocity = m.velocity.into();
        b.angular_velocity = m.angular_velocity.into();
        b.acceleration = m.acceleration.into();
        b.angular_acceleration = m.angular_acceleration.into();
        s.advance(t).unwrap();
        e.advance(t).unwrap();
        let o = s.outputs().unwrap();
        out.push((o.error_position, o.base_position, o.base_orientation));
    }
    out
}

struct Agreement {
    error: f64,
    position: f64,
    attitude: f64,
    bound_error: f64,
    bound_position: f64,
    bound_attitude: f64,
}

/// The twin (prescribed base, ideal emulator, the loop at period `t`, in `gravity` with exact
/// g(q)) against the free-floating run in orbit with the same controller (control period t).
/// Bounds: what a lag of two loop periods of the base motion would change — the base pose by
/// 2T max|v_b| and 2T max|ω_b|, the flange (carried by the base) by 2T (max|v_b| + max|ω_b| ·
/// max|p_e − c|). Two periods: the emulator's base acceleration is the mean over the last
/// period of data a period old, and the servicer holds it over the next one (docs/model.md §9).
fn agreement(t: f64, gravity: Vector3<f64>) -> Agreement {
    let ff_params =
        ServicerParameters { control_period: t, integration_step: t / 2.0, ..ServicerParameters::for_arm(&ARM) };
    let mut ff = Servicer::new(Model::built_arm(), ff_params).unwrap();
    let emulator = EmulatorParameters { sample_period: t, ..Default::default() };
    let twin = facility(ServicerParameters { gravity, ..ff_params }, emulator, t);
    let (mut error, mut position, mut attitude) = (0.0f64, 0.0f64, 0.0f64);
    let (mut v, mut w, mut r) = (0.0f64, 0.0f64, 0.0f64);
    for (e, c, q) in &twin {
        ff.advance(t).unwrap();
        let o = ff.outputs().unwrap();
        error = error.max((e - o.error_position).norm());
        position = position.max((c - o.base_position).norm());
        attitude = attitude.max((q * o.base_orientation.inverse()).angle());
        v = v.max(o.base_velocity.norm());
        w = w.max(o.base_angular_velocity.norm());
        r = r.max((o.ee_position - o.base_position).norm());
    }
    let lag = 2.0 * t;
    Agreement {
        error,
        position,
        attitude,
        bound_error: lag * (v + w * r),
        bound_position: lag * v,
        bound_attitude: lag * w,
    }
}

/// docs/model.md §10, point 1 of the facility study: with ideal tracking, no friction and exact
/// g(q), the twin reproduces the free-floating run in orbit — flange error, base position and
/// attitude — to less than a two-period lag of the base (bounds of [`agreement`]; measured at
/// 1 ms in 1 g: 9.5e-6 m, 2.7e-6 m, 1.4e-5 rad against 6.9e-5 m, 5.3e-6 m, 3.9e-5 rad; in orbit
/// 20× smaller), and every difference is first order in the loop period (halves with T, ±15 %):
/// it is the loop's sampling and delay, not a difference of model.
#[test]
fn facility_twin_agrees_with_the_free_floating_run() {
    for gravity in [Vector3::zeros(), earth()] {
        let a1 = agreement(1e-3, gravity);
        let a2 = agreement(5e-4, gravity);
        for (name, d1, d2, b1) in [
            ("flange error", a1.error, a2.error, a1.bound_error),
            ("base position", a1.position, a2.position, a1.bound_position),
            ("base attitude", a1.attitude, a2.attitude, a1.bound_attitude),
        ] {
            eprintln!("g = {}: {name}: {d1:.3e} at 1 ms (bound {b1:.3e}), {d2:.3e} at 0.5 ms", gravity.z);
            assert!(d1 < b1, "{name}: {d1:e} > {b1:e}");
            assert!((1.7..2.3).contains(&(d1 / d2)), "{name}: first order in the loop period, ratio {}", d1 / d2);
        }
    }
}

/// The emulated system starts at rest with zero momentum: joint rates that are not zero at t = 0
/// (a servicer started with qd0) are refused, naming the joint, and nothing changes; later they
/// are the emulation's input as always.
#[test]
fn emulator_refuses_joints_moving_at_the_start() {
    let q0 = ServicerParameters::for_arm(&ARM).q0;
    let mut e = BaseEmulator::new(Model::built_arm(), EmulatorParameters::default(), q0).unwrap();
    let mut qd = VectorJ::zeros();
    qd[2] = 0.1;
    e.set_joints(&q0, &qd);
    let err = e.advance(1e-3).unwrap_err();
    assert!(err.to_string().contains("measured joint rates[3]") && err.to_string().contains("zero momentum"), "{err}");
    assert_eq!(e.time(), 0.0);
    e.set_joints(&q0, &VectorJ::zeros());
    e.advance(1e-3).unwrap();
    e.set_joints(&q0, &qd);
    e.advance(1e-3).unwrap();
}
