//! The modal file: what the offline reduction hands to the plant (our open `.mnf`).
//!
//! # Format, version 1 (all little-endian)
//! ```text
//! magic    8 bytes  "MEATMODL"
//! version  u32      = 1
//! scalars  vec<f64> [E (Pa), ν, ρ (kg/m³), ζ, link k (N/m), link c (N·s/m), μ, v_reg (m/s), g (m/s²)]
//! muscle A, muscle B, each:
//!   mass        f64             total mass (kg)
//!   omega       vec<f64>        natural frequencies (rad/s), one per mode
//!   kind        vec<u8>         0 rigid, 1 elastic, 2 static correction
//!   modal_mass  vec<f64>        generalized masses (1 for mass-normalized modes)
//!   zeta        vec<f64>        modal damping ratios
//!   node_ids    vec<u32>        mesh node index of each kept node
//!   positions   vec<f64>        3 per kept node (m, world frame)
//!   shapes      vec<f64>        kept node × component × mode (m per unit modal coordinate)
//!   quads       vec<u32>        4 kept-node indices per boundary quad (visualisation)
//! links    u64 count, then per link: A end vec<(u32 kept node of A, f64 w)>, B end likewise
//! grasp    vec<u32> kept nodes of B, vec<f64> weights
//! table    vec<u32> kept nodes of B (friction points), vec<f64> normal force each (N)
//! ```
//! `vec<T>` is a u64 element count followed by the elements; a pair vector stores count then
//! (u32, f64) pairs. Kept nodes: the boundary of each muscle plus B's grasp-patch nodes.

use crate::error::ModalFileError;
use crate::reduction::ModeKind;

/// Magic bytes at the start of a modal file.
pub const MAGIC: &[u8; 8] = b"MEATMODL";
/// Format version this crate writes and reads.
pub const VERSION: u32 = 1;

/// Physical and default parameters stored with the modes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StoredParams {
    /// Young's modulus (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio.
    pub poisson_ratio: f64,
    /// Density (kg/m³).
    pub density: f64,
    /// Default modal damping ratio ζ.
    pub damping_ratio: f64,
    /// Default link stiffness k (N/m).
    pub link_stiffness: f64,
    /// Default link damping c (N·s/m).
    pub link_damping: f64,
    /// Default table friction coefficient μ.
    pub friction: f64,
    /// Regularization velocity of the Coulomb friction (m/s).
    pub friction_velocity: f64,
    /// Gravity (m/s²), used for the table normal forces.
    pub gravity: f64,
}

impl Default for StoredParams {
    fn default() -> Self {
        Self {
            youngs_modulus: 200e3,
            poisson_ratio: 0.4,
            density: 1050.0,
            damping_ratio: 0.1,
            link_stiffness: 400.0,
            link_damping: 2.0,
            friction: 0.3,
            friction_velocity: 5e-3,
            gravity: 9.81,
        }
    }
}

/// One muscle's reduced data.
#[derive(Clone, Debug, PartialEq)]
pub struct MuscleData {
    /// Total mass (kg).
    pub mass: f64,
    /// Natural frequencies (rad/s).
    pub omega: Vec<f64>,
    /// Mode kinds.
    pub kind: Vec<ModeKind>,
    /// Generalized masses (1 for mass-normalized modes).
    pub modal_mass: Vec<f64>,
    /// Modal damping ratios.
    pub zeta: Vec<f64>,
    /// Mesh node index of each kept node.
    pub node_ids: Vec<u32>,
    /// Rest positions of the kept nodes (m, world).
    pub positions: Vec<[f64; 3]>,
    /// Mode shapes at the kept nodes: `shapes[(node·3 + c)·n_modes + mode]` (m).
    pub shapes: Vec<f64>,
    /// Boundary quads over kept-node indices.
    pub quads: Vec<[u32; 4]>,
}

impl MuscleData {
    /// Number of modes.
    pub fn n_modes(&self) -> usize {
        self.omega.len()
    }
    /// Mode-shape row of kept node `node`, component `c` (length n_modes).
    pub fn row(&self, node: usize, c: usize) -> &[f64] {
        let n = self.n_modes();
        &self.shapes[(node * 3 + c) * n..(node * 3 + c + 1) * n]
    }
}

/// A link's two ends as (kept node, weight) lists on A and on B.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkData {
    /// End on A's layer face.
    pub a: Vec<(u32, f64)>,
    /// End on B's layer face.
    pub b: Vec<(u32, f64)>,
}

