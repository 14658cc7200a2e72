//! `master` with no arguments: the paper's two experiments (DESIGN §5) through [`crate::scenario`] —
//! five passages at 1 ms into `results/exp1` and `results/exp2` with the scenario metrics in their
//! `summary.json`, the Figs. 7–9 SVGs and `results/comparison.svg`, `results/metrics.md`. Without the plant
//! and controller FMU crates, the most useful real run there is instead: the test plant `arm` under the
//! test controller `pd` (the cell's joint interface, DESIGN §4), and it says so.
//!
//! The FMUs it needs are built and packed through `xtask` when missing or older than their library
//! (cargo does nothing when they are up to date).

use crate::args::{RunArgs, SystemArgs};
use crate::run::run;
use crate::error::{Error, Result};
use std::path::PathBuf;

/// Builds (when a workspace is at hand) and packs the FMUs `ids`; their paths.
pub fn ensure_packed(ids: &[&str]) -> Result<Vec<PathBuf>> {
    let crates = ids.iter().map(|id| xtask::find(id).map_err(Error::config)).collect::<Result<Vec<_>>>()?;
    let have_workspace = xtask::workspace_root().join("Cargo.toml").is_file();
    if have_workspace {
        eprintln!("master: building the FMUs {} (release)", ids.join(", "));
        xtask::build(&crates).map_err(|e| Error::config(format!("building the FMUs: {e}")))?;
    }
    let mut paths = Vec::new();
    for f in crates {
        let fmu = xtask::fmu_path(f);
        let lib = xtask::library(f);
        let modified = |p: &std::path::Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
        // Stale: missing, older than the library, or packed from another build (the test suite packs its
        // dev-profile libraries to the same place; a run must not time those as the release ones).
        let stale = match (modified(&fmu), modified(&lib)) {
            (None, _) => true,
            (Some(a), Some(b)) => b > a || !fmi2::pack::holds_library(&fmu, f.id, &lib),
            (Some(_), None) => false,
        };
        if stale {
            if !have_workspace {
                return Err(Error::config(format!("{} is missing and there is no workspace to build it from", fmu.display())));
            }
            let p = xtask::pack(f).map_err(|e| Error::config(format!("packing {}: {e}", f.id)))?;
            eprintln!("master: packed {}", p.display());
        }
        paths.push(fmu);
    }
    Ok(paths)
}

/// The no-argument run.
pub fn run_default() -> Result<()> {
    if xtask::find("plant").is_ok() && xtask::find("controller").is_ok() {
        let fmus = ensure_packed(&["plant", "controller"])?;
        eprintln!("master: the paper's experiments 1 and 2 (five passages, 1 ms step) into results/exp1 and results/exp2");
        crate::scenario::run_paper(&fmus[0], &fmus[1], &PathBuf::from("results"), false)?;
        return Ok(());
    }
    eprintln!(
        "master: the paper's experiments need the plant and controller FMUs, which do not exist yet.\n\
         master: running instead the test plant `arm` (two 7-joint arms, DESIGN §4 joint names) under the\n\
         master: test controller `pd` (joint-space PD), 5 s at 1 ms, Jacobi order, into results/demo-arm-pd/"
    );
    let fmus = ensure_packed(&["arm", "pd"])?;
    let system = SystemArgs { plant: fmus.first().cloned(), controller: fmus.get(1).cloned(), ..Default::default() };
    let mut args = RunArgs::new(system, PathBuf::from("results").join("demo-arm-pd"));
    args.stop = Some(5.0);
    args.step = Some(1e-3);
    args.record_every = 10;
    args.flush_every = 100;
    args.quiet = false;
    let report = run(&args)?;
    eprintln!(
        "master: done: arm + pd to t = {} s; see {}/results.csv, summary.json and the *.svg figures. \
         The paper's scenario comes with the plant and controller FMUs.",
        report.final_time,
        report.out.display()
    );
    Ok(())
}
