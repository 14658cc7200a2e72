"""An independent master runs the cell: fmpy's SSP simulator (`simulate_ssp`, fmpy 0.3.32) on an `.ssp` built
from the checked-in ssp/cell.ssd and the packed FMUs must give the numbers of our master on the same
SystemStructure.ssd, over the first 1.5 s of the scenario (approach of passage 1; the arms, the knife, the
pull ramp and the controller's torques all move).

What `fmpy.ssp.simulation.simulate_ssp` does (read in fmpy/ssp/simulation.py and ssd.py of 0.3.32):

- Order: Jacobi. Per step, component by component in the .ssd's order: set the inputs from the input
  connectors' values, fmi2DoStep, read the outputs into the output connectors; only after every component
  has stepped are the values copied along the connections. So each FMU sees the others' outputs of the
  previous communication point, as in our `--order jacobi`.
- First step: every connector starts at 0.0 and nothing is read at t0, so in the first step every connected
  input is 0 (Real), 0 (Integer) or false (Boolean), not the outputs at t0: the controller computes its
  first command from q = 0, no links and no wrench (it saturates), and the plant runs its first step with no
  torque. Our master passes the outputs at t0; `--first-step-inputs zero` reproduces fmpy's first step. With
  the default the two runs differ from the first step on (test_default_first_step_differs), and not only
  for a while: the controller's task-space loop forgets the kick (knife within about 1e-8 m after 1 s), but
  the cutter's redundant 7th degree of freedom (its null space) is only damped, so its joints keep an
  offset (measured: q1 about 0.04 rad apart at 1.5 s; the test asserts both, with margins).
- Time: a running sum, `time += step_size`, passed to fmi2DoStep, and the loop runs `while time < stop`. With
  h = 1 ms to 1.5 s that is 1501 steps, and t_n differs from our t0 + n·h in the last bits. We therefore
  compare at h = 2**-10 s (1536 steps to 1.5 s): the sum is then exact, every call gets the same arguments
  from both masters, and we require **bit-identical** values for every output of both FMUs, at every
  step. The 1 ms step is compared too, with a tolerance justified below.
- Results: one row per step, holding the connectors' values *after* the step but labelled with the time at
  its *start* (row n is our row n + 1, at t_{n+1}); no row for t0. Columns are `component.connector`
  (`plant.cutter.q[1]`, brackets and dots are fine), every declared connector, inputs and outputs: which is
  why ssp/cell.ssd declares every input and output of both FMUs as a connector.
- Types: Real, Integer and Boolean connections work (Booleans come back as numpy bools); String connectors
  raise. Transformations on connections are not applied.
- Every input connector must be connected: for one that is not, `get_connections` reuses the previous
  connection's source (or raises UnboundLocalError). The generator (`cargo run -p xtask -- ssp`) refuses to
  write such a file.
- Parameters: ParameterBindings in the .ssd are parsed but not applied; only the `parameter_set` argument
  is, and its values are the .ssv strings, so a Boolean "false" is set as true (`value != 0.0`). This test
  runs the FMUs' defaults. No stopTime is passed to fmi2SetupExperiment.
- `fmpy.ssp.simulate` is the command-line module: importing it parses sys.argv (under pytest it exits), so
  the function is imported from `fmpy.ssp.simulation`.

Runtime: fmpy sets and gets every connector with one ctypes call each (568 connections, 1151 connectors),
about 7 ms per step against 0.3 ms for our master (dev-profile FMUs), so each fmpy run of 1.5 s takes
10-11 s on the 2-core machine when it is idle (15-25 s when it is busy compiling); the module, two fmpy
runs and three of ours, 25-50 s."""
import shutil
import zipfile

import numpy as np
import pytest

from conftest import ROOT, fmu_path, read_csv, run_master

STOP = 1.5
EXACT_STEP = 2.0 ** -10  # dyadic: fmpy's running sum of steps is exactly n·h
COMPONENTS = ("plant", "controller")

# Signals that move in the window, checked for motion so that agreement means something.
MOVING = ["plant.cutter.q[2]", "plant.cutter.q[4]", "plant.knife.y", "plant.puller.q[2]", "plant.puller.wrench[2]",
          "plant.opening", "controller.cutter.tau[2]", "controller.puller.tau[2]", "controller.target.y",
          "controller.guide.a0", "controller.phase"]


