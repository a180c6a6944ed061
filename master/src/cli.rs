//! Command-line parsing (hand-written: a handful of options, no extra dependency).

use std::path::PathBuf;

use anyhow::{bail, Context, Result};

use crate::sets::SetRequest;

pub const USAGE: &str = "\
cosim-master: FMI 2.0 co-simulation master (Gauss-Seidel or Jacobi, fixed communication step)

USAGE:
    cosim-master --fmu PATH [--fmu PATH ...] --step H --stop T [--start T0]
                 [--algorithm gauss-seidel|jacobi] [--connections-start initial|zero]
                 [--set INSTANCE.VAR=VALUE ...]
                 --out CSV [--output-interval DT]
                 [--initial-values CSV] [--unpack-limit SIZE] [--quiet]

OPTIONS:
    --fmu PATH        FMI 2.0 co-simulation FMU (.fmu archive). Repeatable; the order is the
                      Gauss-Seidel stepping order. The instance name is the FMU's modelIdentifier.
    --step H          communication step size in s (> 0)
    --stop T          stop time in s (> start)
    --start T0        start time in s [default: 0]
    --algorithm A     gauss-seidel (default; also 'gs') or jacobi
    --connections-start C
                      initial (default): in initialization every connected input gets the
                      initial outputs of its source (as libcosim does); zero: no input is set
                      in initialization and every FMU's first fmi2DoStep sees 0 (0.0, false)
                      on each connected input (as fmpy.ssp does)
    --set I.V=VALUE   start value for variable V of instance I, set before
                      fmi2EnterInitializationMode; parsed as the declared type (Real, Integer,
                      Boolean: true/false/1/0). Repeatable; several I.V=VALUE may follow one --set.
    --out CSV         result file: time and every output and input of every FMU (I.V columns),
                      one row at T0 after initialization and one per communication step
    --output-interval DT
                      write a row every DT s instead (a whole multiple of H; the row at T is
                      always written); the loop still exchanges values every step, and the
                      other columns are only read from the FMUs at the rows written
    --initial-values CSV
                      also write every parameter, calculated parameter and --set variable as
                      the FMUs report it after initialization (columns variable, causality,
                      set = the --set value or empty, value)
    --unpack-limit SIZE
                      the most that everything extracted from one .fmu (modelDescription.xml,
                      this platform's binary, resources/) may inflate to, counted while
                      inflating whatever the archive declares; bytes, or with K, M or G
                      (KiB, MiB, GiB) [default: 256M]. An archive also extracts at most
                      10000 files. Beyond either it is refused (exit code 1)
    --quiet           do not print the connection list and the run summary
    -h, --help        print this help

CONNECTIONS:
    Every input of an FMU is connected to the output of the same name of another FMU (Real,
    Integer and Boolean; types must agree). Unmatched inputs keep their start values.

ALGORITHMS:
    gauss-seidel  for each FMU in --fmu order: set its inputs from the latest outputs of the
                  others, fmi2DoStep(t, h), read its outputs
    jacobi        set all inputs from the outputs at t, then step all FMUs
    Communication points are t_k = T0 + k*H (the last one is T); each step passes
    h = t_(k+1) - t_k.

ARCHIVES:
    A modelIdentifier must be one safe file name (1 to 128 of A-Z a-z 0-9 _ - ., starting with
    a letter, digit or _); resources/ entries must be relative paths without '.', '..' or empty
    components, and not symbolic links. An archive breaking a rule is refused (exit code 1)
    before any file is written. Files are extracted into a fresh directory under TMPDIR
    (default /tmp), deleted at exit.

ENVIRONMENT:
    COSIM_MASTER_CACHE  binary cache directory (a relative one is taken from the current
                      directory); 'off' or empty: no cache. Default: $XDG_CACHE_HOME/cosim-master,
                      or $HOME/.cache/cosim-master when XDG_CACHE_HOME is unset, empty or
                      relative; no cache without an absolute HOME. The directory is created with
                      mode 0700 and used only if it belongs to the user and nobody else can
                      write to it; an entry is used only if its SHA-256 still matches
                      (otherwise it is rewritten, with a warning). A cache that cannot be used
                      gives a warning and the binary is extracted as without one.

EXIT CODES:
    0 success   1 error (files, model description, instantiation, initialization)
    2 usage error   3 an FMU returned fmi2Discard from fmi2DoStep (result written up to the
    last completed communication point)   4 an FMU returned fmi2Error/fmi2Fatal while stepping
";

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    GaussSeidel,
    Jacobi,
}

impl std::str::FromStr for Algorithm {
    type Err = anyhow::Error;
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "gauss-seidel" | "gaussseidel" | "gauss_seidel" | "gs" => Ok(Algorithm::GaussSeidel),
            "jacobi" => Ok(Algorithm::Jacobi),
            _ => bail!("unknown algorithm '{s}' (use gauss-seidel or jacobi)"),
        }
    }
}

