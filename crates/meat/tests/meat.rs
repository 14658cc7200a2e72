//! Reduction, modal file, dynamics, cutting and statics on a coarse mesh (fast in the dev profile),
//! with the default-mesh statics comparison as an ignored test.

use crate::common;

use common::seeded_state;
use std::sync::OnceLock;

use meat::cutting::{cut, instantaneous_cuts, swept_cuts, CutParams, CutTest};
use meat::dynamics::{
    energy, grasp_patch_motion, integrate_verlet, link_end_displacements, link_forces, link_midpoints, mean_opening,
    modal_accelerations,
};
use meat::implicit::implicit_velocity_increment;
use meat::modal_file::ModalData;
use meat::model::MeatModel;
use meat::pipeline::{ReduceParams, Reduction};
use meat::reduction::{in_plane_rigid_motions, ModeKind, MuscleModes};
use meat::state::{MeatState, MeatWorkspace};
use meat::statics::{full_fe_statics, modal_statics, top_layers_cut};

struct Coarse {
    red: Reduction,
    ma: MuscleModes,
    mb: MuscleModes,
    data: ModalData,
}

fn coarse() -> &'static Coarse {
    static C: OnceLock<Coarse> = OnceLock::new();
    C.get_or_init(|| {
        let (red, ma, mb) = common::coarse_reduction();
        let data = red.modal_data(&ma, &mb);
        Coarse { red, ma, mb, data }
    })
}

#[test]
fn b_rigid_modes_are_zero_frequency_and_rigid_in_plane() {
    let c = coarse();
    let fe = &c.red.fe_b;
    assert_eq!(&c.mb.kind[..4], &[ModeKind::Rigid, ModeKind::Rigid, ModeKind::Rigid, ModeKind::Elastic]);
    let w1 = c.mb.omega[3];
    for i in 0..3 {
        assert!(fe.rigid_omega[i].abs() < 1e-6 * w1, "rigid ω {} vs first elastic {w1}", fe.rigid_omega[i]);
    }
    // the unprojected dense solver agrees that K has exactly three zero modes
    let raw = meat::eigen::GeneralizedEigen::solve(&fe.k.to_dense(), &fe.m.to_dense(), &[]).expect("eig");
    assert!(raw.eigenvalues[2].abs() < 1e-8 * raw.eigenvalues[3], "{:?}", &raw.eigenvalues[..4]);
    // each rigid mode is a combination of x, y, yaw and has no z motion
    let nodes = fe.mesh.mesh.nodes.len();
    let basis: Vec<Vec<[f64; 3]>> = in_plane_rigid_motions(&fe.mesh);
    for i in 0..3 {
        let u: Vec<[f64; 3]> = (0..nodes).map(|n| c.mb.node_shape(&fe.dofs, n)[i]).collect();
        // least squares fit on the 3 rigid fields
        let mut ata = nalgebra::Matrix3::<f64>::zeros();
        let mut atb = nalgebra::Vector3::<f64>::zeros();
        for n in 0..nodes {
            for comp in 0..3 {
                for a in 0..3 {
                    atb[a] += basis[a][n][comp] * u[n][comp];
                    for b in 0..3 {
                        ata[(a, b)] += basis[a][n][comp] * basis[b][n][comp];
                    }
                }
            }
        }
        let coef = ata.try_inverse().expect("basis independent") * atb;
        let mut res2 = 0.0;
        let mut nrm2 = 0.0;
        for n in 0..nodes {
            for comp in 0..3 {
                let fit: f64 = (0..3).map(|a| coef[a] * basis[a][n][comp]).sum();
                res2 += (u[n][comp] - fit).powi(2);
                nrm2 += u[n][comp].powi(2);
            }
            assert!(u[n][2].abs() < 1e-12);
        }
        assert!(res2.sqrt() < 1e-9 * nrm2.sqrt(), "mode {i} not rigid");
    }
}

#[test]
fn modes_are_mass_normalized_and_diagonalize_k() {
    let c = coarse();
    for (fe, m) in [(&c.red.fe_a, &c.ma), (&c.red.fe_b, &c.mb)] {
        let n = m.len();
        let cols: Vec<Vec<f64>> = (0..n).map(|j| (0..fe.dofs.n_free).map(|i| m.shapes[(i, j)]).collect()).collect();
        for i in 0..n {
            let mi = fe.m.mul_vec(&cols[i]);
            let ki = fe.k.mul_vec(&cols[i]);
            for (j, cj) in cols.iter().enumerate() {
                let mij: f64 = mi.iter().zip(cj).map(|(a, b)| a * b).sum();
                let kij: f64 = ki.iter().zip(cj).map(|(a, b)| a * b).sum();
                let want_m = if i == j { 1.0 } else { 0.0 };
                let want_k = if i == j { m.omega[i].powi(2) } else { 0.0 };
                assert!((mij - want_m).abs() < 1e-8, "M[{i},{j}] = {mij}");
                let scale = m.omega[n - 1].powi(2);
                assert!((kij - want_k).abs() < 1e-8 * scale, "K[{i},{j}] = {kij} want {want_k}");
            }
        }
    }
}

