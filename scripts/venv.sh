#!/usr/bin/env bash
# Creates or reuses the project's .venv with the pinned Python tools of tests/python/requirements.txt (fmpy,
# pytest, the study tool of studies/). Run from the repository root; scripts/test.sh and scripts/study both use it.
# pip runs only when a requirements file changed since the last install (a stamp in .venv records their hash).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
stamp=$(cat tests/python/requirements.txt studies/pyproject.toml | sha256sum | cut -d' ' -f1)
if [ "$(cat .venv/requirements.stamp 2>/dev/null)" != "$stamp" ]; then
    .venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt
    echo "$stamp" > .venv/requirements.stamp
fi
