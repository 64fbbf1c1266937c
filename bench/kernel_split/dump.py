"""Run every strategy (both sensors) on seeded scenes (every family, squeeze and sealed, and
random mixed scenes of rects, triangles, L shapes and segments on a small integer grid, so that
many touch); print one JSON line per run with the outcome, a hash of trace+reveals, and each
scene's optimum (to compare two builds). `dump.py OUT [MIXED]`: MIXED random mixed scenes (default
120)."""
import hashlib, json, random, sys
import mapless

out = open(sys.argv[1], "w")
fams = [f["name"] for f in mapless.families()]
strats = [s["name"] for s in mapless.strategies()]
n_runs = 0

def mixed(seed, sealed, bounds):
    rnd = random.Random(seed)
    obs = []
    for _ in range(rnd.randint(3, 14)):
        x, y = rnd.randint(-8, 8), rnd.randint(-8, 8)
        k = rnd.random()
        if k < 0.35:
            obs.append({"kind": "rect", "min": [x, y], "max": [x + rnd.randint(1, 4), y + rnd.randint(1, 4)]})
        elif k < 0.6:
            obs.append({"kind": "segment", "from": [x, y], "to": [x + rnd.randint(-4, 4), y + rnd.randint(-4, 4)]})
        elif k < 0.8:
            obs.append({"kind": "polygon", "vertices": [[x, y], [x + rnd.randint(1, 4), y], [x, y + rnd.randint(1, 4)]]})
        else:
            a, b = rnd.randint(2, 4), rnd.randint(2, 4)
            obs.append({"kind": "polygon", "vertices": [[x, y], [x + a, y], [x + a, y + 1], [x + 1, y + 1], [x + 1, y + b], [x, y + b]]})
    # drop overlapping ones greedily by validating
    kept = []
    for o in obs:
        d = {"format": "mapless/scene@1", "start": [-11.5, -11.25], "target": {"kind": "point", "at": [11.5, 10.75]},
             "obstacles": kept + [o], "touching": "sealed" if sealed else "squeeze"}
        if bounds:
            d["bounds"] = {"min": [-12, -12], "max": [12, 12]}
        try:
            mapless.Scene.from_dict(d)
            kept.append(o)
        except Exception:
            pass
    d["obstacles"] = kept
    return mapless.Scene.from_dict(d)

def scenes():
    for fam in fams:
        for n in (8, 24, 64):
            for seed in range(3):
                sc = mapless.generate(fam, n, seed)
                yield (fam, n, seed, "squeeze"), sc
                d = sc.to_dict(); d["touching"] = "sealed"
                try:
                    yield (fam, n, seed, "sealed"), mapless.Scene.from_dict(d)
                except Exception:
                    pass
    for seed in range(int(sys.argv[2]) if len(sys.argv) > 2 else 120):
        yield ("mixed", 0, seed, seed % 2), mixed(seed, seed % 2 == 1, seed % 3 == 0)

for key, sc in scenes():
    try:
        o = mapless.optimum(sc)
        ol = (repr(o["optimum"]), o["optimum_kind"], json.dumps(o.get("path")))
    except Exception as e:
        ol = "err:" + str(e)[:60]
    print(json.dumps({"key": key, "optimum": ol}), file=out)
    for st in strats:
        for sensor in ("tactile", "vision"):
            try:
                r = mapless.run(sc, st, sensor, seed=key[2], optimum=False)
            except Exception as e:
                print(json.dumps({"key": key, "st": st, "sensor": sensor, "err": str(e)[:80]}), file=out)
                continue
            d = r.to_dict()
            h = hashlib.sha1(json.dumps([d.get("trace"), d.get("reveals")], sort_keys=True, default=str).encode()).hexdigest()
            print(json.dumps({"key": key, "st": st, "sensor": sensor, "reached": d.get("reached"), "reason": d.get("reason"),
                              "walked": repr(d.get("walked")), "motions": d.get("motions"), "contacts": d.get("contacts"), "h": h}), file=out)
            n_runs += 1
print(n_runs, "runs", file=sys.stderr)
