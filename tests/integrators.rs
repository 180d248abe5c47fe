//! Accuracy of the plant integrators (parameter `integrator`) in the default 12 s closed loop,
//! through the `Servicer` itself: per method and step, the criterion of `docs/model.md` §3
//! (halving the step changes every output by < 1e-8 of its scale: 1 m, 1 rad, 1 N·m) and the
//! distance to a fine RK4 reference.
//!
//! `cargo test --release --test integrators -- --nocapture` prints the table per output group.

use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::Model;
use free_floating_servicer::servicer::{ControllerKind, IntegratorChoice, Outputs, Servicer, ServicerParameters};
use nalgebra::UnitQuaternion;

/// Output groups of `docs/model.md` §5 compared by the criterion.
const GROUPS: [&str; 10] = ["tau", "tauJoint", "q", "qd", "base", "ee", "error", "momentum", "sigmaMin", "baseWrench"];

fn groups(o: &Outputs) -> [Vec<f64>; 10] {
    let quat = |q: &UnitQuaternion<f64>| vec![q.w, q.i, q.j, q.k];
    [
        o.tau.as_slice().to_vec(),
        o.tau_joint.as_slice().to_vec(),
        o.q.as_slice().to_vec(),
        o.qd.as_slice().to_vec(),
        [
            o.base_position.as_slice(),
            &quat(&o.base_orientation),
            o.base_velocity.as_slice(),
            o.base_angular_velocity.as_slice(),
        ]
        .concat(),
        [o.ee_position.as_slice(), &quat(&o.ee_orientation)].concat(),
        [o.error_position.as_slice(), o.error_orientation.as_slice()].concat(),
        [o.momentum_linear.as_slice(), o.momentum_angular.as_slice()].concat(),
        vec![o.sigma_min()],
        o.base_wrench.as_slice().to_vec(),
    ]
}

/// The outputs every 10 ms over the default 12 s run.
fn run(controller: ControllerKind, flexible: bool, integrator: IntegratorChoice, h: f64) -> Vec<[Vec<f64>; 10]> {
    let p = ServicerParameters {
        controller,
        flexible_joints: flexible,
        integrator,
        integration_step: h,
        ..ServicerParameters::for_arm(&ARM)
    };
    let mut s = Servicer::new(Model::built_arm(), p).unwrap();
    (0..1200)
        .map(|_| {
            s.advance(1e-2).unwrap();
            groups(&s.outputs().unwrap())
        })
        .collect()
}

/// Largest absolute difference per output group.
fn difference(a: &[[Vec<f64>; 10]], b: &[[Vec<f64>; 10]]) -> [f64; 10] {
    let mut worst = [0.0f64; 10];
    for (x, y) in a.iter().zip(b) {
        for g in 0..10 {
            for (u, v) in x[g].iter().zip(&y[g]) {
                worst[g] = worst[g].max((u - v).abs());
            }
        }
    }
    worst
}

fn max_of(d: &[f64; 10]) -> f64 {
    d.iter().fold(0.0f64, |m, v| m.max(*v))
}

fn line(d: &[f64; 10]) -> String {
    GROUPS.iter().zip(d).map(|(g, v)| format!("{g} {v:.1e}")).collect::<Vec<_>>().join(", ")
}

/// Fine RK4 reference: 1/16 ms. Halving it further changes the outputs by no more than the
/// round-off of the run (≈ 2e-10 on tauJoint = K(θ − q), K = 1.5e4, ≤ 2e-12 elsewhere).
const H_REFERENCE: f64 = 6.25e-5;

