//! Deformable two-muscle meat (paper §II-B, II-C; DESIGN §2).
#![deny(unsafe_code)]
#![warn(missing_docs)]

pub mod assembly;
pub mod eigen;
pub mod element;
pub mod error;
pub mod geometry;
pub mod material;
pub mod mesh;
