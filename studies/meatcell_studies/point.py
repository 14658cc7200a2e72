"""One study point on a worker: `master run` in its own temporary folder, its summary.json read back as one flat
row. Standard library only: the module is shipped to the workers with each task (cloudpickle by value), so a
worker needs Python with dask and distributed, not this package."""
from __future__ import annotations

import json
import os
import pathlib
import re
import shutil
import subprocess
import tempfile
import time

# summary.json keys copied to the row as they are
RUN_FIELDS = ("status", "error", "final_time", "wall_time_s", "real_time_factor")
# under "scenario": text and set-up, not results, and the run's own times (already in the row)
SCENARIO_SKIP = {"definitions", "figures", "experiment", "sequence", "wall_time_s", "real_time_factor"}
STDERR_TAIL = 2000


def run_point(command: list, timeout: float, keep_dir: bool, finals: list) -> dict:
    """Runs `command` (the master's, without --out) and returns the row, with the final value of each recorded
    variable that matches a pattern of `finals`; a run that fails is a row with its status and error, never an
    exception (an exception is the tool's own failure, which Dask retries once)."""
    workdir = pathlib.Path(tempfile.mkdtemp(prefix="meatcell-point-"))
    out = workdir / "out"
    started = time.monotonic()
    try:
        code, stderr = _run([*command, "--out", str(out)], workdir, timeout)
        master_s = time.monotonic() - started
        row = _row(out / "summary.json", code, stderr, timeout, finals)
        if row["status"] == "failed":
            row["error"] = _with_fmu_errors(row["error"], out / "fmu.log")
        row["master_process_s"] = master_s
    finally:
        if not keep_dir:
            shutil.rmtree(workdir, ignore_errors=True)
    row["task_time_s"] = time.monotonic() - started
    row["worker"] = _worker_address()
    row["point_dir"] = str(workdir) if keep_dir else None
    return row


def _run(command: list, cwd: pathlib.Path, timeout: float):
    """Exit code (None after the timeout) and stderr. On timeout the master gets SIGTERM, so it writes its summary
    as interrupted, then SIGKILL if it does not end."""
    env = dict(os.environ, CI="true")
    with subprocess.Popen(command, cwd=cwd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                          text=True) as proc:
        try:
            _, stderr = proc.communicate(timeout=timeout)
            return proc.returncode, stderr
        except subprocess.TimeoutExpired:
            proc.terminate()
            try:
                _, stderr = proc.communicate(timeout=10)
            except subprocess.TimeoutExpired:
                proc.kill()
                _, stderr = proc.communicate()
            return None, stderr


def _row(summary_path: pathlib.Path, code, stderr: str, timeout: float, finals: list) -> dict:
    try:
        summary = json.loads(summary_path.read_text())
    except (OSError, ValueError):
        summary = {}
    row = {field: summary.get(field) for field in RUN_FIELDS}
    row["exit_code"] = code
    if code is None:
        row["status"] = "timeout"
        row["error"] = f"no result within the timeout of {timeout:g} s"
    elif not summary:
        row["status"] = "failed"
        row["error"] = stderr[-STDERR_TAIL:].strip() or f"exit code {code} and no summary.json"
    elif code != 0 and not row["error"] and row["status"] != "interrupted":
        row["status"] = "failed"
        row["error"] = stderr[-STDERR_TAIL:].strip() or f"exit code {code}"
    _flatten(summary.get("scenario") or {}, "scenario", row, skip=SCENARIO_SKIP)
    wanted = _matcher(finals)
    for name, var in (summary.get("variables") or {}).items():
        if wanted.fullmatch(name) and isinstance(var.get("final"), (int, float)):
            row[f"final.{name}"] = var["final"]
    return row


def _matcher(patterns: list) -> re.Pattern:
    """The master's --record patterns: `*` any text, `?` one character, everything else itself (`[2]` too)."""
    parts = [re.escape(p).replace(r"\*", ".*").replace(r"\?", ".") for p in patterns]
    return re.compile("|".join(f"(?:{p})" for p in parts) or "(?!)")


def _with_fmu_errors(error: str, log: pathlib.Path, keep: int = 3) -> str:
    """The master's error names the call that failed; the FMU's own error messages (fmu.log) say why."""
    try:
        lines = log.read_text(errors="replace").splitlines()
    except OSError:
        return error
    why = [line for line in lines if "[fmi2Error]" in line or "[fmi2Fatal]" in line][-keep:]
    return " | ".join([error, *why]) if why else error


def _flatten(value, prefix: str, row: dict, skip=frozenset()):
    """Every scalar under `value` as a column: nested keys joined by dots, list items as [1], [2], … (1-based, as
    the passages are numbered)."""
    if isinstance(value, dict):
        for key, item in value.items():
            if key not in skip:
                _flatten(item, f"{prefix}.{key}", row)
    elif isinstance(value, list):
        for i, item in enumerate(value, start=1):
            _flatten(item, f"{prefix}[{i}]", row)
    elif value is None or isinstance(value, (bool, int, float, str)):
        row[prefix] = value


def _worker_address():
    try:
        from distributed import get_worker

        return get_worker().address
    except (ImportError, ValueError):
        return None
