"""The oscillator's C ABI called directly through ctypes: illegal call sequences and bad arguments must
return fmi2Error (or NULL from fmi2Instantiate) with a log message that says why, and never crash."""
import ctypes
import math

import pytest


def test_a_clean_lifecycle_logs_nothing_at_default_logging(oscillator):
    h = oscillator
    c = h.initialized()
    assert h.lib.fmi2DoStep(c, 0.0, 0.01, 1) == h.OK
    assert h.lib.fmi2Terminate(c) == h.OK
    h.lib.fmi2FreeInstance(c)
    assert h.messages() == []


def test_do_step_before_initialization_is_an_illegal_call(oscillator):
    h = oscillator
    c = h.instantiate()
    assert c
    assert h.lib.fmi2DoStep(c, 0.0, 0.01, 1) == h.ERROR
    assert any("fmi2DoStep" in m and "illegal call sequence" in m for m in h.messages())
    h.lib.fmi2FreeInstance(c)


def test_set_after_terminate_and_terminate_twice(oscillator):
    h = oscillator
    c = h.initialized()
    assert h.lib.fmi2Terminate(c) == h.OK
    assert h.set_real(c, [h.vr["F"]], [1.0]) == h.ERROR
    assert h.lib.fmi2Terminate(c) == h.ERROR
    msgs = h.messages()
    assert any("fmi2SetReal" in m and "Terminated" in m for m in msgs)
    assert any("fmi2Terminate" in m for m in msgs)
    # getters stay allowed after terminate, for the final values
    status, _ = h.get_real(c, h.vr["x"])
    assert status == h.OK
    h.lib.fmi2FreeInstance(c)


def test_null_arrays_and_null_instance(oscillator):
    h = oscillator
    c = h.initialized()
    assert h.lib.fmi2GetReal(c, None, 2, None) == h.ERROR
    assert any("NULL" in m for m in h.messages())
    assert h.lib.fmi2GetReal(c, None, 0, None) == h.OK  # nothing asked, nothing to check
    assert h.lib.fmi2SetReal(None, h.vrs(0), 1, None) == h.ERROR
    assert h.lib.fmi2DoStep(None, 0.0, 0.1, 1) == h.ERROR
    h.lib.fmi2FreeInstance(None)  # a no-op, not a crash
    h.lib.fmi2FreeInstance(c)


@pytest.mark.parametrize("step", [float("nan"), -0.01, 0.0, float("inf")])
def test_bad_step_sizes_are_refused(oscillator, step):
    h = oscillator
    c = h.initialized()
    assert h.lib.fmi2DoStep(c, 0.0, step, 1) == h.ERROR
    assert any("communicationStepSize" in m for m in h.messages())
    # the refusal changed nothing: a good step still works
    assert h.lib.fmi2DoStep(c, 0.0, 0.01, 1) == h.OK
    h.lib.fmi2FreeInstance(c)


def test_a_step_must_start_where_the_last_ended(oscillator):
    h = oscillator
    c = h.initialized()
    assert h.lib.fmi2DoStep(c, 0.0, 0.01, 1) == h.OK
    assert h.lib.fmi2DoStep(c, 0.5, 0.01, 1) == h.ERROR
    assert any("currentCommunicationPoint" in m for m in h.messages())
    h.lib.fmi2FreeInstance(c)


def test_wrong_guid_wrong_type_and_missing_arguments_give_null(oscillator):
    h = oscillator
    assert not h.instantiate(guid=b"{not-the-guid}")
    assert any("GUID" in m for m in h.messages())
    h.clear()
    assert not h.instantiate(fmu_type=0)
    assert any("Co-Simulation" in m for m in h.messages())
    h.clear()
    assert not h.instantiate(name=None)
    assert any("instanceName" in m for m in h.messages())
    assert not h.instantiate(callbacks=False)  # no callbacks: nothing to log with, but no crash


def test_unknown_value_reference_and_wrong_type_are_named(oscillator):
    h = oscillator
    c = h.initialized()
    status, _ = h.get_real(c, 999)
    assert status == h.ERROR
    assert any("unknown value reference 999" in m for m in h.messages())
    h.clear()
    status, _ = h.get_real(c, h.vr["steps"])  # an Integer
    assert status == h.ERROR
    assert any("`steps`" in m and "Integer" in m for m in h.messages())
    h.lib.fmi2FreeInstance(c)


