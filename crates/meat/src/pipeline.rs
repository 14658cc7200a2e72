//! The offline pipeline: mesh both muscles, solve their eigenproblems, truncate, add the grasp
//! correction modes, attach the links, pick the table friction points, and pack a [`ModalData`].

use crate::error::MeatError;
use crate::geometry::BlockGeometry;
use crate::grasp::{select_patch_nodes, GraspPatchSpec};
use crate::links::{attach, Attachment, LinkGrid};
use crate::material::Material;
use crate::mesh::{Muscle, Resolution};
use crate::modal_file::{LinkData, ModalData, MuscleData, StoredParams};
use crate::reduction::{patch_loads, ModeKind, MuscleFe, MuscleModes};

/// Parameters of the reduction (defaults: docs/design.md §2); made from a meat description by
/// [`crate::description::MeatDescription::reduce_params`].
#[derive(Clone, Debug, PartialEq)]
pub struct ReduceParams {
    /// Block geometry.
    pub geometry: BlockGeometry,
    /// Mesh resolution per muscle.
    pub resolution: Resolution,
    /// Material of muscle A.
    pub material_a: Material,
    /// Material of muscle B.
    pub material_b: Material,
    /// Eigenmodes kept for A.
    pub modes_a: usize,
    /// Eigenmodes kept for B, its three rigid modes included.
    pub modes_b: usize,
    /// Add B's three static grasp correction modes (one per direction).
    pub grasp_corrections: bool,
    /// Grasp patch.
    pub patch: GraspPatchSpec,
    /// Link grid.
    pub links: LinkGrid,
    /// Damping, link, friction and gravity defaults stored in the file.
    pub stored: StoredParams,
    /// Friction points: every `friction_stride`-th bottom node of B in x and y (edges always kept);
    /// each carries the normal force of the bottom nodes nearest to it. 1 = every bottom node.
    pub friction_stride: usize,
}

impl Default for ReduceParams {
    fn default() -> Self {
        Self {
            geometry: BlockGeometry::default(),
            resolution: Resolution::default(),
            material_a: Material::default(),
            material_b: Material::default(),
            modes_a: 60,
            modes_b: 60,
            grasp_corrections: true,
            patch: GraspPatchSpec::default(),
            links: LinkGrid::default(),
            stored: StoredParams::default(),
            friction_stride: 2,
        }
    }
}

/// The full FE models of both muscles and everything attached to them.
pub struct Reduction {
    /// Parameters used.
    pub params: ReduceParams,
    /// Muscle A full FE.
    pub fe_a: MuscleFe,
    /// Muscle B full FE.
    pub fe_b: MuscleFe,
    /// Link ends (A, B), link order, docs/design.md §2.4.
    pub links: Vec<(Attachment, Attachment)>,
    /// Grasp patch mesh nodes of B.
    pub patch_nodes: Vec<usize>,
    /// Grasp weights (uniform, sum 1).
    pub patch_weights: Vec<f64>,
    /// Table friction points: (mesh node of B, normal force N).
    pub table: Vec<(usize, f64)>,
}

/// Representative index in {0, s, 2s, …} ∪ {n} nearest to `i` (ties to the lower).
fn nearest_stride(i: usize, s: usize, n: usize) -> usize {
    let mut reps: Vec<usize> = (0..=n).step_by(s.max(1)).collect();
    if reps.last() != Some(&n) {
        reps.push(n);
    }
    *reps.iter().min_by_key(|&&r| (r.abs_diff(i), r)).unwrap_or(&0)
}

