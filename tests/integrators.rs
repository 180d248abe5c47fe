//! Accuracy of the plant integrators ([`Integrator`]) in the default 12 s closed loop.
//!
//! `Servicer` always integrates with RK4, so this file drives the same loop itself — the
//! controller sampled every 1 ms from the grid state, torque held, the plant stepped by
//! [`Plant::step`] — and checks first that, with RK4, it reproduces `Servicer` bit for bit. Then,
//! per integrator, it measures the design's criterion (halving the step changes every output by
//! < 1e-8 of its scale: 1 m, 1 rad, 1 N·m) and the distance to a fine RK4 reference.
//!
//! `cargo test --release --test integrators -- --nocapture` prints the table per output group.

use free_floating_servicer::centroidal::momentum;
use free_floating_servicer::control::{
    inverse_dynamics_torque, jacobian_transpose_torque, pose_error, sigma_min, twist_error, OperationalSpace,
};
use free_floating_servicer::crba::crba;
use free_floating_servicer::jacobian::flange_jacobian;
use free_floating_servicer::kinematics::{
    flange_acceleration, flange_pose, flange_twist, forward_kinematics, forward_velocities,
};
use free_floating_servicer::multibody::{Data, Model, Vector13, Vector7};
use free_floating_servicer::plant::{Integrator, Plant, PlantConfig, PlantInput, PlantState};
use free_floating_servicer::reduced::{base_momentum, reduced_dynamics};
use free_floating_servicer::rnea::nonlinear_effects;
use free_floating_servicer::servicer::{initial_flange_pose, ControllerKind, Servicer, ServicerParameters};
use free_floating_servicer::trajectory::{ReferenceTrajectory, TargetSample};
use nalgebra::{UnitQuaternion, Vector3, Vector6};

/// Output groups of DESIGN §5 compared by the criterion.
const GROUPS: [&str; 9] = ["tau", "tauJoint", "q", "qd", "base", "ee", "error", "momentum", "sigmaMin"];

/// The default closed loop (built-in manoeuvre, no external wrench, zero gravity) with a chosen
/// integrator: the same sequence of calls as `Servicer` (controller on the grid state at every
/// control instant, then `substeps` plant steps with the torque held).
struct Loop {
    params: ServicerParameters,
    plant: Plant,
    data: Data,
    trajectory: ReferenceTrajectory,
    state: PlantState,
    torque: Vector7,
    h: f64,
    substeps: usize,
    period_index: usize,
}

impl Loop {
    fn new(controller: ControllerKind, flexible: bool, integrator: Integrator, h: f64) -> Self {
        let params = ServicerParameters { controller, flexible_joints: flexible, ..ServicerParameters::default() };
        let model = Model::servicer();
        let (p0, r0) = initial_flange_pose(&model, &params.q0);
        let config = PlantConfig { flexible, elasticity: params.elasticity, gravity: params.gravity };
        let plant = Plant::new(model, config).unwrap().with_integrator(integrator);
        let substeps = (params.control_period / h).round() as usize;
        assert!((substeps as f64 * h - params.control_period).abs() < 1e-12);
        Self {
            trajectory: ReferenceTrajectory::new(params.maneuver, p0, r0).unwrap(),
            state: PlantState::at_rest(Vector3::zeros(), UnitQuaternion::identity(), params.q0),
            params,
            plant,
            data: Data::default(),
            torque: Vector7::zeros(),
            h,
            substeps,
            period_index: 0,
        }
    }

    fn time(&self) -> f64 {
        (self.period_index * self.substeps) as f64 * self.h
    }

    fn kinematics(&mut self) {
        let s = &self.state;
        forward_kinematics(self.plant.model(), &mut self.data, &s.base_position(), &s.base_orientation(), &s.q());
        forward_velocities(&mut self.data, &s.nu());
    }

