//! The generalized symmetric eigenproblem `K φ = ω² M φ` on the free dofs, solved densely with
//! `faer`: Cholesky `M = L Lᵀ`, then the self-adjoint eigendecomposition of `C = L⁻¹ K L⁻ᵀ`;
//! `φ = L⁻ᵀ y` is mass-normalized (`φᵀ M φ = 1`) because the `y` are orthonormal.
//!
//! Known rigid-body modes may be deflated: they are M-orthonormalized and projected out of `C`, so
//! the elastic modes are exactly M-orthogonal to them (the dense solver alone returns the rigid
//! eigenvalues only to about `ε·λ_max`, which for a fine mesh is not small against `λ₁`).

use faer::{Mat, Side};

use crate::error::MeatError;

/// Complete generalized eigendecomposition, with the Cholesky factor kept for back-transformation.
pub struct GeneralizedEigen {
    l: Mat<f64>,
    y: Mat<f64>,
    /// Eigenvalues `λ = ω²` ((rad/s)²), ascending; the deflated rigid modes come first (λ ≈ 0).
    pub eigenvalues: Vec<f64>,
    /// Number of deflated rigid modes at the start.
    pub n_rigid: usize,
}

/// `x ← M x` for dense symmetric `m`.
fn mat_vec(m: &Mat<f64>, x: &[f64]) -> Vec<f64> {
    let n = m.nrows();
    let mut y = vec![0.0; n];
    for (j, &xj) in x.iter().enumerate() {
        if xj != 0.0 {
            for (i, yi) in y.iter_mut().enumerate() {
                *yi += m[(i, j)] * xj;
            }
        }
    }
    y
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// M-orthonormalizes the columns of `r` (Gram-Schmidt, twice for stability).
pub fn m_orthonormalize(m: &Mat<f64>, r: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, MeatError> {
    let mut out: Vec<Vec<f64>> = Vec::with_capacity(r.len());
    for v in r {
        let mut v = v.clone();
        for _ in 0..2 {
            for q in &out {
                let c = dot(&mat_vec(m, q), &v);
                for (vi, qi) in v.iter_mut().zip(q) {
                    *vi -= c * qi;
                }
            }
        }
        let nrm = dot(&mat_vec(m, &v), &v).sqrt();
        if !(nrm > 0.0) {
            return Err(MeatError::InvalidParameter("rigid modes are linearly dependent".into()));
        }
        v.iter_mut().for_each(|x| *x /= nrm);
        out.push(v);
    }
    Ok(out)
}

impl GeneralizedEigen {
    /// Solves `K φ = λ M φ` for all eigenpairs; `rigid` (free-dof vectors, any scaling) are deflated
    /// and returned first with λ = 0 exactly.
    pub fn solve(k: &Mat<f64>, m: &Mat<f64>, rigid: &[Vec<f64>]) -> Result<Self, MeatError> {
        let n = k.nrows();
        let llt = m.llt(Side::Lower).map_err(|_| MeatError::NotPositiveDefinite("mass matrix"))?;
        let l = llt.L().to_owned();
        // C = L⁻¹ K L⁻ᵀ
        let mut x = k.clone();
        l.solve_lower_triangular_in_place(x.as_mut());
        let mut c = x.transpose().to_owned();
        l.solve_lower_triangular_in_place(c.as_mut());
        // symmetrize against round-off
        for j in 0..n {
            for i in 0..j {
                let a = 0.5 * (c[(i, j)] + c[(j, i)]);
                c[(i, j)] = a;
                c[(j, i)] = a;
            }
        }
        let n_rigid = rigid.len();
        let mut q_cols: Vec<Vec<f64>> = Vec::new();
        if n_rigid > 0 {
            let r = m_orthonormalize(m, rigid)?;
            // Q = Lᵀ R is orthonormal; C ← (I − QQᵀ) C (I − QQᵀ)
            for rv in &r {
                let mut q = vec![0.0; n];
                for (i, qi) in q.iter_mut().enumerate() {
                    let mut s = 0.0;
                    for (jj, rj) in rv.iter().enumerate().skip(i) {
                        s += l[(jj, i)] * rj;
                    }
                    *qi = s;
                }
                q_cols.push(q);
            }
            for q in &q_cols {
                let cq = mat_vec(&c, q);
                let qcq = dot(q, &cq);
                for j in 0..n {
                    for i in 0..n {
                        c[(i, j)] += -q[i] * cq[j] - cq[i] * q[j] + qcq * q[i] * q[j];
                    }
                }
            }
        }
        let evd = c.self_adjoint_eigen(Side::Lower).map_err(|e| MeatError::Eigen(format!("{e:?}")))?;
        let s = evd.S().column_vector();
        let u = evd.U();
        // The n_rigid smallest eigenvalues belong to the deflated subspace; replace them by Q.
        let mut y = u.to_owned();
        let mut eigenvalues: Vec<f64> = (0..n).map(|i| s[i]).collect();
        for (i, q) in q_cols.iter().enumerate() {
            for (r, qr) in q.iter().enumerate() {
                y[(r, i)] = *qr;
            }
            eigenvalues[i] = 0.0;
        }
        Ok(Self { l, y, eigenvalues, n_rigid })
    }

    /// Number of eigenpairs.
    pub fn len(&self) -> usize {
        self.eigenvalues.len()
    }

    /// True if empty.
    pub fn is_empty(&self) -> bool {
        self.eigenvalues.is_empty()
    }

    /// Mass-normalized mode shapes `φ_i` for `i` in `range` (columns, free dofs).
    pub fn modes(&self, range: std::ops::Range<usize>) -> Mat<f64> {
        let mut phi = self.y.subcols(range.start, range.len()).to_owned();
        self.l.transpose().solve_upper_triangular_in_place(phi.as_mut());
        phi
    }

    /// Static response carried by the eigenpairs from `skip` on: `Σ_{i≥skip} φ_i φ_iᵀ f / λ_i` (m),
    /// which with `skip = n_rigid` is the exact (inertia-relieved) static solution `K⁺ f`.
    pub fn static_residual(&self, f: &[f64], skip: usize) -> Vec<f64> {
        let n = self.len();
        let mut yv = Mat::<f64>::zeros(n, 1);
        for (i, fi) in f.iter().enumerate() {
            yv[(i, 0)] = *fi;
        }
        self.l.solve_lower_triangular_in_place(yv.as_mut());
        let mut z = Mat::<f64>::zeros(n, 1);
        for i in skip..n {
            let mut c = 0.0;
            for r in 0..n {
                c += self.y[(r, i)] * yv[(r, 0)];
            }
            c /= self.eigenvalues[i];
            for r in 0..n {
                z[(r, 0)] += c * self.y[(r, i)];
            }
        }
        self.l.transpose().solve_upper_triangular_in_place(z.as_mut());
        (0..n).map(|i| z[(i, 0)]).collect()
    }
}
