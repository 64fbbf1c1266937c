"""The experiment engine: one runner, one fitter, one source of theorem curves.

- :mod:`.runner` and :mod:`.worker`: a task (a plain dict) -> a row, on an executor
  (:mod:`.executors`: this process, local processes, Dask); ``mapless bench`` (:mod:`mapless.bench`)
  and the growth experiments (:mod:`.growth`) build tasks and run them here;
- :mod:`.fit`: least squares of log ratio on log n, Student-t confidence interval (scipy);
- :mod:`.theorem`: the theorem's bound on a strategy's ratio;
- :mod:`.params`: parameters checked against their declarations;
- :mod:`.families`: the core's scene families and adversaries;
- :mod:`.vertices`: growth against |V| (§9), with Theorem 9.1's, rao-map's and cone-walk's lines.

``mapless.experiment`` is this package's growth API under its older name.
"""

from .fit import fit_loglog, fit_points, local_exponents, t_quantile
from .growth import Comparison, Entry, Fit, compare, growth, parse_ns, plot, plot_comparison
from .params import ParamError, check_params
from .runner import make_task, run_key, run_tasks
from .theorem import theorem_curve
from .vertices import VERTEX_BOUNDS, VertexGrowth, by_vertices, plot_vertices
from .worker import ratio_spl

__all__ = ["Fit", "growth", "fit_loglog", "fit_points", "local_exponents", "theorem_curve", "parse_ns", "plot",
           "t_quantile", "Entry", "Comparison", "compare", "plot_comparison", "ParamError", "check_params",
           "make_task", "run_key", "run_tasks", "ratio_spl", "VERTEX_BOUNDS", "VertexGrowth", "by_vertices",
           "plot_vertices"]
