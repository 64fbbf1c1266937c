#!/usr/bin/env bash
# The long 3-D property run (issue 12): tests/property3.rs with 500 scenes per case (4,500 scenes)
# instead of CI's 56 (504). Prints the counts and any failure. ~10 min on 2 cores.
# Every scene is held to the 3-D optimum's optimum_lower (PROPERTY3_OPTIMUM=all; CI: n ≤ 13 only).
set -euo pipefail
cd "$(dirname "$0")/.."
PROPERTY3_SCENES="${PROPERTY3_SCENES:-500}" PROPERTY3_OPTIMUM="${PROPERTY3_OPTIMUM:-all}" nice cargo test -p mapless-core --release --test property3 -- --nocapture
