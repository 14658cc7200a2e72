//! Dense kernels of the per-step dynamics: dot products, the "scatter" `y += Σ_r a_r row_r`, the Gram
//! matrix and the SPD inverse of the link operators.
//!
//! - Every sum has one order fixed in the source, and rustc never contracts `a * b + c` to an FMA, so
//!   the results are the same bits on every x86-64 machine, whatever vector width the compiler picks.
//! - Matrix-vector products are scatters (column updates): the loop over `y` has no reduction, so it
//!   vectorizes as written. Eight rows per pass over `y` keep `y`'s loads and stores off the critical
//!   path; the block sums are part of the result's definition (the f32 products sum each block in f32).
//! - Dot products keep four partial sums: a plain `sum()` is one serial chain of dependent adds.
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
/// Built for AVX2 when the CPU has it, like [`scatter_f32`].
pub(crate) fn scatter(rows: &[f64], a: &[f64], y: &mut [f64]) {
    pulp::Arch::new().dispatch(Scatter { rows, a, y })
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
            let s = ((r0[j] * c0 + r1[j] * c1) + (r2[j] * c2 + r3[j] * c3))
                + ((r4[j] * c4 + r5[j] * c5) + (r6[j] * c6 + r7[j] * c7));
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
/// block's sum is added to the f64 `y` (see [`crate::implicit`] for the accuracy this keeps).
///
/// These are the meat's per-step products, so the scatters are built twice: for AVX2 (x86-64-v3),
/// picked at run time when the CPU has it, and for the baseline target. The AVX2 build halves their
/// time (eight f32 per instruction instead of four) and gives the same bits: the source fixes each
/// element's sequence of IEEE multiplies and adds, the width only changes how many elements go
/// through at once, and rustc forms no FMA (`kernels_are_bit_identical_across_instruction_sets`).
/// The dispatch is pulp's, safe.
pub fn scatter_f32(rows: &[f32], a: &[f32], y: &mut [f64]) {
    pulp::Arch::new().dispatch(Scatter { rows, a, y })
}

/// A scatter's arguments, for pulp to run its body with the CPU's vector features enabled (the body
/// must be inlined into pulp's feature-enabled function, hence `inline(always)`).
struct Scatter<'a, T> {
    rows: &'a [T],
    a: &'a [T],
    y: &'a mut [f64],
}

