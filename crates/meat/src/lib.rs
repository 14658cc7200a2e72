//! Deformable two-muscle meat (paper §II-B, II-C; DESIGN §2).
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod assembly;
pub mod eigen;
pub mod element;
pub mod error;
pub mod geometry;
pub mod grasp;
pub mod links;
pub mod material;
pub mod cutting;
pub mod dynamics;
pub mod mesh;
pub mod modal_file;
pub mod model;
pub mod pipeline;
pub mod reduction;
pub mod state;
pub mod statics;
