//! Decentralized indirect adaptive fuzzy controller, voltage strategy (paper section 4,
//! eqs. 20–36; docs/spec/controllers.md#indirect-adaptive-fuzzy-control-voltage-strategy).
//!
//! One [`AdaptiveLoop`] per controlled angle (loop 0: β with motor voltage v_1; loop 1: ξ with
//! v_2). The paper models each loop as `v = F + g s̈` (V = F + G z̈ with G = R_a k_m⁻¹ n A_2) and
//! uses, with e = s_d − s and constant references (ṡ_d = s̈_d = 0, so ė = −ṡ):
//!
//! ```text
//! v      = F̂ + g (k_d ė + k_p e),        F̂ = f̂ᵀ ξ_f(x),  x = (s, ṡ)
//! df̂/dt  = 2 γ Eᵀ S b g⁻¹ ξ_f(x),         E = (e, ė), b = (0, 1)ᵀ
//! Aᵀ S + S A = −Q,                        A = [[0, 1], [−k_p, −k_d]]
//! ```
//!
//! For a plant `s̈ = (v − F)/g` this gives `Ė = A E − b g⁻¹ φᵀξ`, φ = f̂ − f*, and the Lyapunov
//! function `V = Eᵀ S E + φᵀφ / (2γ)` has `V̇ = −Eᵀ Q E ≤ 0` when F = f*ᵀξ exactly.
//!
//! Sampled use (FMU): [`AdaptiveLoop::adapt`] holds s, ṡ and s_d over a step of length dt, so the
//! update `f̂ += dt · 2γ EᵀSb g⁻¹ ξ_f(x)` is the exact integral of the adaptation law over the step.
//!
//! Continuous-time use (Model Exchange): f̂ are states the importer integrates;
//! [`AdaptiveFuzzy::adaptation_rates`] gives df̂/dt (the projection and the saturation gate act as
//! gates on the rates), [`AdaptiveFuzzy::output_tangent`] and
//! [`AdaptiveFuzzy::adaptation_rates_tangent`] their exact directional derivatives (the basis'
//! by [`FuzzySystem::basis_tangent`]).
//!
//! Robust modifications, both off by default: projection of every f̂_l onto [−bound, bound], and
//! no adaptation while the loop's output saturates.
//!
//! # Sign convention (checked against `crate::plant`, voltage mode)
//! In both robot variants, raising v_1 raises β̈ and raising v_2 raises ξ̈ (at upright rest, by
//! 1 V: printed Δβ̈ = +0.304, Δξ̈ = +0.508 rad/s²; consistent Δβ̈ = +0.119, Δξ̈ = +1.264 rad/s²).
//! So the paper's relation V = F + G z̈ holds with positive g_i (docs/spec/motors.md). The nominal
//! 1/g_i of [`nominal_gains`] are 0.290 / 0.446 (printed) and 0.106 / 0.446 (consistent): the
//! true pitch gain of the consistent model is about 2.8 times 1/g_2, because the big wheel's
//! rotation couples into the pitch row (the decoupled approximation A_2 = diag(·,·) ignores it).
//! A gain error is not part of the structure the adaptation assumes (the plant is then
//! s̈ = (v − F)/g_true, not (v − F)/g); the adaptation absorbs it only partially, through F̂.
//!
//! # A property of the adaptation law worth knowing
//! With a large γ the adaptation quickly cancels Eᵀ S b = s12 e + s22 ė, so the error slides
//! along s12 e + s22 ė ≈ 0 and decays only at the rate s12 / s22, however large k_p and k_d are.
//! For the paper's k_p = 400, k_d = 40, Q = [[2000, 10], [10, 398]]: s12 = 2.5, s22 = 5.0375,
//! a rate of about 0.5 /s. A small q22 (relative to q11 / k_p) raises the rate towards k_d.
//!
//! # Defaults (the paper does not give them; see [`LoopConfig::paper`])
//! Fuzzy inputs of loop i are (s_i, ṡ_i) ([`FuzzyInputs::AngleRate`]; the tracking error and its
//! rate are the alternative); 5 × 5 Gaussian sets on s ∈ [−0.3, 0.3] rad and
//! ṡ ∈ [−3, 3] rad/s, σ = centre spacing (0.15 rad, 1.5 rad/s); f̂ = 0 initially.

