//! The `"scenario"` key of an experiment's `summary.json`: its metrics (docs/design.md §6) and how it was run.
//! Distances in mm, forces in N, positions in m, times in s; a metric without samples is `null`.

use super::metrics::{Dist, Force, Metrics, Passage, PULL};
use super::Sequence;
use crate::summary::Summary;
use serde::Serialize;
use std::collections::BTreeMap;

/// A run's summary with the scenario's metrics added.
#[derive(Debug, Serialize)]
pub struct WithScenario<'a> {
    #[serde(flatten)]
    pub run: &'a Summary,
    pub scenario: &'a ScenarioSummary,
}

/// The experiment's metrics and set-up.
#[derive(Debug, Clone, Serialize)]
pub struct ScenarioSummary {
    #[serde(flatten)]
    pub metrics: MetricsSummary,
    /// `exp1` or `exp2`.
    pub experiment: String,
    /// Stop time: the controller's sequence and the margin (s).
    pub stop: f64,
    /// The controller's phase durations (s) and passages.
    pub sequence: Sequence,
    /// The experiment's SVG figures.
    pub figures: Vec<String>,
    /// Size of its results.csv.
    pub csv_bytes: u64,
}

#[derive(Debug, Clone, Serialize)]
pub struct MetricsSummary {
    /// Links intact at t0, after each passage, at the end.
    pub links_intact_initial: f64,
    pub links_intact_after_passage: Vec<f64>,
    pub links_intact_final: f64,
    pub final_opening_mm: f64,
    /// The puller's tool-point y at the first and last rows.
    pub puller_y_initial_m: f64,
    pub puller_y_final_m: f64,
    /// Wall-clock time of the stepping, and simulated over wall time.
    pub wall_time_s: f64,
    pub real_time_factor: f64,
    /// Over the cuts of every passage.
    pub cut: CutSummary,
    pub passages: Vec<PassageSummary>,
    /// What each metric measures, in words.
    /// Whether the controller found every passage's plan feasible (its `plan_feasible` output); absent when
    /// not recorded.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub plan_feasible: Option<bool>,
    pub definitions: BTreeMap<&'static str, &'static str>,
}

#[derive(Debug, Clone, Serialize)]
pub struct CutSummary {
    pub distance_to_guide_line: DistSummary,
    pub distance_to_surface_at_knife_depth: DistSummary,
    pub distance_to_controller_guide: DistSummary,
    pub pull_force: ForceSummary,
    /// The pull over the cuts before the last passage's (during the last, B comes free).
    pub pull_force_passages_before_last: ForceSummary,
    pub max_excursion_mm: f64,
    /// g/2 + d.
    pub layer_half_width_mm: f64,
    /// max_excursion_mm ≤ layer_half_width_mm.
    pub within_layer: bool,
    pub open_layer_margin_mm: f64,
    /// open_layer_margin_mm ≤ 0.
    pub within_open_layer: bool,
}

#[derive(Debug, Clone, Serialize)]
pub struct PassageSummary {
    /// 1 to 5.
    pub passage: u32,
    pub links_intact_after: f64,
    pub puller_y_after_m: f64,
    /// Time of the passage's first and last cut sample.
    pub cut_start_s: f64,
    pub cut_end_s: f64,
    pub cut_samples: usize,
    pub distance_to_guide_line: DistSummary,
    pub distance_to_surface_at_knife_depth: DistSummary,
    pub distance_to_controller_guide: DistSummary,
    pub pull_force: ForceSummary,
    pub open_layer_margin_mm: f64,
}

/// A distance over the samples.
#[derive(Debug, Clone, Copy, Serialize)]
pub struct DistSummary {
    pub rms_mm: f64,
    pub max_mm: f64,
    pub samples: usize,
}

/// The pull over the samples, against the set point [`PULL`].
#[derive(Debug, Clone, Copy, Serialize)]
pub struct ForceSummary {
    pub mean_n: f64,
    /// Largest |f − 100 N|, in N and in % of 100 N.
    pub max_deviation_n: f64,
    pub max_deviation_pct: f64,
    pub samples: usize,
}

