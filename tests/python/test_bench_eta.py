"""The bench ETA learns each cell's cost: on a spec ordered small n first, with cost growing like
n^2, it is close to the truth early on, where runs-per-second-so-far is far too low."""

from __future__ import annotations

import pytest

from mapless.bench.eta import EtaModel, format_seconds


def _tasks(ns, seeds=3, strategies=("a", "b")):
    return [{"family": "fam", "family_params": {}, "strategy": s, "sensor": "tactile", "params": {}, "n": n}
            for n in ns for s in strategies for _ in range(seeds)]


def test_eta_learns_the_cost_per_cell_and_beats_the_naive_rate():
    ns = [16, 32, 64, 128, 256]
    tasks = _tasks(ns)
    cost = {"a": lambda n: 1e-4 * n ** 2, "b": lambda n: 3e-4 * n ** 1.5}
    total = sum(cost[t["strategy"]](t["n"]) for t in tasks)  # one worker: wall time = work
    model = EtaModel(tasks)
    elapsed = 0.0
    checked = 0
    for i, t in enumerate(tasks):
        c = cost[t["strategy"]](t["n"])
        elapsed += c
        model.done(t, c)
        truth = total - elapsed
        left = model.seconds_left(elapsed)
        naive = (len(tasks) - i - 1) * elapsed / (i + 1)
        # once two n of each strategy have finished, the prediction is within 15% of the truth
        if t["n"] >= 32 and t["n"] < 256 and i % 6 == 5:
            assert left == pytest.approx(truth, rel=0.15), (i, left, truth)
            assert naive < 0.5 * truth  # what the old ETA said
            checked += 1
    assert checked >= 3
    assert model.seconds_left(elapsed) == 0.0


def test_eta_with_parallel_workers_and_unknowns():
    tasks = _tasks([10, 20], seeds=4, strategies=("a",))
    model = EtaModel(tasks)
    assert model.seconds_left(1.0) is None  # nothing finished: no estimate
    for t in tasks[:4]:
        model.done(t, 2.0)  # 4 runs of 2 s on two workers: 4 s elapsed
    # the 4 runs left at n = 20 cost 4 s each (linear in n from one n seen), two at a time
    assert model.seconds_left(4.0) == pytest.approx(4 * 4.0 / 2)
    assert format_seconds(None) == "-:--:--" and format_seconds(3725) == "1:02:05"