use nalgebra::Matrix2;
use serde::{Deserialize, Serialize};

use crate::control::fuzzy::{FuzzyError, FuzzyLayout, FuzzySystem, WrongLength};
use crate::control::lyapunov::{self, LyapunovError};
use crate::params::MotorParams;
use crate::robot::Robot;

mod continuous;
pub use continuous::{AfSeed, AfTangent};

/// The nominal gains g_i = R_a / k_m · n · A_2,ii of the paper's V = F + G z̈ (loop 0: β, loop
/// 1: ξ), with A_2 the β and ξ diagonal entries of the mass matrix at upright
/// ([`Robot::nominal_roll_pitch_inertia`]). Unit: V / (rad/s²).
pub fn nominal_gains(robot: &Robot, motors: &MotorParams) -> [f64; 2] {
    let (a_beta, a_xi) = robot.nominal_roll_pitch_inertia();
    let k = motors.R_a / motors.k_m * motors.n_gear;
    [k * a_beta, k * a_xi]
}

/// What the fuzzy system of a loop sees.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum FuzzyInputs {
    /// The loop's angle and rate (s, ṡ): F̂ approximates the plant's F(x) directly.
    #[default]
    AngleRate,
    /// The tracking error and its rate (e, ė) = (s_d − s, −ṡ).
    ErrorRate,
}

/// Parameters of one loop. Serializable; validated by [`AdaptiveLoop::new`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LoopConfig {
    /// Proportional gain k_p (> 0) (1/s²).
    pub kp: f64,
    /// Derivative gain k_d (> 0) (1/s).
    pub kd: f64,
    /// Adaptation gain γ (≥ 0; 0 = no adaptation).
    pub gamma: f64,
    /// Q of the Lyapunov equation (symmetric positive definite), rows.
    pub q: [[f64; 2]; 2],
    /// Nominal gain g (> 0) (V/(rad/s²)).
    pub g: f64,
    /// Which signals the fuzzy system reads.
    #[serde(default)]
    pub inputs: FuzzyInputs,
    /// Fuzzy partition of the two inputs.
    pub layout: FuzzyLayout,
    /// Initial value of every consequent f̂_l (V).
    pub f_hat_init: f64,
    /// Projection: keep |f̂_l| ≤ bound (None = off).
    pub projection_bound: Option<f64>,
    /// Do not adapt while the output saturates.
    pub freeze_when_saturated: bool,
}

/// The paper's Q_1 = Q_2.
pub const PAPER_Q: [[f64; 2]; 2] = [[2000.0, 10.0], [10.0, 398.0]];

impl LoopConfig {
    /// The default fuzzy partition on (s, ṡ): 5 × 5 sets on ±0.3 rad × ±3 rad/s.
    pub fn default_layout() -> FuzzyLayout {
        FuzzyLayout::even([5, 5], [0.3, 3.0])
    }

    /// The paper's loop (section 5-2): k_p = 400, k_d = 40, Q = [[2000, 10], [10, 398]], with
    /// the given γ and g, the default layout, f̂ = 0 and no robust modification.
    pub fn paper(gamma: f64, g: f64) -> Self {
        Self {
            kp: 400.0,
            kd: 40.0,
            gamma,
            q: PAPER_Q,
            g,
            inputs: FuzzyInputs::AngleRate,
            layout: Self::default_layout(),
            f_hat_init: 0.0,
            projection_bound: None,
            freeze_when_saturated: false,
        }
    }

