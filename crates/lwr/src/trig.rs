//! `sin` and `cos` of an angle together, and of 8 angles at once, for the joint rotations of every
//! kinematics pass (each needs `sin θ_j`, `cos θ_j` of all 7 joints for `R_{j-1,j}`).
//!
//! Why not `f64::sin_cos`: libm's results are not fixed by the source. The plant FMU (release build)
//! and the in-process cell model of the tests (dev build) then drift apart by round-off, which
//! `plant-fmu/tests/fmu.rs` (`the_fmu_computes_what_the_cell_model_computes`, 1e-12) catches;
//! these are plain IEEE arithmetic, the same bits in every build and on every machine.
//!
//! The algorithm is fdlibm's (Sun Microsystems 1993, as in musl and Rust's `libm` crate): Cody–Waite
//! reduction `θ = n π/2 + y` with π/2 in three pieces, the remainder carried as a pair `y + yy`, and the
//! minimax kernels on [−π/4, π/4]. Its error is < 1 ulp, like glibc's, and it is pure IEEE double
//! arithmetic (no FMA, no tables), so its results are the same on every machine, which glibc's
//! (an FMA and a non-FMA variant chosen at run time) need not be. Outside |θ| < 2²⁰·π/2, where this
//! reduction is no longer exact, and for non-finite θ, it falls back to `f64::sin_cos`. One departure
//! from fdlibm, for the sake of branch-free lanes: |θ| ≤ π/4 goes through the same reduction (n = 0, the
//! remainder θ exactly, tail 0) and the kernels' form with a tail, where fdlibm has a separate tail-free
//! form; both are within 1 ulp.

/// 1.5 · 2⁵²: adding and subtracting it rounds a double of magnitude < 2⁵¹ to the nearest integer.
const TO_INT: f64 = 1.5 / f64::EPSILON;
/// 2/π.
const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
/// π/2 in three 33-bit pieces and the tails after one, two and three of them (fdlibm's pio2_1..pio2_3t;
/// the constants as fdlibm gives them, in hexadecimal).
const PIO2_1: f64 = f64::from_bits(0x3ff921fb_54400000);
const PIO2_1T: f64 = f64::from_bits(0x3dd0b461_1a626331);
const PIO2_2: f64 = f64::from_bits(0x3dd0b461_1a600000);
const PIO2_2T: f64 = f64::from_bits(0x3ba3198a_2e037073);
const PIO2_3: f64 = f64::from_bits(0x3ba3198a_2e000000);
const PIO2_3T: f64 = f64::from_bits(0x397b839a_252049c1);

/// Where the reduction stops being exact: ≈ 2²⁰·π/2 (fdlibm's bound, high word 0x413921fb).
const MEDIUM: f64 = f64::from_bits(0x413921fb_00000000);
const EXPONENT_MASK: u64 = 0x7ff0_0000_0000_0000;
/// 2⁻¹⁶.
const TWO_M16: f64 = 1.0 / 65536.0;

/// (sin θ, cos θ), within 1 ulp of the exact values (fdlibm's algorithm; see the module docs).
#[inline(always)]
pub fn sin_cos(theta: f64) -> (f64, f64) {
    let (quadrant, y, yy, exact) = reduce(theta);
    if exact {
        finish(quadrant, y, yy)
    } else {
        sin_cos_far(theta)
    }
}

/// [`sin_cos`] of 8 angles: the same values, computed lane by lane without branches, so that the
/// compiler pairs the lanes into 2-wide vector instructions (SSE2, the x86-64 baseline; eight lanes
/// because an odd count does not pair), which makes it cheaper than libm's scalar calls. Lanes whose
/// reduction needs more than the first piece of π/2 (θ within 2⁻¹⁶|θ| of a multiple of π/2,
/// |θ| ≥ 2²⁰·π/2 or non-finite) are redone one by one afterwards.
#[inline]
pub fn sin_cos_8(theta: &[f64; 8]) -> ([f64; 8], [f64; 8]) {
    let (mut s, mut c) = ([0.0; 8], [0.0; 8]);
    let mut all_exact = true;
    for i in 0..8 {
        let (quadrant, y, yy, exact) = reduce(theta[i]);
        (s[i], c[i]) = finish(quadrant, y, yy);
        all_exact &= exact;
    }
    if !all_exact {
        // The lanes' flags are recomputed here, in the rare path, so that the loop above carries only
        // one flag.
        for i in 0..8 {
            if !reduce(theta[i]).3 {
                (s[i], c[i]) = sin_cos_far(theta[i]);
            }
        }
    }
    (s, c)
}

