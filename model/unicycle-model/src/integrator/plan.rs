//! The size of each attempted step: landing on the end of the interval, retrying after a
//! rejection.

use super::IntegratorError;

/// One attempted step from t: its size, shortened to land exactly on t1 (Hairer stretches by up
/// to 1 % to avoid a tiny final step).
pub struct StepPlan {
    pub h: f64,
    pub h_unclipped: f64,
    pub last: bool,
    pub t_new: f64,
}

impl StepPlan {
    pub fn new<E>(t: f64, h_unclipped: f64, t1: f64) -> Result<Self, IntegratorError<E>> {
        let last = t + 1.01 * h_unclipped >= t1;
        let h = if last { t1 - t } else { h_unclipped };
        let t_new = if last { t1 } else { t + h };
        if t_new == t {
            return Err(IntegratorError::StepSizeUnderflow { t, h });
        }
        Ok(Self {
            h,
            h_unclipped,
            last,
            t_new,
        })
    }

    pub fn shortened(&self) -> bool {
        self.h < self.h_unclipped
    }
}

/// The step to retry with after a rejection; an underflow when it is below 1e-14 |t|.
pub fn retry_step<E>(t: f64, t1: f64, h_next: f64) -> Result<f64, IntegratorError<E>> {
    let h_min = 1e-14 * t.abs().max(t1.abs());
    if h_next < h_min || t + h_next == t {
        Err(IntegratorError::StepSizeUnderflow { t, h: h_next })
    } else {
        Ok(h_next)
    }
}