    fn q_matrix(&self) -> Matrix2<f64> {
        Matrix2::new(self.q[0][0], self.q[0][1], self.q[1][0], self.q[1][1])
    }

    fn validate(&self) -> Result<(), AfError> {
        let fin = |v: f64| v.is_finite();
        if !(fin(self.gamma) && self.gamma >= 0.0) {
            return Err(AfError::InvalidConfig("gamma must be finite and >= 0"));
        }
        if !(fin(self.g) && self.g > 0.0) {
            return Err(AfError::InvalidConfig("g must be finite and > 0"));
        }
        if !fin(self.f_hat_init) {
            return Err(AfError::InvalidConfig("f_hat_init must be finite"));
        }
        if let Some(b) = self.projection_bound {
            if b.is_nan() || b < 0.0 {
                return Err(AfError::InvalidConfig("projection bound must be >= 0"));
            }
        }
        let q = self.q_matrix();
        if !(q[(0, 0)] > 0.0 && q.determinant() > 0.0) {
            return Err(AfError::InvalidConfig("Q must be positive definite"));
        }
        Ok(())
    }
}

/// What went wrong in the adaptive controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AfError {
    InvalidConfig(&'static str),
    Lyapunov(LyapunovError),
    Fuzzy(FuzzyError),
    /// The named input is NaN or infinite (or, for dt, negative).
    NonFinite(&'static str),
    /// A parameter vector of the wrong length.
    WrongLength(WrongLength),
}

impl std::fmt::Display for AfError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::InvalidConfig(why) => write!(f, "invalid adaptive loop: {why}"),
            Self::Lyapunov(e) => std::fmt::Display::fmt(e, f),
            Self::Fuzzy(e) => std::fmt::Display::fmt(e, f),
            Self::NonFinite(what) => write!(f, "{what} is not finite"),
            Self::WrongLength(e) => std::fmt::Display::fmt(e, f),
        }
    }
}

impl std::error::Error for AfError {}

impl From<FuzzyError> for AfError {
    fn from(e: FuzzyError) -> Self {
        Self::Fuzzy(e)
    }
}

impl From<LyapunovError> for AfError {
    fn from(e: LyapunovError) -> Self {
        Self::Lyapunov(e)
    }
}

/// The output of one loop.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LoopOutput {
    /// F̂ = f̂ᵀ ξ_f(x) (V).
    pub f_hat: f64,
    /// v = F̂ + g (k_d ė + k_p e) before saturation (V).
    pub v_unsat: f64,
}

/// The serialized form of an [`AdaptiveLoop`]: its configuration and its adapted parameters
/// (everything else is derived from them on deserialization).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AdaptiveLoopState {
    pub config: LoopConfig,
    pub f_hat: Vec<f64>,
}

/// One adaptive fuzzy loop (see the module documentation).
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(try_from = "AdaptiveLoopState", into = "AdaptiveLoopState")]
pub struct AdaptiveLoop {
    config: LoopConfig,
    /// Solution of AᵀS + SA = −Q.
    s_mat: Matrix2<f64>,
    fuzzy: FuzzySystem,
    f_hat: Vec<f64>,
    /// Basis scratch (one entry per rule), so that `evaluate` and `adapt` never allocate.
    scratch: Vec<f64>,
    /// The basis tangent's scratch (one entry per rule), for the tangents.
    d_scratch: Vec<f64>,
    /// The bits of the fuzzy input whose basis `scratch` holds (None: unknown). The law, the
    /// adaptation and the rates of one co-simulation step all read the basis at the step's
    /// inputs: computed once, not three times.
    basis_at: Option<[u64; 2]>,
}

impl PartialEq for AdaptiveLoop {
    fn eq(&self, o: &Self) -> bool {
        self.config == o.config && self.f_hat == o.f_hat
    }
}

impl From<AdaptiveLoop> for AdaptiveLoopState {
    fn from(l: AdaptiveLoop) -> Self {
        Self {
            config: l.config,
            f_hat: l.f_hat,
        }
    }
}

