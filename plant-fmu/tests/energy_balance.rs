//! The coupled cell's energy balance (docs/design.md §2.9), from public state only: the arms' kinetic
//! and potential energy (`lwr::energy`), the meat's modal, strain and link energy (from the links'
//! elongations), the grasp spring's potential (module docs of `plant::cell`), the work of the joint
//! torques, the power of every damper and of the table friction, the links a cut removes and the
//! knife drag's work. Each balance closes only if the robot–meat coupling is power-consistent.

use crate::common;

use common::{cell, computed_torque, gravity, link_energy, meat_energy_by_definition, KnifeScript};
use lwr::{Data, Matrix3, Model, Vector3, Vector6, Vector7};
use plant::cell::{Cell, CellParams};

/// The parameters with every dissipation off and no cut (tolerance 0, the knife kept clear).
fn conservative(internal_step: f64) -> CellParams {
    CellParams {
        joint_friction: 0.0,
        grasp_damping: 0.0,
        grasp_rot_damping: 0.0,
        link_damping: 0.0,
        modal_damping: 0.0,
        table_friction: 0.0,
        knife_drag: 0.0,
        cut_tolerance: 0.0,
        internal_step,
        ..Default::default()
    }
}

/// The energy terms of a cell, computed from its public state.
struct Ledger {
    cutter: Model,
    puller: Model,
    data: Data,
    /// d₀ = p_tool(q₀) − r_g (m, world) and R_tool(q₀): the grasp spring's rest.
    offset: Vector3,
    rotation: Matrix3,
}

impl Ledger {
    fn new(c: &Cell) -> Self {
        let (cutter, puller) = (c.cutter_model().clone(), c.puller_model().clone());
        let mut data = Data::new(&puller);
        let tool = *lwr::kinematics::forward(&puller, &mut data, &Vector7::from(c.params().puller_q0));
        let offset = tool.translation - Vector3::from(c.meat().grasp_reference);
        Self { cutter, puller, data, offset, rotation: tool.rotation }
    }

    /// Kinetic + potential energy of one arm (J).
    fn arm(model: &Model, data: &mut Data, arm: &plant::cell::ArmState) -> f64 {
        lwr::energy::kinetic_energy(model, data, &arm.q, &arm.qd) + lwr::energy::potential_energy(model, data, &arm.q)
    }

    fn cutter(&mut self, c: &Cell) -> f64 {
        Self::arm(&self.cutter, &mut self.data, &c.state().cutter)
    }

    fn puller(&mut self, c: &Cell) -> f64 {
        Self::arm(&self.puller, &mut self.data, &c.state().puller)
    }

    /// The grasp spring's state at the current state (module docs of `plant::cell`).
    fn grasp_motion(&mut self, c: &Cell) -> GraspMotion {
        let s = &c.state().puller;
        let twist = lwr::kinematics::tool_velocity(&self.puller, &mut self.data, &s.q, &s.qd);
        let tool = self.data.tool;
        let g = meat::grasp_patch_motion(c.meat(), &c.state().meat);
        let (u, theta) = (Vector3::from(g.displacement), Vector3::from(g.rotation));
        let (ud, thd) = (Vector3::from(g.velocity), Vector3::from(g.angular_velocity));
        let d0 = self.offset;
        let att = Vector3::from(c.meat().grasp_reference) + d0 + u + theta.cross(&d0);
        let omega = Vector3::new(twist[3], twist[4], twist[5]);
        GraspMotion {
            stretch: tool.translation - att,
            phi: lwr::math::log3(&(tool.rotation * self.rotation.transpose())),
            theta,
            slip: Vector3::new(twist[0], twist[1], twist[2]) - (ud + thd.cross(&d0)),
            omega,
            spin: omega - thd,
        }
    }

    /// ½ k |p_tool − p_att|² + ½ k_r |φ − θ|² (J).
    fn grasp(&mut self, c: &Cell) -> f64 {
        let g = self.grasp_motion(c);
        let p = c.params();
        0.5 * p.grasp_stiffness * g.stretch.norm_squared()
            + 0.5 * p.grasp_rot_stiffness * (g.phi - g.theta).norm_squared()
    }

