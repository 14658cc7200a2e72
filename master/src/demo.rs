//! `master` with no arguments: the paper's two experiments (docs/design.md §5) through [`crate::scenario`] —
//! five passages at 1 ms into `results/exp1` and `results/exp2` with the scenario metrics in their
//! `summary.json`, the Figs. 7–9 SVGs and `results/comparison.svg`, `results/metrics.md`.
//!
//! In a checkout of the workspace the FMUs are first built and packed if stale, by the workspace's own
//! task runner (`cargo run --release -p xtask -- pack --if-stale plant controller`), so the master does
//! not link the build tooling; without a checkout the FMUs must already be in `target/fmu/`.

use crate::error::{Error, Result};
use cell_interface::names::{CONTROLLER, PLANT};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace this binary was built from, if it is still there.
fn workspace() -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent()?;
    root.join("Cargo.toml").is_file().then(|| root.to_path_buf())
}

/// `target/fmu/<id>.fmu` of the workspace (or of `$CARGO_TARGET_DIR`).
fn fmu_path(root: &Path, id: &str) -> PathBuf {
    let target = std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from).unwrap_or_else(|| root.join("target"));
    target.join("fmu").join(format!("{id}.fmu"))
}

/// Builds (when the workspace is at hand) and packs the FMUs `ids` if stale; their paths.
pub fn ensure_packed(ids: &[&str]) -> Result<Vec<PathBuf>> {
    let checkout = workspace();
    let root = checkout.clone().unwrap_or_default();
    if checkout.is_some() {
        eprintln!("master: building the FMUs {} (release) if needed", ids.join(", "));
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let mut cmd = Command::new(&cargo);
        cmd.current_dir(&root)
            .args(["run", "--quiet", "--release", "-p", "xtask", "--", "pack", "--if-stale"])
            .args(ids);
        let status =
            cmd.status().map_err(|e| Error::config(format!("cannot run {}: {e}", Path::new(&cargo).display())))?;
        if !status.success() {
            return Err(Error::config(format!("building and packing the FMUs {} failed ({status})", ids.join(", "))));
        }
    }
    let paths: Vec<PathBuf> = ids.iter().map(|id| fmu_path(&root, id)).collect();
    if let Some(missing) = paths.iter().find(|p| !p.is_file()) {
        return Err(Error::config(format!(
            "{} is missing and there is no workspace to build it from",
            missing.display()
        )));
    }
    Ok(paths)
}

/// The no-argument run.
pub fn run_default() -> Result<()> {
    let fmus = ensure_packed(&[PLANT, CONTROLLER])?;
    eprintln!("master: the paper's experiments 1 and 2 (five passages, 1 ms step) into results/exp1 and results/exp2");
    crate::scenario::run_paper(&fmus[0], &fmus[1], &PathBuf::from("results"), false).map(|_| ())
}
