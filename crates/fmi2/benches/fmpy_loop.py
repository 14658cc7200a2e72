"""Figure (c) of the importer benchmark: fmpy's FMU2Slave over the same FMU and the same communication step as
benches/import_overhead.rs (set all inputs u[1..n], doStep, get all outputs y[1..n]). Prints ns per step.

usage: python fmpy_loop.py [path/to/wide.fmu] [steps]   (BENCH_FMU works too)
fmpy from a venv: python3 -m venv /tmp/fmpyvenv && /tmp/fmpyvenv/bin/pip install fmpy
"""

import os
import shutil
import sys
import time

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..", ".."))
default = os.path.join(os.environ.get("CARGO_TARGET_DIR", os.path.join(root, "target")), "fmu", "wide.fmu")
fmu = sys.argv[1] if len(sys.argv) > 1 else os.environ.get("BENCH_FMU", default)
steps = int(sys.argv[2]) if len(sys.argv) > 2 else 20000

md = read_model_description(fmu)
vrs = {v.name: v.valueReference for v in md.modelVariables}
n = sum(1 for name in vrs if name.startswith("u["))
u_vrs = [vrs[f"u[{i}]"] for i in range(1, n + 1)]
y_vrs = [vrs[f"y[{i}]"] for i in range(1, n + 1)]
unzipdir = extract(fmu)
slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="bench")
slave.instantiate()
slave.setupExperiment(startTime=0.0)
slave.enterInitializationMode()
slave.exitInitializationMode()

u = [float(i) for i in range(n)]
h = 1e-3
k = 0
checksum = 0.0
for timed, count in ((False, max(steps // 10, 1)), (True, steps)):
    start = time.perf_counter_ns()
    for _ in range(count):
        u[0] = float(k)
        slave.setReal(u_vrs, u)
        slave.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        y = slave.getReal(y_vrs)
        checksum += y[0]
        k += 1
    elapsed = time.perf_counter_ns() - start
    if timed:
        print(f"{elapsed / count:.1f} ns/step ({count} steps, n = {n}, checksum {checksum:g})")

slave.terminate()
slave.freeInstance()
shutil.rmtree(unzipdir, ignore_errors=True)
