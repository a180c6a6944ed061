//! cosim-master: a small FMI 2.0 co-simulation master built on the `fmi` crate.
//!
//! * [`cli`]: command line and communication grid,
//! * [`model`]: variables, the connect-by-name rule, `--set` resolution,
//! * [`sim`]: the Gauss-Seidel / Jacobi master loop over the [`sim::Slave`] trait,
//! * [`fmu`]: FMUs loaded with the `fmi` crate, implementing [`sim::Slave`].

pub mod cli;
pub mod fmu;
pub mod model;
pub mod sim;

use std::fs::File;
use std::io::{BufWriter, Write};

use anyhow::{bail, Context, Result};

use crate::cli::{Algorithm, Args, Grid};
use crate::fmu::FmuSlave;
use crate::model::{FmuInfo, Value};
use crate::sim::{Outcome, Plan};

/// Process exit codes.
pub mod exit {
    pub const OK: i32 = 0;
    pub const ERROR: i32 = 1;
    pub const USAGE: i32 = 2;
    pub const DISCARD: i32 = 3;
    pub const FMU_ERROR: i32 = 4;
}

/// CSV writer for result rows.
pub struct CsvSink<W: Write> {
    out: W,
    line: String,
}

impl<W: Write> CsvSink<W> {
    pub fn new(mut out: W, columns: &[String]) -> std::io::Result<Self> {
        writeln!(out, "time,{}", columns.join(","))?;
        Ok(Self {
            out,
            line: String::new(),
        })
    }

    pub fn finish(mut self) -> std::io::Result<W> {
        self.out.flush()?;
        Ok(self.out)
    }
}

impl<W: Write> sim::RowSink for CsvSink<W> {
    fn row(&mut self, time: f64, values: &[Value]) -> std::io::Result<()> {
        use std::fmt::Write as _;
        self.line.clear();
        let _ = write!(self.line, "{}", Value::Real(time));
        for v in values {
            let _ = write!(self.line, ",{v}");
        }
        self.line.push('\n');
        self.out.write_all(self.line.as_bytes())
    }
}

/// Print the connection list.
pub fn describe_connections(fmus: &[FmuInfo], wiring: &model::Wiring) -> String {
    let mut s = String::new();
    if wiring.connections.is_empty() {
        s.push_str("connections: none\n");
    } else {
        s.push_str(&format!("connections ({}):\n", wiring.connections.len()));
    }
    for c in &wiring.connections {
        s.push_str(&format!(
            "  {}.{} -> {}.{} ({})\n",
            fmus[c.from_fmu].instance,
            fmus[c.from_fmu].vars[c.from_var].name,
            fmus[c.to_fmu].instance,
            fmus[c.to_fmu].vars[c.to_var].name,
            c.ty
        ));
    }
    for w in &wiring.warnings {
        s.push_str(&format!("  warning: {w}\n"));
    }
    s
}

/// Run a parsed command line; returns the process exit code. Errors that abort before the
/// simulation starts are returned as `Err` (exit code 1).
pub fn run_args(args: &Args) -> Result<i32> {
    let grid = Grid::new(args.start, args.step, args.stop)?;

    let mut slaves = Vec::with_capacity(args.fmus.len());
    for path in &args.fmus {
        let s = FmuSlave::load(path)?;
        if let Some(other) = slaves
            .iter()
            .find(|o: &&FmuSlave| o.info.instance == s.info.instance)
        {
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
    let fmus: Vec<FmuInfo> = slaves.iter().map(|s| s.info.clone()).collect();
    let wiring = model::connect(&fmus)?;
    let starts = model::resolve_sets(&fmus, &args.sets)?;
    if !args.quiet {
        print!("{}", describe_connections(&fmus, &wiring));
    } else {
        for w in &wiring.warnings {
            eprintln!("warning: {w}");
        }
    }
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

    let plan = Plan {
        fmus: &fmus,
        connections: &wiring.connections,
        starts: &starts,
        algorithm: args.algorithm,
        grid,
    };
    let file =
        File::create(&args.out).with_context(|| format!("cannot create {}", args.out.display()))?;
    let mut csv = CsvSink::new(BufWriter::new(file), &plan.column_names())
        .with_context(|| format!("cannot write {}", args.out.display()))?;
    let outcome = sim::run(&plan, &mut slaves, &mut csv)
        .with_context(|| format!("cannot write {}", args.out.display()))?;
    csv.finish()
        .with_context(|| format!("cannot write {}", args.out.display()))?;

    let code = match &outcome {
        Outcome::Completed { steps, time } => {
            if !args.quiet {
                println!(
                    "completed {steps} {} steps of {} s to t = {time}; wrote {}",
                    match args.algorithm {
                        Algorithm::GaussSeidel => "Gauss-Seidel",
                        Algorithm::Jacobi => "Jacobi",
                    },
                    grid.h,
                    args.out.display()
                );
            }
            exit::OK
        }
        Outcome::Discarded {
            instance,
            t,
            h,
            steps,
            last_successful_time,
            terminated,
        } => {
            eprintln!(
                "{instance}: fmi2DoStep(t = {t}, h = {h}) returned fmi2Discard; last successful \
                 time = {}; terminated = {}",
                last_successful_time.map_or("(not available)".to_owned(), |x| x.to_string()),
                terminated.map_or("(not available)".to_owned(), |x| x.to_string()),
            );
            eprintln!(
                "run stopped after {steps} completed steps; {} holds the results up to t = {t}",
                args.out.display()
            );
            exit::DISCARD
        }
        Outcome::Failed {
            failure,
            during_step,
        } => {
            eprintln!("error: {failure}");
            if *during_step {
                eprintln!(
                    "{} holds the results up to the last completed communication point",
                    args.out.display()
                );
                exit::FMU_ERROR
            } else {
                exit::ERROR
            }
        }
    };
    // After fmi2Error/fmi2Fatal only fmi2FreeInstance (or reset) is allowed.
    if !matches!(outcome, Outcome::Failed { .. }) {
        for f in sim::terminate_all(&fmus, &mut slaves) {
            eprintln!("warning: {f}");
        }
    }
    drop(slaves);
    Ok(code)
}