    /// k_r (φ − θ) · (φ̇ − ω) (W), φ̇ = J_l(φ)⁻¹ ω: the rate of the rotational spring's potential that its
    /// moment does not take from the bodies. The moment −k_r (φ − θ) acts on ω, while φ = log(R R₀ᵀ)
    /// changes at φ̇ ≠ ω once φ ≠ 0: the spring is conservative only to second order in the rotations
    /// (≈ ½ k_r θ · (φ × ω)), so the ledger counts this as the spring's own source.
    fn rotation_source(&mut self, c: &Cell) -> f64 {
        let g = self.grasp_motion(c);
        let (a, x) = (g.phi.norm(), g.phi.cross_matrix());
        // the inverse of SO(3)'s left Jacobian; its φ² coefficient → 1/12 as |φ| → 0
        let k = if a < 1e-4 { 1.0 / 12.0 } else { 1.0 / (a * a) - (1.0 + a.cos()) / (2.0 * a * a.sin()) };
        let phi_rate = g.omega - x * g.omega * 0.5 + x * x * g.omega * k;
        c.params().grasp_rot_stiffness * (g.phi - g.theta).dot(&(phi_rate - g.omega))
    }

    /// Everything but the cutter (J): what the meat exchanges energy with.
    fn coupled(&mut self, c: &Cell) -> f64 {
        self.puller(c) + meat_energy_by_definition(c) + self.grasp(c)
    }

    /// The whole cell's mechanical energy (J).
    fn total(&mut self, c: &Cell) -> f64 {
        self.cutter(c) + self.coupled(c)
    }

    /// The power each damper and the table friction dissipate at the current state (W, ≥ 0): joints,
    /// grasp, modal, links, table.
    fn dissipation(&mut self, c: &Cell) -> [f64; 5] {
        let g = self.grasp_motion(c);
        let p = c.params();
        let s = c.state();
        let joints = p.joint_friction * (s.cutter.qd.norm_squared() + s.puller.qd.norm_squared());
        let grasp = p.grasp_damping * g.slip.norm_squared() + p.grasp_rot_damping * g.spin.norm_squared();
        let m = c.meat();
        let modal: f64 = m.damping.iter().zip(&s.meat.v).map(|(d, v)| d * v * v).sum();
        let links: f64 = (0..m.n_links())
            .filter(|&l| s.meat.intact[l])
            .map(|l| {
                let (va, vb) = meat::dynamics::link_end_displacements(m, &s.meat.v, l);
                p.link_damping * (0..3).map(|i| (vb[i] - va[i]).powi(2)).sum::<f64>()
            })
            .sum();
        let vb = &s.meat.v[m.n_a..];
        let row =
            |r: usize| m.friction_rows[r * m.n_b..(r + 1) * m.n_b].iter().zip(vb).map(|(a, b)| a * b).sum::<f64>();
        let friction: f64 =
            c.friction_forces().iter().enumerate().map(|(pt, f)| -(f[0] * row(2 * pt) + f[1] * row(2 * pt + 1))).sum();
        [joints, grasp, modal, links, friction]
    }
}

/// The grasp spring's relative motion (world axes).
struct GraspMotion {
    /// p_tool − p_att (m).
    stretch: Vector3,
    /// φ = log(R_tool R_tool(q₀)ᵀ) and the patch's small rotation θ (rad).
    phi: Vector3,
    theta: Vector3,
    /// v_tool − ṗ_att (m/s).
    slip: Vector3,
    /// ω_tool and ω_tool − θ̇ (rad/s).
    omega: Vector3,
    spin: Vector3,
}

/// Constant joint torques that make the puller pull on the meat with the wrench `h` at q₀ (τ = g + Jᵀ h)
/// and hold the cutter against gravity at q₀: a start out of equilibrium whose torques' work is τ · Δq.
fn pulled_start(c: &mut Cell, h: &Vector6) {
    let (mc, mp) = (c.cutter_model().clone(), c.puller_model().clone());
    let (qc, qp) = (c.state().cutter.q, c.state().puller.q);
    let j = *lwr::jacobian::tool_jacobian(&mp, &mut Data::new(&mp), &qp);
    c.cutter_tau = gravity(&mc, &qc);
    c.puller_tau = gravity(&mp, &qp) + j.transpose() * h;
}

