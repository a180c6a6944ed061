//! Sine and cosine of the roll β and the pitch ξ at one configuration: both model variants need
//! them, each once per evaluation.

use nalgebra::Vector4;

use crate::coordinates::{BETA, XI};

#[derive(Clone, Copy)]
pub(crate) struct RollPitch {
    pub sb: f64,
    pub cb: f64,
    pub sx: f64,
    pub cx: f64,
}

impl RollPitch {
    #[inline(always)]
    pub fn new(q: &Vector4<f64>) -> Self {
        let (sb, cb) = q[BETA].sin_cos();
        let (sx, cx) = q[XI].sin_cos();
        Self { sb, cb, sx, cx }
    }
}
