//! The equations of motion as printed in the paper's appendix (docs/spec/printed-model.md):
//! every printed term and number is kept (11.71 in A12, 11.7 in A21, ...), but the parameter-only
//! factors are multiplied out once per parameter set ([`Coeffs`]) and grouped their own way
//! (31·(m R r) for the printed 31 m R r), so the results equal the terms evaluated left to right
//! as printed up to rounding, not bit for bit. model/unicycle-model/tests/printed_literal.rs holds that literal
//! transcription and checks this code against it (within 1e-14 of each term's magnitude).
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

use crate::coordinates::RollPitch;
use crate::coordinates::{MassBias, BETA, PSI, THETA, XI};
use crate::dual::{F64Ops, Scalar};
use crate::params::RobotParams;

/// Sines, cosines and the paper's abbreviations P and N at one configuration.
/// Over f64 or, for derivatives, dual numbers ([`Scalar`]).
#[derive(Clone, Copy)]
struct Trig<S> {
    st: S,
    ct: S,
    sb: S,
    cb: S,
    sx: S,
    cx: S,
    /// P = sθ cθ + cθ².
    P: S,
    /// N = sθ cθ − cθ².
    N: S,
}

impl<S: Scalar> Trig<S> {
    #[inline]
    fn new(q: &Vector4<S>) -> Self {
        let (st, ct) = Scalar::sin_cos(q[THETA]);
        let RollPitch { sb, cb, sx, cx } = RollPitch::new(q);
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

    /// [sθ, cθ, sβ, cβ, sξ, cξ, P, N], for one-line unpacking where the terms read as printed
    /// (always inlined: the array is never built).
    #[inline(always)]
    fn parts(&self) -> [S; 8] {
        [
            self.st, self.ct, self.sb, self.cb, self.sx, self.cx, self.P, self.N,
        ]
    }
}

/// The parameter-only products and sums of the printed equations, computed once per parameter
/// set instead of at every evaluation: each is the parameter factor of a printed term (or a whole
/// parenthesised group), multiplied in its own order (`c031_mRr` = 31·(m R r)), so the
/// evaluations round differently from the terms written out left to right (see the module).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coeffs {
    p: RobotParams,
    mR2: f64,
    ms_L: f64,
    ms_LL: f64,
    ms_Lr: f64,
    ms_LR: f64,
    two_ms_L: f64,
    two_ms_Lr: f64,
    two_ms_LR: f64,
    ms_g: f64,
    ms_gL: f64,
    LL: f64,
    LR: f64,
    c031_mRr: f64,
    c062_mRr: f64,
    c117_mRr: f64,
    c1171_mRr: f64,
    c2342_mRr: f64,
    c038_mR2: f64,
    c117_mR2: f64,
    c213_mR2: f64,
    c234_mR2: f64,
    c585_mR2: f64,
    c2927_mR2: f64,
    c3313_mR2: f64,
    c3513_mR2: f64,
    c6626_mR2: f64,
    neg_c1171_mR2: f64,
    neg_c426_mR2: f64,
    c585_Iwx: f64,
    c213_Iwz: f64,
    neg_c213_Iwz: f64,
    m213_Rr: f64,
    m32_Rg: f64,
    m32_rg: f64,
    m32_gR: f64,
    /// a11: 2 M R r + 66.26 m R r + 2 m_s R r.
    a11_lead: f64,
    /// a11: I_Sx − I_Sz + I_Bx − I_Bz.
    inertia_diff: f64,
    /// a11: M R² + 51.22 m R² + m_s R².
    a11_cb: f64,
    /// The constant terms of a11, in their printed order.
    c32_Iwx: f64,
    c15_mR2: f64,
    M_rr: f64,
    c32_mrr: f64,
    ms_rr: f64,
    /// a22: I_Bz + 31 I_wz and (M + 15.96 m + m_s) R².
    a22_sb2: f64,
    a22_const: f64,
    a33: f64,
    a44: f64,
    /// h1: the two constant groups of the β̇ θ̇ sβ term.
    h1_bt_cb: f64,
    h1_bt_const: f64,
    /// h2: M R r + 2.13 m R r − 5.85 m R² + m_s R r and the cβ group of the θ̇² sβ term.
    h2_tt_const: f64,
    h2_tt_cb: f64,
}

