//! Free decay of the modal meat against the closed form of damped oscillators: with every link cut and no
//! table friction the modes decouple, and each obeys `q̈ + 2ζω q̇ + ω² q = 0` (unit modal mass; ζ the
//! model's damping ratio, 0 for B's rigid modes; ω from the modal file). Integrating the model's
//! accelerations by RK4 at a step far below every period must reproduce
//! `q(t) = e^(−ζωt) (q₀ cos ω_d t + (q̇₀ + ζω q₀)/ω_d sin ω_d t)`, ω_d = ω√(1 − ζ²), mode by mode: a modal
//! damping or stiffness term off by any factor, or a mode coupled to another, shows.

use crate::common;

use common::seeded_state;
use meat::dynamics::modal_accelerations;
use meat::mesh::Resolution;
use meat::model::{MeatModel, MeatParams};
use meat::pipeline::{ReduceParams, Reduction};
use meat::reduction::ModeKind;
use meat::state::{MeatState, MeatWorkspace};

/// The damped oscillator's (q, q̇) at `t` from (q₀, q̇₀); ζ < 1.
fn damped(omega: f64, zeta: f64, q0: f64, v0: f64, t: f64) -> (f64, f64) {
    if omega * t < 1e-9 {
        return (q0 + v0 * t, v0);
    }
    let wd = omega * (1.0 - zeta * zeta).sqrt();
    let s = zeta * omega;
    let (a, b) = (q0, (v0 + s * q0) / wd);
    let (sn, cs) = (wd * t).sin_cos();
    let e = (-s * t).exp();
    (e * (a * cs + b * sn), e * ((b * wd - s * a) * cs - (a * wd + s * b) * sn))
}

fn rk4_step(model: &MeatModel, s: &mut MeatState, h: f64, ws: &mut MeatWorkspace) {
    let n = s.q.len();
    let mut stage = s.clone();
    let acc = |x: &MeatState, ws: &mut MeatWorkspace| modal_accelerations(model, x, &[0.0; 6], ws).to_vec();
    let k1 = (s.v.clone(), acc(s, ws));
    let mut eval = |dt: f64, k: &(Vec<f64>, Vec<f64>), ws: &mut MeatWorkspace| {
        for i in 0..n {
            stage.q[i] = s.q[i] + dt * k.0[i];
            stage.v[i] = s.v[i] + dt * k.1[i];
        }
        (stage.v.clone(), acc(&stage, ws))
    };
    let k2 = eval(0.5 * h, &k1, ws);
    let k3 = eval(0.5 * h, &k2, ws);
    let k4 = eval(h, &k3, ws);
    for i in 0..n {
        s.q[i] += h / 6.0 * (k1.0[i] + 2.0 * k2.0[i] + 2.0 * k3.0[i] + k4.0[i]);
        s.v[i] += h / 6.0 * (k1.1[i] + 2.0 * k2.1[i] + 2.0 * k3.1[i] + k4.1[i]);
    }
}

#[test]
fn free_modal_decay_matches_damped_oscillators_mode_by_mode() {
    let params = ReduceParams { resolution: Resolution { nx: 6, ny: 3, nz: 5 }, ..Default::default() };
    let red = Reduction::new(params).expect("reduce");
    let (ma, mb) = red.modes(20, 20, true).expect("modes");
    let data = red.modal_data(&ma, &mb);
    let omega: Vec<f64> = data.a.omega.iter().chain(&data.b.omega).copied().collect();
    let rigid: Vec<bool> = data.a.kind.iter().chain(&data.b.kind).map(|k| *k == ModeKind::Rigid).collect();
    let zeta = 0.1;
    let p = data.params;
    let meat_params = MeatParams {
        link_stiffness: p.link_stiffness,
        link_damping: p.link_damping,
        friction: 0.0,
        friction_velocity: p.friction_velocity,
        damping_ratio: zeta,
    };
    let model = MeatModel::with_params(data, meat_params).expect("model");
    let mut s = seeded_state(&model, 7, 0.0);
    s.intact.iter_mut().for_each(|b| *b = false);
    let (q0, v0) = (s.q.clone(), s.v.clone());
    let mut ws = MeatWorkspace::new(&model);
    // 30 ms: several periods of every elastic mode; h·ω_max well below RK4's limit
    let (h, steps) = (5e-6, 6000);
    assert!(h * omega.iter().fold(0.0, |m: f64, w| m.max(*w)) < 0.05, "step too long for the highest mode");
    for _ in 0..steps {
        rk4_step(&model, &mut s, h, &mut ws);
    }
    let t = h * steps as f64;
    for i in 0..q0.len() {
        let z = if rigid[i] { 0.0 } else { zeta };
        let (q, v) = damped(omega[i], z, q0[i], v0[i], t);
        let scale = q0[i].abs() + v0[i].abs() / omega[i].max(1.0 / t);
        assert!((s.q[i] - q).abs() <= 1e-6 * scale, "mode {i} (ω {} rad/s): q {} vs {q}", omega[i], s.q[i]);
        assert!(
            (s.v[i] - v).abs() <= 1e-6 * scale * omega[i].max(1.0 / t),
            "mode {i} (ω {} rad/s): q̇ {} vs {v}",
            omega[i],
            s.v[i]
        );
    }
}
