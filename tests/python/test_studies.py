"""The study tool (studies/, docs/studies.md): the same table from a LocalCluster and from a Dask cluster of
separate processes on loopback, resumption that runs only the missing points, a point that fails on purpose, a
worker that dies, and rows that agree with a direct `master run` of the same point. Runs are shortened (3 s of
the scenario: the approach and half a second of the first cut) so a point takes about a second."""
import contextlib
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest
from conftest import fmu_path, run_master

from meatcell_studies import design, plot, spec, store
from meatcell_studies import run as study_run

STOP = 3.0
RECORD = ["plant.links_intact", "plant.opening", "plant.knife.*", "plant.puller.wrench[2]"]
# columns that differ between two runs of the same point
RUN_DEPENDENT = {"wall_time_s", "real_time_factor", "master_process_s", "task_time_s", "worker", "point_dir"}


def study_file(tmp_path, master, grid, experiments=("exp1", "exp2"), extra="", stop=STOP, timeout=120):
    lines = [
        f"experiments = {json.dumps(list(experiments))}",
        f'master = "{master}"',
        f"stop = {stop}",
        f"timeout = {timeout}",
        f"record = {json.dumps(RECORD)}",
        extra,
        "[fmus]",
        f'plant = "{fmu_path("plant")}"',
        f'controller = "{fmu_path("controller")}"',
        "[grid]",
        *(f'"{n}" = {json.dumps(v)}' for n, v in grid.items()),
    ]
    path = tmp_path / "study.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


def counting_master(tmp_path, master_bin, crash_on=None):
    """A master that logs each call's arguments and execs the real one; with `crash_on`, a call whose arguments
    contain that text kills its parent, the Dask worker, instead."""
    log = tmp_path / "calls.log"
    wrapper = tmp_path / "master"
    crash = f'case "$*" in *"{crash_on}"*) kill -9 $PPID; sleep 5; exit 9;; esac\n' if crash_on else ""
    wrapper.write_text(f'#!/bin/sh\necho "$*" >> "{log}"\n{crash}exec "{master_bin}" "$@"\n')
    wrapper.chmod(0o755)
    return wrapper, log


def calls(log):
    return log.read_text().splitlines() if log.exists() else []


def comparable(table):
    """The table's rows by key, without the columns that depend on the run (times, worker)."""
    rows = table.to_pylist()
    return {r["key"]: {k: v for k, v in r.items() if k not in RUN_DEPENDENT} for r in rows}


def dask_tool():
    path = pathlib.Path(sys.executable).parent / "dask"
    if not path.exists():
        if os.environ.get("REQUIRE_ALL") == "1":
            pytest.fail(f"{path} is missing (tests/python/requirements.txt installs distributed)")
        pytest.skip(f"{path} is missing: install tests/python/requirements.txt")
    return str(path)