impl Coeffs {
    pub fn new(p: &RobotParams) -> Self {
        let [M, m, m_s, R, r, L, I_Bz, I_Bx, I_wx, I_wz, I_Sx, I_Sz, g] = p.to_array();
        let mRr = m * R * r;
        let mR2 = m * R * R;
        let m32 = M + 32.0 * m + m_s;
        Self {
            p: *p,
            mR2,
            ms_L: m_s * L,
            ms_LL: m_s * L * L,
            ms_Lr: m_s * L * r,
            ms_LR: m_s * L * R,
            two_ms_L: 2.0 * m_s * L,
            two_ms_Lr: 2.0 * m_s * L * r,
            two_ms_LR: 2.0 * m_s * L * R,
            ms_g: m_s * g,
            ms_gL: m_s * g * L,
            LL: L * L,
            LR: L * R,
            c031_mRr: 31.0 * mRr,
            c062_mRr: 62.0 * mRr,
            c117_mRr: 11.7 * mRr,
            c1171_mRr: 11.71 * mRr,
            c2342_mRr: 23.42 * mRr,
            c038_mR2: 0.38 * mR2,
            c117_mR2: 11.7 * mR2,
            c213_mR2: 2.13 * mR2,
            c234_mR2: 23.4 * mR2,
            c585_mR2: 5.85 * mR2,
            c2927_mR2: 29.27 * mR2,
            c3313_mR2: 33.13 * mR2,
            c3513_mR2: 35.13 * mR2,
            c6626_mR2: 66.26 * mR2,
            neg_c1171_mR2: -11.71 * mR2,
            neg_c426_mR2: -4.26 * mR2,
            c585_Iwx: 5.85 * I_wx,
            c213_Iwz: 2.13 * I_wz,
            neg_c213_Iwz: -2.13 * I_wz,
            m213_Rr: (M + 2.13 * m + m_s) * R * r,
            m32_Rg: m32 * R * g,
            m32_rg: m32 * r * g,
            m32_gR: m32 * g * R,
            a11_lead: 2.0 * M * R * r + 66.26 * mRr + 2.0 * m_s * R * r,
            inertia_diff: I_Sx - I_Sz + I_Bx - I_Bz,
            a11_cb: M * R * R + 51.22 * mR2 + m_s * R * R,
            c32_Iwx: 32.0 * I_wx,
            c15_mR2: 15.0 * mR2,
            M_rr: M * r * r,
            c32_mrr: 32.0 * m * r * r,
            ms_rr: m_s * r * r,
            a22_sb2: I_Bz + 31.0 * I_wz,
            a22_const: (M + 15.96 * m + m_s) * R * R,
            a33: m_s * L * L + I_Sx,
            a44: M * r * r + 32.0 * m * r * r + m_s * r * r + 16.96 * I_wz + 15.04 * I_wx,
            h1_bt_cb: -2.0 * M * R * R - 2.0 * m_s * R * R - 102.45 * mR2 + 2.0 * I_Bz
                - 2.0 * I_Bx
                - 2.0 * I_Sx
                + 2.0 * I_Sz,
            h1_bt_const: 2.0 * M * R * r - 66.26 * mRr + 2.0 * m_s * R * r,
            h2_tt_const: M * R * r + 2.13 * mRr - 5.85 * mR2 + m_s * R * r,
            h2_tt_cb: M * R * R + 18.09 * mR2 + m_s * R * R + I_Sx - I_Sz + I_Bx - I_Bz,
        }
    }

    /// M(q) and h(q, q̇) with these coefficients (the trigonometry computed once). The same
    /// signature as [`Equations::mass_matrix_and_bias`](crate::robot::Equations), which
    /// dispatches to this one.
    #[inline]
    pub fn mass_matrix_and_bias(&self, q: &Vector4<f64>, qd: &Vector4<f64>) -> MassBias {
        self.mass_matrix_and_bias_of(q, qd)
    }

