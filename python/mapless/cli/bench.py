"""The ``bench``, ``export`` and ``report`` subcommands (registered in ``mapless.cli.COMMANDS``)."""

from __future__ import annotations

import argparse
import os
import sqlite3
import sys
import warnings

from . import command
from .common import EXIT_FAIL, EXIT_OK, CliError


def _bench_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("spec", metavar="SPEC.toml", nargs="?", default=None,
                   help="the experiment spec (default: the spec shipped with mapless, as --default)")
    p.add_argument("--default", action="store_true", help="run the default spec shipped with mapless")
    p.add_argument("--db", default="results.sqlite", metavar="FILE", help="SQLite results store (default: results.sqlite)")
    p.add_argument("--jobs", "-j", type=int, default=None, metavar="N", help="worker processes (default: one per core)")
    p.add_argument("--dask", default=None, metavar="tcp://HOST:PORT|local",
                   help="run on a Dask cluster (`local`: start a LocalCluster on 127.0.0.1)")
    p.add_argument("--dask-timeout", type=float, default=30.0, metavar="S",
                   help="seconds to wait for the Dask scheduler (default 30)")
    p.add_argument("--resume", action="store_true", help="run only what the store does not hold yet")
    p.add_argument("--report", default=None, metavar="FILE.html|FILE.md", help="write the report when done")
    p.add_argument("--no-progress", dest="progress", action="store_false", default=None, help="no progress bar")
    p.add_argument("--print-default", action="store_true", help="print the default spec and exit")


def _load(path: str):
    from ..bench.spec import SpecError, load_spec

    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            spec = load_spec(path)
        except OSError as e:
            raise CliError(path, e.strerror or str(e)) from None
        except UnicodeDecodeError as e:
            raise CliError(path, f"not a text file ({e.reason})") from None
        except SpecError as e:
            raise CliError(path, str(e)) from None
    for w in caught:
        print(f"mapless: warning: {path}: {w.message}", file=sys.stderr)
    return spec


@command("bench", "run an experiment spec (strategies x scenes x seeds) into a SQLite store", _bench_args)
def cmd_bench(args: argparse.Namespace) -> int:
    from ..experiments.executors import ExecutorError
    from ..bench.runner import BenchError, run_bench
    from ..bench.spec import default_spec_path
    from ..bench.store import StoreError

    if args.print_default:
        with open(default_spec_path(), encoding="utf-8") as f:
            sys.stdout.write(f.read())
        return EXIT_OK
    if args.spec and args.default:
        raise CliError(None, "give a SPEC.toml or --default, not both")
    if args.jobs is not None and args.jobs < 1:
        raise CliError("--jobs", f"expected a positive number of workers, got {args.jobs}")
    path = args.spec or default_spec_path()
    spec = _load(path)
    try:
        res = run_bench(spec, args.db, jobs=args.jobs, dask=args.dask, resume=args.resume, progress=args.progress,
                        dask_timeout=args.dask_timeout)
    except (BenchError, StoreError) as e:
        raise CliError(args.db, str(e)) from None
    except ExecutorError as e:
        raise CliError("--dask" if args.dask else None, str(e)) from None
    if args.report:
        _write_report(args.db, args.report, "md" if args.report.endswith(".md") else "html")
    return EXIT_FAIL if res.errors else EXIT_OK


def _export_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("db", metavar="DB")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--csv", metavar="OUT.csv")
    g.add_argument("--parquet", metavar="OUT.parquet")


def _open(db: str):
    from ..bench.store import Store, StoreError

    try:
        return Store(db, readonly=True)
    except OSError as e:
        raise CliError(db, e.strerror or str(e)) from None
    except StoreError as e:
        raise CliError(db, str(e)) from None


@command("export", "write a results store's runs as CSV or Parquet", _export_args)
def cmd_export(args: argparse.Namespace) -> int:
    from ..bench.store import StoreError

    out = args.csv or args.parquet
    with _open(args.db) as store:
        try:
            d = os.path.dirname(out)
            if d:
                os.makedirs(d, exist_ok=True)
            n = store.export_csv(out) if args.csv else store.export_parquet(out)
        except OSError as e:
            raise CliError(out, e.strerror or str(e)) from None
        except StoreError as e:
            raise CliError(out, str(e)) from None
        except sqlite3.Error as e:
            raise CliError(args.db, f"cannot read the store ({e})") from None
    print(f"{n} runs -> {out}")
    return EXIT_OK


def _report_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("db", metavar="DB")
    p.add_argument("-o", "--out", required=True, metavar="report.html|report.md")
    p.add_argument("--format", choices=["html", "md"], default=None, help="default: from the file's extension (html)")


def _write_report(db: str, out: str, fmt: str) -> None:
    from ..bench.report import write_report

    from ..bench.store import StoreError

    with _open(db) as store:
        try:
            write_report(store, out, fmt)
        except OSError as e:
            raise CliError(out, e.strerror or str(e)) from None
        except (StoreError, sqlite3.Error) as e:  # a store damaged past what opening it checks
            raise CliError(db, f"cannot read the store ({e})") from None
    print(f"report -> {out}")


@command("report", "write an HTML page (plots embedded) or Markdown tables from a results store", _report_args)
def cmd_report(args: argparse.Namespace) -> int:
    fmt = args.format or ("md" if args.out.endswith(".md") else "html")
    _write_report(args.db, args.out, fmt)
    return EXIT_OK
