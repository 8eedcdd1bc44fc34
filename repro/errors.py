"""The exceptions that end a run, each with the exit status it stands for (README, "Exit codes").

    0  every experiment ran as expected and every claim evaluated holds
    1  the run completed, some claim differs from the paper
    2  bad input (a config error, an unknown key or value, a check that failed before any work)
    3  an experiment diverged or failed unexpectedly, or a figure could not be drawn
    4  an internal error (a bug): one line on stderr, the traceback saved to a file
  130  interrupted (Ctrl-C)
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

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


class InternalError(ReproError):
    """A bug or an unexpected failure outside the experiments (exit 4)."""

    exit_code = EXIT_INTERNAL


#: the label of each exit status (the ``status`` column of a sweep's sweep.csv)
STATUS = {EXIT_OK: "ok", EXIT_CLAIMS_DIFFER: "claims failed", EXIT_BAD_INPUT: "bad input",
          EXIT_EXPERIMENT_FAILED: "experiment not ok", EXIT_INTERNAL: "internal error",
          EXIT_INTERRUPTED: "interrupted"}


def one_line(text: str) -> str:
    """A message on one line (newlines and runs of blanks collapsed)."""
    return " ".join(str(text).split())


def save_traceback(exc: BaseException) -> Path | None:
    """Write the full traceback of ``exc`` to a new file in the temporary folder; its path (None when
    even that cannot be written)."""
    import tempfile
    import time
    import traceback

    text = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__))
    try:
        fd, name = tempfile.mkstemp(prefix=f"repro-traceback-{time.strftime('%Y%m%d-%H%M%S')}-",
                                    suffix=".txt")
        with os.fdopen(fd, "w") as fh:
            fh.write(f"repro {' '.join(sys.argv[1:])}\n\n{text}")
    except OSError:
        return None
    return Path(name)


def describe(exc: BaseException) -> tuple[int, str]:
    """The exit status and one-line message for an exception that ends a run (an unexpected one has its
    traceback saved to a file, named in the message)."""
    if isinstance(exc, ReproError):
        return exc.exit_code, one_line(str(exc))
    path = save_traceback(exc)
    where = f"; full traceback in {path}" if path else ""
    return EXIT_INTERNAL, one_line(f"internal error: {type(exc).__name__}: {exc}") + where
