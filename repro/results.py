"""Results: data (a DataFrame of time series plus scalars) and how they are stored.

Figures and claims read Results only; re-plotting never re-simulates. A results folder is replaced
atomically: everything is written into a sibling temporary folder which is then swapped in, so an
interrupted run leaves the previous results whole.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd


@dataclass(frozen=True)
class Result:
    """The outcome of one experiment.

    ``data`` holds time series (a ``t`` column [s] first), ``scalars`` named numbers; ``status`` is
    ``ok``, ``diverged`` (stopped at ``sim_s``) or ``failed`` (an error, in ``message``); ``expect`` is
    what the experiment declares (``diverged`` when its point is to diverge).
    """

    experiment: str
    data: pd.DataFrame
    scalars: dict[str, Any] = field(default_factory=dict)
    status: str = "ok"
    message: str = ""
    wall_s: float = 0.0  # [s] wall-clock time of the run
    sim_s: float = 0.0  # [s] simulated time reached
    expect: str = "ok"

    @property
    def ok(self) -> bool:
        """True when the experiment ran to its end."""
        return self.status == "ok"

    @property
    def as_expected(self) -> bool:
        """True when the run ended as its experiment declares (to its end, or diverged if expected)."""
        return self.status == self.expect

    @property
    def usable(self) -> bool:
        """True when claims may read it: it ran to its end, or diverged as expected."""
        return self.status == "ok" or (self.status == "diverged" and self.expect == "diverged")

    def summary(self) -> dict[str, Any]:
        """The ``experiments`` entry of metrics.json."""
        return {"status": self.status, "expect": self.expect, "wall_s": round(self.wall_s, 3),
                "sim_s": round(self.sim_s, 6), "message": self.message}


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return _jsonable(value.item())
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (np.floating, float)):
        v = float(value)
        return v if math.isfinite(v) else None
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.bool_,)):
        return bool(value)
    return value


def to_json(value: Any) -> str:
    """JSON text with numpy values converted and non-finite numbers as null."""
    return json.dumps(_jsonable(value), indent=2, sort_keys=False) + "\n"


def save_result(result: Result, folder: Path) -> None:
    """Write ``data/<id>.csv`` and ``data/<id>.json`` (scalars and status) under ``folder``."""
    data_dir = folder / "data"
    data_dir.mkdir(parents=True, exist_ok=True)
    result.data.to_csv(data_dir / f"{result.experiment}.csv", index=False, float_format="%.10g")
    meta = {"experiment": result.experiment, "scalars": result.scalars, **result.summary()}
    (data_dir / f"{result.experiment}.json").write_text(to_json(meta))


def load_result(folder: Path, experiment: str) -> Result | None:
    """Read a stored Result, or None when it is missing or unreadable."""
    csv, meta = folder / "data" / f"{experiment}.csv", folder / "data" / f"{experiment}.json"
    try:
        info = json.loads(meta.read_text())
        data = pd.read_csv(csv)
    except (OSError, ValueError, pd.errors.ParserError):
        return None
    if not isinstance(info, dict):
        return None
    return Result(experiment, data, info.get("scalars") or {}, info.get("status", "ok"),
                  info.get("message", ""), float(info.get("wall_s") or 0.0),
                  float(info.get("sim_s") or 0.0))


class AtomicFolder:
    """Write a folder's new content beside it, then swap it in (``with AtomicFolder(path) as tmp:``).

    ``keep=True`` starts the temporary folder as a copy of the current content (for partial updates).
    On an exception the temporary folder is removed and the old content stays.
    """

    def __init__(self, target: Path, keep: bool = False) -> None:
        self.target = Path(target)
        self.keep = keep
        self.tmp: Path | None = None

    def __enter__(self) -> Path:
        self.target.parent.mkdir(parents=True, exist_ok=True)
        self.tmp = Path(tempfile.mkdtemp(prefix=f".{self.target.name}.new-", dir=self.target.parent))
        if self.keep and self.target.is_dir():
            shutil.copytree(self.target, self.tmp, dirs_exist_ok=True)
        return self.tmp

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        assert self.tmp is not None
        if exc_type is not None:
            shutil.rmtree(self.tmp, ignore_errors=True)
            return
        old = None
        if self.target.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{self.target.name}.old-", dir=self.target.parent))
            os.replace(self.target, old / self.target.name)
        os.replace(self.tmp, self.target)
        if old is not None:
            shutil.rmtree(old, ignore_errors=True)