@pytest.fixture(scope="module")
def cell(tmp_path_factory):
    """The .ssp archive (SystemStructure.ssd = ssp/cell.ssd, resources/<id>.fmu) and the same files
    unpacked, which our master reads (the .ssd's sources are relative to its folder)."""
    d = tmp_path_factory.mktemp("ssp")
    stage = d / "cell"
    (stage / "resources").mkdir(parents=True)
    shutil.copy(ROOT / "ssp" / "cell.ssd", stage / "SystemStructure.ssd")
    for name in COMPONENTS:
        shutil.copy(fmu_path(name), stage / "resources" / f"{name}.fmu")
    archive = d / "cell.ssp"
    with zipfile.ZipFile(archive, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(stage / "SystemStructure.ssd", "SystemStructure.ssd")
        for name in COMPONENTS:
            z.write(stage / "resources" / f"{name}.fmu", f"resources/{name}.fmu")
    return archive, stage / "SystemStructure.ssd"


def simulate_with_fmpy(archive, step):
    from fmpy.ssp.simulation import simulate_ssp

    return simulate_ssp(str(archive), start_time=0.0, stop_time=STOP, step_size=step)


def run_ours(master_bin, ssd, out, step, first):
    run_master(master_bin, "--connections", ssd, "--stop", STOP, "--step", repr(step), "--order", "jacobi",
               "--first-step-inputs", first, "--out", out, "--no-plots")
    return read_csv(out / "results.csv")


@pytest.fixture(scope="module")
def fmpy_exact(cell):
    return simulate_with_fmpy(cell[0], EXACT_STEP)


def test_ssd_declares_and_connects_every_input_and_output(cell):
    from fmpy import read_model_description
    from fmpy.ssp.ssd import find_components, get_connections, read_ssd

    ssd = read_ssd(str(cell[0]))  # validates against the SSP 1.0 schema
    components = {c.name: c for c in find_components(ssd.system)}
    assert list(components) == list(COMPONENTS)
    for name, c in components.items():
        md = read_model_description(fmu_path(name))
        io = {(v.name, v.causality) for v in md.modelVariables if v.causality in ("input", "output")}
        assert {(k.name, k.kind) for k in c.connectors} == io, name
        assert c.source == f"resources/{name}.fmu"
    pairs = [(a.parent.name, a.name, b.parent.name, b.name) for a, b in get_connections(ssd.system)]
    assert len(pairs) == len(set(pairs)) == 568
    assert all(a != c and b == d for a, b, c, d in pairs), "equal names, between the two components"
    assert ("plant", "link[130].intact", "controller", "link[130].intact") in pairs
    assert ("controller", "puller.tau[7]", "plant", "puller.tau[7]") in pairs


def test_fmpy_simulate_ssp_matches_the_master_bit_for_bit(master_bin, cell, fmpy_exact, tmp_path):
    """h = 2**-10 s, our master with --order jacobi --first-step-inputs zero: the same calls with the same
    arguments in the same order, so every output of both FMUs must be identical at every step."""
    ours = run_ours(master_bin, cell[1], tmp_path / "ours", EXACT_STEP, "zero")
    theirs = fmpy_exact
    n = round(STOP / EXACT_STEP)
    assert len(theirs) == n and len(ours["time"]) == n + 1
    assert list(theirs["time"]) == [k * EXACT_STEP for k in range(n)], "fmpy labels a row with its step's start"
    assert ours["time"][1:] == [(k + 1) * EXACT_STEP for k in range(n)]
    columns = [k for k in ours if k != "time"]
    from fmpy import read_model_description

    outputs = sum(
        sum(v.causality == "output" for v in read_model_description(fmu_path(name)).modelVariables)
        for name in COMPONENTS
    )
    assert outputs > 1100, "the plant's 1080 outputs (its 520 truth.link[k].* among them) and the controller's"
    assert len(columns) == outputs, "every output of the plant and the controller"
    differ = [k for k in columns if ours[k][1:] != [float(x) for x in theirs[k]]]
    assert not differ, f"{len(differ)} outputs differ, e.g. {differ[:5]}"
    for k in MOVING:
        assert np.ptp(ours[k]) > 1e-4, f"{k} does not move in the window"


def test_fmpy_simulate_ssp_matches_the_master_at_1_ms(master_bin, cell, tmp_path):
    """h = 1 ms. The calls differ only in the time: fmpy's t_n is a running sum of 0.001, ours t0 + n·h. Over
    1500 steps they differ by at most n·ε·t_n ≈ 1500 · 1.1e-16 · 1.5 s ≈ 2.5e-13 s a priori (5.5e-14 s in fact),
    2.5e-10 of a step. For a smooth model a signal evaluated that much earlier or later moves by about that
    fraction of its change over one step: 1e-8 of it covers that 40 times. The plant is not smooth at the
    last bits, though: its meat products round their inputs (modal coordinates, velocities, forces) to single
    precision (meat::implicit, "Precision"), so an input that differs between the two runs by far less than
    half an f32 ulp is either rounded the same way or one ulp, 6e-8 of it, apart. Such a flip perturbs the
    step by about 1e-7 of the quantities rounded, which are of the size of the whole motion (B's rigid
    translation enters every link midpoint), and the perturbation stays in the state. So besides 1e-8 of
    each output's largest one-step change we allow 1e-5 of its largest magnitude or range over the run (a
    hundred flips' 1e-7 each, over 1500 steps of a few hundred rounded values), plus 1e-12 absolute: still
    below what a difference in the protocol would make (an input one step late moves an output by a whole
    step's change, ≥ 1e-4 of its magnitude for the joints and the midpoints). Measured: at most 1.9e-7 of a
    magnitude (a puller joint velocity, near zero), about a quarter of the outputs identical;
    before the f32 products at most 2e-11 of a one-step change. (fmpy takes a 1501st step: its sum after
    1500 steps is below 1.5.)"""
    h = 1e-3
    theirs = simulate_with_fmpy(cell[0], h)
    ours = run_ours(master_bin, cell[1], tmp_path / "ours", h, "zero")
    n = round(STOP / h)
    assert len(theirs) == n + 1, "fmpy's running sum stays below 1.5 after 1500 steps and takes one more"
    assert len(ours["time"]) == n + 1
    used, identical = [], 0
    for k in (k for k in ours if k != "time"):
        a = np.array(ours[k][1:])
        b = np.asarray(theirs[k][:n], dtype=float)
        step_change = np.max(np.abs(np.diff(a)))
        size = max(np.max(a) - np.min(a), np.max(np.abs(a)))
        tol = 1e-8 * step_change + 1e-5 * size + 1e-12
        d = np.max(np.abs(a - b))
        assert d <= tol, f"{k}: |ours - fmpy| = {d:.3g} > {tol:.3g} (largest one-step change {step_change:.3g}, size {size:.3g})"
        identical += d == 0
        if size > 1e-9:
            used.append((d / size, k))
    worst = max(used)
    print(f"1 ms: {identical} of {len(ours) - 1} outputs identical; largest difference {worst[0]:.2g} of a "
          f"magnitude ({worst[1]})")


def test_default_first_step_differs(master_bin, cell, fmpy_exact, tmp_path):
    """With the default (the outputs at t0 feed the first step) the plant's first step has the controller's
    command at t0 (the gravity torques) where fmpy's has none, and the controller's first command is the
    one for the real initial state where fmpy's is for q = 0, saturated."""
    ours = run_ours(master_bin, cell[1], tmp_path / "ours", EXACT_STEP, "outputs")
    theirs = fmpy_exact
    assert ours["plant.cutter.q[2]"][1] != float(theirs["plant.cutter.q[2]"][0]), "the plant's first step"
    tau_ours, tau_fmpy = ours["controller.cutter.tau[2]"][1], float(theirs["controller.cutter.tau[2]"][0])
    assert abs(tau_fmpy) > 5 * abs(tau_ours), (tau_ours, tau_fmpy)
    q_ours, q_fmpy = np.array(ours["plant.cutter.q[1]"][1:]), np.asarray(theirs["plant.cutter.q[1]"], dtype=float)
    knife = max(np.max(np.abs(np.array(ours[f"plant.knife.{a}"][1:]) - theirs[f"plant.knife.{a}"])[-500:]) for a in "xyz")
    q1_apart = abs(q_ours[-1] - q_fmpy[-1])
    print(f"default first step vs fmpy: cutter q1 apart by {q1_apart:.3g} rad at {STOP} s, "
          f"knife within {knife:.3g} m over the last 0.5 s")
    # the task-space loop forgets the first step's kick, the only damped null space keeps an offset
    assert knife < 1e-6, f"knife {knife:.3g} m from fmpy's over the last 0.5 s"
    assert q1_apart > 0.01, f"cutter q1 only {q1_apart:.3g} rad from fmpy's: the null-space offset is gone"
