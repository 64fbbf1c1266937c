"""The hostile-input fuzzer (issue 19): random mutations of valid scenes, run files, specs and
results stores, fed to the CLI; every case must keep the error contract.

    python bench/fuzz/hostile.py --seconds 600 --seed 1 [--json out.json]

The contract, per case: exit code 0, 1 or 2; with 2, exactly one line on stderr, `mapless: error:
...`; never a traceback, a Rust panic or an uncaught exception; done within `--case-timeout`
seconds (a hang) and within `--memory-gb` of address space (a MemoryError is a failure).

How: a worker process runs `mapless.cli.main(argv)` in-process case after case (so a case costs
milliseconds, not an interpreter start), with fd 1 and fd 2 redirected to files so that what Rust
prints is caught too; the parent gives each case its time and replaces a worker that hangs or dies.
Mutations: a JSON value replaced by an extreme or a wrongly typed one, a key dropped or added, an
array element repeated, deep nesting, the text truncated, bytes flipped or made non-UTF-8; TOML
specs mutated as text and as values; SQLite stores with bytes flipped, truncated, or a cell set to
a foreign value. `tests/python/test_fuzz.py` runs it in CI for a fixed budget and seed;
BENCHMARKS.md ("Hostile-input fuzzer") records a long run.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import select
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import time
from typing import Any, Dict, List, Optional, Tuple

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))

STRATEGIES = ["bug2", "greedy", "wall-sweep", "room-find", "point-to-point"]
EXTREMES: List[Any] = [1e308, -1e308, 1e-320, 0, -0.0, -1, 2**64, 2**63, 1.5, 1e9 + 0.5, "nan", "inf", "-inf", "",
                       "x" * 300, None, True, False, [], {}, [1, 2], [1, 2, 3], [[0, 0]] * 3, {"kind": "rect"},
                       {"kind": "polygon", "vertices": [[0, 0], [1, 1]]}, [[0, 0], [1e308, 0], [0, 1e308]]]
TINY_SPEC = """name = "fuzz"
seeds = 1
budget = { max_motions = 2000 }
[[strategies]]
name = "bug2"
[[families]]
name = "rects-point"
n = [16]
"""


# -- mutations -------------------------------------------------------------------------------
def _paths(v: Any, at: Tuple = ()) -> List[Tuple]:
    out = [at]
    if isinstance(v, dict):
        for k, x in v.items():
            out += _paths(x, at + (k,))
    elif isinstance(v, list):
        for i, x in enumerate(v[:8]):
            out += _paths(x, at + (i,))
    return out


def _get(v: Any, path: Tuple) -> Any:
    for k in path:
        v = v[k]
    return v


def mutate_json_value(doc: Any, rng: random.Random) -> str:
    """The JSON text of `doc` with one value mutated."""
    doc = json.loads(json.dumps(doc))
    paths = [p for p in _paths(doc) if p]
    if not paths:
        return json.dumps(rng.choice(EXTREMES))
    path = rng.choice(paths)
    parent = _get(doc, path[:-1])
    key = path[-1]
    r = rng.random()
    if r < 0.55:
        parent[key] = rng.choice(EXTREMES)
    elif r < 0.7 and isinstance(parent, dict):
        del parent[key]
    elif r < 0.8 and isinstance(parent, dict):
        parent[rng.choice(["extra", "kind", "dim", "touching", "bounds", "format"])] = rng.choice(EXTREMES)
    elif r < 0.9 and isinstance(parent, list):
        parent.insert(key, parent[key])
    else:  # nesting, written as text (json.dumps would recurse)
        depth = rng.choice([2, 50, 5000])
        inner = json.dumps(parent[key])
        parent[key] = "@@NEST@@"
        return json.dumps(doc).replace('"@@NEST@@"', "[" * depth + inner + "]" * depth, 1)
    return json.dumps(doc)


def mutate_text(data: bytes, rng: random.Random) -> bytes:
    r = rng.random()
    if not data:
        return b"\xff"
    if r < 0.35:
        return data[: rng.randrange(len(data))]
    b = bytearray(data)
    if r < 0.7:
        for _ in range(rng.randint(1, 4)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b)
    if r < 0.85:
        i = rng.randrange(len(b))
        return bytes(b[:i]) + rng.choice([b"\xff\xfe", b"\x00", b"1e999", b"NaN", b"]]]]", b"{{{{", b"-"]) + bytes(b[i:])
    return data * 2


def mutate_toml(text: str, rng: random.Random) -> str:
    lines = text.splitlines()
    r = rng.random()
    if r < 0.5:
        i = rng.randrange(len(lines))
        if "=" in lines[i]:
            k = lines[i].split("=")[0]
            v = rng.choice(["-1", "0", "nan", "inf", "1e308", "18446744073709551616", '"x"', "[]", "{}", "[nan]",
                            "true", '"16..inf"', "[1e308]", "{ n = nan }", '"../../etc/passwd"', "1.5"])
            lines[i] = f"{k}= {v}"
    elif r < 0.7:
        lines.insert(rng.randrange(len(lines) + 1), rng.choice(["[[families]]", "[[strategies]]", "bogus = 1",
                                                                'name = "rects-point"', "[params]", "n = [16]"]))
    elif r < 0.85:
        del lines[rng.randrange(len(lines))]
    else:
        return mutate_text(text.encode(), rng).decode("utf-8", "replace")
    return "\n".join(lines) + "\n"


def mutate_db(src: str, dst: str, rng: random.Random) -> None:
    shutil.copy(src, dst)
    r = rng.random()
    if r < 0.5:
        con = sqlite3.connect(dst)
        try:
            tables = [t for (t,) in con.execute("SELECT name FROM sqlite_master WHERE type='table'")]
            t = rng.choice(tables)
            cols = [c[1] for c in con.execute(f"PRAGMA table_info({t})")]
            if cols:
                c = rng.choice(cols)
                v = rng.choice(["text", b"\x00\xffgarbage", -1, 1e308, None, float("inf"), "nan", "{}", 2**62])
                con.execute(f"UPDATE {t} SET {c} = ? WHERE rowid IN (SELECT rowid FROM {t} LIMIT 3)", (v,))
                con.commit()
        except sqlite3.DatabaseError:
            pass
        finally:
            con.close()
    else:
        with open(dst, "rb") as f:
            data = f.read()
        with open(dst, "wb") as f:
            f.write(mutate_text(data, rng))


# -- the corpus of valid inputs, built once ---------------------------------------------------------
def build_corpus(d: str) -> Dict[str, Any]:
    import mapless

    scenes = {}
    for f in sorted(os.listdir(os.path.join(ROOT, "examples", "scenes"))):
        scenes[f] = json.load(open(os.path.join(ROOT, "examples", "scenes", f)))
    for fam in ("rects-point", "rects-wall", "rects-room", "staircase"):
        scenes[fam] = mapless.generate(fam, 16, seed=1).to_dict()
    runs = {}
    for name in ("wall.json", "room.json", "rects-point"):
        sc = mapless.Scene.from_dict(scenes[name])
        runs[name] = json.loads(mapless.run(sc, "bug2", sensor="vision").to_json())
    spec = os.path.join(d, "tiny.toml")
    with open(spec, "w") as f:
        f.write(TINY_SPEC)
    db = os.path.join(d, "valid.sqlite")
    subprocess.run([sys.executable, "-m", "mapless", "bench", spec, "--db", db, "--jobs", "1", "--no-progress"],
                   check=True, capture_output=True, timeout=300)
    return {"scenes": scenes, "runs": runs, "spec": TINY_SPEC, "db": db}


def make_case(corpus: Dict[str, Any], d: str, k: int, rng: random.Random) -> List[str]:
    """Write case k's input files under `d` and return its argv."""
    target = rng.choice(["scene"] * 5 + ["run"] * 2 + ["spec", "db", "db"])
    out = os.path.join(d, f"out{k}")
    if target == "scene":
        name = rng.choice(sorted(corpus["scenes"]))
        doc = corpus["scenes"][name]
        f = os.path.join(d, f"s{k}.json")
        data = (mutate_json_value(doc, rng).encode() if rng.random() < 0.7
                else mutate_text(json.dumps(doc).encode(), rng))
        open(f, "wb").write(data)
        cmd = rng.choice(["validate", "run", "run", "optimum", "plot"])
        if cmd == "run":
            return ["run", f, "--strategy", rng.choice(STRATEGIES), "--sensor", rng.choice(["tactile", "vision"]),
                    "--max-motions", "5000", "-o", out + ".json"]
        if cmd == "plot":
            return ["plot", f, "-o", out + rng.choice([".png", ".svg"])]
        return [cmd, f]
    if target == "run":
        name = rng.choice(sorted(corpus["runs"]))
        sf = os.path.join(d, f"s{k}.json")
        json.dump(corpus["scenes"][name], open(sf, "w"))
        rf = os.path.join(d, f"r{k}.json")
        doc = corpus["runs"][name]
        data = (mutate_json_value(doc, rng).encode() if rng.random() < 0.7
                else mutate_text(json.dumps(doc).encode(), rng))
        open(rf, "wb").write(data)
        if rng.random() < 0.6:
            return ["plot", sf, rf, "-o", out + ".svg"]
        return ["view", rf, "-o", out + ".html"]
    if target == "spec":
        f = os.path.join(d, f"spec{k}.toml")
        open(f, "w", encoding="utf-8").write(mutate_toml(corpus["spec"], rng))
        return ["@spec", f, os.path.join(d, f"db{k}.sqlite")]
    f = os.path.join(d, f"db{k}.sqlite")
    mutate_db(corpus["db"], f, rng)
    return rng.choice([["report", f, "-o", out + ".html"], ["report", f, "-o", out + ".md"],
                       ["export", f, "--csv", out + ".csv"], ["export", f, "--parquet", out + ".parquet"],
                       ["view", f, "-o", out + ".html"]])