/// Every method at the step the automatic choice uses meets the criterion in the default run,
/// for both impedance controllers, rigid and flexible; the table (halving change, distance to the
/// fine RK4 reference) is printed for each candidate, including RK4 at 1 ms with flexible joints,
/// which misses it (`baseWrench` under the Jacobian transpose, `tauJoint` under inverse dynamics),
/// so it is not an automatic choice.
#[test]
fn integrators_meet_the_step_halving_criterion() {
    use IntegratorChoice::{Rk4, Rk4FiveStage, Rk4JointModes, Rk5};
    // (integrator, step, flexible joints, whether the criterion must hold)
    let candidates = [
        (Rk4, 5e-4, true, true),
        (Rk4, 1e-3, true, false),
        (Rk5, 1e-3, true, true),
        (Rk4FiveStage, 1e-3, true, true),
        (Rk4JointModes, 1e-3, true, true),
        (Rk4, 1e-3, false, true),
    ];
    let mut failures = Vec::new();
    for controller in [ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
        for flexible in [true, false] {
            let reference = run(controller, flexible, Rk4, H_REFERENCE);
            for (integrator, h, _, required) in candidates.iter().filter(|c| c.2 == flexible) {
                let a = run(controller, flexible, *integrator, *h);
                let b = run(controller, flexible, *integrator, h / 2.0);
                let (halving, to_reference) = (difference(&a, &b), difference(&a, &reference));
                eprintln!(
                    "{controller:?} flexible={flexible} {integrator:?} h={h:e}: halving changes outputs by {:.2e} ({}); \
                     distance to RK4 at {H_REFERENCE:e}: {:.2e} ({})",
                    max_of(&halving),
                    line(&halving),
                    max_of(&to_reference),
                    line(&to_reference)
                );
                if *required && max_of(&halving) >= 1e-8 {
                    failures.push(format!(
                        "{controller:?} flexible={flexible} {integrator:?} h={h}: {:e}",
                        max_of(&halving)
                    ));
                }
            }
        }
    }
    assert!(failures.is_empty(), "criterion not met: {failures:?}");
}

/// The automatic choice is the cheapest that the criterion test above accepts: RK4 at 1 ms with
/// rigid joints (4 evaluations per period), RK4 with the joint-mode term at 1 ms with flexible
/// joints (4 and the term, where the five-stage RK4 needs 5, RK5 6 and RK4 0.5 ms: 8).
#[test]
fn the_automatic_choice() {
    use free_floating_servicer::plant::Integrator::{Rk4, Rk4JointModes};
    use ControllerKind::{External, InverseDynamics, JacobianTranspose};
    for (controller, flexible, method) in [
        (JacobianTranspose, true, Rk4JointModes),
        (InverseDynamics, true, Rk4JointModes),
        (External, true, Rk4JointModes),
        (JacobianTranspose, false, Rk4),
        (InverseDynamics, false, Rk4),
        (External, false, Rk4),
    ] {
        let p = ServicerParameters { controller, flexible_joints: flexible, ..ServicerParameters::for_arm(&ARM) };
        assert_eq!((p.effective_integrator(), p.effective_integration_step()), (method, 1e-3), "{controller:?}");
    }
    let p = ServicerParameters {
        controller: InverseDynamics,
        integrator: IntegratorChoice::Rk4,
        ..ServicerParameters::for_arm(&ARM)
    };
    assert_eq!(p.effective_integration_step(), 5e-4);
}

