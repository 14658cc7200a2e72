//! The grasp spring's wrenches against its energy (plant-fmu/src/cell.rs module docs): at any state, the
//! wrench on the meat and the one on the puller's tool are the negative gradients of the spring's
//! potential V and of its Rayleigh dissipation function D, taken by central differences of V and D as
//! the docs define them (`p_att = r_g + d₀ + u + θ × d₀`, `ṗ_att = u̇ + θ̇ × d₀`). Both directions, forces
//! and moments: a dropped moment transfer `d₀ × (−f)`, a dropped `θ × d₀` or `θ̇ × d₀`, a wrong sign of
//! the meat's reaction leave the wrench off its gradient.

use crate::common;

use common::cell;
use lwr::math::log3;
use lwr::{kinematics, Data, Matrix3, Model, Vector3, Vector6, Vector7};
use plant::cell::{Cell, CellParams};

/// The spring's rest data: d₀ = p_tool(q₀) − r_g and R_tool(q₀).
struct Rest {
    rg: Vector3,
    d0: Vector3,
    r0: Matrix3,
}

impl Rest {
    fn of(c: &Cell) -> Self {
        let m = c.puller_model();
        let tool = *kinematics::forward(m, &mut Data::new(m), &Vector7::from(c.params().puller_q0));
        let rg = Vector3::from(c.meat().grasp_reference);
        Rest { rg, d0: tool.translation - rg, r0: tool.rotation }
    }
}

/// The tool's pose and twist (p, φ = log(R R₀ᵀ), v, ω) at the puller's (q, q̇).
fn tool_motion(m: &Model, rest: &Rest, q: &Vector7, qd: &Vector7) -> [Vector3; 4] {
    let mut d = Data::new(m);
    let t = kinematics::tool_velocity(m, &mut d, q, qd);
    let tool = d.tool;
    let phi = log3(&(tool.rotation * rest.r0.transpose()));
    [tool.translation, phi, t.fixed_rows::<3>(0).into_owned(), t.fixed_rows::<3>(3).into_owned()]
}

/// Potential V and dissipation D of the spring (J, W) for the tool motion `[p, φ, v, ω]` and the patch
/// motion `[u, θ, u̇, θ̇]`.
fn energies(p: &CellParams, rest: &Rest, tool: &[Vector3; 4], patch: &[Vector3; 4]) -> (f64, f64) {
    let [pt, phi, v, w] = tool;
    let [u, th, ud, thd] = patch;
    let att = rest.rg + rest.d0 + u + th.cross(&rest.d0);
    let att_v = ud + thd.cross(&rest.d0);
    let pot =
        0.5 * p.grasp_stiffness * (pt - att).norm_squared() + 0.5 * p.grasp_rot_stiffness * (phi - th).norm_squared();
    let dis = 0.5 * p.grasp_damping * (v - att_v).norm_squared() + 0.5 * p.grasp_rot_damping * (w - thd).norm_squared();
    (pot, dis)
}

/// Central differences of `f` in each component of `x` (V and D are quadratic in the patch motion and in
/// the joint velocities: exact to round-off there).
fn gradient<const N: usize>(x: [f64; N], step: f64, f: impl Fn(&[f64; N]) -> f64) -> [f64; N] {
    std::array::from_fn(|i| {
        let (mut a, mut b) = (x, x);
        a[i] += step;
        b[i] -= step;
        (f(&a) - f(&b)) / (2.0 * step)
    })
}

fn split(x: &[f64; 6]) -> [Vector3; 2] {
    [Vector3::new(x[0], x[1], x[2]), Vector3::new(x[3], x[4], x[5])]
}

