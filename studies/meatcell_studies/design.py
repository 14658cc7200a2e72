"""The study's points: experiments × the full factorial of the grid × the samples of the distributions, each keyed
by a hash of what determines its result (experiment, typed parameter values, time grid, recording, the FMUs'
GUIDs), so a point already in the results is recognised whatever study file it came from."""
from __future__ import annotations

import dataclasses
import hashlib
import itertools
import json
import math
import statistics

import numpy as np

from . import fmus as fmu_info
from .spec import Distribution, Sampling, Study


@dataclasses.dataclass(frozen=True)
class Point:
    key: str
    experiment: str
    parameters: dict  # INSTANCE.VARIABLE → typed value
    sample: int | None  # index into the samples (None without sampling)
    seed: int | None


def points(study: Study, fmus: dict) -> list:
    grid_names = sorted(study.grid)
    combos = list(itertools.product(*(study.grid[n] for n in grid_names)))
    samples = draw(study.sampling) if study.sampling else [None]
    out = []
    for experiment in study.experiments:
        for combo in combos:
            for index, sample in enumerate(samples):
                params = dict(zip(grid_names, combo))
                params.update(sample or {})
                params = {n: fmu_info.typed(fmus, n, v) for n, v in params.items()}
                sampled = sample is not None
                out.append(Point(
                    key=point_key(study, fmus, experiment, params),
                    experiment=experiment,
                    parameters=params,
                    sample=index if sampled else None,
                    seed=study.sampling.seed if sampled else None,
                ))
    return out


def point_key(study: Study, fmus: dict, experiment: str, params: dict) -> str:
    identity = {
        "experiment": experiment,
        "parameters": {n: [type(v).__name__, v] for n, v in sorted(params.items())},
        "stop": study.stop,
        "step": study.step,
        "record": list(study.record),
        "record_every": study.record_every,
        "guids": {name: fmu.guid for name, fmu in sorted(fmus.items())},
    }
    return hashlib.sha256(json.dumps(identity, sort_keys=True).encode()).hexdigest()[:16]


def draw(sampling: Sampling) -> list:
    """`sampling.n` dicts of values. Parameters take the unit cube's columns in name order. Monte Carlo draws the
    cube row by row from the seed, so a larger n keeps the first samples (a re-run with more samples only adds
    points); a Latin hypercube stratifies each column into n intervals, and a new n is a new design."""
    names = sorted(sampling.parameters)
    rng = np.random.default_rng(sampling.seed)
    if sampling.method == "lhs":
        cube = np.column_stack([(rng.permutation(sampling.n) + rng.random(sampling.n)) / sampling.n for _ in names])
    else:
        cube = rng.random((sampling.n, len(names)))
    return [{name: transform(sampling.parameters[name], float(u)) for name, u in zip(names, row)} for row in cube]


def transform(dist: Distribution, u: float) -> float | int:
    """The distribution's quantile at u ∈ [0, 1) (inverse transform sampling)."""
    p = dist.params
    if dist.kind == "integers":  # each of low..high with probability 1/(high - low + 1)
        return min(p["low"] + math.floor((p["high"] - p["low"] + 1) * u), p["high"])
    if dist.kind == "uniform":
        return p["low"] + (p["high"] - p["low"]) * u
    u = min(max(u, 1e-12), 1 - 1e-12)  # the normal quantile is infinite at 0 and 1
    if dist.kind == "normal":
        return statistics.NormalDist(p["mean"], p["std"]).inv_cdf(u)
    return math.exp(statistics.NormalDist(p["mu"], p["sigma"]).inv_cdf(u))
