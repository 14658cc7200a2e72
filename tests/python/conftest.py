"""Shared fixtures: paths of the packed FMUs (target/fmu/, or the folder the environment variable FMU_DIR
names), the master binary, and a ctypes harness that calls an FMU's C ABI directly with a real variadic
logger (compiled from c/capture_logger.c) so tests can check every status and message."""
import csv
import ctypes
import json
import os
import pathlib
import subprocess
import tempfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FMU_DIR = pathlib.Path(os.environ.get("FMU_DIR") or ROOT / "target" / "fmu")


# fmpy formats an FMU's log messages in a native proxy (fmpy/logging/logging.c) that keeps one Python logger for
# the whole process, the one of the last callbacks it wrapped: a `simulate_fmu(..., logger=...)` leaves it pointing
# at that call's callback, freed after the call, and the next FMU that logs through fmpy's default callbacks then
# crashes the process (a segmentation fault in fmi2DoStep: seen with test_plant_meat_file.py's logger before
# test_ssp_interop.py). Before each test the proxy is pointed back at a logger that lives as long as the session.
_FMPY_LOGGER = {}


@pytest.fixture(autouse=True)
def _fmpy_log_proxy_points_at_a_live_logger():
    try:
        from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, printLogMessage
        from fmpy.logging import addLoggerProxy
    except ImportError:  # a test environment without fmpy has no proxy to mend
        yield
        return
    if not _FMPY_LOGGER:
        _FMPY_LOGGER["logger"] = fmi2CallbackLoggerTYPE(printLogMessage)
        _FMPY_LOGGER["callbacks"] = fmi2CallbackFunctions()
    # the proxy takes a struct's logger only if it is not the proxy itself, and puts itself in its place
    _FMPY_LOGGER["callbacks"].logger = _FMPY_LOGGER["logger"]
    addLoggerProxy(ctypes.byref(_FMPY_LOGGER["callbacks"]))
    yield


def fmu_path(name):
    path = FMU_DIR / f"{name}.fmu"
    if not path.exists():
        pytest.fail(f"{path} is missing: run `cargo run -p xtask -- pack` (scripts/test.sh does)")
    return str(path)


