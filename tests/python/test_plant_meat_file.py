"""The plant's `meat_file` String parameter through fmpy (issue 16 item 3): `start_values={'meat_file': PATH}`
with a copy of the shipped meat gives the default run bit for bit; a corrupted copy fails initialization, and
the plant's message names the file and the fault."""
import zipfile

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi1 import FMICallException

OUTPUTS = [f"{r}.q[{i}]" for r in ("cutter", "puller") for i in range(1, 8)] + \
    [f"puller.wrench[{i}]" for i in range(1, 7)] + ["truth.link[1].y", "truth.link[130].y", "link[64].y", "opening"]


@pytest.fixture(scope="module")
def plant_fmu():
    from conftest import fmu_path
    return fmu_path("plant")


@pytest.fixture(scope="module")
def shipped_meat(plant_fmu):
    with zipfile.ZipFile(plant_fmu) as z:
        return z.read("resources/meat.modes")


def run(fmu, start_values=None, messages=None):
    def logger(_env, _instance, _status, _category, message):
        if messages is not None:
            messages.append(message.decode())
    return simulate_fmu(fmu, stop_time=0.02, step_size=1e-3, output_interval=1e-3, start_values=start_values or {},
                        output=OUTPUTS, logger=logger)


def test_a_copy_of_the_shipped_meat_by_absolute_path_gives_the_default_run(plant_fmu, shipped_meat, tmp_path):
    copy = tmp_path / "copy.modes"
    copy.write_bytes(shipped_meat)
    default, copied = run(plant_fmu), run(plant_fmu, {"meat_file": str(copy)})
    assert len(default) == 21
    for name in OUTPUTS:
        assert np.array_equal(default[name], copied[name]), name
    assert not np.array_equal(default["puller.wrench[3]"][:1], default["puller.wrench[3]"][-1:]), "the run moves"


def test_a_corrupted_meat_file_fails_initialization_naming_the_file_and_the_fault(plant_fmu, shipped_meat, tmp_path):
    bad = tmp_path / "bad.modes"
    flipped = bytearray(shipped_meat)
    flipped[len(flipped) // 2] ^= 0x01
    bad.write_bytes(bytes(flipped))
    messages = []
    with pytest.raises(FMICallException) as e:
        run(plant_fmu, {"meat_file": str(bad)}, messages)
    assert "fmi2ExitInitializationMode" in str(e.value)
    log = "\n".join(messages)
    assert "meat_file" in log and str(bad) in log and "corrupt (checksum 0x" in log, log
