"""The replay of a shortened experiment 1 (`master run --replay`, 4 s; docs/replay.md):

- `replay.glb` passes the Khronos glTF validator (npm gltf-validator, pinned in tests/browser/) with no error;
- the vendored three.js files are the pinned npm package's minified by the pinned esbuild (npm ci checks both
  integrity hashes; tests/browser/vendor_three.mjs writes them);
- `replay.html` in headless Chromium (its DevTools protocol): loads offline without a console error, draws a
  non-blank canvas, two frames differ where the knife and the meat moved and not at the table's far corner, and
  the deformed surface the page holds at a frame equals rest + shapes · q rebuilt here from the FMU's modal file
  and the recorded modal coordinates; the page's opening times (navigation start to the first frame drawn,
  window.replay.opening) are printed;
- `replay.glb` imported into Blender (scripts/check-blender.py): the arms animated, the meat's shape keys
  deforming it as rest + shapes · q, the cut links scaled to 0, the frame range the run's.

Without node/npm or chromium these tests skip, and fail under REQUIRE_ALL=1 (scripts/test.sh installs both).
Blender is optional (not installed by scripts/test.sh): without it its test skips, also under REQUIRE_ALL=1."""
import json
import os
import re
import shutil
import subprocess
import time

import numpy as np
import pytest

import modal_file
from conftest import ROOT, fmu_path, read_csv

BROWSER_DIR = ROOT / "tests" / "browser"
VENDORED = ROOT / "master" / "assets" / "three"
STOP = 4.0
# frames of the comparison: the start, and 4 s in (the knife has left home, the puller pulls)
FRAMES = (0, 100)


def need(ok, what):
    if not ok:
        if os.environ.get("REQUIRE_ALL") == "1":
            pytest.fail(f"{what} (REQUIRE_ALL=1)")
        pytest.skip(what)


def node_modules():
    need(shutil.which("node") and shutil.which("npm"), "node and npm are not installed")
    if not all((BROWSER_DIR / "node_modules" / p).is_dir() for p in ("gltf-validator", "three", "esbuild")):
        subprocess.run(["npm", "ci", "--no-audit", "--no-fund"], cwd=BROWSER_DIR, check=True, capture_output=True)
    return BROWSER_DIR / "node_modules"


@pytest.fixture(scope="module")
def run_dir(master_bin, tmp_path_factory):
    out = tmp_path_factory.mktemp("replay")
    env = dict(os.environ, CI="true")
    p = subprocess.run([master_bin, "run", "--quiet", "--plant", fmu_path("plant"), "--controller",
                        fmu_path("controller"), "--experiment", "exp1", "--stop", str(STOP), "--record-every", "10",
                        "--record", "plant.opening", "--no-plots", "--replay", "--out", str(out)],
                       capture_output=True, text=True, env=env)
    assert p.returncode == 0, p.stderr
    return out


def test_the_glb_passes_the_khronos_validator(run_dir):
    modules = node_modules()
    assert modules.is_dir()
    p = subprocess.run(["node", str(BROWSER_DIR / "validate_gltf.mjs"), str(run_dir / "replay.glb")],
                       capture_output=True, text=True)
    report = json.loads(p.stdout)
    assert report["numErrors"] == 0 and p.returncode == 0, report["messages"]
    assert report["info"]["hasMorphTargets"] and report["info"]["animationCount"] == 1


def test_the_vendored_three_js_is_the_pinned_npm_package_minified_by_the_pinned_esbuild(tmp_path):
    modules = node_modules()
    packages = json.loads((BROWSER_DIR / "package-lock.json").read_text())["packages"]
    lock = packages["node_modules/three"]
    assert lock["version"] == (VENDORED / "VERSION").read_text().strip() and lock["integrity"].startswith("sha512-")
    assert json.loads((modules / "three" / "package.json").read_text())["version"] == lock["version"]
    esbuild = json.loads((modules / "esbuild" / "package.json").read_text())["version"]
    assert esbuild == packages["node_modules/esbuild"]["version"]
    subprocess.run(["node", str(BROWSER_DIR / "vendor_three.mjs"), str(tmp_path)], check=True, capture_output=True)
    written = sorted(p.name for p in tmp_path.iterdir())
    assert written == sorted(p.name for p in VENDORED.iterdir())
    for name in written:
        assert (VENDORED / name).read_bytes() == (tmp_path / name).read_bytes(), f"{name}: vendor_three.mjs writes it"
    assert (modules / "three" / "LICENSE").read_bytes() == (VENDORED / "LICENSE").read_bytes()


