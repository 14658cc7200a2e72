//! Test controller FMU `pd`: the joint interface of the cell's controller (docs/design.md §4) with a joint-space PD
//! law instead of the paper's controllers, so the master's plant–controller wiring can be run before the
//! real controller exists.
//!
//! `τ = kp (q_ref − q) − kd q̇` per joint, sampled: each step reads the inputs `cutter.q[i]`, `cutter.qd[i]`,
//! `puller.q[i]`, `puller.qd[i]` at its start t and holds the torque `cutter.tau[i]`, `puller.tau[i]`
//! it computes as the output at t + h (a digital controller with one sample of delay). The initial torque is
//! computed from the inputs at initialization.

#![deny(unsafe_code)]

use cell_interface::names::{self, Joint, Robot};
use fmi2::export::{Context, FmuModel, Log, ModelError, ModelInfo, VariableTable};
use fmi2::model_description::ScalarVariable;
use serde::{Deserialize, Serialize};

/// Joints per arm.
pub const JOINTS: usize = 7;
const ALL: usize = 2 * JOINTS;
const ARMS: [Robot; 2] = Robot::ALL;

/// Value references, in the order [`Pd::variables`] assigns them.
mod vr {
    use super::ALL;
    pub const KP: u32 = 0;
    pub const KD: u32 = 1;
    /// `cutter.q_ref[1..7]`, then `puller.q_ref[1..7]`.
    pub const Q_REF: u32 = 2;
    /// Inputs, per arm: q[1..7] then qd[1..7].
    pub const Q: u32 = Q_REF + ALL as u32;
    pub const TAU: u32 = Q + 2 * ALL as u32;
    pub const END: u32 = TAU + ALL as u32;
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Pd {
    /// Proportional gain (N·m/rad).
    kp: f64,
    /// Derivative gain (N·m·s/rad).
    kd: f64,
    q_ref: [f64; ALL],
    q: [f64; ALL],
    qd: [f64; ALL],
    tau: [f64; ALL],
}

impl Pd {
    fn control(&mut self) {
        for i in 0..ALL {
            self.tau[i] = self.kp * (self.q_ref[i] - self.q[i]) - self.kd * self.qd[i];
        }
    }

    /// The input slot of a value reference in `Q..TAU`: (is velocity, joint index 0..14).
    fn input_slot(vr: u32) -> Option<(bool, usize)> {
        let k = vr.checked_sub(vr::Q)? as usize;
        let (arm, rest) = (k / (2 * JOINTS), k % (2 * JOINTS));
        (arm < 2 && vr < vr::TAU).then_some((rest >= JOINTS, arm * JOINTS + rest % JOINTS))
    }
}

impl FmuModel for Pd {
    type State = Self;

    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "pd",
            model_name: "pd",
            description: "Joint-space PD controller tau = kp (q_ref - q) - kd qd for two 7-joint arms (test controller of the master)",
            author: "meat-cutting-cell developers",
            version: env!("CARGO_PKG_VERSION"),
            needs_resources: false,
            default_experiment: None,
        }
    }

    fn variables() -> Vec<ScalarVariable> {
        let mut t = VariableTable::new();
        t.real_parameter("kp", 50.0, "N.m/rad", "Proportional gain");
        t.real_parameter("kd", 10.0, "N.m.s/rad", "Derivative gain");
        for arm in ARMS {
            for i in 1..=JOINTS {
                t.real_parameter(
                    &format!("{}.q_ref[{i}]", arm.name()),
                    0.1 * i as f64,
                    "rad",
                    "Joint position set point",
                );
            }
        }
        for arm in ARMS {
            for i in 1..=JOINTS {
                t.real_input(&names::joint(arm, Joint::Q, i - 1), 0.0, Joint::Q.unit(), "Measured joint position");
            }
            for i in 1..=JOINTS {
                t.real_input(&names::joint(arm, Joint::Qd, i - 1), 0.0, Joint::Qd.unit(), "Measured joint velocity");
            }
        }
        for arm in ARMS {
            for i in 1..=JOINTS {
                t.real_output(&names::joint(arm, Joint::Tau, i - 1), Joint::Tau.unit(), "Joint torque command");
            }
        }
        debug_assert_eq!(t.len() as u32, vr::END);
        t.build()
    }

    fn instantiate(_ctx: &Context) -> Result<Self, String> {
        let mut q_ref = [0.0; ALL];
        for (k, r) in q_ref.iter_mut().enumerate() {
            *r = 0.1 * (k % JOINTS + 1) as f64;
        }
        Ok(Self { kp: 50.0, kd: 10.0, q_ref, q: [0.0; ALL], qd: [0.0; ALL], tau: [0.0; ALL] })
    }

    fn exit_initialization_mode(&mut self, _log: &Log) -> Result<(), ModelError> {
        self.control();
        Ok(())
    }

    fn do_step(&mut self, _t: f64, _h: f64, _log: &Log) -> Result<(), ModelError> {
        self.control();
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        let i = vr as usize;
        Ok(match vr {
            vr::KP => self.kp,
            vr::KD => self.kd,
            _ if vr < vr::Q => self.q_ref[i - vr::Q_REF as usize],
            _ if vr < vr::TAU => match Self::input_slot(vr) {
                Some((false, k)) => self.q[k],
                Some((true, k)) => self.qd[k],
                None => return Err(format!("{vr} is not a Real")),
            },
            _ => *self.tau.get(i - vr::TAU as usize).ok_or_else(|| format!("{vr} is not a Real"))?,
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err("value must be finite".to_owned());
        }
        let i = vr as usize;
        let slot = match vr {
            vr::KP => &mut self.kp,
            vr::KD => &mut self.kd,
            _ if vr < vr::Q => &mut self.q_ref[i - vr::Q_REF as usize],
            _ => match Self::input_slot(vr) {
                Some((false, k)) => &mut self.q[k],
                Some((true, k)) => &mut self.qd[k],
                None => return Err(format!("{vr} is not a settable Real")),
            },
        };
        *slot = value;
        Ok(())
    }

    fn save_state(&self) -> Self {
        self.clone()
    }

    fn restore_state(&mut self, state: &Self) {
        *self = state.clone();
    }
}

fmi2::export_fmu!(Pd);