def test_causality_and_variability_rules_for_setting(oscillator):
    h = oscillator
    c = h.instantiate()
    assert h.set_real(c, [h.vr["k"]], [10.0]) == h.OK  # fixed parameter before initialization
    assert h.set_real(c, [h.vr["x"]], [0.5]) == h.ERROR  # an output, never settable
    assert h.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == h.OK
    assert h.lib.fmi2EnterInitializationMode(c) == h.OK
    assert h.lib.fmi2ExitInitializationMode(c) == h.OK
    h.clear()
    assert h.set_real(c, [h.vr["k"]], [20.0]) == h.ERROR  # fixed parameter after initialization
    assert any("`k`" in m and "cannot be set" in m for m in h.messages())
    assert h.set_real(c, [h.vr["F"]], [1.0]) == h.OK  # an input
    assert h.set_real(c, [h.vr["F"]], [math.nan]) == h.ERROR  # the model refuses a NaN input
    assert h.set_real(c, [h.vr["m"]], [-1.0]) == h.ERROR  # below min, and fixed anyway
    status, (k,) = h.get_real(c, h.vr["k"])
    assert status == h.OK and k == 10.0
    h.lib.fmi2FreeInstance(c)


def test_min_is_enforced_before_initialization(oscillator):
    h = oscillator
    c = h.instantiate()
    assert h.set_real(c, [h.vr["m"]], [0.0]) == h.ERROR
    assert any("`m`" in m and "outside" in m for m in h.messages())
    h.lib.fmi2FreeInstance(c)


def test_every_base_type_gets_and_sets(oscillator):
    h = oscillator
    c = h.instantiate()
    s = ctypes.c_char_p(b"hello, 100% beef")
    assert h.lib.fmi2SetString(c, h.vrs(h.vr["label"]), 1, ctypes.byref(s)) == h.OK
    assert h.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == h.OK
    assert h.lib.fmi2EnterInitializationMode(c) == h.OK
    assert h.lib.fmi2ExitInitializationMode(c) == h.OK
    assert h.lib.fmi2DoStep(c, 0.0, 0.0105, 1) == h.OK
    n = ctypes.c_int(-1)
    assert h.lib.fmi2GetInteger(c, h.vrs(h.vr["steps"]), 1, ctypes.byref(n)) == h.OK
    assert n.value == 11  # ten full internal steps and one shortened
    b = ctypes.c_int(7)
    assert h.lib.fmi2GetBoolean(c, h.vrs(h.vr["at_rest"]), 1, ctypes.byref(b)) == h.OK
    assert b.value == 0
    out = ctypes.c_char_p()
    assert h.lib.fmi2GetString(c, h.vrs(h.vr["label"]), 1, ctypes.byref(out)) == h.OK
    assert out.value == b"hello, 100% beef"
    h.lib.fmi2FreeInstance(c)


def test_fmu_state_pointers_are_checked(oscillator):
    h = oscillator
    c = h.initialized()
    bogus = ctypes.c_void_p(0xDEADBEEF)
    assert h.lib.fmi2SetFMUstate(c, bogus) == h.ERROR
    assert h.lib.fmi2FreeFMUstate(c, ctypes.byref(bogus)) == h.ERROR
    assert any("not created by this instance" in m for m in h.messages())
    h.lib.fmi2FreeInstance(c)