@pytest.fixture(scope="module")
def browser():
    from cdp import Browser, chromium_binary
    need(chromium_binary(), "chromium is not installed (apt-get install chromium)")
    b = Browser()
    yield b
    b.close()


@pytest.fixture(scope="module")
def page(browser, run_dir):
    browser.open(run_dir / "replay.html")
    browser.wait_for("window.replay && window.replay.opening.firstFrame !== undefined")
    opening = browser.evaluate("window.replay.opening")
    size = (run_dir / "replay.html").stat().st_size
    stages = ", ".join(f"{k} {v / 1000:.2f} s" for k, v in opening.items())
    print(f"\nreplay.html of {STOP} s: {size / 1e6:.1f} MB; since navigation start in a fresh browser: {stages}")
    # a loose bound against a page that hangs at opening, not the 3 s (docs/replay.md, measurements)
    assert opening["firstFrame"] < 30_000
    return browser


def canvas_pixels(browser, w=200, h=140):
    """The canvas scaled to w × h, RGB, as an array (h, w, 3)."""
    data = browser.evaluate(f"""(() => {{
        const c = document.querySelector('#view canvas'), o = document.createElement('canvas');
        o.width = {w}; o.height = {h};
        const g = o.getContext('2d'); g.drawImage(c, 0, 0, {w}, {h});
        return Array.from(g.getImageData(0, 0, {w}, {h}).data); }})()""")
    return np.array(data, dtype=float).reshape(h, w, 4)[:, :, :3]


def region_change(a, b, browser, point, half=6):
    u, v = browser.evaluate(f"window.replay.project({json.dumps(point)})")
    h, w = a.shape[:2]
    x, y = int(u * w), int(v * h)
    assert 0 <= x < w and 0 <= y < h, (point, u, v)
    box = (slice(max(0, y - half), y + half), slice(max(0, x - half), x + half))
    return np.abs(a[box] - b[box]).mean()


def test_the_page_loads_without_errors_and_draws_the_frames_that_moved(page, run_dir):
    assert page.errors == [], page.errors
    page.evaluate(f"window.replay.seek({FRAMES[0]})")
    a = canvas_pixels(page)
    page.screenshot(run_dir / "frame0.png")
    assert a.std() > 10 and len(np.unique(a.reshape(-1, 3), axis=0)) > 50, "a drawn scene, not a blank canvas"
    page.evaluate(f"window.replay.seek({FRAMES[1]})")
    b = canvas_pixels(page)
    page.screenshot(run_dir / "frame100.png")
    rows = read_csv(run_dir / "results.csv")
    knife = [[rows[f"plant.knife.{c}"][i] for c in "xyz"] for i in (0, 40)]
    for p in knife:
        assert region_change(a, b, page, p) > 5, f"the knife moved from or to {p}"
    # the table's far corner, where nothing moves
    assert region_change(a, b, page, [0.69, 0.41, 0.27], half=3) < 1.0
    assert page.errors == [], page.errors


def test_the_pages_surface_is_rest_plus_shapes_times_the_recorded_coordinates(page, run_dir):
    modes = modal_file.from_fmu(fmu_path("plant"))
    rows = read_csv(run_dir / "results.csv")
    times = np.array(rows["time"])
    for f in (25, FRAMES[1]):
        page.evaluate(f"window.replay.seek({f})")
        r = int(np.argmin(np.abs(times - f / 25)))
        assert abs(times[r] - f / 25) < 1e-9
        for m, muscle in enumerate("AB"):
            n = modes[muscle]["shapes"].shape[2]
            q = [rows[f"plant.meat.{muscle}.q[{i}]"][r] for i in range(1, n + 1)]
            reference = modal_file.deformed(modes[muscle], q)
            kept = page.evaluate(f"window.replay.kept({m})")
            drawn = np.array(page.evaluate(f"window.replay.surface({m})")).reshape(-1, 3)
            assert len(kept) == len(drawn) and len(kept) > 400
            moved = np.abs(reference[kept] - modes[muscle]["positions"][kept]).max()
            assert moved > 1e-6, f"muscle {muscle} deformed at frame {f}"
            np.testing.assert_allclose(drawn, reference[kept], atol=1e-6, rtol=0)


