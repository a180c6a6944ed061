//! One interface over the two model variants: the integrator, the motors, the controllers and the
//! FMU code call this and never care which variant runs.
//!
//! Coordinates are always in the paper's state order q = (θ, ψ, β, ξ). Row i of the mass matrix
//! is the equation of motion of coordinate i, so that `M(q) q̈ + h(q, q̇) = τ` with
//! `τ = B (T_θ, T_ψ)`.

use nalgebra::{Matrix2x4, Matrix4, Matrix4x2, Vector2, Vector4};
use serde::{Deserialize, Serialize};

use crate::dual::Dual;
use crate::linear::{solve4, Lu4};
use crate::params::RobotParams;
use crate::{consistent, printed};

pub use crate::coordinates::{MassBias, BETA, PSI, THETA, XI};

/// Which equations of motion describe the robot.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum Variant {
    /// The paper's appendix, term by term as printed (docs/spec/printed-model.md).
    #[default]
    Printed,
    /// The first-principles model of docs/spec/consistent-model.md.
    Consistent,
}

impl Variant {
    /// The variant of the FMUs' `equations` parameter: 2 = consistent, anything else (1) = printed.
    pub fn from_number(model: i32) -> Self {
        if model == 2 {
            Self::Consistent
        } else {
            Self::Printed
        }
    }
}

/// The robot without its motors.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Robot {
    pub variant: Variant,
    pub params: RobotParams,
}

impl Robot {
    pub fn new(variant: Variant, params: RobotParams) -> Self {
        Self { variant, params }
    }

    /// Mass matrix M(q) (rows: equations of θ, ψ, β, ξ; columns: θ̈, ψ̈, β̈, ξ̈).
    pub fn mass_matrix(&self, q: &Vector4<f64>) -> Matrix4<f64> {
        match self.variant {
            Variant::Printed => printed::mass_matrix(&self.params, q),
            Variant::Consistent => consistent::mass_matrix(&self.params, q),
        }
    }

    /// Velocity and gravity terms h(q, q̇).
    pub fn bias(&self, q: &Vector4<f64>, qd: &Vector4<f64>) -> Vector4<f64> {
        match self.variant {
            Variant::Printed => printed::bias(&self.params, q, qd),
            Variant::Consistent => consistent::bias(&self.params, q, qd),
        }
    }

    /// M(q) and h(q, q̇) together (the trigonometry is computed once).
    pub fn mass_matrix_and_bias(&self, q: &Vector4<f64>, qd: &Vector4<f64>) -> MassBias {
        self.equations().mass_matrix_and_bias(q, qd)
    }

    /// The equations of this variant with their parameter-only coefficients computed now: build
    /// them once for many evaluations at the same parameters (an integration step).
    pub fn equations(&self) -> Equations {
        match self.variant {
            Variant::Printed => Equations::Printed(printed::Coeffs::new(&self.params)),
            Variant::Consistent => Equations::Consistent(consistent::Derived::new(&self.params)),
        }
    }

    /// B with τ = B (T_θ, T_ψ): (T_θ, T_ψ, −T_ψ, −T_θ) in both variants.
    pub fn torque_matrix(&self) -> Matrix4x2<f64> {
        let mut b = Matrix4x2::zeros();
        b[(THETA, 0)] = 1.0;
        b[(PSI, 1)] = 1.0;
        b[(BETA, 1)] = -1.0;
        b[(XI, 0)] = -1.0;
        b
    }

    /// W with the rates the two motors turn, (motor 1, motor 2) = W q̇, before the gear:
    /// printed (ψ̇, θ̇); consistent (ψ̇ − β̇, θ̇ − ξ̇). Motor shaft speeds are ω = −W q̇ / n.
    pub fn motor_rate_map(&self) -> Matrix2x4<f64> {
        let mut w = Matrix2x4::zeros();
        w[(0, PSI)] = 1.0;
        w[(1, THETA)] = 1.0;
        if self.variant == Variant::Consistent {
            w[(0, BETA)] = -1.0;
            w[(1, XI)] = -1.0;
        }
        w
    }

    /// Diagonal entries of the mass matrix for β and ξ at q = 0 (printed: A22 and A33;
    /// consistent: M_ββ and M_ξξ): the nominal A_2 = diag(·,·) of the adaptive controller's
    /// g_i = R_a k_m⁻¹ n A_2,ii.
    pub fn nominal_roll_pitch_inertia(&self) -> (f64, f64) {
        let m = self.mass_matrix(&Vector4::zeros());
        (m[(BETA, BETA)], m[(XI, XI)])
    }
}

