"""The study file (TOML, docs/studies.md): what to run, read and checked into a `Study` before anything starts."""
from __future__ import annotations

import dataclasses
import os
import pathlib
import tomllib

EXPERIMENTS = ("exp1", "exp2")
SAMPLING_METHODS = ("monte-carlo", "lhs")
DISTRIBUTIONS = {"uniform": ("low", "high"), "normal": ("mean", "std"), "lognormal": ("mu", "sigma"),
                 "integers": ("low", "high")}
RANGE_KEYS = {"start", "stop", "num", "step"}
CONDITION_KEYS = {"min", "max", "equals"}
# The master adds the columns the scenario's metrics need to any --record list; without one it would record every
# output (≈ 16 MB of results.csv per simulated second).
DEFAULT_RECORD = ["plant.links_intact"]
# The paper's scenario records every 10th communication point (docs/design.md §5.6); its metrics are judged on those
# rows, so a study point matches the no-argument run's numbers.
DEFAULT_RECORD_EVERY = 10


class StudyError(ValueError):
    """A study file that cannot be run; the message names the key."""


@dataclasses.dataclass(frozen=True)
class Distribution:
    kind: str
    params: dict


@dataclasses.dataclass(frozen=True)
class Sampling:
    method: str
    n: int
    seed: int
    parameters: dict  # variable name → Distribution


@dataclasses.dataclass(frozen=True)
class Study:
    experiments: tuple
    master: pathlib.Path
    fmus: dict  # "plant" / "controller" → path
    grid: dict  # variable name → list of values
    sampling: Sampling | None
    stop: float | None
    step: float | None
    record: tuple
    record_every: int
    timeout: float
    keep_dirs: bool
    success: dict  # column → {"min"|"max"|"equals": value}
    plot: tuple  # the columns `study plot` draws (empty: its default choice)
    source: str  # the file's text, copied into the results folder


def repo_root() -> pathlib.Path:
    """Where the default paths start: `MEATCELL_ROOT` (scripts/study sets it), else the current folder."""
    return pathlib.Path(os.environ.get("MEATCELL_ROOT") or os.getcwd())


def load(path) -> Study:
    path = pathlib.Path(path)
    text = path.read_text()
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise StudyError(f"{path}: {e}") from None
    return parse(doc, base=path.resolve().parent, source=text)


def parse(doc: dict, base: pathlib.Path, source: str = "") -> Study:
    known = {"experiments", "master", "fmus", "grid", "sample", "stop", "step", "record", "record_every",
             "timeout", "keep_dirs", "success", "plot", "name", "description"}
    unknown = set(doc) - known
    if unknown:
        raise StudyError(f"unknown key(s) {sorted(unknown)}; known: {sorted(known)}")
    experiments = tuple(_list(doc, "experiments", ["exp1", "exp2"]))
    for e in experiments:
        if e not in EXPERIMENTS:
            raise StudyError(f"experiments: {e!r} is not one of {EXPERIMENTS}")
    grid = {name: _grid_values(name, spec) for name, spec in _variables(doc.get("grid", {}), RANGE_KEYS).items()}
    _instance_names(grid, "grid")
    sampling = _sampling(doc["sample"]) if "sample" in doc else None
    if sampling and set(sampling.parameters) & set(grid):
        raise StudyError(f"both gridded and sampled: {sorted(set(sampling.parameters) & set(grid))}")
    return Study(
        experiments=experiments,
        master=_path(doc.get("master"), base, "target/release/master"),
        fmus={name: _path(doc.get("fmus", {}).get(name), base, f"target/fmu/{name}.fmu")
              for name in ("plant", "controller")},
        grid=grid,
        sampling=sampling,
        stop=_number(doc, "stop"),
        step=_number(doc, "step"),
        record=tuple(_list(doc, "record", DEFAULT_RECORD)),
        record_every=int(doc.get("record_every", DEFAULT_RECORD_EVERY)),
        timeout=_number(doc, "timeout") or 600.0,
        keep_dirs=bool(doc.get("keep_dirs", False)),
        success=_success(doc.get("success", {})),
        plot=tuple(_list(doc, "plot", [])),
        source=source,
    )


def _path(value, base: pathlib.Path, default: str) -> pathlib.Path:
    """A path of the study file is relative to the file; a default one to the repository."""
    return (base / value).resolve() if value else (repo_root() / default).resolve()


