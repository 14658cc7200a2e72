//! `master run`: load the FMUs, connect them, step them on the schedule, and leave in the output folder
//! `results.csv`, `fmu.log`, the figures and `summary.json` ([`crate::summary`]). On failure the folder
//! still holds the rows written, the log and a summary with the error. On SIGINT or SIGTERM
//! ([`crate::interrupt`]) the run ends after the step in progress, as when an FMU asks to terminate: the point
//! reached is a row, the FMUs are terminated and freed, the figures drawn from the rows so far.

use crate::args::{load_system, RunArgs};
use crate::bus::{Bus, Slot};
use crate::connections::Connections;
use crate::csv::CsvWriter;
use crate::error::{Error, Result};
use crate::fmu_log::LogHub;
use crate::interrupt::{self, Signal};
use crate::plot::{self, Figure, Samples};
use crate::progress::{self, Progress};
use crate::stepping::{FirstInputs, Schedule, SimOptions, Simulation, Terminated};
use crate::summary::{
    self, ConnectionsSummary, ExperimentSummary, FmuSummary, InputValues, MessageCounts, Outcome, Status, Summary,
    Value, VariableSummary,
};
use crate::system::{parse_setting, Setting, System, VarRef};
use fmi2::model_description::{BaseType, Causality};
use meat::description::MeatDescription;
use meat::modal_file::ModalData;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// What a finished run reports.
#[derive(Debug)]
pub struct RunReport {
    pub out: PathBuf,
    pub steps_done: u64,
    pub rows: u64,
    /// The last communication point reached (s).
    pub final_time: f64,
    /// Wall-clock time from the run's start to the end of the stepping (s).
    pub wall: f64,
    /// Why the run ended before the stop time, if it did.
    pub stopped: Option<Stop>,
    /// What was written to summary.json.
    pub summary: Summary,
    /// For `--experiment`: the description the plant's modal file records (the meat the scenario's metrics
    /// measure); None otherwise, or for a file that records none.
    pub meat: Option<MeatDescription>,
}

/// The stepping's figures, for the report and the summary.
struct Stepped {
    steps_done: u64,
    rows: u64,
    final_time: f64,
    wall: f64,
    stopped: Option<Stop>,
    meat: Option<MeatDescription>,
}

/// Why the stepping ended before the stop time, at the last communication point reached.
#[derive(Debug, Clone, PartialEq)]
pub enum Stop {
    /// An FMU asked to end the run.
    Terminated(Terminated),
    /// A signal asked the master to stop.
    Interrupted(Signal),
}

impl Stop {
    fn status(stop: Option<&Stop>) -> Status {
        match stop {
            None => Status::Completed,
            Some(Stop::Terminated(_)) => Status::Terminated,
            Some(Stop::Interrupted(_)) => Status::Interrupted,
        }
    }
}

/// `master run`: everything, into the output folder (`--out`, else `results/<experiment>` or `results/run`).
pub fn run(args: &RunArgs) -> Result<RunReport> {
    let out =
        args.out.clone().unwrap_or_else(|| PathBuf::from("results").join(args.experiment.as_deref().unwrap_or("run")));
    std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
    let started = Instant::now();
    let mut summary = Summary::new(&out);
    let logs = LogHub::new(Some(&out.join("fmu.log")), args.quiet)?;
    let result = run_into(args, &out, &mut summary, &logs, started);
    summary.wall_time_s = started.elapsed().as_secs_f64();
    match &result {
        Ok(r) => summary.status = Stop::status(r.stopped.as_ref()),
        // the master's message names the call; the FMU's own says why
        Err(e) => {
            summary.error = Some(match logs.last_failure() {
                Some(why) => format!("{e} (the FMU logged: {why})"),
                None => e.to_string(),
            })
        }
    }
    let written = summary::write(&out.join("summary.json"), &summary);
    let s = result?;
    written?;
    Ok(RunReport {
        out,
        steps_done: s.steps_done,
        rows: s.rows,
        final_time: s.final_time,
        wall: s.wall,
        stopped: s.stopped,
        summary,
        meat: s.meat,
    })
}