const DEFINITIONS: [(&str, &str); 7] = [
    (
        "distance_to_guide_line",
        "perpendicular xy distance from the knife tip to the current guide line defined from the plant alone (docs/design.md §3): per column the midpoint of the top intact link, piecewise linear in x, at the knife's x",
    ),
    ("distance_to_surface_at_knife_depth", "perpendicular xy distance to the aponeurosis surface y(x, z) interpolated on all 130 link midpoints at the knife's x and z"),
    ("distance_to_controller_guide", "perpendicular xy distance to the controller's latest camera fit y = a2 x² + a1 x + a0 (guide.a*)"),
    ("samples", "phase 3 (cut) rows of results.csv with the knife inside the links' x range"),
    ("pull_force", "plant.puller.wrench[2] during the cuts"),
    ("max_excursion_mm", "largest distance_to_surface_at_knife_depth, against g/2 + d = layer_half_width_mm (closed layer)"),
    (
        "open_layer_margin_mm",
        "largest distance_to_surface_at_knife_depth − (g/2 + opening/2 + d): the layer widens by the opening as it is cut; ≤ 0 means within it",
    ),
];

/// No samples: NaN, written as null.
fn if_any(n: usize, v: f64) -> f64 {
    if n == 0 {
        f64::NAN
    } else {
        v
    }
}

impl From<&Dist> for DistSummary {
    fn from(d: &Dist) -> DistSummary {
        DistSummary { rms_mm: d.rms() * 1e3, max_mm: if_any(d.n, d.max * 1e3), samples: d.n }
    }
}

impl From<&Force> for ForceSummary {
    fn from(f: &Force) -> ForceSummary {
        ForceSummary {
            mean_n: f.mean(),
            max_deviation_n: if_any(f.n, f.max_dev),
            max_deviation_pct: if_any(f.n, f.max_dev / PULL * 100.0),
            samples: f.n,
        }
    }
}

impl From<&Passage> for PassageSummary {
    fn from(p: &Passage) -> PassageSummary {
        PassageSummary {
            passage: p.passage,
            links_intact_after: p.links_intact_after,
            puller_y_after_m: p.puller_y_after,
            cut_start_s: p.cut_start,
            cut_end_s: p.cut_end,
            cut_samples: p.cut_samples,
            distance_to_guide_line: (&p.to_guide).into(),
            distance_to_surface_at_knife_depth: (&p.to_surface).into(),
            distance_to_controller_guide: (&p.to_controller).into(),
            pull_force: (&p.force).into(),
            open_layer_margin_mm: p.open_layer_margin * 1e3,
        }
    }
}

impl From<&Metrics> for MetricsSummary {
    fn from(m: &Metrics) -> MetricsSummary {
        MetricsSummary {
            links_intact_initial: m.links_intact_initial,
            links_intact_after_passage: m.passages.iter().map(|p| p.links_intact_after).collect(),
            links_intact_final: m.links_intact_final,
            final_opening_mm: m.final_opening * 1e3,
            puller_y_initial_m: m.puller_y_initial,
            puller_y_final_m: m.puller_y_final,
            wall_time_s: m.wall_time,
            real_time_factor: m.real_time_factor,
            cut: CutSummary {
                distance_to_guide_line: (&m.to_guide).into(),
                distance_to_surface_at_knife_depth: (&m.to_surface).into(),
                distance_to_controller_guide: (&m.to_controller).into(),
                pull_force: (&m.force).into(),
                pull_force_passages_before_last: (&m.force_before_last).into(),
                max_excursion_mm: m.max_excursion * 1e3,
                layer_half_width_mm: m.layer_half_width * 1e3,
                within_layer: m.within_layer,
                open_layer_margin_mm: m.open_layer_margin * 1e3,
                within_open_layer: m.within_open_layer,
            },
            passages: m.passages.iter().map(PassageSummary::from).collect(),
            plan_feasible: m.plan_feasible,
            definitions: DEFINITIONS.into_iter().collect(),
        }
    }
}
