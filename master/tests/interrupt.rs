//! Interrupting a run (issue 15, docs/design.md §5). A real `master run` child on the oscillator FMU
//! (target/fmu/oscillator.fmu, built and packed through xtask when missing), sent SIGINT or SIGTERM once it
//! has written rows, keeps every row, writes an `interrupted` summary and exits 130 or 143. The handlers'
//! second signal and the paper's experiments (the no-argument run) are tested in children of this test
//! binary that raise the signals themselves ([`child`]): a second signal ends the process, and the paper's
//! scenario on the packed plant and controller needs the library API.

use master::interrupt::{self, Signal};
use master::scenario::{run_experiment, run_paper, Scenario};
use master::Error;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

/// Generous: the machine may be loaded.
const TIMEOUT: Duration = Duration::from_secs(180);

/// The oscillator FMU, packed if it is missing.
fn oscillator() -> PathBuf {
    let f = xtask::find("oscillator").expect("the oscillator FMU crate");
    let path = xtask::fmu_path(f);
    if !path.is_file() {
        xtask::build(&[f]).and_then(|()| xtask::pack(f)).unwrap_or_else(|e| {
            panic!("{} is missing and building it failed ({e}); run `cargo run -p xtask -- pack`", path.display())
        });
    }
    path
}

fn p(path: &Path) -> &str {
    path.to_str().expect("UTF-8 path")
}