#[test]
fn link_forces_vanish_at_rest_and_match_stiffness() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let mut s = MeatState::new(&model);
    assert!(link_forces(&model, &s).iter().all(|f| f == &[0.0; 3]));
    s.q[model.n_a] = 1e-3; // first rigid mode of B
    let f = link_forces(&model, &s);
    let (ua, ub) = meat::dynamics::link_end_displacements(&model, &s.q, 5);
    for i in 0..3 {
        assert!((f[5][i] + model.params.link_stiffness * (ub[i] - ua[i])).abs() < 1e-12);
    }
    // generalized link force from K_L equals Σ Gᵀ f over the links
    let mut ws = MeatWorkspace::new(&model);
    let mut m0 = model.clone();
    m0.params.friction = 0.0;
    let acc = modal_accelerations(&m0, &s, &[0.0; 6], &mut ws).to_vec();
    let mut q_link = vec![0.0; model.n_modes()];
    for (l, fl) in f.iter().enumerate() {
        for (cmp, &fc) in fl.iter().enumerate() {
            let k = 3 * l + cmp;
            let (ra, rb) = (k * model.n_a..(k + 1) * model.n_a, k * model.n_b..(k + 1) * model.n_b);
            let (qa, qb) = q_link.split_at_mut(model.n_a);
            for (qi, r) in qa.iter_mut().zip(&model.link_rows_a[ra]) {
                *qi -= r * fc;
            }
            for (qi, r) in qb.iter_mut().zip(&model.link_rows_b[rb]) {
                *qi += r * fc;
            }
        }
    }
    for i in 0..model.n_modes() {
        let want = -model.stiffness[i] * s.q[i] + q_link[i];
        assert!((acc[i] - want).abs() < 1e-9 * (1.0 + want.abs()), "mode {i}: {} vs {want}", acc[i]);
    }
    // mean opening equals the y relative displacement for a pure y translation of B
    let mut s2 = MeatState::new(&model);
    s2.q[model.n_a + 1] = 1e-3;
    let g = grasp_patch_motion(&model, &s2);
    assert!((mean_opening(&model, &s2) - g.displacement[1]).abs() < 1e-9, "rigid shift: opening = patch y");
}

/// A straightforward evaluation (column updates, serial sums), the reference for the kernels: they
/// may differ from it at rounding level only.
fn reference_accelerations(model: &MeatModel, s: &MeatState, w: &[f64; 6], ws: &mut MeatWorkspace) -> Vec<f64> {
    meat::dynamics::update_link_matrix(model, &s.intact, ws);
    let (na, nb) = (model.n_a, model.n_b);
    let n = na + nb;
    let tau = model.params.link_damping / model.params.link_stiffness;
    let mut acc: Vec<f64> = (0..n).map(|i| -model.stiffness[i] * s.q[i] - model.damping[i] * s.v[i]).collect();
    for j in 0..n {
        let xj = s.q[j] + tau * s.v[j];
        for (a, kij) in acc.iter_mut().zip(&ws.link_matrix[j * n..(j + 1) * n]) {
            *a -= kij * xj;
        }
    }
    let vr2 = model.params.friction_velocity.powi(2);
    for (p, nf) in model.friction_normal.iter().enumerate() {
        let rx = &model.friction_rows[(2 * p) * nb..(2 * p + 1) * nb];
        let ry = &model.friction_rows[(2 * p + 1) * nb..(2 * p + 2) * nb];
        let vx: f64 = (0..nb).map(|i| rx[i] * s.v[na + i]).sum();
        let vy: f64 = (0..nb).map(|i| ry[i] * s.v[na + i]).sum();
        let f = -model.params.friction * nf / (vx * vx + vy * vy + vr2).sqrt();
        for i in 0..nb {
            acc[na + i] += rx[i] * f * vx + ry[i] * f * vy;
        }
    }
    for (r, wr) in w.iter().enumerate() {
        for i in 0..nb {
            acc[na + i] += model.grasp_rows[r * nb + i] * wr;
        }
    }
    acc.iter().zip(&model.inv_mass).map(|(a, m)| a * m).collect()
}

#[test]
fn optimized_accelerations_match_reference_and_are_deterministic() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let w = [3.0, 100.0, -2.0, 0.1, -0.2, 0.05];
    for seed in [1, 7, 42] {
        let s = seeded_state(&model, seed, 0.2);
        let mut ws = MeatWorkspace::new(&model);
        let want = reference_accelerations(&model, &s, &w, &mut ws);
        let got = modal_accelerations(&model, &s, &w, &mut ws).to_vec();
        let scale = want.iter().fold(0.0f64, |m, a| m.max(a.abs()));
        for (i, (g, r)) in got.iter().zip(&want).enumerate() {
            assert!((g - r).abs() <= 1e-12 * scale, "seed {seed} mode {i}: {g} vs {r}");
        }
        // same bits with a fresh workspace and on a repeated call
        let mut ws2 = MeatWorkspace::new(&model);
        let again = modal_accelerations(&model, &s, &w, &mut ws2).to_vec();
        assert_eq!(
            got.iter().map(|a| a.to_bits()).collect::<Vec<_>>(),
            again.iter().map(|a| a.to_bits()).collect::<Vec<_>>()
        );
        let again = modal_accelerations(&model, &s, &w, &mut ws2).to_vec();
        assert_eq!(
            got.iter().map(|a| a.to_bits()).collect::<Vec<_>>(),
            again.iter().map(|a| a.to_bits()).collect::<Vec<_>>()
        );
    }
}