# -- the worker: many cases in one interpreter -------------------------------------------------------
def spec_case(path: str, db: str) -> int:
    """`bench SPEC --db DB`, but a mutated spec that is valid and large is checked, not run."""
    from mapless.cli import EXIT_OK, main
    from mapless.cli.bench import _load

    try:
        spec = _load(path)
    except BaseException:
        return main(["bench", path, "--db", db, "--jobs", "1", "--no-progress"])  # the CLI's own error path
    tasks = getattr(spec, "tasks", None)
    if tasks is not None and len(tasks) > 20:
        return EXIT_OK
    return main(["bench", path, "--db", db, "--jobs", "1", "--no-progress"])


def worker(memory_gb: float) -> None:
    import resource
    import traceback

    limit = int(memory_gb * 2**30)
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    proto = os.fdopen(os.dup(1), "w", buffering=1)
    null = os.open(os.devnull, os.O_WRONLY)
    from mapless.cli import main

    for line in sys.stdin:
        case = json.loads(line)
        errf = case["stderr"]
        fd = os.open(errf, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(null, 1)
        os.dup2(fd, 2)
        os.close(fd)
        exc = None
        try:
            argv = case["argv"]
            code = spec_case(argv[1], argv[2]) if argv[0] == "@spec" else main(argv)
        except SystemExit as e:
            code = e.code if isinstance(e.code, int) else 2
        except BaseException as e:  # the contract broken: report it, keep going
            code = -1
            exc = "".join(traceback.format_exception_only(type(e), e)).strip()[-300:]
        sys.stdout.flush()
        sys.stderr.flush()
        proto.write(json.dumps({"code": code, "exception": exc}) + "\n")


class Worker:
    def __init__(self, memory_gb: float) -> None:
        self.p = subprocess.Popen([sys.executable, os.path.abspath(__file__), "--worker", "--memory-gb", str(memory_gb)],
                                  stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                                  cwd=ROOT)

    def ask(self, case: Dict[str, Any], timeout: float) -> Optional[Dict[str, Any]]:
        assert self.p.stdin and self.p.stdout
        self.p.stdin.write(json.dumps(case) + "\n")
        self.p.stdin.flush()
        r, _, _ = select.select([self.p.stdout], [], [], timeout)
        if not r:
            return None
        line = self.p.stdout.readline()
        return json.loads(line) if line else {"code": -2, "exception": "the worker died"}

    def kill(self) -> None:
        self.p.kill()
        self.p.wait()


def check(res: Optional[Dict[str, Any]], stderr: str) -> Optional[str]:
    """The contract; None if kept, else what broke."""
    if res is None:
        return "hang"
    if res["exception"]:
        return f"uncaught: {res['exception']}"
    if res["code"] not in (0, 1, 2):
        return f"exit code {res['code']}"
    for bad in ("Traceback", "panicked", "PanicException", "RUST_BACKTRACE"):
        if bad in stderr:
            return f"{bad} on stderr"
    if res["code"] == 2:
        lines = [x for x in stderr.splitlines() if x.strip() and not x.startswith("mapless: warning: ")]
        if len(lines) != 1 or not lines[0].startswith("mapless: "):
            return f"exit 2 with {len(lines)} stderr lines"
    return None


def fuzz(seconds: float, seed: int, case_timeout: float = 60.0, memory_gb: float = 4.0,
         max_cases: Optional[int] = None) -> Dict[str, Any]:
    rng = random.Random(seed)
    d = tempfile.mkdtemp(prefix="mapless-fuzz-")
    try:
        corpus = build_corpus(d)
        w = Worker(memory_gb)
        t0 = time.time()
        counts = {"cases": 0, "exit0": 0, "exit1": 0, "exit2": 0}
        failures: List[Dict[str, Any]] = []
        k = 0
        while time.time() - t0 < seconds and (max_cases is None or k < max_cases):
            cdir = os.path.join(d, f"c{k}")
            os.mkdir(cdir)
            argv = make_case(corpus, cdir, k, rng)
            errf = os.path.join(cdir, "stderr")
            res = w.ask({"argv": argv, "stderr": errf}, case_timeout)
            stderr = open(errf, encoding="utf-8", errors="replace").read() if os.path.exists(errf) else ""
            why = check(res, stderr)
            counts["cases"] += 1
            if res is not None and res["code"] in (0, 1, 2):
                counts[f"exit{res['code']}"] += 1
            if why:
                keep = os.path.join(d, "failures", f"case{k}")
                shutil.copytree(cdir, keep)
                failures.append({"case": k, "argv": argv, "why": why, "stderr": stderr[-500:], "kept": keep})
            if res is None or (res and res["code"] == -2):
                w.kill()
                w = Worker(memory_gb)
            else:
                shutil.rmtree(cdir, ignore_errors=True)
            k += 1
        w.kill()
        counts["seconds"] = round(time.time() - t0, 1)
        return {"seed": seed, "counts": counts, "failures": failures, "dir": d}
    except BaseException:
        shutil.rmtree(d, ignore_errors=True)
        raise


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=600)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--case-timeout", type=float, default=60.0)
    ap.add_argument("--memory-gb", type=float, default=4.0)
    ap.add_argument("--max-cases", type=int, default=None)
    ap.add_argument("--json", default=None, help="write the counts and failures here")
    ap.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        worker(a.memory_gb)
        return
    r = fuzz(a.seconds, a.seed, a.case_timeout, a.memory_gb, a.max_cases)
    print(json.dumps(r["counts"]))
    for f in r["failures"]:
        print(f"FAIL case {f['case']}: {f['why']}: {' '.join(f['argv'])}\n  {f['stderr'].strip()[-200:]}")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(r, fh, indent=1)
    if not r["failures"]:
        shutil.rmtree(r["dir"], ignore_errors=True)
    else:
        print(f"failing inputs kept under {r['dir']}/failures")
    sys.exit(1 if r["failures"] else 0)


if __name__ == "__main__":
    main()
