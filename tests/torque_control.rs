//! The joint torque controller of the flexible joints (docs/model.md §3): the motor it shapes
//! obeys `B_θ θ̈ = u − τ_J − D_θ(θ̇ − q̇)` (friction on the motor scaled by B_θ/B), the links see
//! only τ_J, momentum is conserved, the shaped system is passive, and with the controller off
//! or on rigid joints nothing changes.

use free_floating_servicer::plant::flexible_joint::TorqueControl;
use free_floating_servicer::plant::friction::JointFriction;
use free_floating_servicer::plant::{Integrator, Plant, PlantConfig, PlantInput, PlantState};
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Model, VectorJ, VectorV, NJ};
use free_floating_servicer::servicer::ServicerParameters;
use nalgebra::{UnitQuaternion, Vector3};

fn parameters() -> ServicerParameters {
    ServicerParameters::for_arm(&ARM)
}

fn controller() -> TorqueControl {
    parameters().torque_controller
}

/// A state with the springs loaded and every joint moving relative to its motor.
fn loaded_state() -> PlantState {
    let mut s =
        PlantState::at_rest(Vector3::new(0.1, -0.2, 0.3), UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3), arm_q0());
    let nu = VectorV::from_fn(|i, _| if i < 6 { 0.01 * (i as f64 + 1.0) } else { 0.3 * ((i as f64) * 0.7).sin() });
    s.set_nu(&nu);
    let theta = s.q() + VectorJ::from_fn(|i, _| 1e-3 * ((i as f64) * 1.3).cos());
    let theta_dot = s.q_dot() + VectorJ::from_fn(|i, _| 0.05 * ((i as f64) * 0.9).sin());
    s.set_theta(&theta, &theta_dot);
    s
}

fn arm_q0() -> VectorJ {
    VectorJ::from_column_slice(&ARM.q0)
}

fn plant(torque_control: Option<TorqueControl>, flexible: bool) -> Plant {
    let config = PlantConfig { flexible, torque_control, ..parameters().plant_config() };
    Plant::new(Model::built_arm(), config).unwrap()
}

/// The motor rows of the derivative are the shaped motor's; the link rows are the passive plant's
/// (the links see τ_J only). Exact to rounding: ~1e-12 of the accelerations.
#[test]
fn the_shaped_motor_obeys_its_equation_and_the_links_see_the_joint_torque() {
    let s = loaded_state();
    let u = VectorJ::from_fn(|i, _| 2.0 * ((i as f64) * 0.4).cos());
    let input = PlantInput { motor_torque: u, ..Default::default() };
    let tc = controller();
    let mut shaped = plant(Some(tc), true);
    let mut passive = plant(None, true);
    let dx = shaped.derivative(&s, &input).unwrap();
    let dx_passive = passive.derivative(&s, &input).unwrap();
    let tau_joint = passive.joint_torque(&s, &u);
    let theta_ddot = dx.fixed_rows::<NJ>(dx.len() - NJ).into_owned();
    let expected =
        (u - tau_joint - tc.damping.component_mul(&(s.theta_dot() - s.q_dot()))).component_div(&tc.shaped_inertia);
    let off = (theta_ddot - expected).amax() / expected.amax();
    assert!(off < 1e-12, "the shaped motor is off by {off:e} of its acceleration");
    let links = dx.rows(0, dx.len() - NJ) - dx_passive.rows(0, dx_passive.len() - NJ);
    assert!(links.amax() == 0.0, "the links' rows differ by {:e}", links.amax());
}

/// Friction acts on the physical motor: through the controller its effect on the shaped motor is
/// B_θ/B of the passive motor's.
#[test]
fn friction_on_the_shaped_motor_is_scaled_by_the_inertia_ratio() {
    let s = loaded_state();
    let input = PlantInput { motor_torque: VectorJ::repeat(1.0), ..Default::default() };
    let friction = JointFriction { viscous: VectorJ::repeat(0.5), ..JointFriction::none() };
    let tc = controller();
    let mut without = plant(Some(tc), true);
    let mut with = plant(Some(tc), true).with_friction(friction).unwrap();
    let a = without.derivative(&s, &input).unwrap();
    let b = with.derivative(&s, &input).unwrap();
    let n = a.len();
    let drop = a.fixed_rows::<NJ>(n - NJ) - b.fixed_rows::<NJ>(n - NJ);
    let expected = friction.torque(&s.theta_dot()).component_div(&parameters().elasticity.motor_inertia);
    let off = (drop - expected).amax() / expected.amax();
    assert!(off < 1e-12, "friction on the shaped motor off by {off:e}");
}