#[test]
fn energy_matches_the_modal_terms_and_the_links_elongations() {
    // Independent of K_L: ½ Σ v²/m + ½ Σ ω² q² + ½ k Σ_intact |u_A − u_B|² (each link's relative
    // displacement from the mated rest state, by its two ends' shape rows).
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let k = model.params.link_stiffness;
    for (seed, cut) in [(2, 0.0), (5, 0.3), (9, 0.8)] {
        let s = seeded_state(&model, seed, cut);
        let mut ws = MeatWorkspace::new(&model);
        let modal: f64 = (0..model.n_modes())
            .map(|i| 0.5 * (s.v[i] * s.v[i] / model.inv_mass[i] + model.stiffness[i] * s.q[i] * s.q[i]))
            .sum();
        let links: f64 = (0..s.intact.len())
            .filter(|&l| s.intact[l])
            .map(|l| {
                let (ua, ub) = link_end_displacements(&model, &s.q, l);
                0.5 * k * (0..3).map(|c| (ua[c] - ub[c]).powi(2)).sum::<f64>()
            })
            .sum();
        let e = energy(&model, &s, &mut ws);
        assert!(links > 1e-3 * modal, "seed {seed}: the link term must matter ({links} vs {modal})");
        assert!((e - (modal + links)).abs() <= 1e-6 * links, "seed {seed}: {e} vs {} (links {links})", modal + links);
    }
}

#[test]
fn released_predeformation_conserves_energy_to_second_order() {
    let c = coarse();
    let mut model = MeatModel::new(c.data.clone()).expect("model");
    model.params.friction = 0.0;
    model.params.link_damping = 0.0;
    model.damping.iter_mut().for_each(|d| *d = 0.0);
    let mut ws = MeatWorkspace::new(&model);
    let run = |h: f64, ws: &mut MeatWorkspace| {
        let mut s = MeatState::new(&model);
        s.q[0] = 2e-3;
        s.q[model.n_a + 3] = -1e-3;
        s.q[model.n_a + 1] = 5e-3;
        let e0 = energy(&model, &s, ws);
        let steps = (0.2 / h).round() as usize;
        let mut max_err = 0.0f64;
        for _ in 0..steps {
            integrate_verlet(&model, &mut s, &[0.0; 6], h, ws);
            max_err = max_err.max((energy(&model, &s, ws) - e0).abs() / e0);
        }
        max_err
    };
    let e1 = run(1e-4, &mut ws);
    let e2 = run(5e-5, &mut ws);
    println!("relative energy error: h = 0.1 ms {e1:.3e}, h = 0.05 ms {e2:.3e}, ratio {:.2}", e1 / e2);
    assert!(e1 < 1e-2);
    assert!(e1 / e2 > 3.5 && e1 / e2 < 4.5, "second order: ratio {}", e1 / e2);
}

#[test]
fn damping_and_friction_dissipate() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let mut ws = MeatWorkspace::new(&model);
    let mut s = MeatState::new(&model);
    s.v[model.n_a] = 0.05; // B sliding along x
    s.intact.iter_mut().for_each(|b| *b = false);
    let e0 = energy(&model, &s, &mut ws);
    for _ in 0..400 {
        integrate_verlet(&model, &mut s, &[0.0; 6], 2.5e-4, &mut ws);
    }
    let e1 = energy(&model, &s, &mut ws);
    assert!(e1 < 0.5 * e0, "friction should slow B: {e0} -> {e1}");
}

// ---- cutting: hand-made cases against one link along y at x = 0.5, y 0.218..0.222, z 0.3

const A: [f64; 3] = [0.5, 0.218, 0.3];
const B: [f64; 3] = [0.5, 0.222, 0.3];
const D: f64 = 2e-3;

/// The implicit increment `h W⁻¹ F` tends to the explicit `h M⁻¹ F` to first order in h:
/// `W⁻¹ = M⁻¹ − h M⁻¹ C₀ M⁻¹ + O(h²)`, so the gap divided by h halves with h.
#[test]
fn implicit_increment_is_consistent_to_first_order() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let w = [3.0, 100.0, -2.0, 0.1, -0.2, 0.05];
    let s = seeded_state(&model, 3, 0.2);
    let mut ws = MeatWorkspace::new(&model);
    let acc = modal_accelerations(&model, &s, &w, &mut ws).to_vec();
    let scale = acc.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    let gap = |h: f64, ws: &mut MeatWorkspace| {
        let dv = implicit_velocity_increment(&model, &s, &w, h, ws);
        dv.iter().zip(&acc).fold(0.0f64, |m, (d, a)| m.max((d / h - a).abs())) / scale
    };
    let (g1, g2, g3) = (gap(1e-5, &mut ws), gap(5e-6, &mut ws), gap(2.5e-6, &mut ws));
    println!("relative gap to the explicit acceleration: {g1:.3e}, {g2:.3e}, {g3:.3e}");
    assert!(g1 < 0.2, "{g1}");
    assert!((1.8..2.2).contains(&(g1 / g2)) && (1.8..2.2).contains(&(g2 / g3)), "not first order: {g1} {g2} {g3}");
}

