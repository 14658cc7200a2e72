//! Figure (a) of the importer benchmark ("Measure" issue): one communication step of an FMU with 300 Real
//! inputs and 300 Real outputs — set all inputs, `fmi2DoStep`, get all outputs — through `fmi2::import`.
//! Compare with the raw C loop (`benches/c_baseline/run.sh`) and fmpy (`benches/fmpy_loop.py`) over the same
//! FMU; the importer's target is within 2x of the C loop.
//!
//! The FMUs are `$BENCH_FMU` if set, else those of `wide.fmu` (the Rust-exported test FMU,
//! `cargo run -p xtask -- pack wide`) and `wide_c.fmu` (the minimal C FMU, `benches/c_baseline/run.sh
//! --pack-c`) found in `$CARGO_TARGET_DIR/fmu/` or `<workspace>/target/fmu/`: inputs `u[1..n]`, outputs
//! `y[1..n]`. Over `wide_c` the FMU does almost nothing, so the figure is the importer's own cost.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use fmi2::import::{Fmu, Instance};
use std::path::PathBuf;

fn fmu_paths() -> Vec<PathBuf> {
    if let Some(p) = std::env::var_os("BENCH_FMU") {
        return vec![PathBuf::from(p)];
    }
    let workspace = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dirs: Vec<PathBuf> = [std::env::var_os("CARGO_TARGET_DIR").map(PathBuf::from), Some(workspace.join("target"))]
        .into_iter()
        .flatten()
        .map(|d| d.join("fmu"))
        .collect();
    ["wide.fmu", "wide_c.fmu"]
        .iter()
        .filter_map(|name| dirs.iter().map(|d| d.join(name)).find(|p| p.is_file()))
        .collect()
}

/// The value references of `prefix[1]`, `prefix[2]`, … as long as they exist.
fn array(fmu: &Fmu, prefix: &str) -> Vec<u32> {
    (1..).map_while(|i| fmu.variable(&format!("{prefix}[{i}]")).ok().map(|v| v.value_reference)).collect()
}

fn setup(fmu: &Fmu) -> Result<Instance, fmi2::import::ImportError> {
    let mut inst = fmu.instantiate("bench", false, false, |r| eprintln!("{r}"))?;
    inst.setup_experiment(None, 0.0, None)?;
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    Ok(inst)
}

fn step_overhead(c: &mut Criterion) {
    let paths = fmu_paths();
    if paths.is_empty() {
        eprintln!("import_overhead: no wide.fmu (set BENCH_FMU or run `cargo run -p xtask -- pack wide`); skipped");
    }
    let mut group = c.benchmark_group("import_overhead");
    group.throughput(Throughput::Elements(1));
    for path in paths {
        bench_one(&mut group, &path);
    }
    group.finish();
}

fn bench_one(group: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>, path: &std::path::Path) {
    let fmu = match Fmu::load(path) {
        Ok(f) => f,
        Err(e) => return eprintln!("import_overhead: {e}"),
    };
    let (u_vrs, y_vrs) = (array(&fmu, "u"), array(&fmu, "y"));
    let mut inst = match setup(&fmu) {
        Ok(i) => i,
        Err(e) => return eprintln!("import_overhead: {e}"),
    };
    let mut u: Vec<f64> = (0..u_vrs.len()).map(|i| i as f64).collect();
    let mut y = vec![0.0; y_vrs.len()];
    let h = 1e-3;
    let mut k: u64 = 0;
    let name = &fmu.model_description().model_name;
    group.bench_function(format!("{name}: set {} / doStep / get {}", u_vrs.len(), y_vrs.len()), |b| {
        b.iter(|| {
            // Time as t0 + k*h, as a master counts it.
            u[0] = k as f64;
            let ok = inst.set_real(&u_vrs, &u).is_ok()
                && inst.do_step(k as f64 * h, h, true).is_ok()
                && inst.get_real(&y_vrs, &mut y).is_ok();
            k += 1;
            assert!(ok, "a step failed");
            std::hint::black_box(y[0])
        })
    });
}

criterion_group!(benches, step_overhead);
criterion_main!(benches);