/// The pull of the runs: along y as in the paper, with off-axis forces and moments so that every
/// direction of the grasp spring is loaded.
fn pull() -> Vector6 {
    Vector6::new(4.0, 30.0, -8.0, 0.4, -0.3, 0.5)
}

/// One internal step; returns the joint torques' work over it, τ · Δq (J) of the cutter and of the
/// puller: the work of a torque held over the step along the step's path.
fn step(c: &mut Cell) -> (f64, f64) {
    let (qc, qp) = (c.state().cutter.q, c.state().puller.q);
    c.advance(c.params().internal_step).expect("finite");
    (c.cutter_tau.dot(&(c.state().cutter.q - qc)), c.puller_tau.dot(&(c.state().puller.q - qp)))
}

/// A run's energy balance: at every internal step, the ledger's energy less the joint torques' work
/// and the rotational spring's source, plus what the dampers and the table took (J); constant if the
/// coupling is power-consistent, up to the integrator's error.
struct Balance {
    values: Vec<f64>,
    /// Largest |work of the puller's torques| over the run: the energy the pull puts in (J).
    injected: f64,
    /// Energy each dissipation took (J), as [`Ledger::dissipation`] orders them.
    dissipated: [f64; 5],
}

impl Balance {
    /// Largest |balance − its start| (J).
    fn drift(&self) -> f64 {
        self.values.iter().map(|e| (e - self.values[0]).abs()).fold(0.0, f64::max)
    }

    fn total_dissipated(&self) -> f64 {
        self.dissipated.iter().sum()
    }
}

/// `duration` (s) from the pulled start, the cutter disturbed by 0.05 rad/s on every joint; powers
/// by the trapezoidal rule on the internal step.
fn pulled_run(params: CellParams, duration: f64) -> Balance {
    let mut c = cell(params);
    let mut s = c.state().clone();
    s.cutter.qd = Vector7::from_element(0.05);
    c.set_state(&s);
    pulled_start(&mut c, &pull());
    let mut ledger = Ledger::new(&c);
    let h = c.params().internal_step;
    let (mut work, mut pulled, mut source, mut injected) = (0.0, 0.0, 0.0, 0.0f64);
    let mut dissipated = [0.0; 5];
    let (mut power, mut src) = (ledger.dissipation(&c), ledger.rotation_source(&c));
    let mut values = vec![ledger.total(&c)];
    for _ in 0..(duration / h).round() as usize {
        let (wc, wp) = step(&mut c);
        (work, pulled) = (work + wc + wp, pulled + wp);
        injected = injected.max(pulled.abs());
        let (p, s) = (ledger.dissipation(&c), ledger.rotation_source(&c));
        for ((d, a), b) in dissipated.iter_mut().zip(power).zip(p) {
            *d += 0.5 * (a + b) * h;
        }
        source += 0.5 * (src + s) * h;
        (power, src) = (p, s);
        values.push(ledger.total(&c) - work - source + dissipated.iter().sum::<f64>());
    }
    assert_eq!(c.links_intact(), 130, "no link is cut");
    Balance { values, injected, dissipated }
}

/// Internal steps of the runs: the default and two halvings.
const STEPS: [f64; 3] = [1e-3, 5e-4, 2.5e-4];

/// Asserts that the errors halve with the step (first order): each ratio within 1.7–2.4.
fn assert_first_order(what: &str, errors: &[f64]) {
    for (w, h) in errors.windows(2).zip(STEPS) {
        let r = w[0] / w[1];
        assert!(
            (1.7..2.4).contains(&r),
            "{what}: error {:.3e} at {h} s, {:.3e} at half the step (ratio {r:.2})",
            w[0],
            w[1]
        );
    }
}

