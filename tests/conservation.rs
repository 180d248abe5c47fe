//! Conservation laws and integrator accuracy of the plant (tests 2, 3, 8, 9 of the dynamics core).
//!
//! The plant integrates the full 13-dof system, so nothing forces momentum to be conserved but
//! the physics: internal joint torques cancel in pairs, and only a wrong model or integrator
//! changes [P; L].

mod common;

use common::{rng, uniform};
use free_floating_servicer::dynamics::crba::crba;
use free_floating_servicer::dynamics::kinematics::forward_kinematics;
use free_floating_servicer::dynamics::rnea::nonlinear_effects;
use free_floating_servicer::plant::flexible_joint::JointElasticity;
use free_floating_servicer::plant::{Integrator, Plant, PlantConfig, PlantInput, PlantState};
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Data, Model, VectorJ, VectorV};
use nalgebra::{Quaternion, UnitQuaternion, Vector3, Vector6};

fn q0() -> VectorJ {
    VectorJ::from([0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0])
}

/// The default plant: the parameter table's joint values, zero gravity.
fn flexible() -> PlantConfig {
    free_floating_servicer::servicer::ServicerParameters::for_arm(&ARM).plant_config()
}

fn default_elasticity() -> JointElasticity {
    free_floating_servicer::servicer::ServicerParameters::for_arm(&ARM).elasticity
}

fn rigid() -> PlantConfig {
    PlantConfig { flexible: false, ..flexible() }
}

/// A moving state: joint rates 0.5–0.9 rad/s and a tumbling, drifting base. At these rates the
/// torque-free chain is already chaotic over 100 s, so drifts vary by ~2× with round-off.
fn moving_state() -> PlantState {
    let mut s =
        PlantState::at_rest(Vector3::new(0.1, -0.2, 0.3), UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3), q0());
    let nu =
        VectorV::from_column_slice(&[0.02, -0.01, 0.015, 0.05, -0.03, 0.04, 0.8, -0.6, 0.9, 0.7, -0.8, 0.75, -0.5]);
    s.set_nu(&nu);
    let qd: VectorJ = nu.fixed_rows::<7>(6).into_owned();
    s.set_theta(&s.q(), &qd);
    s
}

fn momentum_of(plant: &mut Plant, s: &PlantState) -> Vector6<f64> {
    plant.momentum(s)
}

fn rel(a: &Vector6<f64>, b: &Vector6<f64>) -> f64 {
    (a - b).norm() / b.norm()
}

/// Smooth internal torques τ(t) = Σ a sin(ω t + φ), seeded; amplitudes scaled per joint to the
/// inertia each joint moves (the wrist is ~100× lighter than the shoulder), so that joint rates
/// stay of order 1 rad/s.
struct SmoothTorque {
    amp: [VectorJ; 3],
    freq: [f64; 3],
    phase: [VectorJ; 3],
}

impl SmoothTorque {
    fn new(seed: u64, amplitude: f64) -> Self {
        let mut r = rng(seed);
        let scale = VectorJ::from([1.0, 1.0, 0.5, 0.5, 0.02, 0.02, 0.005]) * amplitude;
        let mut a = || uniform::<7>(&mut r, 1.0).component_mul(&scale);
        let amp = [a(), a(), a()];
        Self {
            amp,
            freq: [1.3, 2.9, 4.1],
            phase: [uniform::<7>(&mut r, 3.0), uniform::<7>(&mut r, 3.0), uniform::<7>(&mut r, 3.0)],
        }
    }
    fn at(&self, t: f64) -> VectorJ {
        (0..3).map(|k| self.amp[k].component_mul(&self.phase[k].map(|p| (self.freq[k] * t + p).sin()))).sum()
    }
}

