//! Cross-checks between the algorithms on seeded random states (Pinocchio's `unittest/*.cpp` style).

use crate::common;

use common::{models, Rng};
use lwr::{
    aba, crba, energy, forward_dynamics, jacobian, jdot, kinematics, math, rnea, Data, Matrix7, Model, Vector6, Vector7,
};

const CASES: usize = 40;

#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = Rng(1);
    for (name, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..CASES {
            let (q, _, _) = rng.state(&model);
            let a = *crba::mass_matrix(&model, &mut data, &q);
            assert!((a - a.transpose()).amax() == 0.0, "{name}: A not exactly symmetric");
            let ev = a.symmetric_eigenvalues();
            assert!(ev.min() > 1e-4, "{name}: A not positive definite, λ_min = {}", ev.min());
        }
    }
}

#[test]
fn mass_matrix_columns_equal_rnea_of_unit_accelerations() {
    // A e_j = RNEA(q, 0, e_j) − g(q): an independent path (RNEA) to every column of the CRBA.
    let mut rng = Rng(2);
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..10 {
            let (q, _, _) = rng.state(&model);
            let a = *crba::mass_matrix(&model, &mut data, &q);
            let g = rnea::gravity(&model, &mut data, &q);
            for j in 0..7 {
                let col = rnea::rnea(&model, &mut data, &q, &Vector7::zeros(), &Vector7::ith(j, 1.0), None) - g;
                assert!((col - a.column(j)).amax() < 1e-13);
            }
        }
    }
}

#[test]
fn rnea_equals_mass_matrix_times_qdd_plus_h() {
    let mut rng = Rng(3);
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..CASES {
            let (q, qd, qdd) = rng.state(&model);
            let tau = rnea::rnea(&model, &mut data, &q, &qd, &qdd, None);
            let a = *crba::mass_matrix(&model, &mut data, &q);
            let h = rnea::nonlinear_effects(&model, &mut data, &q, &qd);
            assert!((a * qdd + h - tau).amax() < 1e-12 * tau.amax().max(1.0));
        }
    }
}

#[test]
fn aba_inverts_rnea() {
    let mut rng = Rng(4);
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..CASES {
            let (q, qd, qdd) = rng.state(&model);
            let tau = rnea::rnea(&model, &mut data, &q, &qd, &qdd, None);
            let back = aba::aba(&model, &mut data, &q, &qd, &tau, None);
            assert!((back - qdd).amax() < 1e-10, "ABA(RNEA(q̈)) − q̈ = {:e}", (back - qdd).amax());
        }
    }
}

#[test]
fn aba_matches_cholesky_forward_dynamics() {
    let mut rng = Rng(5);
    let w = Vector6::new(4.0, -3.0, 10.0, 0.5, -0.2, 0.3);
    for (_, mut model) in models() {
        model.set_viscous_friction(Vector7::repeat(0.1)).unwrap();
        model.set_rotor_inertia(Vector7::repeat(0.02)).unwrap();
        let mut data = Data::new(&model);
        for _ in 0..CASES {
            let (q, qd, _) = rng.state(&model);
            let tau = rng.uniform(&model.limits().tau_max, 0.3);
            for wrench in [None, Some(&w)] {
                let a = aba::aba(&model, &mut data, &q, &qd, &tau, wrench);
                let c = forward_dynamics::forward_dynamics_cholesky(&model, &mut data, &q, &qd, &tau, wrench).unwrap();
                assert!((a - c).amax() < 1e-9 * c.amax().max(1.0));
            }
        }
    }
}

