//! The paper's scenario (docs/design.md §3, §5, §6; paper §IV): experiments 1 and 2, five passages at a 1 ms
//! communication step, the metrics of docs/design.md §6 in `summary.json` under `"scenario"`, and the figures of
//! the paper's Figs. 7–9.
//!
//! A run goes through [`crate::run::run`] (the ordinary `master run`) with `--record` patterns that keep
//! `results.csv` to what the metrics and figures need (knife, target, guide, passage/phase, the puller's
//! wrench and joints, links intact, opening, and every link's true midpoint x, y and intact flag, apart from
//! the camera: docs/design.md §2.8); the metrics
//! and figures are then computed from that file ([`metrics`], [`figures`]), so the stepping loop is the
//! ordinary one and allocates nothing per step. The plant runs with its parameters as a user gets them, so an
//! experiment is the same run as `master run --experiment expN` with the same `--record`.
//!
//! The stop time is the controller's sequence duration, read from the start values of its `duration.*`
//! and `passages` parameters in its model description, plus [`STOP_MARGIN`].

pub mod figures;
pub mod geometry;
pub mod metrics;
pub mod summary;

use crate::args::{RunArgs, SystemArgs};
use crate::error::{Error, Result};
use crate::run::{run, Stop};
use cell_interface::names;
use fmi2::model_description::{ModelDescription, VariableKind};
use serde::Serialize;
use std::path::{Path, PathBuf};
use summary::{MetricsSummary, ScenarioSummary, WithScenario};

/// Seconds simulated after the controller's last phase ends (B slides into the puller's dead zone).
pub const STOP_MARGIN: f64 = 1.0;

/// What is recorded (patterns of `--record`): knife, target, guide, passage/phase, the controller's plan
/// feasibility, the puller's wrench and joints, links intact, opening, the meat's energy, and every link's true
/// midpoint x, y and intact flag; and what the replay needs ([`crate::replay::record`]).
pub fn record() -> Vec<String> {
    use cell_interface::names::{self, Joint, Robot, CONTROLLER, PLANT};
    let plant = names::KNIFE
        .into_iter()
        .map(str::to_owned)
        .chain([names::every_wrench(), names::every_joint(Robot::Puller, Joint::Q)])
        .chain([names::LINKS_INTACT, names::OPENING, names::MEAT_ENERGY].map(str::to_owned))
        .chain(["x", "y", names::INTACT].map(names::every_truth_link));
    let controller = names::TARGET.into_iter().chain(names::GUIDE).chain([
        names::GUIDE_DY,
        names::PASSAGE,
        names::PHASE,
        names::PLAN_FEASIBLE,
    ]);
    let ours = plant.map(|n| format!("{PLANT}.{n}")).chain(controller.map(|n| format!("{CONTROLLER}.{n}")));
    ours.chain(crate::replay::record()).collect()
}

/// One experiment of the paper.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub plant: PathBuf,
    pub controller: PathBuf,
    /// `exp1` (guide line fitted at each passage's start) or `exp2` (local updates).
    pub experiment: String,
    pub out: PathBuf,
    /// The controller's `passages` (1..5); `None` keeps its default.
    pub passages: Option<u32>,
    /// Communication step (s).
    pub step: f64,
    /// Record every N-th communication point.
    pub record_every: u64,
    /// Extra `--set NAME=VALUE`.
    pub set: Vec<String>,
    pub quiet: bool,
}

impl Scenario {
    pub fn new(plant: PathBuf, controller: PathBuf, experiment: &str, out: PathBuf) -> Scenario {
        Scenario {
            plant,
            controller,
            experiment: experiment.to_owned(),
            out,
            passages: None,
            step: 1e-3,
            record_every: 10,
            set: Vec::new(),
            quiet: true,
        }
    }
}

/// The timing of the controller's sequence (s), from its model description.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Sequence {
    #[serde(rename = "move")]
    pub t_move: f64,
    #[serde(rename = "descend")]
    pub t_descend: f64,
    #[serde(rename = "cut")]
    pub t_cut: f64,
    #[serde(rename = "rise")]
    pub t_rise: f64,
    #[serde(rename = "return")]
    pub t_return: f64,
    pub passages: u32,
}

impl Sequence {
    pub fn passage_duration(&self) -> f64 {
        self.t_move + self.t_descend + self.t_cut + self.t_rise + self.t_return
    }