impl TryFrom<AdaptiveLoopState> for AdaptiveLoop {
    type Error = AfError;
    fn try_from(s: AdaptiveLoopState) -> Result<Self, AfError> {
        let mut l = Self::new(s.config)?;
        l.set_f_hat(&s.f_hat)?;
        Ok(l)
    }
}

impl AdaptiveLoop {
    /// Validate, solve the Lyapunov equation and allocate f̂ (all f̂_l = f_hat_init).
    pub fn new(config: LoopConfig) -> Result<Self, AfError> {
        config.validate()?;
        let s_mat = lyapunov::solve_companion(config.kp, config.kd, &config.q_matrix())?;
        let fuzzy = FuzzySystem::new(config.layout)?;
        let n = fuzzy.rules();
        Ok(Self {
            config,
            s_mat,
            fuzzy,
            f_hat: vec![config.f_hat_init; n],
            scratch: vec![0.0; n],
            d_scratch: vec![0.0; n],
            basis_at: None,
        })
    }

    /// The point the fuzzy system is evaluated at.
    pub fn fuzzy_input(&self, s: f64, s_dot: f64, s_ref: f64) -> [f64; 2] {
        match self.config.inputs {
            FuzzyInputs::AngleRate => [s, s_dot],
            FuzzyInputs::ErrorRate => [s_ref - s, -s_dot],
        }
    }

    pub fn config(&self) -> &LoopConfig {
        &self.config
    }

    /// S of AᵀS + SA = −Q.
    pub fn s_matrix(&self) -> &Matrix2<f64> {
        &self.s_mat
    }

    pub fn fuzzy(&self) -> &FuzzySystem {
        &self.fuzzy
    }

    /// Number of fuzzy rules (length of f̂ and of a basis scratch).
    pub fn rules(&self) -> usize {
        self.f_hat.len()
    }

    /// The adapted consequents f̂.
    pub fn f_hat(&self) -> &[f64] {
        &self.f_hat
    }

    /// Overwrite f̂ (same length; finite values). No allocation.
    pub fn set_f_hat(&mut self, f_hat: &[f64]) -> Result<(), AfError> {
        if f_hat.len() != self.f_hat.len() {
            return Err(AfError::WrongLength(WrongLength {
                what: "f_hat",
                expected: self.f_hat.len(),
                got: f_hat.len(),
            }));
        }
        if f_hat.iter().any(|v| !v.is_finite()) {
            return Err(AfError::NonFinite("f_hat"));
        }
        self.f_hat.copy_from_slice(f_hat);
        Ok(())
    }

    /// Back to f̂_l = f_hat_init.
    pub fn reset(&mut self) {
        self.f_hat.fill(self.config.f_hat_init);
    }

    fn check(s: f64, s_dot: f64, s_ref: f64) -> Result<(), AfError> {
        if !s.is_finite() {
            return Err(AfError::NonFinite("s"));
        }
        if !s_dot.is_finite() {
            return Err(AfError::NonFinite("s_dot"));
        }
        if !s_ref.is_finite() {
            return Err(AfError::NonFinite("s_ref"));
        }
        Ok(())
    }

    fn output_from_basis(&self, s: f64, s_dot: f64, s_ref: f64, basis: &[f64]) -> LoopOutput {
        let f_hat: f64 = self.f_hat.iter().zip(basis).map(|(a, b)| a * b).sum();
        let c = &self.config;
        let e = s_ref - s;
        let e_dot = -s_dot;
        LoopOutput {
            f_hat,
            v_unsat: f_hat + c.g * (c.kd * e_dot + c.kp * e),
        }
    }

