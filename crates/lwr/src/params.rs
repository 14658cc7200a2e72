//! The LWR4+ parameter file `reference/lwr/lwr_params.json`, embedded at compile time.
//!
//! The numbers are never retyped: [`LWR_PARAMS_JSON`] is the file itself (`include_str!`) and
//! [`Params::parse`] reads it with serde. Source of the numbers (from the file's `source`): the
//! inertials and limits of CentroEPiaggio/kuka-lwr `lwr_description/model/kuka_lwr.urdf.xacro`
//! (commit 464d48c0), moved into the Khalil MDH frames of the paper's Table I. They are nominal
//! geometric values, not an identified parameter set.

use serde::Deserialize;

use crate::error::ModelError;

/// The text of `reference/lwr/lwr_params.json`.
pub const LWR_PARAMS_JSON: &str = include_str!("../../../reference/lwr/lwr_params.json");

/// One joint/link record of the file (`joints[j-1]`). Frames: MDH frame j.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct JointParams {
    /// Joint number, 1..7.
    pub j: usize,
    /// Joint type: 0 revolute, 1 prismatic (only 0 is supported).
    pub sigma: u8,
    /// MDH twist α_j (rad).
    pub alpha: f64,
    /// MDH distance d_j along x_{j-1} (m).
    pub d: f64,
    /// MDH offset r_j along z_j (m).
    pub r: f64,
    /// Constant added to the joint variable: θ_j = q_j + theta_offset (rad).
    pub theta_offset: f64,
    /// Link mass (kg).
    pub mass: f64,
    /// Centre of mass of link j in frame j (m).
    pub com: [f64; 3],
    /// Inertia of link j about its centre of mass, axes of frame j (kg·m²), row-major.
    pub inertia_com: [[f64; 3]; 3],
    /// Lower position limit (rad).
    pub q_min: f64,
    /// Upper position limit (rad).
    pub q_max: f64,
    /// Torque limit, symmetric (N·m).
    pub tau_max: f64,
    /// Velocity limit, symmetric (rad/s).
    pub qd_max: f64,
    /// Rotor inertia reflected to the joint (kg·m²), added to A_jj.
    #[serde(default)]
    pub rotor_inertia: f64,
    /// Viscous friction coefficient (N·m·s/rad).
    #[serde(default)]
    pub viscous_friction: f64,
}

/// The frame-0 origins of the two robots in the world frame (m).
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Bases {
    /// Cutting robot.
    pub cutter: [f64; 3],
    /// Pulling robot.
    pub puller: [f64; 3],
}

/// One entry of `initial_configurations`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct InitialConfiguration {
    /// Joint positions (rad).
    pub q: [f64; 7],
    /// Tool point at `q`, world frame (m).
    pub tool_point: [f64; 3],
    /// Tool orientation at `q`, world frame, row-major.
    #[serde(rename = "tool_R")]
    pub tool_rotation: [[f64; 3]; 3],
}

/// `initial_configurations` of the file.
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct InitialConfigurations {
    /// Cutting robot: tool at its home (0.36, 0.21, 0.45) m.
    pub cutter: InitialConfiguration,
    /// Pulling robot: tool on the grasp patch (0.50, 0.31, 0.37) m.
    pub puller: InitialConfiguration,
}

/// The whole parameter file (unknown keys are ignored).
#[derive(Clone, Debug, Deserialize, PartialEq)]
pub struct Params {
    /// Gravity in the world frame (m/s²).
    pub gravity: [f64; 3],
    /// Tool point offset along z7 from the frame-7 origin (m).
    pub tool_point_offset_z7: f64,
    /// Frame-0 origins of the two robots (world frame, m).
    pub bases: Bases,
    /// Joints 1..7.
    pub joints: Vec<JointParams>,
    /// Initial configurations of the two robots.
    pub initial_configurations: InitialConfigurations,
}

impl Params {
    /// Parses a parameter file with the layout of `lwr_params.json`.
    pub fn parse(text: &str) -> Result<Params, ModelError> {
        let p: Params = serde_json::from_str(text).map_err(|e| ModelError::Json(e.to_string()))?;
        if p.joints.len() != crate::NJ {
            return Err(ModelError::JointCount(p.joints.len()));
        }
        Ok(p)
    }

    /// The embedded `lwr_params.json`, parsed once.
    pub fn lwr4() -> &'static Params {
        static PARAMS: std::sync::OnceLock<Params> = std::sync::OnceLock::new();
        PARAMS.get_or_init(|| {
            // The file is part of the source tree, not outside input; `embedded_params_parse` tests it.
            #[allow(clippy::expect_used)]
            Params::parse(LWR_PARAMS_JSON).expect("embedded lwr_params.json is valid")
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_params_parse() {
        let p = Params::parse(LWR_PARAMS_JSON).unwrap();
        assert_eq!(p.joints.len(), 7);
        assert_eq!(p.joints[2].r, 0.4);
        assert_eq!(p.bases.puller, [0.0, 0.4, 0.3105]);
        assert_eq!(p.tool_point_offset_z7, 0.1);
    }

    #[test]
    fn malformed_params_are_an_error_not_a_panic() {
        assert!(matches!(Params::parse("{"), Err(ModelError::Json(_))));
        let mut v: serde_json::Value = serde_json::from_str(LWR_PARAMS_JSON).unwrap();
        v["joints"].as_array_mut().unwrap().pop();
        assert!(matches!(Params::parse(&v.to_string()), Err(ModelError::JointCount(6))));
    }
}
