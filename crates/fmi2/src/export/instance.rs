//! One FMU instance: the FMI 2.0 Co-Simulation state machine around a model.
//!
//! As in the Reference-FMUs, the state machine is a table: one bit per state, one mask per function, checked
//! once at the top of every call ([`Instance::allowed`]). Calls refused for a wrong state or a bad argument
//! (unknown value reference, a step that does not start where the last one ended) return fmi2Error and
//! leave the state as it was: nothing was computed, nothing is corrupted. A model failure (fmi2Error from
//! the model) moves the instance to the Error state, from which only getters, `fmi2Reset` and
//! `fmi2FreeInstance` are allowed; fmi2Fatal poisons it until it is freed.

use super::logger::{Log, Logger};
use super::snapshot::Snapshot;
use super::{Context, Described, FmuModel, ModelError, Slot};
use crate::model_description::{BaseType, ScalarVariable, SetPhase, VariableKind};
use crate::sys::fmi2Status::{self, *};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::ffi::CString;
use std::sync::Arc;

/// The instance states of FMI 2.0 Co-Simulation (§4.2.4), one bit each. An FMU state snapshot stores the
/// state it was taken in (serialized as the variant's index; never Error or Fatal).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    StepFailed = 1 << 3,
    Terminated = 1 << 4,
    Error = 1 << 5,
    Fatal = 1 << 6,
}

use Phase::*;

/// The states in which each function may be called (FMI 2.0 CS state machine).
pub mod mask {
    use super::Phase::*;
    const ALL_BUT_FATAL: u32 = Instantiated as u32
        | InitializationMode as u32
        | StepComplete as u32
        | StepFailed as u32
        | Terminated as u32
        | Error as u32;
    pub const SET_DEBUG_LOGGING: u32 = ALL_BUT_FATAL;
    pub const SETUP_EXPERIMENT: u32 = Instantiated as u32;
    pub const ENTER_INITIALIZATION_MODE: u32 = Instantiated as u32;
    pub const EXIT_INITIALIZATION_MODE: u32 = InitializationMode as u32;
    pub const TERMINATE: u32 = StepComplete as u32 | StepFailed as u32;
    pub const RESET: u32 = ALL_BUT_FATAL;
    pub const GET: u32 =
        InitializationMode as u32 | StepComplete as u32 | StepFailed as u32 | Terminated as u32 | Error as u32;
    pub const SET: u32 = Instantiated as u32 | InitializationMode as u32 | StepComplete as u32;
    pub const FMU_STATE: u32 = ALL_BUT_FATAL;
    pub const DO_STEP: u32 = StepComplete as u32;
    pub const GET_STATUS: u32 = StepComplete as u32 | StepFailed as u32 | Terminated as u32;
    pub const INPUT_DERIVATIVES: u32 = Instantiated as u32 | InitializationMode as u32 | StepComplete as u32;
    pub const OUTPUT_DERIVATIVES: u32 = StepComplete as u32 | StepFailed as u32 | Terminated as u32 | Error as u32;
    pub const DIRECTIONAL_DERIVATIVE: u32 =
        InitializationMode as u32 | StepComplete as u32 | StepFailed as u32 | Terminated as u32 | Error as u32;
    pub const CANCEL_STEP: u32 = 0; // never: steps are synchronous, so no step is ever in progress
}

/// Two communication points are the same if they differ by rounding only.
fn is_close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

pub struct Instance<M: FmuModel> {
    pub(crate) desc: Arc<Described>,
    pub(crate) logger: Logger,
    ctx: Context,
    phase: Phase,
    model: M,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    last_successful_time: f64,
    /// Buffers behind the pointers `fmi2GetString` returned; valid until the next call, as the standard asks.
    strings: Vec<CString>,
    /// The Boolean getters' and setters' values as `bool`, between the C ABI's `int`s and the model; kept
    /// between calls so that a call allocates nothing.
    bools: Vec<bool>,
    /// The last lists of value references that passed the getters' type check (see [`Instance::check_get_list`]).
    checked_gets: Vec<(BaseType, Vec<u32>)>,
    /// Live snapshots by address, so that a pointer the host passes back is checked before it is used.
    snapshots: HashMap<usize, Box<Snapshot<M::State>>>,
}

/// How many getter lists [`Instance::check_get_list`] remembers: per FMU a master repeats one list per base type
/// after every step and one more at recorded rows.
const CHECKED_GET_LISTS: usize = 4;