    /// The controller of `Servicer::impedance_torque` (gravity is zero: no gravity torque).
    fn control(&mut self) -> Vector7 {
        let target = self.trajectory.sample(self.time()).unwrap();
        let s = self.state;
        let nu = s.nu();
        let g = self.params.gravity;
        self.kinematics();
        let h = crba(&mut self.data);
        let jac = flange_jacobian(&self.data);
        let bias = nonlinear_effects(&mut self.data, &nu, &g);
        let pb = base_momentum(&self.data);
        let reduced = reduced_dynamics(&h, &bias, &jac, &pb).unwrap();
        let os = OperationalSpace::new(&reduced).unwrap();
        let pose = flange_pose(&self.data);
        let twist = flange_twist(&self.data);
        let dx = pose_error(&pose.translation.vector, &pose.rotation, &target.position, &target.orientation);
        let dxd = twist_error(&twist, &target.twist());
        let q_dot = s.q_dot();
        let p = &self.params;
        match p.controller {
            ControllerKind::JacobianTranspose => {
                jacobian_transpose_torque(&p.jt, p.null_space_damping, &os, &dx, &dxd, &q_dot, &Vector7::zeros())
            }
            ControllerKind::InverseDynamics => {
                let free =
                    free_floating_servicer::aba::aba(&mut self.data, &nu, &Vector13::zeros(), &g, &Vector6::zeros())
                        .unwrap();
                let mu = flange_acceleration(&mut self.data, &nu, &free);
                inverse_dynamics_torque(
                    &p.id,
                    p.null_space_damping,
                    &os,
                    &dx,
                    &dxd,
                    &target.twist_rate(),
                    &mu,
                    &Vector6::zeros(),
                    &q_dot,
                )
            }
            ControllerKind::External => Vector7::zeros(),
        }
    }

    /// One control period: sample, hold, integrate.
    fn period(&mut self) {
        self.torque = self.control();
        let input = PlantInput { motor_torque: self.torque, ..PlantInput::default() };
        for _ in 0..self.substeps {
            self.plant.step(&mut self.state, &input, self.h).unwrap();
        }
        self.period_index += 1;
    }

    /// Every output of DESIGN §5 at the current (grid) time, by group. `tau` is the torque that
    /// the controller computes at this instant (the one `Servicer` holds from here on).
    fn outputs(&mut self) -> [Vec<f64>; 9] {
        let torque = self.control();
        let reference: TargetSample = self.trajectory.sample(self.time()).unwrap();
        let s = self.state;
        self.kinematics();
        let m = momentum(&self.data);
        let pose = flange_pose(&self.data);
        let (p, r) = (pose.translation.vector, pose.rotation);
        let mass = crba(&mut self.data);
        let jac = flange_jacobian(&self.data);
        let reduced = reduced_dynamics(&mass, &Vector13::zeros(), &jac, &base_momentum(&self.data)).unwrap();
        let e = pose_error(&p, &r, &reference.position, &reference.orientation);
        let tau_joint =
            if self.params.flexible_joints { self.params.elasticity.spring_torque(&s.theta(), &s.q()) } else { torque };
        let quat = |q: &UnitQuaternion<f64>| vec![q.w, q.i, q.j, q.k];
        let b = s.base_orientation();
        [
            torque.as_slice().to_vec(),
            tau_joint.as_slice().to_vec(),
            s.q().as_slice().to_vec(),
            s.q_dot().as_slice().to_vec(),
            [s.base_position().as_slice(), &quat(&b), s.base_twist().as_slice()].concat(),
            [p.as_slice(), &quat(&r)].concat(),
            e.as_slice().to_vec(),
            m.as_slice().to_vec(),
            vec![sigma_min(&reduced.j_star)],
        ]
    }
}

/// The outputs every 10 ms over the default 12 s run.
fn run(controller: ControllerKind, flexible: bool, integrator: Integrator, h: f64) -> Vec<[Vec<f64>; 9]> {
    let mut l = Loop::new(controller, flexible, integrator, h);
    let mut out = Vec::with_capacity(1200);
    for _ in 0..1200 {
        for _ in 0..10 {
            l.period();
        }
        out.push(l.outputs());
    }
    out
}

