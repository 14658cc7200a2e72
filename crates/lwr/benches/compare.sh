#!/usr/bin/env bash
# Side-by-side timing of this crate and Pinocchio (C++) on the same machine.
#   bash crates/lwr/benches/compare.sh [ROUNDS]
# Needs /tmp/pinvenv (python3 -m venv /tmp/pinvenv && /tmp/pinvenv/bin/pip install pin numpy),
# g++ and Eigen 3 headers (libeigen3-dev); valgrind for the instruction counts (optional).
# Both timing programs use the same method (64 seeded inputs cycled, best of 300 x 4000 calls);
# they are run alternately ROUNDS times and the best of each is kept, so that a busy machine
# penalises both alike. Instruction counts (valgrind, per call) do not depend on the load at all.
set -euo pipefail
ROUNDS=${1:-3}
HERE=$(cd "$(dirname "$0")" && pwd)
ROOT=$(cd "$HERE/../../.." && pwd)
OUT=${OUT:-/tmp/lwr-compare}
mkdir -p "$OUT"
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-/work/target-lwr}
(cd "$ROOT" && cargo build --release -q -p lwr --example timing)
RUST="$CARGO_TARGET_DIR/release/examples/timing"
CPP=$(/tmp/pinvenv/bin/python "$HERE/pinocchio_bench.py" --build-cpp "$OUT" | tail -1)
for r in $(seq "$ROUNDS"); do
  "$RUST" > "$OUT/rust_$r.json"
  "$CPP" > "$OUT/cpp_$r.json" 2>/dev/null
done
ICOUNT=""
if command -v valgrind > /dev/null; then
  ICOUNT=1
  for algo in fk fk_jacobian jdot_qd crba rnea nle gravity aba empty; do
    for n in 1000 2000; do
      valgrind --tool=callgrind --callgrind-out-file=/dev/null "$RUST" $algo $n 2>&1 | sed -n 's/.*Collected : //p' > "$OUT/ir_rust_${algo}_$n"
      valgrind --tool=callgrind --callgrind-out-file=/dev/null "$CPP" $algo $n 2>&1 | sed -n 's/.*Collected : //p' > "$OUT/ir_cpp_${algo}_$n"
    done
  done
fi
python3 - "$OUT" "$ROUNDS" "$ICOUNT" <<'PY'
import json, sys, os
out, rounds, icount = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def best(prefix):
    b = {}
    for r in range(1, rounds + 1):
        for k, v in json.load(open(f"{out}/{prefix}_{r}.json")).items():
            b[k] = min(b.get(k, float("inf")), v)
    return b
rs, cs = best("rust"), best("cpp")
def ir(who, algo):
    a = int(open(f"{out}/ir_{who}_{algo}_1000").read()); b = int(open(f"{out}/ir_{who}_{algo}_2000").read())
    return (b - a) / 1000.0
rows = [("fk", "fk"), ("fk_jacobian", "fk_jacobian"), ("jdot_qd", "jdot_qd"), ("crba", "crba"),
        ("rnea", "rnea"), ("nle", "nle"), ("gravity", "gravity"), ("aba", "aba")]
hdr = "| algorithm | lwr (ns) | Pinocchio C++ (ns) | ratio lwr/pin |"
if icount: hdr += " lwr instr. | Pinocchio instr. | ratio |"
print(hdr); print("|" + "---|" * hdr.count("|")[:-1] if False else "|---|---|---|---|" + ("---|---|---|" if icount else ""))
for key, ckey in rows:
    line = f"| {key} | {rs[key]:.0f} | {cs[ckey]:.0f} | {rs[key] / cs[ckey]:.2f} |"
    if icount:
        a, b = ir("rust", key) - ir("rust", "empty"), ir("cpp", ckey) - ir("cpp", "empty")
        line += f" {a:.0f} | {b:.0f} | {a / b:.2f} |"
    print(line)
for extra in ("fd_cholesky", "update_all"):
    print(f"| {extra} (lwr only) | {rs[extra]:.0f} | | |" + (" | | |" if icount else ""))
PY