/// The default cell at a state with the puller off its rest pose and moving, and B's patch displaced,
/// rotated and moving; with the spring's rest data and the patch motion `[u, θ, u̇, θ̇]` there.
fn loaded_cell() -> (Cell, Rest, [Vector3; 4]) {
    let mut c = cell(CellParams::default());
    let rest = Rest::of(&c);
    let mut s = c.state().clone();
    s.puller.q += Vector7::from([2e-3, -1.5e-3, 1e-3, 2.5e-3, -2e-3, 1.5e-3, -1e-3]);
    s.puller.qd = Vector7::from([0.02, -0.03, 0.01, 0.04, -0.02, 0.05, -0.03]);
    let na = c.meat().n_a;
    for (i, (q, v)) in s.meat.q.iter_mut().zip(s.meat.v.iter_mut()).enumerate().skip(na) {
        *q = 2e-3 * (i as f64 * 0.7).sin();
        *v = 5e-3 * (i as f64 * 1.3).cos();
    }
    c.set_state(&s);
    let g = meat::grasp_patch_motion(c.meat(), &s.meat);
    let patch = [g.displacement, g.rotation, g.velocity, g.angular_velocity].map(Vector3::from);
    (c, rest, patch)
}

fn rel_diff(a: &[f64], b: &[f64]) -> f64 {
    let n = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
    let d: Vec<f64> = a.iter().zip(b).map(|(x, y)| x - y).collect();
    n(&d) / n(b)
}

#[test]
fn the_wrench_on_the_meat_is_minus_the_gradient_of_the_spring_energy_and_dissipation() {
    let (c, rest, [u, th, ud, thd]) = loaded_cell();
    let s = c.state();
    let tool = tool_motion(c.puller_model(), &rest, &s.puller.q, &s.puller.qd);
    let p = c.params();
    let pos = [u[0], u[1], u[2], th[0], th[1], th[2]];
    let vel = [ud[0], ud[1], ud[2], thd[0], thd[1], thd[2]];
    let dv = gradient(pos, 1e-4, |x| energies(p, &rest, &tool, &[split(x)[0], split(x)[1], ud, thd]).0);
    let dd = gradient(vel, 1e-3, |x| energies(p, &rest, &tool, &[u, th, split(x)[0], split(x)[1]]).1);
    let expected: Vec<f64> = dv.iter().zip(&dd).map(|(a, b)| -a - b).collect();
    let on_meat = c.grasp_forces().on_meat;
    // the moment transfer matters at this state: d₀ × f is a sizeable part of the moment on the meat
    let f = Vector3::new(on_meat[0], on_meat[1], on_meat[2]);
    let transfer = rest.d0.cross(&f).norm();
    assert!(transfer > 0.05 * Vector3::new(expected[3], expected[4], expected[5]).norm(), "d0 x f = {transfer} N·m");
    assert!(thd.cross(&rest.d0).norm() > 0.1 * ud.norm(), "θ̇ x d0 is not negligible");
    let e = rel_diff(&on_meat, &expected);
    assert!(e < 1e-6, "wrench on the meat {on_meat:?}, -grad(V + D) {expected:?}: relative difference {e:e}");
}

#[test]
fn the_wrench_on_the_tool_is_minus_the_gradient_of_the_spring_energy_in_joint_space() {
    // Jᵀ F (the generalized force F exerts on the puller's joints) = −∂V/∂q − ∂D/∂q̇. The moment is a
    // gradient of V in φ to first order in |φ| (the log map's Jacobian is I + O(φ)); |φ| is a few mrad.
    let (c, rest, patch) = loaded_cell();
    let (m, p) = (c.puller_model(), c.params());
    let (q, qd) = (c.state().puller.q, c.state().puller.qd);
    let at = |x: &[f64; 7]| Vector7::from(*x);
    let dv = gradient(q.into(), 1e-6, |x| energies(p, &rest, &tool_motion(m, &rest, &at(x), &qd), &patch).0);
    let dd = gradient(qd.into(), 1e-3, |x| energies(p, &rest, &tool_motion(m, &rest, &q, &at(x)), &patch).1);
    let expected = -Vector7::from(dv) - Vector7::from(dd);
    let j = *lwr::jacobian::tool_jacobian(m, &mut Data::new(m), &q);
    let on_tool: Vector6 = c.grasp_forces().on_tool;
    let actual = j.transpose() * on_tool;
    let e = rel_diff(actual.as_slice(), expected.as_slice());
    assert!(e < 1e-3, "Jᵀ F {actual:?}, -grad(V + D) {expected:?}: relative difference {e:e}");
}
