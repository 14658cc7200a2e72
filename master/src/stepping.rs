//! The fixed-step co-simulation loop.
//!
//! **Time.** Communication points are `t_n = t0 + n·h` for `n < N` and `t_N = stop`, with
//! `N = ⌈(stop − t0)/h⌉` (a remainder below 1e-9·h is taken as none): time is never a running sum, so a
//! long run does not drift. When `stop − t0` is not a multiple of `h`, the last step is shorter; that needs
//! every FMU to declare `canHandleVariableCommunicationStepSize`.
//!
//! **Initialization.** Each instance: `fmi2SetupExperiment(t0, stop)`, the `--set` values,
//! `fmi2EnterInitializationMode`, `fmi2ExitInitializationMode` (inputs keep their start values); then every
//! connected output and every recorded variable is read at `t0` and recorded.
//!
//! **Order of a step** from `t_n` to `t_{n+1}`:
//! - Jacobi (default): every FMU's inputs are set from the outputs at `t_n`, then every FMU steps, then all
//!   connected outputs are read at `t_{n+1}`. The controller therefore reads the plant's outputs at `t`,
//!   both step together, and the torque computed from them reaches the plant one step later, as in a
//!   sampled loop.
//! - Gauss–Seidel: FMU by FMU in the given order (`--plant` before `--controller`, positional FMUs as
//!   written): set its inputs from the latest outputs, step it, read its outputs. A later FMU so sees the
//!   earlier ones' outputs at `t_{n+1}`.
//!
//! **The first step's inputs** ([`FirstInputs`]): by default the outputs read at `t0`. With `zero`, the
//! bus holds 0, 0, false and "" instead during the first step (the `t0` row is recorded before), as in
//! `fmpy.ssp.simulate_ssp`, whose connectors start at 0.0 and are first filled after the first step; from
//! the second step on the two are the same.
//!
//! **Exchange.** All read variables live on one bus per base type ([`crate::bus`]); each component reads
//! its outputs with one `fmi2Get*` call per type into a contiguous range of the bus and sets its inputs
//! with one `fmi2Set*` call per type, gathered from bus slots into buffers kept between steps.
//!
//! **What is set when**: an input is set only when its value differs from the one last set into that FMU
//! (Reals bit for bit, `f64::to_bits`; the others by value), since the FMU keeps an input's value until it
//! is set again (FMI 2.0 §2.1.7, §4.2.1; see `Node::write_inputs`). The first write after initialization
//! sets every input, and so does every write with `set_all_inputs` (`--set-all-inputs`, for FMUs that
//! wrongly expect their inputs every step). The plant's camera outputs, for instance, change once per
//! frame: the controller gets them set once per frame. The values an FMU computes with are the same
//! either way, so are the results.
//!
//! **What is read when** ([`Reading`]): the sources of connections are read after every step (the inputs
//! need them); a recorded variable that feeds no input is read only where a row is written, by
//! [`Simulation::read_recorded`] (and at `t0` by [`Simulation::initialize`]), in a second `fmi2Get*` call
//! per type into its own bus range. An FMU's outputs do not change between its step and the next one, so
//! the values are those an every-step read would have left on the bus; an output computed on demand then
//! costs only at recorded points.
//!
//! **Failures** (FMI 2.0 §4.2.3): fmi2Discard from `fmi2DoStep` ends the run normally when the FMU reports
//! `fmi2Terminated` (it wants the simulation to stop), and is an error otherwise (this master does not
//! roll back); fmi2Error and fmi2Fatal end the run with the importer's error, which names the FMU, the
//! function, the variables and the time. The instance then is only freed (after Error) or left alone
//! (after Fatal); the other FMUs are terminated and freed normally.

use crate::bus::{Bus, Slot};
use crate::connections::Connections;
use crate::error::{Error, Result};
use crate::fmu_log::LogHub;
use crate::system::{Setting, System, Value, VarRef};
use fmi2::import::{Instance, StepOutcome};
use fmi2::model_description::BaseType;
use fmi2::sys::fmi2StatusKind;
use std::collections::{BTreeSet, HashMap};
use std::sync::Arc;

/// The stepping order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Order {
    #[default]
    Jacobi,
    GaussSeidel,
}

/// What every connected input is set to for the first step (from the second step on it is always the
/// latest output).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum FirstInputs {
    /// The outputs read at `t0` after initialization.
    #[default]
    Outputs,
    /// 0, 0, false or "" (what `fmpy.ssp.simulate_ssp` passes in its first step).
    Zero,
}

/// The communication points `t_n = t0 + n·h`, the last one clamped to `stop`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub steps: u64,
}

impl Schedule {
    pub fn new(start: f64, stop: f64, step: f64) -> Result<Schedule> {
        if !(start.is_finite() && stop.is_finite() && step.is_finite()) {
            return Err(Error::config(format!("start {start}, stop {stop} and step {step} must be finite")));
        }
        if step <= 0.0 {
            return Err(Error::config(format!("the communication step must be positive, not {step}")));
        }
        if stop < start {
            return Err(Error::config(format!("stop time {stop} is before start time {start}")));
        }
        let n = ((stop - start) / step - 1e-9).ceil().max(0.0);
        if n > 1e15 {
            return Err(Error::config(format!("{n} steps is too many")));
        }
        Ok(Schedule { start, stop, step, steps: n as u64 })
    }

