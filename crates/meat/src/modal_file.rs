//! The modal file: what the offline reduction hands to the plant (our open `.mnf`).
//!
//! # Format, version 2 (all little-endian)
//! ```text
//! header   24 bytes
//!   magic    8 bytes  "MEATMODL"
//!   version  u32      = 2
//!   crc32    u32      CRC-32 (IEEE) of the payload
//!   length   u64      payload bytes (the file is 24 + length bytes)
//! payload  sections, each: tag 4 bytes ASCII, u64 body length, body
//! ```
//! A reader refuses, in this order: a wrong magic, another version, a length other than the header's,
//! a checksum mismatch, then contents that are inconsistent (sizes, non-finite values, indices out of
//! range). It skips sections whose tag it does not know, so a later writer can add one (e.g. the meat
//! description the modes were reduced from) without a new version; each known tag appears once.
//!
//! Section `MODE` (required), the reduced meat:
//! ```text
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
//!
//! Section `DESC` (optional, after `MODE`): the meat description the modes were reduced from, as UTF-8
//! TOML with every field written out (docs/meat-description.md). A file without it reads with
//! `description = None`.
//! Version 1 was the `MODE` body directly after the version, with no length, checksum or sections.

use crate::description::MeatDescription;
use crate::error::ModalFileError;
use crate::reduction::ModeKind;

/// Magic bytes at the start of a modal file.
pub const MAGIC: &[u8; 8] = b"MEATMODL";
/// Format version this crate writes and reads.
pub const VERSION: u32 = 2;
/// Bytes before the payload: magic, version, checksum, payload length.
pub const HEADER_LEN: usize = 24;
/// Tag of the section that holds the reduced meat.
const MODES: [u8; 4] = *b"MODE";
/// Tag of the section that holds the meat description.
const DESCRIPTION: [u8; 4] = *b"DESC";
/// Most modes a muscle may have: the plant keeps dense operators over both muscles' modes (n × n),
/// so a file's mode counts are bounded before anything is sized by them.
pub const MAX_MODES: usize = 1000;

/// Physical and default parameters stored with the modes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StoredParams {
    /// Young's modulus (Pa) of muscle A (B's is in the description).
    pub youngs_modulus: f64,
    /// Poisson's ratio of muscle A.
    pub poisson_ratio: f64,
    /// Density (kg/m³) of muscle A.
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
    /// The meat description the modes were reduced from (the `DESC` section), if the file has one.
    pub description: Option<MeatDescription>,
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