/// Test 2: torque-free motion, 100 s at 1 ms. Momentum: < 1e-9 relative. Energy: neither RK4 nor
/// RK5 has an exact energy invariant; RK4's global error is O(h⁴): the largest energy error over
/// the run must shrink ~16× when the step halves (asserted > 8×: a second-order error would give
/// 4×; the chaotic orbit makes the exact ratio vary between ~12 and ~40), and stay below 1e-9
/// relative. RK5 and the five-stage RK4 are held to the same bounds at 1 ms; their energy errors
/// there (≈ 2e-12 and 7e-13, against 1e-10 for RK4) are round-off, so their order is asserted by
/// `integrators_converge_at_their_order` instead.
#[test]
fn torque_free_motion_conserves_momentum_and_energy() {
    for (integrator, steps) in [
        (Integrator::Rk4, &[1e-3f64, 5e-4][..]),
        (Integrator::Rk5, &[1e-3][..]),
        (Integrator::Rk4FiveStage, &[1e-3][..]),
    ] {
        let mut results = Vec::new();
        for &h in steps {
            let mut plant = Plant::new(Model::built_arm(), rigid()).unwrap().with_integrator(integrator);
            let mut s = moving_state();
            let m0 = momentum_of(&mut plant, &s);
            let e0 = plant.energy(&s);
            let steps = (100.0 / h).round() as usize;
            let every = (0.1 / h).round() as usize;
            let (mut worst_m, mut de) = (0.0f64, 0.0f64);
            for k in 0..steps {
                plant.step(&mut s, &PlantInput::default(), h).unwrap();
                if k % every == 0 || k + 1 == steps {
                    worst_m = worst_m.max(rel(&momentum_of(&mut plant, &s), &m0));
                    de = de.max(((plant.energy(&s) - e0) / e0).abs());
                }
            }
            eprintln!(
                "{integrator:?}, h = {h}: momentum drift {worst_m:.3e} (relative), kinetic energy drift {de:.3e} (relative) over 100 s"
            );
            assert!(worst_m < 1e-9, "{integrator:?}, h = {h}: momentum drift {worst_m:e} over 100 s");
            assert!(de < 1e-9, "{integrator:?}, h = {h}: energy drift {de:e} over 100 s");
            results.push(de);
        }
        if integrator == Integrator::Rk4 {
            let ratio = results[0] / results[1];
            assert!(ratio > 8.0, "energy drift ratio for h → h/2 is {ratio}, fourth order expects ~16");
        }
    }
}

/// Test 2, flexible joints (default K, D, B): internal spring torques conserve momentum too, with
/// RK4 at 0.25 ms, RK5, the five-stage RK4 and RK4 with the joint-mode term at 1 ms (drifts 2e-13,
/// 3e-13, 1.3e-11 and 2.3e-10 over these 20 s of fast motion; RK4 at 1 ms gives 1.0e-11, and the
/// joint-mode term's falls 26× per halved step: the integrators' truncation, under the bound).
#[test]
fn flexible_joints_conserve_momentum() {
    for (integrator, h) in [
        (Integrator::Rk4, 2.5e-4f64),
        (Integrator::Rk5, 1e-3),
        (Integrator::Rk4FiveStage, 1e-3),
        (Integrator::Rk4JointModes, 1e-3),
    ] {
        let mut plant = Plant::new(Model::built_arm(), flexible()).unwrap().with_integrator(integrator);
        // θ = q, θ̇ = q̇ at start; the link's Coriolis and centrifugal torques load the springs.
        let mut s = moving_state();
        let m0 = momentum_of(&mut plant, &s);
        let mut worst = 0.0f64;
        let every = (0.1 / h) as usize;
        for k in 0..(20.0 / h).round() as usize {
            plant.step(&mut s, &PlantInput::default(), h).unwrap();
            if k % every == 0 {
                worst = worst.max(rel(&momentum_of(&mut plant, &s), &m0));
            }
        }
        eprintln!("flexible, {integrator:?}, 20 s at {h:e} s: momentum drift {worst:.3e}");
        assert!(worst < 1e-9, "{integrator:?}: momentum drift {worst:e}");
    }
}