def test_playback_advances_and_its_rate_is_measured(page):
    page.evaluate("window.replay.seek(0); window.replay.play(); window.replay.renderRate()")
    start = time.time()
    time.sleep(2.0)
    # on a loaded machine SwiftShader may draw less than a frame a second: wait for one past the start
    page.wait_for("window.replay.frame() > 0")
    rate = page.evaluate("window.replay.renderRate()")
    frame = page.evaluate("window.replay.frame()")
    elapsed = time.time() - start
    print(f"\nplayback in headless chromium: {rate:.1f} frames drawn per second, frame {frame} after {elapsed:.1f} s")
    assert frame > 0 and rate > 0


def blender_report(run_dir, tmp_path, frames):
    """scripts/check-blender.py's report of replay.glb imported into Blender at `frames`."""
    blender = shutil.which("blender")
    if not blender:
        # optional, like a viewer: not installed by scripts/test.sh, so this skip holds under REQUIRE_ALL=1 too
        pytest.skip("Blender is not installed (optional: apt-get install blender python3-numpy)")
    out = tmp_path / "blender.json"
    p = subprocess.run([blender, "--background", "--factory-startup", "--python", str(ROOT / "scripts" /
                        "check-blender.py"), "--", str(run_dir / "replay.glb"), str(out), *map(str, frames)],
                       capture_output=True, text=True, timeout=300)
    assert p.returncode == 0 and out.is_file(), p.stdout[-2000:] + p.stderr[-2000:]
    return json.loads(out.read_text())


def test_blender_imports_the_glb_as_animated_arms_shape_keyed_meat_and_vanishing_links(run_dir, tmp_path):
    last = int(round(STOP * 25))
    frames = (0, 50, last)
    report = blender_report(run_dir, tmp_path, frames)
    assert report["frame_range"] == [0, last], "the animation spans the run's frames at 25 per second"
    objects, rows = report["objects"], read_csv(run_dir / "results.csv")
    times = np.array(rows["time"])
    row = {f: int(np.argmin(np.abs(times - f / 25))) for f in frames}
    for robot in ("cutter", "puller"):
        assert {f"{robot}.link{b}" for b in range(1, 8)} <= objects.keys(), sorted(objects)
    # the knife is rigid on the cutter's body 7: its distance to the body's origin holds while both move
    origin = {f: np.array(objects["cutter.link7"][str(f)]["translation"]) for f in frames}
    knife = {f: np.array([rows[f"plant.knife.{c}"][row[f]] for c in "xyz"]) for f in frames}
    offsets = [np.linalg.norm(origin[f] - knife[f]) for f in frames]
    assert np.ptp(offsets) < 1e-5 and np.linalg.norm(origin[last] - origin[0]) > 0.005, (offsets, origin)
    modes = modal_file.from_fmu(fmu_path("plant"))
    for muscle in "AB":
        keys = report["shape_keys"][f"muscle {muscle}"]
        n = modes[muscle]["shapes"].shape[2]
        assert keys["count"] == n and keys["animated"], "one animated shape key per mode"
        f = frames[1]
        q = np.array([rows[f"plant.meat.{muscle}.q[{i}]"][row[f]] for i in range(1, n + 1)])
        drawn = keys["frames"][str(f)]
        # weights the importer does not clamp (glTF-Blender-IO#1364): the run's coordinates mapped onto [0, 1]
        assert min(drawn["values"]) >= 0 and max(drawn["values"]) <= 1
        # each vertex Blender deforms is the modal file's rest + shapes · q at one of the kept nodes
        reference = modal_file.deformed(modes[muscle], q)
        vertices = np.array(drawn["vertices"])
        nearest = np.sqrt(((vertices[:, None, :] - reference[None, :, :]) ** 2).sum(-1)).min(axis=1)
        assert len(vertices) > 400 and nearest.max() < 1e-5, nearest.max()
    flags = re.compile(r"plant\.truth\.link\[(\d+)\]\.intact")
    cut = {int(m[1]) for name, v in rows.items() if (m := flags.fullmatch(name)) and v[row[last]] == 0}
    vanished = {int(re.match(r"link\[(\d+)\]", name)[1]) for name, o in objects.items()
                if name.startswith("link[") and max(o[str(last)]["scale"]) == 0}
    assert cut and vanished == cut, (cut, vanished)
