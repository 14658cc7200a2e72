//! Test plant FMU `arm`: the joint interface of the cell's plant (docs/design.md §4) without its physics, so the
//! master and third-party controllers can be tested before the real plant exists.
//!
//! Two 7-joint arms, `cutter` and `puller`; every joint is an independent damped rotor
//! `J q̈ = τ − b q̇` (J `inertia`, b `friction`), integrated by RK4 at a fixed internal step `h_int`, the last
//! sub-step shortened to land on the communication point (the plant's scheme). Inputs `cutter.tau[i]`,
//! `puller.tau[i]`; outputs `cutter.q[i]`, `cutter.qd[i]`, `puller.q[i]`, `puller.qd[i]`; initial positions
//! `cutter.q0[i]`, `puller.q0[i]`.
//!
//! For the master's failure tests it can fail on purpose: with `fault` = 1, 2 or 3 the first step that
//! passes `fault_time` returns fmi2Discard, fmi2Error or fmi2Fatal.

#![deny(unsafe_code)]

use cell_interface::names::{self, Joint, Robot};
use fmi2::export::{Context, FmuModel, Log, ModelError, ModelInfo, VariableTable};
use fmi2::model_description::{DefaultExperiment, ScalarVariable};
use serde::{Deserialize, Serialize};

/// The most internal steps one `fmi2DoStep` takes.
const MAX_INTERNAL_STEPS: u64 = 1_000_000;

/// Joints per arm.
pub const JOINTS: usize = 7;
/// Both arms' joints: cutter 0..7, puller 7..14.
const ALL: usize = 2 * JOINTS;
const ARMS: [Robot; 2] = Robot::ALL;

/// Value references, in the order [`Arm::variables`] assigns them.
mod vr {
    use super::ALL;
    pub const INERTIA: u32 = 0;
    pub const FRICTION: u32 = 1;
    pub const H_INT: u32 = 2;
    pub const FAULT: u32 = 3;
    pub const FAULT_TIME: u32 = 4;
    /// `cutter.q0[1..7]`, then `puller.q0[1..7]`.
    pub const Q0: u32 = 5;
    pub const TAU: u32 = Q0 + ALL as u32;
    pub const Q: u32 = TAU + ALL as u32;
    /// Interleaved per arm: `cutter.q`, `cutter.qd`, `puller.q`, `puller.qd` (7 each).
    pub const END: u32 = Q + 2 * ALL as u32;
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Arm {
    /// Joint inertia J (kg·m²), the same for every joint.
    inertia: f64,
    /// Viscous joint friction b (N·m·s/rad).
    friction: f64,
    /// Internal RK4 step (s).
    h_int: f64,
    /// 0 none, 1 discard, 2 error, 3 fatal.
    fault: i32,
    /// The first step ending after this time fails (s).
    fault_time: f64,
    q0: [f64; ALL],
    tau: [f64; ALL],
    q: [f64; ALL],
    qd: [f64; ALL],
}

impl Arm {
    /// One RK4 step of length `h` of every joint (they are independent).
    fn rk4(&mut self, h: f64) {
        let (j, b) = (self.inertia, self.friction);
        for i in 0..ALL {
            let tau = self.tau[i];
            let acc = |qd: f64| (tau - b * qd) / j;
            let (q, qd) = (self.q[i], self.qd[i]);
            let (k1q, k1v) = (qd, acc(qd));
            let (k2q, k2v) = (qd + 0.5 * h * k1v, acc(qd + 0.5 * h * k1v));
            let (k3q, k3v) = (qd + 0.5 * h * k2v, acc(qd + 0.5 * h * k2v));
            let (k4q, k4v) = (qd + h * k3v, acc(qd + h * k3v));
            self.q[i] = q + h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
            self.qd[i] = qd + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
    }

    /// The output slot of a value reference in `Q..END`: (is velocity, joint index 0..14).
    fn output_slot(vr: u32) -> Option<(bool, usize)> {
        let k = vr.checked_sub(vr::Q)? as usize;
        let (arm, rest) = (k / (2 * JOINTS), k % (2 * JOINTS));
        (arm < 2).then_some((rest >= JOINTS, arm * JOINTS + rest % JOINTS))
    }
}

impl FmuModel for Arm {
    type State = Self;

    fn info() -> ModelInfo {
        ModelInfo {
            model_identifier: "arm",
            model_name: "arm",
            description: "Two 7-joint arms as independent damped joints J q'' = tau - b q' (test plant of the master)",
            author: "meat-cutting-cell developers",
            version: env!("CARGO_PKG_VERSION"),
            needs_resources: false,
            default_experiment: Some(DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(2.0),
                tolerance: None,
                step_size: Some(1e-3),
            }),
        }
    }