/// θ = n π/2 + (y + yy) with the first piece of π/2 (fdlibm's medium case up to its cancellation test):
/// the bits of `θ·2/π + 1.5·2⁵²`, whose low bits are n mod 4 (in two's complement), y, yy, and whether
/// that is the reduction fdlibm takes (false: a second piece is needed, or θ is too large or not finite).
#[inline(always)]
fn reduce(theta: f64) -> (u64, f64, f64, bool) {
    let FirstPiece { shifted, r, w, y, .. } = first_piece(theta);
    // fdlibm's test, exponent(θ) − exponent(y) ≤ 16, as a comparison of doubles (which vectorizes where
    // 64-bit integer comparisons do not): 2^exponent(θ) · 2⁻¹⁶ ≤ |y|, exact for every finite θ.
    let power = f64::from_bits(theta.to_bits() & EXPONENT_MASK);
    let exact = theta.abs() < MEDIUM && power * TWO_M16 <= y.abs();
    (shifted.to_bits(), y, (r - y) - w, exact)
}

/// θ less n times the first piece of π/2: `shifted` = θ·2/π + 1.5·2⁵² (its low bits are n), n as a double,
/// r = θ − n·PIO2_1 (exact: n has ≤ 20 bits, PIO2_1 33), w = n·PIO2_1T and y = r − w.
struct FirstPiece {
    shifted: f64,
    f_n: f64,
    r: f64,
    w: f64,
    y: f64,
}

#[inline(always)]
fn first_piece(theta: f64) -> FirstPiece {
    let shifted = theta * INV_PIO2 + TO_INT;
    let f_n = shifted - TO_INT;
    let r = theta - f_n * PIO2_1;
    let w = f_n * PIO2_1T;
    FirstPiece { shifted, f_n, r, w, y: r - w }
}

/// The biased exponent of x.
#[inline(always)]
fn exponent(x: f64) -> i64 {
    ((x.to_bits() >> 52) & 0x7ff) as i64
}

/// sin and cos of n π/2 + (y + yy) from the kernels: for n mod 4 = 0, 1, 2, 3 they are (s, c), (c, −s),
/// (−s, −c), (−c, s), selected and negated with bit operations, without branches.
#[inline(always)]
fn finish(quadrant: u64, y: f64, yy: f64) -> (f64, f64) {
    let (s, c) = (kernel_sin(y, yy).to_bits(), kernel_cos(y, yy).to_bits());
    let odd = (quadrant & 1).wrapping_neg();
    let (a, b) = ((s & !odd) | (c & odd), (c & !odd) | (s & odd));
    (f64::from_bits(a ^ ((quadrant & 2) << 62)), f64::from_bits(b ^ ((quadrant.wrapping_add(1) & 2) << 62)))
}

/// [`sin_cos`] where the first piece of π/2 does not suffice: fdlibm's medium case with its second and
/// third pieces, or libm beyond 2²⁰·π/2 and for non-finite θ.
#[cold]
fn sin_cos_far(theta: f64) -> (f64, f64) {
    if theta.is_nan() || theta.abs() >= MEDIUM {
        return theta.sin_cos();
    }
    let FirstPiece { shifted, f_n, mut r, mut w, mut y } = first_piece(theta);
    // The next piece of π/2 off r, its tail's product corrected by what that subtraction rounded off.
    let next_piece = |r: f64, piece: f64, tail: f64| {
        let w = f_n * piece;
        let t = r - w;
        let w = f_n * tail - ((r - t) - w);
        (t, w, t - w)
    };
    if exponent(theta) - exponent(y) > 16 {
        (r, w, y) = next_piece(r, PIO2_2, PIO2_2T);
        if exponent(theta) - exponent(y) > 49 {
            (r, w, y) = next_piece(r, PIO2_3, PIO2_3T);
        }
    }
    finish(shifted.to_bits(), y, (r - y) - w)
}