#[test]
fn without_dissipation_the_cells_energy_is_conserved_to_first_order() {
    let runs = STEPS.map(|h| pulled_run(conservative(h), 0.5));
    let drifts = runs.each_ref().map(Balance::drift);
    let injected = runs[0].injected;
    for (h, d) in STEPS.iter().zip(drifts) {
        println!(
            "internal step {h} s: energy drift {d:.3e} J ({:.2} % of the {injected:.3e} J the pull puts in)",
            100.0 * d / injected
        );
    }
    // semi-implicit Euler's energy error is O(h ω) of the energy exchanged; h ω ≈ 0.5 for the grasp spring at 1 ms
    assert!(drifts[0] < 0.05 * injected, "drift {} J of {injected} J", drifts[0]);
    assert_first_order("energy drift", &drifts);
}

#[test]
fn with_dissipation_the_energy_lost_is_what_the_dampers_and_the_table_take() {
    let runs = STEPS.map(|h| pulled_run(CellParams { internal_step: h, ..Default::default() }, 0.5));
    let mismatch = runs.each_ref().map(Balance::drift);
    let total = runs[0].total_dissipated();
    let names = ["joint friction", "grasp damping", "modal damping", "link damping", "table friction"];
    for (h, m) in STEPS.iter().zip(mismatch) {
        println!(
            "internal step {h} s: balance off by at most {m:.3e} J of {total:.4e} J dissipated ({:.2} %)",
            100.0 * m / total
        );
    }
    for (name, d) in names.iter().zip(runs[0].dissipated) {
        println!("{name}: {d:.3e} J");
        // each term is exercised, so a wrong one shows in the balance
        assert!(d > 1e-3 * total, "{name} dissipates {d} J of {total} J");
    }
    // the same O(h ω) error as without dissipation, on the energy exchanged (≈ the energy dissipated)
    assert!(mismatch[0] < 0.08 * total, "off by {} J of {total} J", mismatch[0]);
    assert_first_order("dissipation balance", &mismatch);
}

/// Energy of the links intact in `before` and cut in `c`'s state, at `c`'s positions: ½ k |Δ|² each (J).
fn cut_links_energy(c: &Cell, before: &[bool]) -> f64 {
    let intact = &c.state().meat.intact;
    (0..intact.len()).filter(|&l| before[l] && !intact[l]).map(|l| link_energy(c, l)).sum()
}

/// One internal step at which links were cut.
struct Cut {
    /// Their energy at the cut (J).
    energy: f64,
    /// What the cell's own meat energy (`Cell::meat_energy`, from its downdated link matrix) loses at the cut (J).
    own_drop: f64,
    /// The meat's energy after the cut (J).
    meat: f64,
}

/// One internal step over which a knife drag impulse was applied.
struct Drag {
    /// Energy change of the whole cell over the step, less the torques' work, with the cut links' energy
    /// added back, against that of a twin stepped without the impulse from the same state (J).
    measured: f64,
    /// The impulse's work as a kick at the step's start: j · (v + ½ Δv), v the tool velocity at the
    /// step's start and Δv = Λ⁻¹ j the velocity change the impulse alone gives the tool (J).
    kick: f64,
    /// |j| / knife_drag: the links cut at the step before.
    per_link: f64,
    /// j · (knife displacement of the step before): < 0 if the drag opposes the knife's motion.
    against_motion: f64,
}

/// The scripted cut at 0.35 m (the top two layers) under the constant pull, the cutter on computed
/// torque: the coupled part's balance (the puller, the meat and the grasp, which the knife does not
/// touch) with the cut links' energy added back at their cuts, every cut and every knife drag.
struct KnifeRun {
    coupled: Vec<f64>,
    cuts: Vec<Cut>,
    drags: Vec<Drag>,
    intact: Vec<bool>,
}

/// `c` without its pending knife drag impulse.
fn without_drag(c: &Cell) -> Cell {
    let mut twin = c.clone();
    let mut s = twin.state().clone();
    s.drag_impulse = [0.0; 3];
    twin.set_state(&s);
    twin
}

