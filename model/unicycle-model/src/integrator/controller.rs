//! The step-size controller of Hairer's `DOPRI5`: a PI controller with Lund stabilization
//! (h_new = h · err^(−α) · err_old^β / safety⁻¹, α = 1/5 − 0.75 β), bounded by the factor limits
//! and the largest step, kept as a type of its own so `integrate` only runs steps.

use super::DopriConfig;

/// What the controller decided about one attempted step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Verdict {
    /// The step is accepted; try `h_next` next.
    Accept { h_next: f64 },
    /// The step is rejected; retry with `h_next`.
    Reject { h_next: f64 },
}

#[derive(Clone, Copy, Debug)]
pub struct StepController {
    expo1: f64,
    beta: f64,
    safety: f64,
    /// 1 / fac_min and 1 / fac_max: bounds of h / h_new.
    facc1: f64,
    facc2: f64,
    h_max: f64,
    /// Error norm of the last accepted (unshortened) step, at least 1e-4.
    pub err_old: f64,
    rejected_last: bool,
}

impl StepController {
    pub fn new(cfg: &DopriConfig, err_old: f64) -> Self {
        Self {
            expo1: 0.2 - cfg.beta * 0.75,
            beta: cfg.beta,
            safety: cfg.safety,
            facc1: 1.0 / cfg.fac_min,
            facc2: 1.0 / cfg.fac_max,
            h_max: cfg.h_max.unwrap_or(f64::INFINITY),
            err_old: if err_old.is_finite() && err_old > 0.0 {
                err_old
            } else {
                1e-4
            },
            rejected_last: false,
        }
    }

    /// Judge a step of size `h` with error norm `err` (finite). A step shortened to land on the
    /// end of the interval (`shortened`) does not update the memory: its error says little
    /// about the natural step.
    pub fn judge(&mut self, h: f64, err: f64, shortened: bool) -> Verdict {
        let fac11 = err.powf(self.expo1);
        if err <= 1.0 {
            let fac = (fac11 / self.err_old.powf(self.beta) / self.safety) // = h / h_opt
                .min(self.facc1)
                .max(self.facc2);
            let mut h_next = (h / fac).min(self.h_max);
            if !shortened {
                self.err_old = err.max(1e-4);
            }
            if self.rejected_last {
                h_next = h_next.min(h);
            }
            self.rejected_last = false;
            Verdict::Accept { h_next }
        } else {
            self.rejected_last = true;
            Verdict::Reject {
                h_next: h / self.facc1.min(fac11 / self.safety),
            }
        }
    }

    /// The proposal to remember after a last step shortened from `h_unclipped` to `h`: the
    /// unclipped proposal, unless the error shows it was too large, bounded by the asymptotic
    /// estimate h · safety · err^(−1/5) (independent of h when err ∝ h⁵).
    pub fn proposal_after_shortened(&self, h: f64, h_unclipped: f64, h_next: f64, err: f64) -> f64 {
        let h_opt = if err > 0.0 {
            h * self.safety * err.powf(-0.2)
        } else {
            f64::INFINITY
        };
        h_next.max(h_unclipped).min(h_opt).min(self.h_max)
    }
}
