//! Dense kernels of the per-step dynamics, written so the compiler vectorizes them with the
//! baseline target (x86-64 SSE2: two f64 per instruction, no FMA) and without bounds checks.
//!
//! Why they look like this:
//! - Matrix-vector products are written as scatters, `y += Σ_r a_r row_r`, eight rows per pass
//!   over `y`: the loop over `y` has no reduction, so the loop vectorizer takes it as is, and `y`
//!   is loaded and stored once per eight rows instead of once per row (the colleague's first
//!   version, one row per pass, was bound by those loads and stores). A column-major matrix
//!   (K_L) is used as is; row-major maps used both ways (friction) keep a transposed copy.
//! - Dot products keep four partial sums. Rust never reassociates floating-point sums, so a plain
//!   `sum()` is one serial add chain (≈ 3 cycles per element). Blocked dot products over several
//!   rows were tried: LLVM's SLP vectorizer then packs lanes across rows, with shuffles, and was
//!   slower than the scatter.
//! - A packed symmetric product (half of K_L read; per four rows one pass doing the row dot
//!   products and the column updates) was tried and was 1.9 times slower here than the full
//!   column scatter: the dot lanes vectorize poorly and the triangle's short rows add overhead.
//! - Every sum has one order fixed in the source: results are bit-identical on every machine
//!   and run (no FMA contraction, no threads). The scatter has an AVX2 build picked at run time;
//!   it runs the same per-element arithmetic, so it gives the same bits (tested), twice as wide.
//! - All loops run over `chunks_exact` / `zip` of equal-length slices: no index can fail.

/// Lanes per partial sum (two SSE2 registers per row).
const L: usize = 4;

/// Adds the lanes in a fixed order.
#[inline(always)]
fn fold(acc: [f64; L], tail: f64) -> f64 {
    ((acc[0] + acc[2]) + (acc[1] + acc[3])) + tail
}

/// `acc[l] += r[l] x[l]` on one chunk.
#[inline(always)]
fn lanes(acc: &mut [f64; L], r: &[f64], x: &[f64]) {
    for l in 0..L {
        acc[l] += r[l] * x[l];
    }
}

/// `x · r` for one row.
#[inline(always)]
pub(crate) fn dot(r: &[f64], x: &[f64]) -> f64 {
    let n = r.len().min(x.len());
    let (r, x) = (&r[..n], &x[..n]);
    let mut acc = [0.0; L];
    for (rc, xc) in r.chunks_exact(L).zip(x.chunks_exact(L)) {
        lanes(&mut acc, rc, xc);
    }
    let m = n - n % L;
    let tail: f64 = r[m..].iter().zip(&x[m..]).fold(0.0, |s, (a, b)| s + a * b);
    fold(acc, tail)
}

/// `y += Σ_r a[r] · rows[r·n..(r+1)·n]` (n = `y.len()`): y plus the transposed matrix-vector
/// product. Eight rows per pass over `y`, so each element of `y` is loaded and stored once per
/// eight rows; this is the "axpy" form, which the loop vectorizer handles without any reduction.
/// Rows past the end of `a` (or a short last row) are ignored.
pub(crate) fn scatter(rows: &[f64], a: &[f64], y: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        #[allow(unsafe_code)]
        // SAFETY: `scatter_avx2` only needs AVX2, which the running CPU has (checked just above).
        unsafe {
            return scatter_avx2(rows, a, y);
        }
    }
    scatter_body(rows, a, y)
}

/// [`scatter`] compiled for AVX2 (four f64 per instruction instead of two). The source is the same
/// and every element's arithmetic is the same sequence of IEEE multiplies and adds (AVX2 brings no
/// fused multiply-add, and Rust never contracts `a * b + c`), so the result is bit-identical to the
/// baseline build: the vector width changes how many elements go through at once, never the order
/// of one element's sums. `kernels_are_bit_identical_across_instruction_sets` checks it.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn scatter_avx2(rows: &[f64], a: &[f64], y: &mut [f64]) {
    scatter_body(rows, a, y)
}