/// The joint modes that set the integration step (`docs/model.md` §3): the flexible-joint model
/// linearized at rest at the default q0, link side H* q̈ = K(θ − q) (the arm with its base free
/// at zero momentum), motor side B θ̈ = −K(θ − q). Its seven non-zero frequencies are the ones
/// quoted in the documentation and fed to `scripts/integrator_modes.py`; with D = 10⁻³ K (the
/// defaults) the damping is proportional to the stiffness, so each mode has ζ = ω·D/(2K).
#[test]
fn joint_modes_of_the_default_arm() {
    use free_floating_servicer::dynamics::crba::crba;
    use free_floating_servicer::dynamics::jacobian::flange_jacobian;
    use free_floating_servicer::dynamics::kinematics::forward_kinematics;
    use free_floating_servicer::dynamics::reduced::reduced_dynamics;
    use free_floating_servicer::robot::Data;
    use nalgebra::{SMatrix, Vector3};

    let p = ServicerParameters::for_arm(&ARM);
    let model = Model::built_arm();
    let mut data: Data = Data::default();
    forward_kinematics(&model, &mut data, &Vector3::zeros(), &UnitQuaternion::identity(), &p.q0);
    let h = crba(&mut data);
    let h_star = reduced_dynamics(&h, &flange_jacobian(&data)).unwrap().h_star;
    let (k, b) = (p.elasticity.stiffness, p.elasticity.motor_inertia);
    // M = diag(H*, B), stiffness [[K, −K], [−K, K]]; ω² are the eigenvalues of L⁻¹ S L⁻ᵀ, M = L Lᵀ.
    let mut mass = SMatrix::<f64, 14, 14>::zeros();
    let mut stiffness = SMatrix::<f64, 14, 14>::zeros();
    mass.fixed_view_mut::<7, 7>(0, 0).copy_from(&h_star);
    for i in 0..7 {
        mass[(7 + i, 7 + i)] = b[i];
        stiffness[(i, i)] = k[i];
        stiffness[(7 + i, 7 + i)] = k[i];
        stiffness[(i, 7 + i)] = -k[i];
        stiffness[(7 + i, i)] = -k[i];
    }
    let l = mass.cholesky().expect("M is positive definite").unpack();
    let l_inv = l.try_inverse().unwrap();
    let a = l_inv * stiffness * l_inv.transpose();
    let mut hz: Vec<f64> =
        a.symmetric_eigenvalues().iter().map(|w2| w2.max(0.0).sqrt() / (2.0 * std::f64::consts::PI)).collect();
    hz.sort_by(f64::total_cmp);
    println!("joint modes at q0 (Hz): {}", hz.iter().map(|f| format!("{f:.1}")).collect::<Vec<_>>().join(", "));
    // Seven rigid modes (motor and link turning together) and seven joint modes.
    assert!(hz[..7].iter().all(|f| *f < 1e-3), "{hz:?}");
    assert!(hz[7] > 30.0 && hz[13] < 145.0, "the joint modes left the documented 32–141 Hz: {hz:?}");
    assert!(p.elasticity.damping.iter().zip(k.iter()).all(|(d, k)| (d / k - 1e-3).abs() < 1e-15));
}

/// On the joint modes the joint-mode term makes RK4's one-step map the degree-5 Taylor
/// polynomial of the flow, the five-stage method's: one 1 ms step of the real plant from rest
/// with the springs deflected by 10 µrad, against RK4 at 1/64 ms as the exact flow, with a
/// free-floating base (the springs drive H*) and a prescribed one at rest (they drive H_m). On
/// linear dynamics the two maps are the same polynomial; what separates their errors is the
/// motion's nonlinearity, which grows with the deflection (free floating: measured 0.1 % of the
/// error at 10 µrad, 1.1 % at 0.1 mrad, 11 % at 1 mrad), so they must agree to 1 % here. RK4's
/// error is ≥ 5× larger (its polynomial stops at z⁴/24; measured 14×).
#[test]
fn joint_mode_term_gives_the_five_stage_polynomial() {
    use free_floating_servicer::plant::{BaseMode, Integrator, Plant, PlantInput, PlantState};
    use free_floating_servicer::robot::VectorJ;
    use nalgebra::Vector3;

    let p = ServicerParameters { gravity: Vector3::zeros(), ..ServicerParameters::for_arm(&ARM) };
    let mut s0 = PlantState::at_rest(Vector3::zeros(), UnitQuaternion::identity(), p.q0);
    let theta = p.q0 + VectorJ::from([1.0, -2.0, 1.5, 1.0, -1.0, 2.0, 1.0]) * 1e-5;
    s0.set_theta(&theta, &VectorJ::zeros());
    let input = PlantInput::default();
    for base in [BaseMode::FreeFloating, BaseMode::Prescribed] {
        let step = |integrator: Integrator, h: f64, n: usize| {
            let mut plant =
                Plant::new(Model::built_arm(), p.plant_config()).unwrap().with_integrator(integrator).with_base(base);
            let mut s = s0;
            for _ in 0..n {
                plant.step(&mut s, &input, h).unwrap();
            }
            s.0
        };
        let exact = step(Integrator::Rk4, 1e-3 / 64.0, 64);
        let error = |integrator| (step(integrator, 1e-3, 1) - exact).norm();
        let (joint_modes, five_stage, rk4) =
            (error(Integrator::Rk4JointModes), error(Integrator::Rk4FiveStage), error(Integrator::Rk4));
        println!("{base:?}: one 1 ms step from deflected springs: error {joint_modes:.4e} (joint-mode term), {five_stage:.4e} (five-stage), {rk4:.4e} (RK4)");
        assert!((joint_modes - five_stage).abs() < 1e-2 * five_stage, "{base:?}: {joint_modes:e} vs {five_stage:e}");
        assert!(rk4 > 5.0 * joint_modes, "{base:?}: RK4 {rk4:e} vs {joint_modes:e}");
    }
}