/// Test 3: arbitrary smooth internal torques leave momentum unchanged, and the work they do
/// is the change in energy. With the torque held over each step, the work of step k is exactly
/// τ_k · Δq_k (rigid) or τ_k · Δθ_k (flexible), so the balance is limited by the integrator only.
#[test]
fn internal_torques_conserve_momentum_and_balance_energy() {
    for (flexible, integrator, h) in [
        (false, Integrator::Rk4, 1e-3),
        (true, Integrator::Rk4, 2.5e-4),
        (false, Integrator::Rk5, 1e-3),
        (true, Integrator::Rk5, 5e-4),
        (true, Integrator::Rk4FiveStage, 2.5e-4),
        (true, Integrator::Rk4JointModes, 2.5e-4),
    ] {
        let elasticity = JointElasticity { damping: VectorJ::zeros(), ..default_elasticity() };
        let config = PlantConfig { flexible, elasticity, gravity: Vector3::zeros(), torque_control: None };
        let mut plant = Plant::new(Model::built_arm(), config).unwrap().with_integrator(integrator);
        let torque = SmoothTorque::new(7, 0.3);
        let mut s = moving_state();
        let m0 = momentum_of(&mut plant, &s);
        let e0 = plant.energy(&s);
        let mut work = 0.0;
        let mut worst = 0.0f64;
        let steps = (10.0 / h) as usize;
        for k in 0..steps {
            let tau = torque.at(k as f64 * h);
            let before = if flexible { s.theta() } else { s.q() };
            plant.step(&mut s, &PlantInput { motor_torque: tau, ..Default::default() }, h).unwrap();
            let after = if flexible { s.theta() } else { s.q() };
            work += tau.dot(&(after - before));
            if k % 100 == 0 {
                worst = worst.max(rel(&momentum_of(&mut plant, &s), &m0));
            }
        }
        eprintln!("largest joint rate at the end: {:.2} rad/s (joint {})", s.q_dot().amax(), s.q_dot().iamax() + 1);
        let de = plant.energy(&s) - e0;
        eprintln!("{integrator:?}, h = {h:e}, flexible = {flexible}: momentum drift {worst:.3e}, ΔE = {de:.6e} J, work = {work:.6e} J, |ΔE − W| = {:.3e} J", (de - work).abs());
        assert!(worst < 1e-9, "momentum drift {worst:e} with internal torques");
        assert!(work.abs() > 0.01, "the torques should do real work, did {work} J");
        // Rigid: smooth motion, RK4 at 1 ms is accurate to ~1e-10 relative (test 2). Flexible: the
        // joint modes see ωh ≈ 0.3 at 0.25 ms and RK4 damps them slightly (test 8b measures
        // ~1e-5 relative when the modes are preloaded), so the bound is 1e-6 of the energy.
        let bound = if flexible { 1e-6 } else { 1e-8 } * e0.max(work.abs());
        assert!((de - work).abs() < bound, "energy balance off by {:e} J (bound {bound:e} J)", (de - work).abs());
    }
}

/// Reference for test 8: the rigid limit of the flexible model, `θ = q`, in which the motor
/// inertia adds to the joint axes: (H + diag(0, B)) ν̇ + b = [0; τ_m]. Own RK4, only crba/rnea.
fn rigid_limit_step(
    model: &Model,
    b_motor: &VectorJ,
    c: &mut Vector3<f64>,
    rot: &mut Quaternion<f64>,
    q: &mut VectorJ,
    nu: &mut VectorV,
    tau: &VectorJ,
    h: f64,
) {
    let f = |c: &Vector3<f64>, rot: &Quaternion<f64>, q: &VectorJ, nu: &VectorV| {
        let mut d: Data = Data::default();
        forward_kinematics(model, &mut d, c, &UnitQuaternion::from_quaternion(*rot), q);
        let mut hm = crba(&mut d);
        for i in 0..7 {
            hm[(6 + i, 6 + i)] += b_motor[i];
        }
        let bias = nonlinear_effects(&mut d, nu, &Vector3::zeros());
        let mut force = VectorV::zeros();
        force.fixed_rows_mut::<7>(6).copy_from(tau);
        let a = hm.cholesky().unwrap().solve(&(force - bias));
        let v = Vector3::new(nu[0], nu[1], nu[2]);
        let dq = Quaternion::new(0.0, nu[3], nu[4], nu[5]) * rot * 0.5;
        (v, dq, nu.fixed_rows::<7>(6).into_owned(), a)
    };
    let k1 = f(c, rot, q, nu);
    let k2 =
        f(&(*c + k1.0 * (h / 2.0)), &(*rot + k1.1 * (h / 2.0)), &(*q + k1.2 * (h / 2.0)), &(*nu + k1.3 * (h / 2.0)));
    let k3 =
        f(&(*c + k2.0 * (h / 2.0)), &(*rot + k2.1 * (h / 2.0)), &(*q + k2.2 * (h / 2.0)), &(*nu + k2.3 * (h / 2.0)));
    let k4 = f(&(*c + k3.0 * h), &(*rot + k3.1 * h), &(*q + k3.2 * h), &(*nu + k3.3 * h));
    *c += (k1.0 + (k2.0 + k3.0) * 2.0 + k4.0) * (h / 6.0);
    *rot += (k1.1 + (k2.1 + k3.1) * 2.0 + k4.1) * (h / 6.0);
    *rot = rot.normalize();
    *q += (k1.2 + (k2.2 + k3.2) * 2.0 + k4.2) * (h / 6.0);
    *nu += (k1.3 + (k2.3 + k3.3) * 2.0 + k4.3) * (h / 6.0);
}

