//! Embedded Dormand–Prince 5(4) Runge–Kutta integrator (DOPRI5, "first same as last") with
//! adaptive step size, after Hairer, Nørsett and Wanner, *Solving Ordinary Differential
//! Equations I*, section II.4 and II.5 (the `DOPRI5` code).
//!
//! * Generic over the state dimension `N` (`SVector<f64, N>`); no heap allocation.
//! * [`Dopri5::integrate`] advances from `t0` to `t1` and lands **exactly** on `t1`: the last step
//!   is shortened so that the final time is `t1` bit for bit (no overshoot and no interpolation
//!   back; the dense output serves only to locate a stop condition, below).
//! * Error control with the mixed norm of Hairer:
//!   `err = sqrt( (1/N) Σ_i (ê_i / sc_i)² )`, `sc_i = atol + rtol · max(|y0_i|, |y1_i|)`;
//!   a step is accepted when `err ≤ 1`.
//! * Step-size controller of `DOPRI5` (safety 0.9, factor limits, Lund stabilization β = 0.04,
//!   optional maximum step).
//! * The last accepted step-size proposal (and the controller's memory) is kept in
//!   [`IntegratorState`] between calls, so consecutive communication steps do not restart the step
//!   size search. The state is `Serialize`/`Deserialize`, so a co-simulation FMU can save and restore
//!   it and reproduce a run bit for bit.
//!
//! FSAL is used within one call; across calls only when the caller passes the last stage back
//! ([`Dopri5::integrate_until`]), since the right-hand side may change between calls (new inputs).
//! A stop condition (event function) is checked at every accepted step and its crossing located
//! on the step's dense output (Hairer's continuous extension of order 4).
//!
//! # Default tolerances
//! `rtol = 1e-8`, `atol = 1e-10` ([`DopriConfig::default`]). For the robot (angles of order 0.1–1
//! rad, rates of order 1–10 rad/s) this keeps the global error of the angles well below the
//! project's 1e-7 rad accuracy target over 0.3 s (the local error per step is held at about
//! 1e-8 relative; DOPRI5's global error over a few hundred steps stays of the same order). The
//! tests in `model/unicycle-model/tests/integrator.rs` check the error against analytic solutions.

mod controller;
mod dense;
mod plan;

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use controller::{StepController, Verdict};
pub use dense::DenseStep;
use plan::{retry_step, StepPlan};

/// Tuning of the integrator. All fields are plain data and serializable.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DopriConfig {
    /// Relative tolerance (> 0).
    pub rtol: f64,
    /// Absolute tolerance (> 0).
    pub atol: f64,
    /// Safety factor of the step-size controller (Hairer: 0.9).
    pub safety: f64,
    /// Smallest allowed ratio h_new / h (Hairer: 0.2).
    pub fac_min: f64,
    /// Largest allowed ratio h_new / h (Hairer: 10).
    pub fac_max: f64,
    /// Lund stabilization exponent β of the PI controller (Hairer: 0.04; 0 = plain I controller).
    pub beta: f64,
    /// Largest step size; `None` = unbounded (only the interval length bounds it).
    pub h_max: Option<f64>,
    /// Largest number of attempted steps (accepted + rejected) in one call to `integrate`.
    pub max_steps: u64,
}

impl Default for DopriConfig {
    fn default() -> Self {
        Self {
            rtol: 1e-8,
            atol: 1e-10,
            safety: 0.9,
            fac_min: 0.2,
            fac_max: 10.0,
            beta: 0.04,
            h_max: None,
            max_steps: 100_000,
        }
    }
}

impl DopriConfig {
    /// Default controller with the given tolerances.
    pub fn with_tolerances(rtol: f64, atol: f64) -> Self {
        Self {
            rtol,
            atol,
            ..Self::default()
        }
    }

    fn validate<E>(&self) -> Result<(), IntegratorError<E>> {
        let pos = |x: f64| x.is_finite() && x > 0.0;
        let ok = pos(self.rtol)
            && pos(self.atol)
            && pos(self.safety)
            && self.safety <= 1.0
            && pos(self.fac_min)
            && self.fac_min <= 1.0
            && self.fac_max.is_finite()
            && self.fac_max >= 1.0
            && self.beta.is_finite()
            && (0.0..0.2).contains(&self.beta)
            && self.h_max.is_none_or(|h| h > 0.0 && !h.is_nan())
            && self.max_steps > 0;
        if ok {
            Ok(())
        } else {
            Err(IntegratorError::InvalidConfig)
        }
    }
}