/// What a cut of the links intact in `before` (energy `energy`, J) takes from the cell's own meat energy:
/// the same state with those links intact (its link matrix rebuilt) against `c`'s (downdated).
fn cut_record(c: &mut Cell, before: &[bool], energy: f64) -> Cut {
    let mut intact = c.clone();
    let mut s = intact.state().clone();
    s.meat.intact = before.to_vec();
    intact.set_state(&s);
    let meat = c.meat_energy();
    Cut { energy, own_drop: intact.meat_energy() - meat, meat }
}

fn knife_run(params: CellParams) -> KnifeRun {
    let mut c = cell(params);
    pulled_start(&mut c, &pull());
    let mut ledger = Ledger::new(&c);
    let mc = c.cutter_model().clone();
    let script = KnifeScript::cut_at(&mc, &c.state().cutter.q.clone(), 0.35);
    let h = c.params().internal_step;
    let (mut work, mut source, mut cut) = (0.0, 0.0, 0.0);
    let mut src = ledger.rotation_source(&c);
    let mut coupled = vec![ledger.coupled(&c)];
    let (mut cuts, mut drags) = (vec![], vec![]);
    let mut knife_before = Vector3::from(c.knife());
    for i in 0..(3.0 / h).round() as usize {
        let (qd, qdd) = script.desired(i as f64 * h);
        c.cutter_tau = computed_torque(&mc, &c.state().cutter.q, &c.state().cutter.qd, &qd, &qdd);
        let (before, knife) = (c.state().meat.intact.clone(), Vector3::from(c.knife()));
        let twin = (c.state().drag_impulse != [0.0; 3]).then(|| without_drag(&c));
        let j = Vector3::from(c.state().drag_impulse);
        let jac = *lwr::jacobian::tool_jacobian(&mc, &mut Data::new(&mc), &c.state().cutter.q);
        let tool_v = |c: &Cell| (jac * c.state().cutter.qd).fixed_rows::<3>(0).into_owned();
        let (v, e0) = (tool_v(&c), ledger.total(&c));
        // energy change over the step less the torques' work, the cut links' energy added back
        let mut net = |c: &mut Cell| {
            let (wc, wp) = step(c);
            (ledger.total(c) + cut_links_energy(c, &before) - e0 - wc - wp, wp)
        };
        let (net_c, wp) = net(&mut c);
        if let Some(mut twin) = twin {
            let (net_twin, _) = net(&mut twin);
            drags.push(Drag {
                measured: net_c - net_twin,
                kick: j.dot(&(v + (tool_v(&c) - tool_v(&twin)) * 0.5)),
                per_link: j.norm() / c.params().knife_drag,
                against_motion: j.dot(&(knife - knife_before)),
            });
        }
        knife_before = knife;
        work += wp;
        let s = ledger.rotation_source(&c);
        source += 0.5 * (src + s) * h;
        src = s;
        let e = cut_links_energy(&c, &before);
        if e > 0.0 {
            cuts.push(cut_record(&mut c, &before, e));
        }
        cut += e;
        coupled.push(ledger.coupled(&c) - work - source + cut);
    }
    KnifeRun { coupled, cuts, drags, intact: c.state().meat.intact.clone() }
}

/// The knife run's parameters: every dissipation off, the default cut tolerance.
fn cutting(internal_step: f64, knife_drag: f64) -> CellParams {
    CellParams { cut_tolerance: CellParams::default().cut_tolerance, knife_drag, ..conservative(internal_step) }
}

