//! The master binary end to end, on the workspace's test FMUs (target/fmu/<id>.fmu, built and packed
//! through xtask when missing): closed-form oscillator, a two-FMU chain wired by JSON and by SSP, the
//! joint interface (arm + pd), and every failure the issue lists, each with a clear message, a non-zero
//! exit and the results so far on disk. The C FMU `probe` (tests/probe_fmu.c, compiled here) counts its
//! reads: a recorded output that feeds no input is read only for the rows written.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::Mutex;

/// Packs the FMU `id` if it is missing (one test at a time: they share target/).
fn fmu(id: &str) -> PathBuf {
    static LOCK: Mutex<()> = Mutex::new(());
    let _guard = LOCK.lock().unwrap_or_else(|p| p.into_inner());
    let f = xtask::find(id).expect("a workspace FMU");
    let path = xtask::fmu_path(f);
    if !path.is_file() {
        xtask::build(&[f]).unwrap_or_else(|e| {
            panic!("{} is missing and building it failed ({e}); run `cargo run -p xtask -- pack`", path.display())
        });
        xtask::pack(f).unwrap_or_else(|e| panic!("packing {id}: {e}; run `cargo run -p xtask -- pack`"));
    }
    path
}

fn master(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_master")).args(args).env("CI", "true").output().expect("the master binary runs")
}

fn text(o: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr))
}

/// The CSV as a header and numeric rows.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines.next().expect("a header").split(',').map(str::to_owned).collect();
    let rows = lines.map(|l| l.split(',').map(|x| x.parse::<f64>().expect("a number")).collect()).collect();
    (header, rows)
}

fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let i = header.iter().position(|h| h == name).unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[i]).collect()
}

fn summary(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json is written");
    serde_json::from_str(&text).expect("summary.json is JSON")
}

fn p(path: &Path) -> &str {
    path.to_str().expect("UTF-8 path")
}

#[test]
fn oscillator_matches_the_closed_form() {
    let osc = fmu("oscillator");
    let out = tempfile::tempdir().expect("tempdir");
    let o =
        master(&["run", p(&osc), "--stop", "3", "--step", "0.01", "--set", "oscillator.c=0.8", "--out", p(out.path())]);
    assert!(o.status.success(), "{}", text(&o));
    let (h, rows) = read_csv(&out.path().join("results.csv"));
    let (t, x) = (column(&h, &rows, "time"), column(&h, &rows, "oscillator.x"));
    assert_eq!(t.len(), 301);
    assert_eq!(t[123], 123.0 * 0.01, "t = t0 + n·h");
    let (m, k, c, x0) = (1.0f64, 4.0 * std::f64::consts::PI.powi(2), 0.8, 1.0);
    let w = (k / m).sqrt();
    let zeta = c / (2.0 * (k * m).sqrt());
    let wd = w * (1.0 - zeta * zeta).sqrt();
    for (t, x) in t.iter().zip(&x) {
        let exact = (-zeta * w * t).exp() * (x0 * (wd * t).cos() + zeta * w * x0 / wd * (wd * t).sin());
        assert!((x - exact).abs() < 1e-8, "t = {t}: {x} vs {exact}");
    }
    let s = summary(out.path());
    assert_eq!(s["status"], "completed");
    assert_eq!(s["connections"]["unconnected_inputs"][0], "oscillator.F");
    assert!(out.path().join("oscillator.x.svg").is_file());
}

const CHAIN_JSON: &str = r#"{"connections": [
    {"from": "osc.x", "to": "gain.u[1]"},
    {"from": "gain.y[1]", "to": "osc.F"}
]}"#;

fn chain_ssd(osc: &Path, wide: &Path) -> String {
    format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="chain">
  <ssd:System name="chain">
    <ssd:Elements>
      <ssd:Component name="osc" type="application/x-fmu-sharedlibrary" source="{}"/>
      <ssd:Component name="gain" type="application/x-fmu-sharedlibrary" source="{}"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="osc" startConnector="x" endElement="gain" endConnector="u[1]"/>
      <ssd:Connection startElement="gain" startConnector="y[1]" endElement="osc" endConnector="F"/>
    </ssd:Connections>
  </ssd:System>
</ssd:SystemStructureDescription>"#,
        osc.display(),
        wide.display()
    )
}