impl<M: FmuModel> Instance<M> {
    pub fn new(desc: Arc<Described>, logger: Logger, ctx: Context, model: M) -> Self {
        logger.event(&format!("fmi2Instantiate: instance `{}` created", ctx.instance_name));
        Self {
            desc,
            logger,
            ctx,
            phase: Instantiated,
            model,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            last_successful_time: 0.0,
            strings: Vec::new(),
            bools: Vec::new(),
            checked_gets: Vec::new(),
            snapshots: HashMap::new(),
        }
    }

    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Refuses, with a log message naming the function and the state, a call the state machine forbids.
    pub fn allowed(&self, function: &str, mask: u32) -> bool {
        if self.phase as u32 & mask != 0 {
            return true;
        }
        self.error(&format!("{function}: illegal call sequence: not allowed in state {:?}", self.phase));
        false
    }

    /// Logs a refusal and returns fmi2Error (the state is unchanged).
    pub fn error(&self, message: &str) -> fmi2Status {
        self.logger.status(fmi2Error, message);
        fmi2Error
    }

    /// Folds a model result into a status: errors are logged and move the instance to Error or Fatal.
    fn model_result(&mut self, function: &str, r: Result<(), ModelError>, log_worst: fmi2Status) -> fmi2Status {
        match r {
            Ok(()) => log_worst,
            Err(e) => {
                self.logger.status(e.status, &format!("{function}: {}", e.message));
                match e.status {
                    fmi2Fatal => self.phase = Fatal,
                    fmi2Error => self.phase = Error,
                    _ => {}
                }
                e.status.max(log_worst)
            }
        }
    }