    /// [`Coeffs::mass_matrix_and_bias`] over any [`Scalar`]: over dual numbers the ε parts are
    /// the directional derivatives, the value parts bit for bit the f64 results.
    #[inline]
    pub fn mass_matrix_and_bias_of<S: Scalar>(
        &self,
        q: &Vector4<S>,
        qd: &Vector4<S>,
    ) -> (Matrix4<S>, Vector4<S>)
    where
        f64: F64Ops<S>,
    {
        let t = Trig::new(q);
        (mass_matrix_trig(self, &t), bias_trig(self, &t, qd))
    }
}

/// Mass matrix in canonical order (rows: equations of θ, ψ, β, ξ; columns: θ̈, ψ̈, β̈, ξ̈).
/// Not symmetric in general (the printed A12 and A21 differ, for instance).
#[inline]
pub fn mass_matrix(p: &RobotParams, q: &Vector4<f64>) -> Matrix4<f64> {
    mass_matrix_trig(&Coeffs::new(p), &Trig::new(q))
}

/// Velocity and gravity terms h(q, q̇) in canonical order (θ, ψ, β, ξ).
#[inline]
pub fn bias(p: &RobotParams, q: &Vector4<f64>, qd: &Vector4<f64>) -> Vector4<f64> {
    bias_trig(&Coeffs::new(p), &Trig::new(q), qd)
}

/// Both [`mass_matrix`] and [`bias`], sharing the trigonometry.
#[inline]
pub fn mass_matrix_and_bias(p: &RobotParams, q: &Vector4<f64>, qd: &Vector4<f64>) -> MassBias {
    Coeffs::new(p).mass_matrix_and_bias(q, qd)
}

