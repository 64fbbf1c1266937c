#!/usr/bin/env bash
# The larger lattice fuzzer (issue 9): bench/fuzz/run.sh COUNT [SEED]
# COUNT lattice and half-lattice scenes from SEED on (wall, room and point scenes in turn), each
# in both touching modes and both sensors; see crates/mapless-core/examples/fuzz_lattice.rs.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
exec cargo run -q --release -p mapless-core --example fuzz_lattice -- "${1:-10000}" "${2:-0}"
