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

All of this holds on a processor with the committed results' CPU signature (``provenance.environment.cpu``,
:func:`repro.cache.cpu_signature`): numpy, OpenBLAS and the C library pick their kernels by the
instruction set, and the kernels round differently. On another processor the figure ids, every status,
every negative control's verdict, the data files' columns and lengths are still compared exactly and the
claim values within CROSS_CPU_RTOL / CROSS_CPU_ATOL, but the series are not compared (a skip says so).
Measured between the machine the results were committed on (2026-12-18, its processor not recorded then)
and an AVX-512 one (2026-12-24), the same versions of everything: tenbult1993's runs at the paper's own
"tol." (1e-3, 1e-4) and under LSODA differ by up to 42 % of a column's size at the spikes of e_ru and
17 % in p4_hat (the step sizes follow the rounding, and the trajectories the step sizes, to the
integration's accuracy: a 10,000x tighter integration moves them as much), raouf2013's by up to 1e-4 of a
column's size (its tracking errors, near their zero crossings); claim values by up to 1.3e-3 relative
(tenbult1993's fig6_p4_not_identified) and 1.5e-8 absolute (raouf2013's solver_independent, the
difference of two integrations); no status moved.
"""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from repro.cache import cpu_signature

ROOT = Path(__file__).resolve().parents[1]
PAPERS = sorted(p.stem for p in (ROOT / "conf" / "paper").glob("*.yaml") if p.stem != "all")
#: columns that are wall-clock measurements (the MPC's per-step times), not results, and the two MPC
#: solvers' difference at their tolerances (module docstring): not compared
TIMINGS = ("wall", "solve_time", "highs_rel_diff")
#: claim values on a processor other than the committed results' (module docstring): ten times the
#: largest differences measured between two machines
CROSS_CPU_RTOL, CROSS_CPU_ATOL = 1e-2, 1e-7


def _claims(metrics: dict) -> dict:
    return metrics["claims"]


@dataclass(frozen=True)
class Regenerated:
    """One paper rerun from scratch beside its committed folder."""

    key: str
    committed_dir: Path
    rerun_dir: Path
    #: data file name -> (committed, rerun) frames, read once for the tests below
    frames: dict[str, tuple[pd.DataFrame, pd.DataFrame]]

    def metrics(self) -> tuple[dict, dict]:
        """(committed, rerun) metrics.json."""
        return (json.loads((self.committed_dir / "metrics.json").read_text()),
                json.loads((self.rerun_dir / "metrics.json").read_text()))

    def committed_cpu(self) -> str:
        """The CPU signature the committed folder was regenerated on ("unknown" before it was recorded)."""
        return str(self.metrics()[0]["provenance"]["environment"].get("cpu", "unknown"))


@pytest.fixture(scope="module", params=PAPERS)
def regenerated(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Regenerated:
    """A rerun of the paper with an empty cache (once per paper for the tests below)."""
    key = request.param
    out_dir = tmp_path_factory.mktemp(key)
    out = subprocess.run([sys.executable, "-m", "repro.cli", f"paper={key}", f"results_dir={out_dir}",
                          "cache=false"], cwd=ROOT, capture_output=True, text=True, timeout=1800)
    assert out.returncode in (0, 1), out.stderr[-4000:]
    committed_dir, rerun_dir = ROOT / "results" / key, out_dir / key
    frames = {p.name: (pd.read_csv(p), pd.read_csv(rerun_dir / "data" / p.name))
              for p in sorted((committed_dir / "data").glob("*.csv.gz")) if (rerun_dir / "data" / p.name).exists()}
    return Regenerated(key, committed_dir, rerun_dir, frames)


@pytest.mark.slow
def test_paper_regenerates_as_committed(regenerated: Regenerated) -> None:
    """A rerun reproduces the committed figures, every status and control verdict, and the data files
    every figure and claim reads (their columns and lengths), on any processor."""
    committed, rerun = regenerated.metrics()
    assert rerun["figures"] == committed["figures"]
    assert {k: v["status"] for k, v in rerun["experiments"].items()} == \
        {k: v["status"] for k, v in committed["experiments"].items()}
    assert set(_claims(rerun)) == set(_claims(committed))
    for cid, old in _claims(committed).items():
        new = _claims(rerun)[cid]
        assert new["status"] == old["status"], cid
        assert new.get("controls", {}) == old.get("controls", {}), cid
    names = sorted(p.name for p in (regenerated.committed_dir / "data").glob("*.csv.gz"))
    assert names == sorted(p.name for p in (regenerated.rerun_dir / "data").glob("*.csv.gz"))
    for name in names:
        old, new = regenerated.frames[name]
        assert list(new.columns) == list(old.columns), name
        assert len(new) == len(old), name


@pytest.mark.slow
def test_claim_values_regenerate(regenerated: Regenerated) -> None:
    """Every claim's value as committed: to 1e-6 on the committed results' processor, within
    CROSS_CPU_RTOL / CROSS_CPU_ATOL on another (module docstring)."""
    committed, rerun = regenerated.metrics()
    same = regenerated.committed_cpu() == cpu_signature()
    rtol, atol = (1e-6, 1e-9) if same else (CROSS_CPU_RTOL, CROSS_CPU_ATOL)
    for cid, old in _claims(committed).items():
        if old["value"] is not None:
            np.testing.assert_allclose(_claims(rerun)[cid]["value"], old["value"], rtol=rtol, atol=atol,
                                       err_msg=cid)


@pytest.mark.slow
def test_data_regenerate(regenerated: Regenerated) -> None:
    """The committed series, on the committed results' processor (module docstring)."""
    if regenerated.committed_cpu() != cpu_signature():
        pytest.skip(f"{regenerated.key}: committed on '{regenerated.committed_cpu()}', running on "
                    f"'{cpu_signature()}': the kernels round differently, and series at the paper's tolerances "
                    "follow the rounding (statuses and claim values are compared)")
    assert regenerated.frames, regenerated.key
    for name, (old, new) in regenerated.frames.items():
        for col in old.columns:
            if any(t in col for t in TIMINGS):
                continue
            a, b = old[col].to_numpy(dtype=float), new[col].to_numpy(dtype=float)
            scale = float(np.nanmax(np.abs(a))) if np.isfinite(a).any() else 1.0
            np.testing.assert_allclose(b, a, rtol=1e-4, atol=max(1e-6 * scale, 1e-12), equal_nan=True,
                                       err_msg=f"{name}: {col}")
