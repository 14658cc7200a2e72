#!/usr/bin/env bash
# The whole test suite, on a fresh machine: creates .venv with the pinned Python tools, checks the
# formatting, builds and packs the FMUs into target/fmu/, runs the Rust tests of every crate, the lints
# (clippy, warnings are errors), then the Python (fmpy, ctypes, headless chromium) tests.
#
# Two steps run alongside others that leave a core idle: the virtual environment is made while cargo builds
# (pip mostly waits on downloads), and clippy checks the workspace while pytest runs fmpy (single-threaded).
# Their output is shown when they fail.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p target
# the background steps do not outlive a failure of the foreground ones
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT

(
    scripts/venv.sh
    # the replay's tests (tests/python/test_replay.py): the pinned JavaScript (three.js, gltf-validator) and a browser
    (cd tests/browser && npm ci --no-audit --no-fund --silent)
    if ! command -v chromium > /dev/null; then
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium
    fi
) > target/venv.log 2>&1 &
venv=$!

echo "== cargo fmt --check (${SECONDS} s)"
cargo fmt --all --check

# FMUs (and the plant's modal file) are built in the dev profile: cargo test builds the same libraries
# anyway, and the workspace's features are unified (crates/workspace-hack), so each crate is compiled
# once. Tests that pack a missing FMU inherit this too.
export FMU_PROFILE=dev

echo "== build and pack the FMUs (${SECONDS} s)"
cargo run --quiet -p xtask -- pack

wait "$venv" || { cat target/venv.log; echo "== creating .venv or installing the browser test tools failed"; exit 1; }

echo "== cargo test (${SECONDS} s)"
# A test that can skip (a missing test FMU, no pythonfmu, no shared libpython, no AVX2) says why under a bare
# `cargo test`; here everything it needs is installed, so a skip is a failure.
export REQUIRE_ALL=1
export PYTHONFMU="$PWD/.venv/bin/pythonfmu"
cargo test --workspace --quiet

cargo clippy --workspace --all-targets --quiet -- -D warnings > target/clippy.log 2>&1 &
clippy=$!

echo "== pytest, and cargo clippy alongside (${SECONDS} s)"
MASTER_BIN="${CARGO_TARGET_DIR:-$PWD/target}/debug/master" .venv/bin/python -m pytest tests/python -q

wait "$clippy" || { cat target/clippy.log; echo "== clippy found problems"; exit 1; }
echo "== all tests passed (${SECONDS} s)"
