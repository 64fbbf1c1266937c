#!/usr/bin/env bash
# Build everything into the project's virtual environment at .venv/ (idempotent, incremental).
#
#   bash scripts/setup.sh        # then .venv/bin/mapless, .venv/bin/python -c 'import mapless'
#
# Needs only python3 (>= 3.9) with venv + pip, and cargo. Installs maturin, the package (editable,
# the native module built in release mode) and its test extras from PyPI.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$REPO"
PYTHON="${PYTHON:-python3}"
VENV="$REPO/.venv"

if [ ! -x "$VENV/bin/python" ]; then
    echo "setup: creating $VENV"
    "$PYTHON" -m venv "$VENV"
fi
export VIRTUAL_ENV="$VENV"
export PATH="$VENV/bin:$PATH"
# Only the package manager; nothing outside the venv is touched.
if ! "$VENV/bin/python" -c 'import maturin' 2>/dev/null; then
    "$VENV/bin/python" -m pip install --quiet --upgrade pip
    "$VENV/bin/python" -m pip install --quiet "maturin>=1.5,<2"
fi
echo "setup: building the native module and installing mapless[test] into .venv"
# maturin develop: editable install (python/ on the path, _core built in release mode into
# python/mapless/), plus the runtime and test dependencies from pyproject.toml.
"$VENV/bin/maturin" develop --release --extras test
"$VENV/bin/python" -c 'import mapless, sys; print("setup: mapless", mapless.__version__, "in", sys.prefix)'
test -x "$VENV/bin/mapless"