@contextlib.contextmanager
def loopback_cluster(tmp_path, workers=2):
    """`dask scheduler` on a free port of 127.0.0.1 and `workers` single-threaded `dask worker` processes."""
    from distributed import Client

    tool = dask_tool()
    scheduler_file = tmp_path / "scheduler.json"
    log = open(tmp_path / "cluster.log", "w")
    procs = [subprocess.Popen([tool, "scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard",
                               "--scheduler-file", str(scheduler_file)], stdout=log, stderr=log)]
    try:
        deadline = time.monotonic() + 60
        while not scheduler_file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        address = json.loads(scheduler_file.read_text())["address"]
        for _ in range(workers):
            procs.append(subprocess.Popen([tool, "worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                                           "--nworkers", "1", "--no-dashboard"], stdout=log, stderr=log))
        with Client(address) as client:
            client.wait_for_workers(workers, timeout=60)
        yield address
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                p.kill()
        log.close()


@pytest.fixture(scope="module")
def shared_cluster():
    """The tool's own LocalCluster (2 workers), kept for the tests that need no fresh one: a cluster takes seconds
    to start."""
    with study_run.dask_client(None, 2) as client:
        yield client.scheduler.address


@pytest.fixture(scope="module")
def stiffness_study(master_bin, tmp_path_factory):
    """3 link stiffnesses × both experiments on a 2-worker LocalCluster."""
    tmp = tmp_path_factory.mktemp("stiffness")
    path = study_file(tmp, master_bin, {"plant.link_stiffness": [200.0, 400.0, 600.0]},
                      extra='plot = ["scenario.cut.pull_force.max_deviation_pct", "final.plant.opening"]')
    study_run.run(spec.load(path), tmp / "local", workers=2, show_progress=False)
    return path, tmp, store.read_table(tmp / "local")


def test_local_cluster_runs_every_point(stiffness_study):
    _, _, table = stiffness_study
    rows = table.to_pylist()
    assert len(rows) == 6
    assert {(r["experiment"], r["plant.link_stiffness"]) for r in rows} == {
        (e, k) for e in ("exp1", "exp2") for k in (200.0, 400.0, 600.0)}
    for r in rows:
        assert r["status"] == "completed", r
        assert r["final_time"] == pytest.approx(STOP)
        assert r["final.plant.links_intact"] == 130  # the knife reaches the first column of links after 3 s
        assert r["worker"].startswith("tcp://")
        # the scenario's metrics (docs/design.md §6) over the first half second of the first cut
        assert r["scenario.links_intact_final"] == 130
        assert r["scenario.passages[1].cut_samples"] > 0
        assert abs(r["scenario.cut.pull_force.mean_n"] - 100) < 5
    # the stiffness reaches the plant: the opening the pull makes on the links shrinks as they stiffen
    for e in ("exp1", "exp2"):
        opening = [r["final.plant.opening"] for r in sorted(rows, key=lambda r: r["plant.link_stiffness"])
                   if r["experiment"] == e]
        assert opening[0] > opening[1] > opening[2] > 0


def test_dask_cluster_gives_the_same_table(stiffness_study, tmp_path):
    path, _, local = stiffness_study
    with loopback_cluster(tmp_path) as address:
        study_run.run(spec.load(path), tmp_path / "remote", scheduler=address, show_progress=False)
    remote = store.read_table(tmp_path / "remote")
    assert comparable(remote) == comparable(local)
    assert len({r["worker"] for r in remote.to_pylist()}) == 2, "both workers ran points"


def test_rows_agree_with_a_direct_master_run(stiffness_study, master_bin, tmp_path):
    _, _, table = stiffness_study
    row = next(r for r in table.to_pylist() if r["experiment"] == "exp2" and r["plant.link_stiffness"] == 600.0)
    out = tmp_path / "direct"
    run_master(master_bin, "--plant", fmu_path("plant"), "--controller", fmu_path("controller"),
               "--experiment", "exp2", "--stop", STOP, "--record-every", 10, "--no-plots",
               *sum((["--record", r] for r in RECORD), []),
               "--set", "plant.link_stiffness=600.0", "--out", out)
    summary = json.loads((out / "summary.json").read_text())
    assert row["status"] == summary["status"]
    assert row["final_time"] == summary["final_time"]
    finals = [c for c in row if c.startswith("final.")]
    assert {"final.plant.links_intact", "final.plant.knife.x", "final.plant.puller.wrench[2]"} <= set(finals)
    for column in finals:
        assert row[column] == summary["variables"][column.removeprefix("final.")]["final"], column
    metrics = [c for c in row if c.startswith("scenario.")]
    assert len(metrics) > 50
    for column in metrics:
        assert row[column] == _at(summary, column), column


def _at(summary, column):
    """The value of summary.json at a flattened column name (`scenario.cut.pull_force.mean_n`, `…passages[2]…`)."""
    value = summary
    for part in column.replace("[", ".[").split("."):
        value = value[int(part[1:-1]) - 1] if part.startswith("[") else value[part]
    return value


def test_a_resumed_study_runs_only_the_missing_points(master_bin, tmp_path, shared_cluster):
    wrapper, log = counting_master(tmp_path, master_bin)
    path = study_file(tmp_path, wrapper, {"plant.link_stiffness": [250.0, 350.0, 450.0]})
    out = tmp_path / "out"
    study_run.run(spec.load(path), out, scheduler=shared_cluster, max_points=2, show_progress=False)
    assert len(calls(log)) == 2
    assert len(store.read_table(out)) == 2
    log.unlink()
    counts = study_run.run(spec.load(path), out, scheduler=shared_cluster, show_progress=False)
    assert {k: counts[k] for k in ("points", "run", "failed")} == {"points": 6, "run": 4, "failed": 0}
    assert len(calls(log)) == 4, "only the points not in the results ran"
    table = store.read_table(out).to_pylist()
    assert len(table) == 6 and all(r["status"] == "completed" for r in table)
    log.unlink()
    study_run.run(spec.load(path), out, scheduler=shared_cluster, show_progress=False)
    assert calls(log) == []


def test_ctrl_c_keeps_the_finished_points_and_the_rerun_completes_the_study(master_bin, tmp_path, shared_cluster):
    """SIGINT to the process group, as a terminal's Ctrl-C: the tool exits with 130, keeps the finished rows, and
    the next run computes exactly the others."""
    wrapper, log = counting_master(tmp_path, master_bin)
    path = study_file(tmp_path, wrapper, {"plant.link_stiffness": [200.0 + 50 * i for i in range(4)]})
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "meatcell_studies", "run", str(path), "--out", str(out), "--workers", "2", "-q"]
    proc = subprocess.Popen(cmd, start_new_session=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    journal = out / store.JOURNAL
    deadline = time.monotonic() + 90
    while time.monotonic() < deadline and len(store.read_journal(journal)) < 2:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)
    output, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130, output
    assert "Traceback" not in output, output
    kept = store.read_journal(journal)
    assert 2 <= len(kept) < 8
    assert all(r["status"] == "completed" for r in kept.values())
    log.unlink()
    study_run.run(spec.load(path), out, scheduler=shared_cluster, show_progress=False)
    assert len(calls(log)) == 8 - len(kept)
    assert len(store.read_table(out)) == 8


def test_a_point_that_fails_is_recorded_with_its_error(master_bin, tmp_path, shared_cluster):
    # internal_step is declared within [1e-6, 0.01] s: the plant refuses 1 s
    path = study_file(tmp_path, master_bin, {"plant.internal_step": [0.001, 1.0]}, experiments=["exp1"])
    counts = study_run.run(spec.load(path), tmp_path / "out", scheduler=shared_cluster, show_progress=False)
    assert {k: counts[k] for k in ("points", "run", "failed")} == {"points": 2, "run": 2, "failed": 1}
    rows = {r["plant.internal_step"]: r for r in store.read_table(tmp_path / "out").to_pylist()}
    assert rows[0.001]["status"] == "completed"
    assert rows[1.0]["status"] == "failed"
    assert rows[1.0]["exit_code"] == 1
    assert "internal_step" in rows[1.0]["error"]
    assert "[fmi2Error]" in rows[1.0]["error"], "the plant's own message says why"


def test_a_point_past_its_timeout_is_stopped_and_recorded(master_bin, tmp_path, shared_cluster):
    path = study_file(tmp_path, master_bin, {"plant.link_stiffness": [400.0]}, experiments=["exp1"], stop=46.0,
                      timeout=0.5)
    study_run.run(spec.load(path), tmp_path / "out", scheduler=shared_cluster, show_progress=False)
    [row] = store.read_table(tmp_path / "out").to_pylist()
    assert row["status"] == "timeout"
    assert row["exit_code"] is None
    assert "timeout of 0.5 s" in row["error"]
    assert row["task_time_s"] < 30, "the master was stopped, not waited for"


def test_a_worker_that_dies_loses_only_its_point_retried_once(master_bin, tmp_path, shared_cluster):
    wrapper, log = counting_master(tmp_path, master_bin, crash_on="link_stiffness=333.0")
    path = study_file(tmp_path, wrapper, {"plant.link_stiffness": [333.0, 400.0]}, experiments=["exp1"])
    study_run.run(spec.load(path), tmp_path / "out", scheduler=shared_cluster, show_progress=False)
    rows = {r["plant.link_stiffness"]: r for r in store.read_table(tmp_path / "out").to_pylist()}
    assert rows[400.0]["status"] == "completed"
    assert rows[333.0]["status"] == "failed"
    assert "KilledWorker" in rows[333.0]["error"]
    assert sum("333.0" in c for c in calls(log)) == 2, "run, then retried once"
    assert not store.is_done(rows[333.0]), "a point lost with its worker runs again next time"


def test_samples_are_reproducible_and_monte_carlo_extends(tmp_path):
    def sampling(method, n):
        doc = {"sample": {"method": method, "n": n, "seed": 7, "parameters": {
            "plant.table_friction": {"dist": "uniform", "low": 0.1, "high": 0.6},
            "plant.link_stiffness": {"dist": "lognormal", "mu": 6.0, "sigma": 0.3}}}}
        return spec.parse(doc, base=tmp_path).sampling

    mc5, mc10 = design.draw(sampling("monte-carlo", 5)), design.draw(sampling("monte-carlo", 10))
    assert mc10[:5] == mc5, "more samples keep the first ones"
    lhs = design.draw(sampling("lhs", 8))
    assert lhs == design.draw(sampling("lhs", 8))
    strata = sorted(int((s["plant.table_friction"] - 0.1) / 0.5 * 8) for s in lhs)
    assert strata == list(range(8)), "a Latin hypercube puts one sample in each of the n intervals"
    assert all(s["plant.link_stiffness"] > 0 for s in lhs)


def test_integers_are_sampled_for_integer_parameters(tmp_path):
    def sampling(method, n, low=3, high=9):
        doc = {"sample": {"method": method, "n": n, "seed": 1, "parameters": {
            "plant.camera_seed": {"dist": "integers", "low": low, "high": high}}}}
        return spec.parse(doc, base=tmp_path).sampling

    mc = [s["plant.camera_seed"] for s in design.draw(sampling("monte-carlo", 200))]
    assert all(isinstance(v, int) and 3 <= v <= 9 for v in mc)
    assert set(mc) == set(range(3, 10)), "every value of low..high is drawn"
    lhs = sorted(s["plant.camera_seed"] for s in design.draw(sampling("lhs", 7)))
    assert lhs == list(range(3, 10)), "a Latin hypercube of n = high - low + 1 takes each value once"
    for low, high in ((5, 4), (0.5, 3), (True, 3)):
        with pytest.raises(spec.StudyError, match="whole numbers"):
            sampling("monte-carlo", 3, low, high)


def test_a_misspelt_parameter_is_refused_before_anything_runs(master_bin, tmp_path):
    path = study_file(tmp_path, master_bin, {"plant.link_stifness": [1.0]})
    with pytest.raises(spec.StudyError, match="link_stifness"):
        study_run.run(spec.load(path), tmp_path / "out", show_progress=False)


def test_plots_of_a_sweep(stiffness_study):
    _, tmp, table = stiffness_study
    default = plot.metric_columns(table.to_pylist())
    assert "scenario.cut.pull_force.max_deviation_pct" in default and "final.plant.opening" in default
    assert not [c for c in default if "passages[" in c or c.endswith(".samples")]
    written = plot.plot(tmp / "local")  # the study file names two columns to plot: one page
    names = {pathlib.Path(p).name for p in written}
    stems = ("sweep-plant_link_stiffness-1", "success-plant_link_stiffness", "success")
    assert names == {f"{stem}.{ext}" for stem in stems for ext in ("svg", "png")}
    assert all(pathlib.Path(p).stat().st_size > 1000 for p in written)


def test_success_and_its_wilson_interval():
    row = {"status": "completed", "scenario.links_intact_final": 0, "scenario.cut.pull_force.max_deviation_pct": 4.0}
    conditions = {"scenario.links_intact_final": {"equals": 0}, "scenario.cut.pull_force.max_deviation_pct": {"max": 5}}
    assert plot.succeeded(row, conditions)
    assert not plot.succeeded({**row, "scenario.cut.pull_force.max_deviation_pct": 6.0}, conditions)
    assert not plot.succeeded({**row, "scenario.links_intact_final": None}, conditions)
    assert not plot.succeeded({**row, "status": "failed"}, {})
    # Wilson's 95 % interval for 5 of 10 and for 0 of 10, as tabulated for the score interval
    assert plot.wilson(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert plot.wilson(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    # the rate itself is inside: an error bar never has a negative length, at 0 and at n successes too
    for n in range(1, 40):
        for k in range(n + 1):
            low, high = plot.wilson(k, n)
            assert 0.0 <= low <= k / n <= high <= 1.0, (k, n)


CONDITIONS = {"scenario.links_intact_after_passage[1]": {"equals": 104},
              "scenario.links_intact_after_passage[2]": {"equals": 78},
              "scenario.cut.pull_force_passages_before_last.max_deviation_pct": {"max": 5}}


def synthetic_rows():
    """2 × 2 grid × both experiments, made up: exp1 leaves a link in passage 2 at k = 600, every point at μ = 0.1
    pulls 6 % off; exp2 meets the rest."""
    rows, pull = [], "scenario.cut.pull_force_passages_before_last.max_deviation_pct"
    for experiment in ("exp1", "exp2"):
        for k in (200.0, 600.0):
            for mu in (0.1, 0.6):
                rows.append({"key": f"{experiment}-{k}-{mu}", "experiment": experiment, "status": "completed",
                             "plant.link_stiffness": k, "plant.table_friction": mu,
                             "scenario.links_intact_after_passage[1]": 104.0,
                             "scenario.links_intact_after_passage[2]": 79.0 if (experiment, k) == ("exp1", 600.0)
                             else 78.0,
                             pull: 6.0 if mu == 0.1 else 2.0})
    for row in rows:
        row["success"] = plot.succeeded(row, CONDITIONS)
    return rows


def _rates(ax):
    """experiment → the success rates an errorbar panel draws."""
    return {c.get_label(): list(c.lines[0].get_ydata()) for c in ax.containers}


def test_success_by_condition_against_a_parameter():
    rows = synthetic_rows()
    groups = plot.condition_groups(CONDITIONS)
    assert list(groups) == ["scenario.links_intact_after_passage", "scenario.cut.pull_force_passages_before_last"
                            ".max_deviation_pct"], "a list metric's items are one group"
    assert plot._condition_text(*next(iter(groups.items()))) == "links_intact_after_passage = 104 / 78"
    assert plot._condition_text(*list(groups.items())[1]) == "pull_force_passages_before_last.max_deviation_pct ≤ 5"
    fig = plot.success_curves(rows, "plant.link_stiffness", ["exp1", "exp2"], groups, bins=None)
    overall, links, pull = fig.axes[:3]
    # at each stiffness, over the two frictions: μ = 0.1 always fails the pull; exp1's k = 600 the links
    assert _rates(overall) == {"exp1": [0.5, 0.0], "exp2": [0.5, 0.5]}
    assert _rates(links) == {"exp1": [1.0, 0.0], "exp2": [1.0, 1.0]}
    assert _rates(pull) == {"exp1": [0.5, 0.5], "exp2": [0.5, 0.5]}
    low, high = overall.containers[0].lines[2][0].get_segments()[1][:, 1]  # exp1 at k = 600: 0 of 2
    assert (low, high) == pytest.approx(plot.wilson(0, 2))
    # a sampled parameter: equal bins of its range, each point in one
    sampled = [{**r, "plant.table_friction": 0.1 + 0.5 * i / 7} for i, r in enumerate(rows)]
    centres, members = plot._classes(sampled, "plant.table_friction", 3)
    assert centres == pytest.approx([0.1 + 0.5 / 6, 0.35, 0.6 - 0.5 / 6])
    assert sorted(len(m) for m in members) == [2, 3, 3] and sum(map(len, members)) == len(rows)


def test_plots_of_a_two_parameter_grid_map_each_condition(tmp_path):
    rows = synthetic_rows()
    out = store.Store(tmp_path)
    for row in rows:
        out.add({k: v for k, v in row.items() if k != "success"})
    out.close()
    conditions = "\n".join(f'"{c}" = {{ {next(iter(v))} = {next(iter(v.values()))} }}' for c, v in CONDITIONS.items())
    (tmp_path / store.STUDY_COPY).write_text(
        "[grid]\nplant.link_stiffness = [200, 600]\nplant.table_friction = [0.1, 0.6]\n[success]\n" + conditions)
    names = {pathlib.Path(p).stem for p in plot.plot(tmp_path)}
    assert {"map", "map-conditions", "success", "success-plant_link_stiffness",
            "success-plant_table_friction"} <= names
    fig = plot.success_map(rows, ["plant.link_stiffness", "plant.table_friction"], ["exp1", "exp2"],
                           plot.condition_groups(CONDITIONS))
    links_exp1 = fig.axes[2].get_images()[0].get_array()  # row 2 (the links), exp1; rows are frictions
    assert links_exp1.tolist() == [[1.0, 0.0], [1.0, 0.0]]


@pytest.mark.parametrize("name", ["stiffness.toml", "monte-carlo.toml"])
def test_the_example_studies_name_real_parameters(name):
    from meatcell_studies import fmus

    study = spec.load(pathlib.Path(__file__).parents[2] / "studies" / "examples" / name)
    points = design.points(study, {n: fmus.read(fmu_path(n)) for n in ("plant", "controller")})
    assert len(points) == len({p.key for p in points}) >= 60
    for column in study.success:
        assert column.startswith("scenario."), column


def test_the_showcase_studies_name_real_parameters_and_make_200_runs():
    """docs/studies.md's showcase: every file runs against today's FMUs, judges success on scenario metrics, draws
    columns that exist, and together they are at least the 200 runs #17 asks for."""
    from meatcell_studies import fmus

    info = {n: fmus.read(fmu_path(n)) for n in ("plant", "controller")}
    files = sorted((pathlib.Path(__file__).parents[2] / "studies" / "showcase").glob("*.toml"))
    keys = set()
    for path in files:
        study = spec.load(path)
        points = design.points(study, info)
        assert len(points) == len({p.key for p in points}), path.name
        keys |= {p.key for p in points}
        assert study.success and all(c.startswith("scenario.") for c in study.success), path.name
        assert all(c.startswith("scenario.") for c in study.plot), path.name
    assert len(keys) >= 200


def test_the_grid_is_the_full_factorial_and_keys_follow_the_fmus(tmp_path):
    from meatcell_studies.fmus import Fmu

    doc = {"experiments": ["exp1", "exp2"], "grid": {
        "plant": {"table_friction": {"start": 0.1, "stop": 0.6, "step": 0.1}, "link_stiffness": [200, 400]},
        "controller.pull_force": {"start": 80, "stop": 120, "num": 3}}}
    study = spec.parse(doc, base=tmp_path)
    assert study.grid["plant.table_friction"] == [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    assert study.grid["controller.pull_force"] == [80.0, 100.0, 120.0]
    fmus = {"plant": Fmu("p", "{guid-1}", {"table_friction": float, "link_stiffness": float}),
            "controller": Fmu("c", "{guid-2}", {"pull_force": float})}
    points = design.points(study, fmus)
    assert len(points) == 2 * 6 * 2 * 3 == len({p.key for p in points})
    assert all(isinstance(p.parameters["plant.link_stiffness"], float) for p in points), "integers typed as Reals"
    assert [p.key for p in design.points(study, fmus)] == [p.key for p in points]
    rebuilt = {**fmus, "plant": Fmu("p", "{guid-3}", fmus["plant"].parameters)}
    assert not {p.key for p in design.points(study, rebuilt)} & {p.key for p in points}, "another plant, other points"


def test_a_folder_another_run_writes_is_refused_and_free_again_after_it(tmp_path):
    first = store.Store(tmp_path / "out")
    with pytest.raises(store.FolderInUse, match="another `study run` is writing"):
        store.Store(tmp_path / "out")
    first.add({"key": "k", "status": "completed"})
    first.close()
    again = store.Store(tmp_path / "out")
    assert again.done_keys() == {"k"}
    again.close()
