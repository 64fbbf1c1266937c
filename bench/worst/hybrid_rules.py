"""hybrid-wall's hand-over rules side by side (issue 17, session 6): the mean ratio R(S)/d(S)
of greedy, wall-sweep and hybrid-wall under each `handover` rule, tactile, on the families'
scenes at seeds 0 .. SEEDS-1.

    nice .venv/bin/python bench/worst/hybrid_rules.py lopsided,staircase,rects-wall 64,256,1024 2

The numbers are quoted in strategies/hybrid_wall.rs (why `resume` is the default) and in
docs/status.md (session 6).
"""
import json
import sys

from mapless import _core

RULES = [("greedy", "greedy", {}), ("sweep", "wall-sweep", {}), ("resume", "hybrid-wall", {}),
         ("back", "hybrid-wall", {"handover": "back"}), ("here", "hybrid-wall", {"handover": "here"}),
         ("wide", "hybrid-wall", {"handover": "wide"})]


def main(argv):
    fams = argv[1].split(",") if len(argv) > 1 else ["lopsided", "staircase", "rects-wall"]
    ns = [float(x) for x in argv[2].split(",")] if len(argv) > 2 else [64.0, 256.0, 1024.0]
    seeds = range(int(argv[3]) if len(argv) > 3 else 2)
    for fam in fams:
        for n in ns:
            acc = {}
            for seed in seeds:
                sj = json.dumps(_core.generate(fam, n, seed, "{}"))
                for lab, strat, p in RULES:
                    r = _core.run(sj, strat, "tactile", json.dumps(p), 0, None, None, True)
                    acc.setdefault(lab, []).append(r["ratio"] if r["reached"] else float("nan"))
            print(fam, int(n), "  ".join(f"{k} {sum(v) / len(v):.2f}" for k, v in acc.items()), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
