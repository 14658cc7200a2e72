//! The meat description (docs/meat-description.md): a TOML file whose every field defaults to today's
//! cell (docs/design.md §2), checked field by field before any FE work and turned into the pipeline's
//! [`ReduceParams`]. An empty file is today's meat.

use cell_interface::grid;
use serde::{Deserialize, Serialize};

use crate::error::{DescriptionError, MeatError};
use crate::geometry::BlockGeometry;
use crate::grasp::GraspPatchSpec;
use crate::links::LinkGrid;
use crate::material::Material;
use crate::mesh::Resolution;
use crate::modal_file::{ModalData, StoredParams, MAX_MODES};
use crate::pipeline::{reduce, ReduceParams};
use crate::surface::{CuttingSurface, HeightMap, PolynomialSurface};

/// A piece of meat: everything the offline reduction needs (docs/meat-description.md, field by field).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MeatDescription {
    /// The block's extents and the layer thickness (its `surface` is the description's `surface`).
    pub block: BlockGeometry,
    /// The aponeurosis surface `y_s(x, z)`.
    pub surface: Surface,
    /// Muscle A's material (cutter side, clamped).
    pub muscle_a: Material,
    /// Muscle B's material (puller side, on the table).
    pub muscle_b: Material,
    /// Elements per muscle along x, y (through the muscle) and z.
    pub mesh: Resolution,
    /// Modes kept and their damping.
    pub modes: Modes,
    /// The puller's grasp patch on B.
    pub grasp_patch: GraspPatchSpec,
    /// The aponeurosis links: defaults and grid.
    pub links: Links,
    /// Boundary conditions of the two muscles.
    pub boundary: Boundary,
    /// B's contact with the table.
    pub table: Table,
}

/// `[surface.polynomial]` or `[surface.height_map]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Surface {
    /// `y_s = Σ c_ij (x − x_c)^i (z − z_c)^j`.
    Polynomial(Polynomial),
    /// A uniform grid of y values, bicubic Catmull-Rom in between.
    HeightMap(HeightMapSpec),
}

impl Default for Surface {
    fn default() -> Self {
        Self::Polynomial(Polynomial::default())
    }
}

/// `[surface.polynomial]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Polynomial {
    /// Centre x_c (m).
    pub center_x: f64,
    /// Centre z_c (m).
    pub center_z: f64,
    /// Highest total power i + j a coefficient may have.
    pub degree: usize,
    /// `coefficients[i][j]` multiplies `(x − x_c)^i (z − z_c)^j`; missing entries are 0.
    pub coefficients: Vec<Vec<f64>>,
}

impl Default for Polynomial {
    fn default() -> Self {
        let p = PolynomialSurface::default();
        Self { center_x: p.center_x, center_z: p.center_z, degree: 2, coefficients: p.coefficients }
    }
}

/// `[surface.height_map]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeightMapSpec {
    /// x of the first and last grid column (m); default the block's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub x_range: Option<[f64; 2]>,
    /// z of the first and last grid row (m); default the block's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z_range: Option<[f64; 2]>,
    /// `y[j][i]`: y_s (m) at (x_i, z_j), uniformly spaced over the ranges, z_0 lowest.
    pub y: Vec<Vec<f64>>,
}

/// `[modes]`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Modes {
    /// Eigenmodes kept for A.
    pub a: usize,
    /// Eigenmodes kept for B, its three rigid modes included.
    pub b: usize,
    /// Add B's three static grasp correction modes.
    pub grasp_corrections: bool,
    /// Modal damping ratio ζ of the elastic and correction modes.
    pub damping_ratio: f64,
}

impl Default for Modes {
    fn default() -> Self {
        let p = ReduceParams::default();
        Self {
            a: p.modes_a,
            b: p.modes_b,
            grasp_corrections: p.grasp_corrections,
            damping_ratio: p.stored.damping_ratio,
        }
    }
}

