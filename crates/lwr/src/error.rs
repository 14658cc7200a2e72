//! Errors of model construction and of the inverse-kinematics solver.

use thiserror::Error;

/// Why a [`crate::Model`] could not be built or changed.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum ModelError {
    /// The parameter text is not valid JSON of the expected layout.
    #[error("parameter file: {0}")]
    Json(String),
    /// The chain must have exactly 7 joints.
    #[error("expected 7 joints, found {0}")]
    JointCount(usize),
    /// Only revolute joints (sigma = 0) are supported.
    #[error("joint {joint}: only revolute joints are supported (sigma = {sigma})")]
    NotRevolute {
        /// Joint number (1..7).
        joint: usize,
        /// The `sigma` found.
        sigma: u8,
    },
    /// A parameter is NaN or infinite.
    #[error("{what} of joint {joint} is not finite")]
    NotFinite {
        /// Joint number (1..7).
        joint: usize,
        /// What is wrong.
        what: &'static str,
    },
    /// A link mass must be > 0 and its inertia symmetric positive definite.
    #[error("joint {joint}: physically inconsistent inertial parameters ({what})")]
    Inertia {
        /// Joint number (1..7).
        joint: usize,
        /// What is wrong.
        what: &'static str,
    },
    /// Limits must satisfy q_min < q_max and be > 0 for velocity and torque.
    #[error("joint {joint}: invalid limits ({what})")]
    Limits {
        /// Joint number (1..7).
        joint: usize,
        /// What is wrong.
        what: &'static str,
    },
    /// A scale factor or friction coefficient is out of range.
    #[error("invalid argument: {0}")]
    Argument(&'static str),
}

/// Why the inverse kinematics did not return a solution.
#[derive(Clone, Debug, Error, PartialEq)]
pub enum IkError {
    /// The iteration budget ran out; the best configuration found is returned with its error.
    #[error("no convergence after {iterations} iterations (position error {position_error:.3e} m, orientation error {orientation_error:.3e} rad)")]
    NoConvergence {
        /// Iterations used.
        iterations: usize,
        /// Last position error (m).
        position_error: f64,
        /// Last orientation error (rad).
        orientation_error: f64,
        /// Last iterate (rad).
        q: [f64; 7],
    },
    /// The target or the initial guess contains NaN or infinity.
    #[error("target or initial guess is not finite")]
    NotFinite,
}