/// What the integrator remembers between calls. Save and restore it together with the ODE
/// state to make a run reproducible bit for bit.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct IntegratorState {
    /// Step size to try first in the next call; `None` = estimate one (Hairer's starting-step
    /// algorithm, one extra right-hand-side evaluation).
    pub h_proposal: Option<f64>,
    /// The controller's memory: the error norm of the last accepted step (at least 1e-4).
    pub err_old: f64,
}

impl Default for IntegratorState {
    fn default() -> Self {
        Self {
            h_proposal: None,
            err_old: 1e-4,
        }
    }
}

/// Counters of one call to [`Dopri5::integrate`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stats {
    pub accepted: u64,
    pub rejected: u64,
    pub rhs_evals: u64,
}

impl std::ops::AddAssign for Stats {
    fn add_assign(&mut self, o: Self) {
        self.accepted += o.accepted;
        self.rejected += o.rejected;
        self.rhs_evals += o.rhs_evals;
    }
}

/// Why an integration stopped. Except for `InvalidInterval`, `InvalidConfig` and
/// `NonFiniteInitialState`, the state passed to `integrate` holds the last accepted state, reached
/// at time `t`.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegratorError<E> {
    /// The right-hand side returned an error.
    Rhs { t: f64, error: E },
    /// The error estimate of a step was NaN or infinite (typically the right-hand side returned
    /// non-finite values).
    NonFiniteErrorEstimate { t: f64, h: f64 },
    /// The step size fell below 1e-14 · max(|t|, |t1|).
    StepSizeUnderflow { t: f64, h: f64 },
    /// More than `max_steps` attempted steps.
    TooManySteps { t: f64, steps: u64 },
    /// Not `t0 < t1` with both finite.
    InvalidInterval { t0: f64, t1: f64 },
    /// The initial state contains NaN or infinity.
    NonFiniteInitialState,
    /// A field of [`DopriConfig`] is out of range.
    InvalidConfig,
}

/// Times and steps as `{:?}` writes them: shortest round-trip, with an exponent for the extremes
/// (`{}` would spell h = 1e-300 with 300 zeros).
impl<E: std::fmt::Display> std::fmt::Display for IntegratorError<E> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::Rhs { t, error } => write!(f, "right-hand side failed at t = {t:?}: {error}"),
            Self::NonFiniteErrorEstimate { t, h } => {
                write!(f, "non-finite error estimate at t = {t:?} (h = {h:?})")
            }
            Self::StepSizeUnderflow { t, h } => {
                write!(f, "step size underflow at t = {t:?} (h = {h:?})")
            }
            Self::TooManySteps { t, steps } => {
                write!(f, "more than {steps} steps, stopped at t = {t:?}")
            }
            Self::InvalidInterval { t0, t1 } => write!(f, "invalid interval [{t0:?}, {t1:?}]"),
            Self::NonFiniteInitialState => write!(f, "the initial state is not finite"),
            Self::InvalidConfig => write!(f, "invalid integrator configuration"),
        }
    }
}

impl<E: std::fmt::Debug + std::fmt::Display> std::error::Error for IntegratorError<E> {}

/// The Dormand–Prince 5(4) integrator: configuration plus the state carried between calls.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Dopri5 {
    pub config: DopriConfig,
    pub state: IntegratorState,
}

// Dormand–Prince coefficients (Hairer's DOPRI5), the tableau one row a line: the nodes c2..c5
// (c6 = c7 = 1) and for stage i the weights a_ij of the stages before it; k2 has no weight in
// y_new (B = a7j, k1 and k3..k6) nor in the error estimate (E, k1 and k3..k7).
#[rustfmt::skip]
mod tableau {
    pub const C: [f64; 4] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0];
    pub const A2: f64 = 1.0 / 5.0;
    pub const A3: [f64; 2] = [3.0 / 40.0, 9.0 / 40.0];
    pub const A4: [f64; 3] = [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0];
    pub const A5: [f64; 4] = [
        19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0,
    ];
    pub const A6: [f64; 5] = [
        9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0,
    ];
    pub const B: [f64; 5] = [
        35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0,
    ];
    pub const E: [f64; 6] = [
        71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0,
    ];
}
use tableau::{A2, A3, A4, A5, A6, B, C, E};

/// How [`Dopri5::integrate_until`] ended without an error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Finish {
    pub stats: Stats,
    /// `Some(t)` when the event function turned positive: `t` is the located crossing (the
    /// first time found with g > 0, within the requested accuracy) and the state is the dense
    /// output there. `None` when the end of the interval was reached.
    pub event: Option<f64>,
}

