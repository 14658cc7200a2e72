//! Offline modal reduction of the meat (docs/design.md §2): writes the modal file the plant ships.
//!
//! `cargo run --release -p meat --bin reduce -- --out meat.modes [--nx 12 --ny 6 --nz 10]
//! [--modes-a 60 --modes-b 60] [--no-corrections] [--friction-stride 2]`

use std::process::ExitCode;

use meat::pipeline::{ReduceParams, Reduction};

fn parse() -> Result<(std::path::PathBuf, ReduceParams), String> {
    let mut p = ReduceParams::default();
    let mut out = None;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut num = |name: &str| -> Result<usize, String> {
            args.next().and_then(|v| v.parse().ok()).ok_or(format!("{name} needs a positive integer"))
        };
        match a.as_str() {
            "--out" => out = args.next().map(std::path::PathBuf::from),
            "--nx" => p.resolution.nx = num("--nx")?,
            "--ny" => p.resolution.ny = num("--ny")?,
            "--nz" => p.resolution.nz = num("--nz")?,
            "--modes-a" => p.modes_a = num("--modes-a")?,
            "--modes-b" => p.modes_b = num("--modes-b")?,
            "--friction-stride" => p.friction_stride = num("--friction-stride")?,
            "--no-corrections" => p.grasp_corrections = false,
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok((out.ok_or("--out <file> is required")?, p))
}

fn main() -> ExitCode {
    let (out, params) = match parse() {
        Ok(x) => x,
        Err(e) => {
            eprintln!("reduce: {e}");
            return ExitCode::FAILURE;
        }
    };
    let t = std::time::Instant::now();
    let run = || -> Result<meat::modal_file::ModalData, meat::error::MeatError> {
        let red = Reduction::new(params)?;
        let (ma, mb) = red.modes(params.modes_a, params.modes_b, params.grasp_corrections)?;
        Ok(red.modal_data(&ma, &mb))
    };
    match run() {
        Ok(data) => {
            if let Err(e) = data.write(&out) {
                eprintln!("reduce: cannot write {}: {e}", out.display());
                return ExitCode::FAILURE;
            }
            let hz =
                |w: &[f64]| w.iter().map(|w| format!("{:.2}", w / std::f64::consts::TAU)).collect::<Vec<_>>().join(" ");
            println!("A: {:.3} kg, {} modes, f (Hz): {}", data.a.mass, data.a.omega.len(), hz(&data.a.omega));
            println!("B: {:.3} kg, {} modes, f (Hz): {}", data.b.mass, data.b.omega.len(), hz(&data.b.omega));
            println!(
                "{} links, {} grasp nodes, {} friction points",
                data.links.len(),
                data.grasp_nodes.len(),
                data.table_nodes.len()
            );
            println!("wrote {} in {:.2} s", out.display(), t.elapsed().as_secs_f64());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("reduce: {e}");
            ExitCode::FAILURE
        }
    }
}
