//! Every quantity against `reference/lwr/fixtures.json` (Pinocchio on `lwr_mdh.urdf`, cross-checked
//! by an independent numpy MDH implementation): 50 cases, 25 per robot.
//!
//! Error measure per quantity and case: ‖ours − ref‖∞ / ‖ref‖∞ (max-norm relative error), with an
//! absolute floor of 1e-12 on the denominator for the exactly-zero references (J̇q̇ at rest).

use lwr::{aba, crba, jacobian, jdot, kinematics, rnea, Data, Model, Robot, Vector7};
use serde::Deserialize;

#[derive(Deserialize)]
struct Case {
    name: String,
    robot: String,
    q: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    tau: Vec<f64>,
    #[serde(rename = "tool_R")]
    tool_r: Vec<Vec<f64>>,
    tool_p: Vec<f64>,
    #[serde(rename = "J")]
    j: Vec<Vec<f64>>,
    #[serde(rename = "Jdot_qd")]
    jdot_qd: Vec<f64>,
    #[serde(rename = "M")]
    m: Vec<Vec<f64>>,
    #[serde(rename = "H")]
    h: Vec<f64>,
    g: Vec<f64>,
    tau_rnea: Vec<f64>,
    qdd_aba: Vec<f64>,
}

#[derive(Deserialize)]
struct Fixtures {
    cases: Vec<Case>,
}

const TOL: f64 = 1e-9;

fn load() -> Fixtures {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../reference/lwr/fixtures.json");
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("cannot read {path}: {e}"));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("cannot parse {path}: {e}"))
}

fn rel_err<'a>(ours: impl Iterator<Item = f64>, reference: impl Iterator<Item = &'a f64>) -> f64 {
    let (mut diff, mut norm) = (0.0f64, 0.0f64);
    for (a, b) in ours.zip(reference) {
        diff = diff.max((a - b).abs());
        norm = norm.max(b.abs());
    }
    diff / norm.max(1e-12)
}

/// Row-major iteration over an nalgebra matrix.
fn rows<const R: usize, const C: usize>(m: &nalgebra::SMatrix<f64, R, C>) -> impl Iterator<Item = f64> + '_ {
    (0..R).flat_map(move |i| (0..C).map(move |j| m[(i, j)]))
}

fn v7(x: &[f64]) -> Vector7 {
    Vector7::from_iterator(x.iter().copied())
}