    pub fn duration(&self) -> f64 {
        self.passages as f64 * self.passage_duration()
    }

    /// Reads the start values of `duration.{move,descend,cut,rise,return}` and `passages`.
    pub fn from_model_description(md: &ModelDescription) -> Result<Sequence> {
        let real = |name: &str| -> Result<f64> {
            match md.variable(name).map(|v| &v.kind) {
                Some(VariableKind::Real { start: Some(s), .. }) => Ok(*s),
                _ => Err(Error::config(format!(
                    "controller {}: no Real parameter `{name}` with a start value",
                    md.model_name
                ))),
            }
        };
        let passages = match md.variable(names::PASSAGES).map(|v| &v.kind) {
            Some(VariableKind::Integer { start: Some(s), .. }) if *s > 0 => *s as u32,
            _ => {
                return Err(Error::config(format!(
                    "controller {}: no Integer parameter `passages` with a start value",
                    md.model_name
                )))
            }
        };
        Ok(Sequence {
            t_move: real(names::DURATIONS[0])?,
            t_descend: real(names::DURATIONS[1])?,
            t_cut: real(names::DURATIONS[2])?,
            t_rise: real(names::DURATIONS[3])?,
            t_return: real(names::DURATIONS[4])?,
            passages,
        })
    }

    /// The sequence with the `--set NAME=VALUE` settings of its parameters applied (`controller.passages=3`,
    /// `duration.cut=5`, …; other settings are the run's business).
    pub fn with_settings(mut self, settings: &[String]) -> Result<Sequence> {
        let prefix = format!("{}.", names::CONTROLLER);
        for text in settings {
            let Some((name, value)) = text.split_once('=') else { continue };
            let name = name.strip_prefix(&prefix).unwrap_or(name);
            let bad = || Error::config(format!("--set `{text}`: `{value}` is not a valid value of `{name}`"));
            let value = value.trim();
            if name == names::PASSAGES {
                self.passages = value.parse().ok().filter(|p| *p > 0).ok_or_else(bad)?;
            } else if let Some(i) = names::DURATIONS.iter().position(|d| *d == name) {
                let t: f64 = value.parse().map_err(|_| bad())?;
                let slot =
                    [&mut self.t_move, &mut self.t_descend, &mut self.t_cut, &mut self.t_rise, &mut self.t_return];
                if let Some(d) = slot.into_iter().nth(i) {
                    *d = t;
                }
            }
        }
        Ok(self)
    }

    pub fn read(controller: &Path) -> Result<Sequence> {
        let fmu =
            fmi2::import::Fmu::load(controller).map_err(|e| Error::config(format!("{}: {e}", controller.display())))?;
        Sequence::from_model_description(fmu.model_description())
    }
}

/// A finished experiment: its metrics, what its summary says of them, and where they are.
#[derive(Debug)]
pub struct Outcome {
    pub out: PathBuf,
    pub metrics: metrics::Metrics,
    pub summary: ScenarioSummary,
}

/// Runs one experiment, then computes its metrics and figures, and adds `"scenario"` to its summary. After a
/// SIGINT or SIGTERM it does not start, or (stopped by one) keeps the run's results without metrics or figures:
/// those of a part of the sequence would not be the paper's.
pub fn run_experiment(s: &Scenario) -> Result<Outcome> {
    if let Some(signal) = crate::interrupt::requested() {
        eprintln!("master: {}: not started ({signal})", s.experiment);
        return Err(Error::Interrupted(signal));
    }
    let mut set: Vec<String> =
        s.passages.iter().map(|p| format!("{}.{}={p}", names::CONTROLLER, names::PASSAGES)).collect();
    set.extend(s.set.iter().cloned());
    let seq = Sequence::read(&s.controller)?.with_settings(&set)?;
    let system =
        SystemArgs { plant: Some(s.plant.clone()), controller: Some(s.controller.clone()), set, ..Default::default() };
    let mut args = RunArgs::new(system, s.out.clone());
    args.experiment = Some(s.experiment.clone());
    args.stop = Some(seq.duration() + STOP_MARGIN);
    args.step = Some(s.step);
    args.record = record();
    args.record_every = s.record_every;
    args.flush_every = 100;
    args.no_plots = true;
    args.replay = true;
    args.quiet = s.quiet;
    run_and_judge(&args, &s.experiment, seq, true)
}

