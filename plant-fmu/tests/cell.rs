//! The cell model on its own (no FMI): falling arms against `lwr`, gravity compensation, static
//! balance under a held pull, stability margins, convergence in the internal step, determinism.

use crate::common;

use common::{cell, computed_torque, force_hold, gravity, meat_energy_by_definition, KnifeScript};
use lwr::{Data, Matrix6, Vector6, Vector7};
use plant::cell::{Cell, CellParams};

const COMM: f64 = 1e-3;

fn max_abs(v: &Vector7) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

/// The same semi-implicit Euler the plant uses, on `lwr` alone (no meat, no grasp).
fn lwr_euler(model: &lwr::Model, q0: &Vector7, t_end: f64, h: f64) -> Vector7 {
    let mut d = Data::new(model);
    let (mut q, mut qd) = (*q0, Vector7::zeros());
    let comm_steps = (t_end / COMM).round() as usize;
    let per = (COMM / h - 1e-9).ceil() as usize;
    for _ in 0..comm_steps {
        for _ in 0..per {
            let a = lwr::aba::aba(model, &mut d, &q, &qd, &Vector7::zeros(), None);
            qd += a * h;
            q += qd * h;
        }
    }
    q
}

/// Classical RK4 on `lwr` alone, a fine independent reference.
fn lwr_rk4(model: &lwr::Model, q0: &Vector7, t_end: f64, h: f64) -> Vector7 {
    let mut d = Data::new(model);
    let (mut q, mut qd) = (*q0, Vector7::zeros());
    let mut f = |q: &Vector7, qd: &Vector7| lwr::aba::aba(model, &mut d, q, qd, &Vector7::zeros(), None);
    for _ in 0..(t_end / h).round() as usize {
        let k1 = (qd, f(&q, &qd));
        let k2 = (qd + k1.1 * (0.5 * h), f(&(q + k1.0 * (0.5 * h)), &(qd + k1.1 * (0.5 * h))));
        let k3 = (qd + k2.1 * (0.5 * h), f(&(q + k2.0 * (0.5 * h)), &(qd + k2.1 * (0.5 * h))));
        let k4 = (qd + k3.1 * h, f(&(q + k3.0 * h), &(qd + k3.1 * h)));
        q += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (h / 6.0);
        qd += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (h / 6.0);
    }
    q
}

#[test]
fn arms_fall_under_gravity_as_lwr_predicts() {
    // Grasp spring off: both arms are free, so zero torques must give lwr's free fall.
    let p = CellParams {
        grasp_stiffness: 0.0,
        grasp_damping: 0.0,
        grasp_rot_stiffness: 0.0,
        grasp_rot_damping: 0.0,
        ..Default::default()
    };
    let mut c = cell(p.clone());
    for _ in 0..100 {
        c.advance(COMM).expect("finite");
    }
    for (name, model, q0, q) in [
        ("cutter", c.cutter_model().clone(), Vector7::from(p.cutter_q0), c.state().cutter.q),
        ("puller", c.puller_model().clone(), Vector7::from(p.puller_q0), c.state().puller.q),
    ] {
        let same_scheme = lwr_euler(&model, &q0, 0.1, p.internal_step);
        assert!(max_abs(&(q - same_scheme)) < 1e-12, "{name}: plant {q} vs lwr same scheme {same_scheme}");
        let reference = lwr_rk4(&model, &q0, 0.1, 1e-5);
        let fall = max_abs(&(reference - q0));
        let err = max_abs(&(q - reference));
        let err_half = max_abs(&(lwr_euler(&model, &q0, 0.1, p.internal_step / 2.0) - reference));
        println!("{name}: fall over 0.1 s {fall:.4} rad, semi-implicit Euler vs RK4 {err:.2e} rad (half step {err_half:.2e})");
        assert!(fall > 0.01, "{name} must fall");
        // first order: ≈ 1.2 % of the fall at the default 1 ms, halved by halving the step
        assert!(err < 0.02 * fall, "{name}: {err} vs fall {fall}");
        assert!(
            (1.7..2.3).contains(&(err / err_half)),
            "{name}: not first order, {err} vs {err_half} at half the step"
        );
    }
}

