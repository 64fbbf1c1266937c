"""Subcommand ``mapless experiment growth`` (registered in cli.py): fit how a strategy's ratio
grows with n, with a confidence interval, and draw it beside the theorem's curve."""

from __future__ import annotations

import argparse
import json

from .cli import EXIT_FAIL, CliError, _write_text, command, parse_params
from .errors import MaplessError


def _experiment_args(p: argparse.ArgumentParser) -> None:
    p.add_argument("kind", choices=["growth"], help="the experiment")
    p.add_argument("--strategy", required=True)
    p.add_argument("--family", required=True, help="a scene family, or adversary:py-wall")
    p.add_argument("--n", required=True, help="values of n: 16..65536 (doublings) or 16,64,256")
    p.add_argument("--per-octave", type=int, default=1, help="points per doubling of n for a range")
    p.add_argument("--seeds", type=int, default=5, help="scenes per n (adversaries: one run per n)")
    p.add_argument("--sensor", default="tactile", choices=["tactile", "vision"])
    p.add_argument("--param", action="append", default=[], metavar="K=V", help="a strategy parameter")
    p.add_argument("--family-param", action="append", default=[], metavar="K=V", help="a family parameter")
    p.add_argument("--level", type=float, default=0.95, help="confidence level of the exponent's interval")
    p.add_argument("-o", "--out", help="the plot (.png or .svg)")
    p.add_argument("--json", dest="json_out", help="write the fit as JSON")


@command("experiment", "growth: fit the exponent of ratio against n, plot it beside the theorem", _experiment_args)
def cmd_experiment(args: argparse.Namespace) -> int:
    from . import experiment

    try:
        ns = experiment.parse_ns(args.n, args.per_octave)
    except ValueError as e:
        raise CliError("--n", str(e)) from None
    from .api import strategies

    known = [s["name"] for s in strategies()]
    if args.strategy not in known:
        raise CliError("--strategy", f"unknown strategy {args.strategy!r} (known: {', '.join(known)})")
    params = parse_params(args.param)
    fparams = parse_params(args.family_param)
    try:
        fit = experiment.growth(args.strategy, args.family, ns, seeds=args.seeds, sensor=args.sensor,
                                params=params, family_params=fparams, level=args.level)
    except MaplessError as e:
        raise CliError(args.family, str(e)) from None
    except RuntimeError as e:  # a run that did not reach its target: the fit would be meaningless
        print(f"mapless: {e}")
        return EXIT_FAIL
    print(fit.summary())
    print("n, mean ratio, local exponent to the next n:")
    means = [sum(r) / len(r) if r else float("nan") for r in fit.ratios]
    for i, n in enumerate(fit.ns):
        loc = f"{fit.local_exponents[i]:.3f}" if i < len(fit.local_exponents) else ""
        print(f"  {n:g}\t{means[i]:.4g}\t{loc}")
    if args.json_out:
        _write_text(args.json_out, json.dumps(fit.to_dict(), indent=2))
    if args.out:
        try:
            experiment.plot(fit, args.out)
        except OSError as e:
            raise CliError(args.out, e.strerror or str(e)) from None
        print(f"plot: {args.out}")
    return 0
