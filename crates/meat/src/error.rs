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
    /// The meat description cannot be read or fails its checks.
    #[error(transparent)]
    Description(#[from] DescriptionError),
}

/// Errors of a meat description (docs/meat-description.md), found before any FE work.
#[derive(Debug, Error)]
pub enum DescriptionError {
    /// Not TOML, an unknown key, or a value of the wrong type: the TOML reader's message names the key
    /// and its line.
    #[error("meat description: {0}")]
    Toml(String),
    /// A value out of its range or inconsistent with another; `field` is its TOML path.
    #[error("meat description: {field} {problem}")]
    Invalid {
        /// The field's TOML path, e.g. `muscle_b.poisson_ratio` or `surface.height_map.y[3][5]`.
        field: String,
        /// What is wrong with it.
        problem: String,
    },
    /// The file cannot be read.
    #[error("cannot read meat description: {0}")]
    Io(#[from] std::io::Error),
}

/// Errors reading a modal file, one per fault, in the order a reader checks them.
#[derive(Debug, Error)]
pub enum ModalFileError {
    /// The file holds no bytes.
    #[error("empty file (0 bytes), not a meat modal file")]
    Empty,
    /// The file does not start with the magic bytes `MEATMODL`.
    #[error("not a meat modal file (it does not start with \"MEATMODL\")")]
    BadMagic,
    /// The file's format version is not the one this reader reads.
    #[error("modal file format version {found}, this reader reads version {supported}{}", version_hint(*found, *supported))]
    UnsupportedVersion {
        /// Version found in the file.
        found: u32,
        /// Version this reader reads.
        supported: u32,
    },
    /// The file ends inside its header.
    #[error(
        "modal file truncated inside its header: {len} bytes, the header alone is {}",
        crate::modal_file::HEADER_LEN
    )]
    TruncatedHeader {
        /// Bytes in the file.
        len: usize,
    },
    /// The file is shorter than its header says.
    #[error("modal file truncated: {len} bytes, its header declares {expected}")]
    Truncated {
        /// Bytes in the file.
        len: u64,
        /// Bytes the header declares (header and payload).
        expected: u64,
    },
    /// The file is longer than its header says.
    #[error("modal file too long: {len} bytes, its header declares {expected}")]
    TooLong {
        /// Bytes in the file.
        len: u64,
        /// Bytes the header declares (header and payload).
        expected: u64,
    },
    /// The payload's CRC-32 differs from the one in the header: bytes changed after writing.
    #[error("modal file corrupt (checksum {found:#010x}, expected {expected:#010x})")]
    ChecksumMismatch {
        /// CRC-32 of the payload as read.
        found: u32,
        /// CRC-32 stored in the header.
        expected: u32,
    },
    /// The checksum holds but a field is inconsistent with the rest of the file or out of range.
    #[error("modal file inconsistent: {0}")]
    Corrupt(String),
    /// I/O error opening or reading the file.
    #[error("cannot read modal file: {0}")]
    Io(#[from] std::io::Error),
}

/// What to do about a file of another format version.
fn version_hint(found: u32, supported: u32) -> &'static str {
    if found < supported {
        " (written by an older reducer: write it again with this build's `reduce` binary)"
    } else {
        " (written by a newer reducer than this build)"
    }
}