/// The scatter for f64 or f32 matrices (`T`), always into an f64 `y`: a block's sum is formed in
/// `T` and added to `y` (for f64 the conversion is the identity).
#[inline(always)]
fn scatter_body<T>(rows: &[T], a: &[T], y: &mut [f64])
where
    T: Copy + std::ops::Mul<Output = T> + std::ops::Add<Output = T> + Into<f64>,
{
    let n = y.len();
    if n == 0 {
        return;
    }
    let mut blocks = rows.chunks_exact(8 * n);
    let mut coefs = a.chunks_exact(8);
    for (b, c) in (&mut blocks).zip(&mut coefs) {
        // re-slicing to exactly n lets the compiler drop every bounds check in the loop
        let r: [&[T]; 8] = std::array::from_fn(|k| &b[k * n..(k + 1) * n]);
        let (r0, r1, r2, r3, r4, r5, r6, r7) = (r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7]);
        let (c0, c1, c2, c3, c4, c5, c6, c7) = (c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]);
        for j in 0..n {
            let s = ((r0[j] * c0 + r1[j] * c1) + (r2[j] * c2 + r3[j] * c3)) + ((r4[j] * c4 + r5[j] * c5) + (r6[j] * c6 + r7[j] * c7));
            y[j] += s.into();
        }
    }
    let rest = blocks.remainder();
    let a = coefs.remainder();
    let mut blocks = rest.chunks_exact(4 * n);
    let mut coefs = a.chunks_exact(4);
    for (b, c) in (&mut blocks).zip(&mut coefs) {
        let (r0, r1, r2, r3) = (&b[..n], &b[n..2 * n], &b[2 * n..3 * n], &b[3 * n..4 * n]);
        let (c0, c1, c2, c3) = (c[0], c[1], c[2], c[3]);
        for j in 0..n {
            y[j] += ((r0[j] * c0 + r1[j] * c1) + (r2[j] * c2 + r3[j] * c3)).into();
        }
    }
    for (r, &c) in blocks.remainder().chunks_exact(n).zip(coefs.remainder()) {
        for (yj, &e) in y.iter_mut().zip(r) {
            *yj += (e * c).into();
        }
    }
}

/// `y += Σ_r a[r] · rows[r·n..(r+1)·n]` like [`scatter`], for a matrix and coefficients stored in
/// single precision: each block of eight (then four, then one) products is summed in f32 and the
/// block's sum is added to the f64 `y`. Twice the elements per instruction of the f64 scatter and
/// half the memory, for the two dense per-step products of the implicit meat update (see
/// [`crate::implicit`] for the accuracy this keeps). No FMA, one order of operations fixed in the
/// source: the AVX2 build gives the baseline's bits, like [`scatter`].
pub fn scatter_f32(rows: &[f32], a: &[f32], y: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        #[allow(unsafe_code)]
        // SAFETY: `scatter_f32_avx2` only needs AVX2, which the running CPU has (checked just above).
        unsafe {
            return scatter_f32_avx2(rows, a, y);
        }
    }
    scatter_body(rows, a, y)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn scatter_f32_avx2(rows: &[f32], a: &[f32], y: &mut [f64]) {
    scatter_body(rows, a, y)
}

/// `x` rounded to the nearest f32, element by element (the single-precision copy of a matrix).
pub(crate) fn to_f32(x: &[f64]) -> Vec<f32> {
    x.iter().map(|&v| v as f32).collect()
}

/// `out[i] = x[i]` rounded to the nearest f32 (lengths as the shorter of the two).
pub(crate) fn round_to_f32(x: &[f64], out: &mut [f32]) {
    for (o, v) in out.iter_mut().zip(x) {
        *o = *v as f32;
    }
}

/// The scaled Gram matrix `out = s · X Xᵀ` of the `n` rows of `x` (row-major, n × m), `out` n × n
/// and exactly symmetric (the upper triangle computed by [`dot`], mirrored). AVX2 build picked at
/// run time, bit-identical (the dot's four lanes are fixed in the source).
pub(crate) fn gram(x: &[f64], n: usize, m: usize, s: f64, out: &mut [f64]) {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        #[allow(unsafe_code)]
        // SAFETY: `gram_avx2` only needs AVX2, which the running CPU has (checked just above).
        unsafe {
            return gram_avx2(x, n, m, s, out);
        }
    }
    gram_body(x, n, m, s, out)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn gram_avx2(x: &[f64], n: usize, m: usize, s: f64, out: &mut [f64]) {
    gram_body(x, n, m, s, out)
}