/// Everything in a modal file.
#[derive(Clone, Debug, PartialEq)]
pub struct ModalData {
    /// Parameters.
    pub params: StoredParams,
    /// Muscle A (clamped).
    pub a: MuscleData,
    /// Muscle B (on the table).
    pub b: MuscleData,
    /// Links in the order of docs/design.md §2.
    pub links: Vec<LinkData>,
    /// Grasp patch kept nodes of B.
    pub grasp_nodes: Vec<u32>,
    /// Grasp weights (sum 1).
    pub grasp_weights: Vec<f64>,
    /// Table friction points (kept nodes of B).
    pub table_nodes: Vec<u32>,
    /// Normal force at each friction point (N).
    pub table_normal: Vec<f64>,
}

struct W(Vec<u8>);
impl W {
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn vf64(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|x| self.f64(*x));
    }
    fn vu32(&mut self, v: &[u32]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|x| self.u32(*x));
    }
    fn pairs(&mut self, v: &[(u32, f64)]) {
        self.u64(v.len() as u64);
        for (n, w) in v {
            self.u32(*n);
            self.f64(*w);
        }
    }
    fn muscle(&mut self, m: &MuscleData) {
        self.f64(m.mass);
        self.vf64(&m.omega);
        self.u64(m.kind.len() as u64);
        m.kind.iter().for_each(|k| self.0.push(k.code()));
        self.vf64(&m.modal_mass);
        self.vf64(&m.zeta);
        self.vu32(&m.node_ids);
        let p: Vec<f64> = m.positions.iter().flatten().copied().collect();
        self.vf64(&p);
        self.vf64(&m.shapes);
        let q: Vec<u32> = m.quads.iter().flatten().copied().collect();
        self.vu32(&q);
    }
}

struct R<'a> {
    b: &'a [u8],
    at: usize,
}
impl<'a> R<'a> {
    fn take(&mut self, n: usize, what: &'static str) -> Result<&'a [u8], ModalFileError> {
        let end = self.at.checked_add(n).ok_or(ModalFileError::Truncated(what))?;
        let s = self.b.get(self.at..end).ok_or(ModalFileError::Truncated(what))?;
        self.at = end;
        Ok(s)
    }
    fn u32(&mut self, what: &'static str) -> Result<u32, ModalFileError> {
        let s = self.take(4, what)?;
        Ok(u32::from_le_bytes([s[0], s[1], s[2], s[3]]))
    }
    fn u64(&mut self, what: &'static str) -> Result<u64, ModalFileError> {
        let s = self.take(8, what)?;
        let mut a = [0u8; 8];
        a.copy_from_slice(s);
        Ok(u64::from_le_bytes(a))
    }
    fn f64(&mut self, what: &'static str) -> Result<f64, ModalFileError> {
        Ok(f64::from_bits(self.u64(what)?))
    }
    fn len(&mut self, elem: usize, what: &'static str) -> Result<usize, ModalFileError> {
        let n = self.u64(what)?;
        let n = usize::try_from(n).map_err(|_| ModalFileError::Truncated(what))?;
        // refuse lengths the remaining bytes cannot hold (also guards the allocation)
        if n.checked_mul(elem).is_none_or(|b| b > self.b.len() - self.at) {
            return Err(ModalFileError::Truncated(what));
        }
        Ok(n)
    }
    fn vf64(&mut self, what: &'static str) -> Result<Vec<f64>, ModalFileError> {
        let n = self.len(8, what)?;
        (0..n).map(|_| self.f64(what)).collect()
    }
    fn vu32(&mut self, what: &'static str) -> Result<Vec<u32>, ModalFileError> {
        let n = self.len(4, what)?;
        (0..n).map(|_| self.u32(what)).collect()
    }
    fn pairs(&mut self, what: &'static str) -> Result<Vec<(u32, f64)>, ModalFileError> {
        let n = self.len(12, what)?;
        (0..n).map(|_| Ok((self.u32(what)?, self.f64(what)?))).collect()
    }
    fn muscle(&mut self) -> Result<MuscleData, ModalFileError> {
        let mass = self.f64("muscle mass")?;
        let omega = self.vf64("frequencies")?;
        let nk = self.len(1, "mode kinds")?;
        let kind = self
            .take(nk, "mode kinds")?
            .iter()
            .map(|&c| ModeKind::from_code(c).ok_or_else(|| ModalFileError::Corrupt(format!("mode kind {c}"))))
            .collect::<Result<Vec<_>, _>>()?;
        let modal_mass = self.vf64("modal masses")?;
        let zeta = self.vf64("damping ratios")?;
        let node_ids = self.vu32("node ids")?;
        let p = self.vf64("node positions")?;
        let shapes = self.vf64("mode shapes")?;
        let q = self.vu32("surface quads")?;
        let n = omega.len();
        let nn = node_ids.len();
        if kind.len() != n || modal_mass.len() != n || zeta.len() != n {
            return Err(ModalFileError::Corrupt("per-mode arrays differ in length".into()));
        }
        if p.len() != 3 * nn || shapes.len() != 3 * nn * n || q.len() % 4 != 0 {
            return Err(ModalFileError::Corrupt("node arrays inconsistent with node count".into()));
        }
        if q.iter().any(|&i| i as usize >= nn) {
            return Err(ModalFileError::Corrupt("quad refers to a missing node".into()));
        }
        Ok(MuscleData {
            mass,
            omega,
            kind,
            modal_mass,
            zeta,
            node_ids,
            positions: p.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect(),
            shapes,
            quads: q.chunks_exact(4).map(|c| [c[0], c[1], c[2], c[3]]).collect(),
        })
    }
}

impl ModalData {
    /// Serializes to the version-1 format.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut w = W(Vec::new());
        w.0.extend_from_slice(MAGIC);
        w.u32(VERSION);
        let p = &self.params;
        w.vf64(&[
            p.youngs_modulus,
            p.poisson_ratio,
            p.density,
            p.damping_ratio,
            p.link_stiffness,
            p.link_damping,
            p.friction,
            p.friction_velocity,
            p.gravity,
        ]);
        w.muscle(&self.a);
        w.muscle(&self.b);
        w.u64(self.links.len() as u64);
        for l in &self.links {
            w.pairs(&l.a);
            w.pairs(&l.b);
        }
        w.vu32(&self.grasp_nodes);
        w.vf64(&self.grasp_weights);
        w.vu32(&self.table_nodes);
        w.vf64(&self.table_normal);
        w.0
    }