/// Test 8a: as K grows, the flexible link trajectory converges to the rigid limit (error ∝ 1/K).
#[test]
fn stiff_flexible_joints_converge_to_the_rigid_limit() {
    let model = Model::built_arm();
    let torque = SmoothTorque::new(11, 2.0);
    let duration: f64 = 0.5;
    // Reference.
    let s0 = moving_state();
    let (mut c, mut rot, mut q, mut nu) = (s0.base_position(), *s0.base_orientation().quaternion(), s0.q(), s0.nu());
    let b_motor = default_elasticity().motor_inertia;
    let h_ref = 1e-4;
    for k in 0..(duration / h_ref).round() as usize {
        rigid_limit_step(&model, &b_motor, &mut c, &mut rot, &mut q, &mut nu, &torque.at(k as f64 * h_ref), h_ref);
    }
    let mut errors = Vec::new();
    for &stiffness in &[1e6, 1e8] {
        // Critically damped springs: D = 2 sqrt(K B) damps the fast mode without biasing the slow one.
        let elasticity = JointElasticity {
            stiffness: VectorJ::repeat(stiffness),
            damping: b_motor.map(|b| 0.2 * (stiffness * b).sqrt()),
            motor_inertia: b_motor,
        };
        let mut plant = Plant::new(
            model.clone(),
            PlantConfig { flexible: true, elasticity, gravity: Vector3::zeros(), torque_control: None },
        )
        .unwrap();
        let mut s = moving_state();
        let h = 1e-5;
        let n = (duration / h).round() as usize;
        let per_ref = (h_ref / h).round() as usize;
        for k in 0..n {
            // Same zero-order hold as the reference: torque sampled every h_ref.
            let tau = torque.at((k / per_ref) as f64 * h_ref);
            plant.step_rk4(&mut s, &PlantInput { motor_torque: tau, ..Default::default() }, h).unwrap();
        }
        let e = (s.q() - q).amax().max((s.base_position() - c).amax());
        eprintln!("K = {stiffness:e}: max |q − q_rigid| after {duration} s = {e:.3e}");
        errors.push(e);
    }
    assert!(errors[1] < 1e-5, "K = 1e8 still {:e} from the rigid limit", errors[1]);
    assert!(errors[1] < errors[0] / 20.0, "no convergence: {errors:?}");
}

