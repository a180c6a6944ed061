//! What a finished run prints, and its exit code.

use crate::cli::{Algorithm, Args, Grid};
use crate::sim::Outcome;

/// Process exit codes.
pub mod exit {
    pub const OK: i32 = 0;
    pub const ERROR: i32 = 1;
    pub const USAGE: i32 = 2;
    pub const DISCARD: i32 = 3;
    pub const FMU_ERROR: i32 = 4;
}

fn or_not_available<T: ToString>(x: Option<T>) -> String {
    x.map_or("(not available)".to_owned(), |x| x.to_string())
}

/// Print the outcome (the summary only without `--quiet`, problems always) and return the
/// exit code.
pub fn outcome(args: &Args, grid: Grid, outcome: &Outcome) -> i32 {
    let out = args.out.display();
    match outcome {
        Outcome::Completed { steps, time } => {
            if !args.quiet {
                let algorithm = match args.algorithm {
                    Algorithm::GaussSeidel => "Gauss-Seidel",
                    Algorithm::Jacobi => "Jacobi",
                };
                println!(
                    "completed {steps} {algorithm} steps of {} s to t = {time}; wrote {out}",
                    grid.h
                );
            }
            exit::OK
        }
        Outcome::Discarded {
            instance,
            t,
            h,
            steps,
            fmi_version: v,
            last_successful_time,
            terminated,
        } => {
            eprintln!(
                "{instance}: fmi{v}DoStep(t = {t}, h = {h}) returned fmi{v}Discard; last \
                 successful time = {}; terminated = {}",
                or_not_available(*last_successful_time),
                or_not_available(*terminated),
            );
            let upto = match args.output_interval {
                Some(_) => "its last output point before t = ",
                None => "t = ",
            };
            eprintln!(
                "run stopped after {steps} completed steps; {out} holds the results up to {upto}{t}"
            );
            exit::DISCARD
        }
        Outcome::Failed {
            failure,
            during_step,
        } => {
            eprintln!("error: {failure}");
            if *during_step {
                eprintln!("{out} holds the results up to the last completed communication point");
                exit::FMU_ERROR
            } else {
                exit::ERROR
            }
        }
    }
}