/// What connected inputs hold before the outputs of the first communication step exist.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ConnectionsStart {
    /// Initial outputs are passed on in initialization (libcosim's convention).
    #[default]
    Initial,
    /// Nothing is passed on in initialization; the first step of every FMU gets zeros
    /// (fmpy.ssp's convention: its connectors start at 0.0).
    Zero,
}

impl std::str::FromStr for ConnectionsStart {
    type Err = anyhow::Error;
    fn from_str(s: &str) -> Result<Self> {
        match s.to_ascii_lowercase().as_str() {
            "initial" => Ok(ConnectionsStart::Initial),
            "zero" => Ok(ConnectionsStart::Zero),
            _ => bail!("unknown --connections-start '{s}' (use initial or zero)"),
        }
    }
}

/// Parsed command line.
#[derive(Debug, Clone, PartialEq)]
pub struct Args {
    pub fmus: Vec<PathBuf>,
    pub step: f64,
    pub stop: f64,
    pub start: f64,
    pub algorithm: Algorithm,
    pub connections_start: ConnectionsStart,
    pub sets: Vec<SetRequest>,
    pub out: PathBuf,
    pub quiet: bool,
    /// Seconds between result rows (None: every communication step).
    pub output_interval: Option<f64>,
    /// Where to write the variables' values after initialization.
    pub initial_values: Option<PathBuf>,
    /// Bytes one archive may inflate to (`--unpack-limit`).
    pub unpack_limit: u64,
}

impl Args {
    /// Communication steps between result rows.
    pub fn output_every(&self) -> Result<u64> {
        output_every(self.output_interval, self.step)
    }
}

/// `--output-interval` as a number of steps: it must be a whole multiple of the step.
fn output_every(interval: Option<f64>, step: f64) -> Result<u64> {
    let Some(dt) = interval else {
        return Ok(1);
    };
    let ratio = dt / step;
    let m = ratio.round();
    if !(m >= 1.0 && (ratio - m).abs() <= 1e-9 * m && m < 1e12) {
        bail!("--output-interval ({dt}) must be a whole multiple of --step ({step})");
    }
    Ok(m as u64)
}

/// What the command line asks for.
#[derive(Debug, Clone, PartialEq)]
pub enum Command {
    Help,
    Run(Args),
}

fn parse_time(opt: &str, text: &str) -> Result<f64> {
    let v: f64 = text
        .trim()
        .parse()
        .with_context(|| format!("{opt}: '{text}' is not a number"))?;
    if !v.is_finite() {
        bail!("{opt}: '{text}' is not finite");
    }
    Ok(v)
}

/// Parse the arguments (without the program name).
pub fn parse<I, S>(args: I) -> Result<Command>
where
    I: IntoIterator<Item = S>,
    S: Into<String>,
{
    let args: Vec<String> = args.into_iter().map(Into::into).collect();
    let mut fmus = Vec::new();
    let mut step = None;
    let mut stop = None;
    let mut start = None;
    let mut algorithm = None;
    let mut connections_start = None;
    let mut sets = Vec::new();
    let mut out = None;
    let mut quiet = false;
    let mut output_interval = None;
    let mut initial_values = None;
    let mut unpack_limit = None;

    let mut i = 0;
    while i < args.len() {
        let raw = args[i].as_str();
        i += 1;
        // Accept both "--opt value" and "--opt=value".
        let (opt, inline) = match raw.split_once('=') {
            Some((o, v)) if o.starts_with("--") => (o, Some(v.to_owned())),
            _ => (raw, None),
        };
        // Options that take one or more values: the inline value (if any), then every following
        // argument that does not start with "--".
        let mut values = |min_one: bool| -> Result<Vec<String>> {
            let mut vals: Vec<String> = inline.iter().cloned().collect();
            while i < args.len() && !args[i].starts_with("--") {
                vals.push(args[i].clone());
                i += 1;
            }
            if min_one && vals.is_empty() {
                bail!("{opt} needs a value");
            }
            Ok(vals)
        };
        match opt {
            "-h" | "--help" => return Ok(Command::Help),
            "--quiet" | "-q" => {
                if inline.is_some() {
                    bail!("--quiet takes no value");
                }
                quiet = true;
            }
            "--fmu" => fmus.extend(values(true)?.into_iter().map(PathBuf::from)),
            "--set" => {
                for v in values(true)? {
                    sets.push(SetRequest::parse(&v)?);
                }
            }
            "--step"
            | "--stop"
            | "--start"
            | "--algorithm"
            | "--connections-start"
            | "--out"
            | "--output-interval"
            | "--initial-values"
            | "--unpack-limit" => {
                let v = values(true)?;
                if v.len() != 1 {
                    bail!("{opt} takes exactly one value, got {}", v.len());
                }
                let v = &v[0];
                let slot_was_set = match opt {
                    "--step" => step.replace(parse_time(opt, v)?).is_some(),
                    "--stop" => stop.replace(parse_time(opt, v)?).is_some(),
                    "--start" => start.replace(parse_time(opt, v)?).is_some(),
                    "--algorithm" => algorithm.replace(v.parse::<Algorithm>()?).is_some(),
                    "--connections-start" => connections_start
                        .replace(v.parse::<ConnectionsStart>()?)
                        .is_some(),
                    "--output-interval" => output_interval.replace(parse_time(opt, v)?).is_some(),
                    "--initial-values" => initial_values.replace(PathBuf::from(v)).is_some(),
                    "--unpack-limit" => unpack_limit
                        .replace(crate::fmu::parse_size(opt, v)?)
                        .is_some(),
                    _ => out.replace(PathBuf::from(v)).is_some(),
                };
                if slot_was_set {
                    bail!("{opt} given twice");
                }
            }
            _ => bail!("unknown argument '{raw}' (see --help)"),
        }
    }

    if fmus.is_empty() {
        bail!("at least one --fmu is required");
    }
    let step = step.context("--step is required")?;
    let stop = stop.context("--stop is required")?;
    let start = start.unwrap_or(0.0);
    let out = out.context("--out is required")?;
    if step <= 0.0 {
        bail!("--step must be > 0 (got {step})");
    }
    if stop <= start {
        bail!("--stop ({stop}) must be greater than --start ({start})");
    }
    output_every(output_interval, step)?;
    Ok(Command::Run(Args {
        fmus,
        step,
        stop,
        start,
        algorithm: algorithm.unwrap_or(Algorithm::GaussSeidel),
        connections_start: connections_start.unwrap_or_default(),
        sets,
        out,
        quiet,
        output_interval,
        initial_values,
        unpack_limit: unpack_limit.unwrap_or(crate::fmu::DEFAULT_UNPACK_LIMIT),
    }))
}