/// `[links]`: the links' default stiffness and damping, and their grid's placement (derived from the
/// block unless given).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Links {
    /// Default link stiffness k (N/m).
    pub stiffness: f64,
    /// Default link damping c (N·s/m).
    pub damping: f64,
    /// x of the first column (m); default `block.x_min`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub x_first: Option<f64>,
    /// Column spacing (m); default: the columns span the block's x range.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub x_step: Option<f64>,
    /// z of the top layer (m); default half a layer spacing below `block.z_max`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z_top: Option<f64>,
    /// Layer spacing (m); default the block's height over the number of layers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub z_step: Option<f64>,
}

impl Default for Links {
    fn default() -> Self {
        let s = StoredParams::default();
        Self {
            stiffness: s.link_stiffness,
            damping: s.link_damping,
            x_first: None,
            x_step: None,
            z_top: None,
            z_step: None,
        }
    }
}

/// `[boundary]`: the boundary conditions (only today's exist).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Boundary {
    /// Muscle A: `"clamped_outer_face"`.
    pub a: String,
    /// Muscle B: `"on_table"`.
    pub b: String,
}

/// A's only boundary condition: its outer face fixed in x, y and z.
const CLAMPED_OUTER_FACE: &str = "clamped_outer_face";
/// B's only boundary condition: its bottom nodes fixed in z, free in x, y (three rigid in-plane modes).
const ON_TABLE: &str = "on_table";

impl Default for Boundary {
    fn default() -> Self {
        Self { a: CLAMPED_OUTER_FACE.into(), b: ON_TABLE.into() }
    }
}

/// `[table]`: B's friction on the table.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Table {
    /// Every `friction_stride`-th bottom node of B in x and y is a friction point (edges kept).
    pub friction_stride: usize,
    /// Default Coulomb friction coefficient μ.
    pub friction: f64,
}

impl Default for Table {
    fn default() -> Self {
        Self { friction_stride: ReduceParams::default().friction_stride, friction: StoredParams::default().friction }
    }
}

/// Most free degrees of freedom a muscle may have: the reduction solves a dense eigenproblem over them
/// (n² memory, n³ time).
pub const MAX_FREE_DOFS: usize = 12_000;

/// Rounds a derived length to the nanometre, so that a block given in decimals gives the grid in the
/// same decimals exactly (the default block gives `cell_interface::grid`'s constants bit for bit).
fn nanometres(v: f64) -> f64 {
    (v * 1e9).round() / 1e9
}

fn invalid(field: impl Into<String>, problem: impl Into<String>) -> DescriptionError {
    DescriptionError::Invalid { field: field.into(), problem: problem.into() }
}

fn require(ok: bool, field: &str, problem: impl FnOnce() -> String) -> Result<(), DescriptionError> {
    if ok {
        Ok(())
    } else {
        Err(invalid(field, problem()))
    }
}

/// `field = v` must be finite.
fn finite(field: &str, v: f64) -> Result<(), DescriptionError> {
    require(v.is_finite(), field, || format!("= {v} must be a finite number"))
}

/// `field = v` must be > 0 (`unit` in the message).
fn positive(field: &str, v: f64, unit: &str) -> Result<(), DescriptionError> {
    require(v > 0.0, field, || format!("= {v} must be > 0 {unit}"))
}

fn non_negative(field: &str, v: f64) -> Result<(), DescriptionError> {
    require(v >= 0.0, field, || format!("= {v} must be >= 0"))
}

impl MeatDescription {
    /// Parses a description; unknown keys and wrongly typed values are refused, naming the key.
    pub fn from_toml(text: &str) -> Result<Self, DescriptionError> {
        toml::from_str(text).map_err(|e| DescriptionError::Toml(e.to_string()))
    }

    /// Reads and parses a description file.
    pub fn read(path: &std::path::Path) -> Result<Self, DescriptionError> {
        Self::from_toml(&std::fs::read_to_string(path)?)
    }

