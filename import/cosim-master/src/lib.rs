//! cosim-master: a small FMI 2.0 and FMI 3.0 co-simulation master built on the `fmi` crate.
//!
//! * [`cli`]: command line and communication grid, [`paths`]: outputs that would overwrite an
//!   input,
//! * [`variables`]: what the importer knows of each FMU's variables, typed values,
//! * [`connect`]: the connect-by-name rule, [`sets`]: `--set` resolution,
//! * [`ssp`]: `--ssp FILE`, a system file's components, connections, bindings and grid,
//! * [`sim`]: the Gauss-Seidel / Jacobi master loop over the [`sim::Slave`] trait,
//! * [`fmu`]: FMUs of either version loaded with the `fmi` crate, implementing [`sim::Slave`]
//!   (all of the crate's `unsafe` code),
//! * [`limits`]: how much one archive may unpack (`--unpack-limit`),
//! * [`csv`]: the result file, [`report`]: what the run prints and its exit code.
#![deny(unsafe_op_in_unsafe_fn)]

pub mod cli;
pub mod connect;
pub mod csv;
pub mod fmu;
pub mod initial_values;
pub mod limits;
pub mod paths;
pub mod report;
pub mod sets;
pub mod sim;
pub mod ssp;
pub mod status;
pub mod variables;

use std::fs::File;
use std::io::BufWriter;

use anyhow::{bail, Context, Result};

use crate::cli::{Args, Grid, SspArgs};
use crate::connect::{describe_connections, Wiring};
use crate::csv::CsvSink;
use crate::fmu::{FmuSlave, LoadOptions};
use crate::sets::StartValue;
use crate::sim::Plan;
use crate::variables::FmuInfo;

pub use report::exit;

/// Run a parsed command line; returns the process exit code. Errors that abort before the
/// simulation starts are returned as `Err` (exit code 1).
pub fn run_args(args: &Args) -> Result<i32> {
    if let Some(given) = &args.ssp {
        return run_ssp(args, given);
    }
    let grid = Grid::new(args.start, args.step, args.stop)?;
    let slaves = load_all(args)?;
    let fmus: Vec<FmuInfo> = slaves.iter().map(|s| s.info.clone()).collect();
    let wiring = connect::connect(&fmus)?;
    let starts = sets::resolve_sets(&fmus, &args.sets)?;
    run(args, grid, slaves, &fmus, &wiring, &starts)
}

/// `--ssp`: the system, its bindings, then `--set`; the grid from the command line or the file.
fn run_ssp(args: &Args, given: &SspArgs) -> Result<i32> {
    let options = LoadOptions {
        unpack_limit: args.unpack_limit,
    };
    let system = ssp::load(&given.file, &given.parameter_sets, args.quiet, &options)?;
    let file = &given.file;
    let start = given.grid.start.or(system.experiment.start).unwrap_or(0.0);
    let stop = ssp::grid_value(
        given.grid.stop,
        system.experiment.stop,
        "--stop",
        "stopTime",
        file,
    )?;
    let step = ssp::grid_value(
        given.grid.step,
        system.experiment.step,
        "--step",
        "step size (OSP FixedStepAlgorithm baseStepSize)",
        file,
    )?;
    cli::check_grid(step, stop, start, args.output_interval)
        .with_context(|| format!("{} (with the file's grid)", file.display()))?;
    let args = Args {
        start,
        step,
        stop,
        ..args.clone()
    };
    let grid = Grid::new(start, step, stop)?;
    let mut starts = system.starts.clone();
    starts.extend(sets::resolve_sets(&system.fmus, &args.sets)?);
    let wiring = Wiring {
        connections: system.connections.clone(),
        warnings: Vec::new(),
    };
    let fmus = system.fmus.clone();
    let (slaves, _dir) = system.into_slaves();
    run(&args, grid, slaves, &fmus, &wiring, &starts)
}

/// Run loaded FMUs over `grid`: the part of a run shared by `--fmu` and `--ssp`.
fn run(
    args: &Args,
    grid: Grid,
    mut slaves: Vec<FmuSlave>,
    fmus: &[FmuInfo],
    wiring: &Wiring,
    starts: &[StartValue],
) -> Result<i32> {
    if !args.quiet {
        print!("{}", describe_connections(fmus, wiring));
    } else {
        for w in &wiring.warnings {
            eprintln!("warning: {w}");
        }
    }
    warn_about_a_short_last_step(grid, &slaves);
    let plan = Plan {
        fmus,
        connections: &wiring.connections,
        starts,
        algorithm: args.algorithm,
        grid,
        output_every: args.output_every()?,
    };
    // Both outputs are created before initialization, --initial-values first: a bad path of it
    // then leaves --out untouched, and each error names its own file.
    let mut initial = match &args.initial_values {
        Some(path) => Some((path, BufWriter::new(create(path)?))),
        None => None,
    };
    let written = || format!("cannot write {}", args.out.display());
    let file = create(&args.out)?;
    let mut csv = CsvSink::new(BufWriter::new(file), &plan.column_names()).with_context(written)?;
    // run_from returns the errors of the sink and of this callback alike: this one is kept aside.
    let mut initial_failed = None;
    let mut initialized = |slaves: &mut [FmuSlave]| match &mut initial {
        Some((path, out)) => initial_values::write(out, fmus, starts, slaves).map_err(|e| {
            let message = format!("cannot write {}: {e}", path.display());
            initial_failed = Some(message.clone());
            std::io::Error::other(message)
        }),
        None => Ok(()),
    };
    let outcome = sim::run_from(
        &plan,
        args.connections_start,
        &mut slaves,
        &mut csv,
        &mut initialized,
    );
    if let Some(message) = initial_failed {
        bail!("{message}");
    }
    let outcome = outcome.with_context(written)?;
    csv.finish().with_context(written)?;
    let code = report::outcome(args, grid, &outcome);
    // After fmi2Error/fmi2Fatal only fmi2FreeInstance (or reset) is allowed.
    if !matches!(outcome, sim::Outcome::Failed { .. }) {
        for f in sim::terminate_all(fmus, &mut slaves) {
            eprintln!("warning: {f}");
        }
    }
    Ok(code)
}

fn create(path: &std::path::Path) -> Result<File> {
    File::create(path).with_context(|| format!("cannot create {}", path.display()))
}

/// Load every `--fmu`, refusing a second FMU with the same instance name.
fn load_all(args: &Args) -> Result<Vec<FmuSlave>> {
    let mut slaves: Vec<FmuSlave> = Vec::with_capacity(args.fmus.len());
    let options = LoadOptions {
        unpack_limit: args.unpack_limit,
    };
    for path in &args.fmus {
        let s = FmuSlave::load_with(path, None, &options)?;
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
