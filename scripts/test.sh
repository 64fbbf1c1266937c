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

# The viewer's browser test needs Debian's chromium (driven by Playwright with that executable;
# never `playwright install`). Install it when missing and we may; under CI the test fails
# without it (tests/python/test_viewer_browser.py), elsewhere it skips with a loud message.
if ! command -v chromium >/dev/null 2>&1; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        echo "test: installing chromium (apt-get) for the viewer's browser test"
        { apt-get install -y -q chromium >/dev/null 2>&1 \
          || { apt-get update -q >/dev/null 2>&1 && apt-get install -y -q chromium >/dev/null 2>&1; }; } \
          || echo "test: could not install chromium; the browser test will fail under CI" >&2
    else
        echo "test: chromium missing and not root: the viewer's browser test will not run" >&2
    fi
fi

# Run both suites even if the first fails, so one run shows every failure; fail at the end.
status=0
echo "test: cargo test (Rust)"
# The binding crate is a cdylib that links against the interpreter only when Python loads it,
# so it has no Rust test binary; the Python tests below exercise it.
cargo test --workspace --release --exclude mapless-py --no-fail-fast || status=1

echo "test: pytest (Python)"
"$REPO/.venv/bin/python" -m pytest tests/python -q || status=1

echo "test: wheel (abi3) installed into a fresh venv outside the checkout"
# maturin build makes the wheel; a new venv gets only it and pytest; `mapless demo` and
# tests/wheel run there, in a temp dir, so nothing from the checkout can be imported.
WHEEL_TMP="$(mktemp -d)"
trap 'rm -rf "$WHEEL_TMP"' EXIT
if "$REPO/.venv/bin/maturin" build --release --quiet --out "$WHEEL_TMP/dist" >"$WHEEL_TMP/build.log" 2>&1; then
    WHEEL="$(ls "$WHEEL_TMP"/dist/mapless-*-abi3-*.whl 2>/dev/null | head -1)"
    if [ -z "$WHEEL" ]; then
        echo "test: FAILED: maturin built no abi3 wheel: $(ls "$WHEEL_TMP/dist")" >&2
        status=1
    else
        echo "test: built $(basename "$WHEEL")"
        "${PYTHON:-python3}" -m venv "$WHEEL_TMP/venv"
        cp "$REPO/tests/wheel/test_installed.py" "$WHEEL_TMP/"
        if "$WHEEL_TMP/venv/bin/python" -m pip install --quiet "$WHEEL" "pytest>=7" \
            && (cd "$WHEEL_TMP" && env -u PYTHONPATH MPLBACKEND=Agg "$WHEEL_TMP/venv/bin/mapless" demo --out "$WHEEL_TMP/demo" >"$WHEEL_TMP/demo.log" \
                && tail -1 "$WHEEL_TMP/demo.log" \
                && env -u PYTHONPATH MAPLESS_CHECKOUT="$REPO" MPLBACKEND=Agg "$WHEEL_TMP/venv/bin/python" -m pytest -q -p no:cacheprovider \
                       --rootdir "$WHEEL_TMP" "$WHEEL_TMP/test_installed.py"); then
            echo "test: wheel ok"
        else
            tail -20 "$WHEEL_TMP/demo.log" >&2 || true
            echo "test: FAILED: the installed wheel (see above)" >&2
            status=1
        fi
    fi
else
    cat "$WHEEL_TMP/build.log" >&2
    echo "test: FAILED: maturin build" >&2
    status=1
fi

if [ "$status" -ne 0 ]; then
    echo "test: FAILED (see above)" >&2
fi
exit "$status"