#[test]
fn fixtures_match_pinocchio_for_both_robots() {
    let fx = load();
    assert_eq!(fx.cases.len(), 50);
    let cutter = Model::lwr4_cutter();
    let puller = Model::lwr4_puller();
    let mut worst: Vec<(&str, f64, String)> = Vec::new();
    let mut seen = [0usize; 2];
    for c in &fx.cases {
        let (model, idx) = match c.robot.as_str() {
            "cutter" => (&cutter, 0),
            "puller" => (&puller, 1),
            other => panic!("unknown robot {other}"),
        };
        seen[idx] += 1;
        let mut data = Data::new(model);
        let (q, qd, qdd, tau) = (v7(&c.q), v7(&c.qd), v7(&c.qdd), v7(&c.tau));
        let mut errs: Vec<(&str, f64)> = Vec::new();

        let tool = *kinematics::forward(model, &mut data, &q);
        errs.push(("tool_R", rel_err(rows(&tool.rotation), c.tool_r.iter().flatten())));
        errs.push(("tool_p", rel_err(tool.translation.iter().copied(), c.tool_p.iter())));
        let j = *jacobian::tool_jacobian(model, &mut data, &q);
        errs.push(("J", rel_err(rows(&j), c.j.iter().flatten())));
        let jd = jdot::tool_jdot_qd(model, &mut data, &q, &qd);
        errs.push(("Jdot_qd", rel_err(jd.iter().copied(), c.jdot_qd.iter())));
        let m = *crba::mass_matrix(model, &mut data, &q);
        errs.push(("M", rel_err(rows(&m), c.m.iter().flatten())));
        let h = rnea::nonlinear_effects(model, &mut data, &q, &qd);
        errs.push(("H", rel_err(h.iter().copied(), c.h.iter())));
        let g = rnea::gravity(model, &mut data, &q);
        errs.push(("g", rel_err(g.iter().copied(), c.g.iter())));
        let t = rnea::rnea(model, &mut data, &q, &qd, &qdd, None);
        errs.push(("tau_rnea", rel_err(t.iter().copied(), c.tau_rnea.iter())));
        let a = aba::aba(model, &mut data, &q, &qd, &tau, None);
        errs.push(("qdd_aba", rel_err(a.iter().copied(), c.qdd_aba.iter())));
        let fd = lwr::forward_dynamics::forward_dynamics_cholesky(model, &mut data, &q, &qd, &tau, None)
            .expect("A is positive definite");
        errs.push(("qdd_cholesky", rel_err(fd.iter().copied(), c.qdd_aba.iter())));

        // The combined call gives the same numbers.
        let mut all = Data::new(model);
        all.update_all(model, &q, &qd);
        errs.push(("update_all.tool_p", rel_err(all.tool.translation.iter().copied(), c.tool_p.iter())));
        errs.push(("update_all.J", rel_err(rows(&all.jacobian), c.j.iter().flatten())));
        errs.push(("update_all.Jdot_qd", rel_err(all.jdot_qd.iter().copied(), c.jdot_qd.iter())));
        errs.push(("update_all.M", rel_err(rows(&all.mass_matrix), c.m.iter().flatten())));
        errs.push(("update_all.H", rel_err(all.nonlinear_effects.iter().copied(), c.h.iter())));
        // The kinematics-only pass, and the inverse dynamics on its frames.
        let mut kin = Data::new(model);
        kin.update_kinematics(model, &q, &qd);
        errs.push(("update_kinematics.tool_p", rel_err(kin.tool.translation.iter().copied(), c.tool_p.iter())));
        errs.push(("update_kinematics.J", rel_err(rows(&kin.jacobian), c.j.iter().flatten())));
        errs.push(("update_kinematics.Jdot_qd", rel_err(kin.jdot_qd.iter().copied(), c.jdot_qd.iter())));
        let t = rnea::rnea_from_frames(model, &mut kin, &qd, &qdd, None);
        errs.push(("rnea_from_frames", rel_err(t.iter().copied(), c.tau_rnea.iter())));

        for (what, e) in errs {
            if worst.iter().all(|(w, _, _)| *w != what) {
                worst.push((what, 0.0, String::new()));
            }
            if let Some(entry) = worst.iter_mut().find(|(w, _, _)| *w == what) {
                if e > entry.1 {
                    entry.1 = e;
                    entry.2 = c.name.clone();
                }
            }
            assert!(e <= TOL, "{}: {what} relative error {e:.3e} > {TOL:.0e}", c.name);
        }
    }
    assert_eq!(seen, [25, 25]);
    for (what, e, case) in &worst {
        println!("{what:>20}: worst relative error {e:.2e} ({case})");
    }
}

#[test]
fn initial_configurations_reach_their_json_tool_poses() {
    let p = lwr::Params::lwr4();
    for robot in Robot::ALL {
        let model = Model::lwr4_robot(robot);
        let mut data = Data::new(&model);
        let ic = match robot {
            Robot::Cutter => &p.initial_configurations.cutter,
            Robot::Puller => &p.initial_configurations.puller,
        };
        let tool = kinematics::forward(&model, &mut data, &robot.initial_configuration());
        let dp = (tool.translation - lwr::Vector3::from(ic.tool_point)).amax();
        assert!(dp < 1e-12, "{robot:?}: tool point off by {dp:e}");
        let r_init = lwr::Matrix3::new(-1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0); // eq. (12)
        assert!((tool.rotation - r_init).amax() < 1e-12);
    }
}
