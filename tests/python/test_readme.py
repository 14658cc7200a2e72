"""The README's Python snippet must run as written (from the repository root, after packing)."""
import os
import pathlib
import re

ROOT = pathlib.Path(__file__).resolve().parents[2]


def python_blocks(text):
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_readme_fmpy_snippet_runs(capsys):
    blocks = python_blocks((ROOT / "README.md").read_text())
    assert blocks, "README.md has no ```python block"
    if not (ROOT / "target" / "fmu" / "plant.fmu").exists():
        raise AssertionError("target/fmu/plant.fmu is missing: run `cargo run -p xtask -- pack`")
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        for code in blocks:
            exec(compile(code, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    out = capsys.readouterr().out
    # the snippet's own claims: joint 2 has left its initial -0.0883 rad (the arm falls), nothing is cut
    m = re.search(r"cutter q2 after 0.1 s: (-?[0-9.]+) rad, links intact: 130", out)
    assert m, out
    assert abs(float(m.group(1)) - (-0.088293)) > 1e-3