    /// The communication point `t_n`.
    #[inline]
    pub fn time(&self, n: u64) -> f64 {
        if n >= self.steps {
            self.stop
        } else {
            self.start + n as f64 * self.step
        }
    }

    /// The step from `t_n`: exactly `step` (as FMUs expect to be told), except a shorter last step that lands
    /// on `stop`.
    #[inline]
    pub fn step_size(&self, n: u64) -> f64 {
        if n + 1 >= self.steps && self.has_short_last_step() {
            self.stop - self.time(n)
        } else {
            self.step
        }
    }

    /// Whether the last step is shorter than the others.
    pub fn has_short_last_step(&self) -> bool {
        self.steps > 0 && (self.time(self.steps) - self.time(self.steps - 1) - self.step).abs() > 1e-9 * self.step
    }
}

/// The inputs of one type of one component: value references, the bus slots feeding them, the values last
/// set into the FMU, and buffers for the subset to set in a write (one slot per input, so a write never
/// allocates).
#[derive(Debug, Default)]
struct Inputs<T> {
    vrs: Vec<u32>,
    sources: Vec<usize>,
    /// `sources` cut into runs of consecutive bus slots, for [`changed_inputs`].
    runs: Vec<Run>,
    /// The values last set into the FMU, input by input (what it holds, when `known`).
    values: Vec<T>,
    /// Whether `values` is what the FMU holds: false until the first successful set after instantiation (the
    /// FMU then holds start values, or those of `--set`) and after a failed set. An `fmi2Reset` or an
    /// `fmi2SetFMUstate` would also have to clear it (the restored state has its own inputs, FMI 2.0
    /// §2.1.8), but this master calls neither: it does not roll back or restart an instance.
    known: bool,
    /// The value references and values of the inputs to set, for one `fmi2Set*` call.
    changed_vrs: Vec<u32>,
    changed: Vec<T>,
    /// Values offered (inputs × writes) and values passed to `fmi2Set*`, for summary.json.
    offered: u64,
    set: u64,
}

/// Inputs `input..input + len`, fed by the bus slots `source..source + len`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
struct Run {
    input: usize,
    source: usize,
    len: usize,
}

/// Equality of input values as the FMU would see it: Reals bit for bit (so -0.0 differs from 0.0 and a NaN
/// equals the same NaN), the others by value.
trait SameValue: Copy {
    /// The value's bits, no wider than the value.
    type Bits: Copy + Default + PartialEq + std::ops::BitXor<Output = Self::Bits> + std::ops::BitOr<Output = Self::Bits>;

    /// A bit pattern that is equal exactly when the values are the same.
    fn bits(self) -> Self::Bits;

    fn same(self, other: Self) -> bool {
        self.bits() == other.bits()
    }
}

impl SameValue for f64 {
    type Bits = u64;
    fn bits(self) -> u64 {
        self.to_bits()
    }
}

impl SameValue for i32 {
    type Bits = i32;
    fn bits(self) -> i32 {
        self
    }
}

impl SameValue for bool {
    type Bits = u8;
    fn bits(self) -> u8 {
        u8::from(self)
    }
}

impl<T: Clone> Inputs<T> {
    /// An input `vr` fed by bus slot `source`; `zero` stands for its value until the first set.
    fn add(&mut self, vr: u32, source: usize, zero: T) {
        let input = self.vrs.len();
        self.vrs.push(vr);
        self.sources.push(source);
        self.values.push(zero.clone());
        self.changed_vrs.push(vr);
        self.changed.push(zero);
        match self.runs.last_mut() {
            Some(r) if r.source.checked_add(r.len) == Some(source) => r.len += 1,
            _ => self.runs.push(Run { input, source, len: 1 }),
        }
    }
}

impl<T: SameValue> Inputs<T> {
    /// Takes the inputs' values from `bus` (`missing` for a slot it lacks) into `values`, and returns the
    /// value references and values to set: all of them with `all` or when nothing is known to be set yet,
    /// else those that differ from the value last set (maybe none).
    fn gather(&mut self, bus: &[T], missing: T, all: bool) -> (&[u32], &[T]) {
        let n = self.vrs.len();
        self.offered += n as u64;
        if all || !self.known {
            for (last, &source) in self.values.iter_mut().zip(&self.sources) {
                *last = bus.get(source).copied().unwrap_or(missing);
            }
            self.set += n as u64;
            return (&self.vrs, &self.values);
        }
        let k = changed_inputs(
            &self.runs,
            bus,
            missing,
            &self.vrs,
            &mut self.values,
            &mut self.changed_vrs,
            &mut self.changed,
        );
        self.set += k as u64;
        (self.changed_vrs.get(..k).unwrap_or_default(), self.changed.get(..k).unwrap_or_default())
    }

