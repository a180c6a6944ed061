//! The continuous-time form of the adaptive fuzzy controller, for Model Exchange
//! (docs/spec/controllers.md#continuous-time-use-model-exchange): the consequents f̂ are states
//! the importer integrates, [`AdaptiveFuzzy::adaptation_rates`] their derivatives (the adaptation
//! law with the projection and the saturation gate as gates on the rates), and the exact
//! directional derivatives of the law's output and of the rates (docs/spec/README.md#derivatives;
//! the basis' tangent by [`FuzzySystem::basis_tangent`](crate::control::fuzzy::FuzzySystem::basis_tangent)).

use super::{AdaptiveFuzzy, AdaptiveLoop, AfError, AfOutput, FuzzyInputs, LoopOutput, WrongLength};

/// Directions for a tangent of the two-loop controller: of s = (β, ξ), ṡ, s_ref, and of each
/// loop's consequents f̂ (slices of the loops' rule counts).
#[derive(Clone, Copy, Debug)]
pub struct AfSeed<'a> {
    pub s: [f64; 2],
    pub s_dot: [f64; 2],
    pub s_ref: [f64; 2],
    pub f_hat: [&'a [f64]; 2],
}

impl AfSeed<'_> {
    fn of_loop(&self, i: usize) -> [f64; 3] {
        [self.s[i], self.s_dot[i], self.s_ref[i]]
    }
}

/// The tangents of AfOutput's Real fields (saturated: none).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AfTangent {
    pub v_sat: [f64; 2],
    pub v_unsat: [f64; 2],
    pub f_hat: [f64; 2],
}

impl AdaptiveLoop {
    /// The tangent of [`adaptation_factor`](Self::adaptation_factor) along (ds, dṡ, ds_ref).
    fn adaptation_factor_tangent(&self, [ds, ds_dot, ds_ref]: [f64; 3]) -> f64 {
        let de = ds_ref - ds;
        let de_dot = -ds_dot;
        let desb = de * self.s_mat[(0, 1)] + de_dot * self.s_mat[(1, 1)];
        2.0 * self.config.gamma * desb / self.config.g
    }

    /// The tangent of [`fuzzy_input`](Self::fuzzy_input) along (ds, dṡ, ds_ref).
    fn fuzzy_input_tangent(&self, [ds, ds_dot, ds_ref]: [f64; 3]) -> [f64; 2] {
        match self.config.inputs {
            FuzzyInputs::AngleRate => [ds, ds_dot],
            FuzzyInputs::ErrorRate => [ds_ref - ds, -ds_dot],
        }
    }

    /// `WrongLength` unless `got` is the number of rules.
    fn expect_rules(&self, what: &'static str, got: usize) -> Result<(), AfError> {
        if got == self.f_hat.len() {
            Ok(())
        } else {
            Err(AfError::WrongLength(WrongLength {
                what,
                expected: self.f_hat.len(),
                got,
            }))
        }
    }

    /// ξ_f(x) into the scratch and its tangent along (ds, dṡ, ds_ref) into the tangent scratch.
    fn basis_with_tangent(
        &mut self,
        (s, s_dot, s_ref): (f64, f64, f64),
        d: [f64; 3],
    ) -> Result<(), AfError> {
        Self::check(s, s_dot, s_ref)?;
        let x = self.fuzzy_input(s, s_dot, s_ref);
        let dx = self.fuzzy_input_tangent(d);
        self.forget_basis();
        self.fuzzy
            .basis_tangent(x, dx, &mut self.scratch, &mut self.d_scratch)?;
        Ok(())
    }

    /// The freeze gate on the basis in the scratch: configured and |v_unsat| > v_max.
    fn frozen(&self, (s, s_dot, s_ref): (f64, f64, f64), v_max: f64) -> bool {
        self.config.freeze_when_saturated
            && self
                .output_from_basis(s, s_dot, s_ref, &self.scratch)
                .v_unsat
                .abs()
                > v_max
    }