#[test]
fn a_chain_wired_by_json_and_by_ssd_gives_the_same_rows() {
    let (osc, wide) = (fmu("oscillator"), fmu("wide"));
    let dir = tempfile::tempdir().expect("tempdir");
    let json = dir.path().join("chain.json");
    std::fs::write(&json, CHAIN_JSON).expect("write");
    let ssd = dir.path().join("SystemStructure.ssd");
    std::fs::write(&ssd, chain_ssd(&osc, &wide)).expect("write");
    let common =
        ["--stop", "2", "--step", "0.01", "--set", "gain.gain=-20", "--record", "osc.x", "--record", "gain.y[1]"];
    let mut runs = Vec::new();
    for (name, order, extra) in [
        (
            "json-j",
            "jacobi",
            vec![
                format!("osc={}", osc.display()),
                format!("gain={}", wide.display()),
                "--connections".into(),
                p(&json).into(),
            ],
        ),
        ("ssd-j", "jacobi", vec!["--connections".into(), p(&ssd).into()]),
        ("ssd-gs", "gauss-seidel", vec!["--connections".into(), p(&ssd).into()]),
    ] {
        let out = dir.path().join(name);
        let mut args: Vec<String> = vec!["run".into()];
        args.extend(extra);
        args.extend(common.iter().map(|s| (*s).to_owned()));
        args.extend(["--order".into(), order.into(), "--out".into(), p(&out).into()]);
        let o = master(&args.iter().map(String::as_str).collect::<Vec<_>>());
        assert!(o.status.success(), "{name}: {}", text(&o));
        runs.push(std::fs::read_to_string(out.join("results.csv")).expect("csv"));
    }
    assert_eq!(runs[0], runs[1], "JSON and SSD wiring are the same system");
    assert_ne!(runs[1], runs[2], "Gauss-Seidel sees the oscillator's new output one step earlier");
    let (h, rows) = read_csv(&dir.path().join("ssd-gs").join("results.csv"));
    let (x, y) = (column(&h, &rows, "osc.x"), column(&h, &rows, "gain.y[1]"));
    for (x, y) in x.iter().zip(&y).skip(1) {
        assert_eq!(*y, -20.0 * x, "Gauss-Seidel: gain steps after osc and sees x(t+h)");
    }
    // The feedback F = -20 x stiffens the spring: k_eff = 4π² + 20, so the damped frequency is
    // √(k_eff/m − (c/2m)²) with the oscillator's m = 1, c = 0.4 (2 %: the loop is sampled at 10 ms);
    // without the feedback it would be 22 % lower.
    let t = column(&h, &rows, "time");
    let crossings: Vec<f64> = (1..x.len())
        .filter(|&i| x[i - 1].signum() != x[i].signum())
        .map(|i| t[i - 1] + (t[i] - t[i - 1]) * x[i - 1] / (x[i - 1] - x[i]))
        .collect();
    assert!(crossings.len() >= 4, "zero crossings of x: {crossings:?}");
    let half_period = (crossings[crossings.len() - 1] - crossings[0]) / (crossings.len() - 1) as f64;
    let expected = (4.0 * std::f64::consts::PI.powi(2) + 20.0 - 0.2f64.powi(2)).sqrt();
    let measured = std::f64::consts::PI / half_period;
    assert!((measured / expected - 1.0).abs() < 0.02, "ω_d = {measured} rad/s, expected {expected}");
}

#[test]
fn first_step_inputs_zero_feeds_zeros_in_the_first_step_only() {
    let (osc, wide) = (fmu("oscillator"), fmu("wide"));
    let dir = tempfile::tempdir().expect("tempdir");
    let ssd = dir.path().join("SystemStructure.ssd");
    std::fs::write(&ssd, chain_ssd(&osc, &wide)).expect("write");
    let mut runs = Vec::new();
    for first in ["outputs", "zero"] {
        let out = dir.path().join(first);
        let o = master(&[
            "run",
            "--connections",
            p(&ssd),
            "--stop",
            "1",
            "--step",
            "0.01",
            "--set",
            "gain.gain=-20",
            "--record",
            "osc.x",
            "--record",
            "gain.y[1]",
            "--first-step-inputs",
            first,
            "--no-plots",
            "--out",
            p(&out),
        ]);
        assert!(o.status.success(), "{first}: {}", text(&o));
        assert_eq!(summary(&out)["experiment"]["first_step_inputs"], first);
        let (h, rows) = read_csv(&out.join("results.csv"));
        runs.push((column(&h, &rows, "osc.x"), column(&h, &rows, "gain.y[1]")));
    }
    let ((x_out, y_out), (x_zero, y_zero)) = (&runs[0], &runs[1]);
    // The row at t0 and the oscillator's first step (its input F is gain.y[1] = 0 at t0 either way) agree.
    assert_eq!((x_out[0], x_out[1], y_out[0]), (x_zero[0], x_zero[1], y_zero[0]));
    // In the first step the gain reads x(t0) = 1 by default, 0 with zero inputs...
    assert_eq!((y_out[1], y_zero[1]), (-20.0 * x_out[0], 0.0));
    // ...and from then on the latest outputs in both runs (Jacobi: y(t_{n+1}) = -20 x(t_n)).
    for (x, y) in [(x_out, y_out), (x_zero, y_zero)] {
        for n in 1..x.len() - 1 {
            assert_eq!(y[n + 1], -20.0 * x[n], "n = {n}");
        }
    }
    assert_ne!(x_out[2], x_zero[2], "the oscillator feels the difference one step later");
}

