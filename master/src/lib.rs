//! cosim-master: a small FMI 2.0 co-simulation master built on the `fmi` crate.
//!
//! * [`cli`]: command line and communication grid,
//! * [`variables`]: what the importer knows of each FMU's variables, typed values,
//! * [`connect`]: the connect-by-name rule, [`sets`]: `--set` resolution,
//! * [`sim`]: the Gauss-Seidel / Jacobi master loop over the [`sim::Slave`] trait,
//! * [`fmu`]: FMUs loaded with the `fmi` crate, implementing [`sim::Slave`] (all of the
//!   crate's `unsafe` code),
//! * [`csv`]: the result file, [`report`]: what the run prints and its exit code.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod cli;
pub mod connect;
pub mod csv;
pub mod fmu;
pub mod initial_values;
pub mod report;
pub mod sets;
pub mod sim;
pub mod status;
pub mod variables;

use std::fs::File;
use std::io::BufWriter;

use anyhow::{bail, Context, Result};

use crate::cli::{Args, Grid};
use crate::connect::describe_connections;
use crate::csv::CsvSink;
use crate::fmu::{FmuSlave, LoadOptions};
use crate::sim::Plan;
use crate::variables::FmuInfo;

pub use report::exit;

/// Run a parsed command line; returns the process exit code. Errors that abort before the
/// simulation starts are returned as `Err` (exit code 1).
pub fn run_args(args: &Args) -> Result<i32> {
    let grid = Grid::new(args.start, args.step, args.stop)?;
    let mut slaves = load_all(args)?;
    let fmus: Vec<FmuInfo> = slaves.iter().map(|s| s.info.clone()).collect();
    let wiring = connect::connect(&fmus)?;
    let starts = sets::resolve_sets(&fmus, &args.sets)?;
    if !args.quiet {
        print!("{}", describe_connections(&fmus, &wiring));
    } else {
        for w in &wiring.warnings {
            eprintln!("warning: {w}");
        }
    }
    warn_about_a_short_last_step(grid, &slaves);
    let plan = Plan {
        fmus: &fmus,
        connections: &wiring.connections,
        starts: &starts,
        algorithm: args.algorithm,
        grid,
        output_every: args.output_every()?,
    };
    let written = || format!("cannot write {}", args.out.display());
    let file =
        File::create(&args.out).with_context(|| format!("cannot create {}", args.out.display()))?;
    let mut csv = CsvSink::new(BufWriter::new(file), &plan.column_names()).with_context(written)?;
    let mut initialized = |slaves: &mut [FmuSlave]| match &args.initial_values {
        Some(path) => initial_values::write(
            &mut BufWriter::new(File::create(path)?),
            &fmus,
            &starts,
            slaves,
        )
        .map_err(|e| std::io::Error::other(format!("{}: {e}", path.display()))),
        None => Ok(()),
    };
    let outcome = sim::run_from(
        &plan,
        args.connections_start,
        &mut slaves,
        &mut csv,
        &mut initialized,
    )
    .with_context(written)?;
    csv.finish().with_context(written)?;
    let code = report::outcome(args, grid, &outcome);
    // After fmi2Error/fmi2Fatal only fmi2FreeInstance (or reset) is allowed.
    if !matches!(outcome, sim::Outcome::Failed { .. }) {
        for f in sim::terminate_all(&fmus, &mut slaves) {
            eprintln!("warning: {f}");
        }
    }
    Ok(code)
}

/// Load every `--fmu`, refusing a second FMU with the same instance name.
fn load_all(args: &Args) -> Result<Vec<FmuSlave>> {
    let mut slaves: Vec<FmuSlave> = Vec::with_capacity(args.fmus.len());
    let options = LoadOptions {
        unpack_limit: args.unpack_limit,
    };
    for path in &args.fmus {
        let s = FmuSlave::load_with(path, &options)?;
        if let Some(other) = slaves.iter().find(|o| o.info.instance == s.info.instance) {
            bail!(
                "{}: instance name {} is used twice (each FMU may appear once)",
                path.display(),
                other.info.instance
            );
        }
        if !args.quiet {
            println!(
                "loaded {} (model '{}', {} variables) from {}",
                s.info.instance,
                s.model_name,
                s.info.vars.len(),
                path.display()
            );
        }
        slaves.push(s);
    }
    Ok(slaves)
}

fn warn_about_a_short_last_step(grid: Grid, slaves: &[FmuSlave]) {
    let last_h = grid.time(grid.n) - grid.time(grid.n - 1);
    if (last_h - grid.h).abs() > 1e-12 * grid.h.max(1.0) {
        for s in slaves.iter().filter(|s| !s.can_handle_variable_step) {
            eprintln!(
                "warning: the last step ({last_h}) differs from --step and {} does not declare \
                 canHandleVariableCommunicationStepSize",
                s.info.instance
            );
        }
    }
}
