"""`study run`: the points not yet in the results folder, as Dask tasks on a LocalCluster (one single-threaded
worker process per core) or on the cluster at `--scheduler`, each row stored as it completes."""
from __future__ import annotations

import contextlib
import logging
import os
import pathlib
import signal
import threading
import time

import cloudpickle
import dask
from distributed import Client, LocalCluster, WorkerPlugin, as_completed

from . import design, point
from . import fmus as fmu_info
from .progress import Progress
from .spec import Study, StudyError
from .store import STUDY_COPY, Store

# The task travels by value: a worker needs dask and distributed, not this package (docs/studies.md, "Clusters").
cloudpickle.register_pickle_by_value(point)


LOCAL_SCHEDULER_CONFIG = {"distributed.scheduler.allowed-failures": 1, "distributed.scheduler.worker-saturation": 1.0}


@contextlib.contextmanager
def dask_client(scheduler: str | None, workers: int | None):
    if scheduler:
        with Client(scheduler) as client:
            yield client
        return
    # A point whose worker process dies is retried once (the scheduler counts the workers lost with a task), then
    # recorded as failed. A worker holds only the task it runs, so its death counts against no other point.
    # The local cluster's own logs are silenced up to CRITICAL: what fails is the points', recorded with their
    # errors, and closing the cluster races its workers' heartbeats, which would log a traceback at ERROR.
    with dask.config.set(LOCAL_SCHEDULER_CONFIG):
        with LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                          dashboard_address=":0", silence_logs=logging.CRITICAL) as cluster, \
                Client(cluster) as client:
            client.register_plugin(_CtrlCToClient())
            yield client


class _CtrlCToClient(WorkerPlugin):
    """A terminal's Ctrl-C reaches the whole process group. The client stops the study and closes the local
    workers, so they ignore it (and print no tracebacks); the masters they run get the default handler back at
    exec and end at the step in progress."""

    def setup(self, worker):
        with contextlib.suppress(ValueError):  # not the worker process's main thread
            signal.signal(signal.SIGINT, lambda *_: None)


def command(study: Study, p: design.Point) -> list:
    """The master's command line for point `p`, without `--out` (each task adds its own)."""
    cmd = [str(study.master), "run", "--plant", str(study.fmus["plant"]), "--controller",
           str(study.fmus["controller"]), "--experiment", p.experiment, "--quiet", "--no-plots"]
    for flag, value in (("--stop", study.stop), ("--step", study.step), ("--record-every", study.record_every)):
        if value is not None:
            cmd += [flag, repr(value)]
    for pattern in study.record:
        cmd += ["--record", pattern]
    for name, value in p.parameters.items():
        cmd += ["--set", fmu_info.set_argument(name, value)]
    return cmd


def prepare(study: Study, out) -> tuple:
    """The FMUs read, every point of the study, and the results folder with the study file copied in."""
    if not study.master.exists():
        raise StudyError(f"{study.master}: no master binary (build it: cargo build --release -p master)")
    fmus = {name: fmu_info.read(path) for name, path in study.fmus.items()}
    pts = design.points(study, fmus)
    store = Store(out)
    (pathlib.Path(out) / STUDY_COPY).write_text(study.source)
    return pts, store


def run(study: Study, out, scheduler=None, workers=None, max_points=None, show_progress=True, log=print) -> dict:
    """Runs the missing points; returns the counts of points and the time from the first submission to the last
    result (the cluster's start left out). Ctrl-C stops submitting, cancels what is pending and keeps every
    finished row (then KeyboardInterrupt propagates)."""
    pts, store = prepare(study, out)
    done = store.done_keys()
    todo = [p for p in pts if p.key not in done]
    log(f"study: {len(pts)} points, {len(pts) - len(todo)} already in {out}, {len(todo)} to run")
    if max_points is not None:
        todo = todo[:max_points]
    counts = {"points": len(pts), "run": 0, "failed": 0, "elapsed_s": 0.0}
    try:
        if todo:
            with dask_client(scheduler, workers) as client, _ctrl_c() as interrupted:
                link = _dashboard(client)
                if link:
                    log(f"study: Dask dashboard at {link}")
                _submit_all(client, study, todo, store, counts, Progress(len(todo), enabled=show_progress),
                            interrupted)
    finally:
        store.close()
    return counts


@contextlib.contextmanager
def _ctrl_c():
    """An event set by Ctrl-C (SIGINT), which also raises KeyboardInterrupt as usual: the submission loop checks it
    after each point, so that an interrupt that lands inside Dask's own code (which may swallow it) still stops
    the study."""
    interrupted = threading.Event()
    if threading.current_thread() is not threading.main_thread():
        yield interrupted
        return

    def on_sigint(signum, frame):
        interrupted.set()
        signal.default_int_handler(signum, frame)

    previous = signal.signal(signal.SIGINT, on_sigint)
    try:
        yield interrupted
    finally:
        signal.signal(signal.SIGINT, previous)


def _submit_all(client, study, todo, store, counts, progress, interrupted):
    """Keeps about two tasks per worker thread in flight, so no worker waits and Ctrl-C has little to cancel."""
    threads = max(1, sum(client.nthreads().values()))
    window = 2 * threads
    queue = list(reversed(todo))
    futures = as_completed()
    pending = {}

    def submit():
        p = queue.pop()
        f = client.submit(point.run_point, command(study, p), study.timeout, study.keep_dirs, list(study.record),
                          key=f"point-{p.key}", retries=1, pure=False)
        pending[f] = p
        futures.add(f)

    started = time.monotonic()
    try:
        while queue and len(pending) < window:
            submit()
        for f in futures:
            if interrupted.is_set():
                raise KeyboardInterrupt
            p = pending.pop(f)
            row = _result(f, p)
            if queue:
                submit()
            if row["status"] == "interrupted":  # by a signal that is not ours: not a result, run again next time
                progress.update(running=min(len(pending), threads))
                continue
            store.add(row)
            failed = row["status"] not in ("completed", "terminated")
            counts["run"] += 1
            counts["failed"] += failed
            progress.update(done=not failed, failed=failed, running=min(len(pending), threads))
        if interrupted.is_set():
            raise KeyboardInterrupt
    except KeyboardInterrupt:
        client.cancel(list(pending), force=True)
        raise
    finally:
        counts["elapsed_s"] = time.monotonic() - started
        progress.finish()


def _result(future, p: design.Point) -> dict:
    """The task's row with the point's identity; a task that raised (twice: it was retried), or whose worker died
    twice, is a failed point with the error, to be run again next time."""
    base = {"key": p.key, "experiment": p.experiment, "sample": p.sample, "seed": p.seed, **p.parameters}
    if future.status == "finished":
        return {**base, **future.result()}
    error = future.exception()
    return {**base, "status": "failed", "error": f"task failed: {type(error).__name__}: {error}", "exit_code": None}


def _dashboard(client) -> str | None:
    """The dashboard's address, when the scheduler serves one (its pages need bokeh, which this package does not
    pull in)."""
    if "dashboard" not in client.scheduler_info().get("services", {}):
        return None
    return client.dashboard_link