def test_serialized_states_are_checked(oscillator):
    h = oscillator
    c = h.initialized()
    st = ctypes.c_void_p()
    assert h.lib.fmi2GetFMUstate(c, ctypes.byref(st)) == h.OK
    size = ctypes.c_size_t()
    assert h.lib.fmi2SerializedFMUstateSize(c, st, ctypes.byref(size)) == h.OK
    buf = ctypes.create_string_buffer(size.value)
    assert h.lib.fmi2SerializeFMUstate(c, st, buf, size.value) == h.OK
    blob = buf.raw
    new = ctypes.c_void_p()
    assert h.lib.fmi2DeSerializeFMUstate(c, blob, len(blob), ctypes.byref(new)) == h.OK
    for bad, why in [(blob[:-1], "truncated"), (b"x" * len(blob), "magic"), (blob + b"\0", "trailing")]:
        h.clear()
        other = ctypes.c_void_p()
        assert h.lib.fmi2DeSerializeFMUstate(c, bad, len(bad), ctypes.byref(other)) == h.ERROR
        assert any(why in m for m in h.messages()), (why, h.messages())
    h.clear()
    assert h.lib.fmi2SerializeFMUstate(c, st, buf, size.value - 1) == h.ERROR
    assert any("fmi2SerializedFMUstateSize" in m for m in h.messages())
    h.lib.fmi2FreeFMUstate(c, ctypes.byref(st))
    h.lib.fmi2FreeFMUstate(c, ctypes.byref(new))
    assert st.value is None  # freed states are set to NULL
    h.lib.fmi2FreeInstance(c)


def test_debug_logging_honours_categories(oscillator):
    h = oscillator
    c = h.instantiate(logging_on=1)
    assert any("created" in m for m in h.messages())
    h.clear()
    cats = (ctypes.c_char_p * 1)(b"logNoSuchThing")
    assert h.lib.fmi2SetDebugLogging(c, 1, 1, cats) == h.ERROR
    assert any("logNoSuchThing" in m for m in h.messages())
    assert h.lib.fmi2SetDebugLogging(c, 0, 0, None) == h.OK
    h.clear()
    assert h.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == h.OK
    assert h.lib.fmi2EnterInitializationMode(c) == h.OK
    assert h.lib.fmi2ExitInitializationMode(c) == h.OK
    assert h.messages() == []  # debug messages are off
    assert h.lib.fmi2DoStep(c, 1.0, 0.01, 1) == h.ERROR
    assert len(h.messages()) == 1  # errors are not debug messages: still reported
    h.clear()
    cats = (ctypes.c_char_p * 1)(b"logStatusError")
    assert h.lib.fmi2SetDebugLogging(c, 0, 1, cats) == h.OK  # unless switched off by name
    assert h.lib.fmi2DoStep(c, 1.0, 0.01, 1) == h.ERROR
    assert h.messages() == []
    h.lib.fmi2FreeInstance(c)


def test_reset_returns_to_start_values(oscillator):
    h = oscillator
    c = h.initialized()
    assert h.lib.fmi2DoStep(c, 0.0, 0.3, 1) == h.OK
    assert h.lib.fmi2Reset(c) == h.OK
    assert h.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == h.OK
    assert h.lib.fmi2EnterInitializationMode(c) == h.OK
    status, (x, v) = h.get_real(c, h.vr["x"], h.vr["v"])
    assert status == h.OK and (x, v) == (1.0, 0.0)
    h.lib.fmi2FreeInstance(c)


def test_stop_time_is_enforced_and_last_successful_time_reported(oscillator):
    h = oscillator
    c = h.instantiate()
    assert h.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 0.05) == h.OK
    assert h.lib.fmi2EnterInitializationMode(c) == h.OK
    assert h.lib.fmi2ExitInitializationMode(c) == h.OK
    assert h.lib.fmi2DoStep(c, 0.0, 0.05, 1) == h.OK
    assert h.lib.fmi2DoStep(c, 0.05, 0.01, 1) == h.ERROR
    assert any("stopTime" in m for m in h.messages())
    t = ctypes.c_double()
    assert h.lib.fmi2GetRealStatus(c, 2, ctypes.byref(t)) == h.OK
    assert t.value == 0.05
    h.lib.fmi2FreeInstance(c)


def test_unsupported_functions_answer_error_with_a_reason(oscillator):
    h = oscillator
    c = h.initialized()
    h.lib.fmi2GetDirectionalDerivative.argtypes = [ctypes.c_void_p] * 7
    assert h.lib.fmi2GetDirectionalDerivative(c, None, 0, None, 0, None, None) == h.ERROR
    h.lib.fmi2CancelStep.argtypes = [ctypes.c_void_p]
    assert h.lib.fmi2CancelStep(c) == h.ERROR
    assert any("fmi2GetDirectionalDerivative" in m and "not supported" in m for m in h.messages())
    assert any("fmi2CancelStep" in m for m in h.messages())
    h.lib.fmi2FreeInstance(c)
