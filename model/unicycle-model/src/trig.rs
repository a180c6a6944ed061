//! The sin_cos the model variants use (for β, ξ and the printed model's θ): the model's own, so
//! that its bits are the same on every platform.

/// π/2 in three parts: the first two have 33 significant bits, so k·PIO2_1 and k·PIO2_2 are
/// exact for |k| < 2^20 (Cody and Waite's reduction).
const PIO2_1: f64 = 1.5707963267341256;
const PIO2_2: f64 = 6.077100506303966e-11;
const PIO2_3: f64 = 2.0222662487959506e-21;
/// Beyond this the standard library takes over (the model's angles stay far below it).
const REDUCED_UP_TO: f64 = 1e5;

/// Taylor coefficients (-1)^n / (2n+1)!, n = 1..8, and (-1)^n / (2n)!, n = 2..9: on
/// |r| <= π/4 the first term left out is below 1e-19 of the result.
const SIN: [f64; 8] = [
    -0.16666666666666666,
    0.008333333333333333,
    -0.0001984126984126984,
    2.7557319223985893e-06,
    -2.505210838544172e-08,
    1.6059043836821613e-10,
    -7.647163731819816e-13,
    2.8114572543455206e-15,
];
const COS: [f64; 8] = [
    0.041666666666666664,
    -0.001388888888888889,
    2.48015873015873e-05,
    -2.755731922398589e-07,
    2.08767569878681e-09,
    -1.1470745597729725e-11,
    4.779477332387385e-14,
    -1.5619206968586225e-16,
];

/// Starts from the last coefficient rather than from 0·z + c[7]: the same bits for the finite z
/// the kernel sees, two operations fewer (the compiler may not drop 0·z, which is NaN for
/// infinite z).
#[inline(always)]
fn horner(z: f64, c: &[f64; 8]) -> f64 {
    c[..7].iter().rev().fold(c[7], |acc, &ci| acc * z + ci)
}

/// sin and cos of r, |r| <= π/4.
#[inline(always)]
fn kernel(r: f64) -> (f64, f64) {
    let z = r * r;
    if z == 0.0 {
        // r is ±0 or so small that sin r = r (keeps the sign of -0).
        return (r, 1.0);
    }
    let sin = r + r * z * horner(z, &SIN);
    // 1 - z/2 rounded, then what that rounding lost, then the rest (keeps cos within an ulp).
    let half = 0.5 * z;
    let w = 1.0 - half;
    let cos = w + (((1.0 - w) - half) + z * z * horner(z, &COS));
    (sin, cos)
}

/// `y.round()` (half away from zero) for |y| < 2^51, without the call to libm's `round` that
/// the baseline x86-64 target makes (SSE2 has no rounding instruction): adding 1.5·2^52 rounds
/// to an integer, ties to even, and subtracting it again is exact; a tie that went down (to
/// even) goes up instead.
#[inline(always)]
fn round_half_away(y: f64) -> f64 {
    const SHIFT: f64 = 6_755_399_441_055_744.0;
    let a = y.abs();
    let n = (a + SHIFT) - SHIFT;
    let n = if a - n == 0.5 { n + 1.0 } else { n };
    n.copysign(y)
}

/// `x.sin_cos()` within one unit in the last place of the standard library's (tested), for about
/// two thirds of libm's instructions on the model's angles (callgrind: the plant's 1 ms step went
/// from 9,963 to 9,232 with three of these per evaluation): one reduction to |r| <= π/4 and two
/// short polynomials. The common case |x| <= π/4 inlines into the equations; the reduction
/// stays a call of its own.
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= std::f64::consts::FRAC_PI_4 {
        kernel(x)
    } else {
        sin_cos_reduced(x)
    }
}

/// [`sin_cos`] for |x| > π/4 (and NaN).
#[inline(never)]
fn sin_cos_reduced(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > REDUCED_UP_TO {
        return x.sin_cos();
    }
    let k = round_half_away(x * std::f64::consts::FRAC_2_PI);
    // x - k·π/2 as r + lo: the first subtraction is exact, the second's rounding error is kept.
    let r1 = x - k * PIO2_1;
    let w = k * PIO2_2;
    let r2 = r1 - w;
    let lo = ((r1 - r2) - w) - k * PIO2_3;
    let r = r2 + lo;
    let lo = (r2 - r) + lo;
    let (s, c) = kernel(r);
    // sin(r + lo) = sin r + lo·cos r, cos(r + lo) = cos r - lo·sin r (|lo| < ulp(r)).
    let (s, c) = (s + lo * c, c - lo * s);
    match (k as i64).rem_euclid(4) {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    /// Distance in units in the last place (0 for equal bits).
    fn ulps(a: f64, b: f64) -> u64 {
        let key = |x: f64| {
            let i = x.to_bits() as i64;
            if i < 0 {
                i64::MIN - i
            } else {
                i
            }
        };
        key(a).abs_diff(key(b))
    }

    #[test]
    fn within_one_ulp_of_the_standard_library() {
        let mut worst = 0;
        let mut bits: u64 = 0x9E37_79B9_7F4A_7C15;
        let mut xs: Vec<f64> = vec![0.0, -0.0, 1e-300, 5e-324, 0.3, -0.3, 1.0, 3.0, 100.0];
        for _ in 0..400_000 {
            bits ^= bits << 13;
            bits ^= bits >> 7;
            bits ^= bits << 17;
            let u = (bits >> 11) as f64 / (1u64 << 53) as f64;
            // Most draws where the model lives (lean angles), the rest out to the reduction's end.
            xs.push(match bits % 4 {
                0 | 1 => (u - 0.5) * 4.0,
                2 => (u - 0.5) * 200.0,
                _ => (u - 0.5) * 2e5,
            });
        }
        for &x in &xs {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst = worst.max(ulps(s, s0)).max(ulps(c, c0));
            assert!(
                ulps(s, s0) <= 1 && ulps(c, c0) <= 1,
                "x = {x:e}: {s:e} {s0:e} / {c:e} {c0:e}"
            );
        }
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
        for x in [100_000.5, -2e5, 1e300] {
            assert_eq!(
                sin_cos(x),
                x.sin_cos(),
                "beyond the reduction: the standard library's"
            );
        }
        eprintln!("worst: {worst} ulp");
    }

    #[test]
    fn round_half_away_is_f64_round() {
        let mut ys = vec![
            0.0,
            -0.0,
            0.5,
            -0.5,
            1.5,
            -1.5,
            2.5,
            -2.5,
            0.49999999999999994,
        ];
        ys.extend([
            -0.49999999999999994,
            4503599627370495.5,
            -4503599627370495.5,
        ]);
        ys.extend([2f64.powi(51) - 0.5, 1e-300, 63661.5, -63662.5, 0.7, -3.3]);
        let mut bits: u64 = 0x2545_F491_4F6C_DD1D;
        for _ in 0..200_000 {
            bits ^= bits << 13;
            bits ^= bits >> 7;
            bits ^= bits << 17;
            let u = (bits >> 11) as f64 / (1u64 << 53) as f64;
            let y = (u - 0.5) * 2f64.powi((bits % 52) as i32);
            // Exact ties and their neighbours as well as arbitrary values.
            let tie = (y.trunc() + 0.5).copysign(y);
            ys.extend([y, tie, tie.next_up(), tie.next_down()]);
        }
        for y in ys.into_iter().filter(|y| y.abs() < 2f64.powi(51)) {
            let r = super::round_half_away(y);
            assert_eq!(r.to_bits(), y.round().to_bits(), "y = {y:e}: {r:e}");
        }
    }
}