#[test]
fn friction_and_rotor_inertia_enter_rnea_and_aba_consistently() {
    let mut rng = Rng(6);
    let base = Model::lwr4_cutter();
    let mut model = base.clone();
    let fv = Vector7::from_fn(|i, _| 0.1 + 0.01 * i as f64);
    let ia = Vector7::from_fn(|i, _| 0.05 - 0.005 * i as f64);
    model.set_viscous_friction(fv).unwrap();
    model.set_rotor_inertia(ia).unwrap();
    let (mut d0, mut d1) = (Data::new(&base), Data::new(&model));
    for _ in 0..CASES {
        let (q, qd, qdd) = rng.state(&model);
        let t0 = rnea::rnea(&base, &mut d0, &q, &qd, &qdd, None);
        let t1 = rnea::rnea(&model, &mut d1, &q, &qd, &qdd, None);
        // τ = A q̈ + C q̇ + g + f_v q̇ + I_a q̈
        assert!((t1 - t0 - fv.component_mul(&qd) - ia.component_mul(&qdd)).amax() < 1e-12);
        let h0 = rnea::nonlinear_effects(&base, &mut d0, &q, &qd);
        let h1 = rnea::nonlinear_effects(&model, &mut d1, &q, &qd);
        assert!((h1 - h0 - fv.component_mul(&qd)).amax() < 1e-12);
        let a0 = *crba::mass_matrix(&base, &mut d0, &q);
        let a1 = *crba::mass_matrix(&model, &mut d1, &q);
        assert!((a1 - a0 - Matrix7::from_diagonal(&ia)).amax() < 1e-14);
        assert_eq!(rnea::gravity(&base, &mut d0, &q), rnea::gravity(&model, &mut d1, &q));
        let back = aba::aba(&model, &mut d1, &q, &qd, &t1, None);
        assert!((back - qdd).amax() < 1e-10);
    }
}

#[test]
fn coriolis_matrix_property_adot_minus_2c_is_skew() {
    // C(q, q̇) is not unique; the Christoffel-symbol C is the one for which Ȧ − 2C is skew.
    // Build it from central differences of the CRBA's A(q), check that it reproduces the RNEA's
    // C q̇ (an independent path), then that Ȧ − 2C is skew-symmetric.
    let mut rng = Rng(7);
    let h = 1e-6;
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..10 {
            let (q, qd, _) = rng.state(&model);
            // ∂A/∂q_k by central differences.
            let mut da = [Matrix7::zeros(); 7];
            for (k, dak) in da.iter_mut().enumerate() {
                let e = Vector7::ith(k, h);
                let ap = *crba::mass_matrix(&model, &mut data, &(q + e));
                let am = *crba::mass_matrix(&model, &mut data, &(q - e));
                *dak = (ap - am) / (2.0 * h);
            }
            let adot = da.iter().enumerate().fold(Matrix7::zeros(), |acc, (k, d)| acc + d * qd[k]);
            // Christoffel: C_ij = Σ_k ½ (∂A_ij/∂q_k + ∂A_ik/∂q_j − ∂A_jk/∂q_i) q̇_k
            let c = Matrix7::from_fn(|i, j| {
                (0..7).map(|k| 0.5 * (da[k][(i, j)] + da[j][(i, k)] - da[i][(j, k)]) * qd[k]).sum()
            });
            // That C reproduces the RNEA's C q̇ …
            let cqd = rnea::coriolis(&model, &mut data, &q, &qd);
            assert!((c * qd - cqd).amax() < 1e-7 * cqd.amax().max(1.0), "C q̇ mismatch {:e}", (c * qd - cqd).amax());
            // … and Ȧ − 2C is skew-symmetric.
            let n = adot - 2.0 * c;
            assert!((n + n.transpose()).amax() < 1e-7 * adot.amax().max(1.0));
            assert!(qd.dot(&(n * qd)).abs() < 1e-7);
        }
    }
}

#[test]
fn jacobian_matches_finite_differences_of_forward_kinematics() {
    let mut rng = Rng(8);
    let h = 1e-6;
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..CASES {
            let (q, _, _) = rng.state(&model);
            let j = *jacobian::tool_jacobian(&model, &mut data, &q);
            for k in 0..7 {
                let e = Vector7::ith(k, h);
                let tp = *kinematics::forward(&model, &mut data, &(q + e));
                let tm = *kinematics::forward(&model, &mut data, &(q - e));
                let v = (tp.translation - tm.translation) / (2.0 * h);
                // ω from the rotation change: log(R(q+h) R(q−h)ᵀ) / 2h, world axes.
                let w = math::log3(&(tp.rotation * tm.rotation.transpose())) / (2.0 * h);
                let col = j.column(k);
                assert!((col.fixed_rows::<3>(0) - v).amax() < 1e-8);
                assert!((col.fixed_rows::<3>(3) - w).amax() < 1e-8);
            }
        }
    }
}

