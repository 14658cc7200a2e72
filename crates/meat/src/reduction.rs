//! Offline modal reduction of one muscle: assembly with the boundary conditions of docs/design.md §2,
//! the generalized eigenproblem (B's three in-plane rigid modes deflated), truncation, and static
//! correction modes for given load patterns (the grasp patch), re-orthogonalized so the reduced
//! mass is the identity and the reduced stiffness diagonal.
//!
//! Boundary conditions: A is clamped on its outer face y = 0.10 m (all three components);
//! B's bottom nodes (table, z = 0.27 m) are fixed in z only, which leaves x, y and yaw free.

use faer::Mat;
use nalgebra::{DMatrix, SymmetricEigen};

use crate::assembly::{assemble, strain_energy, DofMap, Triplets};
use crate::eigen::GeneralizedEigen;
use crate::error::MeatError;
use crate::geometry::BlockGeometry;
use crate::material::Material;
use crate::mesh::{Muscle, MuscleMesh, Resolution};

/// What a reduced mode is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModeKind {
    /// Zero-frequency rigid mode (B in the table plane: x, y, yaw).
    Rigid,
    /// Free-vibration eigenmode.
    Elastic,
    /// Static correction (pseudo-)mode for a load pattern, orthogonalized to the eigenmodes.
    Correction,
}

impl ModeKind {
    /// Code used in the modal file.
    pub fn code(self) -> u8 {
        match self {
            ModeKind::Rigid => 0,
            ModeKind::Elastic => 1,
            ModeKind::Correction => 2,
        }
    }
    /// Inverse of [`ModeKind::code`].
    pub fn from_code(c: u8) -> Option<Self> {
        match c {
            0 => Some(ModeKind::Rigid),
            1 => Some(ModeKind::Elastic),
            2 => Some(ModeKind::Correction),
            _ => None,
        }
    }
}

/// A muscle's full finite-element model with its complete eigendecomposition.
pub struct MuscleFe {
    /// Mesh and node sets.
    pub mesh: MuscleMesh,
    /// Material.
    pub material: Material,
    /// Free-dof map (boundary conditions applied).
    pub dofs: DofMap,
    /// Stiffness over the free dofs (N/m).
    pub k: Triplets,
    /// Consistent mass over the free dofs (kg).
    pub m: Triplets,
    /// Complete generalized eigendecomposition.
    pub eig: GeneralizedEigen,
    /// Total mass (kg).
    pub mass: f64,
    /// Frequencies of the rigid modes from their element-wise Rayleigh quotients (rad/s).
    pub rigid_omega: Vec<f64>,
}

/// A truncated modal basis of one muscle (mass-normalized: modal masses are 1 kg·m²/m² = 1).
#[derive(Clone, Debug)]
pub struct MuscleModes {
    /// Natural frequencies ω (rad/s); 0 for rigid modes (see [`MuscleFe::rigid_omega`]).
    pub omega: Vec<f64>,
    /// Kind of each mode.
    pub kind: Vec<ModeKind>,
    /// Mode shapes over the free dofs (m per unit modal coordinate), one column per mode.
    pub shapes: Mat<f64>,
}

impl MuscleModes {
    /// Number of modes.
    pub fn len(&self) -> usize {
        self.omega.len()
    }
    /// True if no mode.
    pub fn is_empty(&self) -> bool {
        self.omega.is_empty()
    }
    /// Mode shapes at a node: `[mode][component]` (m), zero on constrained components.
    pub fn node_shape(&self, dofs: &DofMap, node: usize) -> Vec<[f64; 3]> {
        (0..self.len())
            .map(|i| {
                let mut v = [0.0; 3];
                for (c, vc) in v.iter_mut().enumerate() {
                    if let Some(f) = dofs.get(node, c) {
                        *vc = self.shapes[(f, i)];
                    }
                }
                v
            })
            .collect()
    }
}