    /// Gathers (see [`Inputs::gather`]) and sets what is to be set with one call of `set`, if anything;
    /// afterwards the values last set are known to be the FMU's exactly when the set succeeded.
    fn write<E>(
        &mut self,
        bus: &[T],
        missing: T,
        all: bool,
        set: impl FnOnce(&[u32], &[T]) -> std::result::Result<(), E>,
    ) -> std::result::Result<(), E> {
        if self.vrs.is_empty() {
            return Ok(());
        }
        let (vrs, values) = self.gather(bus, missing, all);
        let result = if vrs.is_empty() { Ok(()) } else { set(vrs, values) };
        self.known = result.is_ok();
        result
    }
}

/// Inputs compared at a time by [`changed_inputs`]: 8 Reals are one cache line, and the joint values that
/// change every step then cost their own chunks only, not the runs of held camera values around them.
const CHUNK: usize = 8;

/// The inputs whose bus value differs from the one last set (`last`, updated), written to the start of
/// `changed_vrs` and `changed` (a slot per input); their number. What it saves over comparing value by
/// value: the compare and branch per input over the inputs that hold their value (the camera's between
/// frames). Each run of consecutive bus slots is scanned a chunk at a time by a loop of vector compares
/// alone ([`next_differing_chunk`]); only a chunk that differs is gathered, value by value.
fn changed_inputs<T: SameValue>(
    runs: &[Run],
    bus: &[T],
    missing: T,
    vrs: &[u32],
    last: &mut [T],
    changed_vrs: &mut [u32],
    changed: &mut [T],
) -> usize {
    let mut k = 0;
    let mut keep = |x: T, last: &mut T, vr: u32| k = keep_if_changed(x, last, vr, k, changed_vrs, changed);
    for r in runs {
        let inputs = r.input..r.input + r.len;
        let (Some(last), Some(vrs)) = (last.get_mut(inputs.clone()), vrs.get(inputs)) else { continue };
        let Some(now) = bus.get(r.source..r.source + r.len) else {
            // A slot the bus lacks (not in a plan this master builds): value by value with `missing`.
            for ((l, &vr), source) in last.iter_mut().zip(vrs).zip(r.source..) {
                keep(bus.get(source).copied().unwrap_or(missing), l, vr);
            }
            continue;
        };
        let whole = now.len() / CHUNK * CHUNK;
        let mut from = 0;
        while let Some(skip) =
            now.get(from..whole).zip(last.get(from..whole)).and_then(|(n, l)| next_differing_chunk(n, l))
        {
            let chunk = from + skip * CHUNK..from + skip * CHUNK + CHUNK;
            from = chunk.end;
            if let (Some(n), Some(l), Some(v)) = (now.get(chunk.clone()), last.get_mut(chunk.clone()), vrs.get(chunk)) {
                for ((&x, l), &vr) in n.iter().zip(l).zip(v) {
                    keep(x, l, vr);
                }
            }
        }
        if let (Some(n), Some(l), Some(v)) = (now.get(whole..), last.get_mut(whole..), vrs.get(whole..)) {
            for ((&x, l), &vr) in n.iter().zip(l).zip(v) {
                keep(x, l, vr);
            }
        }
    }
    k
}

/// The index of the first chunk of `now` (whole chunks only) whose values are not all the same as those of
/// `last`: a loop of its own over chunks of a length the compiler knows, the bits' differences or-ed
/// without an early exit, so that it compiles to vector compares.
#[inline(always)]
fn next_differing_chunk<T: SameValue>(now: &[T], last: &[T]) -> Option<usize> {
    let differ = |(n, l): (&[T], &[T])| {
        n.iter().zip(l).fold(T::Bits::default(), |d, (x, y)| d | (x.bits() ^ y.bits())) != T::Bits::default()
    };
    now.chunks_exact(CHUNK).zip(last.chunks_exact(CHUNK)).position(differ)
}

/// Stores `x` as the value last set of input `vr` and writes it to slot `k` of the changed buffers; returns
/// the next slot: `k + 1` if `x` differs from the value before, else `k` (the slot is overwritten next).
#[inline(always)]
fn keep_if_changed<T: SameValue>(
    x: T,
    last: &mut T,
    vr: u32,
    k: usize,
    changed_vrs: &mut [u32],
    changed: &mut [T],
) -> usize {
    let differs = !x.same(*last);
    *last = x;
    if let (Some(cv), Some(cx)) = (changed_vrs.get_mut(k), changed.get_mut(k)) {
        *cv = vr;
        *cx = x;
    }
    k + usize::from(differs)
}

/// The variables of one type one component reads together (after each step, or for a row): one contiguous
/// bus range.
#[derive(Debug, Default)]
struct Reads {
    vrs: Vec<u32>,
    start: usize,
}

impl Reads {
    fn range(&self) -> std::ops::Range<usize> {
        self.start..self.start + self.vrs.len()
    }
}

