//! `summary.json`: what a run did. These types are its schema: each field is one key, written in this
//! order; a key whose part of the run was not reached (a run that failed while loading has no `fmus`) is
//! left out. Numbers that are NaN or infinite are written as `null` (JSON has neither).

use crate::error::{Error, Result};
use crate::interrupt::Signal;
use crate::stepping::{FirstInputs, Order, Terminated};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::Path;

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Status {
    /// Every step taken.
    Completed,
    /// An FMU asked to end the run (fmi2Discard with fmi2Terminated); see `terminated_by`.
    Terminated,
    /// SIGINT or SIGTERM ended the run between two steps; see `interrupted_by`, and `final_time` for the
    /// time reached (the last row of results.csv).
    Interrupted,
    /// An error ended the run; see `error`.
    Failed,
}

/// The whole file.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub status: Status,
    /// The error that ended a failed run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// The output folder.
    pub out: String,
    /// Wall-clock time of the whole run, loading and figures included (s).
    pub wall_time_s: f64,
    /// The FMUs in stepping order.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub fmus: Option<Vec<FmuSummary>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub connections: Option<ConnectionsSummary>,
    /// The time grid and the options of the run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub experiment: Option<ExperimentSummary>,
    /// Present once the FMUs were instantiated: what the stepping did, also when it failed.
    #[serde(flatten)]
    pub outcome: Option<Outcome>,
}

/// One FMU of the run.
#[derive(Debug, Clone, Serialize)]
pub struct FmuSummary {
    /// Its instance name (`INSTANCE.VARIABLE` everywhere).
    pub instance: String,
    /// `modelName` of its model description.
    pub model: String,
    pub guid: String,
    /// The `.fmu` file.
    pub path: String,
    pub generation_tool: Option<String>,
}

/// The connections' report.
#[derive(Debug, Clone, Serialize)]
pub struct ConnectionsSummary {
    pub count: usize,
    /// Inputs nobody feeds, `INSTANCE.VARIABLE` (they keep their start values).
    pub unconnected_inputs: Vec<String>,
    /// Unit mismatches and the like.
    pub warnings: Vec<String>,
}

/// The time grid and the options of the run.
#[derive(Debug, Clone, Serialize)]
pub struct ExperimentSummary {
    /// Start time t0 (s).
    pub start: f64,
    /// Stop time (s).
    pub stop: f64,
    /// Communication step h (s).
    pub step: f64,
    /// Communication steps from start to stop.
    pub steps: u64,
    pub order: Order,
    pub first_step_inputs: FirstInputs,
    /// Whether every input was set every step (`--set-all-inputs`).
    pub set_all_inputs: bool,
    /// Passed to fmi2SetupExperiment.
    pub tolerance: Option<f64>,
    /// Every N-th communication point is a row.
    pub record_every: u64,
    /// `exp1` or `exp2` (`--experiment`).
    pub experiment: Option<String>,
    /// The `--set NAME=VALUE` arguments, as given.
    pub settings: Vec<String>,
}

/// What the stepping did.
#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    /// Communication steps taken.
    pub steps_done: u64,
    pub input_values: InputValues,
    /// Rows of results.csv (the one at t0 included).
    pub rows: u64,
    /// The last communication point reached (s).
    pub final_time: f64,
    /// Simulated time over the wall-clock time from the run's start to the end of the stepping.
    pub real_time_factor: f64,
    /// The FMU that asked to end the run, and when (null if none did).
    pub terminated_by: Option<Terminated>,
    /// The signal that ended the run, `SIGINT` or `SIGTERM` (null if none did).
    pub interrupted_by: Option<Signal>,
    /// Per recorded variable, `INSTANCE.VARIABLE`.
    pub variables: BTreeMap<String, VariableSummary>,
    pub fmu_messages: MessageCounts,
    /// The SVG figures drawn (and a note of those `--max-plots` left out); absent with `--no-plots`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plots: Option<Vec<String>>,
}

/// Input values offered to the FMUs and passed to `fmi2Set*` (an unchanged input is not set again).
#[derive(Debug, Clone, Copy, Serialize)]
pub struct InputValues {
    /// Connected inputs × steps.
    pub offered: u64,
    pub set: u64,
}

/// A recorded variable, in its own unit.
#[derive(Debug, Clone, Serialize)]
pub struct VariableSummary {
    /// The latest value read (for a variable feeding no input, the one in the last row).
    #[serde(rename = "final")]
    pub last: Value,
    /// Smallest and largest finite value over the rows (null for none, and for Strings).
    pub min: f64,
    pub max: f64,
}

/// A variable's value: a number (Booleans 0 or 1) or a String's text.
#[derive(Debug, Clone, Serialize)]
#[serde(untagged)]
pub enum Value {
    Number(f64),
    Text(String),
}

/// The FMUs' log messages per status.
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct MessageCounts {
    pub ok: u64,
    pub warning: u64,
    pub discard: u64,
    pub error: u64,
    pub fatal: u64,
    pub pending: u64,
}

impl From<[u64; 6]> for MessageCounts {
    /// From the counts in fmi2Status order.
    fn from([ok, warning, discard, error, fatal, pending]: [u64; 6]) -> MessageCounts {
        MessageCounts { ok, warning, discard, error, fatal, pending }
    }
}

impl Summary {
    /// A run into `out` that has not got anywhere yet.
    pub fn new(out: &Path) -> Summary {
        Summary {
            status: Status::Failed,
            error: None,
            out: out.display().to_string(),
            wall_time_s: 0.0,
            fmus: None,
            connections: None,
            experiment: None,
            outcome: None,
        }
    }
}

/// Writes `value` as pretty JSON to `path` (a summary, or one with more keys).
pub fn write(path: &Path, value: &impl Serialize) -> Result<()> {
    let text = serde_json::to_string_pretty(value)
        .map_err(|e| Error::config(format!("serializing {}: {e}", path.display())))?;
    std::fs::write(path, text + "\n").map_err(|e| Error::io(path, e))
}