    /// The description with every field written out (what the modal file's `DESC` section holds).
    pub fn to_toml(&self) -> String {
        // Tables of numbers, strings and arrays always serialize; the message is for a future field that would not.
        toml::to_string(self).expect("a meat description serializes to TOML")
    }

    /// The link grid: 13 × 10 always (the FMUs' interface), placed by `[links]` or derived from the block as
    /// today's: columns from `x_min` to `x_max`, layers at the middles of ten equal slices of the height.
    pub fn link_grid(&self) -> LinkGrid {
        let b = &self.block;
        let l = &self.links;
        let x_step = l.x_step.unwrap_or_else(|| nanometres((b.x_max - b.x_min) / (grid::COLUMNS - 1) as f64));
        let z_step = l.z_step.unwrap_or_else(|| nanometres((b.z_max - b.z_min) / grid::LAYERS as f64));
        LinkGrid {
            x_first: l.x_first.unwrap_or(b.x_min),
            x_step,
            n_columns: grid::COLUMNS,
            z_top: l.z_top.unwrap_or_else(|| nanometres(b.z_max - 0.5 * z_step)),
            z_step,
            n_layers: grid::LAYERS,
        }
    }

    /// Checks the description (each field's rule: docs/meat-description.md) and makes the pipeline's parameters;
    /// no FE work is done, so a bad description fails at once.
    pub fn reduce_params(&self) -> Result<ReduceParams, DescriptionError> {
        self.check_finite()?;
        self.check_block()?;
        check_material("muscle_a", &self.muscle_a)?;
        check_material("muscle_b", &self.muscle_b)?;
        self.check_scalars()?;
        let links = self.link_grid();
        self.check_link_grid(&links)?;
        self.check_mesh()?;
        self.check_modes()?;
        let geometry = self.geometry()?;
        self.check_layer(&geometry)?;
        self.check_patch(&geometry)?;
        let stored = StoredParams {
            damping_ratio: self.modes.damping_ratio,
            link_stiffness: self.links.stiffness,
            link_damping: self.links.damping,
            friction: self.table.friction,
            ..StoredParams::default()
        };
        Ok(ReduceParams {
            geometry,
            resolution: self.mesh,
            material_a: self.muscle_a,
            material_b: self.muscle_b,
            modes_a: self.modes.a,
            modes_b: self.modes.b,
            grasp_corrections: self.modes.grasp_corrections,
            patch: self.grasp_patch,
            links,
            stored,
            friction_stride: self.table.friction_stride,
        })
    }

    /// Checks, reduces and returns the modal file's content, which records this description.
    pub fn reduce(&self) -> Result<ModalData, MeatError> {
        let mut data = reduce(self.reduce_params()?)?;
        data.description = Some(self.clone());
        Ok(data)
    }

    /// Every number is finite (TOML allows `nan` and `inf`).
    fn check_finite(&self) -> Result<(), DescriptionError> {
        let (b, p, l) = (&self.block, &self.grasp_patch, &self.links);
        let scalars = [
            ("block.x_min", b.x_min),
            ("block.x_max", b.x_max),
            ("block.z_min", b.z_min),
            ("block.z_max", b.z_max),
            ("block.y_a_outer", b.y_a_outer),
            ("block.y_b_outer", b.y_b_outer),
            ("block.layer_thickness", b.layer_thickness),
            ("modes.damping_ratio", self.modes.damping_ratio),
            ("grasp_patch.center_x", p.center_x),
            ("grasp_patch.center_y", p.center_y),
            ("grasp_patch.half_x", p.half_x),
            ("grasp_patch.half_y", p.half_y),
            ("grasp_patch.z_top", p.z_top),
            ("grasp_patch.depth", p.depth),
            ("links.stiffness", l.stiffness),
            ("links.damping", l.damping),
            ("table.friction", self.table.friction),
        ];
        for (field, v) in scalars {
            finite(field, v)?;
        }
        let grid = [
            ("links.x_first", l.x_first),
            ("links.x_step", l.x_step),
            ("links.z_top", l.z_top),
            ("links.z_step", l.z_step),
        ];
        for (field, v) in grid {
            v.map_or(Ok(()), |v| finite(field, v))?;
        }
        self.surface.check_finite()
    }
}