/// Fixed global dofs of a muscle (docs/design.md §2).
pub fn fixed_dofs(mm: &MuscleMesh) -> Vec<usize> {
    match mm.muscle {
        Muscle::A => mm.clamped_nodes().iter().flat_map(|&n| [3 * n, 3 * n + 1, 3 * n + 2]).collect(),
        Muscle::B => mm.bottom_nodes().iter().map(|&n| 3 * n + 2).collect(),
    }
}

/// Nodal (all-node) rigid in-plane motions of B: x, y translation and yaw about the mesh centroid.
pub fn in_plane_rigid_motions(mm: &MuscleMesh) -> Vec<Vec<[f64; 3]>> {
    let n = mm.mesh.nodes.len() as f64;
    let cx = mm.mesh.nodes.iter().map(|p| p[0]).sum::<f64>() / n;
    let cy = mm.mesh.nodes.iter().map(|p| p[1]).sum::<f64>() / n;
    vec![
        mm.mesh.nodes.iter().map(|_| [1.0, 0.0, 0.0]).collect(),
        mm.mesh.nodes.iter().map(|_| [0.0, 1.0, 0.0]).collect(),
        mm.mesh.nodes.iter().map(|p| [-(p[1] - cy), p[0] - cx, 0.0]).collect(),
    ]
}

/// Free-dof vector of nodal values.
pub fn to_free(dofs: &DofMap, u: &[[f64; 3]]) -> Vec<f64> {
    let mut v = vec![0.0; dofs.n_free];
    for (n, un) in u.iter().enumerate() {
        for c in 0..3 {
            if let Some(f) = dofs.get(n, c) {
                v[f] = un[c];
            }
        }
    }
    v
}

/// Nodal values of a free-dof vector (zero on constrained dofs).
pub fn to_nodal(dofs: &DofMap, n_nodes: usize, v: &[f64]) -> Vec<[f64; 3]> {
    (0..n_nodes)
        .map(|n| {
            let mut u = [0.0; 3];
            for (c, uc) in u.iter_mut().enumerate() {
                if let Some(f) = dofs.get(n, c) {
                    *uc = v[f];
                }
            }
            u
        })
        .collect()
}

impl MuscleFe {
    /// Meshes, assembles and solves the complete eigenproblem of one muscle.
    pub fn new(geom: &BlockGeometry, res: Resolution, material: Material, muscle: Muscle) -> Result<Self, MeatError> {
        let mesh = MuscleMesh::new(geom, res, muscle);
        let dofs = DofMap::new(mesh.mesh.nodes.len(), &fixed_dofs(&mesh));
        let (k, m) = assemble(&mesh.mesh, &material, &dofs)?;
        let rigid_nodal = if muscle == Muscle::B { in_plane_rigid_motions(&mesh) } else { Vec::new() };
        let rigid: Vec<Vec<f64>> = rigid_nodal.iter().map(|u| to_free(&dofs, u)).collect();
        let eig = GeneralizedEigen::solve(&k.to_dense(), &m.to_dense(), &rigid)?;
        let mut rigid_omega = Vec::new();
        for (u, v) in rigid_nodal.iter().zip(&rigid) {
            let e = strain_energy(&mesh.mesh, &material, u)?;
            let mv: f64 = v.iter().zip(m.mul_vec(v)).map(|(a, b)| a * b).sum();
            rigid_omega.push((2.0 * e / mv).max(0.0).sqrt());
        }
        let ones: Vec<f64> = to_free(&dofs, &vec![[1.0, 0.0, 0.0]; mesh.mesh.nodes.len()]);
        let mass = if muscle == Muscle::A {
            // A's clamped dofs are not in M: integrate the density directly.
            let mut v = 0.0;
            for e in 0..mesh.mesh.elements.len() {
                v += crate::element::volume(&crate::assembly::element_nodes(&mesh.mesh, e))
                    .ok_or(MeatError::DegenerateElement(e))?;
            }
            v * material.density
        } else {
            ones.iter().zip(m.mul_vec(&ones)).map(|(a, b)| a * b).sum()
        };
        Ok(Self { mesh, material, dofs, k, m, eig, mass, rigid_omega })
    }