impl<T> pulp::WithSimd for Scatter<'_, T>
where
    T: Copy + std::ops::Mul<Output = T> + std::ops::Add<Output = T> + Into<f64>,
{
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) {
        scatter_body(self.rows, self.a, self.y)
    }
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
/// and exactly symmetric (the upper triangle computed by [`dot`], mirrored).
pub(crate) fn gram(x: &[f64], n: usize, m: usize, s: f64, out: &mut [f64]) {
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
/// for SPD matrices (every pivot is a positive Schur complement). All the work is in row updates
/// `row_i −= f · row_k`, which vectorize. Returns `false` (and leaves `a` in an unspecified state)
/// if a pivot is not positive and finite, i.e. the matrix is not SPD.
pub(crate) fn invert_spd_in_place(a: &mut [f64], n: usize) -> bool {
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
                    a[i * n + j] =
                        (0..n).map(|k| b[i * n + k] * b[j * n + k]).sum::<f64>() + if i == j { n as f64 } else { 0.0 };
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
        }
        let mut indefinite = vec![1.0, 2.0, 2.0, 1.0];
        assert!(!invert_spd_in_place(&mut indefinite, 2));
        let mut nan = vec![f64::NAN];
        assert!(!invert_spd_in_place(&mut nan, 1));
    }

    /// The AVX2 build that [`scatter_f32`] picks gives the baseline build's bits. Runs only on a
    /// CPU with AVX2 (it says so otherwise, and fails under the test command's `REQUIRE_ALL`).
    #[test]
    fn kernels_are_bit_identical_across_instruction_sets() {
        if !matches!(pulp::Arch::new(), pulp::Arch::V3(_)) {
            assert!(std::env::var_os("REQUIRE_ALL").is_none(), "this CPU lacks AVX2 and REQUIRE_ALL is set");
            eprintln!("SKIPPED: this CPU lacks AVX2 (x86-64-v3): only the baseline kernel runs, nothing to compare");
            return;
        }
        // sizes of the meat (123 modes, 63 of B, 390 midpoint coordinates) and awkward remainders
        for (n, m) in [(123, 123), (390, 123), (63, 56), (56, 63), (6, 63), (7, 13), (1, 9), (5, 3)] {
            let rows: Vec<f32> = (0..m * n)
                .map(|k| (((k * 7919 % 1009) as f64 / 1009.0 - 0.5) * 1e3_f64.powf((k % 7) as f64 / 7.0)) as f32)
                .collect();
            let a: Vec<f32> =
                (0..m).map(|k| (((k * 104_729 % 997) as f64 / 997.0 - 0.5) / (1.0 + k as f64)) as f32).collect();
            let y0: Vec<f64> = (0..n).map(|k| (k as f64).sin()).collect();
            // the test function has no target features: this is the baseline build
            let mut base = y0.clone();
            scatter_body(&rows, &a, &mut base);
            let mut wide = y0.clone();
            scatter_f32(&rows, &a, &mut wide);
            assert!(
                base.iter().zip(&wide).all(|(x, y)| x.to_bits() == y.to_bits()),
                "n {n} m {m}: AVX2 and baseline scatter differ"
            );
            // the same for the f64 scatter
            let (rows, a): (Vec<f64>, Vec<f64>) =
                (rows.iter().map(|&x| f64::from(x) * 1.1).collect(), a.iter().map(|&x| f64::from(x)).collect());
            let (mut base, mut wide) = (y0.clone(), y0.clone());
            scatter_body(&rows, &a, &mut base);
            scatter(&rows, &a, &mut wide);
            assert!(
                base.iter().zip(&wide).all(|(x, y)| x.to_bits() == y.to_bits()),
                "n {n} m {m}: AVX2 and baseline f64 scatter differ"
            );
        }
    }

    #[test]
    fn single_precision_scatter_matches_f64() {
        for (n, m) in [(123, 123), (63, 56), (7, 13), (1, 9), (5, 3)] {
            let rows: Vec<f64> = (0..m * n)
                .map(|k| ((k * 7919 % 1009) as f64 / 1009.0 - 0.5) * 1e3_f64.powf((k % 7) as f64 / 7.0))
                .collect();
            let a: Vec<f64> = (0..m).map(|k| ((k * 104_729 % 997) as f64 / 997.0 - 0.5) / (1.0 + k as f64)).collect();
            let (rows32, a32): (Vec<f32>, Vec<f32>) =
                (rows.iter().map(|&x| x as f32).collect(), a.iter().map(|&x| x as f32).collect());
            let mut want = vec![0.0; n];
            scatter(&rows, &a, &mut want);
            let mut got = vec![0.0; n];
            scatter_f32(&rows32, &a32, &mut got);
            // error bound: f32 rounding of the entries, of the coefficients and of the partial sums,
            // relative to the sum of the magnitudes of the terms
            for j in 0..n {
                let mag: f64 = (0..m).map(|r| (rows[r * n + j] * a[r]).abs()).sum();
                assert!((got[j] - want[j]).abs() <= 1e-6 * mag, "n {n} m {m} col {j}: {} vs {}", got[j], want[j]);
            }
        }
    }

    fn naive_matvec(rows: &[f64], x: &[f64]) -> Vec<f64> {
        rows.chunks_exact(x.len()).map(|r| r.iter().zip(x).map(|(a, b)| a * b).sum()).collect()
    }

    #[test]
    fn kernels_match_naive_for_all_remainders() {
        for n in 1..11 {
            for m in 1..20 {
                let rows: Vec<f64> = (0..m * n).map(|k| ((k * 37 % 11) as f64 - 5.0) * 0.25).collect();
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
