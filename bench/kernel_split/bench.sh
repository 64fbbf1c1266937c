#!/usr/bin/env bash
# Old (OLD: a release build of ebd5f6a, e.g. /tmp/kernel-old) and new (NEW: this tree) benchmark
# binaries, alternating, same inputs; build both first (cargo bench --no-run; cargo build --release --examples).
# Summarize with bench/kernel_split/summarize.py OUT.
set -u
R=${REPS:-5}
OLD=${OLD:-/tmp/kernel-old}
NEW=${NEW:-$(cd "$(dirname "$0")/../.." && pwd)}
OUT=${OUT:-/tmp/kcmp/bench}
mkdir -p $OUT
for rep in $(seq 1 $R); do
  for v in old new; do
    if [ $v = old ]; then T=$OLD/target/release; else T=$NEW/target/release; fi
    W=$(ls $T/deps/world-* | grep -v '\.d$' | head -1)
    O=$(ls $T/deps/optimum-* | grep -v '\.d$' | head -1)
    $W >> $OUT/world.$v.txt
    $O 10000 100000 >> $OUT/optimum.$v.txt
    for args in "room-comb 512 1 room-find vision recursive" "room-comb 512 1 room-find vision nonrecursive" "room-comb 512 1 bug2 vision"; do
      /usr/bin/time -f "cpu %U %S" $T/examples/vis_time $args >> $OUT/vis.$v.txt 2>&1
    done
    /usr/bin/time -f "cpu %U %S" $T/examples/time_run 10000 bug2 vision >> $OUT/vis.$v.txt 2>&1
    /usr/bin/time -f "cpu %U %S" $T/examples/time_run 10000 greedy vision >> $OUT/vis.$v.txt 2>&1
  done
done
echo done