/// The communication grid: t_k = t0 + k*h for k < n, t_n = stop, computed from k (never
/// accumulated). If (stop - t0)/h is an integer up to rounding, n is that integer; otherwise the
/// last step is shorter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub t0: f64,
    pub h: f64,
    pub stop: f64,
    pub n: u64,
}

impl Grid {
    pub fn new(t0: f64, h: f64, stop: f64) -> Result<Grid> {
        if h.is_nan() || h <= 0.0 || stop.is_nan() || t0.is_nan() || stop <= t0 {
            bail!("invalid time grid: start {t0}, step {h}, stop {stop}");
        }
        let ratio = (stop - t0) / h;
        if ratio > 1e12 {
            bail!("too many communication steps ({ratio:e})");
        }
        let nearest = ratio.round();
        let n = if (ratio - nearest).abs() <= 1e-9 * nearest.max(1.0) {
            nearest
        } else {
            ratio.ceil()
        } as u64;
        Ok(Grid {
            t0,
            h,
            stop,
            n: n.max(1),
        })
    }

    /// Communication point k (0..=n).
    pub fn time(&self, k: u64) -> f64 {
        if k >= self.n {
            self.stop
        } else {
            self.t0 + k as f64 * self.h
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn output_interval_is_a_whole_number_of_steps() {
        assert_eq!(output_every(None, 0.001).unwrap(), 1);
        assert_eq!(output_every(Some(0.01), 0.001).unwrap(), 10);
        assert_eq!(output_every(Some(5.0), 0.001).unwrap(), 5000);
        for bad in [0.0015, 0.0005, -0.01, 0.0] {
            let e = output_every(Some(bad), 0.001).unwrap_err().to_string();
            assert!(
                e.contains("--output-interval") && e.contains("multiple"),
                "{e}"
            );
        }
    }

    #[test]
    fn connections_start_is_parsed_and_defaults_to_initial() {
        let run = |extra: &str| {
            let cmd = format!("--fmu a.fmu --step 0.1 --stop 1 --out r.csv {extra}");
            match parse(cmd.split_whitespace()).unwrap() {
                Command::Run(a) => a.connections_start,
                Command::Help => panic!("help"),
            }
        };
        assert_eq!(run(""), ConnectionsStart::Initial);
        assert_eq!(
            run("--connections-start initial"),
            ConnectionsStart::Initial
        );
        assert_eq!(run("--connections-start=zero"), ConnectionsStart::Zero);
        let e = parse(
            "--fmu a.fmu --step 0.1 --stop 1 --out r.csv --connections-start one"
                .split_whitespace(),
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("--connections-start 'one'"), "{e}");
    }

    #[test]
    fn grid_is_exact() {
        let g = Grid::new(0.0, 0.001, 5.0).unwrap();
        assert_eq!(g.n, 5000);
        assert_eq!(g.time(1234), 1234.0 * 0.001);
        assert_eq!(g.time(5000), 5.0);
        let g = Grid::new(0.0, 0.3, 1.0).unwrap();
        assert_eq!(g.n, 4);
        assert_eq!(g.time(3), 0.3 * 3.0);
        assert_eq!(g.time(4), 1.0);
        let g = Grid::new(1.0, 0.1, 2.0).unwrap();
        assert_eq!(g.n, 10);
    }
}