/// The run, filling `summary` as far as it gets.
fn run_into(
    args: &RunArgs,
    out: &Path,
    summary: &mut Summary,
    logs: &Arc<LogHub>,
    started: Instant,
) -> Result<Stepped> {
    let (system, file, notes) = load_system(&args.system)?;
    for n in &notes {
        eprintln!("master: warning: {n}");
    }
    summary.fmus = Some(fmu_summaries(&system));
    let connections = Connections::build(&system, file.as_ref())?;
    eprintln!("master: {}", connections.report(&system));
    summary.connections = Some(connections_summary(&system, &connections));
    let settings = settings(args, &system)?;
    let schedule = schedule(&system, args)?;
    let experiment = experiment_summary(args, schedule);
    announce(&system, &experiment);
    summary.experiment = Some(experiment);
    let record = recorded(&system, &record_patterns(args))?;
    let mut sim = Simulation::new(&system, &connections, &record, sim_options(args, schedule), logs)?;
    let mut rows = Rows::create(out, &system, &sim, &record, args)?;
    let mut bar = Progress::new(schedule.steps, schedule.start, schedule.stop, progress::wanted(args.quiet));
    logs.set_bar(bar.bar.clone());
    let stepped = initialize_and_step(&mut sim, &system, &settings, &mut rows, &mut bar, args.record_every);
    bar.finish();
    let flushed = rows.csv.flush();
    let wall = started.elapsed().as_secs_f64();
    let stopped = stepped.as_ref().ok().cloned().flatten();
    if let Some(Stop::Terminated(t)) = &stopped {
        eprintln!(
            "master: FMU instance `{}` asked to terminate at t = {} s (fmi2Discard with fmi2Terminated); the run ends there",
            t.instance, t.time
        );
    }
    let (steps_done, final_time) = (sim.steps_done, sim.time());
    let real_time_factor = (final_time - schedule.start) / wall.max(1e-9);
    let outcome = summary.outcome.insert(outcome(&sim, &rows, stopped.as_ref(), real_time_factor));
    // Free the instances (terminate the healthy ones) before counting their messages and drawing.
    drop(sim);
    outcome.fmu_messages = logs.counts().into();
    outcome.plots = rows.draw(out);
    stepped?;
    flushed?;
    // The plant's modal file, read once: the replay draws its meat, an experiment's metrics take its geometry.
    let modal_file = (args.replay || args.experiment.is_some()).then(|| plant_modal_file(&system, &settings)).flatten();
    let modes = modal_file.map(|f| ModalData::read(&f).map_err(|e| format!("{}: {e}", f.display())));
    if args.replay {
        write_replay(modes.as_ref(), out)?;
    }
    let how = match &stopped {
        Some(Stop::Interrupted(signal)) => format!("interrupted by {signal} after "),
        _ => String::new(),
    };
    eprintln!(
        "master: {how}{steps_done} steps to t = {final_time} s in {wall:.3} s (real-time factor {real_time_factor:.1}); results in {}",
        out.display()
    );
    let meat = args.experiment.as_ref().and(modes).and_then(Result::ok).and_then(|d| d.description);
    Ok(Stepped { steps_done, rows: rows.csv.rows, final_time, wall, stopped, meat })
}

/// `--record`, and with `--replay` what the replay needs (every output is recorded when `--record` is absent).
fn record_patterns(args: &RunArgs) -> Vec<String> {
    let mut patterns = args.record.clone();
    if args.replay && !patterns.is_empty() {
        patterns.extend(crate::replay::record());
    }
    patterns
}

/// The plant instance's modal file (its `meat_file` if set, else the one it ships); None without an instance
/// `plant`.
fn plant_modal_file(system: &System, settings: &[Setting]) -> Option<PathBuf> {
    use cell_interface::names::{MEAT_FILE, PLANT};
    let i = system.index(PLANT)?;
    let plant = system.components.get(i)?;
    let meat_file = system.find_in(i, MEAT_FILE).ok().and_then(|r| {
        settings.iter().rev().find(|s| s.target == r).and_then(|s| match &s.value {
            crate::system::Value::String(v) => Some(v.as_str()),
            _ => None,
        })
    });
    Some(crate::replay::modal_file(&plant.fmu, meat_file))
}