/// A state off every symmetry: base displaced and tilted, every velocity nonzero, springs
/// deflected by 2 mrad with the motors moving.
fn moving_state(p: &ServicerParameters) -> free_floating_servicer::plant::PlantState {
    use free_floating_servicer::robot::{VectorJ, VectorV};
    use nalgebra::Vector3;
    let mut s = free_floating_servicer::plant::PlantState::at_rest(
        Vector3::new(0.1, -0.2, 0.3),
        UnitQuaternion::from_euler_angles(0.1, 0.2, 0.3),
        p.q0,
    );
    s.set_nu(&VectorV::from_fn(|i, _| 0.3 * ((i as f64) * 0.7).sin()));
    s.set_theta(&(p.q0 + VectorJ::repeat(2e-3)), &VectorJ::repeat(0.1));
    s
}

/// H* handed over by a controller (the servicer's Jacobian-transpose and inverse-dynamics laws
/// factor it at the state the step starts from) gives the same bits as the plant's own CRBA and
/// factorization: where the factor came from does not change the trajectory.
#[test]
fn a_handed_over_h_star_changes_no_bit() {
    use free_floating_servicer::plant::{Integrator, Plant, PlantInput, StepStart};
    use free_floating_servicer::robot::VectorJ;

    let p = ServicerParameters::for_arm(&ARM);
    let s = moving_state(&p);
    let input = PlantInput { motor_torque: VectorJ::repeat(0.5), ..PlantInput::default() };
    let new_plant =
        || Plant::new(Model::built_arm(), p.plant_config()).unwrap().with_integrator(Integrator::Rk4JointModes);
    let (mut own, mut handed) = (new_plant(), new_plant());
    let kinematics = handed.forward_kinematics(&s);
    let reduced = handed.reduced_dynamics(&kinematics).unwrap();
    let mut factored = None;
    handed.free_floating_factor(&kinematics, &reduced, reduced.h_star_factor().unwrap(), &mut factored).unwrap();
    let factored = factored.unwrap();
    let (mut a, mut b) = (s, s);
    own.step(&mut a, &input, 1e-3).unwrap();
    let start = StepStart { kinematics: Some(kinematics), factored: Some(&factored), ..StepStart::default() };
    handed.step_from(&mut b, &input, 1e-3, &start).unwrap();
    assert!(a.0.iter().zip(b.0.iter()).all(|(x, y)| x.to_bits() == y.to_bits()), "{:?}", a.0 - b.0);
    assert_ne!(a.0, s.0);
}