/// When a variable on the bus is read from its FMU.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reading {
    /// After every step (and at `t0`): it is the source of a connection (it may be recorded too).
    EveryStep,
    /// Only where a row is written ([`Simulation::read_recorded`], and at `t0`): recorded, feeds no input.
    Recorded,
}

/// One `fmi2Get*` call per base type of `plan` into its bus ranges.
fn get(instance: &mut Instance, plan: &[Reads; 4], bus: &mut Bus) -> Result<()> {
    let [r, i, b, s] = plan;
    if !r.vrs.is_empty() {
        if let Some(dst) = bus.real.get_mut(r.range()) {
            instance.get_real(&r.vrs, dst)?;
        }
    }
    if !i.vrs.is_empty() {
        if let Some(dst) = bus.integer.get_mut(i.range()) {
            instance.get_integer(&i.vrs, dst)?;
        }
    }
    if !b.vrs.is_empty() {
        if let Some(dst) = bus.boolean.get_mut(b.range()) {
            instance.get_boolean(&b.vrs, dst)?;
        }
    }
    if !s.vrs.is_empty() {
        if let Some(dst) = bus.string.get_mut(s.range()) {
            instance.get_string(&s.vrs, dst)?;
        }
    }
    Ok(())
}

/// One instance and its exchange plan.
struct Node {
    name: String,
    model: String,
    instance: Instance,
    in_real: Inputs<f64>,
    in_integer: Inputs<i32>,
    in_boolean: Inputs<bool>,
    in_string: Inputs<String>,
    /// Read after every step: the sources of connections.
    read: [Reads; 4],
    /// Read only for a row: the recorded variables that are no connection's source.
    record: [Reads; 4],
}

fn kind_index(kind: BaseType) -> usize {
    match kind {
        BaseType::Real => 0,
        BaseType::Integer => 1,
        BaseType::Boolean => 2,
        BaseType::String => 3,
    }
}

impl Node {
    /// Sets the inputs from the bus: by default only those whose value differs from the one last set into
    /// this FMU (bit for bit for Reals), all of them with `all` (`--set-all-inputs`) and in the first write.
    ///
    /// Skipping an unchanged input is allowed: an input is a variable the slave holds, set with
    /// `fmi2Set{Real,Integer,Boolean,String}` (FMI 2.0 §2.1.7, §4.2.1); `fmi2DoStep` computes with the
    /// values set before it, and an input keeps the value last set (its start value before the first set)
    /// until it is set again: nothing in the co-simulation calling sequence (§4.2.4) clears it. The
    /// comparison is against what was last *set* (`Inputs::values`), not against the bus, so the zero
    /// first step of `--first-step-inputs zero` is followed by a set of every input whose output is not 0.
    fn write_inputs(&mut self, bus: &Bus, all: bool) -> Result<()> {
        self.in_real.write(&bus.real, f64::NAN, all, |vrs, x| self.instance.set_real(vrs, x))?;
        self.in_integer.write(&bus.integer, 0, all, |vrs, x| self.instance.set_integer(vrs, x))?;
        self.in_boolean.write(&bus.boolean, false, all, |vrs, x| self.instance.set_boolean(vrs, x))?;
        self.write_string_inputs(bus, all)
    }

    /// The String inputs, compared value by value (the C API takes pointers: a write where one changed
    /// allocates the list of them).
    fn write_string_inputs(&mut self, bus: &Bus, all: bool) -> Result<()> {
        let inputs = &mut self.in_string;
        if inputs.vrs.is_empty() {
            return Ok(());
        }
        let every = all || !inputs.known;
        let mut changed = Vec::new();
        for (i, (v, &s)) in inputs.values.iter_mut().zip(&inputs.sources).enumerate() {
            let x = bus.string.get(s).map_or("", String::as_str);
            if every || v != x {
                x.clone_into(v);
                changed.push(i);
            }
        }
        inputs.offered += inputs.vrs.len() as u64;
        inputs.set += changed.len() as u64;
        if changed.is_empty() {
            return Ok(());
        }
        let vrs: Vec<u32> = changed.iter().filter_map(|&i| inputs.vrs.get(i).copied()).collect();
        let values: Vec<&str> = changed.iter().filter_map(|&i| inputs.values.get(i).map(String::as_str)).collect();
        let set = self.instance.set_string(&vrs, &values);
        inputs.known = set.is_ok();
        set?;
        Ok(())
    }

    /// The input `vr`, fed by the bus slot `slot`.
    fn add_input(&mut self, vr: u32, slot: Slot) {
        match slot.kind {
            BaseType::Real => self.in_real.add(vr, slot.index, 0.0),
            BaseType::Integer => self.in_integer.add(vr, slot.index, 0),
            BaseType::Boolean => self.in_boolean.add(vr, slot.index, false),
            BaseType::String => self.in_string.add(vr, slot.index, String::new()),
        }
    }

    /// Values offered to this node's inputs so far, and values actually set.
    fn input_counts(&self) -> (u64, u64) {
        let (r, i, b, s) = (&self.in_real, &self.in_integer, &self.in_boolean, &self.in_string);
        (r.offered + i.offered + b.offered + s.offered, r.set + i.set + b.set + s.set)
    }

