"""`study plot DIR`: figures of a results folder, in DIR/plots/ as SVG and PNG. A swept grid parameter: each metric
against it, one column per experiment, and the success rate against it with its Wilson interval; two swept grid
parameters: a map of the success rate over them, and one of each success condition; sampled parameters: histograms
of the metrics, each metric and the success rate against each sampled parameter, and the overall success rate.
"Success" is the study file's `[success]` conditions (docs/studies.md), or a completed run when it has none."""
from __future__ import annotations

import math
import pathlib
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)

from . import spec, store  # noqa: E402

METRICS_PER_FIGURE = 6
# scenario columns that the set-up fixes, not the run
SET_UP = {"scenario.cut.layer_half_width_mm", "scenario.links_intact_initial", "scenario.puller_y_initial_m",
          "scenario.stop"}
Z95 = 1.959963984540054  # the standard normal's 97.5 % quantile: a 95 % two-sided interval
BINS = 5  # a sampled parameter's range is cut into this many equal bins for its success rate
SIGNS = {"equals": "=", "min": "≥", "max": "≤"}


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
    groups = condition_groups(study.success)
    for name in swept:
        others = [n for n in swept if n != name]
        written += sweep_figures(rows, name, study.experiments, metrics, out, line=not others,
                                 colour=others[0] if len(others) == 1 else None)
        written += save(success_curves(rows, name, study.experiments, groups, bins=None),
                        out / f"success-{_slug(name)}")
    if len(swept) == 2:
        written += save(success_map(rows, swept, study.experiments), out / "map")
        if groups:
            written += save(success_map(rows, swept, study.experiments, groups), out / "map-conditions")
    if study.sampling:
        written += save(histograms(rows, metrics, study.experiments), out / "histograms")
        for name in sorted(study.sampling.parameters):
            written += sweep_figures(rows, name, study.experiments, metrics, out, line=False)
            written += save(success_curves(rows, name, study.experiments, groups, bins=BINS),
                            out / f"success-{_slug(name)}")
    written += save(success_rates(rows, study.experiments), out / "success")
    return written


def succeeded(row: dict, conditions: dict) -> bool:
    """A completed run that meets every condition; a condition on a missing or null metric does not hold."""
    return row.get("status") == "completed" and all(_meets(row.get(c), cond) for c, cond in conditions.items())


def _meets(value, cond: dict) -> bool:
    if value is None:
        return False
    if "equals" in cond and value != cond["equals"]:
        return False
    if "min" in cond and not value >= cond["min"]:
        return False
    if "max" in cond and not value <= cond["max"]:
        return False
    return True


def condition_groups(conditions: dict) -> dict:
    """The success conditions by metric, the items of a list metric together (`links_intact_after_passage[1]` …
    `[5]`: one group), so each group's figure says which part of success fails."""
    groups = {}
    for column, cond in conditions.items():
        groups.setdefault(re.sub(r"\[\d+\]$", "", column), {})[column] = cond
    return groups


def wilson(successes: int, n: int, z: float = Z95) -> tuple:
    """The Wilson score interval of a binomial proportion (sound at 0 and n successes, unlike the normal one)."""
    if n == 0:
        return (0.0, 1.0)
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    # at 0 and n successes the bound is exactly 0 or 1; rounding would put it a hair past the rate
    return (0.0 if successes == 0 else centre - half, 1.0 if successes == n else centre + half)


def metric_columns(rows: list, chosen=()) -> list:
    """The study file's `plot` columns, or the numeric results worth a panel: the scenario's metrics over all cuts
    (the per-passage ones, sample counts and set-up constants are in the table) and the recorded final values."""
    names = {n for row in rows for n, v in row.items() if _number(v)}
    if chosen:
        return [n for n in chosen if n in names]
    return sorted(n for n in names if n.startswith("final.") or (
        n.startswith("scenario.") and "[" not in n and not n.endswith(".samples") and n not in SET_UP))