#[test]
fn arm_under_pd_reaches_the_set_points() {
    let (arm, pd) = (fmu("arm"), fmu("pd"));
    let out = tempfile::tempdir().expect("tempdir");
    let o = master(&[
        "run",
        "--plant",
        p(&arm),
        "--controller",
        p(&pd),
        "--stop",
        "4",
        "--step",
        "0.001",
        "--record-every",
        "100",
        "--out",
        p(out.path()),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("42 connection(s), every input connected"), "{}", text(&o));
    let (h, rows) = read_csv(&out.path().join("results.csv"));
    assert_eq!(rows.len(), 41, "every 100th of 4000 steps and t0");
    for arm in ["cutter", "puller"] {
        for i in 1..=7 {
            let q = column(&h, &rows, &format!("plant.{arm}.q[{i}]"));
            let last = q.last().copied().unwrap_or(f64::NAN);
            assert!((last - 0.1 * i as f64).abs() < 2e-3, "{arm} joint {i}: {last}");
        }
    }
}

#[test]
fn an_fmu_error_mid_run_keeps_the_rows_and_names_fmu_function_and_time() {
    let (arm, pd) = (fmu("arm"), fmu("pd"));
    for (fault, status) in [("2", "fmi2Error"), ("3", "fmi2Fatal"), ("1", "fmi2Discard")] {
        let out = tempfile::tempdir().expect("tempdir");
        let o = master(&[
            "run",
            "--plant",
            p(&arm),
            "--controller",
            p(&pd),
            "--stop",
            "1",
            "--step",
            "0.01",
            "--set",
            &format!("plant.fault={fault}"),
            "--set",
            "plant.fault_time=0.5",
            "--out",
            p(out.path()),
        ]);
        let all = text(&o);
        assert_eq!(o.status.code(), Some(1), "{all}");
        assert!(all.contains("FMU arm (instance `plant`): fmi2DoStep"), "{all}");
        assert!(all.contains(status) && all.contains("t = 0.5 s"), "{all}");
        assert!(
            all.contains("plant: [") && all.contains("injected fault"),
            "the FMU's own message, with its name: {all}"
        );
        let (h, rows) = read_csv(&out.path().join("results.csv"));
        assert_eq!(rows.len(), 51, "rows from 0 to 0.5 s are kept");
        assert_eq!(column(&h, &rows, "time").last().copied(), Some(0.5));
        let s = summary(out.path());
        assert_eq!(s["status"], "failed");
        assert!(s["error"].as_str().is_some_and(|e| e.contains(status)), "{s}");
        assert!(std::fs::read_to_string(out.path().join("fmu.log")).expect("log").contains("injected fault"));
    }
}

/// Writes a zip with the given entries.
fn zip_with(path: &Path, entries: &[(&str, &[u8])]) {
    let file = std::fs::File::create(path).expect("create");
    let mut z = zip::ZipWriter::new(file);
    for (name, data) in entries {
        z.start_file(*name, zip::write::SimpleFileOptions::default()).expect("entry");
        z.write_all(data).expect("write");
    }
    z.finish().expect("finish");
}

fn fails_with(args: &[&str], needles: &[&str]) {
    let o = master(args);
    let all = text(&o);
    assert_eq!(o.status.code(), Some(1), "{args:?}: {all}");
    for n in needles {
        assert!(all.contains(n), "{args:?}: expected `{n}` in:\n{all}");
    }
}

#[test]
fn broken_fmus_are_refused_with_clear_messages() {
    let dir = tempfile::tempdir().expect("tempdir");
    let out = dir.path().join("out");
    let d = p(&out);
    fails_with(&["run", "/no/such.fmu", "--out", d], &["/no/such.fmu", "cannot open the file"]);
    assert_eq!(summary(&out)["status"], "failed", "even a run that never started leaves a summary");

    let not_zip = dir.path().join("text.fmu");
    std::fs::write(&not_zip, "not a zip").expect("write");
    fails_with(&["run", p(&not_zip), "--out", d], &["not a zip archive"]);

    let no_md = dir.path().join("nomd.fmu");
    zip_with(&no_md, &[("binaries/linux64/x.so", b"")]);
    fails_with(&["run", p(&no_md), "--out", d], &["no modelDescription.xml"]);

    // The oscillator's description with a library that exports no FMI function at all.
    let src = dir.path().join("empty.c");
    std::fs::write(&src, "int not_an_fmu = 1;\n").expect("write");
    let so = dir.path().join("empty.so");
    let cc = Command::new("cc").args(["-shared", "-fPIC", "-o", p(&so), p(&src)]).status().expect("cc runs");
    assert!(cc.success());
    let xml =
        fmi2::pack::model_description_from_library(&xtask::library(xtask::find("oscillator").expect("registered")))
            .or_else(|_| {
                let fmu = fmi2::import::Fmu::load(fmu("oscillator")).map_err(|e| e.to_string())?;
                std::fs::read_to_string(fmu.directory().join("modelDescription.xml")).map_err(|e| e.to_string())
            })
            .expect("the oscillator's description");
    let no_symbols = dir.path().join("nosym.fmu");
    fmi2::pack::write_fmu(&no_symbols, "oscillator", &xml, &so, None).expect("pack");
    fails_with(&["run", p(&no_symbols), "--out", d], &["does not export", "fmi2DoStep"]);
}

#[test]
fn misspelt_variables_get_the_nearest_name() {
    let (osc, wide) = (fmu("oscillator"), fmu("wide"));
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path().join("out");
    fails_with(
        &["run", p(&osc), "--set", "oscillator.kk=3", "--out", p(&d)],
        &["no variable named `kk`", "did you mean `oscillator.k`?"],
    );
    fails_with(&["run", p(&osc), "--set", "dampnig=3", "--out", p(&d)], &["no FMU of this run"]);
    fails_with(&["run", p(&osc), "--set", "oscillator.x=3", "--out", p(&d)], &["cannot be set before initialization"]);
    fails_with(&["run", p(&osc), "--set", "oscillator.m=heavy", "--out", p(&d)], &["`heavy` is not a Real number"]);
    let json = dir.path().join("c.json");
    std::fs::write(&json, r#"[{"from": "osc.energi", "to": "gain.u[1]"}, {"from": "gain.y[1]", "to": "osc.F"}]"#)
        .expect("write");
    let (o, w) = (format!("osc={}", osc.display()), format!("gain={}", wide.display()));
    fails_with(
        &["run", &o, &w, "--connections", p(&json), "--out", p(&d)],
        &["from `osc.energi`", "did you mean `osc.energy`?"],
    );
    std::fs::write(&json, r#"[{"from": "oscc.x", "to": "gain.u[1]"}]"#).expect("write");
    fails_with(
        &["run", &o, &w, "--connections", p(&json), "--out", p(&d)],
        &["no instance `oscc`", "did you mean `osc`?"],
    );
    std::fs::write(&json, r#"[{"from": "osc.steps", "to": "gain.u[1]"}]"#).expect("write");
    fails_with(
        &["run", &o, &w, "--connections", p(&json), "--out", p(&d)],
        &["osc.steps (Integer) → gain.u[1] (Real): type mismatch"],
    );
    std::fs::write(&json, "{not json").expect("write");
    fails_with(&["run", &o, &w, "--connections", p(&json), "--out", p(&d)], &["not valid JSON"]);
}

#[test]
fn unit_mismatches_and_unconnected_inputs_are_reported() {
    let (osc, arm) = (fmu("oscillator"), fmu("arm"));
    let dir = tempfile::tempdir().expect("tempdir");
    let json = dir.path().join("c.json");
    std::fs::write(&json, r#"{"connections": [{"from": "osc.x", "to": "arm.cutter.tau[1]"}]}"#).expect("write");
    let out = dir.path().join("out");
    let o = master(&[
        "run",
        &format!("osc={}", osc.display()),
        &format!("arm={}", arm.display()),
        "--connections",
        p(&json),
        "--stop",
        "0.1",
        "--out",
        p(&out),
    ]);
    assert!(o.status.success(), "{}", text(&o));
    let all = text(&o);
    assert!(all.contains("osc.x [m] → arm.cutter.tau[1] [N.m]: unit mismatch"), "{all}");
    assert!(all.contains("14 unconnected input(s)"), "{all}");
    let s = summary(&out);
    assert_eq!(s["connections"]["unconnected_inputs"].as_array().map(Vec::len), Some(14), "osc.F and 13 torques");
}

#[test]
fn info_and_validate() {
    let osc = fmu("oscillator");
    let o = master(&["info", p(&osc)]);
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    for needle in ["canGetAndSetFMUstate", "label", "N.s/m", "output  x"] {
        assert!(t.contains(needle), "{needle}: {t}");
    }
    let o = master(&["info", "--json", p(&osc)]);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(v["model_name"], "oscillator");
    let o = master(&["validate", "--plant", p(&fmu("arm")), "--controller", p(&fmu("pd"))]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(text(&o).contains("valid"));
}

const PROBE_XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="probe" guid="{master-tests-probe}" generationTool="master/tests/run.rs">
  <CoSimulation modelIdentifier="probe" canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <ScalarVariable name="u" valueReference="1" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y" valueReference="2" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="costly" valueReference="3" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="fail_at" valueReference="4" causality="parameter" variability="fixed"><Real start="-1"/></ScalarVariable>
    <ScalarVariable name="stop_at" valueReference="5" causality="parameter" variability="fixed"><Real start="-1"/></ScalarVariable>
    <ScalarVariable name="r" valueReference="6" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="i" valueReference="7" causality="input" variability="discrete"><Integer start="0"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="8" causality="input" variability="discrete"><Boolean start="false"/></ScalarVariable>
    <ScalarVariable name="r_out" valueReference="9" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="i_out" valueReference="10" causality="output" variability="discrete"><Integer/></ScalarVariable>
    <ScalarVariable name="b_out" valueReference="11" causality="output" variability="discrete"><Boolean/></ScalarVariable>
    <ScalarVariable name="u_sets" valueReference="12" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="r_sets" valueReference="13" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="i_sets" valueReference="14" causality="output" variability="continuous"><Real/></ScalarVariable>
    <ScalarVariable name="b_sets" valueReference="15" causality="output" variability="continuous"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs>
    <Unknown index="2"/><Unknown index="3"/><Unknown index="9"/><Unknown index="10"/><Unknown index="11"/>
    <Unknown index="12"/><Unknown index="13"/><Unknown index="14"/><Unknown index="15"/>
  </Outputs></ModelStructure>
</fmiModelDescription>
"#;

/// The C FMU of tests/probe_fmu.c (its outputs count their reads and sets), packed into `dir`, and a connections file
/// wiring two instances `a` and `b` of it: a.y → b.u, b.y → a.u (`costly` feeds nothing).
fn probe_pair(dir: &Path) -> (PathBuf, PathBuf) {
    let so = dir.join("probe.so");
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests").join("probe_fmu.c");
    let cc = Command::new("cc")
        .args(["-O1", "-shared", "-fPIC", "-fvisibility=hidden", "-o", p(&so), p(&src)])
        .status()
        .expect("cc runs");
    assert!(cc.success(), "compiling {}", src.display());
    let fmu = dir.join("probe.fmu");
    fmi2::pack::write_fmu(&fmu, "probe", PROBE_XML, &so, None).expect("pack");
    let json = dir.join("probe.json");
    std::fs::write(&json, r#"[{"from": "a.y", "to": "b.u"}, {"from": "b.y", "to": "a.u"}]"#).expect("write");
    (fmu, json)
}

/// `master run` of the probe pair (Δt = 0.25 s, exact in binary) with `extra` arguments; the output folder.
fn run_probe_pair(dir: &Path, name: &str, stop: &str, extra: &[&str]) -> (Output, PathBuf) {
    let (fmu, json) = probe_pair(dir);
    let out = dir.join(name);
    let (a, b) = (format!("a={}", fmu.display()), format!("b={}", fmu.display()));
    let mut args = vec![
        "run",
        &a,
        &b,
        "--connections",
        p(&json),
        "--step",
        "0.25",
        "--stop",
        stop,
        "--no-plots",
        "--out",
        p(&out),
    ];
    args.extend_from_slice(extra);
    (master(&args), out)
}

#[test]
fn a_recorded_output_that_feeds_no_input_is_read_only_for_written_rows() {
    let dir = tempfile::tempdir().expect("tempdir");
    for order in ["jacobi", "gauss-seidel"] {
        // 100 steps, a row every 7th point and at the last one: n = 0, 7, …, 98, 100.
        let rec = ["--record", "a.y", "--record", "a.costly", "--record", "b.costly", "--record", "b.u"];
        let (o, out) =
            run_probe_pair(dir.path(), order, "25", &[&rec[..], &["--record-every", "7", "--order", order]].concat());
        assert!(o.status.success(), "{order}: {}", text(&o));
        let (h, rows) = read_csv(&out.join("results.csv"));
        let n: Vec<f64> = column(&h, &rows, "time").iter().map(|t| t / 0.25).collect();
        let expected_n: Vec<f64> = (0..=14).map(|k| f64::from(7 * k)).chain([100.0]).collect();
        assert_eq!(n, expected_n, "{order}: the rows written");
        // costly (recorded only) is read once per row: at t0 and for each later row.
        let reads: Vec<f64> = (1..=rows.len()).map(|k| k as f64).collect();
        assert_eq!(column(&h, &rows, "a.costly"), reads, "{order}");
        assert_eq!(column(&h, &rows, "b.costly"), reads, "{order}");
        // y (connected and recorded) is read at t0 and after every step: n + 1 reads at t_n.
        assert_eq!(column(&h, &rows, "a.y"), n.iter().map(|n| n + 1.0).collect::<Vec<_>>(), "{order}");
        // The input b.u (recorded only) holds the a.y set in the last step, as an every-step read has it:
        // Jacobi a.y at t_{n-1} (n reads), Gauss-Seidel a.y at t_n (n + 1); at t0 the a.y read at t0 (1), set
        // before b's outputs were read (b is fed by a only, and a is read first).
        let later = if order == "jacobi" { 0.0 } else { 1.0 };
        let b_u: Vec<f64> = n.iter().map(|&n| if n == 0.0 { 1.0 } else { n + later }).collect();
        assert_eq!(column(&h, &rows, "b.u"), b_u, "{order}");
        let s = summary(&out);
        assert_eq!(s["variables"]["a.costly"]["final"], 16.0, "{s}");
        assert_eq!(s["variables"]["a.y"]["final"], 101.0, "{s}");
    }
}

#[test]
fn rows_written_every_7th_point_are_those_written_at_every_point_bit_for_bit() {
    let (osc, wide) = (fmu("oscillator"), fmu("wide"));
    let dir = tempfile::tempdir().expect("tempdir");
    let json = dir.path().join("chain.json");
    std::fs::write(&json, CHAIN_JSON).expect("write");
    let (o, g) = (format!("osc={}", osc.display()), format!("gain={}", wide.display()));
    // osc.x and gain.y[1] feed inputs; the other recorded variables (an input, parameters, one output of
    // each base type: Real v and energy, Integer steps, Boolean at_rest, String label) are read for rows only.
    let common = ["--connections", p(&json), "--stop", "1", "--step", "0.01", "--set", "gain.gain=-20"];
    let record = ["--record", "osc.*", "--record", "gain.y[?]", "--no-plots"];
    for (order, first) in [("jacobi", "outputs"), ("gauss-seidel", "outputs"), ("jacobi", "zero")] {
        let mut csvs = Vec::new();
        for every in ["1", "7"] {
            let out = dir.path().join(format!("{order}-{first}-{every}"));
            let this = ["--order", order, "--first-step-inputs", first, "--record-every", every, "--out", p(&out)];
            let run = master(&[&["run", &o, &g], &common[..], &record, &this].concat());
            assert!(run.status.success(), "{order} {first} {every}: {}", text(&run));
            csvs.push(std::fs::read_to_string(out.join("results.csv")).expect("csv"));
        }
        let all: Vec<&str> = csvs[0].lines().collect();
        assert_eq!(all.len(), 1 + 101, "the header and t_0 … t_100");
        assert!(
            all[0].contains("osc.energy") && all[0].contains("osc.label") && all[0].contains("gain.y[2]"),
            "{}",
            all[0]
        );
        // Every 7th: n = 0, 7, …, 98 and the last point, 100 (not a multiple of 7).
        let picked: Vec<&str> =
            std::iter::once(all[0]).chain((0..=100).filter(|n| n % 7 == 0 || *n == 100).map(|n| all[1 + n])).collect();
        assert_eq!(csvs[1].lines().collect::<Vec<_>>(), picked, "{order}, first-step inputs {first}");
    }
}

#[test]
fn a_failing_getter_of_a_record_only_output_names_fmu_function_variable_and_time_and_keeps_the_rows() {
    let dir = tempfile::tempdir().expect("tempdir");
    // a.costly fails from t = 10.1 s on: the row at n = 42 (t = 10.5 s) is the first to read it.
    let extra = ["--set", "a.fail_at=10.1", "--record", "a.y", "--record", "a.costly", "--record-every", "7"];
    let (o, out) = run_probe_pair(dir.path(), "fail", "25", &extra);
    let all = text(&o);
    assert_eq!(o.status.code(), Some(1), "{all}");
    assert!(all.contains("FMU probe (instance `a`): fmi2GetReal(costly) returned fmi2Error at t = 10.5 s"), "{all}");
    assert!(all.contains("costly cannot be computed at t = 10.5"), "the FMU's own message: {all}");
    let (h, rows) = read_csv(&out.join("results.csv"));
    assert_eq!(column(&h, &rows, "time"), vec![0.0, 1.75, 3.5, 5.25, 7.0, 8.75], "the rows before are kept");
    assert_eq!(column(&h, &rows, "a.costly"), vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
    let s = summary(&out);
    assert_eq!(s["status"], "failed");
    assert!(
        s["error"].as_str().is_some_and(|e| e.contains("fmi2GetReal(costly) returned fmi2Error at t = 10.5 s")),
        "{s}"
    );
    assert!(std::fs::read_to_string(out.join("fmu.log")).expect("log").contains("costly cannot be computed"));
}

#[test]
fn an_fmu_terminating_between_rows_keeps_the_rows_of_every_point_before() {
    let dir = tempfile::tempdir().expect("tempdir");
    // a asks to terminate in the step from t = 10 s (n = 40, not a row of every 7th point).
    let mut runs = Vec::new();
    for every in ["1", "7"] {
        let extra = [
            "--set",
            "a.stop_at=10.1",
            "--record",
            "a.y",
            "--record",
            "a.costly",
            "--record",
            "b.u",
            "--record-every",
            every,
        ];
        let (o, out) = run_probe_pair(dir.path(), every, "25", &extra);
        assert!(o.status.success(), "{}", text(&o));
        let s = summary(&out);
        assert_eq!(
            (&s["status"], &s["steps_done"], &s["final_time"]),
            (&"terminated".into(), &40.into(), &10.0.into()),
            "{s}"
        );
        assert_eq!(s["terminated_by"]["instance"], "a");
        assert_eq!(s["variables"]["a.y"]["final"], 41.0, "a.y feeds b.u: read at every point up to t = 10 s");
        runs.push((std::fs::read_to_string(out.join("results.csv")).expect("csv"), s));
    }
    // The rows without a.costly (which counts its reads, so it differs by design).
    let rows = |csv: &str| {
        csv.lines()
            .map(|l| l.split(',').enumerate().filter(|(i, _)| *i != 2).map(|(_, x)| x.to_owned()).collect())
            .collect::<Vec<Vec<_>>>()
    };
    let all = rows(&runs[0].0);
    assert_eq!(all[0], ["time", "a.y", "b.u"]);
    assert_eq!(all.len(), 1 + 41, "rows up to t = 10 s, where the run ends");
    let picked: Vec<_> =
        std::iter::once(&all[0]).chain((0..=40).filter(|n| n % 7 == 0).map(|n| &all[1 + n])).cloned().collect();
    assert_eq!(rows(&runs[1].0), picked, "no row at t = 10 s with every 7th point, as before");
    let (h, every7) = read_csv(&dir.path().join("7").join("results.csv"));
    assert_eq!(column(&h, &every7, "a.costly"), vec![1.0, 2.0, 3.0, 4.0, 5.0, 6.0], "read for the rows only");
    // `final` of a record-only variable is its value in the last row.
    assert_eq!(runs[1].1["variables"]["a.costly"]["final"], 6.0);
}

#[test]
fn the_plan_reads_connection_sources_every_step_and_record_only_variables_for_rows() {
    use master::connections::{ConnectionSpec, Connections, ConnectionsFile};
    use master::stepping::{FirstInputs, Order, Reading, Schedule, SimOptions, Simulation};
    let mut system = master::system::System::default();
    system.add(Some("osc"), &fmu("oscillator")).expect("osc");
    system.add(Some("gain"), &fmu("wide")).expect("gain");
    let spec = |from: &str, to: &str| ConnectionSpec { from: from.into(), to: to.into() };
    let file = ConnectionsFile {
        equal_names: false,
        connections: vec![spec("osc.x", "gain.u[1]"), spec("gain.y[1]", "osc.F")],
    };
    let connections = Connections::build(&system, Some(&file)).expect("connections");
    let r = |name: &str| system.resolve(name, false).expect(name);
    let record: Vec<_> =
        ["osc.x", "osc.energy", "osc.steps", "osc.F", "gain.y[1]", "gain.y[2]"].iter().map(|n| r(n)).collect();
    let options = SimOptions {
        schedule: Schedule::new(0.0, 1.0, 0.01).expect("schedule"),
        tolerance: None,
        order: Order::Jacobi,
        first_inputs: FirstInputs::Outputs,
        set_all_inputs: false,
        debug_logging: false,
    };
    let logs = master::fmu_log::LogHub::new(None, true).expect("logs");
    let mut sim = Simulation::new(&system, &connections, &record, options, &logs).expect("instantiated");
    for (name, reading) in [
        ("osc.x", Some(Reading::EveryStep)),
        ("gain.y[1]", Some(Reading::EveryStep)),
        ("osc.energy", Some(Reading::Recorded)),
        ("osc.steps", Some(Reading::Recorded)),
        ("osc.F", Some(Reading::Recorded)),
        ("gain.y[2]", Some(Reading::Recorded)),
        ("osc.v", None),
    ] {
        assert_eq!(sim.reading(r(name)), reading, "{name}");
    }
    sim.initialize(&system, &[]).expect("initialized");
    let value = |sim: &Simulation, name: &str| sim.bus.number(sim.slot(r(name)).expect(name));
    let (x0, steps0) = (value(&sim, "osc.x"), value(&sim, "osc.steps"));
    assert_eq!((x0, steps0), (1.0, 0.0), "both read at t0");
    for _ in 0..5 {
        assert_eq!(sim.step().expect("a step"), None);
    }
    assert_ne!(value(&sim, "osc.x"), x0, "a source is read after every step");
    assert_eq!(value(&sim, "osc.steps"), 0.0, "a record-only variable is not read by a step");
    sim.read_recorded().expect("read");
    assert_eq!(value(&sim, "osc.steps"), 50.0, "5 steps of 10 internal steps, read for the row");
}

/// The probe's piecewise constant outputs r_out, i_out, b_out at time `t` (tests/probe_fmu.c), k = ⌊t⌋.
fn probe_slow_outputs(t: f64) -> (f64, i32, bool) {
    let k = t.floor() as i32;
    let r = [1.5, -0.0, 0.0, f64::NAN].get((k % 4) as usize).copied().unwrap_or(f64::NAN);
    (r, 10 + k / 2, k % 3 == 0)
}

#[test]
fn an_input_is_set_only_when_its_value_changed_unless_set_all_inputs() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (fmu, _) = probe_pair(dir.path());
    // a.y and b.y count their reads (a new value every step); r_out, i_out, b_out change once per second
    // (every 4th step): 1.5, -0.0, 0.0, NaN, … (a change only bit for bit; a NaN held), 10 + k/2, k mod 3 = 0.
    let json = dir.path().join("slow.json");
    std::fs::write(
        &json,
        r#"[{"from": "a.y", "to": "b.u"}, {"from": "b.y", "to": "a.u"},
            {"from": "a.r_out", "to": "b.r"}, {"from": "a.i_out", "to": "b.i"}, {"from": "a.b_out", "to": "b.b"}]"#,
    )
    .expect("write");
    let (a, b) = (format!("a={}", fmu.display()), format!("b={}", fmu.display()));
    let (h, steps) = (0.25, 28usize);
    let same = |x: f64, y: f64| x.to_bits() == y.to_bits();
    for (order, first, set_all) in [
        ("jacobi", "outputs", false),
        ("jacobi", "zero", false),
        ("gauss-seidel", "outputs", false),
        ("jacobi", "outputs", true),
        ("jacobi", "zero", true),
    ] {
        let name = format!("{order}-{first}-{set_all}");
        let out = dir.path().join(&name);
        let mut args = vec![
            "run",
            &a,
            &b,
            "--connections",
            p(&json),
            "--step",
            "0.25",
            "--stop",
            "7",
            "--no-plots",
            "--out",
            p(&out),
        ];
        args.extend(["--order", order, "--first-step-inputs", first]);
        for v in ["b.u", "b.r", "b.i", "b.b", "b.u_sets", "b.r_sets", "b.i_sets", "b.b_sets"] {
            args.extend(["--record", v]);
        }
        if set_all {
            args.push("--set-all-inputs");
        }
        let o = master(&args);
        assert!(o.status.success(), "{name}: {}", text(&o));
        let (hd, rows) = read_csv(&out.join("results.csv"));
        assert_eq!(rows.len(), steps + 1, "{name}");
        // What the master offers b in the step from t_n: Jacobi a's outputs at t_n (0, 0, false in the first
        // step with zero first-step inputs), Gauss-Seidel those at t_{n+1} (a has stepped).
        let offered: Vec<(f64, i32, bool)> = (0..steps)
            .map(|n| match (order, first, n) {
                ("jacobi", "zero", 0) => (0.0, 0, false),
                ("jacobi", ..) => probe_slow_outputs(n as f64 * h),
                _ => probe_slow_outputs((n + 1) as f64 * h),
            })
            .collect();
        let (r_sets, i_sets, b_sets) =
            (column(&hd, &rows, "b.r_sets"), column(&hd, &rows, "b.i_sets"), column(&hd, &rows, "b.b_sets"));
        let (r, i, bb) = (column(&hd, &rows, "b.r"), column(&hd, &rows, "b.i"), column(&hd, &rows, "b.b"));
        // With first-step inputs from the outputs, b (fed by a only, read after it) gets a's outputs at t0 before
        // its own are read: every input of b is set once at t0, and that is the value set before step 0.
        let at_t0 = (first == "outputs").then(|| probe_slow_outputs(0.0));
        let mut expected = [if at_t0.is_some() { 1.0 } else { 0.0 }; 3];
        assert_eq!([r_sets[0], i_sets[0], b_sets[0]], expected, "{name}: sets at t0");
        for n in 0..steps {
            // Row n + 1: b has been set in the steps 0..=n; the first set (and with --set-all-inputs every one)
            // sets every input, the others those that differ from the value set before (bit for bit).
            let (x, prev) = (offered[n], n.checked_sub(1).and_then(|m| offered.get(m)).copied().or(at_t0));
            let changed = prev.map_or([true; 3], |(pr, pi, pb)| [!same(x.0, pr), x.1 != pi, x.2 != pb]);
            for (e, c) in expected.iter_mut().zip(changed) {
                *e += f64::from(u8::from(set_all || c));
            }
            assert_eq!(
                [r_sets[n + 1], i_sets[n + 1], b_sets[n + 1]],
                expected,
                "{name}: sets of b.r, b.i, b.b up to t = {}",
                n as f64 * h
            );
            // The input b holds is the one offered, whether it was set again or not.
            assert!(
                same(r[n + 1], x.0) || (r[n + 1].is_nan() && x.0.is_nan()),
                "{name}, n = {n}: b.r = {} ≠ {}",
                r[n + 1],
                x.0
            );
            assert_eq!((i[n + 1], bb[n + 1]), (f64::from(x.1), f64::from(u8::from(x.2))), "{name}, n = {n}");
        }
        // b.u is fed by a.y, a new value every step: set in every step either way, and at t0 with first-step
        // inputs from the outputs, where Jacobi's first step then offers the same a.y again (set only with
        // --set-all-inputs).
        let u_sets: Vec<f64> = (0..=steps)
            .map(|n| match (order, first, set_all) {
                (_, "zero", _) => n as f64,
                ("jacobi", _, false) => n.max(1) as f64,
                _ => (n + 1) as f64,
            })
            .collect();
        let b_u_sets = column(&hd, &rows, "b.u_sets");
        assert_eq!(b_u_sets, u_sets, "{name}");
        if set_all {
            let all = if at_t0.is_some() { steps + 1 } else { steps };
            assert_eq!(expected, [all as f64; 3], "{name}: every input set every step");
        } else if (order, first) == ("jacobi", "outputs") {
            // r changes at k = 1 … 6 (-0.0 → 0.0 included, NaN → NaN not), i at k = 2, 4, 6, b at k = 1, 3, 4, 6.
            assert_eq!(expected, [7.0, 4.0, 5.0], "{name}");
        } else if (order, first) == ("jacobi", "zero") {
            // The zero first step sets 0, 0, false; the second sets a's outputs (1.5, 10, true): one more each.
            assert_eq!(expected, [8.0, 5.0, 6.0], "{name}");
        }
        let s = summary(&out);
        assert_eq!(s["experiment"]["set_all_inputs"], set_all, "{name}");
        // a.u is set in every step; b's four inputs are offered at t0 too with first-step inputs from the outputs.
        let set = steps as f64 + b_u_sets[steps] + expected.iter().sum::<f64>();
        let offered = 5 * steps + if at_t0.is_some() { 4 } else { 0 };
        assert_eq!(
            s["input_values"],
            serde_json::json!({"offered": offered, "set": set as u64}),
            "{name}: a.u, b.u and b.r, b.i, b.b"
        );
    }
}

#[test]
fn skipping_unchanged_inputs_gives_the_rows_of_setting_all_bit_for_bit() {
    let (osc, wide, arm, pd) = (fmu("oscillator"), fmu("wide"), fmu("arm"), fmu("pd"));
    let dir = tempfile::tempdir().expect("tempdir");
    let json = dir.path().join("chain.json");
    std::fs::write(&json, CHAIN_JSON).expect("write");
    let (o, g) = (format!("osc={}", osc.display()), format!("gain={}", wide.display()));
    let chain = [
        "run",
        &o,
        &g,
        "--connections",
        p(&json),
        "--stop",
        "2",
        "--step",
        "0.01",
        "--set",
        "gain.gain=-20",
        "--record",
        "osc.*",
    ];
    let chain = [&chain[..], &["--record", "gain.*"]].concat();
    let pair =
        ["run", "--plant", p(&arm), "--controller", p(&pd), "--stop", "2", "--step", "0.001", "--record-every", "10"];
    for (name, base) in [("chain", &chain[..]), ("arm-pd", &pair[..])] {
        for (order, first) in [("jacobi", "outputs"), ("gauss-seidel", "outputs"), ("jacobi", "zero")] {
            let mut csvs = Vec::new();
            let mut counts = Vec::new();
            for set_all in [false, true] {
                let out = dir.path().join(format!("{name}-{order}-{first}-{set_all}"));
                let mut args =
                    [base, &["--order", order, "--first-step-inputs", first, "--no-plots", "--out", p(&out)]].concat();
                if set_all {
                    args.push("--set-all-inputs");
                }
                let run = master(&args);
                assert!(run.status.success(), "{name} {order} {first} {set_all}: {}", text(&run));
                csvs.push(std::fs::read(out.join("results.csv")).expect("csv"));
                let s = summary(&out);
                counts.push((s["input_values"]["offered"].as_u64(), s["input_values"]["set"].as_u64()));
            }
            assert!(csvs[0] == csvs[1], "{name}, {order}, first-step inputs {first}: the CSVs differ");
            let ((offered, set), (offered_all, set_all)) = (counts[0], counts[1]);
            assert!(offered.is_some() && offered == offered_all && set_all == offered, "{name}: {counts:?}");
            assert!(set <= offered, "{name}: {counts:?}");
        }
    }
}