/// Largest absolute difference per output group.
fn difference(a: &[[Vec<f64>; 9]], b: &[[Vec<f64>; 9]]) -> [f64; 9] {
    let mut worst = [0.0f64; 9];
    for (x, y) in a.iter().zip(b) {
        for g in 0..9 {
            for (u, v) in x[g].iter().zip(&y[g]) {
                worst[g] = worst[g].max((u - v).abs());
            }
        }
    }
    worst
}

fn max_of(d: &[f64; 9]) -> f64 {
    d.iter().fold(0.0f64, |m, v| m.max(*v))
}

fn line(d: &[f64; 9]) -> String {
    GROUPS.iter().zip(d).map(|(g, v)| format!("{g} {v:.1e}")).collect::<Vec<_>>().join(", ")
}

/// The replica is the servicer's loop: with RK4 it reproduces `Servicer`'s grid state bit for
/// bit at every control instant of the first 3 s, for both controllers, rigid and flexible.
#[test]
fn the_loop_here_is_the_servicers_loop() {
    for controller in [ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
        for flexible in [false, true] {
            let params = ServicerParameters { controller, flexible_joints: flexible, ..ServicerParameters::default() };
            let h = params.effective_integration_step();
            let mut servicer = Servicer::new(Model::servicer(), params).unwrap();
            let mut replica = Loop::new(controller, flexible, Integrator::Rk4, h);
            for k in 0..3000 {
                // The torque the servicer holds over the coming period, then that period.
                let held = servicer.outputs().unwrap().tau;
                servicer.advance(1e-3).unwrap();
                replica.period();
                assert_eq!(held, replica.torque, "{controller:?} flexible {flexible}, period {k}");
                assert_eq!(servicer.grid_state(), &replica.state, "{controller:?} flexible {flexible}, period {k}");
            }
        }
    }
}

/// Fine RK4 reference: 1/16 ms. Halving it further changes the outputs by no more than the
/// round-off of the run (≈ 2e-10 on tauJoint = K(θ − q), K = 1.5e4, ≤ 2e-12 elsewhere).
const H_REFERENCE: f64 = 6.25e-5;

/// Every kept integrator at its proposed step meets the criterion in the default run, for both
/// impedance controllers, rigid and flexible; the table (halving change, distance to the fine
/// RK4 reference) is printed for each candidate, including those that do not meet it.
#[test]
fn integrators_meet_the_step_halving_criterion() {
    // (integrator, step, whether the criterion must hold)
    let candidates = [(Integrator::Rk4, 5e-4, true), (Integrator::Rk4, 1e-3, false), (Integrator::Rk5, 1e-3, true)];
    let mut failures = Vec::new();
    for (controller, flexible) in [
        (ControllerKind::JacobianTranspose, true),
        (ControllerKind::InverseDynamics, true),
        (ControllerKind::JacobianTranspose, false),
        (ControllerKind::InverseDynamics, false),
    ] {
        let reference = run(controller, flexible, Integrator::Rk4, H_REFERENCE);
        for (integrator, h, required) in candidates {
            let a = run(controller, flexible, integrator, h);
            let b = run(controller, flexible, integrator, h / 2.0);
            let (halving, to_reference) = (difference(&a, &b), difference(&a, &reference));
            eprintln!(
                "{controller:?} flexible={flexible} {integrator:?} h={h:e}: halving changes outputs by {:.2e} ({}); \
                 distance to RK4 at {H_REFERENCE:e}: {:.2e} ({})",
                max_of(&halving),
                line(&halving),
                max_of(&to_reference),
                line(&to_reference)
            );
            if required && max_of(&halving) >= 1e-8 {
                failures
                    .push(format!("{controller:?} flexible={flexible} {integrator:?} h={h}: {:e}", max_of(&halving)));
            }
        }
    }
    assert!(failures.is_empty(), "criterion not met: {failures:?}");
}
