//! The printed equations of motion (the appendix of the paper, docs/spec/printed-model.md)
//! transcribed literally, term by term and left to right as printed, in `V`s
//! (tests/common/literal.rs): shared by printed_literal.rs and the derivatives' test.
#![allow(dead_code, non_snake_case)] // the paper's symbols (M, m_s, I_Bz, A11, ...)

use nalgebra::{Vector2, Vector4};
use unicycle_model::params::RobotParams;
use unicycle_model::robot::{BETA, PSI, THETA, XI};

use crate::literal::V;

/// The paper's order (θ, β, ξ, ψ) → canonical index.
pub const PAPER: [usize; 4] = [THETA, BETA, XI, PSI];

/// sin and cos: the standard library's, or the model's own (within an ulp of it).
pub type SinCos = fn(f64) -> (f64, f64);

/// [sθ, cθ, sβ, cβ, sξ, cξ, P, N] with the printed abbreviations P = sθ cθ + cθ²,
/// N = sθ cθ − cθ².
pub fn tr(q: &Vector4<f64>, sin_cos: SinCos) -> [V; 8] {
    let (st, ct) = sin_cos(q[THETA]);
    let (sb, cb) = sin_cos(q[BETA]);
    let (sx, cx) = sin_cos(q[XI]);
    let [st, ct, sb, cb, sx, cx] = [st, ct, sb, cb, sx, cx].map(V::new);
    [st, ct, sb, cb, sx, cx, st * ct + ct * ct, st * ct - ct * ct]
}

/// The mass matrix as printed, rows and columns in the paper's order (θ, β, ξ, ψ).
pub fn a_printed(p: &RobotParams, q: &Vector4<f64>, sin_cos: SinCos) -> [[V; 4]; 4] {
    // The parameters as `V`s, named as printed.
    let [M, m, m_s, R, r, L, I_Bz, I_Bx, I_wx, I_wz, I_Sx, I_Sz, _] = p.to_array().map(V::new);
    let [st, ct, sb, cb, sx, cx, P, N] = tr(q, sin_cos);
    let zero = V::new(0.0);

    let A11 = (2.0 * M * R * r
        + 66.26 * m * R * r
        + 2.0 * m_s * R * r
        + 2.0 * m_s * L * r * cx
        + (I_Sx - I_Sz + I_Bx - I_Bz) * cb)
        * cb
        + (M * R * R + 51.22 * m * R * R + m_s * R * R) * cb
        + (m_s * L * L * cx * cx + 2.0 * m_s * L * R * cx) * cb
        + I_Bz
        + 32.0 * I_wx
        + I_Sz
        + 15.0 * m * R * R
        + M * r * r
        + 32.0 * m * r * r
        + m_s * L * L
        + m_s * r * r
        - m_s * L * L * cx * cx;
    let A12 = (-11.71 * m * R * R * P * cb * cb + 31.0 * m * R * r * N - 0.38 * m * R * R
        + 33.13 * m * R * R * N * cb
        + 5.85 * m * R * R * P
        + m_s * L * R * sx)
        * sb;
    let A13 = m_s * (L * L + L * R * cx) * cb + I_Sx * cb + m_s * L * r * cx;
    let A14 = (11.71 * m * R * r * cb + 5.85 * I_wx) * sb;

    let A21 = m_s * L * R * sx * sb + 31.0 * m * R * r * N * sb + 33.13 * m * R * R * N * sb * cb
        - 0.38 * m * R * R * sb
        + 5.85 * m * R * R * P * sb
        - 11.7 * m * R * R * P * cb * cb * sb;
    let A22 = (I_Bz + 31.0 * I_wz + m * R * R * (66.26 * ct * ct + 4.26 * st * ct)) * sb * sb
        + (M + 15.96 * m + m_s) * R * R;
    let A23 = zero;
    let A24 = -2.13 * I_wz + (M + 2.13 * m + m_s) * R * r * cb;

    let A31 = m_s * L * r * cx + m_s * L * R * cx * cb + m_s * L * L * cb + I_Sx * cb;
    let A32 = zero;
    let A33 = m_s * L * L + I_Sx;
    let A34 = -m_s * L * r * sx * sb;

    let A41 = (11.7 * m * R * r * cb + 5.85 * I_wx) * sb;
    let A42 = (M + 2.13 * m + m_s) * R * r * cb - 2.13 * I_wz;
    let A43 = -m_s * L * r * sx * sb;
    let A44 = M * r * r + 32.0 * m * r * r + m_s * r * r + 16.96 * I_wz + 15.04 * I_wx;

    [
        [A11, A12, A13, A14],
        [A21, A22, A23, A24],
        [A31, A32, A33, A34],
        [A41, A42, A43, A44],
    ]
}

