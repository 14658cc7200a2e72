"""The controller FMU through fmpy: validation, a run of the controller alone with its default (constant)
inputs, parameters and Experiment 2, and an FMU state round trip."""
import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

TORQUES = [f"cutter.tau[{i}]" for i in range(1, 8)] + [f"puller.tau[{i}]" for i in range(1, 8)]
LIMITS = [176, 176, 100, 100, 100, 38, 38] * 2


@pytest.fixture(scope="module")
def controller_fmu():
    from conftest import fmu_path
    return fmu_path("controller")


def test_fmpy_validate_finds_no_problems(controller_fmu):
    assert validate_fmu(controller_fmu) == []


def test_interface_names(controller_fmu):
    md = read_model_description(controller_fmu, validate=True)
    assert md.coSimulation.modelIdentifier == "controller"
    by = {v.name: v for v in md.modelVariables}
    for name in ["cutter.q[7]", "cutter.qd[1]", "puller.q[3]", "puller.qd[7]", "puller.wrench[6]",
                 "link[1].x", "link[130].z", "link[77].intact"]:
        assert by[name].causality == "input", name
    for name in TORQUES + ["target.x", "target.y", "target.z", "guide.a0", "guide.a1", "guide.a2",
                           "guide.dy", "passage", "phase"]:
        assert by[name].causality == "output", name
    assert by["passage"].type == "Integer" and by["link[1].intact"].type == "Boolean"
    assert by["local_update"].type == "Boolean" and by["local_update"].start in ("false", False)
    for name in ["cutter.kp", "puller.kd_y", "pull_force", "depth[5]", "vision_period", "mass_scale"]:
        assert by[name].causality == "parameter" and by[name].unit is not None, name


@pytest.mark.parametrize("local_update", [False, True])
def test_controller_alone_with_constant_inputs_gives_finite_torques(controller_fmu, local_update):
    # The inputs stay at their start values (robots at rest in their initial configurations, the
    # undeformed links): the commands are what the controller would send to a plant that does not move.
    r = simulate_fmu(controller_fmu, stop_time=3.0, step_size=1e-3, output_interval=1e-3,
                     start_values={"local_update": local_update},
                     output=TORQUES + ["target.x", "target.y", "target.z", "guide.a2", "guide.dy", "passage", "phase"])
    for name, lim in zip(TORQUES, LIMITS):
        assert np.all(np.isfinite(r[name])), name
        assert np.all(np.abs(r[name]) <= lim + 1e-9), name
    assert r["passage"][0] == 1 and r["phase"][0] == 1  # passage 1 approaching from the start
    assert r["phase"][-1] == 3  # cutting by t = 2.5 s
    # The guide line of the undeformed surface: y = 0.22 + 0.8 (x - 0.5)^2 + 0.15 (0.365 - 0.32).
    assert abs(r["guide.a2"][-1] - 0.8) < 0.01
    assert abs(r["target.z"][-1] - 0.35) < 1e-9
    assert np.all(np.isfinite(r["guide.dy"]))


def test_garbage_inputs_are_survived(controller_fmu):
    # No intact link and an absurd joint reading: logged warnings, finite held torques, no failure.
    start = {f"link[{k}].intact": False for k in range(1, 131)}
    start["cutter.q[2]"] = 1e6
    r = simulate_fmu(controller_fmu, stop_time=0.2, step_size=1e-3, start_values=start, output=TORQUES + ["phase"])
    for name in TORQUES:
        assert np.all(np.isfinite(r[name])), name
    assert np.all(r["phase"] == 0)


def test_fmu_state_round_trip_is_bit_identical(controller_fmu):
    md = read_model_description(controller_fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(controller_fmu), modelIdentifier="controller",
                  instanceName="c")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.setBoolean([vr["local_update"]], [True])
    s.exitInitializationMode()
    out = [vr[n] for n in TORQUES + ["target.y", "guide.dy"]]
    t, h = 0.0, 1e-3
    for _ in range(2600):
        s.doStep(t, h)
        t += h
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    first = []
    for i in range(300):
        s.setReal([vr["puller.wrench[2]"]], [50.0 + i * 0.1])
        s.doStep(t + i * h, h)
        first.append(s.getReal(out))
    s.setFMUstate(s.deSerializeFMUstate(blob))
    second = []
    for i in range(300):
        s.setReal([vr["puller.wrench[2]"]], [50.0 + i * 0.1])
        s.doStep(t + i * h, h)
        second.append(s.getReal(out))
    assert first == second
    s.freeFMUstate(state)
    s.terminate()
    s.freeInstance()
