"""The master against fmpy: the same FMU pair driven by fmpy's FMU2Slave in the same step order must give
the same numbers as the master's CSV; and a pythonfmu controller (built here) runs against the test plant
`arm` through the master, matching fmpy driving the same pair.

The master's step order (master/src/stepping.rs): after initialization every output is read at t0; then per
step, Jacobi: set every FMU's inputs from the outputs at t_n, step all, read all; Gauss-Seidel: FMU by FMU,
set inputs, step, read. t_n = t0 + n*h."""
import json
import pathlib
import shutil
import subprocess
import sys
import textwrap

import pytest

from conftest import fmu_path, read_csv, run_master


class Unit:
    """One FMU instance under fmpy, with the master's naming: instance name and model description."""

    def __init__(self, name, path, start, stop, settings=()):
        from fmpy import extract, read_model_description
        from fmpy.fmi2 import FMU2Slave

        self.name = name
        self.md = read_model_description(path)
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.fmu = FMU2Slave(guid=self.md.guid, unzipDirectory=extract(path),
                             modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=start, stopTime=stop)
        for var, value in settings:
            self.set(var, value)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def get(self, name):
        return self.fmu.getReal([self.vars[name].valueReference])[0]

    def set(self, name, value):
        self.fmu.setReal([self.vars[name].valueReference], [value])

    def free(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def fmpy_loop(units, connections, start, stop, h, order, record):
    """The master's loop, written with fmpy. connections: (from_unit, output, to_unit, input)."""
    n_steps = round((stop - start) / h)
    by_name = {u.name: u for u in units}
    bus = {}

    def read(u):
        for fu, out, _, _ in connections:
            if fu == u.name:
                bus[(fu, out)] = u.get(out)

    def write(u):
        for fu, out, tu, inp in connections:
            if tu == u.name:
                u.set(inp, bus[(fu, out)])

    rows = {k: [] for k in ["time"] + record}

    def sample(t):
        rows["time"].append(t)
        for k in record:
            inst, var = k.split(".", 1)
            rows[k].append(by_name[inst].get(var))

    for u in units:
        read(u)
    sample(start)
    for n in range(n_steps):
        t = start + n * h
        if order == "jacobi":
            for u in units:
                write(u)
            for u in units:
                u.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h, noSetFMUStatePriorToCurrentPoint=True)
            for u in units:
                read(u)
        else:
            for u in units:
                write(u)
                u.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h, noSetFMUStatePriorToCurrentPoint=True)
                read(u)
        sample(start + (n + 1) * h)
    for u in units:
        u.free()
    return rows


CHAIN = [("osc", "x", "gain", "u[1]"), ("gain", "y[1]", "osc", "F")]


def write_chain_files(tmp_path, osc, wide):
    js = tmp_path / "chain.json"
    js.write_text(json.dumps({"connections": [{"from": f"{a}.{b}", "to": f"{c}.{d}"} for a, b, c, d in CHAIN]}))
    ssd = tmp_path / "SystemStructure.ssd"
    conns = "\n".join(f'      <ssd:Connection startElement="{a}" startConnector="{b}" endElement="{c}" endConnector="{d}"/>'
                      for a, b, c, d in CHAIN)
    ssd.write_text(textwrap.dedent(f"""\
        <?xml version="1.0" encoding="UTF-8"?>
        <ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="chain">
          <ssd:System name="chain">
            <ssd:Elements>
              <ssd:Component name="osc" type="application/x-fmu-sharedlibrary" source="{osc}"/>
              <ssd:Component name="gain" type="application/x-fmu-sharedlibrary" source="{wide}"/>
            </ssd:Elements>
            <ssd:Connections>
        {conns}
            </ssd:Connections>
          </ssd:System>
        </ssd:SystemStructureDescription>
        """).strip() + "\n")
    return js, ssd


@pytest.mark.parametrize("order", ["jacobi", "gauss-seidel"])
@pytest.mark.parametrize("wiring", ["json", "ssd"])
def test_chain_matches_fmpy(master_bin, tmp_path, order, wiring):
    osc, wide = fmu_path("oscillator"), fmu_path("wide")
    js, ssd = write_chain_files(tmp_path, osc, wide)
    start, stop, h = 0.0, 3.0, 0.01
    record = ["osc.x", "osc.v", "gain.y[1]"]
    fmus = [f"osc={osc}", f"gain={wide}", "--connections", js] if wiring == "json" else ["--connections", ssd]
    rec = [a for r in record for a in ("--record", r)]
    run_master(master_bin, *fmus, "--stop", stop, "--step", h, "--order", order, "--set", "gain.gain=-15",
               "--set", "osc.c=0.1", *rec, "--out", tmp_path / "out", "--no-plots")
    got = read_csv(tmp_path / "out" / "results.csv")
    units = [Unit("osc", osc, start, stop, [("c", 0.1)]), Unit("gain", wide, start, stop, [("gain", -15.0)])]
    want = fmpy_loop(units, CHAIN, start, stop, h, order.replace("-", "_"), record)
    assert len(got["time"]) == len(want["time"]) == 301
    for k in ["time"] + record:
        # Same binaries, same calls, same values: bit for bit.
        assert got[k] == want[k], k
    assert max(abs(x) for x in got["osc.x"]) > 0.1


