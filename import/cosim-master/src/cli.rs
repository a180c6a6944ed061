//! Command-line parsing (hand-written: a handful of options, no extra dependency).

use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};

use crate::paths;
use crate::sets::SetRequest;

mod usage;

pub use usage::USAGE;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Algorithm {
    GaussSeidel,
    Jacobi,
}

/// The spellings of `--algorithm` (any case).
const ALGORITHMS: &[(&str, Algorithm)] = &[
    ("gauss-seidel", Algorithm::GaussSeidel),
    ("gaussseidel", Algorithm::GaussSeidel),
    ("gauss_seidel", Algorithm::GaussSeidel),
    ("gs", Algorithm::GaussSeidel),
    ("jacobi", Algorithm::Jacobi),
];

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

/// The spellings of `--connections-start` (any case).
const CONNECTIONS_STARTS: &[(&str, ConnectionsStart)] = &[
    ("initial", ConnectionsStart::Initial),
    ("zero", ConnectionsStart::Zero),
];

/// The value spelt `s` (in any case) in `names`, or an error naming `what`, `s` and the choices.
fn choose<T: Copy>(s: &str, what: &str, choices: &str, names: &[(&str, T)]) -> Result<T> {
    let lower = s.to_ascii_lowercase();
    match names.iter().find(|(name, _)| *name == lower) {
        Some(&(_, value)) => Ok(value),
        None => bail!("unknown {what} '{s}' (use {choices})"),
    }
}

/// `--ssp FILE`, its parameter sets and the grid options given on the command line (what is
/// not given comes from the file).
#[derive(Debug, Clone, PartialEq)]
pub struct SspArgs {
    pub file: PathBuf,
    pub parameter_sets: Vec<String>,
    pub grid: GivenGrid,
}

/// The time grid as far as it is given: by `--start`, `--step` and `--stop`, or by an .ssd's
/// DefaultExperiment (the step from the OSP FixedStepAlgorithm's baseStepSize).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct GivenGrid {
    pub start: Option<f64>,
    pub step: Option<f64>,
    pub stop: Option<f64>,
}