/// `replay.glb` and `replay.html` from the rows written and the plant instance's meat (None: no instance `plant`).
fn write_replay(modes: Option<&std::result::Result<ModalData, String>>, out: &Path) -> Result<()> {
    let modes = modes
        .ok_or_else(|| Error::config("--replay needs an instance `plant` (--plant): its modal file draws the meat"))?
        .as_ref()
        .map_err(|e| Error::config(e.clone()))?;
    let w = crate::replay::write_with(out, modes)?;
    eprintln!("master: replay: {w}");
    Ok(())
}

fn fmu_summaries(system: &System) -> Vec<FmuSummary> {
    let fmu = |c: &crate::system::Component| {
        let md = c.fmu.model_description();
        FmuSummary {
            instance: c.name.clone(),
            model: md.model_name.clone(),
            guid: md.guid.clone(),
            path: c.fmu.path().display().to_string(),
            generation_tool: md.generation_tool.clone(),
        }
    };
    system.components.iter().map(fmu).collect()
}

fn connections_summary(system: &System, connections: &Connections) -> ConnectionsSummary {
    ConnectionsSummary {
        count: connections.connections.len(),
        unconnected_inputs: connections.unconnected_inputs.iter().map(|r| system.qualified(*r)).collect(),
        warnings: connections.warnings.clone(),
    }
}

/// The `--set` values, and the controller's `local_update` for `--experiment` (false in exp1, true in exp2).
fn settings(args: &RunArgs, system: &System) -> Result<Vec<Setting>> {
    let mut settings = args.system.set.iter().map(|s| parse_setting(system, s)).collect::<Result<Vec<_>>>()?;
    if let Some(exp) = &args.experiment {
        let local_update = match exp.as_str() {
            "exp1" => false,
            "exp2" => true,
            other => return Err(Error::config(format!("--experiment {other}: known experiments are exp1 and exp2"))),
        };
        let ci = system
            .index(cell_interface::names::CONTROLLER)
            .ok_or_else(|| Error::config(format!("--experiment {exp} needs --controller")))?;
        let r = system
            .find_in(ci, cell_interface::names::LOCAL_UPDATE)
            .map_err(|e| Error::config(format!("--experiment {exp}: {e}")))?;
        settings.push(Setting { target: r, value: crate::system::Value::Boolean(local_update) });
    }
    Ok(settings)
}

/// Start, stop and step from the arguments, else from the FMUs' DefaultExperiment (start and stop of the
/// first FMU that has them, the smallest step), else 0, start + 1 s and 1 ms.
fn schedule(system: &System, args: &RunArgs) -> Result<Schedule> {
    let des: Vec<_> =
        system.components.iter().filter_map(|c| c.fmu.model_description().default_experiment.clone()).collect();
    let start = args.start.or_else(|| des.iter().find_map(|d| d.start_time)).unwrap_or(0.0);
    let stop = args.stop.or_else(|| des.iter().find_map(|d| d.stop_time)).unwrap_or(start + 1.0);
    let step = args.step.unwrap_or_else(|| des.iter().filter_map(|d| d.step_size).fold(f64::INFINITY, f64::min));
    let step = if step.is_finite() { step } else { 1e-3 };
    Schedule::new(start, stop, step)
}

fn experiment_summary(args: &RunArgs, s: Schedule) -> ExperimentSummary {
    ExperimentSummary {
        start: s.start,
        stop: s.stop,
        step: s.step,
        steps: s.steps,
        order: args.order,
        first_step_inputs: args.first_step_inputs,
        set_all_inputs: args.set_all_inputs,
        tolerance: args.tolerance,
        record_every: args.record_every,
        experiment: args.experiment.clone(),
        settings: args.system.set.clone(),
    }
}

fn sim_options(args: &RunArgs, schedule: Schedule) -> SimOptions {
    SimOptions {
        schedule,
        tolerance: args.tolerance,
        order: args.order,
        first_inputs: args.first_step_inputs,
        set_all_inputs: args.set_all_inputs,
        debug_logging: args.debug_logging,
    }
}

