"""The deformed meat through FMI alone (docs/replay.md): fmpy reads the plant's modal-coordinate outputs and the
modal file in its resources/, rebuilds the deformed surface, and the link midpoints it gives (averages of
surface-attached points) equal the plant's own `link[k].x/y/z` outputs while the meat moves."""
import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu

import modal_file

LINKS = [1, 40, 77, 130]


@pytest.fixture(scope="module")
def plant_fmu():
    from conftest import fmu_path
    return fmu_path("plant")


def names(muscle, n):
    return [f"meat.{muscle}.q[{i}]" for i in range(1, n + 1)]


def test_modal_outputs_are_described_and_match_the_modal_file(plant_fmu):
    modes = modal_file.from_fmu(plant_fmu)
    by = {v.name: v for v in read_model_description(plant_fmu).modelVariables}
    for m in "AB":
        n = modes[m]["shapes"].shape[2]
        assert f"meat.{m}.q[{n}]" in by and f"meat.{m}.q[{n + 1}]" not in by, m
        v = by[f"meat.{m}.q[1]"]
        assert v.causality == "output" and v.unit and "resources/meat.modes" in v.description
        quads = modes[m]["quads"]
        assert len(quads) > 100 and quads.max() < len(modes[m]["positions"])


def test_the_surface_rebuilt_from_the_outputs_carries_the_plants_link_midpoints(plant_fmu):
    modes = modal_file.from_fmu(plant_fmu)
    na, nb = (modes[m]["shapes"].shape[2] for m in "AB")
    coords = [f"link[{k}].{c}" for k in LINKS for c in "xyz"]
    # zero torques: the puller sags onto the grasp patch and the meat deforms; camera frames at every point
    r = simulate_fmu(plant_fmu, stop_time=0.1, step_size=1e-3, output_interval=1e-3,
                     start_values={"camera_period": 0.0}, output=names("A", na) + names("B", nb) + coords)
    qa = np.array([r[n] for n in names("A", na)]).T
    qb = np.array([r[n] for n in names("B", nb)]).T
    plant = np.array([r[n] for n in coords]).T.reshape(len(r), len(LINKS), 3)
    moved = 0.0
    for i in range(0, len(r), 10):
        mid = modal_file.link_midpoints(modes, qa[i], qb[i])[[k - 1 for k in LINKS]]
        # the plant's midpoint map is single precision (docs/design.md §2.8)
        assert np.abs(mid - plant[i]).max() < 2e-6, r["time"][i]
        surface = modal_file.deformed(modes["B"], qb[i])
        moved = max(moved, np.abs(surface - modes["B"]["positions"]).max())
    assert moved > 1e-4, "the meat moved, so the comparison is not of rest positions"