/// Waits until `done` holds, polling; panics with `what` after [`TIMEOUT`].
fn wait_for(what: &str, mut done: impl FnMut() -> bool) {
    let started = Instant::now();
    while !done() {
        assert!(started.elapsed() < TIMEOUT, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// Waits for the child to exit (killing it after [`TIMEOUT`]); its exit status and what it printed.
fn finish(mut child: Child) -> (ExitStatus, String) {
    let started = Instant::now();
    while child.try_wait().expect("try_wait").is_none() {
        if started.elapsed() > TIMEOUT {
            let _ = child.kill();
            panic!("the child did not exit within {TIMEOUT:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let o = child.wait_with_output().expect("the child's output");
    (o.status, format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr)))
}

fn send(signal: Signal, pid: u32) {
    let name = signal.name().trim_start_matches("SIG");
    let ok = Command::new("kill").args([&format!("-{name}"), &pid.to_string()]).status();
    assert!(ok.is_ok_and(|s| s.success()), "kill -{signal} {pid}");
}

/// The CSV's data lines (after the header) once at least one is complete.
fn has_rows(csv: &Path) -> bool {
    std::fs::read_to_string(csv).is_ok_and(|t| t.lines().count() >= 2 && t.ends_with('\n'))
}

/// `master run` of the oscillator for 10⁹ steps (far more than a test waits for), sent `signal` once
/// results.csv has rows; checks what the issue asks of an interrupted run.
fn interrupted_run_keeps_its_results(signal: Signal) {
    let osc = oscillator();
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("run");
    let (stop, step, every) = (1e6, 1e-3, 7);
    let child = Command::new(env!("CARGO_BIN_EXE_master"))
        .args(["run", p(&osc), "--stop", &stop.to_string(), "--step", &step.to_string(), "--out", p(&out)])
        .args(["--record", "oscillator.x", "--record-every", &every.to_string(), "--flush-every", "1000"])
        .env("CI", "true")
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the master binary runs");
    let csv = out.join("results.csv");
    wait_for("results.csv to have rows", || has_rows(&csv));
    send(signal, child.id());
    let (status, text) = finish(child);
    assert_eq!(status.code(), Some(signal.exit_code()), "{status}: {text}");
    assert!(text.contains(&format!("interrupted by {signal}")) && text.contains(p(&out)), "{text}");

    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary.json")).expect("JSON");
    assert_eq!((&s["status"], &s["interrupted_by"]), (&"interrupted".into(), &signal.name().into()), "{s}");
    let reached = s["final_time"].as_f64().expect("final_time");
    assert!(reached > 0.0 && reached < stop, "time reached {reached}");

    // Every row is whole and in the file: the point reached is the last one.
    let text = std::fs::read_to_string(&csv).expect("results.csv");
    assert!(text.ends_with('\n'), "the last row is complete");
    let mut lines = text.lines();
    let columns = lines.next().expect("header").split(',').count();
    let times: Vec<f64> = lines
        .map(|l| {
            let fields: Vec<&str> = l.split(',').collect();
            assert_eq!(fields.len(), columns, "row {l:?}");
            fields[0].parse().expect("a time")
        })
        .collect();
    assert_eq!(s["rows"].as_u64(), Some(times.len() as u64), "summary rows = CSV rows");
    // equal up to serde_json's reading of the number, which may round the last bit differently
    let last = times[times.len() - 1];
    assert!((last - reached).abs() <= 1e-12 * reached, "the last row, t = {last}, is at the time reached, {reached}");
    let gap = last - times[times.len() - 2];
    assert!(gap > 0.0 && gap <= every as f64 * step * (1.0 + 1e-9), "no row lost before the last: gap {gap}");
    assert!(s["plots"][0].as_str().is_some_and(|f| Path::new(f).is_file()), "figure drawn from the rows: {s}");
}

#[test]
fn sigint_ends_a_run_after_the_step_in_progress_with_every_row_and_a_summary() {
    interrupted_run_keeps_its_results(Signal::Int);
}

#[test]
fn sigterm_does_the_same_with_exit_status_143() {
    interrupted_run_keeps_its_results(Signal::Term);
}

/// The environment variable that makes a test of this binary the child of another.
const CHILD: &str = "MASTER_INTERRUPT_CHILD";

/// Runs the test `name` of this binary in a child process (which raises signals at itself); its exit
/// status and output.
fn child(name: &str) -> (ExitStatus, String) {
    let exe = std::env::current_exe().expect("the test binary");
    // The harness names a test by its path below the crate root (this file is a module of tests/suite.rs).
    let test = match module_path!().split_once("::") {
        Some((_, module)) => format!("{module}::{name}"),
        None => name.to_owned(),
    };
    let child = Command::new(exe)
        .args(["--exact", &test, "--nocapture", "--test-threads", "1"])
        .env(CHILD, name)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the test binary runs");
    finish(child)
}

/// Whether this process is the child running `name`.
fn is_child(name: &str) -> bool {
    std::env::var(CHILD).is_ok_and(|c| c == name)
}

fn raise(signal: Signal) {
    let number = match signal {
        Signal::Int => signal_hook::consts::SIGINT,
        Signal::Term => signal_hook::consts::SIGTERM,
    };
    signal_hook::low_level::raise(number).expect("raise");
}

#[test]
fn a_second_signal_exits_at_once_with_its_status() {
    for (first, second) in [("int", Signal::Int), ("term", Signal::Term)] {
        let (status, text) = child(&format!("second_signal_child_{first}"));
        assert_eq!(status.code(), Some(second.exit_code()), "{status}: {text}");
        assert!(text.contains("first signal noted"), "{text}");
        assert!(!text.contains("still running"), "{text}");
    }
}

/// In a child: the handlers installed (twice: the second call must not arm the exit early), a first
/// signal is noted for the stepping loop, a second ends the process.
fn second_signal(name: &str, first: Signal, second: Signal) {
    if !is_child(name) {
        return;
    }
    interrupt::install().expect("handlers");
    interrupt::install().expect("a second install does nothing");
    assert_eq!(interrupt::requested(), None);
    raise(first);
    assert_eq!(interrupt::requested(), Some(first));
    println!("first signal noted");
    raise(second);
    println!("still running");
}

#[test]
fn second_signal_child_int() {
    second_signal("second_signal_child_int", Signal::Int, Signal::Int);
}

#[test]
fn second_signal_child_term() {
    second_signal("second_signal_child_term", Signal::Int, Signal::Term);
}

/// A packed FMU of target/fmu (scripts/test.sh packs them), `None` with the reason printed when it is
/// missing, unless the test command requires every test to run (`REQUIRE_ALL`).
fn packed(id: &str) -> Option<PathBuf> {
    let path = xtask::fmu_path(xtask::find(id).expect("a workspace FMU"));
    if path.is_file() {
        return Some(path);
    }
    let reason = format!("{} is missing: run `cargo run -p xtask -- pack`", path.display());
    assert!(std::env::var_os("REQUIRE_ALL").is_none(), "{reason} (REQUIRE_ALL is set: a skipped test fails)");
    eprintln!("skipped: {reason}");
    None
}

#[test]
fn the_paper_s_experiments_interrupted_keep_their_runs_and_start_no_more() {
    if packed("plant").is_none() || packed("controller").is_none() {
        return;
    }
    let (status, text) = child("paper_child");
    assert!(status.success() && text.contains("paper child done"), "{status}: {text}");
}

/// In a child: the no-argument run's experiments ([`run_paper`]) on the packed FMUs, SIGINT once exp1 has
/// rows. Each experiment in progress ends with its rows and an `interrupted` summary, without scenario
/// metrics; one not started (exp2 when they run one after the other) is not started; no comparison.
#[test]
fn paper_child() {
    if !is_child("paper_child") {
        return;
    }
    let (Some(plant), Some(controller)) = (packed("plant"), packed("controller")) else { return };
    interrupt::install().expect("handlers");
    let root = tempfile::tempdir().expect("tempdir");
    let csv = root.path().join("exp1").join("results.csv");
    let result = std::thread::scope(|s| {
        let paper = s.spawn(|| run_paper(&plant, &controller, root.path(), true));
        wait_for("exp1's rows", || has_rows(&csv));
        raise(Signal::Int);
        paper.join().expect("no panic")
    });
    assert!(matches!(result, Err(Error::Interrupted(Signal::Int))), "{result:?}");
    for exp in ["exp1", "exp2"] {
        let out = root.path().join(exp);
        if exp == "exp2" && !out.exists() {
            println!("exp2 was not started");
            continue;
        }
        let s: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).expect("summary")).expect("JSON");
        assert_eq!((&s["status"], &s["interrupted_by"]), (&"interrupted".into(), &"SIGINT".into()), "{exp}: {s}");
        assert!(s["scenario"].is_null(), "{exp}: no metrics of a part of the sequence");
        // exp2, run beside exp1, may have been interrupted before its first step
        let reached = s["final_time"].as_f64().expect("final_time");
        assert!(reached > 0.0 || exp == "exp2" && reached == 0.0, "{exp}: {s}");
    }
    assert!(!root.path().join("metrics.md").exists() && !root.path().join("comparison.svg").exists());
    // An experiment after the signal (exp2 when they run one after the other) is not started.
    let next = Scenario::new(plant.clone(), controller.clone(), "exp2", root.path().join("next"));
    assert!(matches!(run_experiment(&next), Err(Error::Interrupted(Signal::Int))));
    assert!(!next.out.exists(), "not started");
    println!("paper child done");
}
