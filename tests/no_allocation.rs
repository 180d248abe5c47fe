//! The step loop allocates nothing: advancing the closed loop and reading its outputs, for every
//! controller, rigid and flexible, free-floating and on a prescribed base with friction,
//! stepping the plant with every integrator, and advancing the base emulator (with delay and
//! tracking filter), counted per thread by a global allocator.

use std::alloc::{GlobalAlloc, Layout, System};

use free_floating_servicer::facility::{BaseEmulator, EmulatorParameters};
use free_floating_servicer::plant::{BaseMode, Integrator, Plant, PlantConfig, PlantInput, PlantState};
use free_floating_servicer::robot::arm::ARM;
use free_floating_servicer::robot::{Model, VectorJ};
use free_floating_servicer::servicer::{ControllerKind, Servicer, ServicerParameters};
use nalgebra::{UnitQuaternion, Vector3};

struct Counting;

thread_local! {
    /// Allocations made by this thread: the test harness's own threads (and the other test)
    /// allocate while a test runs, and must not be counted in it.
    static THREAD_ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

fn thread_allocations() -> usize {
    THREAD_ALLOCATIONS.with(|c| c.get())
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        THREAD_ALLOCATIONS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn advancing_and_reading_outputs_does_not_allocate() {
    for controller in [ControllerKind::External, ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
        for flexible in [false, true] {
            for base in [BaseMode::FreeFloating, BaseMode::Prescribed] {
                let mut p = ServicerParameters {
                    controller,
                    flexible_joints: flexible,
                    base,
                    ..ServicerParameters::for_arm(&ARM)
                };
                if base == BaseMode::Prescribed {
                    p.gravity = Vector3::new(0.0, 0.0, -9.81);
                    p.friction.coulomb = VectorJ::repeat(0.05);
                    p.integration_step = 1e-4;
                }
                let mut s = Servicer::new(Model::built_arm(), p).unwrap();
                s.advance(1.0).unwrap();
                let before = thread_allocations();
                for k in 0..500 {
                    s.inputs_mut().base_motion.angular_velocity[2] = 1e-3 * k as f64;
                    s.advance(3.7e-3).unwrap(); // with partial steps between grid points
                    let o = s.outputs().unwrap();
                    assert!(o.q[0].is_finite());
                }
                let n = thread_allocations() - before;
                assert_eq!(n, 0, "{controller:?}, flexible {flexible}, {base:?}: {n} heap allocations in 500 steps");
            }
        }
    }
}

#[test]
fn plant_steps_do_not_allocate_with_any_integrator() {
    // The counter sees this thread's allocations.
    let before = thread_allocations();
    let probe = std::hint::black_box(vec![0u8; 16]);
    assert_eq!(thread_allocations(), before + 1, "the counting allocator missed an allocation");
    drop(probe);
    // Integrator 5 with its error guard, holding a tolerance and cutting steps to substeps.
    let guarded = [(Integrator::Rk4ExponentialModes, 1e-9), (Integrator::Rk4ExponentialModes, 1e-20)];
    let unguarded = [
        Integrator::Rk4,
        Integrator::Rk5,
        Integrator::Rk4FiveStage,
        Integrator::Rk4JointModes,
        Integrator::Rk4ExponentialModes,
        Integrator::RosenbrockW,
    ]
    .map(|i| (i, 0.0));
    for (integrator, tolerance) in unguarded.into_iter().chain(guarded) {
        for flexible in [false, true] {
            let config = PlantConfig { flexible, ..ServicerParameters::for_arm(&ARM).plant_config() };
            let mut plant =
                Plant::new(Model::built_arm(), config).unwrap().with_integrator(integrator).with_tolerance(tolerance);
            let q0 = VectorJ::from([0.0, 0.6, 0.0, -1.2, 0.0, 0.6, 0.0]);
            let mut s = PlantState::at_rest(Vector3::zeros(), UnitQuaternion::identity(), q0);
            let input = PlantInput { motor_torque: VectorJ::repeat(0.1), ..PlantInput::default() };
            plant.step(&mut s, &input, 1e-3).unwrap();
            let before = thread_allocations();
            for _ in 0..500 {
                plant.step(&mut s, &input, 1e-3).unwrap();
            }
            let n = thread_allocations() - before;
            assert!(s.q()[0].is_finite());
            assert_eq!(n, 0, "{integrator:?} ({tolerance:e}), flexible {flexible}: {n} heap allocations in 500 steps");
        }
    }
}

#[test]
fn advancing_the_base_emulator_does_not_allocate() {
    let q0 = ServicerParameters::for_arm(&ARM).q0;
    for params in
        [EmulatorParameters::default(), EmulatorParameters { delay: 0.01, bandwidth: 20.0, ..Default::default() }]
    {
        let mut e = BaseEmulator::new(Model::built_arm(), params, q0).unwrap();
        e.advance(0.1).unwrap();
        let before = thread_allocations();
        for k in 0..500 {
            let q = q0 + VectorJ::repeat(1e-4 * k as f64);
            e.set_joints(&q, &VectorJ::repeat(0.1));
            e.advance(3.7e-3).unwrap();
            assert!(e.motion().position.x.is_finite());
        }
        let n = thread_allocations() - before;
        assert_eq!(n, 0, "{params:?}: {n} heap allocations in 500 steps");
    }
}
