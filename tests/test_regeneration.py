"""Every paper regenerates: a rerun from scratch gives the committed results/<key>/ (CI runs this).

Compared, per paper: the figure ids, every experiment's status, every claim's status and value and its
status under each negative control, and the committed data every figure and claim reads (the series at
the committed resolution). A stale or unregenerable figure, claim or data file fails here. Data are
compared to 1e-4 relative, and absolutely to 1e-6 of the column's size but never below 1e-12: some
columns are rounding-level by construction (penafernandez_dcsv's printed fig. 6 formula, ~1e-14), and
their last digits follow the BLAS build and thread count. Wall-clock columns (the MPC's step times) are
measurements of the machine, not results, and are not compared; nor is the MPC's cross-check column
``mpc_highs_rel_diff``, the relative difference of two solvers' optima (~1e-8, each solver's own
tolerance: it moves with any change of floating-point order in the LP data; tests/controllers/test_lpv_mpc.py bounds it).
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[1]
PAPERS = sorted(p.stem for p in (ROOT / "conf" / "paper").glob("*.yaml") if p.stem != "all")
#: columns that are wall-clock measurements (the MPC's per-step times), not results, and the two MPC
#: solvers' difference at their tolerances (module docstring): not compared
TIMINGS = ("wall", "solve_time", "highs_rel_diff")


def _claims(metrics: dict) -> dict:
    return metrics["claims"]


@pytest.mark.slow
@pytest.mark.parametrize("key", PAPERS)
def test_paper_regenerates_as_committed(key: str, tmp_path: Path) -> None:
    """A rerun with an empty cache reproduces the committed figures, claims and data."""
    committed_dir = ROOT / "results" / key
    committed = json.loads((committed_dir / "metrics.json").read_text())
    out = subprocess.run([sys.executable, "-m", "repro.cli", f"paper={key}", f"results_dir={tmp_path}",
                          "cache=false"], cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert out.returncode in (0, 1), out.stderr[-4000:]
    rerun_dir = tmp_path / key
    rerun = json.loads((rerun_dir / "metrics.json").read_text())
    assert rerun["figures"] == committed["figures"]
    assert {k: v["status"] for k, v in rerun["experiments"].items()} == \
        {k: v["status"] for k, v in committed["experiments"].items()}
    assert set(_claims(rerun)) == set(_claims(committed))
    for cid, old in _claims(committed).items():
        new = _claims(rerun)[cid]
        assert new["status"] == old["status"], cid
        assert new.get("controls", {}) == old.get("controls", {}), cid
        if old["value"] is not None:
            np.testing.assert_allclose(new["value"], old["value"], rtol=1e-6, atol=1e-9, err_msg=cid)
    names = sorted(p.name for p in (committed_dir / "data").glob("*.csv.gz"))
    assert names == sorted(p.name for p in (rerun_dir / "data").glob("*.csv.gz"))
    for name in names:
        old = pd.read_csv(committed_dir / "data" / name)
        new = pd.read_csv(rerun_dir / "data" / name)
        assert list(new.columns) == list(old.columns), name
        assert len(new) == len(old), name
        for col in old.columns:
            if any(t in col for t in TIMINGS):
                continue
            a, b = old[col].to_numpy(dtype=float), new[col].to_numpy(dtype=float)
            scale = float(np.nanmax(np.abs(a))) if np.isfinite(a).any() else 1.0
            np.testing.assert_allclose(b, a, rtol=1e-4, atol=max(1e-6 * scale, 1e-12), equal_nan=True,
                                       err_msg=f"{name}: {col}")