    /// Parses a modal file; a wrong magic, an unsupported version, a truncated or inconsistent
    /// file give an error naming what is wrong.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, ModalFileError> {
        let mut r = R { b: bytes, at: 0 };
        if r.take(8, "magic").map_err(|_| ModalFileError::BadMagic)? != MAGIC {
            return Err(ModalFileError::BadMagic);
        }
        let version = r.u32("version")?;
        if version != VERSION {
            return Err(ModalFileError::UnsupportedVersion { found: version, supported: VERSION });
        }
        let s = r.vf64("parameters")?;
        let [e, nu, rho, zeta, k, c, mu, vr, g] = s[..] else {
            return Err(ModalFileError::Corrupt(format!("{} parameters, expected 9", s.len())));
        };
        let params = StoredParams {
            youngs_modulus: e,
            poisson_ratio: nu,
            density: rho,
            damping_ratio: zeta,
            link_stiffness: k,
            link_damping: c,
            friction: mu,
            friction_velocity: vr,
            gravity: g,
        };
        let a = r.muscle()?;
        let b = r.muscle()?;
        let nl = r.len(16, "links")?;
        let mut links = Vec::with_capacity(nl);
        for _ in 0..nl {
            links.push(LinkData { a: r.pairs("link end on A")?, b: r.pairs("link end on B")? });
        }
        let grasp_nodes = r.vu32("grasp nodes")?;
        let grasp_weights = r.vf64("grasp weights")?;
        let table_nodes = r.vu32("table nodes")?;
        let table_normal = r.vf64("table normal forces")?;
        if r.at != bytes.len() {
            return Err(ModalFileError::Corrupt(format!("{} trailing bytes", bytes.len() - r.at)));
        }
        let (na, nb) = (a.node_ids.len(), b.node_ids.len());
        let bad_a = links.iter().any(|l| l.a.iter().any(|p| p.0 as usize >= na));
        let bad_b = links.iter().any(|l| l.b.iter().any(|p| p.0 as usize >= nb))
            || grasp_nodes.iter().chain(&table_nodes).any(|&n| n as usize >= nb);
        if bad_a || bad_b {
            return Err(ModalFileError::Corrupt("a link, grasp or table entry refers to a missing node".into()));
        }
        if grasp_nodes.len() != grasp_weights.len() || table_nodes.len() != table_normal.len() {
            return Err(ModalFileError::Corrupt("grasp or table arrays differ in length".into()));
        }
        Ok(Self { params, a, b, links, grasp_nodes, grasp_weights, table_nodes, table_normal })
    }

    /// Reads and parses a modal file from disk.
    pub fn read(path: &std::path::Path) -> Result<Self, ModalFileError> {
        Self::from_bytes(&std::fs::read(path)?)
    }

    /// Writes the file.
    pub fn write(&self, path: &std::path::Path) -> std::io::Result<()> {
        std::fs::write(path, self.to_bytes())
    }
}