    /// The control law at (s, ṡ) for the constant reference s_ref; `basis` is scratch with one
    /// entry per rule (it receives ξ_f(s, ṡ)). No allocation.
    pub fn control(
        &self,
        s: f64,
        s_dot: f64,
        s_ref: f64,
        basis: &mut [f64],
    ) -> Result<LoopOutput, AfError> {
        Self::check(s, s_dot, s_ref)?;
        self.fuzzy.basis(self.fuzzy_input(s, s_dot, s_ref), basis)?;
        Ok(self.output_from_basis(s, s_dot, s_ref, basis))
    }

    /// [`control`](Self::control) with the loop's own scratch (bit for bit).
    pub fn evaluate(&mut self, s: f64, s_dot: f64, s_ref: f64) -> Result<LoopOutput, AfError> {
        Self::check(s, s_dot, s_ref)?;
        self.load_basis(self.fuzzy_input(s, s_dot, s_ref))?;
        Ok(self.output_from_basis(s, s_dot, s_ref, &self.scratch))
    }

    /// ξ_f(x) into the scratch, unless it holds the basis at these very bits of x already (the
    /// basis is a pure function of x and of the layout, which never changes after `new`).
    fn load_basis(&mut self, x: [f64; 2]) -> Result<(), AfError> {
        let key = [x[0].to_bits(), x[1].to_bits()];
        if self.basis_at != Some(key) {
            self.basis_at = None; // a failed basis leaves the scratch unknown
            self.fuzzy.basis(x, &mut self.scratch)?;
            self.basis_at = Some(key);
        }
        Ok(())
    }

    /// The scratch is about to be overwritten by something other than [`load_basis`](Self::load_basis).
    fn forget_basis(&mut self) {
        self.basis_at = None;
    }

    /// The scalar factor 2γ Eᵀ S b / g of the adaptation law, df̂/dt = factor · ξ_f(x).
    pub fn adaptation_factor(&self, s: f64, s_dot: f64, s_ref: f64) -> f64 {
        let e = s_ref - s;
        let e_dot = -s_dot;
        let esb = e * self.s_mat[(0, 1)] + e_dot * self.s_mat[(1, 1)];
        2.0 * self.config.gamma * esb / self.config.g
    }

    /// Advance f̂ over a step of length dt with s, ṡ, s_ref held: f̂ += dt · 2γ EᵀSb g⁻¹ ξ_f(x).
    /// Applies the projection if configured. Ignores `freeze_when_saturated` (see
    /// [`adapt_gated`](Self::adapt_gated)). No allocation.
    pub fn adapt(&mut self, s: f64, s_dot: f64, s_ref: f64, dt: f64) -> Result<(), AfError> {
        self.adapt_gated(s, s_dot, s_ref, dt, false)
    }

    /// As [`adapt`](Self::adapt), but does nothing when `saturated` and the loop is configured
    /// with `freeze_when_saturated`.
    pub fn adapt_gated(
        &mut self,
        s: f64,
        s_dot: f64,
        s_ref: f64,
        dt: f64,
        saturated: bool,
    ) -> Result<(), AfError> {
        Self::check(s, s_dot, s_ref)?;
        if !(dt.is_finite() && dt >= 0.0) {
            return Err(AfError::NonFinite("dt"));
        }
        if saturated && self.config.freeze_when_saturated {
            return Ok(());
        }
        let k = dt * self.adaptation_factor(s, s_dot, s_ref);
        if k == 0.0 {
            return Ok(());
        }
        self.load_basis(self.fuzzy_input(s, s_dot, s_ref))?;
        let bound = self.config.projection_bound;
        for (f, &xi) in self.f_hat.iter_mut().zip(&self.scratch) {
            let mut v = *f + k * xi;
            if let Some(b) = bound {
                v = v.clamp(-b, b);
            }
            *f = v;
        }
        if self.f_hat.iter().any(|v| !v.is_finite()) {
            return Err(AfError::NonFinite("f_hat"));
        }
        Ok(())
    }
}