/// One variant's equations of motion with their parameter-only coefficients precomputed
/// ([`Robot::equations`]); the results are bit for bit those of the [`Robot`] methods.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(clippy::large_enum_variant)] // one per plant instance, in its cache; a Box would allocate
pub enum Equations {
    Printed(printed::Coeffs),
    Consistent(consistent::Derived),
}

impl Equations {
    /// M(q) and h(q, q̇).
    #[inline]
    pub fn mass_matrix_and_bias(&self, q: &Vector4<f64>, qd: &Vector4<f64>) -> MassBias {
        match self {
            Self::Printed(c) => c.mass_matrix_and_bias(q, qd),
            Self::Consistent(d) => d.mass_matrix_and_bias(q, qd),
        }
    }

    /// M(q), h(q, q̇) (bit for bit [`Equations::mass_matrix_and_bias`]) and their directional
    /// derivatives along (dq, dq̇): (value, tangent), from one evaluation over dual numbers.
    #[inline]
    pub fn mass_matrix_and_bias_tangent(
        &self,
        q: &Vector4<f64>,
        qd: &Vector4<f64>,
        dq: &Vector4<f64>,
        dqd: &Vector4<f64>,
    ) -> (MassBias, MassBias) {
        let qs = Vector4::from_fn(|i, _| Dual::new(q[i], dq[i]));
        let qds = Vector4::from_fn(|i, _| Dual::new(qd[i], dqd[i]));
        let (m, h) = match self {
            Self::Printed(c) => c.mass_matrix_and_bias_of(&qs, &qds),
            Self::Consistent(d) => d.mass_matrix_and_bias_of(&qs, &qds),
        };
        (
            (m.map(|v| v.re), h.map(|v| v.re)),
            (m.map(|v| v.eps), h.map(|v| v.eps)),
        )
    }

    /// q̈ for given wheel torques (T_θ, T_ψ); `Err` when M(q) is singular or the result is not
    /// finite. For one evaluation: `robot.equations().accelerations(q, qd, torque)`.
    #[inline]
    pub fn accelerations(
        &self,
        q: &Vector4<f64>,
        qd: &Vector4<f64>,
        torque: &Vector2<f64>,
    ) -> Result<Vector4<f64>, DynamicsError> {
        let mb = self.mass_matrix_and_bias(q, qd);
        solve_accelerations(&mb.0, &(generalized_forces(torque) - mb.1))
    }
}

/// What the equations of a robot are built from, bit for bit: its variant and every parameter.
/// Exhaustive by construction: [`Key::of`] names every field of [`Robot`] (no `..`) and
/// [`RobotParams::to_array`] every parameter, so a new field does not compile until it is part
/// of the key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Key {
    variant: Variant,
    params: [u64; RobotParams::COUNT],
}

impl Key {
    #[inline]
    fn of(robot: &Robot) -> Self {
        let Robot { variant, params } = robot;
        Self {
            variant: *variant,
            params: params.to_array().map(f64::to_bits),
        }
    }
}

/// [`Robot::equations`] remembered for the robot they were built for, rebuilt only when the
/// variant or a parameter changed (bit for bit: a parameter set to −0.0 instead of 0.0 counts as
/// changed, the same NaN does not).
#[derive(Clone, Copy, Debug)]
pub struct EquationsCache {
    key: Key,
    equations: Equations,
}

impl Default for EquationsCache {
    fn default() -> Self {
        let robot = Robot::default();
        Self {
            key: Key::of(&robot),
            equations: robot.equations(),
        }
    }
}

/// Two caches are equal when they hold the equations of the same robot (bit for bit); the
/// equations are a function of that key, so this is equality of the contents. A struct that
/// holds a cache and derives `PartialEq` compares it too: a copy restored without its cache
/// (default) differs until its first refresh.
impl PartialEq for EquationsCache {
    fn eq(&self, other: &Self) -> bool {
        self.key == other.key
    }
}

impl EquationsCache {
    /// Make the cache hold the equations of `robot`; `true` when they had to be rebuilt (a miss).
    pub fn refresh(&mut self, robot: &Robot) -> bool {
        let key = Key::of(robot);
        let miss = self.key != key;
        if miss {
            *self = Self {
                key,
                equations: robot.equations(),
            };
        }
        miss
    }

    /// The equations of the robot of the last [`EquationsCache::refresh`], borrowed (they are
    /// some hundred bytes: a copy per step costs).
    pub fn current(&self) -> &Equations {
        &self.equations
    }