    /// Marks the instance as unusable after a panic inside the model.
    pub fn poison_after_panic(&mut self, function: &str, message: &str) {
        self.logger.status(fmi2Error, &format!("{function}: internal error (panic): {message}; call fmi2Reset"));
        if self.phase != Fatal {
            self.phase = Error;
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> fmi2Status {
        match self.logger.set_debug_logging(on, categories) {
            Ok(()) => fmi2OK,
            Err(c) => self.error(&format!("fmi2SetDebugLogging: unknown log category `{c}`")),
        }
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start: f64, stop: Option<f64>) -> fmi2Status {
        if !start.is_finite() {
            return self.error(&format!("fmi2SetupExperiment: startTime {start} is not finite"));
        }
        if let Some(s) = stop {
            if s.is_nan() || s < start {
                return self.error(&format!("fmi2SetupExperiment: stopTime {s} is before startTime {start}"));
            }
        }
        self.start_time = start;
        self.time = start;
        self.last_successful_time = start;
        self.stop_time = stop;
        self.model.setup_experiment(start, stop, tolerance);
        fmi2OK
    }

    pub fn enter_initialization_mode(&mut self) -> fmi2Status {
        let log = Log::new(&self.logger);
        let r = self.model.enter_initialization_mode(&log);
        let w = log.worst();
        self.phase = InitializationMode;
        self.model_result("fmi2EnterInitializationMode", r, w)
    }

    pub fn exit_initialization_mode(&mut self) -> fmi2Status {
        let log = Log::new(&self.logger);
        let r = self.model.exit_initialization_mode(&log);
        let w = log.worst();
        self.phase = StepComplete;
        self.model_result("fmi2ExitInitializationMode", r, w)
    }

    pub fn terminate(&mut self) -> fmi2Status {
        let log = Log::new(&self.logger);
        let r = self.model.terminate(&log);
        let w = log.worst();
        self.phase = Terminated;
        self.model_result("fmi2Terminate", r, w)
    }

    /// `fmi2Reset`: back to Instantiated with a model freshly created from its start values. Snapshots
    /// taken before stay valid.
    pub fn reset(&mut self) -> fmi2Status {
        match M::instantiate(&self.ctx) {
            Ok(m) => {
                self.model = m;
                self.phase = Instantiated;
                self.time = 0.0;
                self.start_time = 0.0;
                self.stop_time = None;
                self.last_successful_time = 0.0;
                fmi2OK
            }
            Err(e) => {
                self.phase = Error;
                self.error(&format!("fmi2Reset: cannot re-create the model: {e}"))
            }
        }
    }

    /// Checks that `vr` is a variable of base type `ty`.
    #[inline(always)]
    fn lookup(&self, function: &str, vr: u32, ty: BaseType) -> Result<Slot, fmi2Status> {
        match self.desc.slot(vr) {
            Some(s) if s.base == ty => Ok(s),
            _ => Err(self.lookup_error(function, vr, ty)),
        }
    }

    #[cold]
    #[inline(never)]
    fn lookup_error(&self, function: &str, vr: u32, ty: BaseType) -> fmi2Status {
        match self.desc.variable(vr) {
            None => self.error(&format!("{function}: unknown value reference {vr}")),
            Some(v) => self.error(&format!(
                "{function}: value reference {vr} is `{}`, a {:?} variable, not {ty:?}",
                v.name,
                v.kind.base_type()
            )),
        }
    }

    fn set_phase(&self) -> SetPhase {
        match self.phase {
            Instantiated => SetPhase::Instantiated,
            InitializationMode => SetPhase::InitializationMode,
            _ => SetPhase::StepComplete,
        }
    }

    /// Checks that `vr` of type `ty` may be set in `phase` (the call's: [`Instance::set_phase`]).
    #[inline(always)]
    fn settable(&self, function: &str, vr: u32, ty: BaseType, phase: SetPhase) -> Result<Slot, fmi2Status> {
        let s = self.lookup(function, vr, ty)?;
        if s.settable_in(phase) {
            return Ok(s);
        }
        Err(self.not_settable_error(function, s))
    }

    /// Shared body of the numeric and Boolean setters: per value, its reference, type and settability, then
    /// `refused` where the variable declares bounds, then the model's setter. Stops at the first failure with
    /// fmi2Error; the values before it stay set.
    #[inline(always)]
    fn set_values<T: Copy + std::fmt::Display>(
        &mut self,
        function: &str,
        ty: BaseType,
        vrs: &[u32],
        values: &[T],
        refused: impl Fn(&Self, Slot, T) -> Option<String>,
        set: impl Fn(&mut M, u32, T) -> Result<(), String>,
    ) -> fmi2Status {
        let phase = self.set_phase();
        for (&vr, &x) in vrs.iter().zip(values) {
            let s = match self.settable(function, vr, ty, phase) {
                Ok(s) => s,
                Err(status) => return status,
            };
            if let Some(why) = refused(self, s, x) {
                return self.error(&format!("{function}: {why}"));
            }
            if let Err(e) = set(&mut self.model, vr, x) {
                return self.error(&format!("{function}: `{}` = {x}: {e}", self.var(s).name));
            }
        }
        fmi2OK
    }

    #[cold]
    #[inline(never)]
    fn not_settable_error(&self, function: &str, s: Slot) -> fmi2Status {
        let v = self.var(s);
        self.error(&format!(
            "{function}: `{}` (causality {:?}, variability {:?}) cannot be set in state {:?}",
            v.name, v.causality, v.variability, self.phase
        ))
    }

    /// The variable behind a slot.
    fn var(&self, s: Slot) -> &ScalarVariable {
        &self.desc.md.variables[s.index as usize]
    }

    /// Checks that every reference in `vrs` is a variable of type `ty`. A master reads the same few lists
    /// after every step, and whether a list passes depends on the variable table only: a list that passed is
    /// remembered (the last [`CHECKED_GET_LISTS`]), which saves a table access per value on every repeated
    /// call.
    fn check_get_list(&mut self, function: &str, ty: BaseType, vrs: &[u32]) -> Result<(), fmi2Status> {
        if self.checked_gets.iter().any(|(t, l)| *t == ty && l == vrs) {
            return Ok(());
        }
        for vr in vrs {
            self.lookup(function, *vr, ty)?;
        }
        if self.checked_gets.len() == CHECKED_GET_LISTS {
            self.checked_gets.remove(0);
        }
        self.checked_gets.push((ty, vrs.to_vec()));
        Ok(())
    }

    /// Shared body of the getters: checks every value reference's type, then asks the model for the
    /// whole batch (one call, so a model can share its per-call work over hundreds of values).
    #[inline(always)]
    fn get_values<T>(
        &mut self,
        function: &str,
        ty: BaseType,
        vrs: &[u32],
        out: &mut [T],
        get: impl Fn(&mut M, &[u32], &mut [T]) -> Result<(), (usize, String)>,
    ) -> fmi2Status {
        let n = vrs.len().min(out.len());
        if let Err(s) = self.check_get_list(function, ty, &vrs[..n]) {
            return s;
        }
        match get(&mut self.model, &vrs[..n], &mut out[..n]) {
            Ok(()) => fmi2OK,
            Err((i, e)) => {
                let vr = vrs.get(i).copied().unwrap_or_default();
                self.error(&format!("{function}: value reference {vr}: {e}"))
            }
        }
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> fmi2Status {
        self.get_values("fmi2GetReal", BaseType::Real, vrs, out, M::get_reals)
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        // NaN is never a meaningful value to set: refused here, once for every model.
        let refused = |i: &Self, s: Slot, x: f64| if x.is_nan() || s.bounded { i.real_refused(s, x) } else { None };
        self.set_values("fmi2SetReal", BaseType::Real, vrs, values, refused, |m, vr, x| m.set_real(vr, x))
    }

    /// Why `x` cannot be set to the Real of `s` (NaN, or outside its declared bounds), if it cannot.
    #[inline(never)]
    fn real_refused(&self, s: Slot, x: f64) -> Option<String> {
        let v = self.var(s);
        if x.is_nan() {
            return Some(format!("`{}` = NaN is refused", v.name));
        }
        match &v.kind {
            VariableKind::Real { min, max, .. } if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) => {
                Some(format!("`{}` = {x} is outside [{min:?}, {max:?}]", v.name))
            }
            _ => None,
        }
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> fmi2Status {
        self.get_values("fmi2GetInteger", BaseType::Integer, vrs, out, |m, vrs, out| {
            super::batch(vrs, out, |vr| m.get_integer(vr))
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> fmi2Status {
        let refused = |i: &Self, s: Slot, x: i32| if s.bounded { i.integer_refused(s, x) } else { None };
        self.set_values("fmi2SetInteger", BaseType::Integer, vrs, values, refused, |m, vr, x| m.set_integer(vr, x))
    }

    /// Why `x` cannot be set to the Integer of `s` (outside its declared bounds), if it cannot.
    #[inline(never)]
    fn integer_refused(&self, s: Slot, x: i32) -> Option<String> {
        let v = self.var(s);
        match &v.kind {
            VariableKind::Integer { min, max, .. } if min.is_some_and(|m| x < m) || max.is_some_and(|m| x > m) => {
                Some(format!("`{}` = {x} is outside [{min:?}, {max:?}]", v.name))
            }
            _ => None,
        }
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> fmi2Status {
        self.get_values("fmi2GetBoolean", BaseType::Boolean, vrs, out, M::get_booleans)
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> fmi2Status {
        self.set_values(
            "fmi2SetBoolean",
            BaseType::Boolean,
            vrs,
            values,
            |_, _, _| None,
            |m, vr, x| m.set_boolean(vr, x),
        )
    }

    /// `fmi2GetBoolean` into the C ABI's `int`s. `out` is written also on failure (the values before the
    /// failing one, `fmi2False` after it).
    pub fn get_boolean_c(&mut self, vrs: &[u32], out: &mut [crate::sys::fmi2Boolean]) -> fmi2Status {
        let mut b = std::mem::take(&mut self.bools);
        b.clear();
        b.resize(vrs.len(), false);
        let s = self.get_boolean(vrs, &mut b);
        for (o, x) in out.iter_mut().zip(&b) {
            *o = crate::sys::fmi2Boolean::from(*x);
        }
        self.bools = b;
        s
    }

    /// `fmi2SetBoolean` from the C ABI's `int`s (non-zero is true).
    pub fn set_boolean_c(&mut self, vrs: &[u32], values: &[crate::sys::fmi2Boolean]) -> fmi2Status {
        let mut b = std::mem::take(&mut self.bools);
        b.clear();
        b.extend(values.iter().map(|&x| x != 0));
        let s = self.set_boolean(vrs, &b);
        self.bools = b;
        s
    }

    /// Returns the strings' buffers; the pointers stay valid until the next call on this instance.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<&[CString], fmi2Status> {
        self.strings.clear();
        for vr in vrs {
            self.lookup("fmi2GetString", *vr, BaseType::String)?;
            match self.model.get_string(*vr) {
                Ok(s) => self.strings.push(CString::new(s.replace('\0', " ")).unwrap_or_default()),
                Err(e) => return Err(self.error(&format!("fmi2GetString: value reference {vr}: {e}"))),
            }
        }
        Ok(&self.strings)
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[String]) -> fmi2Status {
        let phase = self.set_phase();
        for (vr, x) in vrs.iter().zip(values) {
            let s = match self.settable("fmi2SetString", *vr, BaseType::String, phase) {
                Ok(s) => s,
                Err(status) => return status,
            };
            if let Err(e) = self.model.set_string(*vr, x) {
                return self.error(&format!("fmi2SetString: `{}` = {x:?}: {e}", self.var(s).name));
            }
        }
        fmi2OK
    }

    /// `fmi2DoStep`: refuses a step that does not start at the current time, is not positive and finite, or
    /// goes past the declared stop time; otherwise advances the model. Time after the step is the master's
    /// `t + h`, never a running sum of step sizes.
    pub fn do_step(&mut self, t: f64, h: f64) -> fmi2Status {
        if !t.is_finite() || !is_close(t, self.time) {
            return self.error(&format!(
                "fmi2DoStep: currentCommunicationPoint {t} does not match the instance time {}",
                self.time
            ));
        }
        if h.is_nan() || h <= 0.0 || !h.is_finite() {
            return self.error(&format!("fmi2DoStep: communicationStepSize {h} must be positive and finite"));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop && !is_close(t + h, stop) {
                return self.error(&format!("fmi2DoStep: step to {} goes past stopTime {stop}", t + h));
            }
        }
        if let Err(e) = self.model.check_step(h) {
            return self.error(&format!("fmi2DoStep: communicationStepSize {h:e} s refused: {e}"));
        }
        let log = Log::new(&self.logger);
        let r = self.model.do_step(t, h, &log);
        let w = log.worst();
        match &r {
            Ok(()) => {
                self.time = t + h;
                self.last_successful_time = self.time;
            }
            Err(e) if e.status == fmi2Discard => self.phase = StepFailed,
            Err(_) => {}
        }
        self.model_result("fmi2DoStep", r, w)
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    fn snapshot(&self) -> Result<Snapshot<M::State>, fmi2Status> {
        if matches!(self.phase, Error | Fatal) {
            return Err(
                self.error("fmi2GetFMUstate: the instance is in the Error state; its state is not worth saving")
            );
        }
        Ok(Snapshot {
            phase: self.phase,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            last_successful_time: self.last_successful_time,
            model: self.model.save_state(),
        })
    }

    /// `fmi2GetFMUstate`. `existing` is the host's pointer (NULL for a new snapshot); a known one is
    /// overwritten in place, an unknown non-NULL one is refused.
    pub fn get_fmu_state(&mut self, existing: usize) -> Result<usize, fmi2Status> {
        let snap = self.snapshot()?;
        self.store_snapshot("fmi2GetFMUstate", snap, existing)
    }

    /// Stores `snap` into the known snapshot `existing` if non-NULL (an unknown one is refused), else into a
    /// new one; returns its key, the address the host gets as its pointer.
    fn store_snapshot(
        &mut self,
        function: &str,
        snap: Snapshot<M::State>,
        existing: usize,
    ) -> Result<usize, fmi2Status> {
        if existing != 0 {
            return match self.snapshots.get_mut(&existing) {
                Some(b) => {
                    **b = snap;
                    Ok(existing)
                }
                None => Err(self.error(&format!("{function}: the FMU state pointer was not created by this instance"))),
            };
        }
        let b = Box::new(snap);
        let key = &*b as *const Snapshot<M::State> as usize;
        self.snapshots.insert(key, b);
        Ok(key)
    }

    fn restore(&mut self, s: &Snapshot<M::State>) {
        self.phase = s.phase;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.last_successful_time = s.last_successful_time;
        self.model.restore_state(&s.model);
    }

    pub fn set_fmu_state(&mut self, key: usize) -> fmi2Status {
        let Some(s) = self.snapshots.remove(&key) else {
            return self
                .error("fmi2SetFMUstate: the FMU state pointer was not created by this instance (or was freed)");
        };
        self.restore(&s);
        self.snapshots.insert(key, s);
        fmi2OK
    }

    pub fn free_fmu_state(&mut self, key: usize) -> fmi2Status {
        match self.snapshots.remove(&key) {
            Some(_) => fmi2OK,
            None => {
                self.error("fmi2FreeFMUstate: the FMU state pointer was not created by this instance (or was freed)")
            }
        }
    }

    pub fn serialize_fmu_state(&self, key: usize) -> Result<Vec<u8>, fmi2Status> {
        let Some(s) = self.snapshots.get(&key) else {
            return Err(self.error("fmi2SerializeFMUstate: the FMU state pointer was not created by this instance"));
        };
        s.to_bytes(self.desc.guid()).map_err(|e| self.error(&format!("fmi2SerializeFMUstate: {e}")))
    }

    /// `fmi2DeSerializeFMUstate`: into the known snapshot `existing` if non-NULL, else into a new one.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8], existing: usize) -> Result<usize, fmi2Status> {
        let snap: Snapshot<M::State> = Snapshot::from_bytes(bytes, self.desc.guid())
            .map_err(|e| self.error(&format!("fmi2DeSerializeFMUstate: {e}")))?;
        if matches!(snap.phase, Error | Fatal) {
            return Err(
                self.error("fmi2DeSerializeFMUstate: the serialized FMU state is corrupt (taken in the Error state)")
            );
        }
        self.store_snapshot("fmi2DeSerializeFMUstate", snap, existing)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::export::{Log, ModelInfo, VariableTable};
    use std::sync::{Arc, Mutex};

    /// Outputs y[i] = 10·vr, inputs u[1..3] and a bounded input `b` that store what is set, a fixed parameter,
    /// Boolean outputs; it records every value the exporter hands it.
    struct Probe {
        set: Vec<(u32, f64)>,
    }

    impl FmuModel for Probe {
        type State = ();
        fn info() -> ModelInfo {
            ModelInfo::bare("probe")
        }
        fn variables() -> Vec<ScalarVariable> {
            let mut t = VariableTable::new();
            for i in 1..=4 {
                t.real_output(&format!("y[{i}]"), "", "");
            }
            for i in 1..=3 {
                t.real_input(&format!("u[{i}]"), 0.0, "", "");
            }
            let b = t.real_input("b", 0.0, "", "");
            t.with_range(b, Some(0.0), None);
            t.real_parameter("p", 1.0, "", "");
            t.boolean_output("f", "");
            t.real_output("y5", "", "");
            t.build()
        }
        fn instantiate(_: &Context) -> Result<Self, String> {
            Ok(Probe { set: Vec::new() })
        }
        fn check_step(&self, h: f64) -> Result<(), String> {
            if h > 1.0 {
                return Err("more than 1 s".to_owned());
            }
            Ok(())
        }
        fn do_step(&mut self, _: f64, h: f64, _: &Log) -> Result<(), ModelError> {
            self.set.push((u32::MAX, h));
            Ok(())
        }
        fn get_real(&mut self, vr: u32) -> Result<f64, String> {
            Ok(10.0 * f64::from(vr))
        }
        fn set_real(&mut self, vr: u32, x: f64) -> Result<(), String> {
            if x.is_infinite() {
                return Err("must be finite".to_owned());
            }
            self.set.push((vr, x));
            Ok(())
        }
        fn get_boolean(&mut self, vr: u32) -> Result<bool, String> {
            Ok(vr % 2 == 1)
        }
        fn save_state(&self) {}
        fn restore_state(&mut self, _: &()) {}
    }

    /// An initialized instance (StepComplete) and the messages it logs.
    fn probe() -> (Instance<Probe>, Arc<Mutex<Vec<String>>>) {
        let desc = Arc::new(Described::new::<Probe>().expect("a valid table"));
        let messages = Arc::new(Mutex::new(Vec::new()));
        let logger = Logger::capture("probe", messages.clone());
        let ctx = Context { instance_name: "probe".to_owned(), resource_dir: None, visible: false };
        let mut inst = Instance::new(desc, logger, ctx, Probe { set: Vec::new() });
        assert_eq!(inst.setup_experiment(None, 0.0, None), fmi2OK);
        assert_eq!(inst.enter_initialization_mode(), fmi2OK);
        assert_eq!(inst.exit_initialization_mode(), fmi2OK);
        (inst, messages)
    }

    fn last(messages: &Mutex<Vec<String>>) -> String {
        messages.lock().expect("log").last().cloned().unwrap_or_default()
    }

    const Y: [u32; 4] = [0, 1, 2, 3];
    const U: [u32; 3] = [4, 5, 6];
    const B: u32 = 7;
    const P: u32 = 8;
    const F: u32 = 9;

    /// A list of references checked once is not checked again by lookups, but every other list is: a list
    /// that differs from a remembered one in one place, by a prefix or by order, is refused or accepted
    /// exactly as the first time, with the same message.
    #[test]
    fn a_step_size_the_model_refuses_is_an_error_that_leaves_the_instance_stepping() {
        let (mut inst, messages) = probe();
        assert_eq!(inst.do_step(0.0, 1e300), fmi2Error);
        assert!(inst.model.set.is_empty(), "the model's step must not run");
        assert!(messages
            .lock()
            .unwrap()
            .iter()
            .any(|m| m.contains("communicationStepSize 1e300 s refused: more than 1 s")));
        assert_eq!(inst.phase, StepComplete);
        assert_eq!(inst.do_step(0.0, 0.5), fmi2OK);
        assert_eq!(inst.model.set, [(u32::MAX, 0.5)]);
    }

    #[test]
    fn a_remembered_getter_list_does_not_let_another_list_through() {
        let (mut inst, log) = probe();
        let mut out = [0.0; 4];
        for _ in 0..3 {
            assert_eq!(inst.get_real(&Y, &mut out), fmi2OK);
            assert_eq!(out, [0.0, 10.0, 20.0, 30.0]);
        }
        let mut five = [0.0; 5];
        assert_eq!(inst.get_real(&[0, 1, F, 3, 10], &mut five), fmi2Error);
        assert_eq!(last(&log), "fmi2GetReal: value reference 9 is `f`, a Boolean variable, not Real");
        assert_eq!(inst.get_real(&[0, 1, 2, 3, 4242], &mut five), fmi2Error);
        assert_eq!(last(&log), "fmi2GetReal: unknown value reference 4242");
        assert_eq!(inst.get_real(&[0, 1, 2], &mut out[..3]), fmi2OK, "a prefix of a remembered list");
        assert_eq!(inst.get_real(&[3, 2, 1, 0], &mut out), fmi2OK);
        assert_eq!(out, [30.0, 20.0, 10.0, 0.0]);
        assert_eq!(inst.get_real(&Y, &mut out), fmi2OK, "still remembered");
        assert_eq!(inst.get_real(&[0, 1, F, 3], &mut out), fmi2Error, "same length as a remembered list");
        // Booleans have their own lists, and go through the C ABI's ints.
        let mut flags = [7; 2];
        assert_eq!(inst.get_boolean_c(&[F, F], &mut flags), fmi2OK);
        assert_eq!(flags, [1, 1]);
        assert_eq!(inst.get_boolean_c(&[F, 0], &mut flags), fmi2Error);
        assert_eq!(last(&log), "fmi2GetBoolean: value reference 0 is `y[1]`, a Real variable, not Boolean");
    }

    /// Every set is checked value by value, however often a list was set before: NaN, a value outside the
    /// bounds, a parameter or an output are refused naming the variable, and the model sees every value in
    /// order, up to the refused one.
    #[test]
    fn a_repeated_setter_list_is_still_checked_value_by_value() {
        let (mut inst, log) = probe();
        for k in 0..3 {
            let x = f64::from(k);
            assert_eq!(inst.set_real(&U, &[x, x + 0.5, -x]), fmi2OK);
        }
        assert_eq!(inst.model.set.len(), 9);
        assert_eq!(inst.model.set[6..], [(4, 2.0), (5, 2.5), (6, -2.0)]);
        inst.model.set.clear();
        assert_eq!(inst.set_real(&U, &[1.0, f64::NAN, 3.0]), fmi2Error);
        assert_eq!(last(&log), "fmi2SetReal: `u[2]` = NaN is refused");
        assert_eq!(inst.model.set, [(4, 1.0)], "values before the refused one are set, as value by value");
        assert_eq!(inst.set_real(&U, &[1.0, 2.0, f64::INFINITY]), fmi2Error);
        assert_eq!(last(&log), "fmi2SetReal: `u[3]` = inf: must be finite");
        // A list with a parameter, an output or a bounded input.
        assert_eq!(inst.set_real(&[4, 5, P], &[0.0; 3]), fmi2Error);
        assert!(last(&log).contains("`p` (causality Parameter, variability Fixed) cannot be set"), "{}", last(&log));
        assert_eq!(inst.set_real(&[4, 5, 0], &[0.0; 3]), fmi2Error);
        assert!(last(&log).contains("`y[1]`"), "{}", last(&log));
        for _ in 0..2 {
            assert_eq!(inst.set_real(&[4, B], &[0.0, 1.0]), fmi2OK);
        }
        assert_eq!(inst.set_real(&[4, B], &[0.0, -1.0]), fmi2Error);
        assert!(last(&log).contains("`b` = -1 is outside"), "{}", last(&log));
        assert_eq!(inst.set_boolean_c(&[F], &[1]), fmi2Error, "an output");
        // A list set before does not get past the state machine (checked before, by the entry points).
        assert_eq!(inst.terminate(), fmi2OK);
        assert!(!inst.allowed("fmi2SetReal", mask::SET));
        assert_eq!(last(&log), "fmi2SetReal: illegal call sequence: not allowed in state Terminated");
    }

    /// `fmi2SetReal` hands the model the values before the first one it refuses, in order, and none after it;
    /// a model failure among them is what is reported, once, not a later refusal.
    #[test]
    fn set_real_sets_the_values_before_a_refusal() {
        let (mut inst, log) = probe();
        assert_eq!(inst.set_real(&U, &[1.0, 2.0, 3.0]), fmi2OK);
        assert_eq!(inst.set_real(&[4, 5, P, 6], &[4.0, 5.0, 0.0, 6.0]), fmi2Error);
        assert!(last(&log).contains("`p` (causality Parameter"), "{}", last(&log));
        assert_eq!(inst.model.set[3..], [(4, 4.0), (5, 5.0)]);
        let logged = log.lock().expect("log").len();
        assert_eq!(inst.set_real(&[4, 5, 6], &[7.0, f64::INFINITY, f64::NAN]), fmi2Error);
        assert_eq!(last(&log), "fmi2SetReal: `u[2]` = inf: must be finite");
        assert_eq!(log.lock().expect("log").len(), logged + 1);
        assert_eq!(inst.model.set.last(), Some(&(4, 7.0)));
        let set = inst.model.set.len();
        assert_eq!(inst.set_real(&[0, 4], &[1.0, 1.0]), fmi2Error, "an output first");
        assert_eq!(inst.model.set.len(), set, "nothing set after the refused output");
    }

    /// A list set in Instantiated (a fixed parameter and an input) is refused in StepComplete, where the
    /// parameter cannot be set.
    #[test]
    fn a_list_set_before_initialization_is_refused_after_it() {
        let desc = Arc::new(Described::new::<Probe>().expect("a valid table"));
        let log = Arc::new(Mutex::new(Vec::new()));
        let ctx = Context { instance_name: "probe".to_owned(), resource_dir: None, visible: false };
        let mut inst = Instance::new(desc, Logger::capture("probe", log.clone()), ctx, Probe { set: Vec::new() });
        for _ in 0..2 {
            assert_eq!(inst.set_real(&[P, 4], &[2.0, 1.0]), fmi2OK);
        }
        assert_eq!(inst.setup_experiment(None, 0.0, None), fmi2OK);
        assert_eq!(inst.enter_initialization_mode(), fmi2OK);
        assert_eq!(inst.exit_initialization_mode(), fmi2OK);
        assert_eq!(inst.set_real(&[P, 4], &[2.0, 1.0]), fmi2Error);
        assert!(
            last(&log).contains("`p` (causality Parameter, variability Fixed) cannot be set in state StepComplete"),
            "{}",
            last(&log)
        );
    }

    /// A snapshot round-trips its machine state through the bytes; bytes claiming the Error state (which
    /// fmi2GetFMUstate never saves) are refused as corrupt.
    #[test]
    fn a_serialized_snapshot_keeps_its_phase_and_an_error_phase_is_refused() {
        let (mut inst, log) = probe();
        let key = inst.get_fmu_state(0).expect("a snapshot");
        let bytes = inst.serialize_fmu_state(key).expect("bytes");
        let back = inst.deserialize_fmu_state(&bytes, 0).expect("deserialized");
        assert_eq!(inst.snapshots.get(&back).map(|s| s.phase), Some(StepComplete));
        let mut bad: Snapshot<()> = Snapshot::from_bytes(&bytes, inst.desc.guid()).expect("valid");
        bad.phase = Error;
        let bad = bad.to_bytes(inst.desc.guid()).expect("bytes");
        assert_eq!(inst.deserialize_fmu_state(&bad, 0), Err(fmi2Error));
        assert!(last(&log).contains("corrupt"), "{}", last(&log));
    }
}