/// Output of the two-loop controller (index 0: β / v_1, 1: ξ / v_2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AfOutput {
    /// Voltages sent to the motors, |v| ≤ v_max (V).
    pub v_sat: [f64; 2],
    /// Voltages before saturation (V).
    pub v_unsat: [f64; 2],
    /// F̂_i (V).
    pub f_hat: [f64; 2],
    /// |v_unsat,i| > v_max.
    pub saturated: [bool; 2],
}

/// The paper's voltage limit (V).
pub const PAPER_V_MAX: f64 = 50.0;

/// The decentralized controller: two loops and the voltage limit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AdaptiveFuzzy {
    /// Loop 0: β (roll) → v_1; loop 1: ξ (pitch) → v_2.
    pub loops: [AdaptiveLoop; 2],
    /// Voltage limit (> 0; infinity = no saturation) (V).
    pub v_max: f64,
}

impl AdaptiveFuzzy {
    pub fn new(loops: [LoopConfig; 2], v_max: f64) -> Result<Self, AfError> {
        if v_max.is_nan() || v_max <= 0.0 {
            return Err(AfError::InvalidConfig("v_max must be > 0"));
        }
        Ok(Self {
            loops: [AdaptiveLoop::new(loops[0])?, AdaptiveLoop::new(loops[1])?],
            v_max,
        })
    }

    /// The paper's controller (section 5-2) for the given robot and motors: γ = (1000, 20),
    /// k_p = 400, k_d = 40, the paper's Q, g from [`nominal_gains`], v_max = 50 V.
    pub fn paper(robot: &Robot, motors: &MotorParams) -> Self {
        let g = nominal_gains(robot, motors);
        Self::new(
            [
                LoopConfig::paper(1000.0, g[0]),
                LoopConfig::paper(20.0, g[1]),
            ],
            PAPER_V_MAX,
        )
        .expect("the paper's configuration is valid for positive nominal gains")
    }

    /// Voltages for the outputs s = (β, ξ), their rates and the constant references.
    pub fn output(
        &mut self,
        s: [f64; 2],
        s_dot: [f64; 2],
        s_ref: [f64; 2],
    ) -> Result<AfOutput, AfError> {
        let mut out = AfOutput {
            v_sat: [0.0; 2],
            v_unsat: [0.0; 2],
            f_hat: [0.0; 2],
            saturated: [false; 2],
        };
        for i in 0..2 {
            let o = self.loops[i].evaluate(s[i], s_dot[i], s_ref[i])?;
            self.store(i, o, &mut out)?;
        }
        Ok(out)
    }

    /// Loop i's output into `out`: the limiter and its flag.
    fn store(&self, i: usize, o: LoopOutput, out: &mut AfOutput) -> Result<(), AfError> {
        if !(o.f_hat.is_finite() && o.v_unsat.is_finite()) {
            return Err(AfError::NonFinite("the control voltage"));
        }
        out.f_hat[i] = o.f_hat;
        out.v_unsat[i] = o.v_unsat;
        out.v_sat[i] = o.v_unsat.clamp(-self.v_max, self.v_max);
        out.saturated[i] = o.v_unsat.abs() > self.v_max;
        Ok(())
    }

    /// Adapt both loops over a step of length dt with the inputs held. For loops configured
    /// with `freeze_when_saturated` the saturation is evaluated at the same inputs.
    pub fn adapt(
        &mut self,
        s: [f64; 2],
        s_dot: [f64; 2],
        s_ref: [f64; 2],
        dt: f64,
    ) -> Result<(), AfError> {
        for i in 0..2 {
            let l = &mut self.loops[i];
            let saturated = if l.config.freeze_when_saturated {
                l.evaluate(s[i], s_dot[i], s_ref[i])?.v_unsat.abs() > self.v_max
            } else {
                false
            };
            l.adapt_gated(s[i], s_dot[i], s_ref[i], dt, saturated)?;
        }
        Ok(())
    }

    /// Both loops back to their initial f̂.
    pub fn reset(&mut self) {
        for l in &mut self.loops {
            l.reset();
        }
    }
}
