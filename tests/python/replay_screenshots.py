"""Screenshots of the replays of both experiments for docs/results.md, and the pages' figures (size, time to
ready, playback rate in headless chromium):

    cargo run --release -p master                       # writes results/exp1/, results/exp2/
    .venv/bin/python tests/python/replay_screenshots.py [RESULTS_DIR]   # -> docs/figures/replay-expN-*.png

The instants: the start, the middle of passage 1's cut, and the end (after passage 5)."""
import pathlib
import sys
import time

from cdp import Browser

ROOT = pathlib.Path(__file__).resolve().parents[2]
CUT = 3  # cell_interface::Phase::Cut


def instants(b):
    frames = b.evaluate("window.replay.frames")
    states = b.evaluate(f"Array.from({{length: {frames}}}, (_, f) => window.replay.state(f))")
    cut1 = [f for f, s in enumerate(states) if s["passage"] == 1 and s["phase"] == CUT]
    return {"start": 0, "cut1": cut1[len(cut1) // 2], "end": frames - 1}


def main(results):
    out = ROOT / "docs" / "figures"
    b = Browser(width=1000, height=640)
    try:
        for exp in ("exp1", "exp2"):
            page = results / exp / "replay.html"
            start = time.time()
            b.open(page)
            b.wait_for("window.replay && window.replay.ready === true", timeout=60)
            ready = time.time() - start
            for name, f in instants(b).items():
                b.evaluate(f"window.replay.seek({f})")
                b.screenshot(out / f"replay-{exp}-{name}.png")
            b.evaluate("window.replay.play(); window.replay.renderRate()")
            time.sleep(3)
            rate = b.evaluate("window.replay.renderRate()")
            print(f"{exp}: {page.stat().st_size / 1e6:.1f} MB, ready in {ready:.2f} s, {rate:.1f} frames/s; "
                  f"errors: {b.errors or 'none'}")
    finally:
        b.close()


if __name__ == "__main__":
    main(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "results"))
