//! Shared test helpers: the default modal file (generated through xtask like the packed FMU) and
//! small controllers that produce joint torques from the `lwr` model.
#![allow(dead_code)]

use lwr::{Data, Model, Vector6, Vector7};
use meat::modal_file::ModalData;
use plant::cell::{Cell, CellParams};
use std::sync::{Mutex, OnceLock};

/// The default modal data (default sizes, docs/design.md §2.3), generated once through `xtask::plant_resources`.
pub fn modal_data() -> ModalData {
    static DATA: OnceLock<ModalData> = OnceLock::new();
    static LOCK: Mutex<()> = Mutex::new(());
    DATA.get_or_init(|| {
        let _g = LOCK.lock().unwrap_or_else(|p| p.into_inner());
        let dir = xtask::plant_resources().expect("the meat modal file can be generated");
        ModalData::read(&dir.join(plant::fmu::MODAL_FILE)).expect("the modal file reads")
    })
    .clone()
}

pub fn cell(params: CellParams) -> Cell {
    Cell::new(modal_data(), params).expect("valid parameters")
}

/// The packed plant FMU, rebuilt and repacked once per test binary (one test at a time).
pub fn plant_fmu() -> std::path::PathBuf {
    static PATH: OnceLock<std::path::PathBuf> = OnceLock::new();
    static LOCK: Mutex<()> = Mutex::new(());
    let _g = LOCK.lock().unwrap_or_else(|p| p.into_inner());
    PATH.get_or_init(|| {
        let f = xtask::find("plant").expect("registered");
        xtask::build(&[f]).expect("the plant builds");
        xtask::pack(f).expect("the plant packs")
    })
    .clone()
}

/// The FMU's messages, as an instance's logger collects them.
pub type Messages = std::sync::Arc<Mutex<Vec<String>>>;

/// An instance of `fmu` whose messages are collected, and its value references by name.
pub fn instantiate_logged(
    fmu: &fmi2::import::Fmu,
) -> (fmi2::import::Instance, Messages, std::collections::HashMap<String, u32>) {
    let log = Messages::default();
    let sink = log.clone();
    let inst = fmu
        .instantiate("plant", false, true, move |r: fmi2::import::LogRecord| sink.lock().expect("log").push(r.message))
        .expect("instantiates");
    let vr = fmu.model_description().variables.iter().map(|v| (v.name.clone(), v.value_reference)).collect();
    (inst, log, vr)
}

/// Gravity compensation torques of a robot at q (N·m).
pub fn gravity(model: &Model, q: &Vector7) -> Vector7 {
    let mut d = Data::new(model);
    lwr::rnea::gravity(model, &mut d, q)
}

/// τ = g(q) + Jᵀ h − A(q) k_d q̇: exerts the wrench h on the environment, joint damping (rate
/// k_d, 1/s, scaled by the inertia so the 1 ms zero-order hold stays stable at the light wrist) to settle.
pub fn force_hold(model: &Model, q: &Vector7, qd: &Vector7, h: &Vector6, kd: f64) -> Vector7 {
    let mut d = Data::new(model);
    let g = lwr::rnea::gravity(model, &mut d, q);
    let a = *lwr::crba::mass_matrix(model, &mut d, q);
    let j = *lwr::jacobian::tool_jacobian(model, &mut d, q);
    g + j.transpose() * h - a * qd * kd
}

/// Joint-space computed torque τ = A (q̈_d + K_p e + K_d ė) + H, ω = 50 rad/s, ζ = 1.
pub fn computed_torque(model: &Model, q: &Vector7, qd: &Vector7, q_des: &Vector7, qd_des: &Vector7) -> Vector7 {
    let mut d = Data::new(model);
    let a = *lwr::crba::mass_matrix(model, &mut d, q);
    let h = lwr::rnea::nonlinear_effects(model, &mut d, q, qd);
    let (kp, kd) = (2500.0, 100.0);
    a * ((q_des - q) * kp + (qd_des - qd) * kd) + h
}