    /// The cached equations if they are `robot`'s (bit for bit), without rebuilding: for a
    /// caller that cannot refresh the cache (it holds it shared).
    pub fn current_for(&self, robot: &Robot) -> Option<&Equations> {
        (self.key == Key::of(robot)).then_some(&self.equations)
    }
}

pub use crate::linear::SINGULAR_PIVOT;

/// τ = B (T_θ, T_ψ) = (T_θ, T_ψ, −T_ψ, −T_θ), written out (the hot path; [`Robot::torque_matrix`]
/// is B itself).
#[inline]
pub fn generalized_forces(torque: &Vector2<f64>) -> Vector4<f64> {
    let mut tau = Vector4::zeros();
    tau[THETA] = torque[0];
    tau[PSI] = torque[1];
    tau[BETA] = -torque[1];
    tau[XI] = -torque[0];
    tau
}

/// Solve `a q̈ = rhs` by LU with partial pivoting (stack only). `Err(NonFinite)` when `a`, `rhs`
/// or the solution is NaN or infinite (checked in that order, so the message names the first),
/// `Err(SingularMassMatrix)` when a pivot of its LU factorization is below [`SINGULAR_PIVOT`]
/// times its largest entry.
///
/// The inputs are checked only when the fast path fails: an infinite entry of `a` makes its
/// largest entry infinite and so every pivot "small" (the factorization fails), and a NaN or
/// infinite entry of `a` or `rhs` reaches the solution through the arithmetic (the only
/// comparisons are in the pivot search and cannot drop an entry), so a finite solution from a
/// successful factorization means finite inputs.
#[inline]
pub fn solve_accelerations(
    a: &Matrix4<f64>,
    rhs: &Vector4<f64>,
) -> Result<Vector4<f64>, DynamicsError> {
    if let Ok(qdd) = solve4(a, rhs) {
        if all_finite(qdd.as_slice()) {
            return Ok(qdd);
        }
    }
    Err(why_unsolvable(a, rhs))
}

/// [`solve_accelerations`] of `a q̈ = rhs` (the same result and errors, bit for bit) and the
/// tangent of q̈ for the tangents `da`, `drhs` of `a` and `rhs`: differentiating `a q̈ = rhs`
/// gives `a dq̈ = drhs − da q̈`, one more solve on the same factors.
#[inline]
pub fn solve_accelerations_tangent(
    a: &Matrix4<f64>,
    rhs: &Vector4<f64>,
    da: &Matrix4<f64>,
    drhs: &Vector4<f64>,
) -> Result<(Vector4<f64>, Vector4<f64>), DynamicsError> {
    // Lu4::factor then solve is solve4 bit for bit (tests/linear_lu.rs); the factors are kept.
    if let Ok(lu) = Lu4::factor(a) {
        let qdd = lu.solve(rhs);
        if all_finite(qdd.as_slice()) {
            return Ok((qdd, lu.solve(&(drhs - da * qdd))));
        }
    }
    Err(why_unsolvable(a, rhs))
}

/// Why [`solve_accelerations`] failed; out of line, so that the success path inlines.
#[cold]
#[inline(never)]
fn why_unsolvable(a: &Matrix4<f64>, rhs: &Vector4<f64>) -> DynamicsError {
    if !all_finite(a.as_slice()) {
        return DynamicsError::NonFinite("mass matrix");
    }
    if !all_finite(rhs.as_slice()) {
        return DynamicsError::NonFinite("generalized forces");
    }
    match Lu4::factor(a) {
        Err(_) => DynamicsError::SingularMassMatrix,
        Ok(_) => DynamicsError::NonFinite("accelerations"),
    }
}

/// One branch-free pass: `v · 0` is 0 for a finite v and NaN for ±inf and NaN.
#[inline]
pub fn all_finite(values: &[f64]) -> bool {
    values.iter().fold(0.0, |acc, v| acc + v * 0.0) == 0.0
}

/// Why the equations of motion could not be solved.
#[derive(Clone, Debug, PartialEq)]
pub enum DynamicsError {
    /// The (mass + reflected motor inertia) matrix could not be factorized.
    SingularMassMatrix,
    /// A computed quantity was NaN or infinite.
    NonFinite(&'static str),
}

impl std::fmt::Display for DynamicsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::SingularMassMatrix => write!(f, "the mass matrix is singular"),
            Self::NonFinite(what) => write!(f, "{what} is not finite"),
        }
    }
}

impl std::error::Error for DynamicsError {}