@pytest.fixture(scope="session")
def master_bin():
    """The master binary: `$MASTER_BIN` (scripts/test.sh sets it to the one `cargo test` built, so pytest need not
    wait for cargo's lock while clippy runs), else built (dev profile) if needed; cargo tells where it put it."""
    if os.environ.get("MASTER_BIN"):
        return os.environ["MASTER_BIN"]
    out = subprocess.run(["cargo", "build", "-q", "-p", "master", "--bin", "master", "--message-format=json"],
                         cwd=ROOT, check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg.get("executable") and msg["target"]["name"] == "master":
            return msg["executable"]
    pytest.fail("cargo did not report the master executable")


def run_master(master_bin, *args, ok=True):
    env = dict(os.environ, CI="true")
    p = subprocess.run([master_bin, "run", "--quiet", *map(str, args)], capture_output=True, text=True, env=env)
    if ok:
        assert p.returncode == 0, p.stdout + p.stderr
    return p


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    return {name: [float(r[i]) for r in rows[1:]] for i, name in enumerate(header)}


@pytest.fixture(scope="session")
def oscillator_fmu():
    return fmu_path("oscillator")


@pytest.fixture(scope="session")
def wide_fmu():
    return fmu_path("wide")


class Callbacks(ctypes.Structure):
    _fields_ = [
        ("logger", ctypes.c_void_p),
        ("allocateMemory", ctypes.c_void_p),
        ("freeMemory", ctypes.c_void_p),
        ("stepFinished", ctypes.c_void_p),
        ("componentEnvironment", ctypes.c_void_p),
    ]


class Harness:
    """The FMU's shared library, loaded with ctypes, plus the capturing logger."""

    OK, WARNING, DISCARD, ERROR, FATAL = 0, 1, 2, 3, 4

    def __init__(self, lib, logger, guid, resources_uri):
        self.lib = lib
        self.log = logger
        self.guid = guid.encode()
        self.resources_uri = resources_uri.encode()
        self.callbacks = Callbacks()
        self.callbacks.logger = ctypes.cast(logger.capture_logger, ctypes.c_void_p)
        self.log.capture_message.restype = ctypes.c_char_p
        self.log.capture_category.restype = ctypes.c_char_p
        lib.fmi2Instantiate.restype = ctypes.c_void_p
        lib.fmi2Instantiate.argtypes = [ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p,
                                        ctypes.POINTER(Callbacks), ctypes.c_int, ctypes.c_int]
        lib.fmi2FreeInstance.argtypes = [ctypes.c_void_p]
        lib.fmi2FreeInstance.restype = None
        for name in ["fmi2EnterInitializationMode", "fmi2ExitInitializationMode", "fmi2Terminate", "fmi2Reset"]:
            getattr(lib, name).argtypes = [ctypes.c_void_p]
        lib.fmi2SetupExperiment.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_double,
                                            ctypes.c_int, ctypes.c_double]
        lib.fmi2DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_int]
        for t, c in [("Real", ctypes.c_double), ("Integer", ctypes.c_int), ("Boolean", ctypes.c_int),
                     ("String", ctypes.c_char_p)]:
            getattr(lib, f"fmi2Get{t}").argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
            getattr(lib, f"fmi2Set{t}").argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p]
        lib.fmi2GetFMUstate.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p)]
        lib.fmi2SetFMUstate.argtypes = [ctypes.c_void_p, ctypes.c_void_p]
        lib.fmi2FreeFMUstate.argtypes = [ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p)]
        lib.fmi2SerializedFMUstateSize.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.POINTER(ctypes.c_size_t)]
        lib.fmi2SerializeFMUstate.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t]
        lib.fmi2DeSerializeFMUstate.argtypes = [ctypes.c_void_p, ctypes.c_char_p, ctypes.c_size_t,
                                                ctypes.POINTER(ctypes.c_void_p)]
        lib.fmi2SetDebugLogging.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_size_t, ctypes.c_void_p]
        lib.fmi2GetRealStatus.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.POINTER(ctypes.c_double)]

    def messages(self):
        n = min(self.log.capture_count(), 256)
        return [self.log.capture_message(i).decode() for i in range(n)]

    def clear(self):
        self.log.capture_clear()

    def instantiate(self, name=b"test", fmu_type=1, guid=None, resources=None, logging_on=0, callbacks=True):
        cb = ctypes.byref(self.callbacks) if callbacks else None
        c = self.lib.fmi2Instantiate(name, fmu_type, self.guid if guid is None else guid,
                                     self.resources_uri if resources is None else resources, cb, 0, logging_on)
        return c

    def initialized(self, **kw):
        c = self.instantiate(**kw)
        assert c
        assert self.lib.fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0) == self.OK
        assert self.lib.fmi2EnterInitializationMode(c) == self.OK
        assert self.lib.fmi2ExitInitializationMode(c) == self.OK
        return c

    @staticmethod
    def vrs(*refs):
        return (ctypes.c_uint * len(refs))(*refs)

    def get_real(self, c, *refs):
        out = (ctypes.c_double * len(refs))()
        status = self.lib.fmi2GetReal(c, self.vrs(*refs), len(refs), out)
        return status, list(out)

    def set_real(self, c, refs, values):
        vals = (ctypes.c_double * len(values))(*values)
        return self.lib.fmi2SetReal(c, self.vrs(*refs), len(refs), vals)


@pytest.fixture(scope="session")
def capture_logger_lib(tmp_path_factory):
    src = pathlib.Path(__file__).parent / "c" / "capture_logger.c"
    out = tmp_path_factory.mktemp("logger") / "libcapture.so"
    subprocess.run(["cc", "-O2", "-shared", "-fPIC", "-o", str(out), str(src)], check=True)
    return ctypes.CDLL(str(out))


def load_harness(fmu, logger_lib):
    from fmpy import extract, read_model_description

    md = read_model_description(fmu)
    unzipdir = extract(fmu)
    identifier = md.coSimulation.modelIdentifier
    lib = ctypes.CDLL(os.path.join(unzipdir, "binaries", "linux64", identifier + ".so"))
    uri = pathlib.Path(unzipdir, "resources").as_uri()
    return Harness(lib, logger_lib, md.guid, uri), md


@pytest.fixture()
def oscillator(oscillator_fmu, capture_logger_lib):
    h, md = load_harness(oscillator_fmu, capture_logger_lib)
    h.clear()
    h.vr = {v.name: v.valueReference for v in md.modelVariables}
    return h
