//! Error types of the meat crate.

use thiserror::Error;

/// Errors of the offline pipeline (meshing, assembly, eigen solution, statics).
#[derive(Debug, Error)]
pub enum MeatError {
    /// An element has a non-positive Jacobian determinant at a Gauss point.
    #[error("element {0} is degenerate or inverted (det J <= 0)")]
    DegenerateElement(usize),
    /// A matrix expected to be symmetric positive definite is not (e.g. a muscle not restrained).
    #[error("{0}: matrix is not positive definite")]
    NotPositiveDefinite(&'static str),
    /// The dense eigen solver failed to converge.
    #[error("eigen solver failed: {0}")]
    Eigen(String),
    /// Sparse matrix construction or factorization failed.
    #[error("sparse linear algebra failed: {0}")]
    Sparse(String),
    /// A parameter is out of its valid range.
    #[error("invalid parameter: {0}")]
    InvalidParameter(String),
}

/// Errors reading a modal file.
#[derive(Debug, Error)]
pub enum ModalFileError {
    /// The file does not start with the magic bytes `MEATMODL`.
    #[error("not a meat modal file (bad magic)")]
    BadMagic,
    /// The file's format version is not one this reader understands.
    #[error("unsupported modal file version {found} (this reader supports {supported})")]
    UnsupportedVersion {
        /// Version found in the file.
        found: u32,
        /// Version this reader supports.
        supported: u32,
    },
    /// The file ended before a field was complete.
    #[error("modal file truncated while reading {0}")]
    Truncated(&'static str),
    /// A field holds a value that is inconsistent with the rest of the file.
    #[error("modal file corrupt: {0}")]
    Corrupt(String),
    /// I/O error opening or reading the file.
    #[error("cannot read modal file: {0}")]
    Io(#[from] std::io::Error),
}
