//! The command line. `master run …` simulates; `master info FMU` describes an FMU; `master validate`
//! checks FMUs (and their connections) without a full run; `master bench` measures the per-step overhead;
//! `master replay DIR` writes the replay of a run written earlier;
//! `master` alone runs the default experiments ([`crate::demo`]).
//!
//! Exit codes: 0 success; 1 the run or a check failed (the results written so far are kept, and
//! `summary.json` says why); 2 the command line is wrong (clap); 130 or 143 a run (`master run`, or `master`
//! alone) was interrupted by SIGINT or SIGTERM ([`crate::interrupt`]; its results so far are kept).

use crate::args::{RunArgs, SystemArgs};
use crate::error::Error;
use crate::interrupt::{self, Signal};
use clap::{Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "master",
    version,
    about = "FMI 2.0 Co-Simulation master: load FMUs, connect by name, step, record, plot"
)]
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
    /// Write replay.glb and replay.html (docs/replay.md) into a results directory from its results.csv.
    Replay {
        /// The run's results directory.
        dir: PathBuf,
        /// The plant FMU whose modal file draws the meat (default: the one the directory's summary.json names).
        #[arg(long)]
        plant: Option<PathBuf>,
        /// The plant's modal file, as its `meat_file` parameter takes it (default: the run's setting, else the
        /// FMU's own).
        #[arg(long)]
        meat_file: Option<String>,
    },
}

/// Runs the parsed command line; the exit code.
pub fn main_with(cli: Cli) -> i32 {
    if matches!(cli.command, None | Some(Command::Run(_))) {
        if let Err(e) = interrupt::install() {
            eprintln!("master: warning: cannot handle SIGINT and SIGTERM ({e}): an interrupted run loses its summary");
        }
    }
    let outcome = match cli.command {
        None => crate::demo::run_default(),
        Some(Command::Run(args)) if args.experiment.is_some() => crate::scenario::run_cli(&args).map(|_| ()),
        Some(Command::Run(args)) => crate::run::run(&args).map(|_| ()),
        Some(Command::Info { fmu, json }) => crate::info::info(&fmu, json),
        Some(Command::Validate(args)) => crate::info::validate(&args),
        Some(Command::Bench { steps, wide }) => crate::bench::run(steps, wide.as_deref()),
        Some(Command::Replay { dir, plant, meat_file }) => {
            crate::replay::later::write(&dir, plant.as_deref(), meat_file.as_deref())
                .map(|w| eprintln!("master: replay: {w}"))
        }
    };
    let code = match outcome {
        Ok(()) => 0,
        Err(e @ Error::Interrupted(_)) => {
            eprintln!("master: {e}");
            1
        }
        Err(e) => {
            eprintln!("master: error: {e}");
            1
        }
    };
    // After a signal the master exits as one the signal killed (also if it came after the stepping), so a
    // calling script stops too.
    interrupt::requested().map_or(code, Signal::exit_code)
}
