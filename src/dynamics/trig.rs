//! sin and cos of one angle together, for the joint angles of forward kinematics: one argument
//! reduction and two kernels instead of two libm calls (`docs/performance.md`).
//!
//! The polynomial kernels and the Cody–Waite reduction by π/2 are those of FreeBSD's msun and
//! musl (`k_sin.c`, `k_cos.c`, `e_rem_pio2.c`), whose notice reads: "Copyright (C) 1993 by Sun
//! Microsystems, Inc. All rights reserved. Developed at SunSoft, a Sun Microsystems, Inc.
//! business. Permission to use, copy, modify, and distribute this software is freely granted,
//! provided that this notice is preserved." Their error is below 1 ulp; the test compares with
//! the platform's libm. Arguments of magnitude 2²⁰·π/2 and more (and non-finite ones) go to
//! `f64::sin_cos`: there the reduction needs more bits of π than these three rounds carry.

/// The minimax coefficients, bit for bit as in k_sin.c (S1…S6, ≈ −1/3!, 1/5!, …) and k_cos.c
/// (C1…C6, ≈ 1/4!, −1/6!, …).
const S1: f64 = f64::from_bits(0xBFC5_5555_5555_5549);
const S2: f64 = f64::from_bits(0x3F81_1111_1110_F8A6);
const S3: f64 = f64::from_bits(0xBF2A_01A0_19C1_61D5);
const S4: f64 = f64::from_bits(0x3EC7_1DE3_57B1_FE7D);
const S5: f64 = f64::from_bits(0xBE5A_E5E6_8A2B_9CEB);
const S6: f64 = f64::from_bits(0x3DE5_D93A_5ACF_D57C);

const C1: f64 = f64::from_bits(0x3FA5_5555_5555_554C);
const C2: f64 = f64::from_bits(0xBF56_C16C_16C1_5177);
const C3: f64 = f64::from_bits(0x3EFA_01A0_19CB_1590);
const C4: f64 = f64::from_bits(0xBE92_7E4F_809C_52AD);
const C5: f64 = f64::from_bits(0x3E21_EE9E_BDB4_B1C4);
const C6: f64 = f64::from_bits(0xBDA8_FAE9_BE88_38D4);

/// π/4 rounded down (the largest argument the kernels take unreduced).
const PIO4: f64 = f64::from_bits(0x3FE9_21FB_5444_2D18);
/// 2⁻²⁷: below it x³/6 is under half an ulp of x.
const TINY: f64 = f64::from_bits(0x3E40_0000_0000_0000);
/// 2/π.
const INV_PIO2: f64 = f64::from_bits(0x3FE4_5F30_6DC9_C883);
/// π/2 in three parts of 33 bits (`PIO2_k`) and their tails (`PIO2_kT`).
const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
const PIO2_1T: f64 = f64::from_bits(0x3DD0_B461_1A62_6331);
const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
const PIO2_2T: f64 = f64::from_bits(0x3BA3_198A_2E03_7073);
const PIO2_3: f64 = f64::from_bits(0x3BA3_198A_2E00_0000);
const PIO2_3T: f64 = f64::from_bits(0x397B_839A_2520_49C1);
/// Adding and subtracting 1.5·2⁵² rounds to the nearest integer.
const TO_INT: f64 = 1.5 / f64::EPSILON;
/// Bound of the reduction below: 2²⁰·π/2.
const MEDIUM: f64 = f64::from_bits(0x4139_21FB_5444_2D18);

/// `sin(x + y)` for |x| ≤ π/4, |y| ≤ ulp(x)/2 (y the tail of a reduced argument).
#[inline(always)]
fn kernel_sin(x: f64, y: f64, has_tail: bool) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    if has_tail {
        x - ((z * (0.5 * y - v * r) - y) - v * S1)
    } else {
        x + v * (S1 + z * r)
    }
}

/// `cos(x + y)` for |x| ≤ π/4, |y| ≤ ulp(x)/2.
#[inline(always)]
fn kernel_cos(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let one_minus = 1.0 - hz;
    one_minus + (((1.0 - one_minus) - hz) + (z * r - x * y))
}

/// Biased exponent field of `x`.
#[inline(always)]
fn exponent(x: f64) -> i64 {
    ((x.to_bits() >> 52) & 0x7ff) as i64
}