def sweep_figures(rows, name, experiments, metrics, out, line: bool, colour=None) -> list:
    """Each metric against `name`, a column per experiment; with `colour`, the points coloured by that other
    swept parameter, so its effect shows at each value of `name`."""
    written = []
    for page, start in enumerate(range(0, len(metrics), METRICS_PER_FIGURE), start=1):
        chunk = metrics[start:start + METRICS_PER_FIGURE]
        fig, axes = plt.subplots(len(chunk), len(experiments), squeeze=False, sharex=True, sharey="row",
                                 figsize=(4.5 * len(experiments) + (1 if colour else 0), 2.2 * len(chunk)),
                                 layout="constrained" if colour else None)
        for col, experiment in enumerate(experiments):
            mine = [r for r in rows if r["experiment"] == experiment and _number(r.get(name))]
            for i, metric in enumerate(chunk):
                points = _sweep_panel(axes[i][col], mine, name, metric, line, colour)
            axes[0][col].set_title(f"{experiment} ({sum(r['status'] != 'completed' for r in mine)} failed)")
            axes[-1][col].set_xlabel(name)
        if colour and points is not None:
            fig.colorbar(points, ax=axes.ravel().tolist(), label=colour, shrink=0.5)
        written += save(fig, out / f"sweep-{_slug(name)}-{page}")
    return written


def _sweep_panel(ax, rows, name, metric, line: bool, colour=None):
    """Returns the coloured points (for the colour bar), or None."""
    done = sorted((r for r in rows if r["status"] == "completed" and _number(r.get(metric))), key=lambda r: r[name])
    points = None
    if colour:
        points = ax.scatter([r[name] for r in done], [r[metric] for r in done], c=[r[colour] for r in done], s=9,
                            cmap="viridis")
    else:
        ax.plot([r[name] for r in done], [r[metric] for r in done], "o-" if line else "o", ms=3)
    failed = [r[name] for r in rows if r["status"] != "completed"]
    if failed:
        ax.plot(failed, [0.0] * len(failed), "rx", transform=ax.get_xaxis_transform(), clip_on=False)
    ax.set_ylabel(metric.removeprefix("scenario.").removeprefix("final."), fontsize=7)
    ax.grid(alpha=0.3)
    return points


def success_map(rows, names, experiments, groups=None):
    """Per experiment, the share of successful points at each (x, y) of the grid (1 or 0 without sampling); with
    `groups`, a row of the same maps for each condition group alone below it."""
    xs = sorted({r[names[0]] for r in rows})
    ys = sorted({r[names[1]] for r in rows})
    panels = [("success", None), *(groups or {}).items()]
    fig, axes = plt.subplots(len(panels), len(experiments), squeeze=False, sharex=True, sharey=True,
                             figsize=(4.5 * len(experiments) + 1, 3.6 * len(panels) + 0.4), layout="constrained")
    for row_axes, (label, conditions) in zip(axes, panels):
        for ax, experiment in zip(row_axes, experiments):
            grid = [[_share([_holds(r, conditions) for r in rows if r["experiment"] == experiment
                             and r[names[0]] == x and r[names[1]] == y]) for x in xs] for y in ys]
            image = ax.imshow([[math.nan if v is None else v for v in line] for line in grid], origin="lower",
                              vmin=0, vmax=1, cmap="RdYlGn", aspect="auto")
            for j, line in enumerate(grid):
                for i, share in enumerate(line):
                    ax.text(i, j, "–" if share is None else f"{share:.0%}", ha="center", va="center", fontsize=6)
            ax.set_title(f"{experiment}: {_condition_text(label, conditions)}", fontsize=8)
            ax.set_xticks(range(len(xs)), [f"{x:g}" for x in xs], rotation=45, fontsize=7)
            ax.set_yticks(range(len(ys)), [f"{y:g}" for y in ys], fontsize=7)
        row_axes[0].set_ylabel(names[1])
    for ax in axes[-1]:
        ax.set_xlabel(names[0])
    fig.colorbar(image, ax=axes.ravel().tolist(), label="share of points that succeed (meet it)", shrink=0.8)
    return fig