#[test]
fn jdot_qd_matches_finite_differences_of_the_jacobian() {
    let mut rng = Rng(9);
    let h = 1e-6;
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..CASES {
            let (q, qd, _) = rng.state(&model);
            let jd = jdot::tool_jdot_qd(&model, &mut data, &q, &qd);
            let jp = *jacobian::tool_jacobian(&model, &mut data, &(q + qd * h));
            let jm = *jacobian::tool_jacobian(&model, &mut data, &(q - qd * h));
            let fd = (jp - jm) / (2.0 * h) * qd;
            assert!((fd - jd).amax() < 1e-7 * jd.amax().max(1.0), "J̇q̇ error {:e}", (fd - jd).amax());
        }
    }
}

#[test]
fn tool_velocity_is_j_qd() {
    let mut rng = Rng(10);
    for (_, model) in models() {
        let mut data = Data::new(&model);
        let (q, qd, _) = rng.state(&model);
        let v = kinematics::tool_velocity(&model, &mut data, &q, &qd);
        assert_eq!(v, data.jacobian * qd);
        // and the finite difference of the tool point along the motion
        let h = 1e-6;
        let p1 = kinematics::forward(&model, &mut data, &(q + qd * h)).translation;
        let p0 = kinematics::forward(&model, &mut data, &(q - qd * h)).translation;
        assert!(((p1 - p0) / (2.0 * h) - v.fixed_rows::<3>(0)).amax() < 1e-8);
    }
}

#[test]
fn external_wrench_enters_as_minus_j_transpose_f() {
    // README convention: A q̈ + H = τ + Jᵀ F, F exerted by the environment on the tool, world axes,
    // moment about the tool point. So RNEA(…, F) = RNEA(…) − Jᵀ F, and ABA with F accelerates like
    // ABA with τ + Jᵀ F.
    let mut rng = Rng(11);
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..CASES {
            let (q, qd, qdd) = rng.state(&model);
            let f = Vector6::from_fn(|i, _| (2.0 * rng.next_f64() - 1.0) * if i < 3 { 20.0 } else { 2.0 });
            let free = rnea::rnea(&model, &mut data, &q, &qd, &qdd, None);
            let loaded = rnea::rnea(&model, &mut data, &q, &qd, &qdd, Some(&f));
            let jt_f = jacobian::tool_jacobian(&model, &mut data, &q).tr_mul(&f);
            assert!((loaded - (free - jt_f)).amax() < 1e-12 * free.amax().max(1.0));
            let tau = free;
            let a1 = aba::aba(&model, &mut data, &q, &qd, &tau, Some(&f));
            let a2 = aba::aba(&model, &mut data, &q, &qd, &(tau + jt_f), None);
            assert!((a1 - a2).amax() < 1e-10);
        }
    }
}

#[test]
fn pushing_down_on_the_tool_needs_less_gravity_torque_sign_check() {
    // Physical sign check: an upward force from the environment on the tool (f_z > 0, e.g. a table)
    // carries part of the weight, so the torque needed to hold the arm still is g − Jᵀ F.
    let model = Model::lwr4_cutter();
    let mut data = Data::new(&model);
    let q = lwr::Robot::Cutter.initial_configuration();
    let weight_at_tool = Vector6::new(0.0, 0.0, 10.0, 0.0, 0.0, 0.0);
    let g = rnea::gravity(&model, &mut data, &q);
    let t = rnea::rnea(&model, &mut data, &q, &Vector7::zeros(), &Vector7::zeros(), Some(&weight_at_tool));
    // Joint 2 holds the arm up against gravity (g_2 ≈ +16.8 N·m); the support relieves it.
    assert!(g[1] > 10.0 && t[1] < g[1]);
}