    /// The projection's gate: a consequent at or beyond ±bound whose rate points outward.
    fn projected(&self, f: f64, rate: f64) -> bool {
        match self.config.projection_bound {
            Some(b) => (f >= b && rate > 0.0) || (f <= -b && rate < 0.0),
            None => false,
        }
    }

    /// ḟ̂ (see [`AdaptiveFuzzy::adaptation_rates`]) into `rates`, one per rule.
    fn rates(
        &mut self,
        (s, s_dot, s_ref): (f64, f64, f64),
        v_max: f64,
        rates: &mut [f64],
    ) -> Result<(), AfError> {
        Self::check(s, s_dot, s_ref)?;
        self.load_basis(self.fuzzy_input(s, s_dot, s_ref))?;
        if self.frozen((s, s_dot, s_ref), v_max) {
            rates.fill(0.0);
            return Ok(());
        }
        let k = self.adaptation_factor(s, s_dot, s_ref);
        // The basis is finite (in [0, 1]), so every rate is finite exactly when k is.
        if !k.is_finite() {
            return Err(AfError::NonFinite("the adaptation rate"));
        }
        if self.config.projection_bound.is_none() {
            for (r, &xi) in rates.iter_mut().zip(&self.scratch) {
                *r = k * xi;
            }
            return Ok(());
        }
        for ((r, &xi), &f) in rates.iter_mut().zip(&self.scratch).zip(&self.f_hat) {
            let v = k * xi;
            *r = if self.projected(f, v) { 0.0 } else { v };
        }
        Ok(())
    }

    /// The tangent of [`rates`](Self::rates) along (ds, dṡ, ds_ref): dk ξ + k dξ, 0 where the
    /// rate is gated or projected (f̂ enters only through the gates, so its seed does not).
    fn rates_tangent(
        &mut self,
        at: (f64, f64, f64),
        d: [f64; 3],
        v_max: f64,
        d_rates: &mut [f64],
    ) -> Result<(), AfError> {
        self.basis_with_tangent(at, d)?;
        if self.frozen(at, v_max) {
            d_rates.fill(0.0);
            return Ok(());
        }
        let k = self.adaptation_factor(at.0, at.1, at.2);
        let dk = self.adaptation_factor_tangent(d);
        let it = self.scratch.iter().zip(&self.d_scratch).zip(&self.f_hat);
        for (dr, ((&xi, &dxi), &f)) in d_rates.iter_mut().zip(it) {
            *dr = if self.projected(f, k * xi) {
                0.0
            } else {
                dk * xi + k * dxi
            };
        }
        if d_rates.iter().any(|v| !v.is_finite()) {
            return Err(AfError::NonFinite("the tangent of the adaptation rate"));
        }
        Ok(())
    }

    /// [`evaluate`](Self::evaluate) (bit for bit) and its tangent along (ds, dṡ, ds_ref) and
    /// `df_hat`: dF̂ = Σ (df̂_l ξ_l + f̂_l dξ_l), dv_unsat = dF̂ + g (k_d dė + k_p de).
    fn evaluate_tangent(
        &mut self,
        at: (f64, f64, f64),
        d: [f64; 3],
        df_hat: &[f64],
    ) -> Result<(LoopOutput, LoopOutput), AfError> {
        self.basis_with_tangent(at, d)?;
        let o = self.output_from_basis(at.0, at.1, at.2, &self.scratch);
        let it = self.scratch.iter().zip(&self.d_scratch);
        let df: f64 = it
            .zip(self.f_hat.iter().zip(df_hat))
            .map(|((&xi, &dxi), (&f, &dfl))| dfl * xi + f * dxi)
            .sum();
        let c = &self.config;
        let [ds, ds_dot, ds_ref] = d;
        let dv = df + c.g * (c.kd * -ds_dot + c.kp * (ds_ref - ds));
        Ok((
            o,
            LoopOutput {
                f_hat: df,
                v_unsat: dv,
            },
        ))
    }
}

