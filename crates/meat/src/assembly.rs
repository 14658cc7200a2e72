//! Global assembly of stiffness and consistent mass over the free degrees of freedom,
//! as merged triplets, convertible to dense (`faer::Mat`) or sparse (`faer` CSC) matrices.
//!
//! Global dof `3·node + c` (c = 0, 1, 2 for x, y, z). Constrained dofs are eliminated.

use faer::sparse::{SparseColMat, Triplet};
use faer::Mat;

use crate::element;
use crate::error::MeatError;
use crate::material::Material;
use crate::mesh::HexMesh;

/// Map from global dofs to free-dof indices.
#[derive(Clone, Debug, PartialEq)]
pub struct DofMap {
    /// `free[3·node + c]` = index among free dofs, `None` if constrained.
    pub free: Vec<Option<usize>>,
    /// Number of free dofs.
    pub n_free: usize,
}

impl DofMap {
    /// All dofs of `n_nodes` nodes free except those listed in `fixed` (global dof indices).
    pub fn new(n_nodes: usize, fixed: &[usize]) -> Self {
        let mut is_fixed = vec![false; 3 * n_nodes];
        for &d in fixed {
            if let Some(f) = is_fixed.get_mut(d) {
                *f = true;
            }
        }
        let mut n_free = 0;
        let free = is_fixed
            .iter()
            .map(|&f| {
                if f {
                    None
                } else {
                    n_free += 1;
                    Some(n_free - 1)
                }
            })
            .collect();
        Self { free, n_free }
    }

    /// Free index of `(node, component)`.
    pub fn get(&self, node: usize, c: usize) -> Option<usize> {
        self.free.get(3 * node + c).copied().flatten()
    }
}

/// Symmetric matrix as merged (row, col, value) triplets over free dofs (both triangles stored).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Triplets {
    /// Matrix order.
    pub n: usize,
    /// Entries, sorted by (col, row), no duplicates.
    pub entries: Vec<(usize, usize, f64)>,
}

impl Triplets {
    /// Sorts by (col, row) and sums duplicates.
    pub fn merge(n: usize, mut raw: Vec<(usize, usize, f64)>) -> Self {
        raw.sort_unstable_by_key(|a| (a.1, a.0));
        let mut entries: Vec<(usize, usize, f64)> = Vec::with_capacity(raw.len() / 4);
        for (r, c, v) in raw {
            match entries.last_mut() {
                Some(last) if last.0 == r && last.1 == c => last.2 += v,
                _ => entries.push((r, c, v)),
            }
        }
        Self { n, entries }
    }

    /// Dense copy.
    pub fn to_dense(&self) -> Mat<f64> {
        let mut m = Mat::zeros(self.n, self.n);
        for &(r, c, v) in &self.entries {
            m[(r, c)] += v;
        }
        m
    }

    /// Sparse CSC copy.
    pub fn to_sparse(&self) -> Result<SparseColMat<usize, f64>, MeatError> {
        let t: Vec<Triplet<usize, usize, f64>> = self.entries.iter().map(|&(r, c, v)| Triplet::new(r, c, v)).collect();
        SparseColMat::try_new_from_triplets(self.n, self.n, &t).map_err(|e| MeatError::Sparse(format!("{e:?}")))
    }

    /// `y = A x`.
    pub fn mul_vec(&self, x: &[f64]) -> Vec<f64> {
        let mut y = vec![0.0; self.n];
        for &(r, c, v) in &self.entries {
            y[r] += v * x[c];
        }
        y
    }
}

/// Element node positions.
pub fn element_nodes(mesh: &HexMesh, e: usize) -> [[f64; 3]; 8] {
    let mut x = [[0.0; 3]; 8];
    for (a, &n) in mesh.elements[e].iter().enumerate() {
        x[a] = mesh.nodes[n];
    }
    x
}

/// Stiffness (N/m) and consistent mass (kg) over the free dofs.
pub fn assemble(mesh: &HexMesh, mat: &Material, dofs: &DofMap) -> Result<(Triplets, Triplets), MeatError> {
    let mut kr = Vec::with_capacity(mesh.elements.len() * 576);
    let mut mr = Vec::with_capacity(mesh.elements.len() * 576);
    for (e, conn) in mesh.elements.iter().enumerate() {
        let x = element_nodes(mesh, e);
        let ke = element::stiffness(&x, mat).ok_or(MeatError::DegenerateElement(e))?;
        let me = element::mass(&x, mat.density).ok_or(MeatError::DegenerateElement(e))?;
        for a in 0..8 {
            for ca in 0..3 {
                let Some(ra) = dofs.get(conn[a], ca) else { continue };
                for b in 0..8 {
                    for cb in 0..3 {
                        let Some(rb) = dofs.get(conn[b], cb) else { continue };
                        kr.push((ra, rb, ke[(3 * a + ca, 3 * b + cb)]));
                        if ca == cb {
                            mr.push((ra, rb, me[(a, b)]));
                        }
                    }
                }
            }
        }
    }
    Ok((Triplets::merge(dofs.n_free, kr), Triplets::merge(dofs.n_free, mr)))
}

/// Strain energy `½ ∫ εᵀ D ε dV` (J) of nodal displacements `u` (m, 3 per node, all nodes),
/// evaluated element by element so a rigid motion gives round-off of the strain, not of `K u`.
pub fn strain_energy(mesh: &HexMesh, mat: &Material, u: &[[f64; 3]]) -> Result<f64, MeatError> {
    let d = mat.d_matrix();
    let mut e_tot = 0.0;
    for (e, conn) in mesh.elements.iter().enumerate() {
        let x = element_nodes(mesh, e);
        let mut ue = [[0.0; 3]; 8];
        for (a, &n) in conn.iter().enumerate() {
            ue[a] = u.get(n).copied().unwrap_or([0.0; 3]);
        }
        for xi in element::gauss_points() {
            let (_, det) = element::strain_displacement(&x, xi).ok_or(MeatError::DegenerateElement(e))?;
            let s = element::strain(&x, &ue, xi).ok_or(MeatError::DegenerateElement(e))?;
            let sv = nalgebra::SVector::<f64, 6>::from(s);
            e_tot += 0.5 * sv.dot(&(d * sv)) * det;
        }
    }
    Ok(e_tot)
}

/// Solves `A x = b` for each column of `rhs` with a sparse Cholesky factorization of the
/// symmetric positive definite `a` (full FE statics).
pub fn solve_spd(a: &Triplets, rhs: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, MeatError> {
    use faer::linalg::solvers::Solve;
    let sp = a.to_sparse()?;
    let llt = sp.sp_cholesky(faer::Side::Lower).map_err(|e| MeatError::Sparse(format!("{e:?}")))?;
    let mut b = Mat::<f64>::zeros(a.n, rhs.len());
    for (j, col) in rhs.iter().enumerate() {
        for (i, v) in col.iter().enumerate() {
            b[(i, j)] = *v;
        }
    }
    llt.solve_in_place(b.as_mut());
    Ok((0..rhs.len()).map(|j| (0..a.n).map(|i| b[(i, j)]).collect()).collect())
}
