"""Collect mapless and peer results into a Markdown table.

    python compare.py OUTDIR

Reads OUTDIR/*.mapless.json and OUTDIR/*.<peer>.json (written by run_peers.sh). A peer's
path is *wrong* if it does not start at the start and end at the target, or if a leg
enters the interior of an obstacle rectangle (exact test in rationals: scene coordinates
are multiples of 1/64). Agreement: |peer - mapless| <= 1e-6 * max(1, mapless).
"""
import glob
import json
import os
import re
import sys
from fractions import Fraction as F

PEERS = ["extremitypathfinder", "pyvisgraph"]


def leg_enters_rect(a, b, r):
    """Does the closed segment a-b meet the open rectangle r = (x0, y0, x1, y1)? Exact."""
    (ax, ay), (bx, by) = a, b
    x0, y0, x1, y1 = r
    t0, t1 = F(0), F(1)
    for p, d, lo, hi in ((ax, bx - ax, x0, x1), (ay, by - ay, y0, y1)):
        if d == 0:
            if not (lo < p < hi):
                return False
        else:
            u, v = (lo - p) / d, (hi - p) / d
            if u > v:
                u, v = v, u
            t0, t1 = max(t0, u), min(t1, v)
    return t0 < t1  # a piece of positive length strictly inside both slabs


def path_wrong(scene, path):
    if not path:
        return "empty path"
    s, t = scene["start"], scene["target"]["at"]
    P = [(F(x), F(y)) for x, y in path]
    if P[0] != (F(s[0]), F(s[1])) or P[-1] != (F(t[0]), F(t[1])):
        return "does not join start and target"
    rects = [(F(o["min"][0]), F(o["min"][1]), F(o["max"][0]), F(o["max"][1])) for o in scene["obstacles"] if o["kind"] == "rect"]
    for a, b in zip(P, P[1:]):
        lo = (min(a[0], b[0]), min(a[1], b[1]))
        hi = (max(a[0], b[0]), max(a[1], b[1]))
        for r in rects:
            if r[0] < hi[0] and r[2] > lo[0] and r[1] < hi[1] and r[3] > lo[1] and leg_enters_rect(a, b, r):
                return f"leg {tuple(map(float, a))}->{tuple(map(float, b))} enters rect {tuple(map(float, r))}"
    return None


def main():
    out = sys.argv[1]
    rows = {}
    for f in sorted(glob.glob(os.path.join(out, "rects-*.mapless.json"))):
        name = os.path.basename(f)[: -len(".mapless.json")]
        n = int(re.match(r"rects-(\d+)-", name).group(1))
        scene = json.load(open(os.path.join(out, name + ".json")))
        m = json.load(open(f))
        r = {"mapless": m}
        for p in PEERS:
            pf = os.path.join(out, f"{name}.{p}.json")
            if os.path.exists(pf):
                txt = open(pf).read().strip()
                r[p] = json.loads(txt) if txt else {"timeout": True}
        rows.setdefault(n, []).append((name, scene, r))
    lines = [
        "| N | scenes | mapless s (mean) | peer | peer s (mean) | peer/mapless | agree | wrong paths | timeouts | errors |",
        "|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|",
    ]
    notes = []
    for n in sorted(rows):
        sc = rows[n]
        mt = sum(r["mapless"]["seconds"] for _, _, r in sc) / len(sc)
        for p in PEERS:
            done = [(nm, s, r) for nm, s, r in sc if p in r]
            if not done:
                lines.append(f"| {n} | {len(sc)} | {mt:.4f} | {p} | not run | | | | | |")
                continue
            ok = [(nm, s, r) for nm, s, r in done if "length" in r[p]]
            to = sum(1 for _, _, r in done if r[p].get("timeout"))
            er = [(nm, r[p]["error"]) for nm, _, r in done if "error" in r[p]]
            agree = 0
            wrong = 0
            for nm, s, r in ok:
                ml = r["mapless"]["optimum"]
                pl = r[p]["length"]
                w = path_wrong(s, r[p]["path"])
                if w:
                    wrong += 1
                    notes.append(f"- {p} on {nm}: wrong path ({w}); its length {pl:.6f}, mapless {ml:.6f}")
                elif abs(pl - ml) <= 1e-6 * max(1.0, ml):
                    agree += 1
                else:
                    notes.append(f"- {p} on {nm}: valid path but length {pl:.6f} vs mapless {ml:.6f}")
            for nm, e in er:
                notes.append(f"- {p} on {nm}: error {e}")
            if ok:
                pt = sum(r[p]["seconds"] for _, _, r in ok) / len(ok)
                mt_ok = sum(r["mapless"]["seconds"] for _, _, r in ok) / len(ok)
                ratio = f"{pt / mt_ok:.0f}x"
                pts = f"{pt:.3f}"
            else:
                pts, ratio = "-", "-"
            lines.append(f"| {n} | {len(sc)} | {mt:.4f} | {p} | {pts} | {ratio} | {agree}/{len(done)} | {wrong} | {to} | {len(er)} |")
    print("\n".join(lines))
    if notes:
        print()
        print("\n".join(notes))


if __name__ == "__main__":
    main()
