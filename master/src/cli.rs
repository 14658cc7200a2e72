//! The command line. `master run …` simulates; `master info FMU` describes an FMU; `master validate`
//! checks FMUs (and their connections) without a full run; `master bench` measures the per-step overhead;
//! `master` alone runs the default experiments ([`crate::demo`]).
//!
//! Exit codes: 0 success; 1 the run or a check failed (the results written so far are kept, and
//! `summary.json` says why); 2 the command line is wrong (clap).

use crate::connections::{ConnectionsFile, Connections};
use crate::error::{Error, Result};
use crate::plot;
use crate::progress::{self, Progress};
use crate::results::{json_number, write_json, CsvWriter, LogHub};
use crate::stepping::{FirstInputs, Order, Schedule, SimOptions, Simulation, Terminated};
use crate::system::{parse_setting, split_named_path, System, VarRef};
use clap::{Args, Parser, Subcommand};
use fmi2::model_description::Causality;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Parser, Debug)]
#[command(name = "master", version, about = "FMI 2.0 Co-Simulation master: load FMUs, connect by name, step, record, plot")]
pub struct Cli {
    #[command(subcommand)]
    pub command: Option<Command>,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Simulate FMUs together at one fixed communication step.
    Run(RunArgs),
    /// Show an FMU's variables, capabilities and model structure.
    Info {
        fmu: PathBuf,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Check FMUs: load, instantiate, initialize, one step; and the connections between them.
    Validate(SystemArgs),
    /// Measure the master's per-step overhead with two `wide` FMUs chained (600 values exchanged per step).
    Bench {
        /// Steps to time.
        #[arg(long, default_value_t = 20_000)]
        steps: u64,
        /// The wide FMU (default target/fmu/wide.fmu, built if missing).
        #[arg(long)]
        wide: Option<PathBuf>,
    },
}

/// Which FMUs and how they are connected.
#[derive(Args, Debug, Clone, Default)]
pub struct SystemArgs {
    /// FMUs, as PATH or NAME=PATH (NAME is the instance name); stepped in this order.
    pub fmus: Vec<String>,
    /// The plant FMU (instance `plant`, stepped first).
    #[arg(long)]
    pub plant: Option<PathBuf>,
    /// The controller FMU (instance `controller`).
    #[arg(long)]
    pub controller: Option<PathBuf>,
    /// Connections: a JSON file, or an SSP SystemStructure.ssd (which may also name the FMUs). Default:
    /// equal names, output to input.
    #[arg(long)]
    pub connections: Option<PathBuf>,
    /// A start value, NAME=VALUE; NAME is INSTANCE.VARIABLE (e.g. plant.k=400) or a variable name only
    /// one FMU has. Repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
}

#[derive(Args, Debug, Clone)]
pub struct RunArgs {
    #[command(flatten)]
    pub system: SystemArgs,
    /// Communication step (s). Default: the smallest DefaultExperiment stepSize of the FMUs, else 1 ms.
    #[arg(long)]
    pub step: Option<f64>,
    /// Start time (s). Default: the first FMU's DefaultExperiment, else 0.
    #[arg(long)]
    pub start: Option<f64>,
    /// Stop time (s). Default: the first DefaultExperiment stopTime, else start + 1.
    #[arg(long)]
    pub stop: Option<f64>,
    /// Tolerance passed to fmi2SetupExperiment.
    #[arg(long)]
    pub tolerance: Option<f64>,
    /// Stepping order.
    #[arg(long, value_enum, default_value_t = Order::Jacobi)]
    pub order: Order,
    /// The inputs during the first step: the outputs at t0 (default), or zero (0, false, "") as
    /// fmpy.ssp.simulate_ssp passes them, to reproduce its results.
    #[arg(long, value_enum, default_value_t = FirstInputs::Outputs)]
    pub first_step_inputs: FirstInputs,
    /// Set every connected input at every step. By default an input is set only when its value changed
    /// since it was last set (the FMU keeps it, FMI 2.0 §4.2.1); this is for FMUs that wrongly expect their
    /// inputs every step.
    #[arg(long)]
    pub set_all_inputs: bool,
    /// Output folder (results.csv, summary.json, fmu.log, *.svg). Default results/<experiment> or results/run.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// The paper's experiment: exp1 (local_update = false) or exp2 (local_update = true); sets the
    /// controller's `local_update` and names the output folder.
    #[arg(long)]
    pub experiment: Option<String>,
    /// Variables to record, INSTANCE.VARIABLE, `*` and `?` as wildcards (default: every output). Repeatable.
    #[arg(long, value_name = "PATTERN")]
    pub record: Vec<String>,
    /// Record every N-th communication point (the first and last always).
    #[arg(long, default_value_t = 1)]
    pub record_every: u64,
    /// Flush the CSV every N rows (and always when the run ends).
    #[arg(long, default_value_t = 1)]
    pub flush_every: u64,
    /// No SVG figures.
    #[arg(long)]
    pub no_plots: bool,
    /// At most this many figures.
    #[arg(long, default_value_t = 12)]
    pub max_plots: usize,
    /// Switch the FMUs' debug logging on (loggingOn = true).
    #[arg(long)]
    pub debug_logging: bool,
    /// No progress bar, and no OK-status FMU messages on stderr.
    #[arg(long, short)]
    pub quiet: bool,
}

impl RunArgs {
    /// Options for a run of already chosen FMUs, as the demo and tests use them.
    pub fn new(system: SystemArgs, out: PathBuf) -> RunArgs {
        RunArgs {
            system,
            step: None,
            start: None,
            stop: None,
            tolerance: None,
            order: Order::Jacobi,
            first_step_inputs: FirstInputs::Outputs,
            set_all_inputs: false,
            out: Some(out),
            experiment: None,
            record: Vec::new(),
            record_every: 1,
            flush_every: 1,
            no_plots: false,
            max_plots: 12,
            debug_logging: false,
            quiet: true,
        }
    }
}

/// Runs the parsed command line; the exit code.
pub fn main_with(cli: Cli) -> i32 {
    let outcome = match cli.command {
        None => crate::demo::run_default(),
        Some(Command::Run(args)) => run(&args).map(|_| ()),
        Some(Command::Info { fmu, json }) => crate::info::info(&fmu, json),
        Some(Command::Validate(args)) => crate::info::validate(&args),
        Some(Command::Bench { steps, wide }) => crate::bench::run(steps, wide.as_deref()),
    };
    match outcome {
        Ok(()) => 0,
        Err(e) => {
            eprintln!("master: error: {e}");
            1
        }
    }
}

/// Loads the FMUs named by the arguments (and by an `.ssd`), and reads the connections file.
pub fn load_system(args: &SystemArgs) -> Result<(System, Option<ConnectionsFile>, Vec<String>)> {
    let mut system = System::default();
    let mut notes = Vec::new();
    if let Some(p) = &args.plant {
        system.add(Some(cell_interface::names::PLANT), p)?;
    }
    if let Some(p) = &args.controller {
        system.add(Some(cell_interface::names::CONTROLLER), p)?;
    }
    for arg in &args.fmus {
        let (name, path) = split_named_path(arg);
        system.add(name, &path)?;
    }
    let file = match &args.connections {
        None => None,
        Some(path) if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("ssd")) => {
            let ssd = crate::ssp::read(path)?;
            notes.extend(ssd.warnings.iter().map(|w| format!("{}: {w}", path.display())));
            if system.components.is_empty() {
                for c in &ssd.components {
                    system.add(Some(&c.name), &c.source)?;
                }
            } else {
                for c in &ssd.components {
                    if system.index(&c.name).is_none() {
                        return Err(Error::config(format!(
                            "{}: component `{}` is not among the FMUs given ({}); name them NAME=PATH, or give no FMU to use the .ssd's",
                            path.display(),
                            c.name,
                            system.names().join(", ")
                        )));
                    }
                }
            }
            Some(ssd.connections)
        }
        Some(path) => Some(crate::connections::read_json(path)?),
    };
    if system.components.is_empty() {
        return Err(Error::config("no FMU given: name FMUs (PATH or NAME=PATH), --plant/--controller, or an .ssd with --connections"));
    }
    Ok((system, file, notes))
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

/// The recorded variables: every output, or those matching the patterns.
pub fn recorded(system: &System, patterns: &[String]) -> Result<Vec<VarRef>> {
    let mut out = Vec::new();
    for (ci, c) in system.components.iter().enumerate() {
        for (vi, v) in c.variables().iter().enumerate() {
            let r = VarRef { component: ci, variable: vi };
            let q = system.qualified(r);
            let take = if patterns.is_empty() { v.causality == Causality::Output } else { patterns.iter().any(|p| glob(p, &q)) };
            if take {
                out.push(r);
            }
        }
    }
    for p in patterns {
        if !system.components.iter().enumerate().any(|(ci, c)| (0..c.variables().len()).any(|vi| glob(p, &system.qualified(VarRef { component: ci, variable: vi })))) {
            if p.contains(['*', '?']) {
                return Err(Error::config(format!("--record {p}: matches no variable")));
            }
            system.resolve(p, false).map_err(|e| Error::config(format!("--record {p}: {e}")))?;
        }
    }
    Ok(out)
}

/// What a finished (or failed) run reports.
#[derive(Debug)]
pub struct RunReport {
    pub out: PathBuf,
    pub steps_done: u64,
    pub rows: u64,
    pub final_time: f64,
    pub wall: f64,
    pub terminated: Option<Terminated>,
}

fn default_experiment(system: &System, args: &RunArgs) -> (f64, f64, f64) {
    let des: Vec<_> = system.components.iter().filter_map(|c| c.fmu.model_description().default_experiment.clone()).collect();
    let start = args.start.or_else(|| des.iter().find_map(|d| d.start_time)).unwrap_or(0.0);
    let stop = args.stop.or_else(|| des.iter().find_map(|d| d.stop_time)).unwrap_or(start + 1.0);
    let step = args.step.unwrap_or_else(|| des.iter().filter_map(|d| d.step_size).fold(f64::INFINITY, f64::min));
    let step = if step.is_finite() { step } else { 1e-3 };
    (start, stop, step)
}

/// `master run`: everything, writing into the output folder; on failure the folder still holds the rows
/// written, the log and a summary with the error.
pub fn run(args: &RunArgs) -> Result<RunReport> {
    let out = args.out.clone().unwrap_or_else(|| PathBuf::from("results").join(args.experiment.as_deref().unwrap_or("run")));
    std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
    let started = Instant::now();
    let mut summary = serde_json::json!({ "status": "failed", "out": out.display().to_string() });
    let result = run_inner(args, &out, &mut summary, started);
    if let serde_json::Value::Object(m) = &mut summary {
        m.insert("wall_time_s".into(), json_number(started.elapsed().as_secs_f64()));
        match &result {
            Ok(r) => {
                m.insert("status".into(), (if r.terminated.is_some() { "terminated" } else { "completed" }).into());
            }
            Err(e) => {
                m.insert("status".into(), "failed".into());
                m.insert("error".into(), e.to_string().into());
            }
        }
    }
    let written = write_json(&out.join("summary.json"), &summary);
    let report = result?;
    written?;
    Ok(report)
}

fn run_inner(args: &RunArgs, out: &Path, summary: &mut serde_json::Value, started: Instant) -> Result<RunReport> {
    let put = |summary: &mut serde_json::Value, k: &str, v: serde_json::Value| {
        if let serde_json::Value::Object(m) = summary {
            m.insert(k.to_owned(), v);
        }
    };
    let logs = LogHub::new(Some(&out.join("fmu.log")), args.quiet)?;
    let (system, file, notes) = load_system(&args.system)?;
    for n in &notes {
        eprintln!("master: warning: {n}");
    }
    put(
        summary,
        "fmus",
        system
            .components
            .iter()
            .map(|c| {
                let md = c.fmu.model_description();
                serde_json::json!({"instance": c.name, "model": md.model_name, "guid": md.guid, "path": c.fmu.path().display().to_string(),
                    "generation_tool": md.generation_tool})
            })
            .collect(),
    );
    let connections = Connections::build(&system, file.as_ref())?;
    eprintln!("master: {}", connections.report(&system));
    put(
        summary,
        "connections",
        serde_json::json!({
            "count": connections.connections.len(),
            "unconnected_inputs": connections.unconnected_inputs.iter().map(|r| system.qualified(*r)).collect::<Vec<_>>(),
            "warnings": connections.warnings,
        }),
    );
    let mut settings = Vec::new();
    for s in &args.system.set {
        settings.push(parse_setting(&system, s)?);
    }
    if let Some(exp) = &args.experiment {
        let local_update = match exp.as_str() {
            "exp1" => false,
            "exp2" => true,
            other => return Err(Error::config(format!("--experiment {other}: known experiments are exp1 and exp2"))),
        };
        let ci = system.index(cell_interface::names::CONTROLLER).ok_or_else(|| Error::config(format!("--experiment {exp} needs --controller")))?;
        let r = system.find_in(ci, cell_interface::names::LOCAL_UPDATE).map_err(|e| Error::config(format!("--experiment {exp}: {e}")))?;
        settings.push(crate::system::Setting { target: r, value: crate::system::Value::Boolean(local_update) });
    }
    let (start, stop, step) = default_experiment(&system, args);
    let schedule = Schedule::new(start, stop, step)?;
    put(
        summary,
        "experiment",
        serde_json::json!({"start": start, "stop": stop, "step": step, "steps": schedule.steps, "order": args.order,
            "first_step_inputs": args.first_step_inputs, "set_all_inputs": args.set_all_inputs, "tolerance": args.tolerance,
            "record_every": args.record_every, "experiment": args.experiment, "settings": args.system.set}),
    );
    eprintln!(
        "master: {} from t = {start} to {stop} s, step {step} s ({} steps), {:?} order{}{}",
        system.names().join(" + "),
        schedule.steps,
        args.order,
        if args.first_step_inputs == FirstInputs::Zero { ", zero inputs in the first step" } else { "" },
        if args.set_all_inputs { ", every input set every step" } else { "" }
    );
    let record = recorded(&system, &args.record)?;
    let options = SimOptions {
        schedule,
        tolerance: args.tolerance,
        order: args.order,
        first_inputs: args.first_step_inputs,
        set_all_inputs: args.set_all_inputs,
        debug_logging: args.debug_logging,
    };
    let mut sim = Simulation::new(&system, &connections, &record, options, &logs)?;
    let names: Vec<String> = record.iter().map(|r| system.qualified(*r)).collect();
    let slots = record.iter().map(|r| sim.slot(*r).ok_or_else(|| Error::config("internal: a recorded variable has no slot"))).collect::<Result<Vec<_>>>()?;
    let mut csv = CsvWriter::create(&out.join("results.csv"), &names, slots.clone(), args.flush_every)?;
    let (figures, dropped) = if args.no_plots { (Vec::new(), 0) } else { plot::figures(&names, args.max_plots) };
    let mut samples = plot::Samples::new(figures.iter().flat_map(|f| f.columns.iter().copied()).collect());

    let show = progress::wanted(args.quiet);
    let mut bar = Progress::new(schedule.steps, start, stop, show);
    logs.set_bar(bar.bar.clone());

    let mut terminated = None;
    let loop_result: Result<()> = (|| {
        sim.initialize(&system, &settings)?;
        csv.write_row(sim.time(), &sim.bus)?;
        samples.offer(sim.time(), |c| slots.get(c).map_or(f64::NAN, |s| sim.bus.number(*s)));
        let every = args.record_every.max(1);
        while !sim.finished() {
            if let Some(t) = sim.step()? {
                terminated = Some(t);
                break;
            }
            let n = sim.steps_done;
            let t = sim.time();
            if n % every == 0 || sim.finished() {
                // The recorded variables that feed no input are read for rows only.
                sim.read_recorded()?;
                csv.write_row(t, &sim.bus)?;
                samples.offer(t, |c| slots.get(c).map_or(f64::NAN, |s| sim.bus.number(*s)));
            }
            bar.update(n, t);
        }
        Ok(())
    })();
    bar.finish();
    let flushed = csv.flush();
    let wall = started.elapsed().as_secs_f64();
    let final_time = sim.time();
    if let Some(t) = &terminated {
        eprintln!("master: FMU instance `{}` asked to terminate at t = {} s (fmi2Discard with fmi2Terminated); the run ends there", t.instance, t.time);
    }
    put(summary, "steps_done", sim.steps_done.into());
    let (offered, set) = sim.input_counts();
    put(summary, "input_values", serde_json::json!({"offered": offered, "set": set}));
    put(summary, "rows", csv.rows.into());
    put(summary, "final_time", json_number(final_time));
    let sim_wall = wall.max(1e-9);
    put(summary, "real_time_factor", json_number((final_time - start) / sim_wall));
    put(summary, "terminated_by", terminated.as_ref().map(|t| serde_json::json!({"instance": t.instance, "time": t.time})).unwrap_or_default());
    // `final` is the latest value read: for a variable feeding no input, the one in the last row.
    let mut variables = serde_json::Map::new();
    for (i, (name, slot)) in names.iter().zip(&slots).enumerate() {
        let (lo, hi) = csv.ranges.get(i).copied().unwrap_or((f64::NAN, f64::NAN));
        let last = if slot.kind == fmi2::model_description::BaseType::String {
            sim.bus.string.get(slot.index).cloned().map(serde_json::Value::from).unwrap_or_default()
        } else {
            json_number(sim.bus.number(*slot))
        };
        variables.insert(name.clone(), serde_json::json!({"final": last, "min": json_number(lo), "max": json_number(hi)}));
    }
    put(summary, "variables", serde_json::Value::Object(variables));
    let steps_done = sim.steps_done;
    // Free the instances (terminate the healthy ones) before writing the figures.
    drop(sim);
    put(summary, "fmu_messages", logs.counts());
    if !figures.is_empty() {
        match plot::render(out, &figures, &samples) {
            Ok(files) => {
                let mut list: Vec<serde_json::Value> = files.iter().map(|p| p.display().to_string().into()).collect();
                if dropped > 0 {
                    list.push(format!("{dropped} more figure(s) not drawn (--max-plots)").into());
                }
                put(summary, "plots", list.into());
            }
            Err(e) => eprintln!("master: warning: {e}"),
        }
    }
    loop_result?;
    flushed?;
    eprintln!(
        "master: {steps_done} steps to t = {final_time} s in {wall:.3} s (real-time factor {:.1}); results in {}",
        (final_time - start) / sim_wall,
        out.display()
    );
    Ok(RunReport { out: out.to_owned(), steps_done, rows: csv.rows, final_time, wall, terminated })
}
