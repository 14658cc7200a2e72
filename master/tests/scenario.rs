//! A shortened scenario through the library API: experiment 2, passage 1 only (the controller's
//! `passages` = 1, 9 s + the margin), on the packed plant and controller FMUs of target/fmu
//! (scripts/test.sh packs them before `cargo test`).

use master::scenario::{metrics, run_experiment, Scenario};
use std::path::PathBuf;

fn packed(id: &str) -> PathBuf {
    let f = xtask::find(id).unwrap_or_else(|e| panic!("no FMU crate `{id}`: {e}"));
    let path = xtask::fmu_path(f);
    assert!(path.is_file(), "{} is missing: run `cargo run -p xtask -- pack` (scripts/test.sh does) before `cargo test`", path.display());
    path
}

#[test]
fn passage_one_cuts_the_top_two_layers_holds_the_pull_and_tracks_the_surface() {
    let out = tempfile::tempdir().expect("tempdir");
    let mut s = Scenario::new(packed("plant"), packed("controller"), "exp2", out.path().to_owned());
    s.passages = Some(1);
    let o = run_experiment(&s).expect("the scenario runs");
    let m = &o.metrics;
    eprintln!("{}", m.one_line());
    assert_eq!(m.passages.len(), 1);
    assert!((m.final_time - 10.0).abs() < 1e-9, "9 s for one passage + 1 s margin, got {}", m.final_time);

    // The top two layers (26 links) are cut, no others.
    assert_eq!(m.passages[0].links_intact_after, 104.0, "{}", m.one_line());
    let text = std::fs::read_to_string(out.path().join("results.csv")).expect("results.csv");
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().expect("header").split(',').collect();
    let last: Vec<&str> = lines.rfind(|l| !l.is_empty()).expect("rows").split(',').collect();
    for c in 0..metrics::COLUMNS {
        for l in 0..metrics::LAYERS {
            let k = c * metrics::LAYERS + l + 1;
            let col = header.iter().position(|h| *h == format!("plant.link[{k}].intact")).expect("intact column");
            let intact = last[col] == "1";
            assert_eq!(intact, l >= 2, "link {k} (column {c}, layer {l}): intact = {intact}");
        }
    }

    // The pull holds 100 N ± 5 % during the cut.
    let p = &m.passages[0];
    assert!(p.cut_samples > 300, "a 4 s cut recorded every 10 ms, got {} samples", p.cut_samples);
    assert!(p.force.max_dev <= 5.0, "pull during the cut: mean {} N, max deviation {} N", p.force.mean(), p.force.max_dev);

    // The knife tracks the aponeurosis surface.
    assert!(p.to_surface.n > 200 && p.to_guide.n > 200, "{} / {} samples inside the link grid", p.to_surface.n, p.to_guide.n);
    assert!(p.to_surface.max < 4e-3, "max knife–surface distance {} mm", p.to_surface.max * 1e3);
    assert!(p.to_guide.max < 4e-3, "max knife–guide line distance {} mm", p.to_guide.max * 1e3);
    assert!(m.within_layer && m.within_open_layer);

    // summary.json carries the scenario metrics.
    let summary: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).expect("summary")).expect("JSON");
    let sc = &summary["scenario"];
    assert_eq!(sc["links_intact_after_passage"][0], 104.0);
    for key in ["distance_to_guide_line", "distance_to_surface_at_knife_depth", "distance_to_controller_guide"] {
        assert!(sc["cut"][key]["rms_mm"].is_number() && sc["cut"][key]["max_mm"].is_number(), "scenario.cut.{key} missing: {sc}");
    }
    assert!(sc["cut"]["pull_force"]["mean_n"].is_number() && sc["cut"]["pull_force"]["max_deviation_n"].is_number());
    for key in ["max_excursion_mm", "within_layer", "open_layer_margin_mm", "within_open_layer"] {
        assert!(!sc["cut"][key].is_null(), "scenario.cut.{key} missing: {sc}");
    }
    for key in ["final_opening_mm", "wall_time_s", "real_time_factor", "passages", "figures"] {
        assert!(!sc[key].is_null(), "scenario.{key} missing");
    }
    for f in ["exp2-paths.svg", "exp2-force.svg", "exp2-links.svg"] {
        assert!(out.path().join(f).is_file(), "{f} drawn");
    }
}
