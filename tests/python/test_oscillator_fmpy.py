"""The oscillator test FMU through fmpy: validation, simulation against the closed form, independent
instances, and FMU state round trips."""
import math

import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.util import fmu_info
from fmpy.validation import validate_fmu

M, K, C = 1.0, 4.0 * math.pi ** 2, 0.4


def closed_form(t, x0=1.0, v0=0.0, m=M, k=K, c=C):
    """Free response of m x'' + c x' + k x = 0 (underdamped)."""
    w = math.sqrt(k / m)
    z = c / (2.0 * math.sqrt(k * m))
    wd = w * math.sqrt(1.0 - z * z)
    return np.exp(-z * w * t) * (x0 * np.cos(wd * t) + (v0 + z * w * x0) / wd * np.sin(wd * t))


def test_fmpy_validate_finds_no_problems(oscillator_fmu):
    assert validate_fmu(oscillator_fmu) == []


def test_model_description_declares_our_capabilities(oscillator_fmu):
    md = read_model_description(oscillator_fmu, validate=True)
    cs = md.coSimulation
    assert cs.modelIdentifier == "oscillator"
    assert cs.canHandleVariableCommunicationStepSize and cs.canGetAndSetFMUstate and cs.canSerializeFMUstate
    assert not cs.canBeInstantiatedOnlyOncePerProcess and cs.canNotUseMemoryManagementFunctions
    assert not cs.needsExecutionTool
    assert md.variableNamingConvention == "structured"
    assert "oscillator" in fmu_info(oscillator_fmu)


def test_simulate_fmu_matches_the_closed_form(oscillator_fmu):
    # RK4 at the FMU's 1 ms internal step: the global error over 10 s is about 1e-10 (local error
    # (ω h)^5 / 120 ≈ 8e-14 per step, 1e4 steps); 1e-7 leaves room for platform rounding, and is 1e5
    # times smaller than the error of a first-order scheme at the same step, so a wrong integrator fails.
    r = simulate_fmu(oscillator_fmu, stop_time=10.0, output_interval=0.01)
    x_ref = closed_form(r["time"])
    assert len(r) == 1001
    assert np.max(np.abs(r["x"] - x_ref)) < 1e-7
    # the energy decays monotonically under damping (a sign error in c would make it grow)
    assert np.all(np.diff(r["energy"]) <= 1e-12)
    assert r["steps"][-1] == 10000


def test_start_values_and_variable_step_sizes(oscillator_fmu):
    # a step that is not a multiple of the internal step still lands on the closed form
    r = simulate_fmu(oscillator_fmu, stop_time=2.0, output_interval=0.0137, start_values={"x0": 0.0, "v0": 2.0})
    assert np.max(np.abs(r["x"] - closed_form(r["time"], x0=0.0, v0=2.0))) < 1e-7


def _slave(fmu, name):
    md = read_model_description(fmu)
    from fmpy import extract
    s = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier="oscillator", instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    vr = {v.name: v.valueReference for v in md.modelVariables}
    return s, vr


def test_two_instances_in_one_process_stay_independent(oscillator_fmu):
    a, vr = _slave(oscillator_fmu, "a")
    b, _ = _slave(oscillator_fmu, "b")
    b.setReal([vr["F"]], [50.0])  # only b is pushed
    for n in range(100):
        a.doStep(n * 0.01, 0.01)
        b.doStep(n * 0.01, 0.01)
    xa = a.getReal([vr["x"]])[0]
    xb = b.getReal([vr["x"]])[0]
    assert abs(xa - closed_form(np.array([1.0]))[0]) < 1e-7
    assert abs(xb - xa) > 0.1
    for s in (a, b):
        s.terminate()
        s.freeInstance()


def test_fmu_state_get_set_and_serialize_continue_bit_identically(oscillator_fmu):
    s, vr = _slave(oscillator_fmu, "s")
    t, h = 0.0, 0.01
    for _ in range(50):
        s.doStep(t, h)
        t += h
    state = s.getFMUstate()
    blob = s.serializeFMUstate(state)
    t_saved = t

    def run_on(start):
        tt = start
        out = []
        for _ in range(50):
            s.doStep(tt, h)
            tt += h
            out.append(s.getReal([vr["x"], vr["v"]]))
        return out

    first = run_on(t_saved)
    s.setFMUstate(state)
    second = run_on(t_saved)
    assert first == second  # exact float equality: bit-identical continuation

    restored = s.deSerializeFMUstate(blob)
    s.setFMUstate(restored)
    third = run_on(t_saved)
    assert first == third
    s.freeFMUstate(state)
    s.freeFMUstate(restored)
    s.terminate()
    s.freeInstance()
