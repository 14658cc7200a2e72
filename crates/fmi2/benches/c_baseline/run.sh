#!/usr/bin/env bash
# Baseline figure (b) of the importer benchmark: a raw C dlopen loop over the same FMU and the same step as
# benches/import_overhead.rs. Usage: run.sh [path/to/wide.fmu] [steps]; BENCH_FMU works too.
# The FMU's inputs u[1..n] and outputs y[1..n] must have consecutive value references.
#
# `run.sh --pack-c` instead builds the minimal C FMU wide_fmu.c and packs it as <target>/fmu/wide_c.fmu,
# which the criterion bench and fmpy_loop.py also pick up: over it the loop measures the FMI layer alone.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../../../.." && pwd)"
target="${CARGO_TARGET_DIR:-$root/target}"
if [ "${1:-}" = "--pack-c" ]; then
    work="$(mktemp -d)"
    trap 'rm -rf "$work"' EXIT
    mkdir -p "$work/binaries/linux64" "$target/fmu"
    gcc -O2 -Wall -Wextra -Wno-unused-parameter -shared -fPIC -fvisibility=hidden -o "$work/binaries/linux64/wide_c.so" "$here/wide_fmu.c"
    python3 - "$work" "$target/fmu/wide_c.fmu" <<'PY'
import os, sys, zipfile
work, out = sys.argv[1], sys.argv[2]
n = 300
v = ['<fmiModelDescription fmiVersion="2.0" modelName="wide_c" guid="{wide-c-benchmark}" '
     'generationTool="crates/fmi2/benches/c_baseline/run.sh">',
     '  <CoSimulation modelIdentifier="wide_c" canHandleVariableCommunicationStepSize="true"/>',
     '  <ModelVariables>']
v += [f'    <ScalarVariable name="u[{i}]" valueReference="{i}" causality="input"><Real start="0"/></ScalarVariable>' for i in range(1, n + 1)]
v += [f'    <ScalarVariable name="y[{i}]" valueReference="{n + i}" causality="output"><Real/></ScalarVariable>' for i in range(1, n + 1)]
v += ['  </ModelVariables>', '  <ModelStructure><Outputs>']
v += [f'    <Unknown index="{n + i}"/>' for i in range(1, n + 1)]
v += ['  </Outputs></ModelStructure>', '</fmiModelDescription>']
with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
    z.writestr("modelDescription.xml", "\n".join(v) + "\n")
    z.write(os.path.join(work, "binaries/linux64/wide_c.so"), "binaries/linux64/wide_c.so")
print("packed", out)
PY
    exit 0
fi
fmu="${1:-${BENCH_FMU:-$target/fmu/wide.fmu}}"
steps="${2:-200000}"
[ -f "$fmu" ] || { echo "no FMU at $fmu (cargo run -p xtask -- pack wide)" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
gcc -O2 -Wall -Wextra -o "$work/loop" "$here/loop.c" -ldl
# Unpack and read the GUID, identifier and value references with Python's standard library only.
read -r so guid u0 y0 n < <(python3 - "$fmu" "$work/fmu" <<'PY'
import sys, zipfile, xml.etree.ElementTree as ET
fmu, out = sys.argv[1], sys.argv[2]
zipfile.ZipFile(fmu).extractall(out)
root = ET.parse(out + "/modelDescription.xml").getroot()
ident = root.find("CoSimulation").get("modelIdentifier")
vrs = {v.get("name"): int(v.get("valueReference")) for v in root.iter("ScalarVariable")}
n = sum(1 for k in vrs if k.startswith("u["))
print(f"{out}/binaries/linux64/{ident}.so", root.get("guid"), vrs["u[1]"], vrs["y[1]"], n)
PY
)
mkdir -p "$work/fmu/resources"
"$work/loop" "$so" "$guid" "file://$work/fmu/resources" "$u0" "$y0" "$n" "$steps"
