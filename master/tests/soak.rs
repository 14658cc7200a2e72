//! Soak of the master's library path (issue 15): 20 runs of the paper's pair back to back in one process,
//! each set up as the zero-argument run sets up an experiment (the packed plant and controller, the paper's
//! recorded variables, a camera frame at every recorded point, exp1 and exp2 in turn) but stopped after
//! [`STOP`] s (`SOAK_STOP=46` for runs of the zero-argument run's length), with no growth in resident memory (`VmRSS` of /proc/self/status) from the end of the first
//! two runs to the end. Each run loads both FMUs afresh (unzipped into a new folder, the libraries opened
//! and closed), instantiates, steps, records, frees. One test function, so that nothing else runs in the
//! process while it measures. The packed FMUs are built by `FMU_PROFILE=dev cargo run -p xtask -- pack`.

use cell_interface::names;
use master::args::{RunArgs, SystemArgs};
use std::time::Instant;

const RUNS: usize = 20;
const WARM_UP: usize = 2;
/// Long enough for every kind of call of a run (100 steps, 10 recorded rows and camera frames).
const STOP: f64 = 0.1;

/// The runs' stop time: [`STOP`], or `SOAK_STOP` s.
fn stop() -> f64 {
    std::env::var("SOAK_STOP").ok().and_then(|s| s.parse().ok()).unwrap_or(STOP)
}
/// Growth of resident memory allowed over the runs after the warm-up, in kB: the allocator keeps freed
/// memory, so the figure moves between identical runs; a run that kept its FMUs (a library copy and two
/// instances, ≥ 10 MB each) would grow it by far more, and so would libraries that kept what they build
/// at instantiation in statics (their model description and variable table, ≈ 1.2 MB a load).
const BOUND_KB: i64 = 8 * 1024;

fn rss_kb() -> i64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let line = status.lines().find(|l| l.starts_with("VmRSS:")).expect("a VmRSS line");
    line.split_whitespace().nth(1).and_then(|kb| kb.parse().ok()).expect("VmRSS in kB")
}

fn run(k: usize, root: &std::path::Path) {
    let packed = |id| xtask::fmu_path(xtask::find(id).expect("a workspace FMU"));
    let camera = format!("{}.camera_period=0.01", names::PLANT);
    let system = SystemArgs {
        plant: Some(packed("plant")),
        controller: Some(packed("controller")),
        set: vec![camera],
        ..Default::default()
    };
    let mut args = RunArgs::new(system, root.join(format!("run{k}")));
    args.experiment = Some(["exp1", "exp2"][k % 2].to_owned());
    args.stop = Some(stop());
    args.step = Some(1e-3);
    args.record = master::scenario::record();
    args.record_every = 10;
    args.no_plots = true;
    let report = master::run::run(&args).expect("a run");
    assert!((report.final_time - stop()).abs() < 1e-9, "run {k} ended at {}", report.final_time);
}

/// Every run loads fresh copies of the two libraries (each `Fmu::load` unzips into a new folder): what a
/// library builds for its instances must go with the last of them (`fmi2::export::Shared`), not stay in a
/// static of a library that is unloaded.
#[test]
fn twenty_runs_in_one_process_do_not_grow() {
    let (plant, controller) = (xtask::find("plant").expect("plant"), xtask::find("controller").expect("controller"));
    if !(xtask::fmu_path(plant).is_file() && xtask::fmu_path(controller).is_file()) {
        let reason = "target/fmu/plant.fmu or controller.fmu is missing: run `cargo run -p xtask -- pack`";
        assert!(std::env::var_os("REQUIRE_ALL").is_none(), "{reason} (REQUIRE_ALL is set: a skipped test fails)");
        eprintln!("skipped: {reason}");
        return;
    }
    let root = tempfile::tempdir().expect("tempdir");
    let started = Instant::now();
    let mut before = 0;
    for k in 0..RUNS {
        run(k, root.path());
        if k + 1 == WARM_UP {
            before = rss_kb();
        }
    }
    let after = rss_kb();
    eprintln!(
        "master: {RUNS} runs of {} s in {:.1} s; resident {before} kB after {WARM_UP}, {after} kB after {RUNS}",
        stop(),
        started.elapsed().as_secs_f64()
    );
    assert!(after - before < BOUND_KB, "resident memory grew by {} kB over {} runs", after - before, RUNS - WARM_UP);
}