/// One line on stderr: what is stepped, how.
fn announce(system: &System, e: &ExperimentSummary) {
    eprintln!(
        "master: {} from t = {} to {} s, step {} s ({} steps), {:?} order{}{}",
        system.names().join(" + "),
        e.start,
        e.stop,
        e.step,
        e.steps,
        e.order,
        if e.first_step_inputs == FirstInputs::Zero { ", zero inputs in the first step" } else { "" },
        if e.set_all_inputs { ", every input set every step" } else { "" }
    );
}

/// `*` any run of characters, `?` one character.
pub fn glob(pattern: &str, text: &str) -> bool {
    fn go(p: &[char], t: &[char]) -> bool {
        match (p.first(), t.first()) {
            (None, None) => true,
            (Some('*'), _) => go(&p[1..], t) || (!t.is_empty() && go(p, &t[1..])),
            (Some('?'), Some(_)) => go(&p[1..], &t[1..]),
            (Some(a), Some(b)) if a == b => go(&p[1..], &t[1..]),
            _ => false,
        }
    }
    let p: Vec<char> = pattern.chars().collect();
    let t: Vec<char> = text.chars().collect();
    go(&p, &t)
}

/// The recorded variables: every output, or those matching the patterns (`--record`); a pattern that
/// matches nothing is an error (with the nearest name when it has no wildcard).
pub fn recorded(system: &System, patterns: &[String]) -> Result<Vec<VarRef>> {
    let mut all = Vec::new();
    for (ci, c) in system.components.iter().enumerate() {
        for (vi, v) in c.variables().iter().enumerate() {
            let r = VarRef { component: ci, variable: vi };
            all.push((r, system.qualified(r), v.causality));
        }
    }
    for p in patterns {
        if !all.iter().any(|(_, q, _)| glob(p, q)) {
            if p.contains(['*', '?']) {
                return Err(Error::config(format!("--record {p}: matches no variable")));
            }
            system.resolve(p, false).map_err(|e| Error::config(format!("--record {p}: {e}")))?;
        }
    }
    let take = |(_, q, causality): &(VarRef, String, Causality)| {
        if patterns.is_empty() {
            *causality == Causality::Output
        } else {
            patterns.iter().any(|p| glob(p, q))
        }
    };
    Ok(all.iter().filter(|v| take(v)).map(|v| v.0).collect())
}

/// Where the recorded values go at each row: results.csv and the figures' samples.
struct Rows {
    csv: CsvWriter,
    /// The recorded variables, `INSTANCE.VARIABLE`, and their bus slots.
    names: Vec<String>,
    slots: Vec<Slot>,
    figures: Vec<Figure>,
    /// Figures `--max-plots` left out.
    dropped: usize,
    samples: Samples,
}

impl Rows {
    fn create(out: &Path, system: &System, sim: &Simulation, record: &[VarRef], args: &RunArgs) -> Result<Rows> {
        let names: Vec<String> = record.iter().map(|r| system.qualified(*r)).collect();
        let slot = |r: &VarRef| sim.slot(*r).ok_or_else(|| Error::config("internal: a recorded variable has no slot"));
        let slots = record.iter().map(slot).collect::<Result<Vec<_>>>()?;
        let csv = CsvWriter::create(&out.join("results.csv"), &names, slots.clone(), args.flush_every)?;
        let (figures, dropped) = if args.no_plots { (Vec::new(), 0) } else { plot::figures(&names, args.max_plots) };
        let samples = Samples::new(figures.iter().flat_map(|f| f.columns.iter().copied()).collect());
        Ok(Rows { csv, names, slots, figures, dropped, samples })
    }

    /// The row of time `t`.
    fn write(&mut self, t: f64, bus: &Bus) -> Result<()> {
        self.csv.write_row(t, bus)?;
        self.samples.offer(t, |c| self.slots.get(c).map_or(f64::NAN, |s| bus.number(*s)));
        Ok(())
    }

