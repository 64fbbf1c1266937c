"""Subcommand ``mapless experiment growth`` (registered in mapless.cli): fit how a strategy's ratio
grows with n, with a confidence interval, and draw it beside the theorem's curve."""

from __future__ import annotations

import argparse
import json
import math

from . import command
from .common import EXIT_FAIL, CliError, parse_params, write_text
from ..errors import MaplessError
from ..experiments.executors import ExecutorError


def _experiment_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("kind", choices=["growth"], help="the experiment")
    p.add_argument("--strategy", required=True)
    p.add_argument("--family", required=True, help="a scene family (2-D or 3-D), or adversary:NAME (py-wall, rings6, maze7, cuboid3)")
    p.add_argument("--n", required=True, help="values of n: 16..65536 (doublings) or 16,64,256")
    p.add_argument("--per-octave", type=int, default=1, help="points per doubling of n for a range")
    p.add_argument("--seeds", type=int, default=5, help="scenes per n (adversaries: one run per n)")
    p.add_argument("--sensor", default="tactile", type=_sensor, metavar="tactile|vision|vision:range=R")
    p.add_argument("--param", "-p", action="append", default=[], metavar="K=V", help="a strategy parameter")
    p.add_argument("--family-param", action="append", default=[], metavar="K=V", help="a family parameter")
    p.add_argument("--level", type=float, default=0.95, help="confidence level of the exponent's interval")
    p.add_argument("--versus", action="append", default=[], metavar="NAME[:K=V,...]",
                   help="another strategy on the same scenes (d(S) computed once per scene): fits both "
                        "and reports walked/walked per n; repeatable")
    p.add_argument("--jobs", type=int, default=1, help="local processes for the scenes (with --versus)")
    p.add_argument("--max-distance", type=float, help="budget per run: distance (default: the core's for the scene)")
    p.add_argument("--max-motions", type=int, help="budget per run: motions")
    p.add_argument("--by", choices=["n", "vertices"], default="n",
                   help="x-axis: n (log-log exponent fit) or vertices: |V|, the obstacle vertex count (§9: linear fit, "
                        "with the paper's lines in |V|)")
    p.add_argument("--bound", action="append", choices=["9.1", "2V", "50.4V"], default=None,
                   help="with --by vertices: a line to draw, (|V|-10)/6, 2|V| or 50.4|V| (repeatable; default 9.1 "
                        "and the bound of each §9 strategy run)")
    p.add_argument("--measure", choices=["ratio", "ratio-upper", "per-n"], default="ratio",
                   help="what to fit: ratio = walked/d(S) (walked/upper of a 3-D bracket), ratio-upper = walked/lower "
                        "(3-D), per-n = walked/n (against the straight-line bound; 3-D prisms have no optimum)")
    p.add_argument("-o", "--out", help="the plot (.png or .svg)")
    p.add_argument("--json", dest="json_out", help="write the fit as JSON")


@command("experiment", "growth: fit the exponent of ratio against n, plot it beside the theorem", _experiment_args)
def cmd_experiment(args: argparse.Namespace) -> int:
    from .. import experiments as experiment

    try:
        ns = experiment.parse_ns(args.n, args.per_octave)
    except ValueError as e:
        raise CliError("--n", str(e)) from None
    if len(set(ns)) < 2:
        raise CliError("--n", f"an exponent needs at least two values of n, got {args.n}")
    known = list(_infos(args.family))
    if not _known(args.strategy, known, "--strategy"):
        raise CliError("--strategy", f"unknown strategy {args.strategy!r} (known: {', '.join(known)})")
    params = parse_params(args.param)
    fparams = parse_params(args.family_param)
    if args.family.startswith("adversary:") and fparams:
        raise CliError("--family-param", f"{args.family} takes no parameters (got {', '.join(sorted(fparams))})")
    _check_family(args.family, ns, fparams)
    budget = {k: v for k, v in (("max_distance", args.max_distance), ("max_motions", args.max_motions)) if v is not None}
    for k, v in budget.items():
        if not v > 0:
            raise CliError("--" + k.replace("_", "-"), f"expected a positive number, got {v:g}")
    if args.measure != "ratio" and (args.versus or args.by == "vertices"):
        raise CliError("--measure", "ratio-upper and per-n are fitted by a single-strategy growth (no --versus, --by n)")
    if args.by == "vertices":
        return _by_vertices(args, known, params, fparams, budget)
    if args.bound:
        raise CliError("--bound", "lines in |V| are drawn with --by vertices")
    if args.versus:
        return _compare(args, ns, known, params, fparams, budget)
    _check_params([experiment.Entry(args.strategy, params)], args.sensor, args.family, ns, fparams)
    try:
        fit = experiment.growth(args.strategy, args.family, ns, seeds=args.seeds, sensor=args.sensor,
                                params=params, family_params=fparams, level=args.level, budget=budget or None,
                                measure=args.measure)
    except MaplessError as e:
        raise CliError(args.family, str(e)) from None
    except ExecutorError as e:  # a worker process died (runs that fail are kept in fit.failures)
        print(f"mapless: {e}")
        return EXIT_FAIL
    print(fit.summary())
    for w in fit.windows():
        th = f" (theorem {w['theorem_exponent']:.3f})" if w["theorem_exponent"] is not None else ""
        print(f"  exponent on n = {w['n_lo']:g}..{w['n_hi']:g}: {w['exponent']:.3f} [{w['ci'][0]:.3f}, {w['ci'][1]:.3f}]{th}")
    print("n, mean ratio, local exponent to the next n:")
    means = [sum(r) / len(r) if r else float("nan") for r in fit.ratios]
    for i, n in enumerate(fit.ns):
        loc = f"{fit.local_exponents[i]:.3f}" if i < len(fit.local_exponents) else ""
        print(f"  {n:g}\t{means[i]:.4g}\t{loc}")
    code = _save(args, fit.to_dict(), lambda path: experiment.plot(fit, path), math.isfinite(fit.exponent))
    return _report_failures(fit.failures, code)