/// How [`Dopri5::integrate_until`] failed: the state holds the last accepted state, at `t`.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure<E> {
    pub t: f64,
    pub stats: Stats,
    pub error: IntegratorError<E>,
}

/// Accuracy in time to which an event's crossing is located.
pub const EVENT_TIME_TOLERANCE: f64 = 1e-10;

impl Dopri5 {
    pub fn new(config: DopriConfig) -> Self {
        Self {
            config,
            state: IntegratorState::default(),
        }
    }

    /// Forget the step-size proposal (the next call estimates a starting step again).
    pub fn reset(&mut self) {
        self.state = IntegratorState::default();
    }

    /// Integrate `y' = rhs(t, y)` from `t0` to `t1 > t0`, updating `y` in place. On success the
    /// final time is exactly `t1`. On failure `y` holds the last accepted state (see
    /// [`IntegratorError`]); the remembered step-size proposal is then left unchanged.
    pub fn integrate<const N: usize, E, F>(
        &mut self,
        t0: f64,
        t1: f64,
        y: &mut SVector<f64, N>,
        rhs: F,
    ) -> Result<Stats, IntegratorError<E>>
    where
        F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
    {
        self.integrate_until(t0, t1, y, &mut None, rhs, |_| f64::NEG_INFINITY)
            .map(|f| f.stats)
            .map_err(|f| f.error)
    }

    /// [`integrate`](Self::integrate) with a stop condition and first-same-as-last reuse across
    /// calls.
    ///
    /// * `event(y) > 0` (or NaN) means "stop": it is checked at every accepted step, and when it
    ///   turns positive its crossing is located on the step's dense output to within
    ///   [`EVENT_TIME_TOLERANCE`]; `y` is then the state there and [`Finish::event`] its time.
    /// * `fsal`: `Some(f(t0, y))` saves the first evaluation; the caller guarantees that it is the
    ///   derivative of this very problem at (t0, y). On a normal return it holds f(t1, y(t1))
    ///   (the last stage, computed anyway), otherwise `None`.
    pub fn integrate_until<const N: usize, E, F, G>(
        &mut self,
        t0: f64,
        t1: f64,
        y: &mut SVector<f64, N>,
        fsal: &mut Option<SVector<f64, N>>,
        mut rhs: F,
        event: G,
    ) -> Result<Finish, Failure<E>>
    where
        F: FnMut(f64, &SVector<f64, N>) -> Result<SVector<f64, N>, E>,
        G: Fn(&SVector<f64, N>) -> f64,
    {
        let start = fsal.take();
        let mut stats = Stats::default();
        let fail = |t: f64, stats: Stats, error| Failure { t, stats, error };
        let cfg = self.config;
        check_arguments(&cfg, t0, t1, y).map_err(|e| fail(t0, stats, e))?;

        let mut t = t0;
        let mut f = |t: f64, y: &SVector<f64, N>, stats: &mut Stats| {
            stats.rhs_evals += 1;
            rhs(t, y).map_err(|error| IntegratorError::Rhs { t, error })
        };
        let (mut k1, mut h) = self
            .first_stage_and_step(t0, t1, y, start, &mut f, &mut stats)
            .map_err(|e| fail(t0, stats, e))?;
        let mut g_old = event(y);
        let mut control = StepController::new(&cfg, self.state.err_old);
        let mut steps = 0u64;

        loop {
            if steps >= cfg.max_steps {
                return Err(fail(t, stats, IntegratorError::TooManySteps { t, steps }));
            }
            steps += 1;

            let plan = StepPlan::new(t, h, t1).map_err(|e| fail(t, stats, e))?;
            h = plan.h;
            let stage =
                stages(t, &plan, y, &k1, &mut f, &mut stats).map_err(|e| fail(t, stats, e))?;
            let err = finite_error_norm(&cfg, t, h, y, &stage).map_err(|e| fail(t, stats, e))?;

            match control.judge(h, err, plan.shortened()) {
                Verdict::Accept { h_next } => {
                    stats.accepted += 1;
                    let g_new = event(&stage.y_new);
                    if (g_new > 0.0 || g_new.is_nan()) && g_old <= 0.0 {
                        self.remember(h_next, &control);
                        let t_event =
                            locate_crossing(t, h, plan.t_new, y, &stage, &event, [g_old, g_new]);
                        return Ok(Finish {
                            stats,
                            event: Some(t_event),
                        });
                    }
                    g_old = g_new;
                    *y = stage.y_new;
                    k1 = stage.k7; // FSAL
                    t = plan.t_new;
                    if plan.last {
                        let proposal = if plan.shortened() {
                            control.proposal_after_shortened(h, plan.h_unclipped, h_next, err)
                        } else {
                            h_next
                        };
                        self.remember(proposal, &control);
                        *fsal = Some(k1);
                        return Ok(Finish { stats, event: None });
                    }
                    h = h_next;
                }
                Verdict::Reject { h_next } => {
                    stats.rejected += 1;
                    h = retry_step(t, t1, h_next).map_err(|e| fail(t, stats, e))?;
                }
            }
        }
    }