/// docs/design.md §2's cutting surface y_s(x, z) (m).
pub fn y_surface(x: f64, z: f64) -> f64 {
    0.22 + 0.8 * (x - 0.5).powi(2) + 0.15 * (z - 0.32)
}

/// A scripted knife path: joint-space waypoints from inverse kinematics (knife down, R_init),
/// linearly interpolated; the test drives the cutter to it with [`computed_torque`].
pub struct KnifeScript {
    /// (time (s), joint positions (rad)).
    pub waypoints: Vec<(f64, Vector7)>,
}

impl KnifeScript {
    /// Home → above the start (x = 0.36) → down to `depth` → along the guide curve of the top
    /// intact region (y_s(x, depth + 0.01)) every 2 cm to x = 0.64 → up to 0.40. Ends at 3.0 s.
    pub fn cut_at(model: &Model, q_home: &Vector7, depth: f64) -> Self {
        let y = |x: f64| y_surface(x, depth + 0.01);
        let mut targets = vec![(0.5, [0.36, y(0.36), 0.40]), (1.0, [0.36, y(0.36), depth])];
        for i in 1..=14 {
            let x = 0.36 + 0.02 * i as f64;
            targets.push((1.0 + 0.1 * i as f64, [x, y(x), depth]));
        }
        targets.push((2.9, [0.64, y(0.64), 0.40]));
        Self::through(model, q_home, &targets)
    }

    /// From home (at t = 0) through knife-tip targets `(time (s), world point (m))`, knife down (R_init).
    pub fn through(model: &Model, q_home: &Vector7, targets: &[(f64, [f64; 3])]) -> Self {
        let mut d = Data::new(model);
        let r_init = lwr::kinematics::forward(model, &mut d, q_home).rotation;
        let mut waypoints = vec![(0.0, *q_home)];
        let mut q = *q_home;
        for &(t, p) in targets {
            let target = lwr::Placement::new(r_init, lwr::Vector3::from(p));
            let sol = lwr::ik::solve(model, &mut d, &target, &q, &lwr::ik::IkOptions::default()).expect("IK converges");
            q = sol.q;
            waypoints.push((t, q));
        }
        Self { waypoints }
    }

    /// Desired (q, q̇) at t.
    pub fn desired(&self, t: f64) -> (Vector7, Vector7) {
        for w in self.waypoints.windows(2) {
            let ((t0, q0), (t1, q1)) = (w[0], w[1]);
            if t < t1 {
                let s = ((t - t0) / (t1 - t0)).clamp(0.0, 1.0);
                return (q0 + (q1 - q0) * s, (q1 - q0) / (t1 - t0));
            }
        }
        (self.waypoints.last().map(|w| w.1).unwrap_or_default(), Vector7::zeros())
    }
}

/// Links the knife at `depth` must cut: the layers above it (k = column · 10 + layer).
pub fn layers_above(depth: f64) -> Vec<bool> {
    (0..130).map(|k| 0.365 - 0.01 * (k % 10) as f64 > depth).collect()
}

/// The meat's mechanical energy from its definition (J): modal kinetic and strain energy, plus
/// ½ k |u_B − u_A|² for every intact link from its ends' displacements (not from the link matrix
/// `meat::energy` uses).
pub fn meat_energy_by_definition(c: &Cell) -> f64 {
    let (m, s) = (c.meat(), &c.state().meat);
    let modal: f64 =
        (0..m.n_modes()).map(|i| 0.5 * (s.v[i] * s.v[i] / m.inv_mass[i] + m.stiffness[i] * s.q[i] * s.q[i])).sum();
    let links: f64 = (0..m.n_links()).filter(|&l| s.intact[l]).map(|l| link_energy(c, l)).sum();
    modal + links
}

/// ½ k |u_B − u_A|² of link `l` from its ends' displacements, intact or not (J).
pub fn link_energy(c: &Cell, l: usize) -> f64 {
    let m = c.meat();
    let (ua, ub) = meat::dynamics::link_end_displacements(m, &c.state().meat.q, l);
    0.5 * m.params.link_stiffness * (0..3).map(|i| (ub[i] - ua[i]).powi(2)).sum::<f64>()
}