/// fdlibm's __kernel_sin coefficients: sin x ≈ x + S1 x³ + … + S6 x¹³ on [−π/4, π/4].
const S1: f64 = f64::from_bits(0xbfc55555_55555549);
const S2: f64 = f64::from_bits(0x3f811111_1110f8a6);
const S3: f64 = f64::from_bits(0xbf2a01a0_19c161d5);
const S4: f64 = f64::from_bits(0x3ec71de3_57b1fe7d);
const S5: f64 = f64::from_bits(0xbe5ae5e6_8a2b9ceb);
const S6: f64 = f64::from_bits(0x3de5d93a_5acfd57c);

/// sin(x + y) for |x| ≲ π/4 and |y| ≤ ulp(x)/2 (fdlibm's __kernel_sin with iy = 1).
#[inline(always)]
fn kernel_sin(x: f64, y: f64) -> f64 {
    let z = x * x;
    let w = z * z;
    let r = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
    let v = z * x;
    x - ((z * (0.5 * y - v * r) - y) - v * S1)
}

/// cos(x + y) for |x| ≲ π/4 and |y| ≤ ulp(x)/2 (fdlibm's __kernel_cos, musl's form).
#[inline(always)]
fn kernel_cos(x: f64, y: f64) -> f64 {
    const C1: f64 = f64::from_bits(0x3fa55555_5555554c);
    const C2: f64 = f64::from_bits(0xbf56c16c_16c15177);
    const C3: f64 = f64::from_bits(0x3efa01a0_19cb1590);
    const C4: f64 = f64::from_bits(0xbe927e4f_809c52ad);
    const C5: f64 = f64::from_bits(0x3e21ee9e_bdb4b1c4);
    const C6: f64 = f64::from_bits(0xbda8fae9_be8838d4);
    let z = x * x;
    let w = z * z;
    let r = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    w + (((1.0 - w) - hz) + (z * r - x * y))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// |a − b| in units in the last place of b.
    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        (a - b).abs() / (step(b.abs(), 1.0) - b.abs())
    }

    /// The next double after x towards the sign of `dir` (x finite; `f64::next_up` needs Rust 1.86).
    fn step(x: f64, dir: f64) -> f64 {
        if x == 0.0 {
            return f64::from_bits(1).copysign(dir);
        }
        let away = (x > 0.0) == (dir > 0.0);
        f64::from_bits(if away { x.to_bits() + 1 } else { x.to_bits() - 1 })
    }

    /// Against libm over the joint range and beyond (|θ| ≤ 8 rad, a million angles evenly spread, and
    /// the doubles next to the multiples of π/4, where the quadrant changes, and of π/2, where the
    /// reduction cancels), the reduction's far range, the fallbacks and the signs of zeros.
    #[test]
    fn within_one_ulp_of_libm() {
        let mut angles: Vec<f64> = (0..=1_000_000).map(|i| -8.0 + 16.0 * i as f64 / 1e6).collect();
        for k in -10..=10 {
            let m = k as f64 * std::f64::consts::FRAC_PI_4;
            let (mut x, mut y) = (m, m);
            for _ in 0..20 {
                angles.extend([x, y]);
                (x, y) = (step(x, 1.0), step(y, -1.0));
            }
        }
        angles.extend([1e-9, -3e-300, 1e5, -7.5e5, 1.6e6, 1e7, 1e300, 0.0, -0.0]);
        let (mut worst, mut differ) = (0.0f64, 0usize);
        for &x in &angles {
            let (s, c) = sin_cos(x);
            let (ls, lc) = x.sin_cos();
            let e = ulps(s, ls).max(ulps(c, lc));
            worst = worst.max(e);
            differ += usize::from(e > 0.0);
            assert!(e <= 1.0, "θ = {x:e}: ({s:e}, {c:e}) against libm ({ls:e}, {lc:e}): {e} ulp");
        }
        eprintln!("{differ} of {} angles differ from libm, by at most {worst} ulp", angles.len());
        // The 8-lane form gives the scalar form's values to the bit, also where lanes are redone.
        for chunk in angles.chunks_exact(8) {
            let theta: [f64; 8] = chunk.try_into().unwrap();
            let (s8, c8) = sin_cos_8(&theta);
            for (k, &x) in theta.iter().enumerate() {
                let (s, c) = sin_cos(x);
                assert_eq!((s8[k].to_bits(), c8[k].to_bits()), (s.to_bits(), c.to_bits()), "θ = {x:e}");
            }
        }
        assert_eq!(sin_cos(0.0).0.to_bits(), 0.0f64.to_bits());
        assert_eq!(sin_cos(-0.0).0.to_bits(), (-0.0f64).to_bits());
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
    }
}
