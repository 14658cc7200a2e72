"""The results folder: `points.jsonl`, one JSON line per finished point, appended and flushed as each point
completes (the record resumption reads: a crash loses at most the line being written), and `results.parquet` and
`results.csv`, the same rows as a table, rewritten from it (atomically: a reader never sees half a file)."""
from __future__ import annotations

import fcntl
import json
import os
import pathlib
import time

import pyarrow as pa
import pyarrow.csv
import pyarrow.parquet as pq

JOURNAL = "points.jsonl"
PARQUET = "results.parquet"
CSV = "results.csv"
STUDY_COPY = "study.toml"
LOCK = ".lock"
# the columns that lead the table, in this order; parameters follow, then every metric by name
LEADING = ("key", "experiment", "sample", "seed")
OUTCOME = ("status", "error", "exit_code", "final_time", "wall_time_s", "real_time_factor", "master_process_s",
           "task_time_s", "worker")
# a point with one of these outcomes is done; any other (a worker lost twice, an error of the tool) runs again
FINAL_STATUSES = ("completed", "terminated", "failed", "timeout")


def is_done(row: dict) -> bool:
    return row.get("status") in FINAL_STATUSES and (row.get("status") != "failed" or row.get("exit_code") is not None)


class FolderInUse(OSError):
    """Another `study run` writes the folder."""


class Store:
    def __init__(self, folder, rewrite_every_s: float = 2.0):
        self.folder = pathlib.Path(folder)
        self.folder.mkdir(parents=True, exist_ok=True)
        # Two runs on one folder would both append to the journal and race on the tables' renames; the lock
        # goes with the process, however it ends.
        self._lock = open(self.folder / LOCK, "w")
        try:
            fcntl.flock(self._lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            self._lock.close()
            raise FolderInUse(f"{self.folder}: another `study run` is writing this folder") from None
        self.rows = read_journal(self.folder / JOURNAL)
        self.rewrite_every_s = rewrite_every_s
        self._written_at = 0.0
        self._journal = open(self.folder / JOURNAL, "a")

    def done_keys(self) -> set:
        return {key for key, row in self.rows.items() if is_done(row)}

    def add(self, row: dict):
        self._journal.write(json.dumps(row, default=str) + "\n")
        self._journal.flush()
        self.rows[row["key"]] = row
        if time.monotonic() - self._written_at >= self.rewrite_every_s:
            self.write_tables()

    def write_tables(self):
        table = to_table(list(self.rows.values()))
        _replace(self.folder / PARQUET, lambda p: pq.write_table(table, p))
        _replace(self.folder / CSV, lambda p: pyarrow.csv.write_csv(table, p))
        self._written_at = time.monotonic()

    def close(self):
        self.write_tables()
        self._journal.close()
        self._lock.close()


def read_journal(path: pathlib.Path) -> dict:
    """key → row, the last line of a key winning; a line cut short by a crash is ignored."""
    rows = {}
    if path.exists():
        for line in path.read_text().splitlines():
            try:
                row = json.loads(line)
            except ValueError:
                continue
            if isinstance(row, dict) and "key" in row:
                rows[row["key"]] = row
    return rows


def to_table(rows: list) -> pa.Table:
    names = {name for row in rows for name in row}
    params = sorted(n for n in names if n.startswith(("plant.", "controller.")))
    rest = sorted(names - set(LEADING) - set(OUTCOME) - set(params))
    columns = [n for n in (*LEADING, *params, *OUTCOME, *rest) if n in names]
    return pa.table({name: _column([row.get(name) for row in rows]) for name in columns})


def _column(values: list) -> pa.Array:
    """Numbers of mixed int and float become doubles; a column mixing kinds (a parameter given as a number in one
    study and as text in another) is kept as text."""
    try:
        return pa.array(values)
    except (pa.ArrowInvalid, pa.ArrowTypeError):
        return pa.array([None if v is None else str(v) for v in values])


def read_table(folder) -> pa.Table:
    return pq.read_table(pathlib.Path(folder) / PARQUET)


def _replace(path: pathlib.Path, write):
    tmp = path.with_name(path.name + ".tmp")
    write(str(tmp))
    os.replace(tmp, path)
