//! The step loop allocates nothing: advancing the closed loop and reading its outputs, for every
//! controller, rigid and flexible, counted by a global allocator.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use free_floating_servicer::multibody::Model;
use free_floating_servicer::servicer::{ControllerKind, Servicer, ServicerParameters};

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

#[test]
fn advancing_and_reading_outputs_does_not_allocate() {
    for controller in [ControllerKind::External, ControllerKind::JacobianTranspose, ControllerKind::InverseDynamics] {
        for flexible in [false, true] {
            let p = ServicerParameters { controller, flexible_joints: flexible, ..Default::default() };
            let mut s = Servicer::new(Model::servicer(), p).unwrap();
            s.advance(1.0).unwrap();
            let before = ALLOCATIONS.load(Ordering::SeqCst);
            for _ in 0..500 {
                s.advance(3.7e-3).unwrap(); // with partial steps between grid points
                let o = s.outputs().unwrap();
                assert!(o.q[0].is_finite());
            }
            let n = ALLOCATIONS.load(Ordering::SeqCst) - before;
            assert_eq!(n, 0, "{controller:?}, flexible {flexible}: {n} heap allocations in 500 steps");
        }
    }
}