/// Damping rates far beyond 2/h (links and table friction 100× stiffer than the defaults): the
/// semi-implicit Euler step with explicit damping blows up, the implicit one settles. The step is
/// kept under the springs' own limit h·ω < 2 (ω bounded by Gershgorin on M⁻¹(Ω² + K_L)).
#[test]
fn implicit_damping_and_friction_are_stable_beyond_the_explicit_limit() {
    let c = coarse();
    let mut model = MeatModel::new(c.data.clone()).expect("model");
    model.params.link_damping *= 100.0;
    model.params.friction_velocity /= 100.0;
    let model = MeatModel::with_params(c.data.clone(), model.params).expect("model");
    let n = model.n_modes();
    let mut ws = MeatWorkspace::new(&model);
    meat::dynamics::update_link_matrix(&model, &vec![true; model.n_links()], &mut ws);
    let omega2 = (0..n)
        .map(|i| {
            model.inv_mass[i] * (model.stiffness[i] + (0..n).map(|j| ws.link_matrix[j * n + i].abs()).sum::<f64>())
        })
        .fold(0.0f64, f64::max);
    let h = 1.0 / omega2.sqrt();
    let start = || {
        let mut s = MeatState::new(&model);
        s.v[model.n_a] = 0.05; // B moving along x
        s.q[0] = 1e-3;
        s
    };
    let e0 = energy(&model, &start(), &mut ws);
    let (mut imp, mut exp) = (start(), start());
    let mut exp_blew_up = false;
    for _ in 0..2000 {
        let dv = implicit_velocity_increment(&model, &imp, &[0.0; 6], h, &mut ws).to_vec();
        for ((q, v), d) in imp.q.iter_mut().zip(imp.v.iter_mut()).zip(&dv) {
            *v += d;
            *q += h * *v;
        }
        if !exp_blew_up {
            let a = modal_accelerations(&model, &exp, &[0.0; 6], &mut ws).to_vec();
            for ((q, v), a) in exp.q.iter_mut().zip(exp.v.iter_mut()).zip(&a) {
                *v += h * a;
                *q += h * *v;
            }
            let e = energy(&model, &exp, &mut ws);
            exp_blew_up = e.is_nan() || e >= 1e6 * e0;
        }
    }
    let e_imp = energy(&model, &imp, &mut ws);
    println!("h = {h:.3e} s: explicit blew up {exp_blew_up}; implicit energy {e0:.3e} -> {e_imp:.3e} J");
    assert!(exp_blew_up, "the explicit scheme should be unstable here, else the test proves nothing");
    assert!(e_imp < 0.1 * e0, "implicit: {e0} -> {e_imp}");
}

/// The cached `W⁻¹` follows the intact links and the step length: after many links cut at once
/// (a rebuild) or with another h, the increment is the one a fresh workspace computes, bit for bit.
#[test]
fn implicit_operator_cache_follows_cuts_and_step_length() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let w = [1.0, 50.0, 0.0, 0.0, 0.0, 0.0];
    let mut s = seeded_state(&model, 11, 0.2);
    s.intact.iter_mut().for_each(|b| *b = true);
    let mut ws = MeatWorkspace::new(&model);
    for (h, cut_up_to) in [(1e-3, 0), (4e-4, 0), (1e-3, 20), (1e-3, 20), (4e-4, 40), (2e-4, 40), (1e-3, 40)] {
        s.intact.iter_mut().take(cut_up_to).for_each(|b| *b = false);
        let got = implicit_velocity_increment(&model, &s, &w, h, &mut ws).to_vec();
        let want = implicit_velocity_increment(&model, &s, &w, h, &mut MeatWorkspace::new(&model)).to_vec();
        assert_eq!(bits(&got), bits(&want), "h {h}, {cut_up_to} cut");
    }
}

fn bits(x: &[f64]) -> Vec<u64> {
    x.iter().map(|v| v.to_bits()).collect()
}

fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

fn max_abs_diff(x: &[f64], y: &[f64]) -> f64 {
    assert_eq!(x.len(), y.len());
    x.iter().zip(y).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
}

/// At a cut, `K_L` and the implicit operators are downdated (rank 3 per link removed) instead of
/// rebuilt. Cutting every link, one or two per event in a scrambled order, with two step lengths
/// cached: both stay within 1e-12 of a fresh build (relative to their largest entry with all links
/// intact), and the increments agree to the single-precision products' level. A wrong downdate
/// (links' damping left in W) would be off by the link damping's share of W, ≈ 1e-2 here.
#[test]
fn cut_downdates_match_a_fresh_build() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let w = [1.0, 50.0, 0.0, 0.0, 0.0, 0.0];
    let mut s = seeded_state(&model, 11, 0.2);
    s.intact.iter_mut().for_each(|b| *b = true);
    let nl = model.n_links();
    let order: Vec<usize> = (0..nl).map(|i| (i * 37) % nl).collect();
    let mut seen = order.clone();
    seen.sort_unstable();
    seen.dedup();
    assert_eq!(seen.len(), nl, "the scrambled order is a permutation");
    let mut ws = MeatWorkspace::new(&model);
    let mut full = MeatWorkspace::new(&model);
    meat::dynamics::update_link_matrix(&model, &s.intact, &mut full);
    let k_scale = max_abs(&full.link_matrix);
    let (mut done, mut event, mut worst_k, mut worst_op, mut worst_dv, mut link_share) =
        (0, 0, 0.0f64, 0.0f64, 0.0f64, 0.0f64);
    while done < nl {
        let take = if event % 5 == 4 { 2 } else { 1 };
        for &l in order.iter().skip(done).take(take) {
            s.intact[l] = false;
        }
        done += take;
        event += 1;
        for h in [1e-3, 4e-4] {
            let got = implicit_velocity_increment(&model, &s, &w, h, &mut ws).to_vec();
            let mut fresh = MeatWorkspace::new(&model);
            let want = implicit_velocity_increment(&model, &s, &w, h, &mut fresh).to_vec();
            worst_k = worst_k.max(max_abs_diff(&ws.link_matrix, &fresh.link_matrix) / k_scale);
            let (op, op_fresh) = (ws.implicit_operator(h).expect("cached"), fresh.implicit_operator(h).expect("built"));
            worst_op = worst_op.max(max_abs_diff(op, op_fresh) / max_abs(op_fresh));
            worst_dv = worst_dv.max(max_abs_diff(&got, &want) / max_abs(&want));
            if h == 1e-3 && done == 1 {
                // how much the links' damping weighs in W⁻¹: the size of an error a wrong update makes
                let mut none = s.clone();
                none.intact.iter_mut().for_each(|b| *b = false);
                let mut ws_none = MeatWorkspace::new(&model);
                implicit_velocity_increment(&model, &none, &w, h, &mut ws_none);
                link_share = max_abs_diff(op_fresh, ws_none.implicit_operator(h).expect("built")) / max_abs(op_fresh);
            }
        }
    }
    println!("{event} cut events: K_L {worst_k:.2e}, W⁻¹ {worst_op:.2e} (links' share {link_share:.2e}), increment {worst_dv:.2e}");
    assert!(worst_k <= 1e-12, "K_L drifted {worst_k:e}");
    assert!(worst_op <= 1e-12, "W⁻¹ drifted {worst_op:e}");
    assert!(worst_dv <= 1e-5, "increments differ by {worst_dv:e}");
    assert!(
        link_share > 1e3 * worst_op.max(1e-15),
        "the links' share of W⁻¹ ({link_share:e}) must dwarf the drift, else this proves nothing"
    );
}