impl Reduction {
    /// Runs the FE part (meshing, assembly, complete eigendecompositions).
    pub fn new(params: ReduceParams) -> Result<Self, MeatError> {
        let r = params.resolution;
        if r.nx == 0 || r.ny == 0 || r.nz == 0 {
            return Err(MeatError::InvalidParameter("mesh resolution must be at least 1".into()));
        }
        let fe_a = MuscleFe::new(&params.geometry, r, params.material_a, Muscle::A)?;
        let fe_b = MuscleFe::new(&params.geometry, r, params.material_b, Muscle::B)?;
        let links = (0..params.links.len())
            .map(|k| {
                let (x, z) = params.links.point(k);
                (attach(&fe_a.mesh, x, z), attach(&fe_b.mesh, x, z))
            })
            .collect();
        let patch_nodes = select_patch_nodes(&fe_b.mesh.mesh, &params.patch);
        let patch_weights = vec![1.0 / patch_nodes.len() as f64; patch_nodes.len()];
        // Table normal forces: B's weight spread as a uniform pressure on the bottom face
        // (a quarter of each bottom quad's area to each corner), gathered to the friction points.
        let mesh = &fe_b.mesh.mesh;
        let mut area = vec![0.0; (r.nx + 1) * (r.ny + 1)];
        for j in 0..r.ny {
            for i in 0..r.nx {
                let p = |i, j| mesh.nodes[mesh.node_index(i, j, 0)];
                let (a, b, c, d) = (p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1));
                let d1 = [c[0] - a[0], c[1] - a[1]];
                let d2 = [d[0] - b[0], d[1] - b[1]];
                let q = 0.5 * (d1[0] * d2[1] - d1[1] * d2[0]).abs();
                for (ii, jj) in [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)] {
                    area[jj * (r.nx + 1) + ii] += 0.25 * q;
                }
            }
        }
        let total: f64 = area.iter().sum();
        let weight = fe_b.mass * params.stored.gravity;
        let s = params.friction_stride.max(1);
        let mut gathered = vec![0.0; (r.nx + 1) * (r.ny + 1)];
        for j in 0..=r.ny {
            for i in 0..=r.nx {
                let (ri, rj) = (nearest_stride(i, s, r.nx), nearest_stride(j, s, r.ny));
                gathered[rj * (r.nx + 1) + ri] += area[j * (r.nx + 1) + i] / total * weight;
            }
        }
        let table = (0..=r.ny)
            .flat_map(|j| (0..=r.nx).map(move |i| (i, j)))
            .filter(|&(i, j)| gathered[j * (r.nx + 1) + i] > 0.0)
            .map(|(i, j)| (mesh.node_index(i, j, 0), gathered[j * (r.nx + 1) + i]))
            .collect();
        Ok(Self { params, fe_a, fe_b, links, patch_nodes, patch_weights, table })
    }

    /// Truncated modal bases with the given counts (B's count includes its rigid modes).
    pub fn modes(
        &self,
        modes_a: usize,
        modes_b: usize,
        corrections: bool,
    ) -> Result<(MuscleModes, MuscleModes), MeatError> {
        let ma = self.fe_a.modes(modes_a, &[])?;
        let loads =
            if corrections { patch_loads(&self.fe_b.dofs, &self.patch_nodes, &self.patch_weights) } else { Vec::new() };
        let mb = self.fe_b.modes(modes_b, &loads)?;
        Ok((ma, mb))
    }

    /// Packs the modal file content for the given bases.
    pub fn modal_data(&self, ma: &MuscleModes, mb: &MuscleModes) -> ModalData {
        let zeta = self.params.stored.damping_ratio;
        let pack = |fe: &MuscleFe, modes: &MuscleModes, extra: &[usize]| -> (MuscleData, Vec<Option<u32>>) {
            let mesh = &fe.mesh.mesh;
            let mut keep: Vec<usize> = mesh.boundary_nodes();
            keep.extend_from_slice(extra);
            keep.sort_unstable();
            keep.dedup();
            let mut local = vec![None; mesh.nodes.len()];
            for (li, &n) in keep.iter().enumerate() {
                local[n] = Some(li as u32);
            }
            let n = modes.len();
            let mut shapes = vec![0.0; keep.len() * 3 * n];
            for (li, &node) in keep.iter().enumerate() {
                for (m, v) in modes.node_shape(&fe.dofs, node).iter().enumerate() {
                    for c in 0..3 {
                        shapes[(li * 3 + c) * n + m] = v[c];
                    }
                }
            }
            let quads = mesh
                .boundary_quads()
                .iter()
                .filter_map(|q| Some([local[q[0]]?, local[q[1]]?, local[q[2]]?, local[q[3]]?]))
                .collect();
            let data = MuscleData {
                mass: fe.mass,
                omega: modes.omega.clone(),
                kind: modes.kind.clone(),
                modal_mass: vec![1.0; n],
                zeta: modes.kind.iter().map(|k| if *k == ModeKind::Rigid { 0.0 } else { zeta }).collect(),
                node_ids: keep.iter().map(|&n| n as u32).collect(),
                positions: keep.iter().map(|&n| mesh.nodes[n]).collect(),
                shapes,
                quads,
            };
            (data, local)
        };
        let (a, la) = pack(&self.fe_a, ma, &[]);
        let (b, lb) = pack(&self.fe_b, mb, &self.patch_nodes);
        // every referenced node is a boundary or patch node, so the lookups below succeed
        let map = |l: &[Option<u32>], n: usize| l.get(n).copied().flatten().unwrap_or(0);
        let links = self
            .links
            .iter()
            .map(|(ea, eb)| LinkData {
                a: ea.nodes.iter().map(|&(n, w)| (map(&la, n), w)).collect(),
                b: eb.nodes.iter().map(|&(n, w)| (map(&lb, n), w)).collect(),
            })
            .collect();
        // The MODE section has room for one material: A's (both are in the DESC section).
        let mut stored = self.params.stored;
        stored.youngs_modulus = self.params.material_a.youngs_modulus;
        stored.poisson_ratio = self.params.material_a.poisson_ratio;
        stored.density = self.params.material_a.density;
        ModalData {
            params: stored,
            a,
            b,
            links,
            grasp_nodes: self.patch_nodes.iter().map(|&n| map(&lb, n)).collect(),
            grasp_weights: self.patch_weights.clone(),
            table_nodes: self.table.iter().map(|&(n, _)| map(&lb, n)).collect(),
            table_normal: self.table.iter().map(|&(_, f)| f).collect(),
            description: None,
        }
    }
}

/// The whole reduction: the FE models, the truncated bases with the counts of `params`, and the
/// modal file's content (without a description: [`crate::description::MeatDescription::reduce`] adds it).
pub fn reduce(params: ReduceParams) -> Result<ModalData, MeatError> {
    let red = Reduction::new(params)?;
    let p = &red.params;
    let (ma, mb) = red.modes(p.modes_a, p.modes_b, p.grasp_corrections)?;
    Ok(red.modal_data(&ma, &mb))
}