def _number(doc, key):
    if key not in doc:
        return None
    if not isinstance(doc[key], (int, float)) or isinstance(doc[key], bool) or doc[key] <= 0:
        raise StudyError(f"{key}: expected a positive number, got {doc[key]!r}")
    return float(doc[key])


def _list(doc, key, default):
    value = doc.get(key, default)
    if isinstance(value, str):
        value = [value]
    if not isinstance(value, list):
        raise StudyError(f"{key}: expected a list, got {value!r}")
    return value


def _variables(table: dict, spec_keys: set, prefix: str = "") -> dict:
    """`plant.link_stiffness = …` is a nested table in TOML; flatten it back to the FMU variable names. A table
    whose keys are a range's or a distribution's is a value, not a level of the name."""
    out = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict) and not (set(value) & spec_keys):
            out.update(_variables(value, spec_keys, f"{name}."))
        else:
            out[name] = value
    return out


def _instance_names(names, where: str):
    for name in names:
        if "." not in name:
            raise StudyError(f"{where}.{name}: name a variable as INSTANCE.VARIABLE (plant.… or controller.…)")


def _grid_values(name: str, spec) -> list:
    if isinstance(spec, list):
        if not spec:
            raise StudyError(f"grid.{name}: an empty list")
        return spec
    if not isinstance(spec, dict) or not {"start", "stop"} <= set(spec) or len(set(spec) & {"num", "step"}) != 1:
        raise StudyError(f"grid.{name}: expected a list or {{start, stop, num}} or {{start, stop, step}}")
    start, stop = float(spec["start"]), float(spec["stop"])
    if "num" in spec:
        num = int(spec["num"])
        if num < 1:
            raise StudyError(f"grid.{name}: num must be at least 1")
        return [_tidy(start + (stop - start) * i / (num - 1)) for i in range(num)] if num > 1 else [start]
    step = float(spec["step"])
    if step <= 0 or stop < start:
        raise StudyError(f"grid.{name}: need step > 0 and stop ≥ start")
    # the stop is included when the range lands on it (within rounding)
    count = int((stop - start) / step + 1e-9) + 1
    return [_tidy(start + i * step) for i in range(count)]


def _tidy(value: float) -> float:
    """12 significant digits: 0.1 + 2 × 0.1 is the 0.3 the user meant (in the table and the point's key), not
    0.30000000000000004."""
    return float(f"{value:.12g}")


def _sampling(table) -> Sampling:
    method = table.get("method", "monte-carlo")
    if method not in SAMPLING_METHODS:
        raise StudyError(f"sample.method: {method!r} is not one of {SAMPLING_METHODS}")
    if not isinstance(table.get("n"), int) or table["n"] < 1:
        raise StudyError("sample.n: the number of samples, a positive integer")
    params = {}
    for name, spec in _variables(table.get("parameters", {}), {"dist"}).items():
        kind = spec.get("dist") if isinstance(spec, dict) else None
        if kind not in DISTRIBUTIONS:
            raise StudyError(f"sample.parameters.{name}: dist must be one of {sorted(DISTRIBUTIONS)}")
        want = DISTRIBUTIONS[kind]
        if set(spec) - {"dist"} != set(want):
            raise StudyError(f"sample.parameters.{name}: a {kind} distribution takes {want}")
        if kind == "integers":
            low, high = spec["low"], spec["high"]
            if not (isinstance(low, int) and isinstance(high, int)) or isinstance(low, bool) or low > high:
                raise StudyError(f"sample.parameters.{name}: integers takes whole numbers low <= high")
            params[name] = Distribution(kind, {"low": low, "high": high})
            continue
        params[name] = Distribution(kind, {k: float(spec[k]) for k in want})
    if not params:
        raise StudyError("sample.parameters: no distribution given")
    _instance_names(params, "sample.parameters")
    return Sampling(method=method, n=table["n"], seed=int(table.get("seed", 0)), parameters=params)


def _success(table) -> dict:
    conditions = _variables(table, CONDITION_KEYS) if table else {}
    for column, cond in conditions.items():
        if not isinstance(cond, dict) or not cond or set(cond) - CONDITION_KEYS:
            raise StudyError(f"success.{column}: expected {{min = …}}, {{max = …}} or {{equals = …}}")
    return conditions