def success_curves(rows, name, experiments, groups, bins):
    """The success rate against one parameter with its 95 % Wilson interval, the experiments on the same axes,
    then each condition group's rate: at each grid value over the other parameters (`bins` None), or over `bins`
    equal intervals of a sampled parameter's range."""
    panels = [("success", None), *groups.items()]
    cols = min(2, len(panels))
    fig, axes = plt.subplots(math.ceil(len(panels) / cols), cols, squeeze=False, sharex=True, sharey=True,
                             figsize=(4.6 * cols, 2.8 * math.ceil(len(panels) / cols)))
    mine = [r for r in rows if _number(r.get(name))]
    centres, members = _classes(mine, name, bins)
    width = (max(centres) - min(centres) if len(centres) > 1 else 1.0) / 80
    for ax, (label, conditions) in zip(axes.flat, panels):
        for i, experiment in enumerate(experiments):
            outcomes = [[_holds(r, conditions) for r in m if r["experiment"] == experiment] for m in members]
            kept = [(c, sum(o), len(o)) for c, o in zip(centres, outcomes) if o]
            xs = [c + (i - (len(experiments) - 1) / 2) * width for c, _, _ in kept]
            rates = [k / n for _, k, n in kept]
            intervals = [wilson(k, n) for _, k, n in kept]
            ax.errorbar(xs, rates, yerr=[[r - lo for r, (lo, _) in zip(rates, intervals)],
                                         [hi - r for r, (_, hi) in zip(rates, intervals)]],
                        marker="o", ms=4, capsize=3, label=experiment)
        ax.set_title(_condition_text(label, conditions), fontsize=7)
        ax.set_ylim(-0.05, 1.05)
        ax.grid(alpha=0.3)
    for ax in list(axes.flat)[len(panels):]:
        ax.set_visible(False)
    for ax in axes[:, 0]:
        ax.set_ylabel("rate (95 % Wilson)", fontsize=7)
    for ax in list(axes.flat)[len(panels) - cols:len(panels)]:
        ax.xaxis.set_tick_params(labelbottom=True)
        ax.set_xlabel(name + (f" ({bins} bins)" if bins and len(centres) == bins else ""), fontsize=7)
    axes[0][0].legend(fontsize=7)
    return fig


def _classes(rows, name, bins):
    """The x positions and the rows at each: the distinct values, or the centres of `bins` equal intervals."""
    values = sorted({r[name] for r in rows})
    if bins is None or len(values) <= bins:
        return values, [[r for r in rows if r[name] == v] for v in values]
    low, high = values[0], values[-1]
    size = (high - low) / bins
    index = [min(int((r[name] - low) / size), bins - 1) for r in rows]
    return ([low + (b + 0.5) * size for b in range(bins)],
            [[r for r, i in zip(rows, index) if i == b] for b in range(bins)])


def _holds(row: dict, conditions) -> bool:
    """Success when `conditions` is None, else the given conditions only."""
    return row["success"] if conditions is None else succeeded(row, conditions)


def _label(group: str) -> str:
    return group.removeprefix("scenario.").removeprefix("cut.").removeprefix("final.")


def _condition_text(group: str, conditions) -> str:
    """"success", or the group's conditions: `within_open_layer = true`, `links_intact_after_passage = 104 / 78 /
    52 / 26 / 0` (the items of a list metric under one sign)."""
    if conditions is None:
        return group
    terms = [(SIGNS[kind], _value(v)) for cond in conditions.values() for kind, v in cond.items()]
    if len(conditions) > 1 and len({sign for sign, _ in terms}) == 1 and len(terms) == len(conditions):
        return f"{_label(group)} {terms[0][0]} " + " / ".join(v for _, v in terms)
    return f"{_label(group)} " + ", ".join(f"{sign} {v}" for sign, v in terms)


def _value(v) -> str:
    return str(v).lower() if isinstance(v, bool) else f"{v:g}" if isinstance(v, (int, float)) else str(v)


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
