"""`study plot DIR`: figures of a results folder, in DIR/plots/ as SVG and PNG. A swept grid parameter: each metric
against it, one column per experiment; two swept grid parameters: a map of the success rate over them; sampled
parameters: histograms of the metrics, each metric against each sampled parameter, and the success rate with its
Wilson interval. "Success" is the study file's
`[success]` conditions (docs/studies.md), or a completed run when it has none."""
from __future__ import annotations

import math
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

from . import spec, store  # noqa: E402

METRICS_PER_FIGURE = 6
# scenario columns that the set-up fixes, not the run
SET_UP = {"scenario.cut.layer_half_width_mm", "scenario.links_intact_initial", "scenario.puller_y_initial_m",
          "scenario.stop"}
Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile: a 95 % two-sided interval


def plot(folder) -> list:
    folder = pathlib.Path(folder)
    if not (folder / store.PARQUET).exists():
        raise spec.StudyError(f"{folder}: no {store.PARQUET} (run the study first)")
    study = spec.load(folder / store.STUDY_COPY)
    rows = store.read_table(folder).to_pylist()
    for row in rows:
        row["success"] = succeeded(row, study.success)
    out = folder / "plots"
    out.mkdir(exist_ok=True)
    swept = [name for name, values in study.grid.items() if len(values) > 1]
    metrics = metric_columns(rows, study.plot)
    written = []
    for name in swept:
        written += sweep_figures(rows, name, study.experiments, metrics, out, line=len(swept) == 1)
    if len(swept) == 2:
        written += save(success_map(rows, swept, study.experiments), out / "map")
    if study.sampling:
        written += save(histograms(rows, metrics, study.experiments), out / "histograms")
        for name in sorted(study.sampling.parameters):
            written += sweep_figures(rows, name, study.experiments, metrics, out, line=False)
    written += save(success_rates(rows, study.experiments), out / "success")
    return written


def succeeded(row: dict, conditions: dict) -> bool:
    """A completed run that meets every condition; a condition on a missing or null metric does not hold."""
    if row.get("status") != "completed":
        return False
    for column, cond in conditions.items():
        value = row.get(column)
        if value is None:
            return False
        if "equals" in cond and value != cond["equals"]:
            return False
        if "min" in cond and not value >= cond["min"]:
            return False
        if "max" in cond and not value <= cond["max"]:
            return False
    return True


