"""Peers on the degenerate scenes of bench/peers/degenerate/ (squeeze model), against mapless.

    bench/.venv-peers/bin/python bench/peers/degenerate.py   (run_peers.sh --degenerate does this)

Prints a Markdown table: scene, mapless d(S), and per peer its length or what went wrong
(error, timeout, wrong path: leaves start/target or enters a rectangle's interior).
"""
import glob
import json
import os
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, here)
from compare import path_wrong  # noqa: E402

PEERS = ["extremitypathfinder", "pyvisgraph"]


def main():
    rows = ["| scene | mapless d(S) | " + " | ".join(PEERS) + " |", "|---|---:|" + "---|" * len(PEERS)]
    for f in sorted(glob.glob(os.path.join(here, "degenerate", "*.json"))):
        scene = json.load(open(f))
        m = json.loads(subprocess.run([os.path.join(root, "target/release/examples/optimum_time"), f], capture_output=True, text=True, check=True).stdout)
        cells = []
        for p in PEERS:
            try:
                r = subprocess.run([sys.executable, os.path.join(here, "peer_one.py"), p, f], capture_output=True, text=True, timeout=60)
                out = json.loads(r.stdout) if r.stdout.strip() else {"error": (r.stderr.strip().splitlines() or ["no output"])[-1][:120]}
            except subprocess.TimeoutExpired:
                out = {"error": "timeout 60 s"}
            if "error" in out:
                cells.append(f"error: {out['error'][:100]}")
                continue
            w = path_wrong(scene, out["path"])
            if w:
                cells.append(f"WRONG PATH, length {out['length']:.6f} ({w})")
            elif abs(out["length"] - m["optimum"]) <= 1e-6 * max(1.0, m["optimum"]):
                cells.append(f"{out['length']:.6f} (agrees)")
            else:
                cells.append(f"{out['length']:.6f} (valid, differs)")
        rows.append(f"| {scene['name']} | {m['optimum']:.6f} ({m['optimum_kind']}) | " + " | ".join(cells) + " |")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