/// The single-precision midpoint map against the f64 link end positions: within a nanometre
/// for random states and for B shifted by centimetres (its softest mode).
#[test]
fn link_midpoints_match_the_link_end_positions() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let mut states: Vec<MeatState> = [3, 8].iter().map(|&seed| seeded_state(&model, seed, 0.0)).collect();
    let mut shifted = MeatState::new(&model);
    let softest = (0..model.n_b)
        .min_by(|&i, &j| model.stiffness[model.n_a + i].total_cmp(&model.stiffness[model.n_a + j]))
        .expect("B has modes");
    shifted.q[model.n_a + softest] = 0.03 / model.inv_mass[model.n_a + softest].sqrt();
    states.push(shifted);
    let mut worst = 0.0f64;
    for s in &states {
        let mid = link_midpoints(&model, s);
        assert_eq!(mid.len(), model.n_links());
        for (l, m) in mid.iter().enumerate() {
            let (a, b) = meat::dynamics::link_end_positions(&model, s, l);
            for c in 0..3 {
                worst = worst.max((m[c] - 0.5 * (a[c] + b[c])).abs());
            }
        }
    }
    println!("midpoints: worst gap to the f64 end positions {worst:.2e} m");
    assert!(worst < 1e-9, "{worst:e} m");
}

/// The implicit increment's dense products run in single precision (f64 accumulation): against
/// `h W⁻¹ F` solved in f64 (nalgebra LU on W assembled here from the model's public data and the
/// f64 forces of `modal_accelerations`), the gap stays at the f32 rounding level, ≈ 1e-7 of the
/// increment, for random states with and without cuts and for a pulled, rigidly shifted B (where
/// the link forces are small differences of large terms).
#[test]
fn single_precision_increment_matches_an_f64_solve() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let (na, nb, n) = (model.n_a, model.n_b, model.n_modes());
    let w = [3.0, 100.0, -2.0, 0.1, -0.2, 0.05];
    let tau = model.params.link_damping / model.params.link_stiffness;
    let mut worst = 0.0f64;
    let mut states: Vec<MeatState> = [1, 7, 42].iter().map(|&seed| seeded_state(&model, seed, 0.2)).collect();
    // B shifted ≈ 30 mm along one rigid mode (its softest), 2 mm of relative motion in A
    let mut shifted = MeatState::new(&model);
    let rigid_y =
        (0..nb).min_by(|&i, &j| model.stiffness[na + i].total_cmp(&model.stiffness[na + j])).expect("B has modes");
    shifted.q[na + rigid_y] = 0.03 / model.inv_mass[na + rigid_y].sqrt();
    shifted.q[0] = 2e-3;
    states.push(shifted);
    for s in &states {
        let mut ws = MeatWorkspace::new(&model);
        let f: Vec<f64> =
            modal_accelerations(&model, s, &w, &mut ws).iter().zip(&model.inv_mass).map(|(a, im)| a / im).collect();
        for h in [1e-3, 2.5e-4] {
            let wm = nalgebra::DMatrix::from_fn(n, n, |i, j| {
                let mut cij = tau * ws.link_matrix[j * n + i];
                if i >= na && j >= na {
                    cij += model.friction_slope[(i - na) * nb + (j - na)];
                }
                if i == j {
                    cij += model.damping[i] + 1.0 / (h * model.inv_mass[i]);
                }
                h * cij
            });
            let want = wm.lu().solve(&nalgebra::DVector::from_row_slice(&f)).expect("W is invertible") * h;
            let got = implicit_velocity_increment(&model, s, &w, h, &mut ws).to_vec();
            let gap = max_abs_diff(&got, want.as_slice()) / max_abs(want.as_slice());
            worst = worst.max(gap);
        }
    }
    println!("single vs double precision increment: {worst:.2e} of the largest component");
    assert!(worst <= 1e-5, "{worst:e}");
}