    /// The lowest `n_modes` eigenmodes (rigid ones included) plus one static correction mode per
    /// load pattern in `loads` (free-dof force vectors, N), re-diagonalized.
    pub fn modes(&self, n_modes: usize, loads: &[Vec<f64>]) -> Result<MuscleModes, MeatError> {
        let n_modes = n_modes.min(self.eig.len());
        let nr = self.eig.n_rigid;
        let mut omega: Vec<f64> = self.eig.eigenvalues[..n_modes].iter().map(|l| l.max(0.0).sqrt()).collect();
        let mut kind: Vec<ModeKind> =
            (0..n_modes).map(|i| if i < nr { ModeKind::Rigid } else { ModeKind::Elastic }).collect();
        for (i, w) in self.rigid_omega.iter().enumerate().take(n_modes) {
            omega[i] = *w;
        }
        let phi = self.eig.modes(0..n_modes);
        if loads.is_empty() {
            return Ok(MuscleModes { omega, kind, shapes: phi });
        }
        // Residual static shapes, carried only by the omitted eigenpairs: M- and K-orthogonal to
        // the kept modes (and free of rigid motion: inertia relief).
        let res: Vec<Vec<f64>> = loads.iter().map(|f| self.eig.static_residual(f, n_modes.max(nr))).collect();
        let nc = res.len();
        let ku: Vec<Vec<f64>> = res.iter().map(|u| self.k.mul_vec(u)).collect();
        let mu: Vec<Vec<f64>> = res.iter().map(|u| self.m.mul_vec(u)).collect();
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let kc = DMatrix::from_fn(nc, nc, |i, j| 0.5 * (dot(&res[i], &ku[j]) + dot(&res[j], &ku[i])));
        let mc = DMatrix::from_fn(nc, nc, |i, j| 0.5 * (dot(&res[i], &mu[j]) + dot(&res[j], &mu[i])));
        let lc = mc.cholesky().ok_or(MeatError::NotPositiveDefinite("correction-mode mass"))?;
        let linv = lc.l().try_inverse().ok_or(MeatError::NotPositiveDefinite("correction-mode mass"))?;
        let cc = &linv * &kc * linv.transpose();
        let se = SymmetricEigen::new(0.5 * (&cc + cc.transpose()));
        let mut order: Vec<usize> = (0..nc).collect();
        order.sort_by(|&a, &b| se.eigenvalues[a].total_cmp(&se.eigenvalues[b]));
        let t = linv.transpose() * &se.eigenvectors; // combination coefficients
        let n_tot = n_modes + nc;
        let mut shapes = Mat::<f64>::zeros(self.dofs.n_free, n_tot);
        for j in 0..n_modes {
            for i in 0..self.dofs.n_free {
                shapes[(i, j)] = phi[(i, j)];
            }
        }
        for (jj, &c) in order.iter().enumerate() {
            for (r, u) in res.iter().enumerate() {
                let coef = t[(r, c)];
                for (i, ui) in u.iter().enumerate() {
                    shapes[(i, n_modes + jj)] += coef * ui;
                }
            }
            omega.push(se.eigenvalues[c].max(0.0).sqrt());
            kind.push(ModeKind::Correction);
        }
        Ok(MuscleModes { omega, kind, shapes })
    }
}

/// Free-dof force vectors of a unit force (1 N) along x, y and z spread over `nodes` by `weights`.
pub fn patch_loads(dofs: &DofMap, nodes: &[usize], weights: &[f64]) -> Vec<Vec<f64>> {
    (0..3)
        .map(|c| {
            let mut f = vec![0.0; dofs.n_free];
            for (&n, &w) in nodes.iter().zip(weights) {
                if let Some(d) = dofs.get(n, c) {
                    f[d] += w;
                }
            }
            f
        })
        .collect()
}