/// What a step may reuse is checked by the plant before it is used (`docs/model.md` §3, *Reuse
/// by construction*): kinematics, a factor or a derivative of another configuration, another
/// plant or another model are computed again, so that the step is the plant's own, bit for bit.
/// Each of them would change the step if it were used: the test would see it.
#[test]
fn reuse_of_another_state_plant_or_model_is_refused() {
    use free_floating_servicer::plant::{Integrator, Plant, PlantInput, PlantState, StepStart};
    use free_floating_servicer::robot::{Payload, VectorJ};

    let p = ServicerParameters::for_arm(&ARM);
    let s = moving_state(&p);
    let mut other = s;
    other.set_theta(&s.theta(), &s.theta_dot());
    let mut moved = PlantState(s.0);
    moved.0[7] += 1e-3; // q₁ of another configuration
    let input = PlantInput { motor_torque: VectorJ::repeat(0.5), ..PlantInput::default() };
    let new_plant =
        || Plant::new(Model::built_arm(), p.plant_config()).unwrap().with_integrator(Integrator::Rk4JointModes);
    let same_bits =
        |a: &PlantState, b: &PlantState| a.0.iter().zip(b.0.iter()).all(|(x, y)| x.to_bits() == y.to_bits());
    let mut reference = s;
    new_plant().step(&mut reference, &input, 1e-3).unwrap();

    // A factor and kinematics of another configuration.
    let mut plant = new_plant();
    let kinematics = plant.forward_kinematics(&moved);
    let reduced = plant.reduced_dynamics(&kinematics).unwrap();
    let mut factored = None;
    plant.free_floating_factor(&kinematics, &reduced, reduced.h_star_factor().unwrap(), &mut factored).unwrap();
    let factored = factored.unwrap();
    let mut b = s;
    let start = StepStart { kinematics: Some(kinematics), factored: Some(&factored), ..StepStart::default() };
    plant.step_from(&mut b, &input, 1e-3, &start).unwrap();
    assert!(same_bits(&b, &reference), "a factor of another configuration was used: {:?}", b.0 - reference.0);
    let mut used = moved;
    plant.step_from(&mut used, &input, 1e-3, &StepStart { factored: Some(&factored), ..StepStart::default() }).unwrap();
    let mut own = moved;
    new_plant().step(&mut own, &input, 1e-3).unwrap();
    assert!(same_bits(&used, &own), "the factor of its own configuration is the plant's own");

    // Stale kinematics: the workspace was filled again since; a clone's plant is another plant.
    let mut plant = new_plant();
    let stale = plant.forward_kinematics(&s);
    assert!(plant.flange_pose(&stale).is_ok());
    plant.forward_kinematics(&moved);
    assert!(plant.flange_pose(&stale).is_err() && !plant.holds(&stale));
    let current = plant.forward_kinematics(&s);
    let clone = plant.clone();
    assert!(plant.holds(&current) && !clone.holds(&current));
    // A factor is made only of the reduced dynamics the plant computed from kinematics it holds.
    let reduced = plant.reduced_dynamics(&current).unwrap();
    let h_star = reduced.h_star_factor().unwrap();
    let mut slot = None;
    assert!(plant.free_floating_factor(&current, &reduced, h_star, &mut slot).is_ok() && slot.is_some());
    let newer = plant.forward_kinematics(&s);
    let mut slot = None;
    assert!(plant.free_floating_factor(&current, &reduced, h_star, &mut slot).is_err(), "stale kinematics");
    assert!(plant.free_floating_factor(&newer, &reduced, h_star, &mut slot).is_err(), "no reduced dynamics of these");
    assert!(slot.is_none());

    // A derivative of another state, of another plant, of another model.
    let mut plant = new_plant();
    let mut derivative = None;
    plant.derivative_into(&moved, &input, &StepStart::default(), &mut derivative).unwrap();
    let derivative = derivative.unwrap();
    let mut b = s;
    plant
        .step_from(&mut b, &input, 1e-3, &StepStart { derivative: Some(&derivative), ..StepStart::default() })
        .unwrap();
    assert!(same_bits(&b, &reference), "a derivative of another state was used");
    let mut at_s = None;
    plant.derivative_into(&s, &input, &StepStart::default(), &mut at_s).unwrap();
    let at_s = at_s.unwrap();
    let mut heavy =
        Model::built_arm().with_payload(&Payload { mass: 30.0, ..free_floating_servicer::servicer::DEFAULT_PAYLOAD });
    let mut swapped = plant.clone();
    swapped.swap_model(&mut heavy);
    swapped.swap_model(&mut heavy);
    let mut b = s;
    swapped.step_from(&mut b, &input, 1e-3, &StepStart { derivative: Some(&at_s), ..StepStart::default() }).unwrap();
    assert!(same_bits(&b, &reference), "the model is the same again: the step is the plant's own");
    let mut carrying = new_plant();
    let mut payload_model = Model::built_arm().with_payload(&free_floating_servicer::servicer::DEFAULT_PAYLOAD);
    carrying.swap_model(&mut payload_model);
    let (mut b, mut c) = (s, s);
    carrying.step_from(&mut b, &input, 1e-3, &StepStart { derivative: Some(&at_s), ..StepStart::default() }).unwrap();
    let mut fresh_carrying = new_plant();
    let mut payload_model = Model::built_arm().with_payload(&free_floating_servicer::servicer::DEFAULT_PAYLOAD);
    fresh_carrying.swap_model(&mut payload_model);
    fresh_carrying.step(&mut c, &input, 1e-3).unwrap();
    assert!(same_bits(&b, &c), "a derivative of the arm without its payload was used on the arm with it");
    assert!(!same_bits(&b, &reference), "the payload changes the step");
    let mut b = s;
    plant.step_from(&mut b, &input, 1e-3, &StepStart { derivative: Some(&at_s), ..StepStart::default() }).unwrap();
    assert!(same_bits(&b, &reference), "its own derivative is the plant's own first stage");
}

