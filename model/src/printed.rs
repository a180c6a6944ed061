//! The equations of motion exactly as printed in the paper's appendix (shared/spec/model.md,
//! section 1), every coefficient kept as printed (11.71 in A12, 11.7 in A21, ...).
//!
//! The paper writes its equations in the order (θ, β, ξ, ψ), with the columns of the mass matrix
//! in that order too. Here the rows and the columns are permuted into the canonical order
//! q = (θ, ψ, β, ξ): paper equation 1 (θ) is row [`THETA`], equation 2 (β) row [`BETA`],
//! equation 3 (ξ) row [`XI`], equation 4 (ψ) row [`PSI`]; the paper's A_ij is
//! `M[(row of i, column of j)]`. With this, `M q̈ + h = τ`, τ = (T_θ, T_ψ, −T_ψ, −T_θ).
//!
//! The functions are on the integrator's hot path: no allocation, each sine and cosine once.
#![allow(non_snake_case)] // the paper's symbols (M, m_s, I_Bz, A11, ...)

use nalgebra::{Matrix4, Vector4};

use crate::coordinates::{BETA, PSI, THETA, XI};
use crate::params::RobotParams;

/// Sines, cosines and the paper's abbreviations P and N at one configuration.
#[derive(Clone, Copy)]
struct Trig {
    st: f64,
    ct: f64,
    sb: f64,
    cb: f64,
    sx: f64,
    cx: f64,
    /// P = sθ cθ + cθ².
    P: f64,
    /// N = sθ cθ − cθ².
    N: f64,
}

impl Trig {
    #[inline]
    fn new(q: &Vector4<f64>) -> Self {
        let (st, ct) = q[THETA].sin_cos();
        let (sb, cb) = q[BETA].sin_cos();
        let (sx, cx) = q[XI].sin_cos();
        let stct = st * ct;
        let ct2 = ct * ct;
        Self {
            st,
            ct,
            sb,
            cb,
            sx,
            cx,
            P: stct + ct2,
            N: stct - ct2,
        }
    }
}

/// Mass matrix in canonical order (rows: equations of θ, ψ, β, ξ; columns: θ̈, ψ̈, β̈, ξ̈).
/// Not symmetric in general (the printed A12 and A21 differ, for instance).
#[inline]
pub fn mass_matrix(p: &RobotParams, q: &Vector4<f64>) -> Matrix4<f64> {
    mass_matrix_trig(p, &Trig::new(q))
}

/// Velocity and gravity terms h(q, q̇) in canonical order (θ, ψ, β, ξ).
#[inline]
pub fn bias(p: &RobotParams, q: &Vector4<f64>, qd: &Vector4<f64>) -> Vector4<f64> {
    bias_trig(p, &Trig::new(q), qd)
}

/// Both [`mass_matrix`] and [`bias`], sharing the trigonometry.
#[inline]
pub fn mass_matrix_and_bias(
    p: &RobotParams,
    q: &Vector4<f64>,
    qd: &Vector4<f64>,
) -> (Matrix4<f64>, Vector4<f64>) {
    let t = Trig::new(q);
    (mass_matrix_trig(p, &t), bias_trig(p, &t, qd))
}

fn mass_matrix_trig(p: &RobotParams, t: &Trig) -> Matrix4<f64> {
    let RobotParams {
        M,
        m,
        m_s,
        R,
        r,
        L,
        I_Bz,
        I_Bx,
        I_wx,
        I_wz,
        I_Sx,
        I_Sz,
        ..
    } = *p;
    let Trig {
        st,
        ct,
        sb,
        cb,
        sx,
        cx,
        P,
        N,
    } = *t;
    let mRr = m * R * r;
    let mR2 = m * R * R;
    let cb2 = cb * cb;
    let cx2 = cx * cx;
    let sb2 = sb * sb;

    let a11 = (2.0 * M * R * r
        + 66.26 * mRr
        + 2.0 * m_s * R * r
        + 2.0 * m_s * L * r * cx
        + (I_Sx - I_Sz + I_Bx - I_Bz) * cb)
        * cb
        + (M * R * R + 51.22 * mR2 + m_s * R * R) * cb
        + (m_s * L * L * cx2 + 2.0 * m_s * L * R * cx) * cb
        + I_Bz
        + 32.0 * I_wx
        + I_Sz
        + 15.0 * mR2
        + M * r * r
        + 32.0 * m * r * r
        + m_s * L * L
        + m_s * r * r
        - m_s * L * L * cx2;
    let a12 = (-11.71 * mR2 * P * cb2 + 31.0 * mRr * N - 0.38 * mR2
        + 33.13 * mR2 * N * cb
        + 5.85 * mR2 * P
        + m_s * L * R * sx)
        * sb;
    let a13 = m_s * (L * L + L * R * cx) * cb + I_Sx * cb + m_s * L * r * cx;
    let a14 = (11.71 * mRr * cb + 5.85 * I_wx) * sb;

    let a21 = m_s * L * R * sx * sb + 31.0 * mRr * N * sb + 33.13 * mR2 * N * sb * cb
        - 0.38 * mR2 * sb
        + 5.85 * mR2 * P * sb
        - 11.7 * mR2 * P * cb2 * sb;
    let a22 = (I_Bz + 31.0 * I_wz + mR2 * (66.26 * ct * ct + 4.26 * st * ct)) * sb2
        + (M + 15.96 * m + m_s) * R * R;
    let a23 = 0.0;
    let a24 = -2.13 * I_wz + (M + 2.13 * m + m_s) * R * r * cb;

    let a31 = m_s * L * r * cx + m_s * L * R * cx * cb + m_s * L * L * cb + I_Sx * cb;
    let a32 = 0.0;
    let a33 = m_s * L * L + I_Sx;
    let a34 = -m_s * L * r * sx * sb;

    let a41 = (11.7 * mRr * cb + 5.85 * I_wx) * sb;
    let a42 = (M + 2.13 * m + m_s) * R * r * cb - 2.13 * I_wz;
    let a43 = -m_s * L * r * sx * sb;
    let a44 = M * r * r + 32.0 * m * r * r + m_s * r * r + 16.96 * I_wz + 15.04 * I_wx;

    let mut a = Matrix4::zeros();
    // Paper rows/columns (θ, β, ξ, ψ) → canonical indices.
    const IDX: [usize; 4] = [THETA, BETA, XI, PSI];
    let printed = [
        [a11, a12, a13, a14],
        [a21, a22, a23, a24],
        [a31, a32, a33, a34],
        [a41, a42, a43, a44],
    ];
    for (i, row) in printed.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            a[(IDX[i], IDX[j])] = *v;
        }
    }
    a
}