#[test]
fn gravity_compensation_keeps_the_robot_still() {
    let mut rng = Rng(12);
    for (_, model) in models() {
        let mut data = Data::new(&model);
        let mut qs: Vec<Vector7> = lwr::Robot::ALL.iter().map(|r| r.initial_configuration()).collect();
        qs.extend((0..CASES).map(|_| rng.state(&model).0));
        for q0 in qs {
            // Integrate 0.5 s with τ = g(q) at every step (RK4, 1 ms): the arm must not move.
            let (mut q, mut qd) = (q0, Vector7::zeros());
            let dt = 1e-3;
            for _ in 0..500 {
                let f = |d: &mut Data, q: &Vector7, qd: &Vector7| {
                    let g = rnea::gravity(&model, d, q);
                    aba::aba(&model, d, q, qd, &g, None)
                };
                let k1 = (qd, f(&mut data, &q, &qd));
                let k2 = (qd + k1.1 * (dt / 2.0), f(&mut data, &(q + k1.0 * (dt / 2.0)), &(qd + k1.1 * (dt / 2.0))));
                let k3 = (qd + k2.1 * (dt / 2.0), f(&mut data, &(q + k2.0 * (dt / 2.0)), &(qd + k2.1 * (dt / 2.0))));
                let k4 = (qd + k3.1 * dt, f(&mut data, &(q + k3.0 * dt), &(qd + k3.1 * dt)));
                q += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (dt / 6.0);
                qd += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (dt / 6.0);
            }
            assert!((q - q0).amax() < 1e-10 && qd.amax() < 1e-10, "drift {:e}", (q - q0).amax());
        }
    }
}

#[test]
fn without_compensation_the_arm_falls() {
    // Counter-check of the test above: with τ = 0 the initial configuration is not an equilibrium.
    let model = Model::lwr4_cutter();
    let mut data = Data::new(&model);
    let q = lwr::Robot::Cutter.initial_configuration();
    let qdd = aba::aba(&model, &mut data, &q, &Vector7::zeros(), &Vector7::zeros(), None);
    assert!(qdd.amax() > 1.0);
}

#[test]
fn energy_is_conserved_in_free_motion() {
    // τ = 0, no friction, gravity on: RK4 at 0.1 ms over 2 s from a random state with velocity.
    // Energy E = T + U with T from link velocities (independent of A) and U = −Σ m g·c.
    // The relative drift |E(t) − E(0)| / (max T over the run) is printed and must stay < 1e-8.
    let mut rng = Rng(13);
    for (name, model) in models() {
        let mut data = Data::new(&model);
        let (mut q, qd0, _) = rng.state(&model);
        let mut qd = qd0;
        let dt = 1e-4;
        let energy = |d: &mut Data, q: &Vector7, qd: &Vector7| {
            energy::kinetic_energy(&model, d, q, qd) + energy::potential_energy(&model, d, q)
        };
        let e0 = energy(&mut data, &q, &qd);
        let (mut worst, mut t_max) = (0.0f64, 0.0f64);
        let tau = Vector7::zeros();
        for step in 0..20_000 {
            let mut f = |q: &Vector7, qd: &Vector7| aba::aba(&model, &mut data, q, qd, &tau, None);
            let k1 = (qd, f(&q, &qd));
            let k2 = (qd + k1.1 * (dt / 2.0), f(&(q + k1.0 * (dt / 2.0)), &(qd + k1.1 * (dt / 2.0))));
            let k3 = (qd + k2.1 * (dt / 2.0), f(&(q + k2.0 * (dt / 2.0)), &(qd + k2.1 * (dt / 2.0))));
            let k4 = (qd + k3.1 * dt, f(&(q + k3.0 * dt), &(qd + k3.1 * dt)));
            q += (k1.0 + k2.0 * 2.0 + k3.0 * 2.0 + k4.0) * (dt / 6.0);
            qd += (k1.1 + k2.1 * 2.0 + k3.1 * 2.0 + k4.1) * (dt / 6.0);
            if step % 100 == 99 {
                let e = energy(&mut data, &q, &qd);
                t_max = t_max.max(energy::kinetic_energy(&model, &mut data, &q, &qd));
                worst = worst.max((e - e0).abs());
            }
        }
        let rel = worst / t_max;
        println!("{name}: 2 s free motion, RK4 0.1 ms: |ΔE|max = {worst:.3e} J, max T = {t_max:.3} J, relative drift {rel:.3e}");
        assert!(rel < 1e-8, "{name}: relative energy drift {rel:e}");
    }
}