/// E > 0, −1 < ν < 0.5, ρ > 0 (the ranges where the isotropic elasticity of [`Material::d_matrix`] is
/// positive definite and the mass positive).
fn check_material(name: &str, m: &Material) -> Result<(), DescriptionError> {
    let field = |f: &str| format!("{name}.{f}");
    for (f, v) in [("youngs_modulus", m.youngs_modulus), ("poisson_ratio", m.poisson_ratio), ("density", m.density)] {
        finite(&field(f), v)?;
    }
    positive(&field("youngs_modulus"), m.youngs_modulus, "Pa")?;
    let nu = m.poisson_ratio;
    require(nu < 0.5, &field("poisson_ratio"), || format!("= {nu} must be < 0.5 (0.5 is incompressible)"))?;
    require(nu > -1.0, &field("poisson_ratio"), || format!("= {nu} must be > -1"))?;
    positive(&field("density"), m.density, "kg/m³")
}

/// Free dofs of A (clamped outer face) and of B (bottom fixed in z) on `r`, saturating.
fn free_dofs(r: Resolution) -> (usize, usize) {
    let (i, j, k) = (r.nx.saturating_add(1), r.ny.saturating_add(1), r.nz.saturating_add(1));
    let face = i.saturating_mul(k);
    let a = face.saturating_mul(r.ny).saturating_mul(3);
    let b = i.saturating_mul(j).saturating_mul(k).saturating_mul(3).saturating_sub(i.saturating_mul(j));
    (a, b)
}

impl MeatDescription {
    /// The block's extents are ordered, the layer thickness positive.
    fn check_block(&self) -> Result<(), DescriptionError> {
        let b = &self.block;
        require(b.x_min < b.x_max, "block.x_max", || format!("= {} must be > block.x_min = {}", b.x_max, b.x_min))?;
        require(b.z_min < b.z_max, "block.z_max", || format!("= {} must be > block.z_min = {}", b.z_max, b.z_min))?;
        require(b.y_a_outer < b.y_b_outer, "block.y_b_outer", || {
            format!("= {} must be > block.y_a_outer = {}", b.y_b_outer, b.y_a_outer)
        })?;
        positive("block.layer_thickness", b.layer_thickness, "m")
    }

    /// The links', damping's and table's scalars and the boundary conditions.
    fn check_scalars(&self) -> Result<(), DescriptionError> {
        non_negative("links.stiffness", self.links.stiffness)?;
        non_negative("links.damping", self.links.damping)?;
        non_negative("modes.damping_ratio", self.modes.damping_ratio)?;
        non_negative("table.friction", self.table.friction)?;
        let s = self.table.friction_stride;
        require(s >= 1, "table.friction_stride", || format!("= {s} must be >= 1"))?;
        let (a, b) = (&self.boundary.a, &self.boundary.b);
        require(a == CLAMPED_OUTER_FACE, "boundary.a", || {
            format!("= {a:?}: muscle A's only boundary condition is {CLAMPED_OUTER_FACE:?} (its outer face fixed)")
        })?;
        require(b == ON_TABLE, "boundary.b", || {
            format!("= {b:?}: muscle B's only boundary condition is {ON_TABLE:?} (bottom fixed in z, free in x and y)")
        })
    }