/// The link operators saved with the state let a restored run resume bit for bit; without them a
/// fresh build of `K_L` differs in its last bits (which is why an FMU state carries them).
#[test]
fn saved_link_operators_resume_bit_identically() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let (w, h) = ([2.0, 80.0, -1.0, 0.0, 0.0, 0.0], 1e-3);
    let mut s = seeded_state(&model, 5, 0.2);
    s.intact.iter_mut().for_each(|b| *b = true);
    let step = |s: &mut MeatState, ws: &mut MeatWorkspace, i: usize| {
        if i % 7 == 3 {
            let nl = s.intact.len();
            s.intact[(i / 7 * 11) % nl] = false;
        }
        let dv = implicit_velocity_increment(&model, s, &w, h, ws).to_vec();
        for ((q, v), d) in s.q.iter_mut().zip(s.v.iter_mut()).zip(&dv) {
            *v += d;
            *q += h * *v;
        }
    };
    let mut ws = MeatWorkspace::new(&model);
    (0..100).for_each(|i| step(&mut s, &mut ws, i));
    let (saved, ops) = (s.clone(), ws.link_operators());
    (100..200).for_each(|i| step(&mut s, &mut ws, i));

    let mut ws2 = MeatWorkspace::new(&model);
    assert!(ws2.restore_link_operators(&model, &ops));
    let mut s2 = saved.clone();
    (100..200).for_each(|i| step(&mut s2, &mut ws2, i));
    assert_eq!(bits(&s2.q), bits(&s.q));
    assert_eq!(bits(&s2.v), bits(&s.v));
    assert_eq!(bits(&ws2.link_matrix), bits(&ws.link_matrix));

    let mut ws3 = MeatWorkspace::new(&model);
    let mut s3 = saved.clone();
    (100..200).for_each(|i| step(&mut s3, &mut ws3, i));
    assert_ne!(
        bits(&ws3.link_matrix),
        bits(&ws.link_matrix),
        "a fresh K_L should differ in its last bits from the downdated one"
    );

    // operators of another model size are refused, and leave the workspace as it was
    let (ma, mb) = c.red.modes(10, 10, true).expect("modes");
    let small = MeatModel::new(c.red.modal_data(&ma, &mb)).expect("model");
    let mut ws4 = MeatWorkspace::new(&small);
    let before = ws4.link_matrix.clone();
    assert!(!ws4.restore_link_operators(&small, &ops));
    assert_eq!(bits(&ws4.link_matrix), bits(&before));
    assert!(ws4.implicit_operator(h).is_none());
}