    /// Reads the sources of connections (after every step).
    fn read_outputs(&mut self, bus: &mut Bus) -> Result<()> {
        get(&mut self.instance, &self.read, bus)
    }

    /// Whether every input of this FMU is fed by an output of one of `done`.
    fn fed_only_by(&self, done: &[Node]) -> bool {
        let within = |kind: usize, sources: &[usize]| {
            sources.iter().all(|s| done.iter().any(|n| n.read[kind].range().contains(s)))
        };
        within(0, &self.in_real.sources)
            && within(1, &self.in_integer.sources)
            && within(2, &self.in_boolean.sources)
            && within(3, &self.in_string.sources)
    }

    /// Reads the record-only variables (for a row).
    fn read_recorded(&mut self, bus: &mut Bus) -> Result<()> {
        get(&mut self.instance, &self.record, bus)
    }

    /// One `fmi2DoStep`; `Ok(true)` when the FMU asked to terminate.
    fn step(&mut self, t: f64, h: f64) -> Result<bool> {
        match self.instance.do_step(t, h, true)? {
            StepOutcome::Completed => Ok(false),
            StepOutcome::Discarded => {
                if let Ok(true) = self.instance.get_boolean_status(fmi2StatusKind::fmi2Terminated) {
                    return Ok(true);
                }
                let last_successful = self.instance.get_real_status(fmi2StatusKind::fmi2LastSuccessfulTime).ok();
                Err(Error::Discarded { model: self.model.clone(), instance: self.name.clone(), t, h, last_successful })
            }
        }
    }
}

/// Why a run ended early without an error: the instance that asked to terminate, at which time (s).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Terminated {
    pub instance: String,
    pub time: f64,
}

/// Options of a simulation.
#[derive(Debug, Clone)]
pub struct SimOptions {
    pub schedule: Schedule,
    pub tolerance: Option<f64>,
    pub order: Order,
    pub first_inputs: FirstInputs,
    /// Set every connected input at every step (`--set-all-inputs`), not only those that changed since the
    /// last set: for FMUs that wrongly expect their inputs every step.
    pub set_all_inputs: bool,
    pub debug_logging: bool,
}

/// Instantiated FMUs, their exchange plan and the bus.
pub struct Simulation {
    nodes: Vec<Node>,
    pub bus: Bus,
    slots: HashMap<VarRef, Slot>,
    pub options: SimOptions,
    /// Steps completed: the current time is `schedule.time(steps_done)`.
    pub steps_done: u64,
    initialized: bool,
}

/// A shorter last step needs every FMU to handle variable communication step sizes.
fn check_variable_steps(system: &System, s: Schedule) -> Result<()> {
    for c in &system.components {
        let cs = c.fmu.model_description().co_simulation.as_ref();
        if cs.is_some_and(|cs| !cs.can_handle_variable_communication_step_size) {
            return Err(Error::config(format!(
                "stop − start = {} s is not a multiple of the step {} s, and FMU {} (instance `{}`) cannot handle a variable communication step size: choose a step that divides the interval",
                s.stop - s.start,
                s.step,
                c.model(),
                c.name
            )));
        }
    }
    Ok(())
}

/// Where every read variable lives on the bus, and what each component reads: per component, the
/// connections' sources (after every step) and the recorded variables that are no source (for rows only),
/// in variable order; each (component, reading, type) is one contiguous bus range.
struct Plan {
    bus: Bus,
    slots: HashMap<VarRef, Slot>,
    /// Per component: [after every step, for rows only], each per base type.
    reads: Vec<[[Reads; 4]; 2]>,
}

impl Plan {
    fn new(system: &System, connections: &Connections, record: &[VarRef]) -> Plan {
        let sources: BTreeSet<VarRef> = connections.connections.iter().map(|c| c.from).collect();
        let record_only: BTreeSet<VarRef> = record.iter().copied().filter(|r| !sources.contains(r)).collect();
        let mut plan = Plan {
            bus: Bus::default(),
            slots: HashMap::new(),
            reads: (0..system.components.len()).map(|_| Default::default()).collect(),
        };
        for ci in 0..system.components.len() {
            for (which, reads) in [&sources, &record_only].into_iter().enumerate() {
                for r in reads.iter().filter(|r| r.component == ci) {
                    plan.add(system, *r, ci, which);
                }
            }
        }
        plan
    }

    /// Variable `r` of component `ci`, read after every step (`which` 0) or for rows (1).
    fn add(&mut self, system: &System, r: VarRef, ci: usize, which: usize) {
        let Some(v) = system.variable(r) else { return };
        let kind = v.kind.base_type();
        let Some(reads) =
            self.reads.get_mut(ci).and_then(|p| p.get_mut(which)).and_then(|p| p.get_mut(kind_index(kind)))
        else {
            return;
        };
        let bus = &mut self.bus;
        let index = match kind {
            BaseType::Real => push(&mut bus.real, 0.0),
            BaseType::Integer => push(&mut bus.integer, 0),
            BaseType::Boolean => push(&mut bus.boolean, false),
            BaseType::String => push(&mut bus.string, String::new()),
        };
        if reads.vrs.is_empty() {
            reads.start = index;
        }
        reads.vrs.push(v.value_reference);
        self.slots.insert(r, Slot { kind, index });
    }
}

