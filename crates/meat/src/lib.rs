//! Deformable meat model (placeholder until the meat issue lands).
#![deny(unsafe_code)]