    fn variables() -> Vec<ScalarVariable> {
        let mut t = VariableTable::new();
        let j = t.real_parameter("inertia", 0.5, "kg.m2", "Joint inertia J, every joint");
        t.with_range(j, Some(1e-9), None);
        t.real_parameter("friction", 0.1, "N.m.s/rad", "Viscous joint friction b, every joint");
        let h = t.real_parameter("h_int", 1e-3, "s", "Internal RK4 step");
        t.with_range(h, Some(1e-9), Some(1.0));
        t.integer_parameter("fault", 0, "Failure injection: 0 none, 1 discard, 2 error, 3 fatal");
        t.real_parameter("fault_time", 0.0, "s", "With fault > 0, the first step ending after this time fails");
        for arm in ARMS {
            for i in 1..=JOINTS {
                t.real_parameter(&names::joint(arm, Joint::Q0, i - 1), 0.0, Joint::Q0.unit(), "Initial joint position");
            }
        }
        for arm in ARMS {
            for i in 1..=JOINTS {
                t.real_input(&names::joint(arm, Joint::Tau, i - 1), 0.0, Joint::Tau.unit(), "Joint torque");
            }
        }
        for arm in ARMS {
            for i in 1..=JOINTS {
                t.real_output(&names::joint(arm, Joint::Q, i - 1), Joint::Q.unit(), "Joint position");
            }
            for i in 1..=JOINTS {
                t.real_output(&names::joint(arm, Joint::Qd, i - 1), Joint::Qd.unit(), "Joint velocity");
            }
        }
        debug_assert_eq!(t.len() as u32, vr::END);
        t.build()
    }

    fn instantiate(_ctx: &Context) -> Result<Self, String> {
        Ok(Self {
            inertia: 0.5,
            friction: 0.1,
            h_int: 1e-3,
            fault: 0,
            fault_time: 0.0,
            q0: [0.0; ALL],
            tau: [0.0; ALL],
            q: [0.0; ALL],
            qd: [0.0; ALL],
        })
    }

    fn exit_initialization_mode(&mut self, _log: &Log) -> Result<(), ModelError> {
        self.q = self.q0;
        self.qd = [0.0; ALL];
        Ok(())
    }

    fn check_step(&self, h: f64) -> Result<(), String> {
        // A bounded number of internal steps per call, so that any step returns in bounded time.
        let n = h / self.h_int;
        if n > MAX_INTERNAL_STEPS as f64 {
            return Err(format!("{n:.3e} internal steps of {} s, more than {MAX_INTERNAL_STEPS}", self.h_int));
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &Log) -> Result<(), ModelError> {
        if self.fault > 0 && t + h > self.fault_time {
            let msg = format!("injected fault (fault = {}) in the step from t = {t} over {h}", self.fault);
            return Err(match self.fault {
                1 => ModelError::discard(msg),
                2 => ModelError::error(msg),
                _ => ModelError::fatal(msg),
            });
        }
        // The number of sub-steps is computed from h, not accumulated: the same h gives the same arithmetic.
        let n = (h / self.h_int - 1e-9).ceil().max(1.0) as u64;
        let full = n - 1;
        for _ in 0..full {
            self.rk4(self.h_int);
        }
        self.rk4(h - full as f64 * self.h_int);
        if !self.q.iter().chain(&self.qd).all(|x| x.is_finite()) {
            return Err(ModelError::error("the joint state became non-finite"));
        }
        Ok(())
    }

    fn get_real(&mut self, vr: u32) -> Result<f64, String> {
        let i = vr as usize;
        Ok(match vr {
            vr::INERTIA => self.inertia,
            vr::FRICTION => self.friction,
            vr::H_INT => self.h_int,
            vr::FAULT_TIME => self.fault_time,
            _ if vr < vr::TAU => self.q0[i - vr::Q0 as usize],
            _ if vr < vr::Q => self.tau[i - vr::TAU as usize],
            _ => match Self::output_slot(vr) {
                Some((false, k)) => self.q[k],
                Some((true, k)) => self.qd[k],
                None => return Err(format!("{vr} is not a Real")),
            },
        })
    }

    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err("value must be finite".to_owned());
        }
        let i = vr as usize;
        let slot = match vr {
            vr::INERTIA => &mut self.inertia,
            vr::FRICTION => &mut self.friction,
            vr::H_INT => &mut self.h_int,
            vr::FAULT_TIME => &mut self.fault_time,
            _ if (vr::Q0..vr::TAU).contains(&vr) => &mut self.q0[i - vr::Q0 as usize],
            _ if (vr::TAU..vr::Q).contains(&vr) => &mut self.tau[i - vr::TAU as usize],
            _ => return Err(format!("{vr} is not a settable Real")),
        };
        *slot = value;
        Ok(())
    }

    fn get_integer(&mut self, vr: u32) -> Result<i32, String> {
        match vr {
            vr::FAULT => Ok(self.fault),
            _ => Err(format!("{vr} is not an Integer")),
        }
    }

    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), String> {
        match vr {
            vr::FAULT if (0..=3).contains(&value) => {
                self.fault = value;
                Ok(())
            }
            vr::FAULT => Err(format!("fault must be 0..3, not {value}")),
            _ => Err(format!("{vr} is not an Integer")),
        }
    }

    fn save_state(&self) -> Self {
        self.clone()
    }

    fn restore_state(&mut self, state: &Self) {
        *self = state.clone();
    }
}

fmi2::export_fmu!(Arm);