impl Simulation {
    /// Instantiates every component and plans the exchange: the connections' sources are read after each
    /// step, the variables of `record` that are no source only by [`Simulation::read_recorded`] (both at `t0`).
    pub fn new(
        system: &System,
        connections: &Connections,
        record: &[VarRef],
        options: SimOptions,
        logs: &Arc<LogHub>,
    ) -> Result<Simulation> {
        if options.schedule.has_short_last_step() {
            check_variable_steps(system, options.schedule)?;
        }
        let Plan { bus, slots, reads } = Plan::new(system, connections, record);
        let mut nodes = Vec::with_capacity(system.components.len());
        for (ci, (c, [read, record])) in system.components.iter().zip(reads).enumerate() {
            let instance = c.fmu.instantiate(&c.name, false, options.debug_logging, logs.sink(&c.name))?;
            let mut node = Node {
                name: c.name.clone(),
                model: c.model().to_owned(),
                instance,
                in_real: Inputs::default(),
                in_integer: Inputs::default(),
                in_boolean: Inputs::default(),
                in_string: Inputs::default(),
                read,
                record,
            };
            for conn in connections.connections.iter().filter(|k| k.to.component == ci) {
                let (Some(v), Some(slot)) = (system.variable(conn.to), slots.get(&conn.from)) else {
                    return Err(Error::config(format!(
                        "internal: connection {} has no bus slot",
                        system.qualified(conn.to)
                    )));
                };
                node.add_input(v.value_reference, *slot);
            }
            nodes.push(node);
        }
        Ok(Simulation { nodes, bus, slots, options, steps_done: 0, initialized: false })
    }

    /// The bus slot of a read variable.
    pub fn slot(&self, r: VarRef) -> Option<Slot> {
        self.slots.get(&r).copied()
    }

    /// When a variable is read (from the exchange plan itself), `None` if it is not on the bus.
    pub fn reading(&self, r: VarRef) -> Option<Reading> {
        let slot = self.slot(r)?;
        let node = self.nodes.get(r.component)?;
        let k = kind_index(slot.kind);
        let has = |plan: &[Reads; 4]| plan.get(k).is_some_and(|p| p.range().contains(&slot.index));
        if has(&node.read) {
            Some(Reading::EveryStep)
        } else if has(&node.record) {
            Some(Reading::Recorded)
        } else {
            None
        }
    }

    /// Values offered to the FMUs' inputs so far (connected inputs × steps) and values actually passed to
    /// `fmi2Set*` (fewer unless `set_all_inputs`: an unchanged input is not set again).
    pub fn input_counts(&self) -> (u64, u64) {
        self.nodes.iter().map(Node::input_counts).fold((0, 0), |(o, s), (a, b)| (o + a, s + b))
    }

    /// The current communication point.
    pub fn time(&self) -> f64 {
        self.options.schedule.time(self.steps_done)
    }

    /// Sets up and initializes the instances one after the other, in order, applying `settings` before
    /// initialization and reading each one's outputs at `t0` after it; then the record-only variables (`t0` is
    /// always a row).
    pub fn initialize(&mut self, system: &System, settings: &[Setting]) -> Result<()> {
        let s = self.options.schedule;
        let propagate = self.options.first_inputs == FirstInputs::Outputs;
        let all = self.options.set_all_inputs;
        for ci in 0..self.nodes.len() {
            let (done, rest) = self.nodes.split_at_mut(ci);
            let Some(node) = rest.first_mut() else { break };
            node.instance.setup_experiment(self.options.tolerance, s.start, Some(s.stop))?;
            for set in settings.iter().filter(|x| x.target.component == ci) {
                let Some(v) = system.variable(set.target) else { continue };
                let vr = [v.value_reference];
                match &set.value {
                    Value::Real(x) => node.instance.set_real(&vr, &[*x])?,
                    Value::Integer(x) => node.instance.set_integer(&vr, &[*x])?,
                    Value::Boolean(x) => node.instance.set_boolean(&vr, &[*x])?,
                    Value::String(x) => node.instance.set_string(&vr, &[x.as_str()])?,
                }
            }
            node.instance.enter_initialization_mode()?;
            // An FMU fed only by FMUs initialized before it gets their outputs at t₀ as inputs in initialization
            // mode, so that its own state and outputs at t₀ (the controller's camera sample and first plan) come
            // from the system it is connected to, not from its inputs' start values.
            if propagate && node.fed_only_by(done) {
                node.write_inputs(&self.bus, all)?;
            }
            node.instance.exit_initialization_mode()?;
            node.read_outputs(&mut self.bus)?;
        }
        for node in &mut self.nodes {
            node.read_recorded(&mut self.bus)?;
        }
        self.initialized = true;
        Ok(())
    }