#[test]
fn a_cut_removes_exactly_the_cut_links_energy() {
    let runs = [STEPS[0], STEPS[1]].map(|h| knife_run(cutting(h, 0.0)));
    let expected: Vec<bool> = common::layers_above(0.35).iter().map(|b| !b).collect();
    let mut drifts = vec![];
    for (h, r) in STEPS.iter().zip(&runs) {
        assert_eq!(r.intact, expected, "the knife cuts the top two layers");
        let cut: f64 = r.cuts.iter().map(|c| c.energy).sum();
        let drift = r.coupled.iter().map(|e| (e - r.coupled[0]).abs()).fold(0.0, f64::max);
        println!("internal step {h} s: {} cuts remove {cut:.4e} J; balance drift {drift:.3e} J", r.cuts.len());
        for c in &r.cuts {
            // `meat.energy`'s link term is a single-precision product, within 10⁻⁶ of the meat's energy
            assert!(
                (c.own_drop - c.energy).abs() <= 1e-6 * c.meat,
                "the cell's meat energy drops by {} J at a cut of links holding {} J",
                c.own_drop,
                c.energy
            );
        }
        // the cuts' energy is large against the integrator's drift, so a cut mis-accounted shows
        assert!(cut > 2.5 * drift, "cuts {cut} J against a drift of {drift} J");
        drifts.push(drift);
    }
    // an energy the cuts remove that is not the cut links' would not shrink with the step
    assert_first_order("balance across the cuts", &drifts);
}

#[test]
fn the_knife_drag_takes_the_work_of_its_impulse() {
    let r = knife_run(cutting(STEPS[0], 0.02));
    let worst = r.drags.iter().map(|d| ((d.measured - d.kick) / d.kick).abs()).fold(0.0, f64::max);
    let work: f64 = r.drags.iter().map(|d| d.measured).sum();
    println!("{} drag steps take {work:.4e} J; the kick's work matches within {worst:.2e} (relative)", r.drags.len());
    for d in &r.drags {
        // one impulse of knife_drag per link the step before cut, against the knife's motion, taking energy
        assert!((d.per_link - d.per_link.round()).abs() < 1e-9 && d.per_link.round() >= 1.0, "{} links", d.per_link);
        assert!(d.against_motion < 0.0 && d.kick < 0.0, "the drag gives the knife {} J", d.kick);
        // O(h): over the step the kicked arm moves h Λ⁻¹ j further against the net joint force
        assert!((d.measured - d.kick).abs() <= 5e-3 * d.kick.abs(), "work {} J, kick {} J", d.measured, d.kick);
    }
    let links: f64 = r.drags.iter().map(|d| d.per_link).sum();
    assert_eq!(links.round() as usize, 26, "every cut link drags the knife once");
}

#[test]
fn without_damping_the_implicit_meat_update_is_the_explicit_one() {
    // semi-implicit Euler (module docs of `plant::cell`) needs W = M when C₀ = 0: then the step is explicit
    let c = cell(conservative(1e-3));
    let m = c.meat();
    let mut s = c.state().meat.clone();
    s.q.iter_mut().enumerate().for_each(|(i, q)| *q = 1e-3 * (0.7 * i as f64).sin());
    s.v.iter_mut().enumerate().for_each(|(i, v)| *v = 1e-2 * (1.3 * i as f64).cos());
    let wrench = [3.0, 30.0, -8.0, 0.4, -0.3, 0.5];
    let mut ws = meat::MeatWorkspace::new(m);
    let dv = meat::implicit_velocity_increment(m, &s, &wrench, 1e-3, &mut ws).to_vec();
    let w_inv = ws.implicit_operator(1e-3).expect("cached").to_vec();
    let n = m.n_modes();
    assert!(m.inv_mass.iter().all(|&x| x == 1.0), "unit modal masses");
    for (k, w) in w_inv.iter().enumerate() {
        assert_eq!(*w, if k % (n + 1) == 0 { 1.0 } else { 0.0 }, "W⁻¹[{}, {}]", k / n, k % n);
    }
    let a = meat::modal_accelerations(m, &s, &wrench, &mut ws).to_vec();
    let scale = a.iter().fold(0.0f64, |x, y| x.max(y.abs()));
    let err = dv.iter().zip(&a).map(|(d, a)| (d - 1e-3 * a).abs()).fold(0.0, f64::max);
    println!("Δq̇ − h q̈: {:.2e} of the largest h q̈", err / (1e-3 * scale));
    // the implicit update's products are single precision: within 10⁻⁶ of the largest increment
    assert!(err <= 1e-6 * 1e-3 * scale, "Δq̇ differs from h q̈ by {err} (largest h q̈ {})", 1e-3 * scale);
}
