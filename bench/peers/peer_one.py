"""Run one peer on one mapless scene file and print JSON {length, path, seconds} (or an error).

    python peer_one.py extremitypathfinder|pyvisgraph SCENE.json

Only rect/polygon obstacles and point targets (the benchmark scenes). The scene has no
bounds, so extremitypathfinder gets a boundary box 10 units outside all obstacles, start
and target (far enough never to matter for the shortest path). Time covers building the
peer's environment and the query (the whole offline computation, as for mapless), after
an untimed warm-up run on a one-square scene (numba JIT compilation).
"""
import json
import sys
import time


def polygons(scene):
    out = []
    for ob in scene["obstacles"]:
        if ob["kind"] == "rect":
            (x0, y0), (x1, y1) = ob["min"], ob["max"]
            out.append([(x0, y0), (x1, y0), (x1, y1), (x0, y1)])  # counter-clockwise
        elif ob["kind"] == "polygon":
            v = [tuple(p) for p in ob["vertices"]]
            a = sum(v[i][0] * v[(i + 1) % len(v)][1] - v[(i + 1) % len(v)][0] * v[i][1] for i in range(len(v)))
            out.append(v if a > 0 else v[::-1])
        else:
            raise SystemExit(f"unsupported obstacle kind {ob['kind']}")
    return out


def run_epf(scene, polys, s, t):
    from extremitypathfinder import PolygonEnvironment

    xs = [p[0] for q in polys for p in q] + [s[0], t[0]]
    ys = [p[1] for q in polys for p in q] + [s[1], t[1]]
    m = 10.0
    x0, x1, y0, y1 = min(xs) - m, max(xs) + m, min(ys) - m, max(ys) + m
    boundary = [(x0, y0), (x1, y0), (x1, y1), (x0, y1)]  # counter-clockwise
    holes = [q[::-1] for q in polys]  # clockwise
    env = PolygonEnvironment()
    env.store(boundary, holes, validate=False)
    env.prepare()
    path, length = env.find_shortest_path(tuple(s), tuple(t))
    return [list(p) for p in path], length


def run_pvg(scene, polys, s, t):
    import pyvisgraph as vg

    g = vg.VisGraph()
    g.build([[vg.Point(x, y) for (x, y) in q] for q in polys], workers=1, status=False)
    path = g.shortest_path(vg.Point(*s), vg.Point(*t))
    pts = [[p.x, p.y] for p in path]
    length = sum(((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2) ** 0.5 for a, b in zip(pts, pts[1:]))
    return pts, length


def main():
    peer, path = sys.argv[1], sys.argv[2]
    scene = json.load(open(path))
    polys = polygons(scene)
    s, t = scene["start"], scene["target"]["at"]
    run = run_epf if peer == "extremitypathfinder" else run_pvg
    # Warm-up on a one-square scene, untimed: numba compiles extremitypathfinder's kernels
    # on first use (several seconds), which would otherwise dominate small N.
    w0 = time.perf_counter()
    run(None, [[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]], [-1.0, 0.5], [2.0, 0.5])
    warm = time.perf_counter() - w0
    t0 = time.perf_counter()
    try:
        pts, length = run(scene, polys, s, t)
    except Exception as e:  # a peer crash is a result too
        print(json.dumps({"error": f"{type(e).__name__}: {e}"[:300], "seconds": time.perf_counter() - t0}))
        return
    print(json.dumps({"length": length, "path": pts, "seconds": time.perf_counter() - t0, "warmup_seconds": warm}))


if __name__ == "__main__":
    main()
