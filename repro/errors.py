"""The exceptions that end a run, each with the exit status it stands for (README, "Exit codes").

    0  every experiment ran as expected and every claim evaluated holds
    1  the run completed, some claim differs from the paper
    2  bad input (a config error, an unknown key or value, a check that failed before any work)
    3  an experiment diverged or failed unexpectedly, or a figure could not be drawn
    4  an internal error (a bug): one line on stderr, the traceback saved to a file
  130  interrupted (Ctrl-C)
"""

from __future__ import annotations

EXIT_OK = 0
EXIT_CLAIMS_DIFFER = 1
EXIT_BAD_INPUT = 2
EXIT_EXPERIMENT_FAILED = 3
EXIT_INTERNAL = 4
EXIT_INTERRUPTED = 130


class ReproError(Exception):
    """An error that ends a run with ``exit_code`` and a one-line message (no traceback)."""

    exit_code = EXIT_INTERNAL


class UserError(ReproError):
    """Bad input: the message says what is wrong and what exists; no traceback is shown."""

    exit_code = EXIT_BAD_INPUT
