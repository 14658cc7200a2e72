"""`python -m meatcell_studies run STUDY.toml --out DIR` and `… plot DIR` (scripts/study runs this in .venv)."""
from __future__ import annotations

import argparse
import sys

from . import spec


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="scripts/study", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    run = sub.add_parser("run", help="run the points of a study not yet in DIR")
    run.add_argument("study", help="the study file (TOML, docs/studies.md)")
    run.add_argument("--out", required=True, help="the results folder (created; points already in it are skipped)")
    run.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler (default: a LocalCluster)")
    run.add_argument("--workers", type=int, help="LocalCluster worker processes (default: one per core)")
    run.add_argument("--max-points", type=int, help="run at most this many of the missing points, then stop")
    run.add_argument("-q", "--quiet", action="store_true", help="no progress line")
    plot = sub.add_parser("plot", help="draw the figures of a results folder")
    plot.add_argument("dir")
    bench = sub.add_parser("bench", help="throughput with 1, 2, … workers and the overhead per point")
    bench.add_argument("--points", type=int, default=12)
    bench.add_argument("--workers", default="1,2", help="comma-separated worker counts")
    bench.add_argument("--stop", type=float, help="stop time (default: the whole experiment)")
    bench.add_argument("--experiment", default="exp1", choices=spec.EXPERIMENTS)
    bench.add_argument("--master", help="the master binary (default target/release/master)")
    bench.add_argument("--fmu-dir", help="folder of plant.fmu and controller.fmu (default target/fmu)")
    args = parser.parse_args(argv)
    try:
        if args.command == "run":
            return _run(args)
        if args.command == "bench":
            return _bench(args)
        from . import plot as plots

        for path in plots.plot(args.dir):
            print(path)
        return 0
    except (spec.StudyError, OSError) as e:
        print(f"study: {e}", file=sys.stderr)
        return 2


def _run(args) -> int:
    from . import run

    study = spec.load(args.study)
    if args.scheduler and args.workers:
        print("study: --workers is for the local cluster; the cluster at --scheduler has its own", file=sys.stderr)
    try:
        counts = run.run(study, args.out, scheduler=args.scheduler, workers=args.workers,
                         max_points=args.max_points, show_progress=not args.quiet)
    except KeyboardInterrupt:
        print(f"study: interrupted; the finished points are in {args.out} (run again to go on)", file=sys.stderr)
        return 130
    rate = f", {counts['run'] / counts['elapsed_s'] * 60:.1f} points/min" if counts["run"] else ""
    print(f"study: {counts['run']} points run ({counts['failed']} failed) in {counts['elapsed_s']:.1f} s{rate}; "
          f"results in {args.out}")
    return 0


def _bench(args) -> int:
    import pathlib

    from . import bench

    paths = {"master": str(pathlib.Path(args.master).resolve())} if args.master else {}
    if args.fmu_dir:
        paths["fmus"] = {n: str(pathlib.Path(args.fmu_dir, f"{n}.fmu").resolve()) for n in ("plant", "controller")}
    bench.bench(args.points, [int(w) for w in args.workers.split(",")], args.stop, args.experiment, paths)
    return 0


if __name__ == "__main__":
    sys.exit(main())