/// Reads the payload or a section; running past its end is an inconsistency (the checksum held, so
/// the writer was wrong, not the bytes).
struct R<'a> {
    b: &'a [u8],
    at: usize,
    /// What `b` is, for the errors.
    within: &'static str,
}
impl<'a> R<'a> {
    fn take(&mut self, n: usize, what: &str) -> Result<&'a [u8], ModalFileError> {
        let s = self.at.checked_add(n).and_then(|end| self.b.get(self.at..end));
        let s = s.ok_or_else(|| ModalFileError::Corrupt(format!("{what} runs past the end of {}", self.within)))?;
        self.at += n;
        Ok(s)
    }
    fn array<const N: usize>(&mut self, what: &str) -> Result<[u8; N], ModalFileError> {
        let mut a = [0u8; N];
        a.copy_from_slice(self.take(N, what)?);
        Ok(a)
    }
    fn u32(&mut self, what: &str) -> Result<u32, ModalFileError> {
        Ok(u32::from_le_bytes(self.array(what)?))
    }
    fn u64(&mut self, what: &str) -> Result<u64, ModalFileError> {
        Ok(u64::from_le_bytes(self.array(what)?))
    }
    fn f64(&mut self, what: &str) -> Result<f64, ModalFileError> {
        Ok(f64::from_bits(self.u64(what)?))
    }
    /// An element count, refused if the rest of the section cannot hold that many `elem`-byte
    /// elements (which also bounds the allocation).
    fn len(&mut self, elem: usize, what: &str) -> Result<usize, ModalFileError> {
        let n = self.u64(what)?;
        let left = self.b.len() - self.at;
        match usize::try_from(n).ok().and_then(|n| Some((n, n.checked_mul(elem)?))) {
            Some((n, bytes)) if bytes <= left => Ok(n),
            _ => Err(ModalFileError::Corrupt(format!(
                "{what}: {n} elements of {elem} bytes, {} has {left} bytes left",
                self.within
            ))),
        }
    }
    fn vf64(&mut self, what: &str) -> Result<Vec<f64>, ModalFileError> {
        let n = self.len(8, what)?;
        (0..n).map(|_| self.f64(what)).collect()
    }
    fn vu32(&mut self, what: &str) -> Result<Vec<u32>, ModalFileError> {
        let n = self.len(4, what)?;
        (0..n).map(|_| self.u32(what)).collect()
    }
    fn pairs(&mut self, what: &str) -> Result<Vec<(u32, f64)>, ModalFileError> {
        let n = self.len(12, what)?;
        (0..n).map(|_| Ok((self.u32(what)?, self.f64(what)?))).collect()
    }
    fn params(&mut self) -> Result<StoredParams, ModalFileError> {
        let s = self.vf64("parameters")?;
        let [e, nu, rho, zeta, k, c, mu, vr, g] = s[..] else {
            return Err(ModalFileError::Corrupt(format!("{} parameters, expected 9", s.len())));
        };
        Ok(StoredParams {
            youngs_modulus: e,
            poisson_ratio: nu,
            density: rho,
            damping_ratio: zeta,
            link_stiffness: k,
            link_damping: c,
            friction: mu,
            friction_velocity: vr,
            gravity: g,
        })
    }
    fn muscle(&mut self, name: &str) -> Result<MuscleData, ModalFileError> {
        let what = |field: &str| format!("muscle {name}'s {field}");
        let mass = self.f64(&what("mass"))?;
        let omega = self.vf64(&what("frequencies"))?;
        let nk = self.len(1, &what("mode kinds"))?;
        let kind = self
            .take(nk, &what("mode kinds"))?
            .iter()
            .map(|&c| {
                ModeKind::from_code(c).ok_or_else(|| ModalFileError::Corrupt(format!("{}: {c}", what("mode kind"))))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let modal_mass = self.vf64(&what("modal masses"))?;
        let zeta = self.vf64(&what("damping ratios"))?;
        let node_ids = self.vu32(&what("node ids"))?;
        let p = self.vf64(&what("node positions"))?;
        let shapes = self.vf64(&what("mode shapes"))?;
        let q = self.vu32(&what("surface quads"))?;
        let (n, nn) = (omega.len(), node_ids.len());
        if kind.len() != n || modal_mass.len() != n || zeta.len() != n {
            return Err(ModalFileError::Corrupt(format!("{} differ in length", what("per-mode arrays"))));
        }
        let shape_len = nn.checked_mul(3 * n);
        if p.len() != 3 * nn || Some(shapes.len()) != shape_len || q.len() % 4 != 0 {
            return Err(ModalFileError::Corrupt(format!("{} inconsistent with its node count", what("node arrays"))));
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

/// The payload of a modal file, after the header's checks in the order of the module doc.
fn checked_payload(bytes: &[u8]) -> Result<&[u8], ModalFileError> {
    if bytes.is_empty() {
        return Err(ModalFileError::Empty);
    }
    let start = &bytes[..bytes.len().min(MAGIC.len())];
    if start != &MAGIC[..start.len()] {
        return Err(ModalFileError::BadMagic);
    }
    let truncated = || ModalFileError::TruncatedHeader { len: bytes.len() };
    let mut r = R { b: bytes.get(..HEADER_LEN).unwrap_or(bytes), at: MAGIC.len(), within: "the header" };
    let version = r.u32("version").map_err(|_| truncated())?;
    if version != VERSION {
        return Err(ModalFileError::UnsupportedVersion { found: version, supported: VERSION });
    }
    let (Ok(crc), Ok(length)) = (r.u32("checksum"), r.u64("length")) else {
        return Err(truncated());
    };
    let payload = bytes.get(HEADER_LEN..).unwrap_or_default();
    let expected = length.saturating_add(HEADER_LEN as u64);
    let len = bytes.len() as u64;
    if len < expected {
        return Err(ModalFileError::Truncated { len, expected });
    }
    if len > expected {
        return Err(ModalFileError::TooLong { len, expected });
    }
    let found = crc32fast::hash(payload);
    if found != crc {
        return Err(ModalFileError::ChecksumMismatch { found, expected: crc });
    }
    Ok(payload)
}

/// The bodies of the payload's one `MODE` section and of its `DESC` section if any; sections of other
/// tags are skipped.
fn sections(payload: &[u8]) -> Result<(&[u8], Option<&[u8]>), ModalFileError> {
    let mut r = R { b: payload, at: 0, within: "the payload" };
    let (mut modes, mut description) = (None, None);
    while r.at < payload.len() {
        let tag: [u8; 4] = r.array("a section tag")?;
        let name = String::from_utf8_lossy(&tag).into_owned();
        let len = r.u64(&format!("section {name}'s length"))?;
        let body = usize::try_from(len).ok().and_then(|n| r.take(n, "").ok()).ok_or_else(|| {
            let left = payload.len() - r.at;
            ModalFileError::Corrupt(format!("section {name}: {len} bytes, the payload has {left} left"))
        })?;
        let slot = match tag {
            MODES => &mut modes,
            DESCRIPTION => &mut description,
            _ => continue,
        };
        if slot.replace(body).is_some() {
            return Err(ModalFileError::Corrupt(format!("two {name} sections")));
        }
    }
    Ok((modes.ok_or_else(|| ModalFileError::Corrupt("no MODE section".into()))?, description))
}

/// The meat description of a `DESC` section body.
fn parse_description(body: &[u8]) -> Result<MeatDescription, ModalFileError> {
    let text = std::str::from_utf8(body).map_err(|e| ModalFileError::Corrupt(format!("DESC section: {e}")))?;
    MeatDescription::from_toml(text).map_err(|e| ModalFileError::Corrupt(format!("DESC section: {e}")))
}

/// The range a stored value must lie in.
#[derive(Clone, Copy)]
enum Range {
    Finite,
    NonNegative,
    Positive,
}

impl Range {
    fn holds(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Range::Finite => true,
                Range::NonNegative => v >= 0.0,
                Range::Positive => v > 0.0,
            }
    }
    fn name(self) -> &'static str {
        match self {
            Range::Finite => "finite",
            Range::NonNegative => "finite and >= 0",
            Range::Positive => "finite and > 0",
        }
    }
}

/// Every one of `values` lies in `range`; the error names the first that does not (with its index
/// if there are several).
fn check_values(what: &str, values: &[f64], range: Range) -> Result<(), ModalFileError> {
    let Some((i, v)) = values.iter().enumerate().find(|(_, v)| !range.holds(**v)) else {
        return Ok(());
    };
    let at = if values.len() > 1 { format!("[{i}]") } else { String::new() };
    Err(ModalFileError::Corrupt(format!("{what}{at} = {v} (must be {})", range.name())))
}

/// Every kept-node index in `nodes` is below `count`.
fn check_nodes(what: &str, nodes: impl IntoIterator<Item = u32>, count: usize) -> Result<(), ModalFileError> {
    match nodes.into_iter().find(|&n| n as usize >= count) {
        Some(n) => Err(ModalFileError::Corrupt(format!("{what} refers to kept node {n}, the muscle has {count}"))),
        None => Ok(()),
    }
}

impl MuscleData {
    /// The checks beyond the sizes the reader made: values in range, quads on kept nodes, a bounded
    /// mode count.
    fn check(&self, name: &str) -> Result<(), ModalFileError> {
        if self.n_modes() > MAX_MODES {
            return Err(ModalFileError::Corrupt(format!(
                "muscle {name}: {} modes (at most {MAX_MODES})",
                self.n_modes()
            )));
        }
        let what = |field: &str| format!("muscle {name}'s {field}");
        check_values(&what("mass"), &[self.mass], Range::Positive)?;
        check_values(&what("frequencies"), &self.omega, Range::NonNegative)?;
        check_values(&what("modal masses"), &self.modal_mass, Range::Positive)?;
        check_values(&what("damping ratios"), &self.zeta, Range::NonNegative)?;
        check_values(&what("node positions"), self.positions.as_flattened(), Range::Finite)?;
        check_values(&what("mode shapes"), &self.shapes, Range::Finite)?;
        check_nodes(
            &format!("a surface quad of muscle {name}"),
            self.quads.iter().flatten().copied(),
            self.node_ids.len(),
        )
    }
}

impl ModalData {
    /// Serializes to the version-2 format: the header, the `MODE` section and, with a description, the
    /// `DESC` section.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut payload = Vec::new();
        let mut section = |tag: [u8; 4], body: &[u8]| {
            payload.extend_from_slice(&tag);
            payload.extend_from_slice(&(body.len() as u64).to_le_bytes());
            payload.extend_from_slice(body);
        };
        section(MODES, &self.modes_body());
        if let Some(d) = &self.description {
            section(DESCRIPTION, d.to_toml().as_bytes());
        }
        let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
        out.extend_from_slice(MAGIC);
        out.extend_from_slice(&VERSION.to_le_bytes());
        out.extend_from_slice(&crc32fast::hash(&payload).to_le_bytes());
        out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
        out.extend_from_slice(&payload);
        out
    }

    /// The body of the `MODE` section.
    fn modes_body(&self) -> Vec<u8> {
        let mut w = W(Vec::new());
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

    /// Parses a modal file; each fault (bad magic, another version, a length other than the header's,
    /// a checksum mismatch, inconsistent contents) gives its own error naming what is wrong.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, ModalFileError> {
        let (body, description) = sections(checked_payload(bytes)?)?;
        let description = description.map(parse_description).transpose()?;
        let mut r = R { b: body, at: 0, within: "the MODE section" };
        let params = r.params()?;
        let a = r.muscle("A")?;
        let b = r.muscle("B")?;
        let nl = r.len(16, "links")?;
        let mut links = Vec::with_capacity(nl);
        for _ in 0..nl {
            links.push(LinkData { a: r.pairs("link end on A")?, b: r.pairs("link end on B")? });
        }
        let grasp_nodes = r.vu32("grasp nodes")?;
        let grasp_weights = r.vf64("grasp weights")?;
        let table_nodes = r.vu32("table nodes")?;
        let table_normal = r.vf64("table normal forces")?;
        if r.at != body.len() {
            return Err(ModalFileError::Corrupt(format!("{} bytes after the MODE section's data", body.len() - r.at)));
        }
        let data = Self { params, a, b, links, grasp_nodes, grasp_weights, table_nodes, table_normal, description };
        data.check()?;
        Ok(data)
    }

    /// The checks every index and value the plant later uses must pass (a file whose checksum holds
    /// may still come from a wrong writer).
    fn check(&self) -> Result<(), ModalFileError> {
        let p = &self.params;
        use Range::{Finite, NonNegative, Positive};
        for (name, v, range) in [
            ("Young's modulus", p.youngs_modulus, Positive),
            ("Poisson's ratio", p.poisson_ratio, Finite),
            ("density", p.density, Positive),
            ("damping ratio", p.damping_ratio, NonNegative),
            ("link stiffness", p.link_stiffness, NonNegative),
            ("link damping", p.link_damping, NonNegative),
            ("friction coefficient", p.friction, NonNegative),
            ("friction velocity", p.friction_velocity, Positive),
            ("gravity", p.gravity, NonNegative),
        ] {
            check_values(&format!("parameter {name}"), &[v], range)?;
        }
        self.a.check("A")?;
        self.b.check("B")?;
        let (na, nb) = (self.a.node_ids.len(), self.b.node_ids.len());
        for (k, l) in self.links.iter().enumerate() {
            check_nodes(&format!("link {}'s end on A", k + 1), l.a.iter().map(|p| p.0), na)?;
            check_nodes(&format!("link {}'s end on B", k + 1), l.b.iter().map(|p| p.0), nb)?;
            let weights: Vec<f64> = l.a.iter().chain(&l.b).map(|p| p.1).collect();
            check_values(&format!("link {}'s weights", k + 1), &weights, Range::Finite)?;
        }
        if self.grasp_nodes.len() != self.grasp_weights.len() || self.table_nodes.len() != self.table_normal.len() {
            return Err(ModalFileError::Corrupt("grasp or table arrays differ in length".into()));
        }
        check_nodes("the grasp patch", self.grasp_nodes.iter().copied(), nb)?;
        check_nodes("a table friction point", self.table_nodes.iter().copied(), nb)?;
        check_values("grasp weights", &self.grasp_weights, Range::Finite)?;
        check_values("table normal forces", &self.table_normal, Range::NonNegative)
    }

    /// The link grid the file was reduced with: its description's, or today's (`cell_interface::grid`) for a
    /// file without one.
    pub fn link_grid(&self) -> crate::links::LinkGrid {
        self.description.as_ref().map(MeatDescription::link_grid).unwrap_or_default()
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
