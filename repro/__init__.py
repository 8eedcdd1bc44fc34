"""repro: reproductions of papers on the control of flexible robot manipulators (README.md).

The Python entry point is :mod:`repro.api` (``repro.run``, ``repro.list_papers``, ``repro.list_experiments``); it is
the command line's own path.
"""

from repro.api import Reproduction, list_experiments, list_papers, run

__all__ = ["Reproduction", "list_experiments", "list_papers", "run"]