/// One more round of the reduction: the remainder `r` of the previous round less `nf` times the
/// next part `p` of π/2, and the error term `w` (with the tail `pt`).
#[inline(always)]
fn next_round(nf: f64, r: f64, p: f64, pt: f64) -> (f64, f64) {
    let w = nf * p;
    let next = r - w;
    (next, nf * pt - ((r - next) - w))
}

/// `(sin x, cos x)`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let ax = x.abs();
    if ax <= PIO4 {
        if ax < TINY {
            // sin x = x and cos x = 1 to the last bit (and the sign of −0 is kept).
            return (x, 1.0);
        }
        return (kernel_sin(x, 0.0, false), kernel_cos(x, 0.0));
    }
    if !(ax < MEDIUM) {
        return x.sin_cos();
    }
    // x = n·π/2 + (y0 + y1), |y0 + y1| ≤ π/4 (round to nearest: the nearest n).
    let nf = (x * INV_PIO2 + TO_INT) - TO_INT;
    let n = nf as i64;
    let mut r = x - nf * PIO2_1;
    let mut w = nf * PIO2_1T; // first round: 85 bits
    let mut y0 = r - w;
    let ex = exponent(x);
    if ex - exponent(y0) > 16 {
        // Cancellation: second round, 118 bits.
        (r, w) = next_round(nf, r, PIO2_2, PIO2_2T);
        y0 = r - w;
        if ex - exponent(y0) > 49 {
            // Third round, 151 bits: enough for every argument below MEDIUM.
            (r, w) = next_round(nf, r, PIO2_3, PIO2_3T);
            y0 = r - w;
        }
    }
    let y1 = (r - y0) - w;
    let (s, c) = (kernel_sin(y0, y1, true), kernel_cos(y0, y1));
    match n & 3 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Distance in units in the last place between two finite doubles of the same sign
    /// (or both tiny).
    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        let scale = f64::EPSILON * a.abs().max(b.abs()).max(f64::MIN_POSITIVE);
        (a - b).abs() / scale
    }

    /// Both the platform's libm and these kernels are within 1 ulp of the exact value, so they
    /// differ by less than 2 ulp; most samples agree bit for bit (about 95 % here: both are
    /// nearly correctly rounded), and the test requires at least 90 % so that a kernel off by one
    /// ulp everywhere fails too.
    #[test]
    fn agrees_with_libm_within_its_error() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        let mut samples: Vec<f64> = (0..200_000).map(|_| rng.gen_range(-10.0..10.0)).collect();
        samples.extend((0..50_000).map(|_| rng.gen_range(-1.6e6..1.6e6)));
        samples.extend((0..20_000).map(|_| rng.gen_range(-1e-3..1e-3)));
        // Near multiples of π/2, where the reduction cancels, and at the branch bounds.
        for k in -2000..=2000 {
            let m = k as f64 * std::f64::consts::FRAC_PI_2;
            for d in [-1e-9, -f64::EPSILON, 0.0, f64::EPSILON, 1e-9] {
                samples.push(m + d * m.abs().max(1.0));
            }
        }
        samples.extend([0.0, -0.0, 1e-300, -1e-300, 5e-324, PIO4, -PIO4, MEDIUM, -MEDIUM, 1e300, 3.0e7]);
        let mut exact = 0usize;
        let mut worst = 0.0f64;
        for &x in &samples {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            let (es, ec) = (ulps(s, s0), ulps(c, c0));
            assert!(es < 2.0 && ec < 2.0, "x = {x:e}: sin {s:e} vs {s0:e} ({es} ulp), cos {c:e} vs {c0:e} ({ec} ulp)");
            worst = worst.max(es).max(ec);
            exact += usize::from(s.to_bits() == s0.to_bits() && c.to_bits() == c0.to_bits());
        }
        let share = exact as f64 / samples.len() as f64;
        eprintln!(
            "{} samples: {:.4} agree bit for bit with libm, largest difference {worst:.2} ulp",
            samples.len(),
            share
        );
        assert!(share > 0.9, "only {share} of the samples agree bit for bit with libm");
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
    }

    #[test]
    fn non_finite_arguments_give_nan() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan(), "{x}");
        }
    }
}
