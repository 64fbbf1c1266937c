"""The ``worst`` subcommand: search a family's scene space for a strategy's worst scene
(:mod:`mapless.worst`)."""

from __future__ import annotations

import argparse
import sys

from . import command
from .common import EXIT_FAIL, EXIT_OK, CliError, parse_params
from .experiment import _sensor


def _args(p: argparse.ArgumentParser) -> None:
    p.add_argument("--strategy", required=True, metavar="NAME")
    p.add_argument("-p", "--param", action="append", default=[], metavar="K=V", help="a strategy parameter (repeatable)")
    p.add_argument("--sensor", default="tactile", type=_sensor, metavar="S", help="tactile (default), vision or vision:range=R")
    p.add_argument("--family", required=True, metavar="FAMILY", help="the scene family the search starts from")
    p.add_argument("--family-param", action="append", default=[], metavar="K=V",
                   help="a family parameter, fixed during the search (repeatable)")
    p.add_argument("--n", type=float, required=True, metavar="N", help="the family's n (start-target distance)")
    p.add_argument("--evals", type=int, required=True, metavar="K", help="candidates to run (invalid ones not counted)")
    p.add_argument("--objective", choices=["ratio", "bound"], default="ratio",
                   help="maximise R(S)/d(S) (default) or that divided by the strategy's theorem bound at n")
    p.add_argument("--seed", type=int, default=0, metavar="S", help="seeds the family scenes, CMA-ES and the moves")
    p.add_argument("--db", default="results.sqlite", metavar="FILE", help="SQLite results store (default: results.sqlite)")
    p.add_argument("--out", default="worst", metavar="DIR", help="where the best scenes go as scene files (default: worst/)")
    p.add_argument("--keep", type=int, default=3, metavar="K", help="how many best scenes to write (default 3)")
    p.add_argument("--jobs", "-j", type=int, default=None, metavar="N", help="worker processes (default: one per core)")
    p.add_argument("--dask", default=None, metavar="tcp://HOST:PORT|local", help="run the candidates on a Dask cluster")
    p.add_argument("--dask-timeout", type=float, default=30.0, metavar="S")
    p.add_argument("--resume", action="store_true", help="go on with this search if the store holds it (after a kill)")
    p.add_argument("--max-distance", type=float, default=None, metavar="D", help="each run's distance budget")
    p.add_argument("--popsize", type=int, default=6, metavar="L", help="candidates per generation (default 6)")
    p.add_argument("--moves", choices=["lattice", "structural"], default="lattice",
                   help="local moves: lattice (move/resize/add/remove; default) or structural (those and copy/row/extend/align/close)")
    p.add_argument("--also-family", action="append", default=[], metavar="FAMILY",
                   help="another family whose scenes join the start (repeatable)")
    p.add_argument("--quiet", "-q", action="store_true", help="no line per generation")


@command("worst", "search a family's scenes for a strategy's worst ratio (CMA-ES + lattice moves)", _args)
def cmd_worst(args: argparse.Namespace) -> int:
    from ..bench.store import StoreError
    from ..experiments.executors import ExecutorError
    from ..worst import WorstConfig, WorstError, search
    from .experiment import _check_params, _check_family
    from .. import experiment

    if args.evals < 1:
        raise CliError("--evals", f"expected a positive number, got {args.evals}")
    if args.jobs is not None and args.jobs < 1:
        raise CliError("--jobs", f"expected a positive number of workers, got {args.jobs}")
    if args.popsize < 2:
        raise CliError("--popsize", f"expected 2 or more, got {args.popsize}")
    if not args.n > 0:
        raise CliError("--n", f"expected a positive n, got {args.n:g}")
    params = parse_params(args.param)
    fparams = parse_params(args.family_param)
    _check_family(args.family, [args.n], fparams)
    if args.family.startswith("adversary:"):
        raise CliError("--family", f"{args.family} builds its scene during the run: search a scene family instead")
    _check_params([experiment.Entry(args.strategy, params)], args.sensor, args.family, [args.n], fparams)
    budget = {"max_distance": args.max_distance} if args.max_distance is not None else None
    cfg = WorstConfig(strategy=args.strategy, family=args.family, n=float(args.n), evals=args.evals, params=params,
                      sensor=args.sensor, family_params=fparams, seed=args.seed, objective=args.objective,
                      budget=budget, popsize=args.popsize, mu=max(1, args.popsize // 2), moves=args.moves, also_families=list(args.also_family))
    log = (lambda s: None) if args.quiet else (lambda s: print(s, file=sys.stderr))
    try:
        res = search(cfg, args.db, jobs=args.jobs, dask=args.dask, resume=args.resume, out_dir=args.out,
                     keep=args.keep, log=log, dask_timeout=args.dask_timeout)
    except (WorstError, StoreError) as e:
        raise CliError(args.db, str(e)) from None
    except ExecutorError as e:
        raise CliError("--dask" if args.dask else None, str(e)) from None
    bound = f"; theorem bound at n = {args.n:g}: {res.bound:.4g}" if res.bound is not None else ""
    print(f"search {res.search_id}: {res.stopped}; {res.proposed} proposed, {res.evaluated} run "
          f"({res.reused} from the store), {res.invalid} invalid, {res.unreachable} unreachable, "
          f"{res.unreached} not reached{bound}; {res.seconds:.1f} s")
    for rank, (e, f) in enumerate(zip(res.best, res.files or [None] * len(res.best)), 1):
        b = f" = {e.ratio / res.bound:.4g} x bound" if res.bound else ""
        print(f"  {rank}. ratio {e.ratio:.4g}{b}  candidate {e.idx} ({e.phase}: {e.move[:60]})" + (f"  -> {f}" if f else ""))
    return EXIT_FAIL if res.unreached else EXIT_OK
