#!/usr/bin/env bash
# Writes docs/first-30-minutes.md: a new user's first half hour, every step a command run here and
# its output pasted as it came, with the time it took. Run from the checkout after scripts/setup.sh:
#
#   bash docs/first-30-minutes.sh > docs/first-30-minutes.md
#
# It builds the wheel, installs it into a new venv in a temp dir (outside the checkout) and works
# there, as someone who just received the wheel would.
set -u
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
W="$(mktemp -d /tmp/mapless-first30.XXXX)"
cd "$W"
START=$(date +%s)

say() { printf '%s\n' "$@"; }
# the temp dir and the checkout as a reader would have them
disp() { sed "s#$W#~/first30#g; s#$REPO#~/mapless#g"; }
# step "what to type (shown)" [lines of output to keep]
step() {
    local cmd="$1" keep="${2:-14}"
    local t0 t1 out rc
    t0=$(date +%s.%N)
    out="$(bash -c "$cmd" 2>&1 | disp)"
    rc=$?
    t1=$(date +%s.%N)
    say '```console' "\$ $(printf '%s' "$cmd" | disp)"
    if [ "$(printf '%s\n' "$out" | wc -l)" -gt "$keep" ]; then
        printf '%s\n' "$out" | head -n "$keep"
        say "… ($(printf '%s\n' "$out" | wc -l) lines in all)"
    else
        printf '%s\n' "$out"
    fi
    say '```'
    case "$cmd" in
        *'echo "exit code'*) say "*$(printf '%.1f' "$(echo "$t1 - $t0" | bc)") s*" ;;
        *) say "*exit code $rc, $(printf '%.1f' "$(echo "$t1 - $t0" | bc)") s*" ;;
    esac
    say ""
}

say "# Your first 30 minutes with mapless"
say ""
say "Every command below was run as written, in a fresh directory outside the checkout, on the"
say "project's two-core machine ($(date -u +%Y-%m-%d)); the output is pasted as it came (long"
say "output cut where marked) and the time each step took is under it. Regenerate this page with"
say "\`bash docs/first-30-minutes.sh > docs/first-30-minutes.md\`."
say ""
say "## 1. Install (2 minutes)"
say ""
say "The wheel is built once from the checkout (\`maturin build\`; one abi3 wheel serves CPython 3.9"
say "and newer) and installed with pip into a new virtual environment. The example scenes and the"
say "default experiment spec are inside it. (The build below reused the checkout's compiled crates;"
say "from scratch \`maturin build --release\` takes about a minute more on two cores.)"
say ""
step "cd $REPO && .venv/bin/maturin build --release --quiet --out $W/dist 2>&1 | tail -1" 3
step "python3 -m venv venv && venv/bin/pip install --quiet dist/mapless-*.whl && venv/bin/mapless --version" 3
export PATH="$W/venv/bin:$PATH"
say "From here on \`mapless\` is \`venv/bin/mapless\`."
say ""
say "## 2. The demo and the commands (2 minutes)"
say ""
say "\`mapless demo\` runs two baselines (Bug2 and greedy) on each example scene and draws every run."
say ""
step "mapless demo --out demo" 6
step "mapless --help" 40
say "## 3. A scene and a run (3 minutes)"
say ""
say "Scene families are the paper's problems with a size n, the distance from start to target. A"
say "room scene of n = 32 (a room [0, 64]², start at a corner, target in the middle):"
say ""
step "mapless gen rects-room --n 32 --seed 1 -o room.json"
say "Oriented-Room-Find (§3) walks to the target; the line says what happened, the distance walked,"
say "d(S) (the exact shortest path) and their ratio:"
say ""
step "mapless run room.json --strategy room-find -o run.json; echo \"exit code \$?\""
say "Parameters go with \`-p NAME=VALUE\`. A run that does not reach its target exits with 1, bad"
say "input with 2 (one line naming the place):"
say ""
step "mapless run room.json --strategy greedy -p max_hits=3 -o short.json; echo \"exit code \$?\""
step "mapless run room.json --strategy room-find -p no_such=1; echo \"exit code \$?\""
say "## 4. Look at it (5 minutes)"
say ""
say "A picture (orange outlines: obstacles the strategy learned of; arrows: the direction walked;"
say "dotted green: a shortest path):"
say ""
step "mapless plot room.json run.json --optimum -o run.png"
say "A replay: the trace grows in time order and obstacles appear when the robot learns of them"
say "(\`.mp4\` works too when ffmpeg is installed):"
say ""
step "mapless animate run.json --scene room.json -o run.gif && python3 -c \"import os; print(os.path.getsize('run.gif'), 'bytes')\""
say "An interactive page: open \`run.html\` in any browser (no server, no network). Play/pause, drag"
say "the step slider to see what was known at each step, zoom with the wheel, pan by dragging,"
say "tick *fog of war* to hide what was not known yet:"
say ""
step "mapless view run.json --scene room.json -o run.html && ls -l run.html"
say "## 5. Compare two strategies in a report (5 minutes)"
say ""
say "An experiment is a small TOML file: strategies × families × n × seeds. Every run goes into a"
say "SQLite store; the report fits ratio ~ n^e for each strategy and draws the worst run of each."
say ""
cat > compare.toml <<'TOML'
name = "room-find vs bug2"
sensors = ["tactile"]
seeds = 3

[[strategies]]
name = "room-find"

[[strategies]]
name = "bug2"

[[families]]
name = "rects-room"
n = [16, 32, 64, 128, 256]
TOML
step "cat compare.toml" 20
step "mapless bench compare.toml --db compare.sqlite --jobs 2 --report compare.html" 20
say "\`compare.html\` is one page: fitted exponents, tables (click a column to sort it, type in the box"
say "above a table to filter it), ratio against n with the theorem's curve, box plots, and the"
say "worst run of each strategy drawn on the part of the scene it walked, each linked to its replay"
say "in \`compare-runs.html\`. Every run of the store, with filters by family, strategy and n:"
say ""
step "ls -l compare.html compare-runs.html && mapless view compare.sqlite -o runs.html && ls -l runs.html"
say "## 6. From Python (5 minutes)"
say ""
say "The same in a notebook: [tutorial.ipynb](tutorial.ipynb) (executed in CI). In short:"
say ""
cat > first.py <<'PY'
import mapless
from mapless import resources

scene = resources.example_scene("room")
r = mapless.run(scene, "bug2")
print(r.summary())
grid = [[False] * 8 for _ in range(5)]
for row in range(1, 5):
    grid[row][4] = True                      # a wall, open at the top row (row 0 is drawn at the top)
g = mapless.Scene.from_grid(grid, start=(1, 1), target=(7, 1))
print(mapless.run(g, "bug2").summary())
PY
step "cat first.py && python first.py" 30
END=$(date +%s)
say "All of the above took $((END - START)) s of machine time; reading the pictures and pages is the rest of"
say "the half hour."
rm -rf "$W"
