"""The committed form of a Result (results/<key>/data/): what a reader needs, small enough for git.

Only the columns that the paper's figures and claims read, at most :data:`MAX_ROWS` samples (an even
stride that keeps the last sample), six significant digits, gzip-compressed CSV (deterministic: no
time stamp in the header), and the scalars and status as JSON. Claims are always computed from the
full-resolution Result of the run; figures of a partial run may be drawn from the committed data.
"""

from __future__ import annotations

import gzip
import io
import json
from pathlib import Path
from typing import Iterable

import numpy as np
import pandas as pd

from repro.results import Result, to_json

MAX_ROWS = 2000
FLOAT_FORMAT = "%.6g"


def compact(result: Result, columns: Iterable[str] | None, max_rows: int = MAX_ROWS) -> pd.DataFrame:
    """The committed table: ``t`` and ``columns`` (all when None), at most ``max_rows`` rows."""
    data = result.data
    if columns is not None:
        keep = ["t"] + sorted(c for c in set(columns) if c != "t" and c in data.columns)
        data = data[[c for c in keep if c in data.columns]]
    n = len(data)
    if n > max_rows:
        stride = int(np.ceil(n / max_rows))
        index = np.unique(np.append(np.arange(0, n, stride), n - 1))
        data = data.iloc[index]
    return data.reset_index(drop=True)


def csv_gz_bytes(frame: pd.DataFrame) -> bytes:
    """The gzip-compressed CSV of ``frame`` (no time stamp: equal data give equal bytes)."""
    text = frame.to_csv(index=False, float_format=FLOAT_FORMAT).encode()
    buffer = io.BytesIO()
    with gzip.GzipFile(fileobj=buffer, mode="wb", mtime=0, compresslevel=9) as fh:
        fh.write(text)
    return buffer.getvalue()


def save_committed(result: Result, folder: Path, columns: Iterable[str] | None) -> None:
    """Write ``data/<id>.csv.gz`` and ``data/<id>.json`` under ``folder``."""
    data_dir = folder / "data"
    data_dir.mkdir(parents=True, exist_ok=True)
    for stale in (data_dir / f"{result.experiment}.csv",):
        stale.unlink(missing_ok=True)
    (data_dir / f"{result.experiment}.csv.gz").write_bytes(csv_gz_bytes(compact(result, columns)))
    meta = {"experiment": result.experiment, "scalars": result.scalars, **result.summary(),
            "rows_full": len(result.data)}
    (data_dir / f"{result.experiment}.json").write_text(to_json(meta))


def load_committed(folder: Path, experiment: str) -> Result | None:
    """A committed Result (compact data), or None when it is missing or unreadable."""
    csv, meta = folder / "data" / f"{experiment}.csv.gz", folder / "data" / f"{experiment}.json"
    try:
        info = json.loads(meta.read_text())
        data = pd.read_csv(csv, compression="gzip")
    except (OSError, ValueError, EOFError, pd.errors.ParserError, pd.errors.EmptyDataError):
        return None
    if not isinstance(info, dict):
        return None
    return Result(experiment, data, info.get("scalars") or {}, info.get("status", "ok"),
                  info.get("message", ""), float(info.get("wall_s") or 0.0),
                  float(info.get("sim_s") or 0.0), str(info.get("expect", "ok")))