    /// At least one element a direction, no more free dofs than [`MAX_FREE_DOFS`], and elements no
    /// longer than the link grid's spacing in x and z, so each link column and layer falls in its own
    /// row of elements.
    fn check_mesh(&self) -> Result<(), DescriptionError> {
        let r = self.mesh;
        for (f, n) in [("mesh.nx", r.nx), ("mesh.ny", r.ny), ("mesh.nz", r.nz)] {
            require(n >= 1, f, || format!("= {n} must be >= 1"))?;
        }
        let (a, b) = free_dofs(r);
        require(a.max(b) <= MAX_FREE_DOFS, "mesh", || {
            format!(
                "= {} × {} × {} gives a muscle {} free dofs, more than the dense eigensolver's {MAX_FREE_DOFS}",
                r.nx,
                r.ny,
                r.nz,
                a.max(b)
            )
        })?;
        let (blk, grid) = (&self.block, self.link_grid());
        let tol = 1e-9;
        for (f, n, len, step, what) in [
            ("mesh.nx", r.nx, blk.x_max - blk.x_min, grid.x_step, "columns"),
            ("mesh.nz", r.nz, blk.z_max - blk.z_min, grid.z_step, "layers"),
        ] {
            let need = (len / step - tol).ceil().max(1.0);
            require(len / n as f64 <= step * (1.0 + tol), f, || {
                format!(
                    "= {n} is too coarse for the link grid: elements {:.4} m long, the link {what} {step:.4} m apart \
                     (needs >= {need})",
                    len / n as f64
                )
            })?;
        }
        Ok(())
    }

    /// A keeps at least one mode, B at least its three rigid ones, neither more than its mesh has or
    /// than the modal file holds.
    fn check_modes(&self) -> Result<(), DescriptionError> {
        let (dofs_a, dofs_b) = free_dofs(self.mesh);
        let corrections = if self.modes.grasp_corrections { 3 } else { 0 };
        for (f, n, least, dofs, extra) in
            [("modes.a", self.modes.a, 1, dofs_a, 0), ("modes.b", self.modes.b, 3, dofs_b, corrections)]
        {
            require(n >= least, f, || format!("= {n} must be >= {least}"))?;
            require(n <= dofs, f, || format!("= {n}: the mesh has only {dofs} free dofs (modes) for this muscle"))?;
            require(n + extra <= MAX_MODES, f, || {
                format!("= {n} (+ {extra} corrections) exceeds the modal file's {MAX_MODES}")
            })?;
        }
        Ok(())
    }

    /// The block geometry with the described surface.
    fn geometry(&self) -> Result<BlockGeometry, DescriptionError> {
        Ok(BlockGeometry { surface: self.surface.cutting_surface(&self.block)?, ..self.block.clone() })
    }

    /// Each muscle is at least one element (the larger of the in-plane element sizes) thick everywhere:
    /// the layer y_s ± g/2 stays that far inside [y_a_outer, y_b_outer], sampled on a grid of about
    /// eight points per element (at least 64, at most 512 intervals a direction).
    fn check_layer(&self, g: &BlockGeometry) -> Result<(), DescriptionError> {
        let r = self.mesh;
        let h = ((g.x_max - g.x_min) / r.nx as f64).max((g.z_max - g.z_min) / r.nz as f64);
        let (sx, sz) = ((8 * r.nx).clamp(64, 512), (8 * r.nz).clamp(64, 512));
        // The thinnest point of either muscle: (thickness, muscle, x, z).
        let mut thinnest = (f64::INFINITY, "A", 0.0, 0.0);
        for k in 0..=sz {
            let z = g.z_min + (g.z_max - g.z_min) * k as f64 / sz as f64;
            for i in 0..=sx {
                let x = g.x_min + (g.x_max - g.x_min) * i as f64 / sx as f64;
                let (a, b) = (g.y_face_a(x, z) - g.y_a_outer, g.y_b_outer - g.y_face_b(x, z));
                let here = if a <= b { (a, "A", x, z) } else { (b, "B", x, z) };
                // `!(<)` also takes a NaN (a surface that overflows), so it is reported
                if !(here.0 >= thinnest.0) {
                    thinnest = here;
                }
            }
        }
        let (thick, muscle, x, z) = thinnest;
        let face = if muscle == "A" { "y_a_outer" } else { "y_b_outer" };
        require(thick >= h, &self.surface.field_near(&self.block, x, z), || {
            format!(
                "puts muscle {muscle} {thick:.4} m thick at (x, z) = ({x:.4}, {z:.4}) m (y_s = {:.4} m), less than one \
                 element ({h:.4} m): the layer y_s ± g/2 must stay one element inside block.{face}",
                g.surface.y(x, z)
            )
        })
    }

