"""The experiment runner: specs (:mod:`.spec`), executors (:mod:`.executors`: local processes or
Dask), the SQLite results store (:mod:`.store`) and reports (:mod:`.report`).

>>> from mapless.bench import load_spec, run_bench, Store    # doctest: +SKIP
>>> spec = load_spec("bench.toml")                           # doctest: +SKIP
>>> run_bench(spec, "results.sqlite", jobs=2)                # doctest: +SKIP
"""

from .spec import Spec, SpecError, default_spec_path, load_spec, parse_spec
from .store import Store

__all__ = ["Spec", "SpecError", "load_spec", "parse_spec", "default_spec_path", "Store", "run_bench", "write_report"]


def run_bench(*args, **kwargs):  # lazy: rich is imported only when running
    from .runner import run_bench as _run

    return _run(*args, **kwargs)


def write_report(*args, **kwargs):
    from .report import write_report as _w

    return _w(*args, **kwargs)