    /// The first stage f(t0, y) (unless given) and the step to try first: the remembered
    /// proposal or Hairer's estimate, at most h_max.
    fn first_stage_and_step<const N: usize, E>(
        &self,
        t0: f64,
        t1: f64,
        y: &SVector<f64, N>,
        start: Option<SVector<f64, N>>,
        f: &mut impl Rhs<N, E>,
        stats: &mut Stats,
    ) -> Result<(SVector<f64, N>, f64), IntegratorError<E>> {
        let cfg = &self.config;
        let k1 = match start {
            Some(k) => k,
            None => f(t0, y, stats)?,
        };
        let h = match self.state.h_proposal {
            Some(h) if h.is_finite() && h > 0.0 => h,
            _ => initial_step(cfg, t0, t1 - t0, y, &k1, f, stats)?,
        };
        Ok((k1, h.min(cfg.h_max.unwrap_or(f64::INFINITY))))
    }

    /// Keep the step-size proposal and the controller's memory for the next call.
    fn remember(&mut self, h_proposal: f64, control: &StepController) {
        self.state = IntegratorState {
            h_proposal: Some(h_proposal),
            err_old: control.err_old,
        };
    }
}

/// The right-hand side as the steps call it, `f(t, y, stats)`: it counts the evaluation in
/// `stats` and wraps an error of the caller's right-hand side in [`IntegratorError::Rhs`].
trait Rhs<const N: usize, E>:
    FnMut(f64, &SVector<f64, N>, &mut Stats) -> Result<SVector<f64, N>, IntegratorError<E>>
{
}

impl<const N: usize, E, F> Rhs<N, E> for F where
    F: FnMut(f64, &SVector<f64, N>, &mut Stats) -> Result<SVector<f64, N>, IntegratorError<E>>
{
}

/// The error norm of a step, refused when it is not finite.
fn finite_error_norm<const N: usize, E>(
    cfg: &DopriConfig,
    t: f64,
    h: f64,
    y: &SVector<f64, N>,
    stage: &Stages<N>,
) -> Result<f64, IntegratorError<E>> {
    let err = error_norm(cfg, y, &stage.y_new, &stage.error);
    if err.is_finite() {
        Ok(err)
    } else {
        Err(IntegratorError::NonFiniteErrorEstimate { t, h })
    }
}

fn check_arguments<const N: usize, E>(
    cfg: &DopriConfig,
    t0: f64,
    t1: f64,
    y: &SVector<f64, N>,
) -> Result<(), IntegratorError<E>> {
    cfg.validate()?;
    if !(t0.is_finite() && t1.is_finite() && t0 < t1) {
        return Err(IntegratorError::InvalidInterval { t0, t1 });
    }
    if y.iter().any(|v| !v.is_finite()) {
        return Err(IntegratorError::NonFiniteInitialState);
    }
    Ok(())
}

/// The event of the accepted step from (t, y) to (t_new, stage.y_new), where g went from
/// g[0] ≤ 0 to g[1] > 0: `y` becomes the dense output at the located crossing, whose time is
/// returned.
fn locate_crossing<const N: usize>(
    t: f64,
    h: f64,
    t_new: f64,
    y: &mut SVector<f64, N>,
    stage: &Stages<N>,
    event: &impl Fn(&SVector<f64, N>) -> f64,
    g: [f64; 2],
) -> f64 {
    let dense = DenseStep::new(t, h, y, &stage.y_new, stage.k());
    let theta = dense.locate(event, g[0], g[1], EVENT_TIME_TOLERANCE);
    if theta >= 1.0 {
        *y = stage.y_new;
        t_new
    } else {
        *y = dense.at(theta);
        t + theta * h
    }
}

