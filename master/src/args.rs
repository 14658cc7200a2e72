//! The options of a run, as the command line gives them and as the demo, the scenario and the tests build
//! them, and [`load_system`], which loads the FMUs they name.

use crate::connections::ConnectionsFile;
use crate::error::{Error, Result};
use crate::stepping::{FirstInputs, Order};
use crate::system::{split_named_path, System};
use clap::Args;
use std::path::PathBuf;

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
    /// controller's `local_update`, names the output folder, runs the sequence's duration unless --stop is
    /// given, and writes the scenario's metrics into summary.json under "scenario".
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
        return Err(Error::config(
            "no FMU given: name FMUs (PATH or NAME=PATH), --plant/--controller, or an .ssd with --connections",
        ));
    }
    Ok((system, file, notes))
}