#[inline(always)]
fn gram_body(x: &[f64], n: usize, m: usize, s: f64, out: &mut [f64]) {
    if x.len() < n * m || out.len() < n * n {
        return;
    }
    for i in 0..n {
        let xi = &x[i * m..(i + 1) * m];
        for j in i..n {
            let v = if m == 0 { 0.0 } else { s * dot(xi, &x[j * m..(j + 1) * m]) };
            out[j * n + i] = v;
            out[i * n + j] = v;
        }
    }
}

/// Inverts a symmetric positive definite `n × n` matrix in place (row-major; for a symmetric
/// matrix the same as column-major) by Gauss–Jordan elimination without pivoting, which is stable
/// for SPD matrices (every pivot is a positive Schur complement). `n³` multiply-adds, all in row
/// updates `row_i −= f · row_k` that vectorize; AVX2 build picked at run time, bit-identical like
/// [`scatter`]. Returns `false` (and leaves `a` in an unspecified state) if a pivot is not
/// positive and finite, i.e. the matrix is not SPD.
pub(crate) fn invert_spd_in_place(a: &mut [f64], n: usize) -> bool {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        #[allow(unsafe_code)]
        // SAFETY: `invert_avx2` only needs AVX2, which the running CPU has (checked just above).
        unsafe {
            return invert_avx2(a, n);
        }
    }
    invert_body(a, n)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn invert_avx2(a: &mut [f64], n: usize) -> bool {
    invert_body(a, n)
}