    /// Reads the recorded variables that feed no input (the others are read after every step) at the
    /// current communication point, before a row is written. Errors name the FMU, the function, the
    /// variables and the time, as those of a step.
    pub fn read_recorded(&mut self) -> Result<()> {
        if !self.initialized {
            return Err(Error::config("internal: read_recorded before initialize"));
        }
        for node in &mut self.nodes {
            node.read_recorded(&mut self.bus)?;
        }
        Ok(())
    }

    /// Whether every step has been taken.
    pub fn finished(&self) -> bool {
        self.steps_done >= self.options.schedule.steps
    }

    /// One communication step from `t_n` to `t_{n+1}`. `Ok(Some(_))` when an FMU asked to terminate: the
    /// run ends at `t_n`, the last point where every FMU is consistent.
    pub fn step(&mut self) -> Result<Option<Terminated>> {
        if !self.initialized {
            return Err(Error::config("internal: step before initialize"));
        }
        let sched = self.options.schedule;
        let n = self.steps_done;
        let t = sched.time(n);
        let h = sched.step_size(n);
        // `--first-step-inputs zero`: the first step reads a zero bus; the outputs at t0 come back if the
        // step is not taken.
        let at_t0 = (n == 0 && self.options.first_inputs == FirstInputs::Zero).then(|| {
            let zeros = self.bus.zeros();
            std::mem::replace(&mut self.bus, zeros)
        });
        let outcome = self.exchange_and_step(t, h);
        match (&outcome, at_t0) {
            (Ok(None), Some(t0)) => {
                self.steps_done = n + 1;
                self.keep_recorded(&t0);
            }
            (Ok(None), None) => self.steps_done = n + 1,
            (_, Some(bus)) => self.bus = bus,
            (_, None) => {}
        }
        outcome
    }

    /// Copies the record-only values from `from` (after the zero first step: they stay those read at `t0`
    /// until the next row reads them, not 0).
    fn keep_recorded(&mut self, from: &Bus) {
        fn copy<T: Clone>(to: &mut [T], from: &[T], plan: &Reads) {
            if let (Some(to), Some(from)) = (to.get_mut(plan.range()), from.get(plan.range())) {
                to.clone_from_slice(from);
            }
        }
        for node in &self.nodes {
            let [r, i, b, s] = &node.record;
            copy(&mut self.bus.real, &from.real, r);
            copy(&mut self.bus.integer, &from.integer, i);
            copy(&mut self.bus.boolean, &from.boolean, b);
            copy(&mut self.bus.string, &from.string, s);
        }
    }

    /// Sets the inputs, steps every FMU from `t` by `h` and reads the connections' sources, in the configured
    /// order.
    fn exchange_and_step(&mut self, t: f64, h: f64) -> Result<Option<Terminated>> {
        let mut terminated = None;
        let all = self.options.set_all_inputs;
        match self.options.order {
            Order::Jacobi => {
                for node in &mut self.nodes {
                    node.write_inputs(&self.bus, all)?;
                }
                for node in &mut self.nodes {
                    if node.step(t, h)? && terminated.is_none() {
                        terminated = Some(Terminated { instance: node.name.clone(), time: t });
                    }
                }
                if terminated.is_none() {
                    for node in &mut self.nodes {
                        node.read_outputs(&mut self.bus)?;
                    }
                }
            }
            Order::GaussSeidel => {
                for node in &mut self.nodes {
                    node.write_inputs(&self.bus, all)?;
                    if node.step(t, h)? {
                        terminated = Some(Terminated { instance: node.name.clone(), time: t });
                        break;
                    }
                    node.read_outputs(&mut self.bus)?;
                }
            }
        }
        Ok(terminated)
    }
}

fn push<T>(v: &mut Vec<T>, x: T) -> usize {
    v.push(x);
    v.len() - 1
}

#[cfg(test)]
mod tests {
    use super::*;

    /// What `gather` must return, value by value: the inputs whose new value differs (its `key`, the bits of a
    /// Real) from the one last set, all with `every`; updates `last`.
    fn reference<T: Copy>(
        vrs: &[u32],
        sources: &[usize],
        last: &mut [T],
        bus: &[T],
        missing: T,
        every: bool,
        key: fn(T) -> u64,
    ) -> (Vec<u32>, Vec<T>) {
        let mut out = (Vec::new(), Vec::new());
        for ((&vr, &s), v) in vrs.iter().zip(sources).zip(last.iter_mut()) {
            let x = bus.get(s).copied().unwrap_or(missing);
            if every || key(x) != key(*v) {
                out.0.push(vr);
                out.1.push(x);
            }
            *v = x;
        }
        out
    }

