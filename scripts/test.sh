#!/usr/bin/env bash
# Build everything and run every test, Rust and Python. Exit non-zero on any failure.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$REPO"

# Test maps (MovingAI / Anya) live in shared/ beside the repo; a clone elsewhere uses /work/shared.
if [ -z "${MAPLESS_MAPS:-}" ]; then
    if [ -d "$REPO/../shared/maps" ]; then
        export MAPLESS_MAPS="$(cd "$REPO/../shared/maps" && pwd)"
    elif [ -d /work/shared/maps ]; then
        export MAPLESS_MAPS=/work/shared/maps
    fi
fi
echo "test: MAPLESS_MAPS=${MAPLESS_MAPS:-<unset>}"

bash "$REPO/scripts/setup.sh"

# Run both suites even if the first fails, so one run shows every failure; fail at the end.
status=0
echo "test: cargo test (Rust)"
# The binding crate is a cdylib that links against the interpreter only when Python loads it,
# so it has no Rust test binary; the Python tests below exercise it.
cargo test --workspace --release --exclude mapless-py --no-fail-fast || status=1

echo "test: pytest (Python)"
"$REPO/.venv/bin/python" -m pytest tests/python -q || status=1

if [ "$status" -ne 0 ]; then
    echo "test: FAILED (see above)" >&2
fi
exit "$status"