    /// The link grid's spacings are positive and its 13 × 10 points lie on the block.
    fn check_link_grid(&self, l: &LinkGrid) -> Result<(), DescriptionError> {
        positive("links.x_step", l.x_step, "m")?;
        positive("links.z_step", l.z_step, "m")?;
        let (b, tol) = (&self.block, 1e-9);
        let x_last = l.x_first + l.x_step * (l.n_columns - 1) as f64;
        let z_bottom = l.z_top - l.z_step * (l.n_layers - 1) as f64;
        require(l.x_first >= b.x_min - tol && x_last <= b.x_max + tol, "links.x_first", || {
            format!(
                "/x_step put the columns at x {:.4}..{x_last:.4} m, outside the block {}..{}",
                l.x_first, b.x_min, b.x_max
            )
        })?;
        require(z_bottom >= b.z_min - tol && l.z_top <= b.z_max + tol, "links.z_top", || {
            format!(
                "/z_step put the layers at z {z_bottom:.4}..{:.4} m, outside the block {}..{}",
                l.z_top, b.z_min, b.z_max
            )
        })
    }

    /// The grasp patch has a positive size and its centre lies in muscle B at the patch's top.
    fn check_patch(&self, g: &BlockGeometry) -> Result<(), DescriptionError> {
        let p = &self.grasp_patch;
        positive("grasp_patch.half_x", p.half_x, "m")?;
        positive("grasp_patch.half_y", p.half_y, "m")?;
        positive("grasp_patch.depth", p.depth, "m")?;
        require(p.center_x >= g.x_min && p.center_x <= g.x_max, "grasp_patch.center_x", || {
            format!("= {} lies outside the block's x range {}..{}", p.center_x, g.x_min, g.x_max)
        })?;
        require(p.z_top > g.z_min && p.z_top <= g.z_max, "grasp_patch.z_top", || {
            format!("= {} lies outside the block's z range {}..{}", p.z_top, g.z_min, g.z_max)
        })?;
        let y_layer = g.y_face_b(p.center_x, p.z_top);
        require(p.center_y > y_layer && p.center_y < g.y_b_outer, "grasp_patch.center_y", || {
            format!(
                "= {} lies outside muscle B (y {y_layer:.4}..{} m at the patch's x and top)",
                p.center_y, g.y_b_outer
            )
        })
    }
}

impl Surface {
    /// Every coefficient or grid value (and range) is finite.
    fn check_finite(&self) -> Result<(), DescriptionError> {
        match self {
            Self::Polynomial(p) => {
                finite("surface.polynomial.center_x", p.center_x)?;
                finite("surface.polynomial.center_z", p.center_z)?;
                for (i, row) in p.coefficients.iter().enumerate() {
                    for (j, c) in row.iter().enumerate() {
                        finite(&format!("surface.polynomial.coefficients[{i}][{j}]"), *c)?;
                    }
                }
            }
            Self::HeightMap(h) => {
                for (name, range) in [("x_range", h.x_range), ("z_range", h.z_range)] {
                    for (k, v) in range.iter().flatten().enumerate() {
                        finite(&format!("surface.height_map.{name}[{k}]"), *v)?;
                    }
                }
                for (j, row) in h.y.iter().enumerate() {
                    for (i, y) in row.iter().enumerate() {
                        finite(&format!("surface.height_map.y[{j}][{i}]"), *y)?;
                    }
                }
            }
        }
        Ok(())
    }