#[inline(always)]
fn invert_body(a: &mut [f64], n: usize) -> bool {
    if a.len() != n * n {
        return false;
    }
    for k in 0..n {
        let pivot = a[k * n + k];
        if !(pivot > 0.0 && pivot.is_finite()) {
            return false;
        }
        let p = 1.0 / pivot;
        // row k ← row k / pivot, with the column-k entry becoming 1/pivot (the in-place trick)
        a[k * n + k] = 1.0;
        a[k * n..(k + 1) * n].iter_mut().for_each(|x| *x *= p);
        let (before, rest) = a.split_at_mut(k * n);
        let (row_k, after) = rest.split_at_mut(n);
        for row in before.chunks_exact_mut(n).chain(after.chunks_exact_mut(n)) {
            let f = row[k];
            row[k] = 0.0;
            for (x, r) in row.iter_mut().zip(row_k.iter()) {
                *x -= f * r;
            }
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spd_inverse_inverts_and_refuses_indefinite_matrices() {
        for n in [1, 2, 7, 40] {
            // SPD: B Bᵀ + n I with a deterministic B
            let b: Vec<f64> = (0..n * n).map(|k| ((k * 7919 % 101) as f64 / 101.0) - 0.5).collect();
            let mut a = vec![0.0; n * n];
            for i in 0..n {
                for j in 0..n {
                    a[i * n + j] = (0..n).map(|k| b[i * n + k] * b[j * n + k]).sum::<f64>() + if i == j { n as f64 } else { 0.0 };
                }
            }
            let mut inv = a.clone();
            assert!(invert_spd_in_place(&mut inv, n));
            for i in 0..n {
                for j in 0..n {
                    let p: f64 = (0..n).map(|k| a[i * n + k] * inv[k * n + j]).sum();
                    let want = if i == j { 1.0 } else { 0.0 };
                    assert!((p - want).abs() < 1e-12, "n {n}: (A A⁻¹)[{i}][{j}] = {p}");
                }
            }
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") {
                let mut base = a.clone();
                assert!(invert_body(&mut base, n));
                assert!(base.iter().zip(&inv).all(|(x, y)| x.to_bits() == y.to_bits()), "n {n}: AVX2 and baseline differ");
            }
        }
        let mut indefinite = vec![1.0, 2.0, 2.0, 1.0];
        assert!(!invert_spd_in_place(&mut indefinite, 2));
        let mut nan = vec![f64::NAN];
        assert!(!invert_spd_in_place(&mut nan, 1));
    }

    #[test]
    #[cfg(target_arch = "x86_64")]
    fn kernels_are_bit_identical_across_instruction_sets() {
        if !std::arch::is_x86_feature_detected!("avx2") {
            eprintln!("no AVX2 on this CPU: only the baseline kernel runs");
            return;
        }
        // sizes of the meat (123 modes, 63 of B) and awkward remainders
        for (n, m) in [(123, 123), (63, 56), (56, 63), (6, 63), (7, 13), (1, 9)] {
            let rows: Vec<f64> = (0..m * n)
                .map(|k| {
                    ((k * 7919 % 1009) as f64 / 1009.0 - 0.5) * 1e3_f64.powf((k % 7) as f64 / 7.0)
                })
                .collect();
            let a: Vec<f64> = (0..m)
                .map(|k| ((k * 104_729 % 997) as f64 / 997.0 - 0.5) / (1.0 + k as f64))
                .collect();
            let y0: Vec<f64> = (0..n).map(|k| (k as f64).sin()).collect();
            let mut base = y0.clone();
            scatter_body(&rows, &a, &mut base);
            let mut wide = y0.clone();
            #[allow(unsafe_code)]
            // SAFETY: AVX2 was detected above.
            unsafe {
                scatter_avx2(&rows, &a, &mut wide)
            };
            let same = base
                .iter()
                .zip(&wide)
                .all(|(x, y)| x.to_bits() == y.to_bits());
            assert!(
                same,
                "n {n} m {m}: AVX2 and baseline scatter differ in the last bits"
            );
        }
    }

    #[test]
    fn single_precision_scatter_matches_f64_and_is_bit_identical_across_instruction_sets() {
        for (n, m) in [(123, 123), (63, 56), (7, 13), (1, 9), (5, 3)] {
            let rows: Vec<f64> = (0..m * n).map(|k| ((k * 7919 % 1009) as f64 / 1009.0 - 0.5) * 1e3_f64.powf((k % 7) as f64 / 7.0)).collect();
            let a: Vec<f64> = (0..m).map(|k| ((k * 104_729 % 997) as f64 / 997.0 - 0.5) / (1.0 + k as f64)).collect();
            let (rows32, a32): (Vec<f32>, Vec<f32>) = (rows.iter().map(|&x| x as f32).collect(), a.iter().map(|&x| x as f32).collect());
            let mut want = vec![0.0; n];
            scatter_body(&rows, &a, &mut want);
            let mut got = vec![0.0; n];
            scatter_f32(&rows32, &a32, &mut got);
            // error bound: f32 rounding of the entries, of the coefficients and of the partial sums,
            // relative to the sum of the magnitudes of the terms
            for j in 0..n {
                let mag: f64 = (0..m).map(|r| (rows[r * n + j] * a[r]).abs()).sum();
                assert!((got[j] - want[j]).abs() <= 1e-6 * mag, "n {n} m {m} col {j}: {} vs {}", got[j], want[j]);
            }
            #[cfg(target_arch = "x86_64")]
            if std::arch::is_x86_feature_detected!("avx2") {
                let mut base = vec![0.0; n];
                scatter_body(&rows32, &a32, &mut base);
                assert!(base.iter().zip(&got).all(|(x, y)| x.to_bits() == y.to_bits()), "n {n} m {m}: AVX2 and baseline differ");
            }
        }
    }

    fn naive_matvec(rows: &[f64], x: &[f64]) -> Vec<f64> {
        rows.chunks_exact(x.len())
            .map(|r| r.iter().zip(x).map(|(a, b)| a * b).sum())
            .collect()
    }

    #[test]
    fn kernels_match_naive_for_all_remainders() {
        for n in 1..11 {
            for m in 1..20 {
                let rows: Vec<f64> = (0..m * n)
                    .map(|k| ((k * 37 % 11) as f64 - 5.0) * 0.25)
                    .collect();
                let x: Vec<f64> = (0..n).map(|k| 1.0 + k as f64 * 0.5).collect();
                let want = naive_matvec(&rows, &x);
                for (r, w) in rows.chunks_exact(n).zip(&want) {
                    let o = dot(r, &x);
                    assert!((o - w).abs() < 1e-12, "n {n} m {m}: {o} vs {w}");
                }
                // scatter is the transpose: y = rowsᵀ a
                let a: Vec<f64> = (0..m).map(|k| 0.5 - k as f64).collect();
                let mut y = vec![1.0; n];
                scatter(&rows, &a, &mut y);
                for (j, yj) in y.iter().enumerate() {
                    let w: f64 = 1.0 + (0..m).map(|r| rows[r * n + j] * a[r]).sum::<f64>();
                    assert!((yj - w).abs() < 1e-12, "n {n} m {m} col {j}: {yj} vs {w}");
                }
            }
        }
    }
}
