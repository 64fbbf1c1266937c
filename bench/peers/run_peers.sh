#!/usr/bin/env bash
# Peer comparison for the exact optimum: mapless vs extremitypathfinder and pyvisgraph on
# the same seeded random-rectangle scenes (25% coverage).
#
#   bash bench/peers/run_peers.sh [N ...]          # default: 100 400 1000 10000 100000
#   bash bench/peers/run_peers.sh --degenerate     # the degenerate scenes of bench/peers/degenerate/
#
# Env: SEEDS (scenes per N, default 3), TIMEOUT (seconds per peer run, default 120),
#      PEER_MAX_N (largest N given to the peers, default 1000: above it they time out).
# The peers live in their own venv, bench/.venv-peers (gitignored), never in the project.
# Output: bench/out/peers/ (scenes, per-run JSON) and bench/out/peers/peers.md (the table).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="$root/bench/out/peers"
venv="$root/bench/.venv-peers"
degenerate=0
if [ "${1:-}" = "--degenerate" ]; then degenerate=1; shift; fi
ns=("$@")
[ ${#ns[@]} -eq 0 ] && ns=(100 400 1000 10000 100000)
timeout_s="${TIMEOUT:-120}"
peer_max="${PEER_MAX_N:-1000}"
export SEEDS="${SEEDS:-3}"

if [ ! -x "$venv/bin/python" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --upgrade pip
  "$venv/bin/pip" install --quiet "extremitypathfinder[numba]" pyvisgraph tqdm
fi
"$venv/bin/python" -c "import tqdm" 2>/dev/null || "$venv/bin/pip" install --quiet tqdm  # pyvisgraph imports it without declaring it
"$venv/bin/pip" list 2>/dev/null | grep -iE "^(extremitypathfinder|pyvisgraph|numba) " || true

mkdir -p "$out"
(cd "$root" && cargo build --release -q -p mapless-core --example dump_scenes --example optimum_time)
if [ "$degenerate" = 1 ]; then
  "$venv/bin/python" "$here/degenerate.py" | tee "$out/degenerate.md"
  exit 0
fi
"$root/target/release/examples/dump_scenes" "$out" "${ns[@]}" > "$out/scenes.txt"

while read -r scene; do
  base="${scene%.json}"
  n="$(basename "$base" | sed -E 's/rects-([0-9]+)-.*/\1/')"
  "$root/target/release/examples/optimum_time" "$scene" > "$base.mapless.json"
  if [ "$n" -le "$peer_max" ]; then
    for peer in extremitypathfinder pyvisgraph; do
      # An empty file means the run was killed by the timeout.
      timeout "$timeout_s" "$venv/bin/python" "$here/peer_one.py" "$peer" "$scene" > "$base.$peer.json" 2> "$base.$peer.err" || true
    done
  fi
  echo "done $(basename "$base")" >&2
done < "$out/scenes.txt"

"$venv/bin/python" "$here/compare.py" "$out" | tee "$out/peers.md"
