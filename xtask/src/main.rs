//! `cargo run -p xtask -- <command>`: build and pack the FMUs, regenerate `modelDescription/` and
//! `ssp/cell.ssd`.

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
    /// Build the FMU crates in release mode (dev under FMU_PROFILE=dev) and write target/fmu/<id>.fmu (all
    /// FMUs if none named).
    Pack {
        ids: Vec<String>,
        /// Pack only the FMUs whose archive does not hold the library just built.
        #[arg(long)]
        if_stale: bool,
    },
    /// Build the FMU crates and write their generated modelDescription.xml to modelDescription/<id>.xml.
    Descriptions { ids: Vec<String> },
    /// Write ssp/cell.ssd (SSP 1.0 SystemStructure.ssd of plant + controller, connected by equal names) from
    /// modelDescription/plant.xml and modelDescription/controller.xml.
    Ssp,
}

fn select(ids: &[String]) -> Result<Vec<&'static FmuCrate>, String> {
    if ids.is_empty() {
        return Ok(FMUS.iter().collect());
    }
    ids.iter().map(|id| xtask::find(id)).collect()
}

fn run(cli: Cli) -> Result<(), String> {
    match cli.command {
        Cmd::Pack { ids, if_stale } => {
            let fmus = select(&ids)?;
            xtask::build(&fmus)?;
            for f in fmus {
                if if_stale {
                    let (path, packed) = xtask::pack_if_stale(f)?;
                    println!("{} {}", if packed { "packed" } else { "up to date:" }, path.display());
                } else {
                    println!("packed {}", xtask::pack(f)?.display());
                }
            }
        }
        Cmd::Descriptions { ids } => {
            let fmus = select(&ids)?;
            xtask::build(&fmus)?;
            for f in fmus {
                println!("wrote {}", xtask::write_description(f)?.display());
            }
        }
        Cmd::Ssp => println!("wrote {}", xtask::ssp::write_cell()?.display()),
    }
    Ok(())
}

fn main() {
    if let Err(e) = run(Cli::parse()) {
        eprintln!("xtask: {e}");
        std::process::exit(1);
    }
}
