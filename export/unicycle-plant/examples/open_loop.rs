//! Open-loop run of the plant through its Rust API (no fmi2 function is called): the same
//! `PlantFmu` the FMU wraps, initialized and stepped communication step by communication step
//! exactly as a master drives fmi2DoStep (t += h after every step), with constant inputs.
//!
//! ```text
//! cargo run --release -p unicycle-plant --example open_loop -- \
//!     --actuation 1|2 --equations 1|2 --t-end 0.3 --h 0.001 \
//!     --beta0 0.05 --xi0 -0.04 --theta-dot0 0.5 --u1 2 --u2 -1 --d-amplitude 0 --d-omega 0
//! ```
//!
//! `--u1`, `--u2` are (T_theta, T_psi) in N m with `--actuation 1` and (v1, v2) in V with
//! `--actuation 2`. Further options: `--theta0 --psi0 --psi-dot0 --beta-dot0 --xi-dot0`,
//! `--d1 --d2` (disturbance inputs), `--rtol --atol --h-max --fall-angle`; anything not given keeps
//! the FMU's start value. Prints CSV on stdout:
//! `time,theta,psi,beta,xi,theta_dot,psi_dot,beta_dot,xi_dot`, one row at the start time and one
//! after every step, every number in Rust's shortest round-trip form. If the plant discards a
//! step (the robot fell, ...) the rows so far are printed, the reason goes to stderr and the exit
//! code is 2.

use fmi_export::{CoSimulation, Logger, StepOutcome};
use unicycle_plant::PlantFmu;

const USAGE: &str = "usage: open_loop [--actuation 1|2] [--equations 1|2] [--t-end S] [--h S] \
[--theta0 X] [--psi0 X] [--beta0 X] [--xi0 X] [--theta-dot0 X] [--psi-dot0 X] [--beta-dot0 X] \
[--xi-dot0 X] [--u1 X] [--u2 X] [--d1 X] [--d2 X] [--d-amplitude X] [--d-omega X] [--rtol X] \
[--atol X] [--h-max X] [--fall-angle X]";

struct Options {
    plant: PlantFmu,
    u1: f64,
    u2: f64,
    t_end: f64,
    h: f64,
}

fn parse() -> Result<Options, String> {
    let mut p = PlantFmu::default();
    let (mut u1, mut u2, mut t_end, mut h) = (0.0, 0.0, 0.3, 1e-3);
    let mut args = std::env::args().skip(1);
    while let Some(flag) = args.next() {
        if flag == "--help" || flag == "-h" {
            println!("{USAGE}");
            std::process::exit(0);
        }
        let value = args
            .next()
            .ok_or_else(|| format!("{flag} needs a value\n{USAGE}"))?;
        let real = || {
            value
                .parse::<f64>()
                .map_err(|e| format!("{flag} {value}: {e}"))
        };
        let int = || {
            value
                .parse::<i32>()
                .map_err(|e| format!("{flag} {value}: {e}"))
        };
        match flag.as_str() {
            "--actuation" => p.actuation = int()?,
            "--equations" => p.equations = int()?,
            "--t-end" => t_end = real()?,
            "--h" => h = real()?,
            "--theta0" => p.x.theta = real()?,
            "--psi0" => p.x.psi = real()?,
            "--beta0" => p.x.beta = real()?,
            "--xi0" => p.x.xi = real()?,
            "--theta-dot0" => p.x.theta_dot = real()?,
            "--psi-dot0" => p.x.psi_dot = real()?,
            "--beta-dot0" => p.x.beta_dot = real()?,
            "--xi-dot0" => p.x.xi_dot = real()?,
            "--u1" => u1 = real()?,
            "--u2" => u2 = real()?,
            "--d1" => p.inputs.d1 = real()?,
            "--d2" => p.inputs.d2 = real()?,
            "--d-amplitude" => p.d_amplitude = real()?,
            "--d-omega" => p.d_omega = real()?,
            "--rtol" => p.integrator.config.rtol = real()?,
            "--atol" => p.integrator.config.atol = real()?,
            "--h-max" => {
                p.use_h_max = true;
                p.h_max = real()?;
            }
            "--fall-angle" => p.fall_angle = real()?,
            _ => return Err(format!("unknown option {flag}\n{USAGE}")),
        }
    }
    if !(1..=2).contains(&p.actuation) || !(1..=2).contains(&p.equations) {
        return Err(format!(
            "--actuation and --equations must be 1 or 2\n{USAGE}"
        ));
    }
    if !(h.is_finite() && h > 0.0 && t_end.is_finite() && t_end >= 0.0) {
        return Err("--h must be > 0 and --t-end >= 0".into());
    }
    if p.actuation == 1 {
        p.inputs.T_theta = u1;
        p.inputs.T_psi = u2;
    } else {
        p.inputs.v1 = u1;
        p.inputs.v2 = u2;
    }
    Ok(Options {
        plant: p,
        u1,
        u2,
        t_end,
        h,
    })
}

fn row(t: f64, p: &PlantFmu) -> String {
    let x = &p.x;
    let values = [
        t,
        x.theta,
        x.psi,
        x.beta,
        x.xi,
        x.theta_dot,
        x.psi_dot,
        x.beta_dot,
        x.xi_dot,
    ];
    values
        .iter()
        .map(|v| format!("{v:e}"))
        .collect::<Vec<_>>()
        .join(",")
}

fn run() -> Result<(), String> {
    let Options {
        mut plant,
        u1,
        u2,
        t_end,
        h,
    } = parse()?;
    let log = Logger::silent();
    let steps = (t_end / h).round() as u64;
    eprintln!(
        "open_loop: actuation {}, equations {}, u = ({u1}, {u2}), {steps} steps of {h} s",
        plant.actuation, plant.equations
    );
    // fmi2SetupExperiment(start 0) .. fmi2ExitInitializationMode.
    let mut t = 0.0_f64;
    plant
        .initialize(t, &log)
        .map_err(|e| format!("initialization failed: {e}"))?;
    let mut out = String::from("time,theta,psi,beta,xi,theta_dot,psi_dot,beta_dot,xi_dot\n");
    out.push_str(&row(t, &plant));
    out.push('\n');
    let mut failure = None;
    for _ in 0..steps {
        match plant.do_step(t, h, &log) {
            Ok(StepOutcome::Completed) => {}
            Ok(StepOutcome::Discarded { reached, reason }) => {
                failure = Some(format!(
                    "step at t = {t} discarded (reached {reached}): {reason}"
                ));
                break;
            }
            Err(e) => {
                failure = Some(format!("step at t = {t} failed: {e}"));
                break;
            }
        }
        // The master's accumulation of the communication point.
        t += h;
        out.push_str(&row(t, &plant));
        out.push('\n');
    }
    print!("{out}");
    if let Some(reason) = failure {
        eprintln!("open_loop: {reason}");
        std::process::exit(2);
    }
    Ok(())
}

fn main() {
    if let Err(e) = run() {
        eprintln!("open_loop: {e}");
        std::process::exit(1);
    }
}
