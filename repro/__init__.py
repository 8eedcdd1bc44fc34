"""repro: reproductions of papers on the control of flexible robot manipulators (README.md).

The Python entry point is :mod:`repro.api` (``repro.run``, ``repro.papers``, ``repro.experiments``); it is
the command line's own path.
"""

from repro.api import Reproduction, experiments, papers, run

__all__ = ["Reproduction", "experiments", "papers", "run"]
