//! Deformable two-muscle meat of the cutting cell (paper §II-B, II-C; docs/design.md §2), built openly:
//! the pipeline the paper ran in a commercial FE package and Adams Flex (.mnf).
//!
//! # Pipeline
//! 1. [`mesh`]: the two muscles (A: y 0.10 → y_s − g/2, clamped; B: y_s + g/2 → 0.34, on the
//!    table), 8-node hexahedra conforming to the curved, leaning surface
//!    `y_s(x, z) = 0.22 + 0.8 (x − 0.5)² + 0.15 (z − 0.32)` ([`surface`]); default 12 × 6 × 10 per muscle.
//!    Any other piece of meat: a [`description`] (TOML, docs/meat-description.md).
//! 2. [`element`], [`assembly`]: linear elasticity, 2×2×2 Gauss stiffness and consistent mass.
//! 3. [`reduction`], [`eigen`], [`pipeline`]: `K φ = ω² M φ` (faer: Cholesky of M, self-adjoint
//!    eigen of L⁻¹KL⁻ᵀ), mass-normalized; B's three in-plane rigid modes (x, y, yaw) deflated
//!    exactly; three static grasp correction modes on B (residual flexibility of the omitted
//!    modes, re-diagonalized). Binary `reduce` writes the [`modal_file`] (versioned binary format,
//!    documented there), recording the description it was made from.
//! 4. [`model`], [`state`], [`dynamics`]: the plant's constant [`model::MeatModel`], the
//!    [`state::MeatState`] (modal q, q̇ of A and B, link flags) and [`state::MeatWorkspace`];
//!    [`dynamics::modal_accelerations`] (modal stiffness/damping, links, friction, grasp wrench),
//!    [`dynamics::grasp_patch_motion`], [`dynamics::link_forces`], [`dynamics::link_midpoints`],
//!    [`dynamics::mean_opening`], [`dynamics::energy`], [`dynamics::integrate_verlet`];
//!    [`implicit`]: the plant's velocity update with the damping and the friction slope implicit.
//! 5. [`links`]: 130 aponeurosis spring-dampers (13 columns × 10 layers, column-major from low x,
//!    top layer first), attached by the face shape functions.
//! 6. [`cutting`]: eqs. (3)-(6), swept knife segment by default, the paper's instantaneous test as
//!    an option.
//! 7. [`statics`]: full FE against modal statics under the pull.
//!
//! # Units, frames, limits
//! SI throughout (m, kg, s, N, rad); world frame, z up, table top z = 0.27 m. Modal coordinates
//! are in kg^½·m (mass-normalized shapes, modal mass 1). The model is linear and small-
//! displacement: positions are rest position + Φ q, rotations are small-angle vectors. docs/design.md §2's
//! load case keeps it valid (B displacements of centimetres, rotations of a few degrees, peak
//! strain ≈ 0.09 at element centres); a free B sliding far on the table is represented by its
//! three exact rigid in-plane modes, but its yaw is linearized, so yaw beyond ~0.1 rad distorts.
//! Gravity is not applied to the muscles: the rest state is the gravity-loaded equilibrium; it
//! only sets the table normal forces of the friction.
//!
//! # Cost per plant step (figures in `benches/meat.rs` and docs/results.md)
//! - [`implicit::implicit_velocity_increment`], what the plant calls once per 1 ms step: the forces
//!   of [`dynamics::modal_accelerations`] (the dense link product `K_L (q + (c/k) q̇)`, the friction's
//!   velocities out and forces back, the grasp wrench: `n² + 4 P n_B + 6 n_B` multiply-adds for n
//!   modes and P friction points, whatever the number of intact links) and one n × n product by the
//!   cached `(M + h C₀)⁻¹`. Both dense products run on single-precision copies with f64 accumulation
//!   (see [`implicit`] for the accuracy), built for AVX2 when the CPU has it.
//! - Every sum's order is fixed in the source (private `kernels` module): results are bit-identical
//!   across runs, machines and SIMD widths (rustc never contracts to FMA; tested).
//! - [`cutting::cut`]: O(log n_links + candidates) (broad phase in `cutting`).
//! - A cut downdates `K_L` and the cached implicit operators by rank 3 per link removed (Woodbury)
//!   instead of rebuilding them (the Gram product and Gauss–Jordan, still used at first use, when
//!   links come back, or for more than 8 at once). The downdated bits depend on the cut order:
//!   [`state::LinkOperators`] carries them in an FMU state.
//! - [`dynamics::link_midpoints`]: one single-precision product with a constant map, per camera frame.
#![deny(unsafe_code)]
#![warn(missing_docs)]
// Dense numerical kernels index several arrays with one loop variable on purpose.
#![allow(clippy::needless_range_loop)]
// `!(x > 0.0)` is meant: it also rejects NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod assembly;
pub mod cutting;
pub mod description;
pub mod dynamics;
pub mod eigen;
pub mod element;
pub mod error;
pub mod geometry;
pub mod grasp;
pub mod implicit;
// Public only for the benches (`benches/meat.rs` measures the scatter's rate by matrix size).
#[doc(hidden)]
pub mod kernels;
pub mod links;
pub mod material;
pub mod mesh;
pub mod modal_file;
pub mod model;
pub mod pipeline;
pub mod reduction;
pub mod state;
pub mod statics;
pub mod surface;

pub use cutting::{cut, CutParams, CutTest};
pub use description::MeatDescription;
pub use dynamics::{
    energy, grasp_patch_motion, integrate_verlet, link_forces, link_midpoints, mean_opening, modal_accelerations,
    GraspMotion,
};
pub use error::{DescriptionError, MeatError, ModalFileError};
pub use implicit::implicit_velocity_increment;
pub use model::{MeatModel, MeatParams};
pub use state::{LinkOperators, MeatState, MeatWorkspace};
