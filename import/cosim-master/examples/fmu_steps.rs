//! fmi2DoStep in a plain loop, for scripts/bench.py: one FMU loaded with the master's importer,
//! `--set` values applied before initialization, then STEPS steps of H, REPEATS times (a fresh
//! instance each time). Prints the wall time per step of the fastest repeat.
//!
//!     fmu_steps FMU H STEPS REPEATS [INSTANCE.VAR=VALUE ...]

use std::time::Instant;

use anyhow::{bail, Context, Result};
use cosim_master::fmu::FmuSlave;
use cosim_master::sets::{resolve_sets, SetRequest};
use cosim_master::sim::Slave;
use cosim_master::variables::Value;

fn run_once(path: &std::path::Path, h: f64, steps: u64, sets: &[SetRequest]) -> Result<f64> {
    let mut fmu = FmuSlave::load(path)?;
    let starts = resolve_sets(std::slice::from_ref(&fmu.info), sets)?;
    let ok = |call: &str, st: cosim_master::status::Status| {
        if st.is_success() {
            Ok(())
        } else {
            bail!("{call} returned {st}")
        }
    };
    ok("fmi2SetupExperiment", fmu.setup_experiment(0.0, None))?;
    for s in &starts {
        let vr = [fmu.info.vars[s.var].vr];
        let st = match s.value {
            Value::Real(x) => fmu.set_real(&vr, &[x]),
            Value::Integer(x) => fmu.set_integer(&vr, &[x]),
            Value::Boolean(x) => fmu.set_boolean(&vr, &[x]),
        };
        ok("fmi2Set", st)?;
    }
    ok(
        "fmi2EnterInitializationMode",
        fmu.enter_initialization_mode(),
    )?;
    ok("fmi2ExitInitializationMode", fmu.exit_initialization_mode())?;
    let start = Instant::now();
    for k in 0..steps {
        ok("fmi2DoStep", fmu.do_step(k as f64 * h, h))?;
    }
    Ok(start.elapsed().as_secs_f64() / steps as f64)
}

fn main() -> Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.len() < 4 {
        bail!("usage: fmu_steps FMU H STEPS REPEATS [INSTANCE.VAR=VALUE ...]");
    }
    let path = std::path::PathBuf::from(&args[0]);
    let h: f64 = args[1].parse().context("H")?;
    let steps: u64 = args[2].parse().context("STEPS")?;
    let repeats: u32 = args[3].parse().context("REPEATS")?;
    let sets = args[4..]
        .iter()
        .map(|s| SetRequest::parse(s))
        .collect::<Result<Vec<_>>>()?;
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        best = best.min(run_once(&path, h, steps, &sets)?);
    }
    println!("seconds_per_step {best:e}");
    Ok(())
}