    #[test]
    fn sources_are_cut_into_runs_of_consecutive_slots() {
        let runs = |sources: &[usize]| {
            let mut inputs = Inputs::<f64>::default();
            for (i, &s) in sources.iter().enumerate() {
                inputs.add(i as u32, s, 0.0);
            }
            inputs.runs
        };
        let r = |input, source, len| Run { input, source, len };
        assert_eq!(runs(&[]), vec![]);
        assert_eq!(runs(&[4, 5, 6, 9, 10, 3, 3, 7]), vec![r(0, 4, 3), r(3, 9, 2), r(5, 3, 1), r(6, 3, 1), r(7, 7, 1)]);
        assert_eq!(runs(&[0, 1, 2, 3]), vec![r(0, 0, 4)]);
    }

    /// The chunked comparison sets exactly the inputs a value-by-value comparison sets, in the same order:
    /// long and short runs, changes at chunk and run boundaries, frames that change every value of a range,
    /// repeated and missing bus slots, first write and `all`; for `new` values from random numbers, `frame`
    /// a change of every value.
    fn gather_matches_reference<T: SameValue + Default>(
        new: fn(u64) -> T,
        frame: fn(T) -> T,
        missing: T,
        key: fn(T) -> u64,
    ) {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut rand = move |n: u64| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            seed % n
        };
        let wirings: Vec<Vec<usize>> = vec![
            (0..424).collect(),
            (100..124).chain(0..30).chain(200..217).collect(),
            vec![5, 5, 6, 7, 2, 3, 4, 1000, 8, 9],
            (0..17).rev().collect(),
            (0..9).collect(),
        ];
        for sources in wirings {
            let n = sources.len();
            let mut inputs = Inputs::<T>::default();
            for (i, &s) in sources.iter().enumerate() {
                inputs.add(7 * i as u32 + 3, s, T::default());
            }
            let mut last = vec![T::default(); n];
            let mut bus: Vec<T> = (0..500).map(|i| new(i as u64)).collect();
            for write in 0..100 {
                // a few changes per write, or none, or many; some to the same value
                for _ in 0..[0, 1, 3, 40][rand(4) as usize] {
                    let s = rand(bus.len() as u64) as usize;
                    bus[s] = if rand(5) == 0 { bus[s] } else { new(rand(1 << 20)) };
                }
                // a camera frame: every value of a range changes
                if rand(3) == 0 {
                    let from = rand(bus.len() as u64) as usize;
                    let to = (from + rand(100) as usize).min(bus.len());
                    for v in &mut bus[from..to] {
                        *v = frame(*v);
                    }
                }
                let all = write % 17 == 5;
                let every = all || !inputs.known;
                let expected = reference(&inputs.vrs, &sources, &mut last, &bus, missing, every, key);
                let (vrs, values) = inputs.gather(&bus, missing, all);
                assert_eq!(vrs, &expected.0[..], "write {write}, sources {sources:?}");
                let keys = |v: &[T]| v.iter().map(|&x| key(x)).collect::<Vec<_>>();
                assert_eq!(keys(values), keys(&expected.1), "write {write}");
                assert_eq!(keys(&inputs.values), keys(&last));
                inputs.known = true;
            }
        }
    }

    /// Reals bit for bit: -0.0 against 0.0, NaNs (a frame leaves a NaN a NaN of the same bits: unchanged).
    #[test]
    fn chunked_gather_sets_what_a_value_by_value_comparison_sets() {
        let real = |r: u64| match r % 5 {
            0 => -0.0,
            1 => 0.0,
            2 => f64::NAN,
            _ => r as f64 / 7.0,
        };
        gather_matches_reference(real, |x| x + 1.0, f64::NAN, f64::to_bits);
    }

    #[test]
    fn chunked_gather_of_integers_and_booleans() {
        let integer = |r: u64| [0, -1, i32::MIN, i32::MAX, r as i32][(r % 5) as usize];
        gather_matches_reference(integer, |x| x.wrapping_add(1), 0, |x| u64::from(x as u32));
        gather_matches_reference(|r| r % 2 == 0, |x| !x, false, u64::from);
    }

    #[test]
    fn schedule_counts_steps_without_drift() {
        let s = Schedule::new(0.0, 1.0, 0.1).expect("valid");
        assert_eq!(s.steps, 10);
        assert_eq!(s.time(3), 0.30000000000000004, "3·0.1, not 0.1+0.1+0.1");
        assert_eq!(s.time(10), 1.0);
        assert!(!s.has_short_last_step());
        let long = Schedule::new(0.0, 1000.0, 1e-3).expect("valid");
        assert_eq!(long.steps, 1_000_000);
        assert_eq!(long.time(999_999), 999.999);
        let short = Schedule::new(0.0, 1.05, 0.1).expect("valid");
        assert_eq!(short.steps, 11);
        assert!(short.has_short_last_step());
        assert_eq!(short.time(11), 1.05);
        assert_eq!(short.step_size(3), 0.1);
        assert!((short.step_size(10) - 0.05).abs() < 1e-12);
        assert!(Schedule::new(0.0, 1.0, 0.0).is_err());
        assert!(Schedule::new(1.0, 0.0, 0.1).is_err());
        assert!(Schedule::new(0.0, f64::NAN, 0.1).is_err());
        assert_eq!(Schedule::new(2.0, 2.0, 0.1).expect("valid").steps, 0);
    }
}
