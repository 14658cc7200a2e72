//! Rigid-body kinematics and dynamics of a serial 7-joint revolute chain in Khalil's modified
//! Denavit–Hartenberg (MDH) notation, with the KUKA LWR4+ of Long, Khalil & Martinet (ICAR 2013) as
//! its data: Table I for the geometry, `reference/lwr/lwr_params.json` for everything else.
//!
//! Pinocchio-style split: a [`Model`] holds constants, a [`Data`] holds every workspace and result,
//! and each algorithm is a free function `algo(&model, &mut data, inputs…)` in its own module.
//! No algorithm allocates.
//!
//! | paper | here |
//! |---|---|
//! | eq. (1) `x_i`, `ẋ = J θ̇`, `ẍ = J θ̈ + J̇ θ̇` | [`kinematics::forward`], [`jacobian::tool_jacobian`], [`jdot::tool_jdot_qd`] |
//! | eq. (2) `τ = A θ̈ + H + Jᵀ h` | [`crba::mass_matrix`] (A), [`rnea::nonlinear_effects`] (H), [`rnea::rnea`], [`aba::aba`] |
//! | eqs. (15)–(17), (20) | [`Data::update_all`]: J, J̇q̇, A, H at once; or [`Data::update_kinematics`] (J, J̇q̇) and τ = A w + H by [`rnea::rnea_from_frames`] |
//!
//! # Conventions (same as `reference/lwr/README.md`)
//! - SI units; angles in rad.
//! - World frame: the cutter's flange at the origin. MDH frame 0 of each robot is its [`Model::base`],
//!   0.3105 m above the flange: [0, 0, 0.3105] (cutter) and [0, 0.4, 0.3105] (puller), world-aligned.
//!   Gravity [0, 0, −9.81] m/s² in the world frame.
//! - Tool point = origin of frame 7 + 0.10 m along z7; the tool frame has the axes of frame 7.
//! - Jacobian rows are `[v; ω]` (linear velocity of the tool point first), both in world axes.
//!   `J̇q̇` is the *classical* acceleration `[a; ω̇]` of the tool point at q̈ = 0.
//! - `A(q) q̈ + H(q, q̇) = τ + Jᵀ F`, `H = C q̇ + g + f_v ∘ q̇`. τ_j acts on link j about +z_j. F is the
//!   wrench the environment exerts on the tool (world axes, moment about the tool point); the paper's
//!   h in eq. (2) is the opposite, the wrench the robot exerts (h = −F).
//! - sin and cos of the joint angles are [`trig::sin_cos_8`]'s (fdlibm's algorithm, within 1 ulp of libm
//!   and the same on every machine), not libm's.
//! - Viscous friction f_v (N·m·s/rad) is a model option, zero by default (the json has 0); RNEA, H and
//!   ABA include it; A and g do not. The plant sets 0.1 with [`Model::set_viscous_friction`].
//!
//! ```
//! use lwr::{Model, Data, Robot, kinematics, jacobian, aba};
//! let model = Model::lwr4_cutter();
//! let mut data = Data::new(&model);
//! let q = Robot::Cutter.initial_configuration();
//! let tool = kinematics::forward(&model, &mut data, &q);
//! assert!((tool.translation - lwr::Vector3::new(0.36, 0.21, 0.45)).norm() < 1e-12);
//! let j = jacobian::tool_jacobian(&model, &mut data, &q);
//! assert_eq!(j.nrows(), 6);
//! let g = lwr::rnea::gravity(&model, &mut data, &q);
//! let qdd = aba::aba(&model, &mut data, &q, &lwr::Vector7::zeros(), &g, None);
//! assert!(qdd.norm() < 1e-9); // gravity compensation holds the arm still
//! ```
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod aba;
pub mod crba;
mod data;
pub mod energy;
mod error;
pub mod forward_dynamics;
pub mod ik;
pub mod jacobian;
pub mod jdot;
pub mod kinematics;
pub mod math;
mod mdh;
mod model;
pub mod params;
pub mod rnea;
pub mod trig;

pub use data::Data;
pub use error::{IkError, ModelError};
pub use math::{Matrix3, Matrix6, Matrix6x7, Matrix7, Matrix7x6, Placement, Vector3, Vector6, Vector7, NJ};
pub use model::{Inertial, Limits, MdhJoint, Model, Robot};
pub use params::Params;
