//! Offline modal reduction of the meat (docs/design.md §2): writes the modal file the plant loads, made
//! from a meat description (docs/meat-description.md; none = today's meat), which the file records.
//!
//! `cargo run --release -p meat --bin reduce -- [--config my.toml] --out my.modes [--nx 12 --ny 6 --nz 10]
//! [--modes-a 60 --modes-b 60] [--no-corrections] [--friction-stride 2]`
//!
//! The flags after `--config` override the file's `[mesh]`, `[modes]` and `[table]` fields; the file
//! records the description with the overrides applied.

use std::path::PathBuf;
use std::process::ExitCode;

use meat::MeatDescription;

/// The output file and the description with the flags' overrides.
fn parse() -> Result<(PathBuf, MeatDescription), String> {
    let mut args = std::env::args().skip(1);
    let mut overrides: Vec<(String, Option<String>)> = Vec::new();
    let (mut out, mut config) = (None, None);
    while let Some(a) = args.next() {
        match a.as_str() {
            "--out" => out = Some(args.next().map(PathBuf::from).ok_or("--out needs a file")?),
            "--config" => config = Some(args.next().map(PathBuf::from).ok_or("--config needs a file")?),
            "--no-corrections" => overrides.push((a, None)),
            _ => overrides.push((a, args.next())),
        }
    }
    let mut d = match &config {
        Some(path) => MeatDescription::read(path).map_err(|e| format!("{}: {e}", path.display()))?,
        None => MeatDescription::default(),
    };
    for (flag, value) in overrides {
        let num = || -> Result<usize, String> {
            value.as_deref().and_then(|v| v.parse().ok()).ok_or(format!("{flag} needs a non-negative integer"))
        };
        match flag.as_str() {
            "--nx" => d.mesh.nx = num()?,
            "--ny" => d.mesh.ny = num()?,
            "--nz" => d.mesh.nz = num()?,
            "--modes-a" => d.modes.a = num()?,
            "--modes-b" => d.modes.b = num()?,
            "--friction-stride" => d.table.friction_stride = num()?,
            "--no-corrections" => d.modes.grasp_corrections = false,
            other => return Err(format!("unknown argument {other}")),
        }
    }
    Ok((out.ok_or("--out <file> is required")?, d))
}

fn main() -> ExitCode {
    let (out, description) = match parse() {
        Ok(x) => x,
        Err(e) => {
            eprintln!("reduce: {e}");
            return ExitCode::FAILURE;
        }
    };
    let t = std::time::Instant::now();
    let data = match description.reduce() {
        Ok(data) => data,
        Err(e) => {
            eprintln!("reduce: {e}");
            return ExitCode::FAILURE;
        }
    };
    if let Err(e) = data.write(&out) {
        eprintln!("reduce: cannot write {}: {e}", out.display());
        return ExitCode::FAILURE;
    }
    let hz = |w: &[f64]| w.iter().map(|w| format!("{:.2}", w / std::f64::consts::TAU)).collect::<Vec<_>>().join(" ");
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
