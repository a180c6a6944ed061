//! "A communication step allocates nothing": the master loop over real FMUs (the C fixtures,
//! loaded through the `fmi` crate) writing a CSV row every step, counted by a global allocator.
//! The allocations of a 1000-step run must equal those of a 10-step run, for FMI 2.0, FMI 3.0
//! and mixed systems.

mod common;

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use cosim_master::cli::{Algorithm, Grid};
use cosim_master::connect::connect;
use cosim_master::csv::CsvSink;
use cosim_master::fmu::FmuSlave;
use cosim_master::sets::{resolve_sets, SetRequest};
use cosim_master::sim::{run, Outcome, Plan};
use cosim_master::variables::FmuInfo;

struct Counting;

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
    static ALLOCATIONS: Cell<u64> = const { Cell::new(0) };
}

// SAFETY: forwards to the system allocator; the counters are const-initialized thread-locals
// (no allocation of their own).
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.with(Cell::get) {
            ALLOCATIONS.with(|a| a.set(a.get() + 1));
        }
        // SAFETY: the caller's contract is passed on unchanged.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: the caller's contract is passed on unchanged.
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// Allocations made inside `sim::run` for a run of `steps` steps of the fixtures `fmus` (Gain +
/// Plant, in FMI 2.0 or FMI 3.0).
fn allocations(fmus: (&str, &str), steps: u32, algorithm: Algorithm, output_every: u64) -> u64 {
    let (gain, plant) = (common::fixture_fmu(fmus.0), common::fixture_fmu(fmus.1));
    let mut slaves = vec![
        FmuSlave::load(&gain).unwrap(),
        FmuSlave::load(&plant).unwrap(),
    ];
    let fmus: Vec<FmuInfo> = slaves.iter().map(|s| s.info.clone()).collect();
    let wiring = connect(&fmus).unwrap();
    assert!(!wiring.connections.is_empty());
    let starts = resolve_sets(&fmus, &[SetRequest::parse("Plant.x=0.5").unwrap()]).unwrap();
    let plan = Plan {
        fmus: &fmus,
        connections: &wiring.connections,
        starts: &starts,
        algorithm,
        grid: Grid::new(0.0, 0.01, 0.01 * steps as f64).unwrap(),
        output_every,
    };
    let mut csv = CsvSink::new(std::io::sink(), &plan.column_names()).unwrap();
    COUNTING.with(|c| c.set(true));
    let outcome = run(&plan, &mut slaves, &mut csv).unwrap();
    COUNTING.with(|c| c.set(false));
    assert!(matches!(outcome, Outcome::Completed { .. }), "{outcome:?}");
    ALLOCATIONS.with(|a| a.replace(0))
}

#[test]
fn the_stepping_loop_allocates_nothing() {
    let systems = [("Gain", "Plant"), ("Gain3", "Plant3"), ("Gain", "Plant3")];
    for fmus in systems {
        for (algorithm, every) in [
            (Algorithm::GaussSeidel, 1),
            (Algorithm::Jacobi, 1),
            (Algorithm::GaussSeidel, 7),
        ] {
            let short = allocations(fmus, 10, algorithm, every);
            let long = allocations(fmus, 1000, algorithm, every);
            println!("{fmus:?} {algorithm:?}, a row every {every} steps: {short} allocations for 10 steps, {long} for 1000");
            assert_eq!(
                short, long,
                "{fmus:?} {algorithm:?}: the stepping loop allocates"
            );
        }
    }
}
