"""`study bench`: the tool's throughput (points per minute) on LocalClusters of 1, 2, … workers, and its overhead per
point: the time a point costs the study (elapsed × workers / points) beyond the master process's own (its run, then
judging the scenario), and the part of it spent in the task around the master (temporary folder, summary read,
clean-up)."""
from __future__ import annotations

import os
import pathlib
import statistics
import tempfile

from . import run, spec, store


def bench(points: int, workers: list, stop: float | None, experiment: str, paths: dict, log=print) -> list:
    """`paths`: the study file's `master` and `fmus` keys (absent: the defaults)."""
    results = []
    for n in workers:
        with tempfile.TemporaryDirectory(prefix="meatcell-bench-") as tmp:
            study = _study(points, stop, experiment, paths)
            counts = run.run(study, tmp, workers=n, show_progress=False, log=lambda _: None)
            rows = list(store.read_journal(pathlib.Path(tmp) / store.JOURNAL).values())
        results.append(_measure(n, counts, rows))
        log(_line(results[-1], results[0]) + f" [load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores]")
    return results


def _study(points: int, stop: float | None, experiment: str, paths: dict) -> spec.Study:
    """`points` distinct points (link stiffnesses 350–450 N/m: the same work each) of one experiment."""
    doc = {"experiments": [experiment], "grid": {"plant.link_stiffness": {"start": 350.0, "stop": 450.0,
                                                                           "num": points}}, **paths}
    if stop:
        doc["stop"] = stop
    return spec.parse(doc, base=pathlib.Path.cwd())


def _measure(workers: int, counts: dict, rows: list) -> dict:
    ok = [r for r in rows if r.get("status") == "completed"]
    master = statistics.fmean(r["wall_time_s"] for r in ok) if ok else float("nan")
    task = statistics.fmean(r["task_time_s"] for r in ok) if ok else float("nan")
    process = statistics.fmean(r["master_process_s"] for r in ok) if ok else float("nan")
    per_point = counts["elapsed_s"] * workers / max(1, counts["run"])
    return {"workers": workers, "points": counts["run"], "failed": counts["run"] - len(ok),
            "elapsed_s": counts["elapsed_s"], "points_per_min": counts["run"] / counts["elapsed_s"] * 60,
            "master_s": master, "process_s": process, "task_s": task, "per_point_s": per_point}


def _line(r: dict, first: dict) -> str:
    speedup = r["points_per_min"] / first["points_per_min"]
    return (f"{r['workers']} worker(s): {r['points']} points ({r['failed']} failed) in {r['elapsed_s']:.1f} s, "
            f"{r['points_per_min']:.1f} points/min ({speedup:.2f}× {first['workers']} worker(s)); per point "
            f"{r['per_point_s']:.3f} s of a worker, the master process {r['process_s']:.3f} s (its run "
            f"{r['master_s']:.3f} s, judging and exit {r['process_s'] - r['master_s']:.3f} s): the tool's overhead "
            f"{(r['per_point_s'] / r['process_s'] - 1) * 100:+.1f} %, of which in the task around the master "
            f"{(r['task_s'] / r['process_s'] - 1) * 100:+.1f} %")