PD_SOURCE = textwrap.dedent('''\
    from pythonfmu import Fmi2Slave, Fmi2Causality, Fmi2Variability, Real

    ARMS = ("cutter", "puller")
    N = 7


    class PdController(Fmi2Slave):
        """Joint-space PD on the plant's variable names (docs/design.md §4): tau = kp (q_ref - q) - kd qd."""

        author = "meat-cutting-cell tests"
        description = "Joint-space PD controller on the plant's variable names"

        def __init__(self, **kwargs):
            super().__init__(**kwargs)
            self.kp = 50.0
            self.kd = 10.0
            self.q = {a: [0.0] * N for a in ARMS}
            self.qd = {a: [0.0] * N for a in ARMS}
            self.tau = {a: [0.0] * N for a in ARMS}
            self.register_variable(Real("kp", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
            self.register_variable(Real("kd", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable))
            for a in ARMS:
                for i in range(N):
                    for kind, store in (("q", self.q), ("qd", self.qd)):
                        self.register_variable(Real(f"{a}.{kind}[{i + 1}]", causality=Fmi2Causality.input, start=0.0,
                                                    getter=lambda s=store, a=a, i=i: s[a][i],
                                                    setter=lambda v, s=store, a=a, i=i: s[a].__setitem__(i, v)))
                for i in range(N):
                    self.register_variable(Real(f"{a}.tau[{i + 1}]", causality=Fmi2Causality.output,
                                                getter=lambda a=a, i=i: self.tau[a][i]))

        def do_step(self, current_time, step_size):
            for a in ARMS:
                for i in range(N):
                    self.tau[a][i] = self.kp * (0.1 * (i + 1) - self.q[a][i]) - self.kd * self.qd[a][i]
            return True
    ''')


@pytest.fixture(scope="module")
def pythonfmu_controller(tmp_path_factory):
    pytest.importorskip("pythonfmu")
    d = tmp_path_factory.mktemp("pythonfmu")
    src = d / "PdController.py"
    src.write_text(PD_SOURCE)
    exe = shutil.which("pythonfmu", path=str(pathlib.Path(sys.executable).parent)) or "pythonfmu"
    subprocess.run([exe, "build", "-f", str(src), "-d", str(d)], check=True, capture_output=True)
    return str(d / "PdController.fmu")


def test_pythonfmu_controller_drives_the_test_plant(master_bin, tmp_path, pythonfmu_controller):
    arm = fmu_path("arm")
    start, stop, h = 0.0, 1.0, 0.01
    record = [f"plant.{a}.{k}[{i}]" for a in ("cutter", "puller") for k in ("q", "qd") for i in (1, 7)]
    p = run_master(master_bin, "--plant", arm, "--controller", pythonfmu_controller, "--stop", stop, "--step", h,
                   "--out", tmp_path / "out", "--no-plots", *[a for r in record for a in ("--record", r)])
    assert "42 connection(s), every input connected" in p.stderr, p.stderr
    got = read_csv(tmp_path / "out" / "results.csv")
    # fmpy drives the same pair in the same (Jacobi) order.
    units = [Unit("plant", arm, start, stop), Unit("controller", pythonfmu_controller, start, stop)]
    conns = [("plant", f"{a}.{k}[{i}]", "controller", f"{a}.{k}[{i}]") for a in ("cutter", "puller") for k in ("q", "qd")
             for i in range(1, 8)]
    conns += [("controller", f"{a}.tau[{i}]", "plant", f"{a}.tau[{i}]") for a in ("cutter", "puller") for i in range(1, 8)]
    want = fmpy_loop(units, conns, start, stop, h, "jacobi", record)
    for k in ["time"] + record:
        assert got[k] == want[k], k
    # And the loop does what a PD does: the joints head for their set points.
    assert abs(got["plant.cutter.q[7]"][-1] - 0.7) < 0.1
    assert got["plant.cutter.q[7]"][-1] > 0.5


def test_failed_run_keeps_rows_and_exits_non_zero(master_bin, tmp_path):
    p = run_master(master_bin, "--plant", fmu_path("arm"), "--controller", fmu_path("pd"), "--stop", 1, "--step", 0.01,
                   "--set", "plant.fault=2", "--set", "plant.fault_time=0.25", "--out", tmp_path, ok=False)
    assert p.returncode == 1
    assert "FMU arm (instance `plant`): fmi2DoStep returned fmi2Error at t = 0.25 s" in p.stderr, p.stderr
    rows = read_csv(tmp_path / "results.csv")
    assert rows["time"][-1] == 0.25 and len(rows["time"]) == 26
    assert json.loads((tmp_path / "summary.json").read_text())["status"] == "failed"