    /// Draws the figures; the files for the summary (`None` when there are none to draw, or they failed,
    /// which is a warning).
    fn draw(&self, out: &Path) -> Option<Vec<String>> {
        if self.figures.is_empty() {
            return None;
        }
        match plot::render(out, &self.figures, &self.samples) {
            Ok(files) => {
                let mut list: Vec<String> = files.iter().map(|p| p.display().to_string()).collect();
                if self.dropped > 0 {
                    list.push(format!("{} more figure(s) not drawn (--max-plots)", self.dropped));
                }
                Some(list)
            }
            Err(e) => {
                eprintln!("master: warning: {e}");
                None
            }
        }
    }
}

/// Initializes, writes the row at t0, and steps to the end, a row every `record_every` steps and at the
/// last; `Some` when an FMU asked to end the run, or a signal did (checked between steps; the point reached
/// is then a row).
fn initialize_and_step(
    sim: &mut Simulation,
    system: &System,
    settings: &[Setting],
    rows: &mut Rows,
    bar: &mut Progress,
    record_every: u64,
) -> Result<Option<Stop>> {
    sim.initialize(system, settings)?;
    rows.write(sim.time(), &sim.bus)?;
    let every = record_every.max(1);
    while !sim.finished() {
        if let Some(signal) = interrupt::requested() {
            return stop_on(signal, sim, rows, bar, every).map(Some);
        }
        if let Some(t) = sim.step()? {
            return Ok(Some(Stop::Terminated(t)));
        }
        let (n, t) = (sim.steps_done, sim.time());
        if n % every == 0 || sim.finished() {
            write_row(sim, rows)?;
        }
        bar.update(n, t);
    }
    Ok(None)
}

/// The row of the current point; the recorded variables that feed no input are read for rows only.
fn write_row(sim: &mut Simulation, rows: &mut Rows) -> Result<()> {
    sim.read_recorded()?;
    rows.write(sim.time(), &sim.bus)
}

/// Ends the stepping on `signal` at the point reached, which is the last row (written now if it is not one).
fn stop_on(signal: Signal, sim: &mut Simulation, rows: &mut Rows, bar: &Progress, every: u64) -> Result<Stop> {
    let t = sim.time();
    bar.bar
        .suspend(|| eprintln!("master: {signal}: stopping at t = {t} s, keeping the results (again to quit at once)"));
    if !sim.steps_done.is_multiple_of(every) {
        write_row(sim, rows)?;
    }
    Ok(Stop::Interrupted(signal))
}

/// What the stepping did; the FMUs' messages are counted once the instances are freed.
fn outcome(sim: &Simulation, rows: &Rows, stopped: Option<&Stop>, real_time_factor: f64) -> Outcome {
    let (offered, set) = sim.input_counts();
    Outcome {
        steps_done: sim.steps_done,
        input_values: InputValues { offered, set },
        rows: rows.csv.rows,
        final_time: sim.time(),
        real_time_factor,
        terminated_by: match stopped {
            Some(Stop::Terminated(t)) => Some(t.clone()),
            _ => None,
        },
        interrupted_by: match stopped {
            Some(Stop::Interrupted(s)) => Some(*s),
            _ => None,
        },
        variables: variable_summaries(rows, &sim.bus),
        fmu_messages: MessageCounts::default(),
        plots: None,
    }
}

/// Each recorded variable's latest value and its range over the rows.
fn variable_summaries(rows: &Rows, bus: &Bus) -> BTreeMap<String, VariableSummary> {
    let summary = |(i, (name, slot)): (usize, (&String, &Slot))| {
        let (min, max) = rows.csv.ranges.get(i).copied().unwrap_or((f64::NAN, f64::NAN));
        let last = match slot.kind {
            BaseType::String => bus.string.get(slot.index).map_or(Value::Number(f64::NAN), |s| Value::Text(s.clone())),
            _ => Value::Number(bus.number(*slot)),
        };
        (name.clone(), VariableSummary { last, min, max })
    };
    rows.names.iter().zip(&rows.slots).enumerate().map(summary).collect()
}