def wilson(successes: int, n: int, z: float = Z95) -> tuple:
    """The Wilson score interval of a binomial proportion (sound at 0 and n successes, unlike the normal one)."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return (max(0.0, centre - half), min(1.0, centre + half))


def metric_columns(rows: list, chosen=()) -> list:
    """The study file's `plot` columns, or the numeric results worth a panel: the scenario's metrics over all cuts
    (the per-passage ones, sample counts and set-up constants are in the table) and the recorded final values."""
    names = {n for row in rows for n, v in row.items() if _number(v)}
    if chosen:
        return [n for n in chosen if n in names]
    return sorted(n for n in names if n.startswith("final.") or (
        n.startswith("scenario.") and "[" not in n and not n.endswith(".samples") and n not in SET_UP))


def sweep_figures(rows, name, experiments, metrics, out, line: bool) -> list:
    written = []
    for page, start in enumerate(range(0, len(metrics), METRICS_PER_FIGURE), start=1):
        chunk = metrics[start:start + METRICS_PER_FIGURE]
        fig, axes = plt.subplots(len(chunk), len(experiments), squeeze=False, sharex=True, sharey="row",
                                 figsize=(4.5 * len(experiments), 2.2 * len(chunk)))
        for col, experiment in enumerate(experiments):
            mine = [r for r in rows if r["experiment"] == experiment and _number(r.get(name))]
            for i, metric in enumerate(chunk):
                _sweep_panel(axes[i][col], mine, name, metric, line)
            axes[0][col].set_title(f"{experiment} ({sum(r['status'] != 'completed' for r in mine)} failed)")
            axes[-1][col].set_xlabel(name)
        written += save(fig, out / f"sweep-{_slug(name)}-{page}")
    return written


def _sweep_panel(ax, rows, name, metric, line: bool):
    done = sorted((r for r in rows if r["status"] == "completed" and _number(r.get(metric))), key=lambda r: r[name])
    ax.plot([r[name] for r in done], [r[metric] for r in done], "o-" if line else "o", ms=3)
    failed = [r[name] for r in rows if r["status"] != "completed"]
    if failed:
        ax.plot(failed, [0.0] * len(failed), "rx", transform=ax.get_xaxis_transform(), clip_on=False)
    ax.set_ylabel(metric.removeprefix("scenario.").removeprefix("final."), fontsize=7)
    ax.grid(alpha=0.3)


def success_map(rows, names, experiments):
    """Per experiment, the share of successful points at each (x, y) of the grid (1 or 0 without sampling)."""
    xs = sorted({r[names[0]] for r in rows})
    ys = sorted({r[names[1]] for r in rows})
    fig, axes = plt.subplots(1, len(experiments), squeeze=False, figsize=(4.5 * len(experiments) + 1, 4),
                             layout="constrained")
    for ax, experiment in zip(axes[0], experiments):
        grid = [[_share([r["success"] for r in rows if r["experiment"] == experiment and r[names[0]] == x
                         and r[names[1]] == y]) for x in xs] for y in ys]
        image = ax.imshow(grid, origin="lower", vmin=0, vmax=1, cmap="RdYlGn", aspect="auto")
        for j, row in enumerate(grid):
            for i, share in enumerate(row):
                ax.text(i, j, "–" if share is None else f"{share:.0%}", ha="center", va="center", fontsize=7)
        ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs], rotation=45, fontsize=7)
        ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys], fontsize=7)
        ax.set_xlabel(names[0])
        ax.set_ylabel(names[1])
        ax.set_title(f"{experiment}: success")
    fig.colorbar(image, ax=axes[0].tolist(), label="share of points that succeed")
    return fig


def histograms(rows, metrics, experiments):
    cols = 3
    nrows = max(1, math.ceil(len(metrics) / cols))
    fig, axes = plt.subplots(nrows, cols, squeeze=False, figsize=(4 * cols, 2.4 * nrows))
    for ax, metric in zip(axes.flat, metrics):
        for experiment in experiments:
            values = [r[metric] for r in rows if r["experiment"] == experiment and r["status"] == "completed"
                      and _number(r.get(metric))]
            if values:
                ax.hist(values, bins="auto", alpha=0.5, label=experiment)
        ax.set_title(metric.removeprefix("scenario.").removeprefix("final."), fontsize=7)
        ax.legend(fontsize=6)
    for ax in list(axes.flat)[len(metrics):]:
        ax.set_visible(False)
    return fig


def success_rates(rows, experiments):
    fig, ax = plt.subplots(figsize=(1.8 * len(experiments) + 2, 3.5))
    for i, experiment in enumerate(experiments):
        outcomes = [r["success"] for r in rows if r["experiment"] == experiment]
        k, n = sum(outcomes), len(outcomes)
        low, high = wilson(k, n)
        rate = k / n if n else 0.0
        ax.bar(i, rate, color="tab:green", alpha=0.6)
        ax.errorbar(i, rate, yerr=[[rate - low], [high - rate]], color="black", capsize=6)
        ax.text(i, min(high + 0.03, 1.02), f"{k}/{n}", ha="center", fontsize=8)
    ax.set_xticks(range(len(experiments)), experiments)
    ax.set_ylim(0, 1.1)
    ax.set_ylabel("success rate (95 % Wilson interval)")
    return fig


def save(fig, stem: pathlib.Path) -> list:
    """SVG and PNG; the layout is computed once (a layout engine would redo it for every format)."""
    if fig.get_layout_engine() is None:
        fig.tight_layout()
    paths = [stem.with_suffix(".svg"), stem.with_suffix(".png")]
    for path in paths:
        fig.savefig(path, dpi=120)
    plt.close(fig)
    return [str(p) for p in paths]


def _share(outcomes: list):
    return sum(outcomes) / len(outcomes) if outcomes else None


def _number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _slug(name: str) -> str:
    return "".join(c if c.isalnum() else "_" for c in name)
