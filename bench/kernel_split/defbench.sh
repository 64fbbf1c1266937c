#!/usr/bin/env bash
# The default experiment with main's build and the kernel branch's build, alternating; same Python.
set -u
OLD=${OLD:-/tmp/kernel-main}
NEW=${NEW:-$(cd "$(dirname "$0")/../.." && pwd)}
mkdir -p /tmp/kcmp
for rep in 1 2; do
  for v in main new; do
    if [ $v = main ]; then R=$OLD; else R=$NEW; fi
    DB=/tmp/kcmp/def.$v.$rep.sqlite; rm -f $DB
    ( cd $R && /usr/bin/time -f "$v rep $rep: %e s wall, %U s user, %S s sys" .venv/bin/mapless bench --default --db $DB --no-progress > /tmp/kcmp/def.$v.$rep.log 2>&1 ; tail -1 /tmp/kcmp/def.$v.$rep.log >> /tmp/kcmp/def.times )
  done
done
echo done >> /tmp/kcmp/def.times
