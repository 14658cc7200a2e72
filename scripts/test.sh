#!/usr/bin/env bash
# The whole test suite, on a fresh machine: creates .venv with the pinned Python tools, builds and packs
# the FMUs into target/fmu/, runs the Rust tests of every crate, then the Python (fmpy, ctypes) tests.
set -euo pipefail
cd "$(dirname "$0")/.."

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt

echo "== build and pack the FMUs (dev profile: the libraries cargo test builds anyway)"
FMU_PROFILE=dev cargo run --quiet -p xtask -- pack

echo "== cargo test"
# The importer tests skip when a test FMU is missing (for a bare `cargo test`); here it was just packed, so a missing one is a failure.
export FMI2_REQUIRE_TEST_FMUS=1
cargo test --workspace --quiet

echo "== pytest"
.venv/bin/python -m pytest tests/python -q