fn bias_trig(p: &RobotParams, t: &Trig, qd: &Vector4<f64>) -> Vector4<f64> {
    let RobotParams {
        M,
        m,
        m_s,
        R,
        r,
        L,
        I_Bz,
        I_Bx,
        I_wx,
        I_Sx,
        I_Sz,
        g,
        ..
    } = *p;
    let Trig {
        st,
        ct,
        sb,
        cb,
        sx,
        cx,
        P,
        N,
    } = *t;
    let td = qd[THETA];
    let pd = qd[PSI];
    let bd = qd[BETA];
    let xd = qd[XI];
    let mRr = m * R * r;
    let mR2 = m * R * R;
    let cb2 = cb * cb;
    let ct2 = ct * ct;
    let sb2 = sb * sb;
    let stct = st * ct;
    let m32 = M + 32.0 * m + m_s;

    let h1 = 2.0 * m_s * L * (L * cx * sb2 - (R * cb + r) * cb) * td * xd * sx
        - m_s * L * (r + R * cb) * xd * xd * sx
        + ((-2.0 * M * R * R - 2.0 * m_s * R * R - 102.45 * mR2 + 2.0 * I_Bz
            - 2.0 * I_Bx
            - 2.0 * I_Sx
            + 2.0 * I_Sz)
            * cb
            - (2.0 * M * R * r - 66.26 * mRr + 2.0 * m_s * R * r)
            - 2.0 * m_s * L * (r + 2.0 * R * cb + L * cx * cb) * cx)
            * bd
            * td
            * sb
        + (29.27 * mR2 * P + 31.0 * mRr * N - 0.38 * mR2 - 35.13 * mR2 * P * cb2) * bd * bd * cb
        + (2.13 * mR2 * sb2
            + m_s * L * R * sx * cb
            + 33.13 * mR2 * stct
            + mR2 * (-62.0 * cb2 + 28.86) * ct2)
            * bd
            * bd
        - 11.7 * mRr * bd * pd
        + (23.42 * mRr * cb + 5.85 * I_wx) * bd * pd * cb
        - (I_Sx + m_s * L * L) * bd * xd * sb
        + m_s * g * L * cx * cb * ct
        + m32 * R * g * ct * cb
        - m_s * g * L * sx * st
        + m32 * r * g * ct;

    let h2 = (11.7 * mRr - 23.42 * mRr * cb2 - 5.85 * I_wx * cb) * td * pd
        + ((62.0 * mRr + 66.26 * mR2 * cb) * P
            + m_s * L * (2.0 * R * cb + r) * cx
            + m_s * L * L * cx * cx * cb
            - 23.4 * mR2 * (ct2 - stct) * cb2
            + (M * R * r + 2.13 * mRr - 5.85 * mR2 + m_s * R * r)
            + 11.7 * mR2 * (ct2 + cb2 - stct)
            + (M * R * R + 18.09 * mR2 + m_s * R * R + I_Sx - I_Sz + I_Bx - I_Bz) * cb)
            * td
            * td
            * sb
        + mR2 * (66.26 * ct2 + 4.26 * stct) * bd * bd * cb * sb
        + (2.0 * m_s * L * R * cx + I_Sx + m_s * L * L) * td * xd * sb
        + m_s * L * r * xd * pd * sx * cb
        + (-4.26 * mR2 * sb2 + mR2 * (8.53 * ct2 - 132.5 * stct) * sb2) * bd * td
        - m32 * g * R * st * sb
        - m_s * g * L * cx * sb * st;

    let h3 = -(2.0 * m_s * L * R * cx + m_s * L * L + I_Sx) * bd * td * sb
        - m_s * L * L * td * td * sx * cx * sb2
        + m_s * L * td * td * sx * cb * (r + R * cb)
        - m_s * L * r * pd * bd * sx * cb
        + m_s * g * (L * cx * ct - L * sx * cb * st);

    let h4 = -(M + 2.13 * m + m_s) * R * r * bd * bd * sb
        - m_s * L * r * xd * xd * cx * sb
        - m_s * L * r * bd * xd * sx * cb
        + (23.42 * mRr * cb2 - 11.7 * mRr + 5.85 * I_wx * cb) * bd * td;

    let mut h = Vector4::zeros();
    h[THETA] = h1;
    h[BETA] = h2;
    h[XI] = h3;
    h[PSI] = h4;
    h
}