/// `master run --experiment expN …` (docs/design.md §5.6): the run as asked, every option and `--set` kept,
/// with the columns the metrics need added to a `--record` list and, without `--stop`, the sequence's duration
/// (its parameters' `--set` values applied) plus [`STOP_MARGIN`]; then the scenario's metrics and figures, as
/// the no-argument run writes them (the figures not with `--no-plots`). A run that fails writes its summary with
/// the status and error, as any run.
pub fn run_cli(args: &RunArgs) -> Result<Outcome> {
    let experiment = args.experiment.clone().unwrap_or_default();
    let controller = args
        .system
        .controller
        .clone()
        .ok_or_else(|| Error::config(format!("--experiment {experiment} needs --controller")))?;
    let seq = Sequence::read(&controller)?.with_settings(&args.system.set)?;
    let mut args = args.clone();
    args.stop = args.stop.or(Some(seq.duration() + STOP_MARGIN));
    if !args.record.is_empty() {
        args.record.extend(record());
    }
    let figures = !args.no_plots;
    run_and_judge(&args, &experiment, seq, figures)
}

/// Runs `args`, then computes the metrics (and with `figures` the figures) of the experiment from its
/// `results.csv` and adds `"scenario"` to its summary. Stopped by a signal, it keeps the run's results without
/// them.
fn run_and_judge(args: &RunArgs, experiment: &str, seq: Sequence, figures: bool) -> Result<Outcome> {
    let report = run(args)?;
    if let Some(Stop::Interrupted(signal)) = report.stopped {
        return Err(Error::Interrupted(signal));
    }
    let out = report.out.clone();
    let csv = out.join("results.csv");
    let data = metrics::Data::read(&csv, geometry::MeatGeometry::of(report.meat.as_ref()))?;
    let m = metrics::compute(&data, &seq, report.wall, report.final_time);
    let files = if figures { figures::experiment(&out, experiment, &data, &m)? } else { Vec::new() };
    let summary = ScenarioSummary {
        metrics: MetricsSummary::from(&m),
        experiment: experiment.to_owned(),
        stop: args.stop.unwrap_or(report.final_time),
        sequence: seq,
        figures: files.iter().map(|p| p.display().to_string()).collect(),
        csv_bytes: std::fs::metadata(&csv).map(|m| m.len()).unwrap_or(0),
    };
    crate::summary::write(&out.join("summary.json"), &WithScenario { run: &report.summary, scenario: &summary })?;
    Ok(Outcome { out, metrics: m, summary })
}

/// Both experiments into `root/exp1`, `root/exp2`, and the comparison figure `root/comparison.svg`.
///
/// With two or more cores the two experiments run at the same time, one thread each (the FMUs'
/// instances share nothing, and each run loads its own copy of the libraries); their progress bars are
/// then off, as two would garble one terminal.
pub fn run_paper(plant: &Path, controller: &Path, root: &Path, quiet: bool) -> Result<Vec<Outcome>> {
    let parallel = std::thread::available_parallelism().map_or(1, |n| n.get()) >= 2;
    let scenario = |exp: &str| {
        let mut s = Scenario::new(plant.to_owned(), controller.to_owned(), exp, root.join(exp));
        s.quiet = quiet || parallel;
        s
    };
    let (s1, s2) = (scenario("exp1"), scenario("exp2"));
    let (r1, r2) = if parallel {
        std::thread::scope(|sc| {
            let h = sc.spawn(|| run_experiment(&s2));
            let r1 = run_experiment(&s1);
            let r2 = h.join().unwrap_or_else(|_| Err(Error::config("internal: the exp2 thread panicked")));
            (r1, r2)
        })
    } else {
        (run_experiment(&s1), run_experiment(&s2))
    };
    let mut outcomes = Vec::new();
    for (exp, r) in [("exp1", r1), ("exp2", r2)] {
        let o = r?;
        eprintln!("master: {exp}: {}", o.metrics.one_line());
        outcomes.push(o);
    }
    let files = figures::comparison(root, &outcomes)?;
    let table = metrics::markdown_table(
        &outcomes.iter().map(|o| (o.summary.experiment.clone(), &o.metrics)).collect::<Vec<_>>(),
    );
    let path = root.join("metrics.md");
    std::fs::write(&path, &table).map_err(|e| Error::io(&path, e))?;
    eprintln!(
        "master: comparison: {} and {}",
        files.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", "),
        path.display()
    );
    eprintln!("{table}");
    Ok(outcomes)
}
