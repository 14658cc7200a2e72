//! The scenario through the library API on the packed plant and controller FMUs of target/fmu
//! (scripts/test.sh packs them before `cargo test`): experiment 2 with passage 1 only (the controller's
//! `passages` = 1, 9 s + the margin), and both experiments in full.

use crate::common;

use common::packed;
use master::scenario::{run_experiment, Scenario};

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
    for c in 0..cell_interface::grid::COLUMNS {
        for l in 0..cell_interface::grid::LAYERS {
            let k = cell_interface::grid::link(c, l) + 1;
            let col = header.iter().position(|h| *h == format!("plant.truth.link[{k}].intact")).expect("intact column");
            let intact = last[col] == "1";
            assert_eq!(intact, l >= 2, "link {k} (column {c}, layer {l}): intact = {intact}");
        }
    }

    // The pull holds 100 N ± 5 % during the cut.
    let p = &m.passages[0];
    assert!(p.cut_samples > 300, "a 4 s cut recorded every 10 ms, got {} samples", p.cut_samples);
    assert!(
        p.force.max_dev <= 5.0,
        "pull during the cut: mean {} N, max deviation {} N",
        p.force.mean(),
        p.force.max_dev
    );

    // The knife tracks the aponeurosis surface.
    assert!(
        p.to_surface.n > 200 && p.to_guide.n > 200,
        "{} / {} samples inside the link grid",
        p.to_surface.n,
        p.to_guide.n
    );
    assert!(p.to_surface.max < 4e-3, "max knife–surface distance {} mm", p.to_surface.max * 1e3);
    assert!(p.to_guide.max < 4e-3, "max knife–guide line distance {} mm", p.to_guide.max * 1e3);
    assert!(m.within_layer && m.within_open_layer);

    // summary.json carries the scenario metrics.
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.path().join("summary.json")).expect("summary"))
            .expect("JSON");
    let sc = &summary["scenario"];
    assert_eq!(sc["links_intact_after_passage"][0], 104.0);
    for key in ["distance_to_guide_line", "distance_to_surface_at_knife_depth", "distance_to_controller_guide"] {
        assert!(
            sc["cut"][key]["rms_mm"].is_number() && sc["cut"][key]["max_mm"].is_number(),
            "scenario.cut.{key} missing: {sc}"
        );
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

/// Both of the paper's experiments in full (five passages, 46 s each; about 10 s in the dev profile),
/// against the expectations of docs/design.md §6 that the physics allows (docs/results.md says why the pull
/// cannot hold 100 N to the last link of passage 5: the remaining links need more travel than the
/// puller's dead zone gives).
#[test]
fn both_experiments_in_full_cut_every_link_and_the_local_update_tracks_closer() {
    let out = tempfile::tempdir().expect("tempdir");
    let outcomes = master::scenario::run_paper(&packed("plant"), &packed("controller"), out.path(), true)
        .expect("both experiments run");
    let (e1, e2) = (&outcomes[0].metrics, &outcomes[1].metrics);
    eprintln!("exp1: {}\nexp2: {}", e1.one_line(), e2.one_line());
    for m in [e1, e2] {
        assert_eq!(m.passages.len(), 5);
        // each passage cuts exactly its two layers, and every link is cut after passage 5
        let after: Vec<f64> = m.passages.iter().map(|p| p.links_intact_after).collect();
        assert_eq!(after, [104.0, 78.0, 52.0, 26.0, 0.0], "{}", m.one_line());
        // the pull holds 100 N ± 5 % during the cuts of passages 1-4
        for p in &m.passages[..4] {
            assert!(p.force.max_dev <= 5.0, "passage {}: pull deviation {} N", p.passage, p.force.max_dev);
        }
        // the knife stays within the layer as it opens, and within the closed layer (g/2 + d) in passages
        // 1-4 (in passage 5 the freed B slides away from the knife)
        assert!(m.within_open_layer, "open-layer margin {} mm", m.open_layer_margin * 1e3);
        for p in &m.passages[..4] {
            assert!(
                p.to_surface.max <= m.layer_half_width,
                "passage {}: knife {} mm from the surface",
                p.passage,
                p.to_surface.max * 1e3
            );
        }
    }
    // the local update keeps the knife closer to the current guide line, passage by passage, by a margin
    // (the smallest gain, passage 4, is 27 %)
    for (p1, p2) in e1.passages.iter().zip(&e2.passages) {
        let (r1, r2) = (p1.to_guide.rms() * 1e3, p2.to_guide.rms() * 1e3);
        assert!(r2 < 0.8 * r1, "passage {}: RMS to the guide line exp2 {r2} vs exp1 {r1} mm", p1.passage);
    }
    for f in ["comparison.svg", "metrics.md", "exp1/summary.json", "exp2/summary.json", "exp2/exp2-paths.svg"] {
        assert!(out.path().join(f).is_file(), "{f} written");
    }
}
