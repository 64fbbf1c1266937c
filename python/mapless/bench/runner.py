"""``mapless bench``: expand a spec, skip what the store already holds (``--resume``), run the
rest on an executor, store each finished run in its own transaction, show progress and a
summary."""

from __future__ import annotations

import statistics
import sys
import time
from dataclasses import dataclass
from typing import Any, Dict, List, Optional, TextIO

from ..experiments.executors import make_executor
from .eta import EtaModel, format_seconds
from .spec import Spec, label
from .store import Store, claim_owner
from ..experiments.worker import git_commit

__all__ = ["BenchError", "BenchResult", "run_bench", "summary_rows"]


class BenchError(Exception):
    """A user-facing error (printed as one line, exit code 2)."""


@dataclass
class BenchResult:
    experiment_id: int
    planned: int
    skipped: int  # already in the store
    ran: int
    errors: int
    seconds: float
    executor: str

    @property
    def rate(self) -> float:
        return self.ran / self.seconds if self.seconds > 0 else 0.0


def _progress(console: Any, total: int, enabled: bool):
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, ProgressColumn, TextColumn, TimeElapsedColumn
    from rich.text import Text

    class RateColumn(ProgressColumn):
        def render(self, task: Any) -> Text:
            speed = task.finished_speed or task.speed
            return Text(f"{speed:.1f} runs/s" if speed else "- runs/s", style="progress.data.speed")

    return Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), RateColumn(),
                    TimeElapsedColumn(), TextColumn("ETA {task.fields[eta]}"), console=console,
                    disable=not enabled, transient=False)


def run_bench(spec: Spec, db: str, jobs: Optional[int] = None, dask: Optional[str] = None, resume: bool = False,
              progress: Optional[bool] = None, out: Optional[TextIO] = None, err: Optional[TextIO] = None,
              limit: Optional[int] = None, dask_timeout: float = 30.0, executor: Any = None) -> BenchResult:
    """Run ``spec`` into the store at ``db``. ``limit`` stops after that many new runs (tests);
    ``executor`` (an :class:`~mapless.experiments.executors.Executor`, closed here) overrides
    ``jobs``/``dask``."""
    from rich.console import Console

    from .. import __version__

    out = out or sys.stdout
    err = err or sys.stderr
    console = Console(file=err, stderr=True)
    store = Store(db)
    try:
        keys = [t["key"] for t in spec.tasks]
        have = store.keys(keys)
        if have and not resume:
            raise BenchError(f"{len(have)} of this spec's {len(keys)} runs are already stored here; "
                             "pass --resume to run the rest, or use another --db")
        todo = [t for t in spec.tasks if t["key"] not in have]
        if limit is not None:
            todo = todo[:limit]
        executor = executor or make_executor(jobs, dask, dask_timeout)
        # short runs go in chunks (fewer round trips), at most 8 per chunk and 16 chunks per worker
        executor.chunk = max(1, min(8, len(todo) // (16 * max(1, executor.workers))))
        try:
            exp_id = store.latest_experiment(spec.hash) if resume else None
            if exp_id is None:
                exp_id = store.begin_experiment(spec.name, spec.text, spec.hash, executor.name, __version__,
                                                git_commit(), len(keys))
            else:
                store.reopen_experiment(exp_id, executor.name)
            t0 = time.time()
            ran = errors = 0
            show = console.is_terminal if progress is None else progress
            eta = EtaModel(todo)  # learns each cell's cost as runs finish (bench/eta.py)
            by_key = {t["key"]: t for t in todo}
            with _progress(console, len(todo), show) as bar:
                task = bar.add_task(f"{spec.name} ({executor.name})", total=len(todo), eta=format_seconds(None))
                owner = claim_owner()
                # Each run is claimed in the store just before it is handed to a worker, so two
                # benches on one store split the work instead of both doing all of it.
                claimed = (t for t in todo if store.claim(t["key"], owner))
                for row in executor.run(claimed):
                    store.add_run(exp_id, row)
                    ran += 1
                    if row["reason"].startswith("error:"):
                        errors += 1
                    if row.get("key") in by_key:
                        eta.done(by_key[row["key"]], row.get("wall_seconds"))
                    bar.update(task, advance=1, eta=format_seconds(eta.seconds_left(time.time() - t0)))
            store.release_claims(owner)
            store.end_experiment(exp_id)
            seconds = time.time() - t0
        finally:
            executor.close()
        res = BenchResult(exp_id, len(keys), len(have), ran, errors, seconds, executor.name)
        oc = Console(file=out)
        if not oc.is_terminal:
            oc = Console(file=out, width=160)
        print_summary(store, exp_id, res, oc)
        return res
    finally:
        store.close()


def summary_rows(store: Store, exp_id: Optional[int] = None, keys: Optional[List[str]] = None) -> List[Dict[str, Any]]:
    """Per (family or scene folder, strategy/sensor/params): runs, reached, median and worst ratio,
    mean CPU ms."""
    where, args = ("WHERE r.experiment_id = ?", (exp_id,)) if exp_id is not None else ("", ())
    cells: Dict[tuple, List[Dict[str, Any]]] = {}
    for r in store.rows(["family", "scene", "strategy", "sensor", "params", "ratio", "reached", "reason",
                         "cpu_seconds"], where, args):
        fam = r["family"] or "scene files"
        cells.setdefault((fam, label(r["strategy"], r["sensor"], r["params"])), []).append(r)
    out = []
    for (fam, lab), rs in sorted(cells.items()):
        ratios = [x["ratio"] for x in rs if x["ratio"] is not None]
        cpu = [x["cpu_seconds"] for x in rs if x["cpu_seconds"] is not None]
        out.append({"family": fam, "strategy": lab, "runs": len(rs), "reached": sum(int(x["reached"]) for x in rs),
                    "errors": sum(1 for x in rs if x["reason"].startswith("error:")),
                    "median_ratio": statistics.median(ratios) if ratios else None,
                    "max_ratio": max(ratios) if ratios else None,
                    "cpu_ms": 1000 * statistics.fmean(cpu) if cpu else None})
    return out


def _f(x: Optional[float], fmt: str = "{:.3g}") -> str:
    return "-" if x is None else fmt.format(x)


def print_summary(store: Store, exp_id: int, res: BenchResult, console: Any) -> None:
    from rich.table import Table

    t = Table(title=f"experiment {exp_id}: {res.planned} runs planned, {res.skipped} already stored, "
                    f"{res.ran} run now")
    for c, j in [("family", "left"), ("strategy", "left"), ("runs", "right"), ("reached", "right"),
                 ("median ratio", "right"), ("worst ratio", "right"), ("CPU ms/run", "right")]:
        t.add_column(c, justify=j)  # type: ignore[arg-type]
    for r in summary_rows(store, exp_id):
        reached = f"{r['reached']}/{r['runs']}" + (f" ({r['errors']} errors)" if r["errors"] else "")
        t.add_row(r["family"], r["strategy"], str(r["runs"]), reached, _f(r["median_ratio"]), _f(r["max_ratio"]),
                  _f(r["cpu_ms"], "{:.2f}"))
    console.print(t)
    console.print(f"{res.ran} runs in {res.seconds:.1f} s ({res.rate:.1f} runs/s) on {res.executor}"
                  + (f", {res.errors} errors" if res.errors else "") + f"; results in {store.path}")