#[test]
fn kinetic_energy_equals_half_qd_a_qd() {
    let mut rng = Rng(14);
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..CASES {
            let (q, qd, _) = rng.state(&model);
            let t = energy::kinetic_energy(&model, &mut data, &q, &qd);
            let a = *crba::mass_matrix(&model, &mut data, &q);
            assert!((t - 0.5 * qd.dot(&(a * qd))).abs() < 1e-13 * t.max(1.0));
        }
    }
}

#[test]
fn gravity_is_the_gradient_of_potential_energy() {
    let mut rng = Rng(15);
    let h = 1e-6;
    for (_, model) in models() {
        let mut data = Data::new(&model);
        for _ in 0..10 {
            let (q, _, _) = rng.state(&model);
            let g = rnea::gravity(&model, &mut data, &q);
            for k in 0..7 {
                let e = Vector7::ith(k, h);
                let du = (energy::potential_energy(&model, &mut data, &(q + e))
                    - energy::potential_energy(&model, &mut data, &(q - e)))
                    / (2.0 * h);
                assert!((du - g[k]).abs() < 1e-7 * g.amax().max(1.0));
            }
        }
    }
}

#[test]
fn scaling_the_inertials_scales_a_c_and_g() {
    let mut rng = Rng(16);
    let base = Model::lwr4_puller();
    let mut scaled = base.clone();
    scaled.scale_inertials(1.3).unwrap();
    let (mut d0, mut d1) = (Data::new(&base), Data::new(&scaled));
    for _ in 0..10 {
        let (q, qd, qdd) = rng.state(&base);
        let t0 = rnea::rnea(&base, &mut d0, &q, &qd, &qdd, None);
        let t1 = rnea::rnea(&scaled, &mut d1, &q, &qd, &qdd, None);
        assert!((t1 - t0 * 1.3).amax() < 1e-12 * t0.amax());
        // q̈ from ABA is invariant when τ scales too.
        let a0 = aba::aba(&base, &mut d0, &q, &qd, &t0, None);
        let a1 = aba::aba(&scaled, &mut d1, &q, &qd, &(t0 * 1.3), None);
        assert!((a1 - a0).amax() < 1e-9);
    }
}

#[test]
fn base_placement_only_moves_the_world_quantities() {
    // Cutter and puller differ by a pure translation: same A, H, g, J (the Jacobian's columns are
    // free vectors), and tool points 0.4 m apart in y.
    let mut rng = Rng(17);
    let [(_, c), (_, p)] = models();
    let (mut dc, mut dp) = (Data::new(&c), Data::new(&p));
    for _ in 0..10 {
        let (q, qd, _) = rng.state(&c);
        dc.update_all(&c, &q, &qd);
        dp.update_all(&p, &q, &qd);
        assert!((dp.tool.translation - dc.tool.translation - lwr::Vector3::new(0.0, 0.4, 0.0)).amax() < 1e-15);
        assert!((dp.jacobian - dc.jacobian).amax() < 1e-14);
        assert!((dp.mass_matrix - dc.mass_matrix).amax() < 1e-13);
        assert!((dp.nonlinear_effects - dc.nonlinear_effects).amax() < 1e-12);
    }
}

#[test]
fn a_rotated_base_rotates_gravity_into_frame_0() {
    // Mounting the robot upside down (base rotated by π about x) with gravity flipped is the same
    // as the upright robot: the dynamics only see gravity in frame 0.
    let mut up = Model::lwr4_cutter();
    let flip = lwr::Matrix3::new(1.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, -1.0);
    up.set_base(lwr::Placement::new(flip, lwr::Vector3::zeros())).unwrap();
    up.set_gravity(lwr::Vector3::new(0.0, 0.0, 9.81)).unwrap();
    let normal = Model::lwr4_cutter();
    let (mut d0, mut d1) = (Data::new(&normal), Data::new(&up));
    let mut rng = Rng(18);
    for _ in 0..10 {
        let (q, qd, qdd) = rng.state(&normal);
        let t0 = rnea::rnea(&normal, &mut d0, &q, &qd, &qdd, None);
        let t1 = rnea::rnea(&up, &mut d1, &q, &qd, &qdd, None);
        assert!((t1 - t0).amax() < 1e-12 * t0.amax());
    }
}