/// Parsed command line.
#[derive(Debug, Clone, PartialEq)]
pub struct Args {
    pub fmus: Vec<PathBuf>,
    /// With `--ssp`, `start`, `step` and `stop` are NaN until [`crate::run_args`] fills them
    /// in from the command line or the file.
    pub ssp: Option<Box<SspArgs>>,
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
    if dt <= 0.0 {
        bail!("--output-interval must be > 0 (got {dt})");
    }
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

/// The options that may be given once, as given.
#[derive(Default)]
struct GivenOnce {
    grid: GivenGrid,
    algorithm: Option<Algorithm>,
    connections_start: Option<ConnectionsStart>,
    out: Option<PathBuf>,
    output_interval: Option<f64>,
    initial_values: Option<PathBuf>,
    ssp: Option<PathBuf>,
    unpack_limit: Option<u64>,
}

/// Parse the arguments (without the program name) and check them: the time grid, and that no
/// output file is an input FMU or the other output (the only look at the file system).
pub fn parse<I, S>(args: I) -> Result<Command>
where
    I: IntoIterator<Item = S>,
    S: Into<String>,
{
    let args: Vec<String> = args.into_iter().map(Into::into).collect();
    let mut fmus = Vec::new();
    let mut once = GivenOnce::default();
    let mut sets = Vec::new();
    let mut quiet = false;
    let mut parameter_sets = Vec::new();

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
            "--parameter-set" => parameter_sets.extend(values(true)?),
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
            | "--ssp"
            | "--unpack-limit" => {
                let v = values(true)?;
                if v.len() != 1 {
                    bail!("{opt} takes exactly one value, got {}", v.len());
                }
                let v = &v[0];
                let slot_was_set = match opt {
                    "--step" => once.grid.step.replace(parse_time(opt, v)?).is_some(),
                    "--stop" => once.grid.stop.replace(parse_time(opt, v)?).is_some(),
                    "--start" => once.grid.start.replace(parse_time(opt, v)?).is_some(),
                    "--algorithm" => {
                        let choice = choose(v, "algorithm", "gauss-seidel or jacobi", ALGORITHMS)?;
                        once.algorithm.replace(choice).is_some()
                    }
                    "--connections-start" => {
                        let choice = choose(v, opt, "initial or zero", CONNECTIONS_STARTS)?;
                        once.connections_start.replace(choice).is_some()
                    }
                    "--output-interval" => {
                        once.output_interval.replace(parse_time(opt, v)?).is_some()
                    }
                    "--initial-values" => once.initial_values.replace(PathBuf::from(v)).is_some(),
                    "--ssp" => once.ssp.replace(PathBuf::from(v)).is_some(),
                    "--unpack-limit" => once
                        .unpack_limit
                        .replace(crate::limits::parse_size(opt, v)?)
                        .is_some(),
                    _ => once.out.replace(PathBuf::from(v)).is_some(),
                };
                if slot_was_set {
                    bail!("{opt} given twice");
                }
            }
            _ => bail!("unknown argument '{raw}' (see --help)"),
        }
    }

    let GivenOnce {
        grid,
        algorithm,
        connections_start,
        out,
        output_interval,
        initial_values,
        ssp,
        unpack_limit,
    } = once;
    let (ssp, step, stop, start) = match ssp {
        Some(file) => {
            if !fmus.is_empty() {
                bail!("--ssp and --fmu exclude each other (the .ssp holds its FMUs)");
            }
            let given = SspArgs {
                file,
                parameter_sets,
                grid,
            };
            (Some(Box::new(given)), f64::NAN, f64::NAN, f64::NAN)
        }
        None => {
            if !parameter_sets.is_empty() {
                bail!("--parameter-set needs --ssp");
            }
            if fmus.is_empty() {
                bail!("at least one --fmu (or --ssp) is required");
            }
            let step = grid.step.context("--step is required")?;
            let stop = grid.stop.context("--stop is required")?;
            let start = grid.start.unwrap_or(0.0);
            (None, step, stop, start)
        }
    };
    let out = out.context("--out is required")?;
    if ssp.is_none() {
        check_grid(step, stop, start, output_interval)?;
    }
    let inputs: Vec<(&str, &Path)> = fmus
        .iter()
        .map(|f| ("--fmu", f.as_path()))
        .chain(ssp.as_ref().map(|s| ("--ssp", s.file.as_path())))
        .collect();
    paths::check_outputs(&inputs, &out, initial_values.as_deref())?;
    // libcosim's fixed-step algorithm, which the SSP files here target, is Jacobi.
    let default_algorithm = match ssp {
        Some(_) => Algorithm::Jacobi,
        None => Algorithm::GaussSeidel,
    };
    Ok(Command::Run(Args {
        fmus,
        ssp,
        step,
        stop,
        start,
        algorithm: algorithm.unwrap_or(default_algorithm),
        connections_start: connections_start.unwrap_or_default(),
        sets,
        out,
        quiet,
        output_interval,
        initial_values,
        unpack_limit: unpack_limit.unwrap_or(crate::limits::DEFAULT_UNPACK_LIMIT),
    }))
}

/// Most communication steps a run may have: about 12 days at 1 µs a step.
pub const MAX_STEPS: f64 = 1e12;

/// Most points checked one by one when the rounding bound of [`Grid::check_advances`] does not
/// prove them distinct (a few milliseconds).
const MAX_POINTS_SCANNED: u64 = 1_000_000;

/// The rules on the grid options (also for the values an .ssp gives): a grid whose points
/// advance ([`Grid::new`]) and an output interval that is a whole number of steps.
pub fn check_grid(step: f64, stop: f64, start: f64, output_interval: Option<f64>) -> Result<()> {
    if step <= 0.0 {
        bail!("--step must be > 0 (got {step})");
    }
    if stop <= start {
        bail!("--stop ({stop}) must be greater than --start ({start})");
    }
    Grid::new(start, step, stop)?;
    output_every(output_interval, step).map(|_| ())
}

/// The communication grid: t_k = t0 + k*h for k < n, t_n = stop, computed from k (never
/// accumulated). If (stop - t0)/h is an integer up to rounding, n is that integer; otherwise the
/// last step is shorter. Every point is later than the one before.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    pub t0: f64,
    pub h: f64,
    pub stop: f64,
    pub n: u64,
}

