//! `cargo run -p xtask -- <command>`: build and pack the FMUs, regenerate `modelDescription/`.

use clap::{Parser, Subcommand};
use xtask::{FmuCrate, FMUS};

#[derive(Parser)]
#[command(about = "Project tasks for the meat-cutting cell workspace")]
struct Cli {
    #[command(subcommand)]
    command: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Build the FMU crates in release mode and write target/fmu/<id>.fmu (all FMUs if none named).
    Pack { ids: Vec<String> },
    /// Build the FMU crates and write their generated modelDescription.xml to modelDescription/<id>.xml.
    Descriptions { ids: Vec<String> },
}

fn select(ids: &[String]) -> Result<Vec<&'static FmuCrate>, String> {
    if ids.is_empty() {
        return Ok(FMUS.iter().collect());
    }
    ids.iter().map(|id| xtask::find(id)).collect()
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Cmd::Pack { ids } => {
            let fmus = select(&ids)?;
            xtask::build(&fmus)?;
            for f in fmus {
                println!("packed {}", xtask::pack(f)?.display());
            }
        }
        Cmd::Descriptions { ids } => {
            let fmus = select(&ids)?;
            xtask::build(&fmus)?;
            for f in fmus {
                println!("wrote {}", xtask::write_description(f)?.display());
            }
        }
    }
    Ok(())
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("xtask: {e}");
        std::process::exit(1);
    }
}
