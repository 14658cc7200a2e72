//! `master bench`: the master's per-step overhead with two `wide` FMUs chained both ways (a.y[i] → b.u[i]
//! and b.y[i] → a.u[i], 600 values exchanged per step, the size of the cell's exchange), against the same
//! calls made directly on the importer (no master), so the ratio is the master's own cost. The master sets
//! every input every step here (`set_all_inputs`), as the importer loop does: the pair's values stay 0 (the
//! start values, times the gain), so skipping unchanged inputs would set none after the first step; that
//! case is timed on its own line (the cost of comparing 600 values against those last set).

use crate::connections::{ConnectionSpec, Connections, ConnectionsFile};
use crate::error::{Error, Result};
use crate::fmu_log::LogHub;
use crate::stepping::{FirstInputs, Order, Schedule, SimOptions, Simulation};
use crate::system::System;
use std::path::Path;
use std::time::Instant;

/// The chained pair, ready to step `steps` steps of 1 ms, setting every input every step.
pub fn chained_pair(wide: &Path, steps: u64, order: Order) -> Result<(System, Simulation)> {
    chained_pair_setting(wide, steps, order, true)
}

/// The chained pair; `set_all_inputs` false skips the inputs that did not change (all of them after the first
/// step: the values stay 0).
pub fn chained_pair_setting(
    wide: &Path,
    steps: u64,
    order: Order,
    set_all_inputs: bool,
) -> Result<(System, Simulation)> {
    let mut system = System::default();
    system.add(Some("a"), wide)?;
    system.add(Some("b"), wide)?;
    let n = system.components.first().map_or(0, |c| c.variables().iter().filter(|v| v.name.starts_with("u[")).count());
    let mut connections = Vec::new();
    for i in 1..=n {
        connections.push(ConnectionSpec { from: format!("a.y[{i}]"), to: format!("b.u[{i}]") });
        connections.push(ConnectionSpec { from: format!("b.y[{i}]"), to: format!("a.u[{i}]") });
    }
    let conns = Connections::build(&system, Some(&ConnectionsFile { equal_names: false, connections }))?;
    let schedule = Schedule::new(0.0, steps as f64 * 1e-3, 1e-3)?;
    let logs = LogHub::new(None, true)?;
    let options = SimOptions {
        schedule,
        tolerance: None,
        order,
        first_inputs: FirstInputs::Outputs,
        set_all_inputs,
        debug_logging: false,
    };
    let mut sim = Simulation::new(&system, &conns, &[], options, &logs)?;
    sim.initialize(&system, &[])?;
    Ok((system, sim))
}

/// ns per step of the master loop (every input set every step, or with `set_all_inputs` false the unchanged
/// ones skipped).
pub fn master_ns_per_step(wide: &Path, steps: u64, order: Order, set_all_inputs: bool) -> Result<f64> {
    let (_system, mut sim) = chained_pair_setting(wide, steps, order, set_all_inputs)?;
    let t = Instant::now();
    while !sim.finished() {
        sim.step()?;
    }
    Ok(t.elapsed().as_nanos() as f64 / steps as f64)
}

/// ns per step of the same exchange written directly against the importer.
pub fn raw_ns_per_step(wide: &Path, steps: u64) -> Result<f64> {
    let fmu = fmi2::import::Fmu::load(wide)?;
    let md = fmu.model_description();
    let vr =
        |p: &str| md.variables.iter().filter(|v| v.name.starts_with(p)).map(|v| v.value_reference).collect::<Vec<_>>();
    let (u, y) = (vr("u["), vr("y["));
    let mut a = fmu.instantiate("a", false, false, |_| {})?;
    let mut b = fmu.instantiate("b", false, false, |_| {})?;
    for i in [&mut a, &mut b] {
        i.setup_experiment(None, 0.0, None)?;
        i.enter_initialization_mode()?;
        i.exit_initialization_mode()?;
    }
    let (mut ya, mut yb) = (vec![0.0; y.len()], vec![0.0; y.len()]);
    let h = 1e-3;
    let t0 = Instant::now();
    for n in 0..steps {
        let t = n as f64 * h;
        b.set_real(&u, &ya)?;
        a.set_real(&u, &yb)?;
        a.do_step(t, h, true)?;
        b.do_step(t, h, true)?;
        a.get_real(&y, &mut ya)?;
        b.get_real(&y, &mut yb)?;
    }
    Ok(t0.elapsed().as_nanos() as f64 / steps as f64)
}

/// The subcommand.
pub fn run(steps: u64, wide: Option<&Path>) -> Result<()> {
    if steps == 0 {
        return Err(Error::config("--steps must be positive"));
    }
    let path = match wide {
        Some(p) => p.to_owned(),
        None => {
            crate::demo::ensure_packed(&["wide"])?.into_iter().next().ok_or_else(|| Error::config("no wide FMU"))?
        }
    };
    // Warm up once (page faults, caches), then take the best of three for each.
    let _ = master_ns_per_step(&path, steps.min(2000), Order::Jacobi, true)?;
    let best = |f: &dyn Fn() -> Result<f64>| -> Result<f64> { Ok(f()?.min(f()?).min(f()?)) };
    let raw = best(&|| raw_ns_per_step(&path, steps))?;
    let jacobi = best(&|| master_ns_per_step(&path, steps, Order::Jacobi, true))?;
    let gs = best(&|| master_ns_per_step(&path, steps, Order::GaussSeidel, true))?;
    let skipped = best(&|| master_ns_per_step(&path, steps, Order::Jacobi, false))?;
    println!("two wide FMUs chained both ways, 600 Real values exchanged per step, {steps} steps (best of 3):");
    println!("  importer loop (no master)  {raw:>10.0} ns/step");
    println!("  master, Jacobi             {jacobi:>10.0} ns/step  ({:.2}x the importer loop)", jacobi / raw);
    println!("  master, Gauss-Seidel       {gs:>10.0} ns/step  ({:.2}x)", gs / raw);
    println!("  master, Jacobi, unchanged inputs not set again (all of them here: the values stay 0)");
    println!("                             {skipped:>10.0} ns/step  ({:.2}x)", skipped / raw);
    println!(
        "compare with the C loop of crates/fmi2/benches/c_baseline (same FMU calls, plain C) for the master-vs-C ratio"
    );
    Ok(())
}