/// Starting from the factor (`FirstStage::FromFactor`, always with the joint-mode term), the
/// derivative at a step's start (and `Plant::derivative`) solves eq. 1 with H factored there
/// (RNEA at zero joint acceleration, then the base elimination or H_m⁻¹) instead of running the
/// ABA: the same derivative to round-off, flexible and rigid, in both base modes, with gravity,
/// friction, a base wrench, a flange wrench and a moving prescribed base; and a controller's
/// hand-over of the factor (H* and the base elimination) changes no bit of it.
#[test]
fn the_first_stage_from_the_factor_is_the_aba() {
    use free_floating_servicer::dynamics::crba::crba;

    use free_floating_servicer::dynamics::kinematics::forward_kinematics;

    use free_floating_servicer::dynamics::rnea::rnea;
    use free_floating_servicer::plant::friction::JointFriction;
    use free_floating_servicer::plant::{BaseMode, FirstStage, Integrator, Plant, PlantInput, StepStart};
    use free_floating_servicer::robot::{Data, VectorJ, VectorV};
    use nalgebra::{Vector3, Vector6};

    let p = ServicerParameters::for_arm(&ARM);
    let s = moving_state(&p);
    let input = PlantInput {
        motor_torque: VectorJ::from_fn(|i, _| 0.5 - 0.1 * i as f64),
        base_wrench: Vector6::new(3.0, -2.0, 1.0, 0.4, -0.3, 0.2),
        flange_wrench: Vector6::new(-5.0, 4.0, 2.0, 0.3, 0.5, -0.7),
        base_acceleration: Vector6::new(0.02, -0.01, 0.03, 0.004, -0.002, 0.001),
    };
    let friction =
        JointFriction { coulomb: VectorJ::repeat(0.4), viscous: VectorJ::repeat(0.2), smoothing_velocity: 1e-2 };
    for flexible in [true, false] {
        let mut config = p.plant_config();
        config.gravity = Vector3::new(0.0, 0.0, -9.81);
        config.flexible = flexible;
        for base in [BaseMode::FreeFloating, BaseMode::Prescribed] {
            let case = format!("flexible {flexible}, {base:?}");
            let plant = |integrator, first_stage| {
                Plant::new(Model::built_arm(), config)
                    .unwrap()
                    .with_integrator(integrator)
                    .with_first_stage(first_stage)
                    .with_friction(friction)
                    .unwrap()
                    .with_base(base)
            };
            let mut aba = plant(Integrator::Rk4, FirstStage::Aba);
            let mut factored = plant(Integrator::Rk4, FirstStage::FromFactor);
            assert!(factored.starts_from_factor() && !aba.starts_from_factor());
            // The joint-mode term starts from the factor whatever the setting.
            let joint_modes = plant(Integrator::Rk4JointModes, FirstStage::Aba);
            assert_eq!(joint_modes.starts_from_factor(), flexible, "{case}");
            let (a, b) = (aba.derivative(&s, &input).unwrap(), factored.derivative(&s, &input).unwrap());
            let nu = |x: &nalgebra::SVector<f64, 41>| x.fixed_rows::<13>(21).into_owned();
            let rel = (nu(&a) - nu(&b)).amax() / nu(&a).amax();
            // Both solve eq. 1 to round-off: the normwise backward error η = ‖Q(ν̇) − Q‖ /
            // (‖H‖‖ν̇‖ + ‖Q‖), with Q(ν̇) the RNEA's generalized force, is within the textbook
            // bound of a stable solve, n·ε for n = 13 (measured 5e-18–1.3e-17 for the ABA,
            // 2e-17–4e-17 from the factor). They may then differ by what H's conditioning makes of
            // that, κ(H)·ε (measured 5e-13–6e-13 against the bound 5.6e-12, κ(H) = 2.5e4; on a
            // prescribed base the solve is with H_m, whose κ is at most H's by interlacing).
            let mut data: Data = Data::default();
            forward_kinematics(&Model::built_arm(), &mut data, &s.base_position(), &s.base_orientation(), &s.q());
            let h = crba(&mut data);
            let eig = h.symmetric_eigenvalues();
            let kappa = eig.max() / eig.min();
            // The link-side torque: the springs when flexible, the motor net of joint friction
            // when rigid.
            let tau_joint = match flexible {
                true => config.elasticity.joint_torque(&s.theta(), &s.q(), &s.theta_dot(), &s.q_dot()),
                false => input.motor_torque - aba.friction_torque(&s),
            };
            let mut applied = VectorV::zeros();
            applied.fixed_rows_mut::<6>(0).copy_from(&input.base_wrench);
            applied.fixed_rows_mut::<7>(6).copy_from(&tau_joint);
            for (name, x) in [("ABA", &a), ("factor", &b)] {
                let nu_dot = nu(x);
                let force = rnea(&mut data, &s.nu(), &nu_dot, &config.gravity, &input.flange_wrench);
                // On a prescribed base only the arm's rows hold (the base's wrench is what the
                // facility applies).
                let rows = if base == BaseMode::FreeFloating { 0 } else { 6 };
                let residual = (force - applied).rows(rows, 13 - rows).amax();
                let eta = residual / (h.abs().row_sum().amax() * nu_dot.amax() + applied.amax());
                eprintln!("{case}, {name}: backward error {eta:.1e}");
                assert!(eta < 13.0 * f64::EPSILON, "{case}, {name}: backward error {eta:e}");
            }
            let bound = kappa * f64::EPSILON;
            eprintln!("{case}: ν̇ from the factor against the ABA: {rel:.1e}; κ(H) = {kappa:.2e}, bound {bound:.1e}");
            assert!(rel < bound, "{case}: ν̇ from the factor differs from the ABA's by {rel:e}");
            // The other rows (rates, motor accelerations; rigid: the motor is the link) are the
            // same code.
            let rows = if flexible { [21, 13] } else { [14, 27] };
            let mut other = a - b;
            other.rows_mut(rows[0], rows[1]).fill(0.0);
            assert_eq!(other.amax(), 0.0, "{case}");
            if base == BaseMode::FreeFloating {
                let mut handed = plant(Integrator::Rk4, FirstStage::FromFactor);
                let kinematics = handed.forward_kinematics(&s);
                let reduced = handed.reduced_dynamics(&kinematics).unwrap();
                let mut factored = None;
                handed
                    .free_floating_factor(&kinematics, &reduced, reduced.h_star_factor().unwrap(), &mut factored)
                    .unwrap();
                let factored = factored.unwrap();
                let start = StepStart { factored: Some(&factored), ..StepStart::default() };
                let c = handed.derivative_from(&s, &input, &start).unwrap();
                assert!(b.iter().zip(c.iter()).all(|(x, y)| x.to_bits() == y.to_bits()), "{case}: {:?}", b - c);
            }
        }
    }
}
