//! The step loop allocates nothing: advancing the closed loop and reading its outputs, for every
//! controller, rigid and flexible, free-floating and on a prescribed base with friction, and
//! advancing the base emulator (with delay and tracking filter), counted by a global allocator.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use free_floating_servicer::base_emulator::{BaseEmulator, EmulatorParameters};
use free_floating_servicer::multibody::{Model, Vector7};
use free_floating_servicer::plant::BaseMode;
use free_floating_servicer::servicer::{ControllerKind, Servicer, ServicerParameters};
use nalgebra::Vector3;

struct Counting;
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// One test: the counter is global, and tests run in parallel threads.
#[test]
fn the_step_loops_do_not_allocate() {
    advancing_and_reading_outputs_does_not_allocate();
    advancing_the_base_emulator_does_not_allocate();
}

fn advancing_and_reading_outputs_does_not_allocate() {
    for controller in [ControllerKind::External, ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
        for flexible in [false, true] {
            for base in [BaseMode::FreeFloating, BaseMode::Prescribed] {
                let mut p = ServicerParameters { controller, flexible_joints: flexible, base, ..Default::default() };
                if base == BaseMode::Prescribed {
                    p.gravity = Vector3::new(0.0, 0.0, -9.81);
                    p.friction.coulomb = Vector7::repeat(0.05);
                    p.integration_step = 1e-4;
                }
                let mut s = Servicer::new(Model::servicer(), p).unwrap();
                s.advance(1.0).unwrap();
                let before = ALLOCATIONS.load(Ordering::SeqCst);
                for k in 0..500 {
                    s.inputs_mut().base_motion.angular_velocity[2] = 1e-3 * k as f64;
                    s.advance(3.7e-3).unwrap(); // with partial steps between grid points
                    let o = s.outputs().unwrap();
                    assert!(o.q[0].is_finite());
                }
                let n = ALLOCATIONS.load(Ordering::SeqCst) - before;
                assert_eq!(n, 0, "{controller:?}, flexible {flexible}, {base:?}: {n} heap allocations in 500 steps");
            }
        }
    }
}

fn advancing_the_base_emulator_does_not_allocate() {
    let q0 = ServicerParameters::default().q0;
    for params in
        [EmulatorParameters::default(), EmulatorParameters { delay: 0.01, bandwidth: 20.0, ..Default::default() }]
    {
        let mut e = BaseEmulator::new(Model::servicer(), params, q0).unwrap();
        e.advance(0.1).unwrap();
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        for k in 0..500 {
            let q = q0 + Vector7::repeat(1e-4 * k as f64);
            e.set_joints(&q, &Vector7::repeat(0.1));
            e.advance(3.7e-3).unwrap();
            assert!(e.motion().position.x.is_finite());
        }
        let n = ALLOCATIONS.load(Ordering::SeqCst) - before;
        assert_eq!(n, 0, "{params:?}: {n} heap allocations in 500 steps");
    }
}
