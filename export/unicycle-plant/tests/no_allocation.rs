//! fmi2DoStep of the plant allocates nothing: the integrator, the right-hand side and the
//! output update run on the stack. Counted with a global allocator that tallies every allocation
//! of the thread that makes it (the test harness's own thread allocates at moments of its own,
//! which made a global count flaky: 8 failures in 15 runs, 4 allocations each).

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use fmi_export::{CoSimulation, Logger};
use unicycle_plant::PlantFmu;

struct Counting;

thread_local! {
    // const-initialized: reading it never allocates.
    static ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

fn allocations() -> usize {
    ALLOCATIONS.with(Cell::get)
}

// SAFETY: forwards to the system allocator unchanged; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|n| n.set(n.get() + 1));
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        System.dealloc(ptr, layout)
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn a_communication_step_allocates_nothing() {
    let log = Logger::silent();
    for actuation in [1, 2] {
        for equations in [1, 2] {
            let mut p = PlantFmu {
                actuation,
                equations,
                d_amplitude: 1.0,
                d_omega: 3.0,
                ..Default::default()
            };
            p.x.beta = 0.05;
            p.x.theta_dot = 0.5;
            p.inputs.T_theta = 1.0;
            p.inputs.v1 = 2.0;
            p.initialize(0.0, &log).unwrap();
            let before = allocations();
            let mut t = 0.0;
            for _ in 0..100 {
                p.do_step(t, 1e-3, &log).unwrap();
                t += 1e-3;
            }
            let allocated = allocations() - before;
            assert_eq!(allocated, 0, "actuation {actuation}, equations {equations}");
            assert!(p.x.theta.abs() > 0.0, "the robot moved");
        }
    }
}