def _compare(args: argparse.Namespace, ns, known, params, fparams, budget) -> int:
    from .. import experiments as experiment

    entries = _entries(args, known, params)
    _check_params(entries, args.sensor, args.family, ns, fparams)
    if args.jobs < 1:
        raise CliError("--jobs", f"expected a positive number of processes, got {args.jobs}")

    def progress(done: int, total: int) -> None:
        if done == total or done % max(1, total // 10) == 0:
            print(f"  scenes done: {done}/{total}", flush=True)

    cmp = _engine(args, lambda: experiment.compare(entries, args.family, ns, seeds=args.seeds, sensor=args.sensor,
                                                   family_params=fparams, level=args.level, jobs=args.jobs,
                                                   progress=progress, budget=budget or None))
    if cmp is None:
        return EXIT_FAIL
    print(cmp.summary())
    head = "n\t" + "\t".join(f"ratio {e.label}" for e in entries) + "".join(
        f"\twalked {entries[0].label} / {e.label}" for e in entries[1:])
    print(head)
    for i, n in enumerate(cmp.ns):
        cells = [f"{sum(r) / len(r):.4g}" if r else "nan" for r in (f.ratios[i] for f in cmp.fits)]
        for e in range(1, len(entries)):
            q = [a / b for a, b in zip(cmp.walked[0][i], cmp.walked[e][i]) if a is not None and b]
            cells.append(f"{sum(q) / len(q):.3f}" if q else "nan")
        print(f"{n:g}\t" + "\t".join(cells))
    print(f"{cmp.seconds:.0f} s")
    code = _save(args, cmp.to_dict(), lambda path: experiment.plot_comparison(cmp, path),
                 any(math.isfinite(f.exponent) for f in cmp.fits))
    return _report_failures(cmp.failures, code)


def _engine(args: argparse.Namespace, work):
    """``work()``, its bad input as a CliError naming the family; None (after saying so) when a
    worker process died."""
    try:
        return work()
    except MaplessError as e:
        raise CliError(args.family, str(e)) from None
    except ExecutorError as e:
        print(f"mapless: {e}")
        return None


def _entries(args: argparse.Namespace, known, params):
    from .. import experiments as experiment

    entries = [experiment.Entry(args.strategy, params)]
    for spec in args.versus:
        try:
            e = experiment.Entry.parse(spec)
        except ValueError as err:
            raise CliError("--versus", str(err)) from None
        if not _known(e.strategy, known, "--versus"):
            raise CliError("--versus", f"unknown strategy {e.strategy!r} (known: {', '.join(known)})")
        entries.append(e)
    return entries


def _by_vertices(args: argparse.Namespace, known, params, fparams, budget) -> int:
    """--by vertices: ratio against |V| for the strategy and each --versus on the same scenes."""
    from .. import experiments as experiment
    from ..experiments import vertices

    ns = experiment.parse_ns(args.n, args.per_octave)
    entries = _entries(args, known, params)
    _check_params(entries, args.sensor, args.family, ns, fparams)
    if args.jobs < 1:
        raise CliError("--jobs", f"expected a positive number of processes, got {args.jobs}")
    g = _engine(args, lambda: vertices.by_vertices(entries, args.family, ns, seeds=args.seeds, sensor=args.sensor,
                                                   family_params=fparams, jobs=args.jobs, budget=budget or None))
    if g is None:
        return EXIT_FAIL
    print(g.summary())
    print("|V|\t(|V|-10)/6\t" + "\t".join(f"mean ratio {e.label} [min, max] (runs)" for e in entries))
    rows: dict = {}
    for e in range(len(entries)):
        for v, m, lo, hi, k in g.by_v(e):
            rows.setdefault(v, {})[e] = f"{m:.4g} [{lo:.4g}, {hi:.4g}] ({k})"
    for v in sorted(rows):
        print(f"{v}\t{(v - 10) / 6:.4g}\t" + "\t".join(rows[v].get(e, "-") for e in range(len(entries))))
    print(f"{g.seconds:.0f} s")
    code = _save(args, g.to_dict(), lambda path: vertices.plot_vertices(g, path, args.bound),
                 any(g.points))
    return _report_failures(g.failures, code)


def _known(name: str, registered, opt: str) -> bool:
    """A registered strategy, or a Python strategy reference that loads (module:Class)."""
    from .. import pystrategy
    from ..errors import ConfigError

    try:
        return pystrategy.known(name, registered)
    except ConfigError as e:
        raise CliError(opt, str(e)) from None


def _infos(family: str):
    """The registered strategies that run on the family's scenes, by name: the 3-D registry
    (``_core.strategies3()``: spiral, greedy, …) for a 3-D family or adversary, else the 2-D one.
    An unknown family gives the 2-D list (``_check_family`` then names the error)."""
    from ..api import strategies, strategies3
    from ..experiments import families

    try:
        three = families.get(family).dim == 3
    except (families.FamilyError, MaplessError):
        three = False
    return {s["name"]: s for s in (strategies3() if three else strategies())}


def _check_family(family: str, ns, fparams) -> None:
    """A bad family or family parameter fails here, before any run: its declared parameters,
    then the smallest scene."""
    from ..experiments import families

    try:
        fam = families.get(family)
        if not fam.adversary:
            fam.generate(float(min(ns)), 0, fparams)
    except families.FamilyError as e:
        raise CliError(family, e.line) from None
    except MaplessError as e:
        raise CliError(family, str(e)) from None


def _sensor(s: str) -> str:
    """argparse type of --sensor: vision, tactile or vision:range=R (bad: exit 2, one line)."""
    from ..bench.spec import sensor_error

    bad = sensor_error(s)
    if bad:
        raise argparse.ArgumentTypeError(bad)
    return s


def _check_params(entries, sensor: str, family: str, ns, fparams) -> None:
    """Every entry's parameters against the strategy's declarations, and that it can run on the
    family at all: a strategy that refuses the smallest scene without moving (e.g. wall-sweep on
    a point target) is bad input, not a run that failed."""
    from .. import _core, pystrategy
    from ..experiments import ParamError, check_params

    infos = _infos(family)
    small = None if family.startswith("adversary:") else json.dumps(_core.generate(family, float(min(ns)), 0, json.dumps(fparams)))
    for k, e in enumerate(entries):
        opt = "--param" if k == 0 else "--versus"
        info = infos[e.strategy] if e.strategy in infos else pystrategy.info(e.strategy)
        try:
            check_params(f"strategy {e.strategy}", info["params"], e.params)
        except ParamError as err:
            raise CliError(opt, err.line()) from None
        if sensor.split(":")[0] not in info["sensors"]:  # vision:range=R is vision
            raise CliError(opt if k else "--strategy", f"strategy {e.strategy} does not take the {sensor} sensor "
                                                       f"(it takes: {', '.join(info['sensors'])})")
        if small is not None:
            try:
                r = pystrategy.run(small, e.strategy, sensor, json.dumps(e.params), 0, None, None, False)
            except MaplessError as err:
                raise CliError(opt if k else "--strategy", str(err)) from None
            if not r.get("reached") and r.get("motions", 0) == 0:
                raise CliError(opt if k else "--strategy", f"{e.label} cannot run on {family}: {r.get('reason')}")


def _save(args: argparse.Namespace, data, draw, drawable: bool = True) -> int:
    """--json and -o of both modes (no plot when too few runs reached to fit anything)."""
    if args.json_out:
        write_text(args.json_out, json.dumps(data, indent=2))
    if args.out and not drawable:
        print(f"no plot ({args.out}): too few runs reached the target to fit")
    elif args.out:
        try:
            draw(args.out)
        except OSError as e:
            raise CliError(args.out, e.strerror or str(e)) from None
        print(f"plot: {args.out}")
    return 0


def _report_failures(failures, code: int) -> int:
    """Runs that did not reach the target were left out of the fits: list them, exit 1."""
    for f in failures:
        print(f"failed: {f}")
    if failures:
        print(f"mapless: {len(failures)} run(s) did not reach the target; the fits use the others")
        return EXIT_FAIL
    return code