/// Internal torques through the controller conserve momentum, and the shaped system (links, the
/// motors at B_θ, the springs) is passive: with D = D_θ = 0 its energy changes by the work of the
/// command u on the motors, Σ u_k·Δθ_k (u held over each step), up to the integrator's error.
/// That error is RK4's: halving the step divides it by about 16 (at least 8 is asserted), and at
/// 0.1 ms it is below 1e-5 of the work.
#[test]
fn the_shaped_system_conserves_momentum_and_balances_energy() {
    let run = |h: f64| {
        let mut p = parameters();
        p.elasticity.damping = VectorJ::zeros();
        let tc = TorqueControl { damping: VectorJ::zeros(), ..p.torque_controller };
        let config = PlantConfig { torque_control: Some(tc), ..p.plant_config() };
        let mut plant = Plant::new(Model::built_arm(), config).unwrap().with_integrator(Integrator::Rk4);
        let mut s = loaded_state();
        let extra = p.elasticity.motor_inertia - tc.shaped_inertia;
        let shaped_energy = |plant: &mut Plant, s: &PlantState| {
            let w = s.theta_dot();
            plant.energy(s) - 0.5 * w.component_mul(&w).dot(&extra)
        };
        let m0 = plant.momentum(&s);
        let e0 = shaped_energy(&mut plant, &s);
        let mut work = 0.0;
        let steps = (2.0 / h).round() as usize;
        for k in 0..steps {
            let t = k as f64 * h;
            let u = VectorJ::from_fn(|i, _| 0.5 * ((1.0 + i as f64) * t).sin() * ARM.motor_inertia[i]);
            let before = s.theta();
            plant.step(&mut s, &PlantInput { motor_torque: u, ..Default::default() }, h).unwrap();
            work += u.dot(&(s.theta() - before));
        }
        let drift = (plant.momentum(&s) - m0).norm() / m0.norm();
        assert!(drift < 1e-9, "momentum drift {drift:e} at h = {h:e}");
        let de = shaped_energy(&mut plant, &s) - e0;
        assert!(work.abs() > 1e-3, "the command should do work, did {work} J");
        ((de - work).abs(), work.abs())
    };
    let (coarse, work) = run(1e-4);
    let (fine, _) = run(5e-5);
    eprintln!("shaped energy balance: |ΔE − W| = {coarse:.3e} J at 0.1 ms, {fine:.3e} J at 0.05 ms, W = {work:.3e} J");
    assert!(coarse < 1e-5 * work, "|ΔE − W| = {coarse:e} J of W = {work:e} J");
    assert!(coarse > 8.0 * fine, "not RK4's error: {coarse:e} J, then {fine:e} J at half the step");
}

/// The controller changes nothing on rigid joints, and off it is not used at all.
#[test]
fn on_rigid_joints_or_off_nothing_changes() {
    let s = loaded_state();
    let input = PlantInput { motor_torque: VectorJ::repeat(0.7), ..Default::default() };
    let rigid_on = plant(Some(controller()), false).derivative(&s, &input).unwrap();
    let rigid_off = plant(None, false).derivative(&s, &input).unwrap();
    assert_eq!(rigid_on, rigid_off);
    let mut p = parameters();
    p.torque_control = false;
    assert_eq!(p.plant_config().torque_control, None);
    p.torque_control = true;
    p.flexible_joints = false;
    assert_eq!(p.plant_config().torque_control, None);
    p.flexible_joints = true;
    assert_eq!(p.plant_config().torque_control, Some(p.torque_controller));
}

/// The joint-mode term of integrator 4 models the passive joint: with the controller it is
/// refused naming both, and the automatic choice is the linearly implicit method at 1 ms, where
/// RK4 would need the controller's step bound (0.5 ms on the shipped arm).
#[test]
fn the_passive_joint_mode_term_is_refused_with_the_controller() {
    let mut p = parameters();
    p.torque_control = true;
    assert_eq!((p.effective_integrator(), p.effective_integration_step()), (Integrator::RosenbrockW, 1e-3));
    p.integrator = free_floating_servicer::servicer::IntegratorChoice::Rk4;
    assert_eq!(p.effective_integration_step(), 5e-4);
    p.integrator = free_floating_servicer::servicer::IntegratorChoice::Rk4JointModes;
    let e = p.validate().unwrap_err().to_string();
    assert!(e.contains("integrator") && e.contains("joint torque control"), "{e}");
}
