"""Growth experiments (the older name of :mod:`mapless.experiments`, whose API it re-exports):
``growth``, ``compare``, ``Fit``, ``plot``, ``plot_comparison``, ``fit_loglog``, ``theorem_curve``."""

from .experiments import *  # noqa: F401,F403
from .experiments import __all__  # noqa: F401