/// The velocity and gravity terms as printed, in the paper's order (θ, β, ξ, ψ).
pub fn h_printed(p: &RobotParams, q: &Vector4<f64>, qd: &Vector4<f64>, sin_cos: SinCos) -> [V; 4] {
    // The parameters as `V`s, named as printed.
    let [M, m, m_s, R, r, L, I_Bz, I_Bx, I_wx, _, I_Sx, I_Sz, g] = p.to_array().map(V::new);
    let [st, ct, sb, cb, sx, cx, P, N] = tr(q, sin_cos);
    let td = V::new(qd[THETA]);
    let bd = V::new(qd[BETA]);
    let xd = V::new(qd[XI]);
    let pd = V::new(qd[PSI]);

    let h1 = 2.0 * m_s * L * (L * cx * sb * sb - (R * cb + r) * cb) * td * xd * sx
        - m_s * L * (r + R * cb) * xd * xd * sx
        + ((-2.0 * M * R * R - 2.0 * m_s * R * R - 102.45 * m * R * R + 2.0 * I_Bz
            - 2.0 * I_Bx
            - 2.0 * I_Sx
            + 2.0 * I_Sz)
            * cb
            - (2.0 * M * R * r - 66.26 * m * R * r + 2.0 * m_s * R * r)
            - 2.0 * m_s * L * (r + 2.0 * R * cb + L * cx * cb) * cx)
            * bd
            * td
            * sb
        + (29.27 * m * R * R * P + 31.0 * m * R * r * N
            - 0.38 * m * R * R
            - 35.13 * m * R * R * P * cb * cb)
            * bd
            * bd
            * cb
        + (2.13 * m * R * R * sb * sb
            + m_s * L * R * sx * cb
            + 33.13 * m * R * R * st * ct
            + m * R * R * (-62.0 * cb * cb + 28.86) * ct * ct)
            * bd
            * bd
        - 11.7 * m * R * r * bd * pd
        + (23.42 * m * R * r * cb + 5.85 * I_wx) * bd * pd * cb
        - (I_Sx + m_s * L * L) * bd * xd * sb
        + m_s * g * L * cx * cb * ct
        + (M + 32.0 * m + m_s) * R * g * ct * cb
        - m_s * g * L * sx * st
        + (M + 32.0 * m + m_s) * r * g * ct;

    let h2 = (11.7 * m * R * r - 23.42 * m * R * r * cb * cb - 5.85 * I_wx * cb) * td * pd
        + ((62.0 * m * R * r + 66.26 * m * R * R * cb) * P
            + m_s * L * (2.0 * R * cb + r) * cx
            + m_s * L * L * cx * cx * cb
            - 23.4 * m * R * R * (ct * ct - ct * st) * cb * cb
            + (M * R * r + 2.13 * m * R * r - 5.85 * m * R * R + m_s * R * r)
            + 11.7 * m * R * R * (ct * ct + cb * cb - ct * st)
            + (M * R * R + 18.09 * m * R * R + m_s * R * R + I_Sx - I_Sz + I_Bx - I_Bz) * cb)
            * td
            * td
            * sb
        + m * R * R * (66.26 * ct * ct + 4.26 * st * ct) * bd * bd * cb * sb
        + (2.0 * m_s * L * R * cx + I_Sx + m_s * L * L) * td * xd * sb
        + m_s * L * r * xd * pd * sx * cb
        + (-4.26 * m * R * R * sb * sb + m * R * R * (8.53 * ct * ct - 132.5 * ct * st) * sb * sb)
            * bd
            * td
        - (M + 32.0 * m + m_s) * g * R * st * sb
        - m_s * g * L * cx * sb * st;

    let h3 = -(2.0 * m_s * L * R * cx + m_s * L * L + I_Sx) * bd * td * sb
        - m_s * L * L * td * td * sx * cx * sb * sb
        + m_s * L * td * td * sx * cb * (r + R * cb)
        - m_s * L * r * pd * bd * sx * cb
        + m_s * g * (L * cx * ct - L * sx * cb * st);

    let h4 = -(M + 2.13 * m + m_s) * R * r * bd * bd * sb
        - m_s * L * r * xd * xd * cx * sb
        - m_s * L * r * bd * xd * sx * cb
        + (23.42 * m * R * r * cb * cb - 11.7 * m * R * r + 5.85 * I_wx * cb) * bd * td;

    [h1, h2, h3, h4]
}

/// τ = (T_θ, −T_ψ, −T_θ, T_ψ) in the paper's order.
pub fn tau_printed(t: &Vector2<f64>) -> [V; 4] {
    [V::new(t[0]), V::new(-t[1]), V::new(-t[0]), V::new(t[1])]
}
