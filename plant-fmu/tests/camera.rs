//! The camera's imperfections through the packed FMU (issue 16 item 5, docs/design.md §2.8): Gaussian noise of
//! the set σ on the published midpoints, reproducible by seed; a latency that shifts the frames by exactly the
//! set time; dropped frames at the set rate; a latency that is not a multiple of the period refused. The plant
//! runs alone with zero torques (the arms fall, the grasp spring drags the meat), so the camera never changes
//! the cell, and the truth outputs are the same in every run.

use crate::common;

use cell_interface::names::{self, CAMERA_DROPOUT, CAMERA_LATENCY, CAMERA_NOISE, CAMERA_PERIOD, CAMERA_SEED};
use fmi2::import::{Fmu, Instance};

struct Plant {
    inst: Instance,
    log: common::Messages,
    camera: Vec<u32>,
    truth: Vec<u32>,
}

impl Plant {
    /// Instantiated with the camera's Real parameters and seed; `init` says whether initialization succeeded.
    fn new(params: &[(&str, f64)], seed: i32) -> (Plant, bool) {
        let fmu = Fmu::load(common::plant_fmu()).expect("the FMU loads");
        let (mut inst, log, vr) = common::instantiate_logged(&fmu);
        let coords = |name: fn(usize, usize) -> String| -> Vec<u32> {
            (0..130).flat_map(|k| (0..3).map(move |c| name(k, c))).map(|n| vr[&n]).collect()
        };
        let (camera, truth) = (coords(names::link_coord), coords(names::truth_link_coord));
        inst.setup_experiment(None, 0.0, None).expect("setup");
        for (name, value) in params {
            inst.set_real(&[vr[*name]], &[*value]).expect("a camera parameter");
        }
        inst.set_integer(&[vr[CAMERA_SEED]], &[seed]).expect("the seed");
        inst.enter_initialization_mode().expect("init");
        let ok = inst.exit_initialization_mode().is_ok();
        (Plant { inst, log, camera, truth }, ok)
    }

    fn with(params: &[(&str, f64)], seed: i32) -> Plant {
        let (p, ok) = Plant::new(params, seed);
        assert!(ok, "{params:?}: {}", p.log.lock().expect("log").join("\n"));
        p
    }

    fn read(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        self.inst.get_real(vrs, &mut out).expect("link outputs");
        out
    }

    /// The published midpoints (x, y, z of every link) and the truth at t = 0 and after each of `steps` 1 ms
    /// steps.
    fn run(&mut self, steps: usize) -> Vec<(Vec<f64>, Vec<f64>)> {
        let (camera, truth) = (self.camera.clone(), self.truth.clone());
        let mut rows = vec![(self.read(&camera), self.read(&truth))];
        for i in 0..steps {
            self.inst.do_step(i as f64 * 1e-3, 1e-3, true).expect("a step");
            rows.push((self.read(&camera), self.read(&truth)));
        }
        rows
    }
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn noise_has_mean_zero_and_the_set_sigma_and_leaves_the_cell_alone() {
    let sigma = 1e-3;
    let clean = Plant::with(&[(CAMERA_PERIOD, 0.01)], 0).run(200);
    let noisy = Plant::with(&[(CAMERA_PERIOD, 0.01), (CAMERA_NOISE, sigma)], 7).run(200);
    let mut d = vec![];
    for (i, ((c, ct), (n, nt))) in clean.iter().zip(&noisy).enumerate() {
        assert_eq!(bits(ct), bits(nt), "step {i}: the truth does not depend on the camera");
        if i % 10 == 0 {
            d.extend(n.iter().zip(c).map(|(a, b)| a - b));
        }
    }
    let n = d.len() as f64;
    let mean = d.iter().sum::<f64>() / n;
    let std = (d.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    eprintln!("{n} samples: mean {mean:e} m (standard error {:e}), std {std:e} m", sigma / n.sqrt());
    assert!(n > 8000.0);
    assert!(mean.abs() < 4.0 * sigma / n.sqrt(), "mean {mean:e}");
    assert!((std / sigma - 1.0).abs() < 0.1, "std {std:e} against {sigma:e}");
    // about 68 % within one σ, as for a Gaussian
    let within = d.iter().filter(|x| x.abs() < sigma).count() as f64 / n;
    assert!((within - 0.6827).abs() < 0.03, "{within} within one sigma");
}

#[test]
fn the_same_seed_gives_the_same_frames_bit_for_bit_and_another_seed_others() {
    let params = [(CAMERA_PERIOD, 0.01), (CAMERA_NOISE, 5e-4), (CAMERA_DROPOUT, 0.3), (CAMERA_LATENCY, 0.02)];
    let camera = |seed| -> Vec<Vec<u64>> { Plant::with(&params, seed).run(150).iter().map(|(c, _)| bits(c)).collect() };
    let (a, b, c) = (camera(42), camera(42), camera(43));
    assert!(a == b, "seed 42 twice");
    let differ = a.iter().zip(&c).filter(|(x, y)| x != y).count();
    assert!(differ > 140, "seeds 42 and 43: {differ} of 151 points differ");
}

#[test]
fn latency_publishes_the_frame_taken_that_long_before_exactly() {
    let period = 0.01;
    let clean = Plant::with(&[(CAMERA_PERIOD, period)], 0).run(200);
    for frames in [1, 3] {
        let latency = frames as f64 * period;
        let late = Plant::with(&[(CAMERA_PERIOD, period), (CAMERA_LATENCY, latency)], 0).run(200);
        let shift = 10 * frames;
        for (i, (published, _)) in late.iter().enumerate() {
            // before start + latency: the frame taken at the start (the cell at rest)
            let taken = &clean[i.saturating_sub(shift)].0;
            assert_eq!(bits(published), bits(taken), "latency {latency} s, step {i}");
        }
        assert_ne!(bits(&late[100].0), bits(&clean[100].0), "the frames move");
    }
}

#[test]
fn dropout_holds_the_set_fraction_of_frames() {
    // a frame at every communication point, each with new noise: a held frame is one equal to the last
    let p = 0.3;
    let rows = Plant::with(&[(CAMERA_PERIOD, 0.0), (CAMERA_NOISE, 1e-4), (CAMERA_DROPOUT, p)], 3).run(3000);
    let held = rows.windows(2).filter(|w| w[0].0 == w[1].0).count() as f64;
    let n = (rows.len() - 1) as f64;
    let se = (p * (1.0 - p) / n).sqrt();
    eprintln!("{held} of {n} frames held: {:.4} (p = {p}, standard error {se:.4})", held / n);
    assert!((held / n - p).abs() < 4.0 * se, "{} held", held / n);
    let none = Plant::with(&[(CAMERA_PERIOD, 0.0), (CAMERA_NOISE, 1e-4)], 3).run(300);
    assert!(none.windows(2).all(|w| w[0].0 != w[1].0), "dropout 0 holds no frame");
}

#[test]
fn a_latency_that_is_not_a_multiple_of_the_period_is_refused_naming_both() {
    for (period, latency) in [(0.04, 0.05), (0.0, 0.01)] {
        let (p, ok) = Plant::new(&[(CAMERA_PERIOD, period), (CAMERA_LATENCY, latency)], 0);
        let log = p.log.lock().expect("log").join("\n");
        assert!(!ok, "period {period}, latency {latency}: initialized");
        assert!(log.contains(CAMERA_LATENCY) && log.contains(CAMERA_PERIOD), "{log}");
    }
}