#[inline(always)]
fn mass_matrix_trig<S: Scalar>(c: &Coeffs, t: &Trig<S>) -> Matrix4<S>
where
    f64: F64Ops<S>,
{
    let RobotParams {
        I_Bz, I_Sx, I_Sz, ..
    } = c.p;
    let mR2 = c.mR2;
    let [st, ct, sb, cb, sx, cx, P, N] = t.parts();
    let cb2 = cb * cb;
    let cx2 = cx * cx;
    let sb2 = sb * sb;

    let a11 = (c.a11_lead + c.two_ms_Lr * cx + c.inertia_diff * cb) * cb
        + c.a11_cb * cb
        + (c.ms_LL * cx2 + c.two_ms_LR * cx) * cb
        + I_Bz
        + c.c32_Iwx
        + I_Sz
        + c.c15_mR2
        + c.M_rr
        + c.c32_mrr
        + c.ms_LL
        + c.ms_rr
        - c.ms_LL * cx2;
    let a12 = (c.neg_c1171_mR2 * P * cb2 + c.c031_mRr * N - c.c038_mR2
        + c.c3313_mR2 * N * cb
        + c.c585_mR2 * P
        + c.ms_LR * sx)
        * sb;
    let a13 = c.p.m_s * (c.LL + c.LR * cx) * cb + I_Sx * cb + c.ms_Lr * cx;
    let a14 = (c.c1171_mRr * cb + c.c585_Iwx) * sb;

    let a21 = c.ms_LR * sx * sb + c.c031_mRr * N * sb + c.c3313_mR2 * N * sb * cb - c.c038_mR2 * sb
        + c.c585_mR2 * P * sb
        - c.c117_mR2 * P * cb2 * sb;
    let a22 = (c.a22_sb2 + mR2 * (66.26 * ct * ct + 4.26 * st * ct)) * sb2 + c.a22_const;
    let a23 = S::constant(0.0);
    let a24 = c.neg_c213_Iwz + c.m213_Rr * cb;

    let a31 = c.ms_Lr * cx + c.ms_LR * cx * cb + c.ms_LL * cb + I_Sx * cb;
    let a32 = S::constant(0.0);
    let a33 = S::constant(c.a33);
    let a34 = -c.ms_Lr * sx * sb;

    let a41 = (c.c117_mRr * cb + c.c585_Iwx) * sb;
    let a42 = c.m213_Rr * cb - c.c213_Iwz;
    let a43 = -c.ms_Lr * sx * sb;
    let a44 = S::constant(c.a44);

    let mut a = Matrix4::from_element(S::constant(0.0));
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

#[inline(always)]
fn bias_trig<S: Scalar>(c: &Coeffs, t: &Trig<S>, qd: &Vector4<S>) -> Vector4<S>
where
    f64: F64Ops<S>,
{
    let RobotParams { R, r, L, I_Sx, .. } = c.p;
    let mR2 = c.mR2;
    let [st, ct, sb, cb, sx, cx, P, N] = t.parts();
    let td = qd[THETA];
    let pd = qd[PSI];
    let bd = qd[BETA];
    let xd = qd[XI];
    let cb2 = cb * cb;
    let ct2 = ct * ct;
    let sb2 = sb * sb;
    let stct = st * ct;
    // 2 R of the printed 2 R cβ, the same product; written as a call because inside this
    // function `f64 * _` resolves to the bound's `f64 * S`.
    let two_R = <f64 as std::ops::Mul>::mul(2.0, R);

    let h1 = c.two_ms_L * (L * cx * sb2 - (R * cb + r) * cb) * td * xd * sx
        - c.ms_L * (r + R * cb) * xd * xd * sx
        + (c.h1_bt_cb * cb - c.h1_bt_const - c.two_ms_L * (r + two_R * cb + L * cx * cb) * cx)
            * bd
            * td
            * sb
        + (c.c2927_mR2 * P + c.c031_mRr * N - c.c038_mR2 - c.c3513_mR2 * P * cb2) * bd * bd * cb
        + (c.c213_mR2 * sb2
            + c.ms_LR * sx * cb
            + c.c3313_mR2 * stct
            + mR2 * (-62.0 * cb2 + 28.86) * ct2)
            * bd
            * bd
        - c.c117_mRr * bd * pd
        + (c.c2342_mRr * cb + c.c585_Iwx) * bd * pd * cb
        // I_Sx + m_s L² as printed; a33 is the same sum in the other (exactly equal) order.
        - c.a33 * bd * xd * sb
        + c.ms_gL * cx * cb * ct
        + c.m32_Rg * ct * cb
        - c.ms_gL * sx * st
        + c.m32_rg * ct;

    let h2 = (c.c117_mRr - c.c2342_mRr * cb2 - c.c585_Iwx * cb) * td * pd
        + ((c.c062_mRr + c.c6626_mR2 * cb) * P
            + c.ms_L * (two_R * cb + r) * cx
            + c.ms_LL * cx * cx * cb
            - c.c234_mR2 * (ct2 - stct) * cb2
            + c.h2_tt_const
            + c.c117_mR2 * (ct2 + cb2 - stct)
            + c.h2_tt_cb * cb)
            * td
            * td
            * sb
        + mR2 * (66.26 * ct2 + 4.26 * stct) * bd * bd * cb * sb
        + (c.two_ms_LR * cx + I_Sx + c.ms_LL) * td * xd * sb
        + c.ms_Lr * xd * pd * sx * cb
        + (c.neg_c426_mR2 * sb2 + mR2 * (8.53 * ct2 - 132.5 * stct) * sb2) * bd * td
        - c.m32_gR * st * sb
        - c.ms_gL * cx * sb * st;

    let h3 = -(c.two_ms_LR * cx + c.ms_LL + I_Sx) * bd * td * sb
        - c.ms_LL * td * td * sx * cx * sb2
        + c.ms_L * td * td * sx * cb * (r + R * cb)
        - c.ms_Lr * pd * bd * sx * cb
        + c.ms_g * (L * cx * ct - L * sx * cb * st);

    let h4 = -c.m213_Rr * bd * bd * sb - c.ms_Lr * xd * xd * cx * sb - c.ms_Lr * bd * xd * sx * cb
        + (c.c2342_mRr * cb2 - c.c117_mRr + c.c585_Iwx * cb) * bd * td;

    let mut h = Vector4::from_element(S::constant(0.0));
    h[THETA] = h1;
    h[BETA] = h2;
    h[XI] = h3;
    h[PSI] = h4;
    h
}