#[test]
fn update_all_equals_the_separate_calls() {
    // Also the kinematics-only pass (its fields of the separate calls) and RNEA on its frames (the τ of
    // `rnea` from q, which recomputes the rotations, and the frames for a wrench), bit for bit; for the
    // torque, A q̈ + H − Jᵀ F from CRBA is the independent check.
    let mut rng = Rng(19);
    let wrench = Vector6::new(3.0, -2.0, 5.0, 0.1, 0.2, -0.3);
    for (_, mut model) in models() {
        model.set_viscous_friction(Vector7::repeat(0.1)).unwrap();
        model.set_rotor_inertia(Vector7::repeat(0.05)).unwrap();
        let (mut d1, mut d2, mut d3) = (Data::new(&model), Data::new(&model), Data::new(&model));
        for _ in 0..10 {
            let (q, qd, qdd) = rng.state(&model);
            d1.update_all(&model, &q, &qd);
            d3.update_kinematics(&model, &q, &qd);
            let tool = *kinematics::forward(&model, &mut d2, &q);
            let j = *jacobian::tool_jacobian(&model, &mut d2, &q);
            let jd = jdot::tool_jdot_qd(&model, &mut d2, &q, &qd);
            let a = *crba::mass_matrix(&model, &mut d2, &q);
            let h = rnea::nonlinear_effects(&model, &mut d2, &q, &qd);
            let v = kinematics::tool_velocity(&model, &mut d2, &q, &qd);
            assert_eq!(d1.tool, tool);
            assert_eq!(d1.jacobian, j);
            assert_eq!(d1.jdot_qd, jd);
            assert_eq!(d1.mass_matrix, a);
            assert_eq!(d1.nonlinear_effects, h);
            assert_eq!(d1.tool_velocity, v);
            assert_eq!((d3.frames, d3.tool, d3.jacobian, d3.jdot_qd, d3.tool_velocity), (d2.frames, tool, j, jd, v));
            for f in [None, Some(&wrench)] {
                let tau = rnea::rnea_from_frames(&model, &mut d3, &qd, &qdd, f);
                assert_eq!((tau, d3.tau), (rnea::rnea(&model, &mut d2, &q, &qd, &qdd, f), tau));
                let expected = a * qdd + h - f.map_or(Vector7::zeros(), |f| j.tr_mul(f));
                assert!((tau - expected).amax() < 1e-12 * expected.amax(), "{tau} vs {expected}");
            }
        }
    }
}

#[test]
fn aba_from_frames_equals_aba_from_q() {
    // After the tool velocity (FK and J, as the plant computes its grasp wrench), ABA on those frames
    // gives q̈ of `aba` from q to the bit, with and without a wrench.
    let mut rng = Rng(22);
    let f = Vector6::new(-4.0, 30.0, 2.0, 0.3, -0.1, 0.2);
    for (_, model) in models() {
        let (mut kin, mut fresh) = (Data::new(&model), Data::new(&model));
        for _ in 0..10 {
            let (q, qd, _) = rng.state(&model);
            let tau = rng.uniform(&model.limits().tau_max, 0.3);
            kinematics::tool_velocity(&model, &mut kin, &q, &qd);
            for w in [Some(&f), None] {
                assert_eq!(
                    aba::aba_from_frames(&model, &mut kin, &qd, &tau, w),
                    aba::aba(&model, &mut fresh, &q, &qd, &tau, w)
                );
            }
        }
    }
}

#[test]
fn same_inputs_give_bit_identical_results() {
    // Determinism: two Data, same inputs, same bits (the FMU save/restore relies on it).
    let model = Model::lwr4_cutter();
    let (mut d1, mut d2) = (Data::new(&model), Data::new(&model));
    let mut rng = Rng(20);
    let (q, qd, _) = rng.state(&model);
    let tau = rng.uniform(&model.limits().tau_max, 0.3);
    // Dirty d2 first with other inputs.
    aba::aba(&model, &mut d2, &qd, &q, &q, None);
    assert_eq!(
        aba::aba(&model, &mut d1, &q, &qd, &tau, None).as_slice(),
        aba::aba(&model, &mut d2, &q, &qd, &tau, None).as_slice()
    );
}