/// The stages of one Dormand–Prince step and what they give.
struct Stages<const N: usize> {
    k: [SVector<f64, N>; 5],
    y_new: SVector<f64, N>,
    k7: SVector<f64, N>,
    /// The embedded error estimate ê (not yet scaled).
    error: SVector<f64, N>,
}

impl<const N: usize> Stages<N> {
    /// k1, k3..k7 for the dense output (k2 does not enter it).
    fn k(&self) -> [&SVector<f64, N>; 6] {
        let k = &self.k;
        [&k[0], &k[1], &k[2], &k[3], &k[4], &self.k7]
    }
}

/// One step from (t, y) with f(t, y) = k1, of the plan's size h to its t_new (t + h, exactly t1
/// on the last step).
fn stages<const N: usize, E>(
    t: f64,
    plan: &StepPlan,
    y: &SVector<f64, N>,
    k1: &SVector<f64, N>,
    f: &mut impl Rhs<N, E>,
    stats: &mut Stats,
) -> Result<Stages<N>, IntegratorError<E>> {
    let (h, t_new) = (plan.h, plan.t_new);
    let k1 = *k1;
    let y1 = *y + k1 * (A2 * h);
    let k2 = f(t + C[0] * h, &y1, stats)?;
    let y1 = *y + (k1 * A3[0] + k2 * A3[1]) * h;
    let k3 = f(t + C[1] * h, &y1, stats)?;
    let y1 = *y + (k1 * A4[0] + k2 * A4[1] + k3 * A4[2]) * h;
    let k4 = f(t + C[2] * h, &y1, stats)?;
    let y1 = *y + (k1 * A5[0] + k2 * A5[1] + k3 * A5[2] + k4 * A5[3]) * h;
    let k5 = f(t + C[3] * h, &y1, stats)?;
    let y1 = *y + (k1 * A6[0] + k2 * A6[1] + k3 * A6[2] + k4 * A6[3] + k5 * A6[4]) * h;
    let k6 = f(t_new, &y1, stats)?;
    let y_new = *y + (k1 * B[0] + k3 * B[1] + k4 * B[2] + k5 * B[3] + k6 * B[4]) * h;
    let k7 = f(t_new, &y_new, stats)?;
    let error = (k1 * E[0] + k3 * E[1] + k4 * E[2] + k5 * E[3] + k6 * E[4] + k7 * E[5]) * h;
    Ok(Stages {
        k: [k1, k3, k4, k5, k6],
        y_new,
        k7,
        error,
    })
}

/// Hairer's mixed norm `sqrt((1/N) Σ (ê_i / sc_i)²)`, `sc_i = atol + rtol · max(|y0_i|, |y1_i|)`.
fn error_norm<const N: usize>(
    cfg: &DopriConfig,
    y0: &SVector<f64, N>,
    y1: &SVector<f64, N>,
    e: &SVector<f64, N>,
) -> f64 {
    let mut sum = 0.0;
    for i in 0..N {
        let sc = cfg.atol + cfg.rtol * y0[i].abs().max(y1[i].abs());
        let r = e[i] / sc;
        sum += r * r;
    }
    if N == 0 {
        0.0
    } else {
        (sum / N as f64).sqrt()
    }
}

/// Hairer's starting step size (`HINIT` of DOPRI5), bounded by the interval length.
fn initial_step<const N: usize, E>(
    cfg: &DopriConfig,
    t: f64,
    span: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    f: &mut impl Rhs<N, E>,
    stats: &mut Stats,
) -> Result<f64, IntegratorError<E>> {
    let h_max = cfg.h_max.unwrap_or(f64::INFINITY).min(span);
    let norm = |v: &SVector<f64, N>| {
        let mut s = 0.0;
        for i in 0..N {
            let sc = cfg.atol + cfg.rtol * y[i].abs();
            s += (v[i] / sc).powi(2);
        }
        if N == 0 {
            0.0
        } else {
            (s / N as f64).sqrt()
        }
    };
    let dnf = norm(f0);
    let dny = norm(y);
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        0.01 * dny / dnf
    };
    h = h.min(h_max);
    let y1 = *y + f0 * h;
    let f1 = f(t + h, &y1, stats)?;
    let der2 = norm(&(f1 - f0)) / h;
    let der12 = der2.max(dnf);
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(0.2)
    };
    let h = (100.0 * h).min(h1).min(h_max);
    if h.is_finite() && h > 0.0 {
        Ok(h)
    } else {
        Err(IntegratorError::NonFiniteErrorEstimate { t, h })
    }
}
