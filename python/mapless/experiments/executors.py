"""Where tasks run: local processes (the default) or a Dask cluster. Both yield rows as runs
finish, keeping a bounded number of tasks in flight (so that an interrupted experiment loses at
most those), and both call the same function, :func:`mapless.experiments.worker.execute`."""

from __future__ import annotations

import multiprocessing
import os
from collections import deque
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import Any, Dict, Iterable, Iterator, Optional

from .worker import execute, execute_many

__all__ = ["Executor", "LocalExecutor", "InlineExecutor", "DaskExecutor", "make_executor", "ExecutorError"]


class ExecutorError(Exception):
    pass


def chunks(tasks: Iterable[Dict[str, Any]], size: int) -> Iterator[List[Dict[str, Any]]]:
    buf: List[Dict[str, Any]] = []
    for t in tasks:
        buf.append(t)
        if len(buf) >= size:
            yield buf
            buf = []
    if buf:
        yield buf


class Executor:
    name = "?"
    workers = 1
    #: tasks per round trip to a worker (set by the runner from the number of tasks)
    chunk = 1

    def run(self, tasks: Iterable[Dict[str, Any]]) -> Iterator[Dict[str, Any]]:  # pragma: no cover
        raise NotImplementedError

    def close(self) -> None:
        pass

    def __enter__(self) -> "Executor":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()


class InlineExecutor(Executor):
    """In this process, one at a time (``--jobs 1`` runs here: no process start-up cost)."""

    name = "inline"

    def run(self, tasks: Iterable[Dict[str, Any]]) -> Iterator[Dict[str, Any]]:
        for t in tasks:
            yield execute(t)


def _init_worker(parent: Optional[int] = None) -> None:
    # Workers ignore Ctrl-C: the parent decides (it stops submitting, stores what finished).
    import signal

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    die_with_parent(parent)


def die_with_parent(parent: Optional[int]) -> None:
    """Make this process die with its parent, even on the parent's kill -9: on Linux
    ``prctl(PR_SET_PDEATHSIG, SIGKILL)``; then, in case the parent died before that call, exit
    at once if it is already gone. With the pool workers gone, multiprocessing's resource
    tracker sees its pipe close and exits too: a killed bench leaves no process behind."""
    import signal
    import sys

    if sys.platform.startswith("linux"):
        try:
            import ctypes

            libc = ctypes.CDLL(None, use_errno=True)
            PR_SET_PDEATHSIG = 1
            libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0)
        except (OSError, AttributeError):
            pass
    if parent is not None and os.getppid() != parent:
        os._exit(1)


class LocalExecutor(Executor):
    """A pool of ``jobs`` worker processes (spawned: no fork of a threaded parent)."""

    def __init__(self, jobs: Optional[int] = None) -> None:
        self.workers = max(1, jobs or os.cpu_count() or 1)
        self.name = f"local:{self.workers}"
        self._pool = ProcessPoolExecutor(max_workers=self.workers, mp_context=multiprocessing.get_context("spawn"),
                                         initializer=_init_worker, initargs=(os.getpid(),))

    def run(self, tasks: Iterable[Dict[str, Any]]) -> Iterator[Dict[str, Any]]:
        it = chunks(tasks, self.chunk)
        limit = 2 * self.workers
        pending: "set[Future]" = set()
        order: "deque[Future]" = deque()
        exhausted = False
        while True:
            while not exhausted and len(pending) < limit:
                try:
                    t = next(it)
                except StopIteration:
                    exhausted = True
                    break
                f = self._pool.submit(execute_many, t)
                pending.add(f)
                order.append(f)
            if not pending:
                return
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for f in done:
                try:
                    rows = f.result()
                except Exception as e:  # a worker died (segfault, out of memory): stop here
                    raise ExecutorError(f"a worker process died ({type(e).__name__}: {e}); "
                                        "the finished runs are stored, --resume runs the rest") from None
                yield from rows

    def close(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)


class DaskExecutor(Executor):
    """``address = "local"``: a LocalCluster of ``jobs`` single-threaded worker processes on
    127.0.0.1; otherwise the scheduler address (``tcp://HOST:PORT``)."""

    def __init__(self, address: str, jobs: Optional[int] = None, timeout: float = 30.0) -> None:
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise ExecutorError("--dask needs dask.distributed: pip install 'mapless[dask]' "
                                "(or pip install 'dask[distributed]')") from None
        self._cluster = None
        try:
            if address == "local":
                n = max(1, jobs or os.cpu_count() or 1)
                self._cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                                             dashboard_address=None, silence_logs=40)
                self._client = Client(self._cluster)
                self.name = f"dask:local:{n}"
            else:
                self._client = Client(address, timeout=timeout)
                self.name = f"dask:{address}"
        except (OSError, TimeoutError, ValueError) as e:
            if self._cluster is not None:
                self._cluster.close()
            raise ExecutorError(f"cannot reach the Dask scheduler at {address} ({type(e).__name__}: {e})") from None
        info = self._client.scheduler_info()
        self.workers = max(1, sum(int(w.get("nthreads", 1)) for w in info.get("workers", {}).values()))

    def run(self, tasks: Iterable[Dict[str, Any]]) -> Iterator[Dict[str, Any]]:
        from distributed import as_completed

        it = chunks(tasks, self.chunk)
        limit = 2 * self.workers
        ac = as_completed()
        inflight = 0
        exhausted = False

        def fill() -> None:
            nonlocal inflight, exhausted
            while not exhausted and inflight < limit:
                try:
                    t = next(it)
                except StopIteration:
                    exhausted = True
                    return
                ac.add(self._client.submit(execute_many, t, key=f"mapless-runs-{t[0]['key']}", pure=False))
                inflight += 1

        fill()
        while inflight:
            f = next(ac)
            inflight -= 1
            try:
                row = f.result()
            except Exception as e:
                raise ExecutorError(f"a Dask task failed ({type(e).__name__}: {e}); "
                                    "the finished runs are stored, --resume runs the rest") from None
            f.release()
            fill()
            yield from row

    def close(self) -> None:
        try:
            self._client.close()
        finally:
            if self._cluster is not None:
                self._cluster.close()


def make_executor(jobs: Optional[int] = None, dask: Optional[str] = None, dask_timeout: float = 30.0) -> Executor:
    if dask:
        return DaskExecutor(dask, jobs, dask_timeout)
    if jobs == 1:
        return InlineExecutor()
    return LocalExecutor(jobs)
