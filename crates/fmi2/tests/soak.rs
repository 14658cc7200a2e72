//! Soak (issue 15): the plant and the controller, from their packed FMUs in target/fmu, through many whole
//! lives in one process — instantiate, set up, initialize, 100 steps, get the FMU state, set it back,
//! reset, initialize again, free — with no growth in resident memory.
//!
//! Resident memory is read from /proc/self/status (`VmRSS`) after a warm-up of [`WARM_UP`] cycles (the
//! allocator's arenas and the FMU's lazily built tables reach their size) and at the end, and so are the bytes
//! the C allocator holds in use (glibc's `mallinfo2`, every arena, the FMUs' allocations included: the Rust
//! code of both sides allocates through malloc). Resident memory misses a leak as long as it fits in memory
//! the allocator freed earlier; the bytes in use count every leaked one. The default run makes [`CYCLES`]
//! plant cycles and [`LONG_CYCLES`] controller cycles; `FUZZ_CALLS` set (the long run of
//! tests/fuzz_state_machine.rs) makes [`LONG_CYCLES`] of both. The same cycles that leak one Box per cycle,
//! holding a copy of the serialized FMU state (what a lost snapshot would leak), show that the bounds catch a
//! leak of that size. One test function, so that nothing else runs in the process while it measures. The
//! packed FMUs are built by `FMU_PROFILE=dev cargo run -p xtask -- pack`; without them the test says so and
//! passes, unless `REQUIRE_ALL` is set.

mod common;

use fmi2::import::{Fmu, StepOutcome};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

const WARM_UP: usize = 50;
const CYCLES: usize = 100;
const LONG_CYCLES: usize = 1000;
const STEPS: usize = 100;

/// The size of the serialized FMU state the leaking cycles lose, each.
static LEAKED: AtomicUsize = AtomicUsize::new(0);

/// Growth of resident memory allowed after the warm-up, in kB: 20 kB a cycle over the default plant run.
/// Identical cycles reuse the allocator's freed memory, so the figure barely moves.
const BOUND_KB: i64 = 2 * 1024;

/// Growth of the bytes in use allowed after the warm-up, in kB: less than one leaked controller state (5 kB)
/// a cycle over its cycles; what stays in use between cycles (log buffers, caches) is the same each time.
const HEAP_BOUND_KB: i64 = 1024;

/// glibc's `struct mallinfo2`.
#[repr(C)]
struct MallInfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

extern "C" {
    fn mallinfo2() -> MallInfo2;
}

/// The bytes malloc holds in use, in kB: allocated chunks of every arena and mmap'ed chunks.
fn heap_kb() -> i64 {
    // SAFETY: glibc's mallinfo2 takes no argument and returns a plain struct.
    let m = unsafe { mallinfo2() };
    ((m.uordblks + m.hblkhd) / 1024) as i64
}

fn rss_kb() -> i64 {
    let status = std::fs::read_to_string("/proc/self/status").expect("/proc/self/status");
    let line = status.lines().find(|l| l.starts_with("VmRSS:")).expect("a VmRSS line");
    line.split_whitespace().nth(1).and_then(|kb| kb.parse().ok()).expect("VmRSS in kB")
}

fn packed(id: &str) -> Option<Fmu> {
    common::packed(id).map(|path| Fmu::load(&path).expect("the packed FMU loads"))
}

/// One life of an instance; with `leak`, a copy of its serialized state is leaked.
fn cycle(fmu: &Fmu, step: f64, leak: bool) {
    let mut i = fmu.instantiate("soak", false, false, |_| {}).expect("instantiate");
    let initialize = |i: &mut fmi2::import::Instance| {
        i.setup_experiment(None, 0.0, None).expect("setup");
        i.enter_initialization_mode().expect("enter");
        i.exit_initialization_mode().expect("exit");
    };
    initialize(&mut i);
    for n in 0..STEPS {
        assert_eq!(i.do_step(n as f64 * step, step, true).expect("a step"), StepOutcome::Completed);
    }
    let state = i.get_fmu_state().expect("get state");
    if leak {
        let bytes = i.serialize_fmu_state(&state).expect("serialize");
        LEAKED.store(bytes.len(), Ordering::Relaxed);
        Box::leak(bytes.into_boxed_slice());
    }
    i.set_fmu_state(&state).expect("set state");
    i.free_fmu_state(state).expect("free state");
    i.reset().expect("reset");
    initialize(&mut i);
}

/// Runs `cycles` cycles after the warm-up; returns the growth of resident memory and of the bytes in use, in kB.
fn soak(fmu: &Fmu, cycles: usize, leak: bool) -> (i64, i64) {
    let step = fmu.model_description().default_experiment.as_ref().and_then(|d| d.step_size).unwrap_or(1e-3);
    for _ in 0..WARM_UP {
        cycle(fmu, step, false);
    }
    let (rss, heap, started) = (rss_kb(), heap_kb(), Instant::now());
    for _ in 0..cycles {
        cycle(fmu, step, leak);
    }
    let (rss_end, heap_end) = (rss_kb(), heap_kb());
    let name = &fmu.model_description().model_name;
    let what = if leak {
        format!(", leaking its {} kB state each cycle", LEAKED.load(Ordering::Relaxed) / 1024)
    } else {
        String::new()
    };
    eprintln!(
        "{name}{what}: {cycles} cycles in {:.1} s; after {WARM_UP} warm-up cycles / at the end: resident {rss} / \
         {rss_end} kB, in use {heap} / {heap_end} kB",
        started.elapsed().as_secs_f64()
    );
    (rss_end - rss, heap_end - heap)
}

#[test]
fn the_plant_and_the_controller_live_many_lives_without_growing() {
    let long = std::env::var_os("FUZZ_CALLS").is_some();
    let (Some(plant), Some(controller)) = (packed("plant"), packed("controller")) else { return };
    // The controller's cycles are cheap: it makes the long run's count by default.
    let runs = [(&plant, if long { LONG_CYCLES } else { CYCLES }), (&controller, LONG_CYCLES)];
    for (fmu, cycles) in runs {
        let (rss, heap) = soak(fmu, cycles, false);
        let name = &fmu.model_description().model_name;
        assert!(rss < BOUND_KB && heap < HEAP_BOUND_KB, "{name}: resident memory grew by {rss} kB, in use {heap} kB");
    }
    // The bounds are tight enough: a leaked FMU state per cycle exceeds the bytes in use bound (and the plant's
    // the resident one).
    for (fmu, cycles) in runs {
        let (rss, heap) = soak(fmu, cycles, true);
        let name = &fmu.model_description().model_name;
        assert!(heap > HEAP_BOUND_KB, "{name}: a leaked state per cycle grew the bytes in use by {heap} kB only");
        assert!(
            name != "plant" || rss > BOUND_KB,
            "{name}: a leaked state per cycle grew resident memory by {rss} kB only"
        );
    }
}