impl AdaptiveFuzzy {
    /// `output(s, s_dot, s_ref)` (bit for bit) and its tangent along `seed`; a saturated
    /// voltage has tangent 0 (v_sat), v_unsat and F̂ keep theirs. With ξ_f the basis,
    /// ∂F̂/∂f̂_l = ∂v_unsat/∂f̂_l = ξ_l and the basis' tangent along the fuzzy input's direction
    /// is [`FuzzySystem::basis_tangent`](crate::control::fuzzy::FuzzySystem::basis_tangent). No allocation.
    pub fn output_tangent(
        &mut self,
        s: [f64; 2],
        s_dot: [f64; 2],
        s_ref: [f64; 2],
        seed: &AfSeed,
    ) -> Result<(AfOutput, AfTangent), AfError> {
        for i in 0..2 {
            self.loops[i].expect_rules("the seed's f_hat", seed.f_hat[i].len())?;
        }
        let mut out = AfOutput {
            v_sat: [0.0; 2],
            v_unsat: [0.0; 2],
            f_hat: [0.0; 2],
            saturated: [false; 2],
        };
        let mut tan = AfTangent::default();
        for i in 0..2 {
            let at = (s[i], s_dot[i], s_ref[i]);
            let (o, d) = self.loops[i].evaluate_tangent(at, seed.of_loop(i), seed.f_hat[i])?;
            self.store(i, o, &mut out)?;
            if !(d.f_hat.is_finite() && d.v_unsat.is_finite()) {
                return Err(AfError::NonFinite("the tangent of the control voltage"));
            }
            tan.f_hat[i] = d.f_hat;
            tan.v_unsat[i] = d.v_unsat;
            tan.v_sat[i] = if out.saturated[i] { 0.0 } else { d.v_unsat };
        }
        Ok((out, tan))
    }

    /// ḟ̂ of both loops at (s, ṡ, s_ref) with the current f̂: the adaptation law
    /// ḟ̂ = 2γ EᵀS b g⁻¹ ξ_f(x) (the continuous-time form of [`adapt`](Self::adapt)), with the
    /// projection (a consequent at ±bound does not move outward: its rate is 0 where it would)
    /// and, for a loop configured with freeze_when_saturated whose |v_unsat| > v_max at the same
    /// inputs, zero. `rates[i].len() == loops[i].rules()` (else Err WrongLength). No allocation.
    pub fn adaptation_rates(
        &mut self,
        s: [f64; 2],
        s_dot: [f64; 2],
        s_ref: [f64; 2],
        rates: [&mut [f64]; 2],
    ) -> Result<(), AfError> {
        for (l, r) in self.loops.iter().zip(&rates) {
            l.expect_rules("rates", r.len())?;
        }
        let v_max = self.v_max;
        for (i, r) in rates.into_iter().enumerate() {
            self.loops[i].rates((s[i], s_dot[i], s_ref[i]), v_max, r)?;
        }
        Ok(())
    }

    /// The tangent of [`adaptation_rates`](Self::adaptation_rates) along `seed` (0 where a rate
    /// is gated or projected to 0). ḟ̂ does not depend on f̂ away from the gates' switching
    /// points, so `seed.f_hat` is only checked for its lengths. No allocation.
    pub fn adaptation_rates_tangent(
        &mut self,
        s: [f64; 2],
        s_dot: [f64; 2],
        s_ref: [f64; 2],
        seed: &AfSeed,
        d_rates: [&mut [f64]; 2],
    ) -> Result<(), AfError> {
        for ((l, f), d) in self.loops.iter().zip(seed.f_hat).zip(&d_rates) {
            l.expect_rules("the seed's f_hat", f.len())?;
            l.expect_rules("d_rates", d.len())?;
        }
        let v_max = self.v_max;
        for (i, d) in d_rates.into_iter().enumerate() {
            let at = (s[i], s_dot[i], s_ref[i]);
            self.loops[i].rates_tangent(at, seed.of_loop(i), v_max, d)?;
        }
        Ok(())
    }
}