    /// The surface the mesh follows, after the checks of its shape: no polynomial term above the degree;
    /// a rectangular height map of at least 3 × 3 values whose ranges are ordered and cover the block.
    fn cutting_surface(&self, b: &BlockGeometry) -> Result<CuttingSurface, DescriptionError> {
        match self {
            Self::Polynomial(p) => {
                for (i, row) in p.coefficients.iter().enumerate() {
                    if let Some(j) = (0..row.len()).find(|j| i + j > p.degree && row[*j] != 0.0) {
                        return Err(invalid(
                            format!("surface.polynomial.coefficients[{i}][{j}]"),
                            format!("is the term of x^{i} z^{j}, above surface.polynomial.degree = {}", p.degree),
                        ));
                    }
                }
                Ok(CuttingSurface::Polynomial(PolynomialSurface {
                    center_x: p.center_x,
                    center_z: p.center_z,
                    coefficients: p.coefficients.clone(),
                }))
            }
            Self::HeightMap(h) => h.height_map(b).map(CuttingSurface::HeightMap),
        }
    }

    /// The field to blame for the surface at (x, z): the polynomial, or the height map's nearest grid value.
    fn field_near(&self, b: &BlockGeometry, x: f64, z: f64) -> String {
        match self {
            Self::Polynomial(_) => "surface.polynomial".into(),
            Self::HeightMap(h) => {
                let ([x0, x1], [z0, z1]) = h.ranges(b);
                let nx = h.y.first().map_or(1, Vec::len).max(2);
                let near = |s: f64, lo: f64, hi: f64, n: usize| {
                    ((s - lo) / (hi - lo) * (n - 1) as f64).round().clamp(0.0, (n - 1) as f64)
                };
                let (i, j) = (near(x, x0, x1, nx), near(z, z0, z1, h.y.len().max(2)));
                format!("surface.height_map.y[{j}][{i}]")
            }
        }
    }
}

impl HeightMapSpec {
    /// The grid's x and z ranges (m), the block's unless given.
    fn ranges(&self, b: &BlockGeometry) -> ([f64; 2], [f64; 2]) {
        (self.x_range.unwrap_or([b.x_min, b.x_max]), self.z_range.unwrap_or([b.z_min, b.z_max]))
    }

    fn height_map(&self, b: &BlockGeometry) -> Result<HeightMap, DescriptionError> {
        let min = HeightMap::MIN_POINTS;
        let rows = self.y.len();
        require(rows >= min, "surface.height_map.y", || format!("has {rows} rows (z values), at least {min} needed"))?;
        let nx = self.y[0].len();
        require(nx >= min, "surface.height_map.y[0]", || format!("has {nx} values (x), at least {min} needed"))?;
        if let Some(j) = self.y.iter().position(|r| r.len() != nx) {
            return Err(invalid(
                format!("surface.height_map.y[{j}]"),
                format!("has {} values, row 0 has {nx}", self.y[j].len()),
            ));
        }
        let (xr, zr) = self.ranges(b);
        let tol = 1e-9;
        for (name, r, lo, hi) in [("x_range", xr, b.x_min, b.x_max), ("z_range", zr, b.z_min, b.z_max)] {
            require(
                r[0] < r[1] && r[0] <= lo + tol && r[1] >= hi - tol,
                &format!("surface.height_map.{name}"),
                || format!("= [{}, {}] must be increasing and cover the block's {lo}..{hi}", r[0], r[1]),
            )?;
        }
        HeightMap::new(xr, zr, &self.y).ok_or_else(|| invalid("surface.height_map.y", "is not a rectangular grid"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An empty description is today's meat: the pipeline's defaults, bit for bit (so its MODE section is
    /// today's byte for byte), the link grid `cell_interface::grid`'s.
    #[test]
    fn the_empty_description_is_todays_meat() {
        let d = MeatDescription::from_toml("").expect("parses");
        assert_eq!(d, MeatDescription::default());
        let grid = d.link_grid();
        let bits = |g: &LinkGrid| [g.x_first, g.x_step, g.z_top, g.z_step].map(f64::to_bits);
        assert_eq!(bits(&grid), bits(&LinkGrid::default()));
        assert_eq!(d.reduce_params().expect("valid"), ReduceParams::default());
    }
}