/// The one-dot-product opening equals the per-link mean, and its cached row follows the flags.
#[test]
fn fast_opening_matches_the_per_link_mean() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let mut ws = MeatWorkspace::new(&model);
    for seed in [2, 5, 9] {
        let mut s = seeded_state(&model, seed, 0.2);
        for cut_all in [false, true] {
            if cut_all {
                s.intact.iter_mut().for_each(|b| *b = false);
            }
            let want = mean_opening(&model, &s);
            let got = meat::dynamics::mean_opening_fast(&model, &s, &mut ws);
            assert!(
                (got - want).abs() <= 1e-12 * want.abs().max(1e-6),
                "seed {seed}, all cut {cut_all}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn cut_crossing() {
    assert!(swept_cuts([0.45, 0.22, 0.29], [0.55, 0.22, 0.29], A, B, D));
}
#[test]
fn cut_grazing_an_endpoint() {
    assert!(swept_cuts([0.45, 0.222, 0.29], [0.55, 0.222, 0.29], A, B, D));
    assert!(swept_cuts([0.45, 0.222 + 0.99 * D, 0.29], [0.55, 0.222 + 0.99 * D, 0.29], A, B, D));
    assert!(!swept_cuts([0.45, 0.222 + 1.01 * D, 0.29], [0.55, 0.222 + 1.01 * D, 0.29], A, B, D));
}
#[test]
fn cut_parallel_to_the_link() {
    // along the link's own line: passes through it
    assert!(swept_cuts([0.5, 0.20, 0.29], [0.5, 0.24, 0.29], A, B, D));
    // parallel, 1.5 mm aside: inside tolerance; 2.5 mm: outside
    assert!(swept_cuts([0.5015, 0.20, 0.29], [0.5015, 0.24, 0.29], A, B, D));
    assert!(!swept_cuts([0.5025, 0.20, 0.29], [0.5025, 0.24, 0.29], A, B, D));
}
#[test]
fn cut_not_above_the_link() {
    assert!(!swept_cuts([0.45, 0.22, 0.301], [0.55, 0.22, 0.301], A, B, D));
    // exactly at the link's height counts as below (eq. 3 is ≤)
    assert!(swept_cuts([0.45, 0.22, 0.3], [0.55, 0.22, 0.3], A, B, D));
    // descending through the link's height before reaching it: cut; after passing it: not
    assert!(swept_cuts([0.45, 0.22, 0.32], [0.51, 0.22, 0.28], A, B, D));
}
#[test]
fn cut_inside_and_just_outside_tolerance() {
    // path along x passing 1.9 mm beyond the B end: inside; 2.1 mm: outside
    assert!(swept_cuts([0.45, 0.2239, 0.29], [0.55, 0.2239, 0.29], A, B, D));
    assert!(!swept_cuts([0.45, 0.2241, 0.29], [0.55, 0.2241, 0.29], A, B, D));
    // a path ending 1.9 mm before the link: inside; 2.1 mm: outside
    assert!(swept_cuts([0.45, 0.22, 0.29], [0.4981, 0.22, 0.29], A, B, D));
    assert!(!swept_cuts([0.45, 0.22, 0.29], [0.4979, 0.22, 0.29], A, B, D));
}
#[test]
fn paper_instantaneous_test_option() {
    assert!(instantaneous_cuts([0.5005, 0.22, 0.29], A, B, D));
    assert!(!instantaneous_cuts([0.5005, 0.22, 0.31], A, B, D));
    assert!(!instantaneous_cuts([0.503, 0.22, 0.29], A, B, D));
    // a fast knife jumps over the link between two samples: the instantaneous test misses it
    assert!(!instantaneous_cuts([0.45, 0.22, 0.29], A, B, D) && !instantaneous_cuts([0.55, 0.22, 0.29], A, B, D));
    assert!(swept_cuts([0.45, 0.22, 0.29], [0.55, 0.22, 0.29], A, B, D));
}

/// The same knife path (the guide curve at the surface, descending) cuts the same links at
/// every sampling, and with the swept test no link is skipped.
#[test]
fn cut_set_is_independent_of_sampling() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let g = meat::geometry::BlockGeometry::default();
    let path = |s: f64| {
        let x = 0.36 + 0.28 * s;
        let z = 0.35 - 0.03 * s; // descends from 0.35 to 0.32 along the cut
        [x, g.surface.y(x, z), z]
    };
    let run = |ds: f64, test: CutTest| {
        let mut st = MeatState::new(&model);
        let n = (0.28 / ds).ceil() as usize;
        let mut prev = path(0.0);
        for i in 1..=n {
            let now = path(i as f64 / n as f64);
            cut(&model, &mut st, prev, now, &CutParams { tolerance: D, test });
            prev = now;
        }
        st.intact
    };
    let fine = run(1e-5, CutTest::Swept);
    let coarse5 = run(5e-3, CutTest::Swept);
    let n_cut = fine.iter().filter(|b| !**b).count();
    assert!(n_cut >= 13 * 2, "cut {n_cut}");
    assert_eq!(fine, coarse5);
    let n_inst = run(5e-3, CutTest::Instantaneous).iter().filter(|b| !**b).count();
    println!("swept cuts {n_cut} links at any sampling; instantaneous at 5 mm sampling cuts {n_inst}");
    // determinism: same bits twice
    assert_eq!(run(5e-3, CutTest::Swept), coarse5);
}

/// The broad phase of `cut` only skips links the exact test would not cut: same cut set as
/// testing every intact link, on seeded states (small random, and B pulled and slid by
/// centimetres) and knife steps across the whole block.
#[test]
fn cut_broad_phase_matches_brute_force() {
    let c = coarse();
    let model = MeatModel::new(c.data.clone()).expect("model");
    let g = meat::geometry::BlockGeometry::default();
    let mut states = vec![seeded_state(&model, 3, 0.2), seeded_state(&model, 5, 0.2)];
    let mut pulled = MeatState::new(&model);
    let mut ws = MeatWorkspace::new(&model);
    for _ in 0..400 {
        integrate_verlet(&model, &mut pulled, &[0.0, 100.0, 0.0, 0.0, 0.0, 0.0], 2.5e-4, &mut ws);
    }
    states.push(pulled.clone());
    pulled.q[model.n_a] += 0.02; // slide B along its first rigid mode
    pulled.q[model.n_a + 2] -= 0.01;
    states.push(pulled);
    let mut total = 0;
    for (si, s0) in states.iter().enumerate() {
        for step in 0..60 {
            let x = 0.36 + 0.28 * step as f64 / 59.0;
            let z = 0.37 - 0.1 * ((step * 7) % 11) as f64 / 10.0;
            let k0 = [x, g.surface.y(x, z), z];
            let k1 = [x + 0.004, g.surface.y(x + 0.004, z - 0.003) + 0.001, z - 0.003];
            for test in [CutTest::Swept, CutTest::Instantaneous] {
                let p = CutParams { tolerance: D, test };
                let mut s = s0.clone();
                cut(&model, &mut s, k0, k1, &p);
                let want: Vec<bool> = (0..model.n_links())
                    .map(|l| {
                        let (a, b) = meat::dynamics::link_end_positions(&model, s0, l);
                        let hit = match test {
                            CutTest::Swept => swept_cuts(k0, k1, a, b, D),
                            CutTest::Instantaneous => instantaneous_cuts(k1, a, b, D),
                        };
                        s0.intact[l] && !hit
                    })
                    .collect();
                assert_eq!(s.intact, want, "state {si} step {step} {test:?}");
                total += s0.links_intact() - s.links_intact();
            }
        }
    }
    assert!(total > 50, "the paths must cut something: {total}");
}

/// How far the modal statics may be from the full FE's (relative to the FE value), the documented
/// accuracy of a basis: grasp displacement along the pull, largest link elongation, peak strain
/// (`None`: not asserted; without the grasp corrections it is far off by design).
struct StaticsTolerance {
    grasp: f64,
    elongation: f64,
    peak_strain: Option<f64>,
}

fn statics_table(
    red: &Reduction,
    ma: &MuscleModes,
    mb: &MuscleModes,
    label: &str,
    tol: StaticsTolerance,
) -> Vec<(f64, f64)> {
    let k = red.params.stored.link_stiffness;
    let f = [0.0, 100.0, 0.0];
    println!("{label}");
    println!("| intact | mean opening FE / modal (mm) | F/(nk) | max |Δ| FE / modal (mm) | grasp y FE / modal (mm) | peak strain FE / modal | p90 strain |");
    let mut out = Vec::new();
    for cut_layers in [0, 2, 4, 6, 8] {
        let intact = top_layers_cut(red.links.len(), red.params.links.n_layers, cut_layers);
        let n = intact.iter().filter(|b| **b).count();
        let fe = full_fe_statics(red, &intact, f, k).expect("fe");
        let md = modal_statics(red, ma, mb, &intact, f, k).expect("modal");
        let exact = 100.0 / (n as f64 * k);
        println!(
            "| {n} | {:.3} / {:.3} | {:.3} | {:.3} / {:.3} | {:.2} / {:.2} | {:.3} / {:.3} | {:.3} |",
            1e3 * fe.mean_opening,
            1e3 * md.mean_opening,
            1e3 * exact,
            1e3 * fe.max_elongation,
            1e3 * md.max_elongation,
            1e3 * fe.grasp_displacement[1],
            1e3 * md.grasp_displacement[1],
            fe.peak_strain,
            md.peak_strain,
            fe.strain_p90
        );
        assert!((fe.mean_opening - exact).abs() < 1e-9 * exact, "FE mean opening must be F/(nk)");
        assert!((md.mean_opening - exact).abs() < 1e-6 * exact, "modal mean opening must be F/(nk)");
        if n == 130 {
            assert!(fe.mean_opening < 3e-3 && md.mean_opening < 3e-3, "mean opening with all links intact");
        }
        let rel = |modal: f64, full: f64| (modal - full).abs() / full.abs();
        let grasp = rel(md.grasp_displacement[1], fe.grasp_displacement[1]);
        assert!(grasp <= tol.grasp, "{label}, {n} links: modal grasp y {:.1} % off the full FE", 100.0 * grasp);
        let elongation = rel(md.max_elongation, fe.max_elongation);
        assert!(
            elongation <= tol.elongation,
            "{label}, {n} links: modal max elongation {:.1} % off",
            100.0 * elongation
        );
        if let Some(t) = tol.peak_strain {
            let strain = rel(md.peak_strain, fe.peak_strain);
            assert!(strain <= t, "{label}, {n} links: modal peak strain {:.1} % off", 100.0 * strain);
        }
        out.push((fe.grasp_displacement[1], md.grasp_displacement[1]));
    }
    out
}

/// The coarse basis against the full FE under the 100 N pull (measured: grasp y 6–12 % short, the
/// most with 26 links; max elongation within 12 %, peak strain within 5 %).
#[test]
fn statics_under_pull_coarse_mesh() {
    let c = coarse();
    let tol = StaticsTolerance { grasp: 0.13, elongation: 0.13, peak_strain: Some(0.06) };
    let g = statics_table(&c.red, &c.ma, &c.mb, "coarse mesh 6x3x5, 20+20(+3) modes", tol);
    assert!(g[4].0 - g[0].0 >= 0.015, "grasp moves {} mm more with 26 links", 1e3 * (g[4].0 - g[0].0));
}

/// Default mesh (12 × 6 × 10), the default mode counts (docs/design.md §2.3) and the effect of the mode count.
///
/// Output (release, 100 N pull along y, links of the top layers cut two by two), default
/// 60 + 60 modes with the three grasp corrections:
///
/// | intact | mean opening (mm) = F/(nk) | max \|Δ\| FE / modal (mm) | grasp y FE / modal (mm) | peak strain FE / modal | p90 strain FE |
/// |-----|-------|---------------|---------------|---------------|-------|
/// | 130 | 1.923 | 3.94 / 4.28   | 12.07 / 11.54 | 0.123 / 0.131 | 0.042 |
/// | 104 | 2.404 | 5.57 / 5.71   | 13.67 / 13.06 | 0.118 / 0.122 | 0.045 |
/// | 78  | 3.205 | 6.51 / 6.60   | 16.48 / 15.66 | 0.113 / 0.115 | 0.049 |
/// | 52  | 4.808 | 8.00 / 8.07   | 20.81 / 19.63 | 0.110 / 0.112 | 0.053 |
/// | 26  | 9.615 | 12.83 / 12.54 | 29.77 / 27.43 | 0.109 / 0.112 | 0.063 |
///
/// docs/design.md §2's prototype: grasp 12 → 14 → 17 → 21 → 30 mm, mean opening ≈ 1.9 mm intact, peak
/// strain ≈ 0.15 (90 % below 7 %). The full FE matches it (12.07 → 29.77 mm; peak 0.123, p90
/// 0.042–0.063); the mean opening is exactly F/(nk) in both models. The modal model is 4–8 % short
/// in grasp displacement and within 1–9 % in max elongation. Effect of the mode count on the grasp
/// y with 130 / 26 links intact (FE 12.07 / 29.77 mm): 30 + 30 modes without corrections
/// 9.76 / 25.24 (19 % / 15 % short), 60 + 60 without 10.94 / 26.84 (9 % / 10 %), 60 + 60 with
/// corrections 11.54 / 27.43 (4 % / 8 %), 120 + 120 with 11.73 / 28.43 (3 % / 5 %). Without the
/// corrections the modal peak strain is 25–45 % low (0.068–0.093 against 0.123): the grasp
/// patch's local strain needs them.
#[test]
#[ignore = "default mesh: about a minute (dev profile); run with --include-ignored"]
fn statics_under_pull_default_mesh() {
    let red = Reduction::new(ReduceParams::default()).expect("reduce");
    // tolerances: the measured errors (table above), rounded up
    let strain = Some(0.08);
    for (na, nb, corr, tol) in [
        (30, 30, false, StaticsTolerance { grasp: 0.20, elongation: 0.10, peak_strain: None }),
        (60, 60, false, StaticsTolerance { grasp: 0.11, elongation: 0.10, peak_strain: None }),
        (60, 60, true, StaticsTolerance { grasp: 0.09, elongation: 0.10, peak_strain: strain }),
        (120, 120, true, StaticsTolerance { grasp: 0.06, elongation: 0.05, peak_strain: Some(0.05) }),
    ] {
        let (ma, mb) = red.modes(na, nb, corr).expect("modes");
        let g = statics_table(&red, &ma, &mb, &format!("default mesh, {na}+{nb} modes, corrections {corr}"), tol);
        assert!(g[4].0 - g[0].0 >= 0.015);
    }
}