#[test]
fn cutter_falls_freely_while_the_puller_holds_the_meat() {
    // Default grasp: the cutter does not touch anything, so it still falls exactly as lwr says.
    let p = CellParams::default();
    let mut c = cell(p.clone());
    for _ in 0..100 {
        c.advance(COMM).expect("finite");
    }
    let same_scheme = lwr_euler(c.cutter_model(), &Vector7::from(p.cutter_q0), 0.1, p.internal_step);
    assert!(max_abs(&(c.state().cutter.q - same_scheme)) < 1e-12);
    // The puller sags into the grasp spring, which carries its weight.
    let w = c.sensor_wrench();
    assert!(w[2] < -10.0, "the puller pushes down on the meat: {w:?}");
    let (e, by_definition) = (c.meat_energy(), meat_energy_by_definition(&c));
    assert!(
        e > 0.0 && (e - by_definition).abs() <= 1e-6 * by_definition,
        "meat energy {e} vs {by_definition} J by definition"
    );
}

#[test]
fn gravity_compensation_keeps_both_arms_still() {
    let p = CellParams::default();
    let mut c = cell(p.clone());
    let (q0c, q0p) = (Vector7::from(p.cutter_q0), Vector7::from(p.puller_q0));
    let (mc, mp) = (c.cutter_model().clone(), c.puller_model().clone());
    let mut max_dev = 0.0f64;
    let mut max_force = 0.0f64;
    for _ in 0..1000 {
        c.cutter_tau = gravity(&mc, &c.state().cutter.q);
        c.puller_tau = gravity(&mp, &c.state().puller.q);
        c.advance(COMM).expect("finite");
        max_dev = max_dev.max(max_abs(&(c.state().cutter.q - q0c))).max(max_abs(&(c.state().puller.q - q0p)));
        let w = c.sensor_wrench();
        max_force = max_force.max((w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt());
    }
    let e = c.meat_energy();
    println!(
        "over 1 s: max joint deviation {max_dev:.2e} rad, max grasp force {max_force:.2e} N, meat energy {e:.2e} J"
    );
    assert!(max_dev < 1e-4);
    assert!(max_force < 1e-3);
    assert!(e < 1e-9);
    assert_eq!(c.links_intact(), 130);
}

#[test]
fn static_balance_sensor_equals_link_friction_and_contact_forces() {
    let mut c = cell(CellParams::default());
    let (mc, mp) = (c.cutter_model().clone(), c.puller_model().clone());
    let h = Vector6::new(0.0, 30.0, 0.0, 0.0, 0.0, 0.0);
    for _ in 0..3000 {
        c.cutter_tau = gravity(&mc, &c.state().cutter.q);
        c.puller_tau = force_hold(&mp, &c.state().puller.q, &c.state().puller.qd, &h, 20.0);
        c.advance(COMM).expect("finite");
    }
    let w = c.sensor_wrench();
    let links = c.link_forces();
    let fric = c.friction_forces();
    let sum = |i: usize| links.iter().map(|f| f[i]).sum::<f64>() + fric.iter().map(|f| f[i]).sum::<f64>();
    let (rx, ry) = (w[0] + sum(0), w[1] + sum(1));
    let lz: f64 = links.iter().map(|f| f[2]).sum();
    // z: the table (B's bottom constrained in z) reacts the rest.
    let table_z = -(w[2] + lz);
    let v = c.state().meat.v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    println!(
        "sensor {w:?}; sum of link forces on B ({:.4}, {:.4}, {lz:.4}) N, friction ({:.2e}, {:.2e}) N, table reaction z {table_z:.4} N; \
         in-plane residual ({rx:.2e}, {ry:.2e}) N; opening {:.3} mm; max modal velocity {v:.2e}",
        links.iter().map(|f| f[0]).sum::<f64>(),
        links.iter().map(|f| f[1]).sum::<f64>(),
        fric.iter().map(|f| f[0]).sum::<f64>(),
        fric.iter().map(|f| f[1]).sum::<f64>(),
        1e3 * c.opening()
    );
    // the whole chain is in equilibrium: the robot's torques τ = g + Jᵀh give h at the sensor
    assert!((w[1] - 30.0).abs() < 0.3, "sensor y {} vs commanded 30 N", w[1]);
    // Newton's third law on B: in-plane, the sensor force is balanced by links and friction
    assert!((rx * rx + ry * ry).sqrt() < 1e-3 * 30.0, "residual ({rx}, {ry})");
    // z: the table carries B's weight (the friction's normal forces) plus what the grasp and the links
    // push B down with: the table pushes, never pulls, and less than B's weight more
    let data = common::modal_data();
    let weight: f64 = c.meat().friction_normal.iter().sum();
    assert!(
        (weight - data.b.mass * data.params.gravity).abs() <= 1e-9 * weight,
        "normal forces {weight} N vs B's weight"
    );
    assert!(
        table_z > 0.0 && table_z < weight,
        "table reaction z {table_z} N on top of B's weight {weight} N (grasp {} N, links {lz} N)",
        -w[2]
    );
    // docs/design.md §2: the mean opening is F/(n k)
    assert!((c.opening() - w[1] / (130.0 * 400.0)).abs() < 0.05 * w[1] / (130.0 * 400.0));
}

/// Power iteration for the largest eigenvalue of a symmetric positive semi-definite operator.
fn lambda_max(n: usize, apply: impl Fn(&[f64], &mut [f64])) -> f64 {
    let mut x: Vec<f64> = (0..n).map(|i| 1.0 + (i as f64 * 0.37).sin()).collect();
    let mut y = vec![0.0; n];
    let mut lambda = 0.0;
    for _ in 0..500 {
        apply(&x, &mut y);
        let norm = y.iter().map(|v| v * v).sum::<f64>().sqrt();
        let xn = x.iter().map(|v| v * v).sum::<f64>().sqrt();
        lambda = norm / xn;
        if norm == 0.0 {
            return 0.0;
        }
        x.iter_mut().zip(&y).for_each(|(a, b)| *a = b / norm);
    }
    lambda
}

#[test]
fn stability_margins_of_the_default_cell() {
    let c = cell(CellParams::default());
    let p = c.params().clone();
    let h = p.internal_step;
    let m = c.meat();
    let (na, nb, n) = (m.n_a, m.n_b, m.n_modes());
    let mut ws = meat::MeatWorkspace::new(m);
    meat::dynamics::update_link_matrix(m, &vec![true; m.n_links()], &mut ws);
    let kl = ws.link_matrix.clone();
    // meat stiffness with all links: diag(ω²) + K_L (unit modal masses)
    let omega_meat = lambda_max(n, |x, y| {
        for i in 0..n {
            y[i] = m.stiffness[i] * x[i] + (0..n).map(|j| kl[j * n + i] * x[j]).sum::<f64>();
        }
    })
    .sqrt();
    let tau_l = p.link_damping / p.link_stiffness;
    let lambda_kl = lambda_max(n, |x, y| {
        for i in 0..n {
            y[i] = (0..n).map(|j| kl[j * n + i] * x[j]).sum::<f64>();
        }
    });
    let d_meat = m.damping.iter().fold(0.0f64, |a, b| a.max(*b)) + tau_l * lambda_kl;
    // table friction: slope μN/v_reg at v = 0, through the points' modal rows
    let d_fric = lambda_max(nb, |x, y| {
        y.iter_mut().for_each(|v| *v = 0.0);
        for (pt, nf) in m.friction_normal.iter().enumerate() {
            for c in 0..2 {
                let r = &m.friction_rows[(2 * pt + c) * nb..(2 * pt + c + 1) * nb];
                let s: f64 = r.iter().zip(x).map(|(a, b)| a * b).sum::<f64>() * m.params.friction * nf
                    / m.params.friction_velocity;
                y.iter_mut().zip(r).for_each(|(v, a)| *v += s * a);
            }
        }
    });
    // grasp: puller's operational-space inverse mass J A⁻¹ Jᵀ plus the patch's G Gᵀ
    let q = Vector7::from(p.puller_q0);
    let mut d = Data::new(c.puller_model());
    let a = *lwr::crba::mass_matrix(c.puller_model(), &mut d, &q);
    let j = *lwr::jacobian::tool_jacobian(c.puller_model(), &mut d, &q);
    let ainv = a.try_inverse().expect("A is SPD");
    let lam_inv: Matrix6 = j * ainv * j.transpose();
    let g = |r: usize, s: usize| (0..nb).map(|i| m.grasp_rows[r * nb + i] * m.grasp_rows[s * nb + i]).sum::<f64>();
    let block = |o: usize| {
        let mut b = nalgebra::Matrix3::<f64>::zeros();
        for r in 0..3 {
            for s in 0..3 {
                b[(r, s)] = lam_inv[(o + r, o + s)] + g(o + r, o + s);
            }
        }
        b.symmetric_eigenvalues().max()
    };
    let (inv_mt, inv_mr) = (block(0), block(3));
    let omega_grasp = (p.grasp_stiffness * inv_mt).sqrt();
    let omega_grasp_rot = (p.grasp_rot_stiffness * inv_mr).sqrt();
    let d_grasp = p.grasp_damping * inv_mt + p.grasp_rot_damping * inv_mr;
    let d_joint = p.joint_friction * (0..7).map(|i| ainv[(i, i)]).fold(0.0f64, f64::max);
    let _ = na;
    // explicit in the plant's scheme: each must keep h·rate < 2; we want a margin of 2
    let explicit = [
        ("grasp translation ω", omega_grasp),
        ("grasp rotation ω", omega_grasp_rot),
        ("meat with links ω", omega_meat),
        ("grasp damping rate", d_grasp),
        ("joint friction rate", d_joint),
    ];
    for (name, r) in explicit {
        println!("{name}: {r:.1} 1/s, h·rate = {:.3} (explicit: stable below 2)", h * r);
        assert!(h * r < 1.0, "{name}: h·rate = {}", h * r);
    }
    // implicit (meat::implicit): any rate is stable; these are why the meat's damping and the
    // friction slope are taken implicitly (an explicit step would need h < 2/rate ≈ 0.6 ms)
    for (name, r) in [("meat modal + link damping rate", d_meat), ("table friction slope rate", d_fric)] {
        println!("{name}: {r:.1} 1/s, h·rate = {:.3} (implicit)", h * r);
        assert!(r.is_finite() && r > 0.0);
    }
}

/// The scripted cut at 0.35 m with the puller holding a 30 N pull; returns the key figures.
fn pull_and_cut(internal_step: f64) -> (Cell, [f64; 6]) {
    let mut c = cell(CellParams { internal_step, ..Default::default() });
    let (mc, mp) = (c.cutter_model().clone(), c.puller_model().clone());
    let script = KnifeScript::cut_at(&mc, &c.state().cutter.q.clone(), 0.35);
    let h = Vector6::new(0.0, 30.0, 0.0, 0.0, 0.0, 0.0);
    for i in 0..3000 {
        let t = i as f64 * COMM;
        let (qd, qdd) = script.desired(t);
        c.cutter_tau = computed_torque(&mc, &c.state().cutter.q, &c.state().cutter.qd, &qd, &qdd);
        c.puller_tau = force_hold(&mp, &c.state().puller.q, &c.state().puller.qd, &(h * (t / 0.5).min(1.0)), 20.0);
        c.advance(COMM).expect("finite");
    }
    let w = c.sensor_wrench();
    (c, w)
}

#[test]
fn halving_the_internal_step_changes_the_key_figures_by_less_than_one_percent() {
    let h = CellParams::default().internal_step;
    let (mut a, wa) = pull_and_cut(h);
    let (mut b, wb) = pull_and_cut(h / 2.0);
    let rel = |x: &Vector7, y: &Vector7| (x - y).norm() / y.norm();
    let figures = [
        ("cutter final q", rel(&a.state().cutter.q, &b.state().cutter.q)),
        ("puller final q", rel(&a.state().puller.q, &b.state().puller.q)),
        (
            "sensor force",
            (Vector6::from(wa).fixed_rows::<3>(0) - Vector6::from(wb).fixed_rows::<3>(0)).norm()
                / Vector6::from(wb).fixed_rows::<3>(0).norm(),
        ),
        ("opening", (a.opening() - b.opening()).abs() / b.opening().abs()),
        ("links cut", (a.links_intact() as f64 - b.links_intact() as f64).abs() / (130.0 - b.links_intact() as f64)),
    ];
    for (name, r) in figures {
        println!("{name}: relative change {r:.2e}");
        assert!(r < 0.01, "{name}: {r}");
    }
    assert_eq!(a.links_intact(), 104);
    assert_eq!(a.state().meat.intact, common::layers_above(0.35).iter().map(|b| !b).collect::<Vec<_>>());
}

#[test]
fn two_runs_are_bit_identical_and_a_restored_state_continues_bit_identically() {
    let run = |split: Option<usize>| {
        let mut c = cell(CellParams::default());
        let (mc, mp) = (c.cutter_model().clone(), c.puller_model().clone());
        let h = Vector6::new(0.0, 30.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..400 {
            if Some(i) == split {
                let (s, tc, tp) = (c.state().clone(), c.cutter_tau, c.puller_tau);
                // disturb, then restore
                c.advance(0.0137).expect("finite");
                c.set_state(&s);
                c.cutter_tau = tc;
                c.puller_tau = tp;
            }
            c.cutter_tau = gravity(&mc, &c.state().cutter.q) + Vector7::from_element(0.5);
            c.puller_tau = force_hold(&mp, &c.state().puller.q, &c.state().puller.qd, &h, 20.0);
            c.advance(COMM).expect("finite");
        }
        (c.state().clone(), c.sensor_wrench())
    };
    let a = run(None);
    let b = run(None);
    let r = run(Some(200));
    assert_eq!(a.0, b.0);
    assert_eq!(a.1.map(f64::to_bits), b.1.map(f64::to_bits));
    assert_eq!(a.0, r.0);
    assert_eq!(a.1.map(f64::to_bits), r.1.map(f64::to_bits));
}

#[test]
fn grasp_forces_and_knife_are_those_of_the_current_state() {
    // The grasp forces are a function of the state alone: after any change of a variable they depend on,
    // a cell that never stepped gives the same at that state. The knife output is the cutter's forward
    // kinematics at the state's q, as the step left it.
    let mut c = cell(CellParams::default());
    let (mp, mc) = (c.puller_model().clone(), c.cutter_model().clone());
    let h = Vector6::new(0.0, 30.0, 0.0, 0.0, 0.0, 0.0);
    for _ in 0..50 {
        c.puller_tau = force_hold(&mp, &c.state().puller.q, &c.state().puller.qd, &h, 20.0);
        c.cutter_tau = Vector7::from_element(0.3);
        c.advance(COMM).expect("finite");
    }
    let fk = lwr::kinematics::forward(&mc, &mut Data::new(&mc), &c.state().cutter.q).translation;
    assert_eq!(c.knife().map(f64::to_bits), [fk.x, fk.y, fk.z].map(f64::to_bits));
    let na = c.meat().n_a;
    let last = c.state().meat.q.len() - 1;
    type Change = fn(&mut plant::cell::CellState, usize, usize);
    let changes: [(&str, Change); 4] = [
        ("puller.q", |s, _, _| s.puller.q[3] += 1e-6),
        ("puller.qd", |s, _, _| s.puller.qd[2] += 1e-4),
        ("B's modal coordinate", |s, na, _| s.meat.q[na + 4] += 1e-6),
        ("B's modal velocity", |s, _, last| s.meat.v[last] += 1e-4),
    ];
    for (what, change) in changes {
        let g0 = c.grasp_forces();
        let mut s = c.state().clone();
        change(&mut s, na, last);
        c.set_state(&s);
        let mut fresh = cell(CellParams::default());
        fresh.set_state(&s);
        let g = c.grasp_forces();
        assert_eq!(g, fresh.grasp_forces(), "{what}: grasp forces");
        assert_ne!(g, g0, "{what}: the grasp forces did not change");
        assert_eq!(
            c.sensor_wrench().map(f64::to_bits),
            <[f64; 6]>::from(-g.on_tool).map(f64::to_bits),
            "{what}: sensor"
        );
    }
}

#[test]
fn a_non_finite_step_is_refused_and_the_state_restored() {
    let mut c = cell(CellParams::default());
    c.advance(COMM).expect("finite");
    let before = c.state().clone();
    c.puller_tau[2] = f64::MAX;
    let e = c.advance(COMM).expect_err("the state overflows");
    assert!(e.message.contains("puller."), "{}", e.message);
    assert_eq!(c.state(), &before);
    // every state variable is checked, and named
    assert_eq!(c.first_non_finite(), None);
    for (k, bad, name) in [
        (0, f64::NAN, "meat modal velocity 6"),
        (1, f64::NEG_INFINITY, "meat modal coordinate 123"),
        (2, f64::INFINITY, "cutter.qd[7]"),
    ] {
        let mut s = before.clone();
        match k {
            0 => s.meat.v[5] = bad,
            1 => *s.meat.q.last_mut().expect("modes") = bad,
            _ => s.cutter.qd[6] = bad,
        }
        c.set_state(&s);
        assert!(c.first_non_finite().is_some_and(|n| n.starts_with(name)), "{name}: {:?}", c.first_non_finite());
    }
}

#[test]
fn parameters_so_large_that_the_implicit_operator_overflows_fail_the_step_without_a_panic() {
    // found by the FMI fuzzer: table_friction = 1e300 made M + h C0 overflow, and its factorization asserted
    let mut c = cell(CellParams { table_friction: 1e300, ..Default::default() });
    let before = c.state().clone();
    let e = c.advance(COMM).expect_err("the overflow is a failed step");
    assert!(e.message.contains("non-finite") && e.message.contains("restored"), "{}", e.message);
    assert_eq!(c.state(), &before);
    // damping that large is stiff, not an overflow: the implicit step takes it
    for p in [
        CellParams { link_damping: 1e300, ..Default::default() },
        CellParams { modal_damping: 1e300, ..Default::default() },
    ] {
        let mut c = cell(p);
        for _ in 0..20 {
            c.advance(COMM).expect("a stiff but finite step");
        }
    }
}

#[test]
fn any_communication_step_size_lands_on_the_same_internal_grid() {
    // 2.5 internal steps per communication step: the last sub-step is shortened; still stable/finite.
    let mut c = cell(CellParams::default());
    let h = 2.5 * c.params().internal_step;
    for _ in 0..400 {
        c.advance(h).expect("finite");
    }
    assert_eq!(c.state().steps, 1200);
}