impl Grid {
    pub fn new(t0: f64, h: f64, stop: f64) -> Result<Grid> {
        if !(t0.is_finite() && h.is_finite() && stop.is_finite()) || h <= 0.0 || stop <= t0 {
            bail!("invalid time grid: start {t0}, step {h}, stop {stop}");
        }
        let ratio = (stop - t0) / h;
        if ratio > MAX_STEPS {
            bail!(
                "too many communication steps: (--stop - --start) / --step = ({stop} - {t0}) / \
                 {h} = {ratio:e}, more than {MAX_STEPS:e}"
            );
        }
        let nearest = ratio.round();
        let n = if (ratio - nearest).abs() <= 1e-9 * nearest.max(1.0) {
            nearest
        } else {
            ratio.ceil()
        } as u64;
        let grid = Grid {
            t0,
            h,
            stop,
            n: n.max(1),
        };
        grid.check_advances()?;
        Ok(grid)
    }

    /// Communication point k (0..=n).
    pub fn time(&self, k: u64) -> f64 {
        if k >= self.n {
            self.stop
        } else {
            self.t0 + k as f64 * self.h
        }
    }

    /// Refuse a grid with two equal consecutive points (then fmi2DoStep would get h = 0): where
    /// |t| is large against h, t0 + k*h rounds to the same float for several k.
    fn check_advances(&self) -> Result<()> {
        let (t0, h, stop, n) = (self.t0, self.h, self.stop, self.n);
        // The last point is `stop` itself, not t0 + n*h: always checked.
        let scanned = if self.rounding_keeps_points_apart() {
            n - 1..n
        } else if n <= MAX_POINTS_SCANNED {
            0..n
        } else {
            bail!(
                "--step {h} is too small for times up to {} over {n} steps: consecutive points \
                 --start + k * --step may round to the same float (a step of 0 for fmi2DoStep), \
                 and more than {MAX_POINTS_SCANNED} points are not checked one by one",
                t0.abs().max(stop.abs())
            );
        };
        for k in scanned {
            let (t, t_next) = (self.time(k), self.time(k + 1));
            if t_next <= t {
                bail!(
                    "--step {h} does not advance time in floating point: t_{k} = {t}, t_{} = \
                     {t_next} (t_k = --start + k * --step), a step of {} for fmi2DoStep",
                    k + 1,
                    t_next - t
                );
            }
        }
        Ok(())
    }

    /// Whether t_k = t0 + k*h (k < n) is sure to grow with k despite rounding: fl(k*h) is
    /// within half the spacing at the span of k*h, fl(t0 + fl(k*h)) within half that at the
    /// largest |t|, and rounding is monotonic, so points h apart in exact arithmetic stay apart
    /// if h exceeds both spacings together.
    fn rounding_keeps_points_apart(&self) -> bool {
        // The float spacing at every |y| up to |x|, with a factor 2 of margin.
        let spacing = |x: f64| {
            let x = 2.0 * x.abs();
            x.next_up() - x
        };
        let (t0, stop) = (self.t0, self.stop);
        self.h > spacing(stop - t0) + spacing(t0.abs().max(stop.abs()))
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
        for bad in [0.0015, 0.0005] {
            let e = output_every(Some(bad), 0.001).unwrap_err().to_string();
            assert!(
                e.contains("--output-interval") && e.contains("multiple"),
                "{e}"
            );
        }
        for bad in [-0.01, 0.0] {
            let e = output_every(Some(bad), 0.001).unwrap_err().to_string();
            assert_eq!(e, format!("--output-interval must be > 0 (got {bad})"));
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
    fn accepted_grids_advance_at_every_point() {
        // Steps around the float spacing of large times: where the rounding bound accepts a grid
        // without a scan, every point must still be later than the one before.
        let mut seed = 0x2545_f491_4f6c_dd1du64;
        let mut random = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut accepted, mut proven, mut refused) = (0, 0, 0);
        for _ in 0..20_000 {
            let sign = if random() < 0.3 { -1.0 } else { 1.0 };
            let t0 = sign * 10f64.powf(random() * 300.0 - 10.0);
            let h = t0.abs() * 2.2e-16 * 10f64.powf(random() * 1.3 - 0.3);
            let n = 1.0 + (random() * 300.0).floor();
            let stop = t0 + h * (n + random() - 0.5);
            let Ok(g) = Grid::new(t0, h, stop) else {
                refused += 1;
                continue;
            };
            accepted += 1;
            for k in 0..g.n {
                assert!(g.time(k + 1) > g.time(k), "{g:?} at {k}");
            }
            proven += usize::from(g.rounding_keeps_points_apart());
        }
        // Both ways of accepting, and refusals, were tried.
        assert!(
            proven > 2000 && accepted - proven > 2000 && refused > 2000,
            "{proven} {accepted} {refused}"
        );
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