/// Test 8b: with D = 0, link kinetic + motor kinetic + spring energy is conserved up to the
/// integrator's error. The joint modes (≈ 100–200 Hz) see ωh ≈ 0.3 at 0.25 ms, where RK4 damps
/// an oscillator by ≈ (ωh)⁶/144 per step, so the bound is the integrator's: the drift must fall
/// at least 16× (fourth order or better) when the step halves, and be < 1e-5 at 0.125 ms. RK5
/// (damping ≈ (ωh)⁶/720 per step, six evaluations) is run at 4× the step, 1 ms and 0.5 ms: the
/// same > 16× fall and bound at 0.5 ms. The five-stage RK4 and RK4 with the joint-mode term are
/// fourth-order methods: held to RK4's steps and bounds (their drifts are ≈ 5× smaller than RK4's
/// at the same step).
#[test]
fn undamped_flexible_joints_conserve_energy() {
    let elasticity = JointElasticity { damping: VectorJ::zeros(), ..default_elasticity() };
    for (integrator, steps) in [
        (Integrator::Rk4, [2.5e-4f64, 1.25e-4]),
        (Integrator::Rk5, [5e-4, 2.5e-4]),
        (Integrator::Rk4FiveStage, [2.5e-4, 1.25e-4]),
        (Integrator::Rk4JointModes, [2.5e-4, 1.25e-4]),
    ] {
        let mut drifts = Vec::new();
        for &h in &steps {
            let mut plant = Plant::new(
                Model::built_arm(),
                PlantConfig { flexible: true, elasticity, gravity: Vector3::zeros(), torque_control: None },
            )
            .unwrap()
            .with_integrator(integrator);
            // A small preload (1 mrad) puts energy into the joint modes.
            let mut s = moving_state();
            let theta = s.q() + VectorJ::from([1.0, -2.0, 1.5, 1.0, -1.0, 2.0, 1.0]) * 1e-3;
            s.set_theta(&theta, &s.q_dot());
            let e0 = plant.energy(&s);
            let mut worst = 0.0f64;
            let every = (5e-3 / h).round() as usize;
            for k in 0..(5.0 / h).round() as usize {
                plant.step(&mut s, &PlantInput::default(), h).unwrap();
                if k % every == 0 {
                    worst = worst.max(((plant.energy(&s) - e0) / e0).abs());
                }
            }
            eprintln!("flexible, D = 0, {integrator:?}, 5 s at {h:e} s: energy drift {worst:.3e} (relative)");
            drifts.push(worst);
        }
        assert!(drifts[0] / drifts[1] > 16.0, "{integrator:?}: energy drift does not converge: {drifts:?}");
        assert!(drifts[1] < 1e-5, "{integrator:?}: energy drift {:e} at {:e} s", drifts[1], steps[1]);
    }
}

/// Test 9: the state after 10 s converges at the integrator's order: halving the step divides
/// the change by ~16 for RK4 and the five-stage RK4 (asserted within 12..20; the latter's error
/// constant is ~100× smaller, so it is run from the step RK5 starts at) and ~32 for RK5
/// (asserted within 24..40).
/// The motion is gentle (rates ~0.1 rad/s): a 7-link chain spinning at 1 rad/s is chaotic over
/// 10 s, and no integrator converges on a chaotic orbit.
#[test]
fn integrators_converge_at_their_order() {
    // (integrator, coarsest step = torque hold, expected ratio)
    for (integrator, coarse, expected) in [
        (Integrator::Rk4, 4e-3, 12.0..20.0),
        (Integrator::Rk5, 2e-2, 24.0..40.0),
        (Integrator::Rk4FiveStage, 2e-2, 12.0..20.0),
    ] {
        let torque = SmoothTorque::new(3, 0.1);
        let run = |h: f64| {
            let mut plant = Plant::new(Model::built_arm(), rigid()).unwrap().with_integrator(integrator);
            let mut s = moving_state();
            s.set_nu(&(s.nu() * 0.1));
            // Torque held over intervals of the coarsest step, identical for all step sizes.
            let per = (coarse / h).round() as usize;
            for k in 0..(10.0 / h).round() as usize {
                let tau = torque.at((k / per) as f64 * coarse);
                plant.step(&mut s, &PlantInput { motor_torque: tau, ..Default::default() }, h).unwrap();
            }
            s.0
        };
        let (x4, x2, x1) = (run(coarse), run(coarse / 2.0), run(coarse / 4.0));
        let (d1, d2) = ((x4 - x2).amax(), (x2 - x1).amax());
        let ratio = d1 / d2;
        eprintln!(
            "{integrator:?}: step {coarse:e} → {:e} s changes the state by {d1:.3e}, then → {:e} s by {d2:.3e}: ratio {ratio:.2}",
            coarse / 2.0,
            coarse / 4.0
        );
        assert!(expected.contains(&ratio), "{integrator:?}: convergence ratio {ratio}, expected {expected:?}");
    }
}
