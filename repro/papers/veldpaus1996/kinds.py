"""veldpaus1996's own experiment kind: the Floquet analysis of the perfect-tracking reference equation
(Veldpaus 1996, secs. 6-7)."""

from __future__ import annotations

import time

import numpy as np
import pandas as pd
from omegaconf import DictConfig

from repro.analysis.floquet import floquet, fundamental_matrix
from repro.analysis.reference_equation import PerfectTrackingReference
from repro.experiments import build, required
from repro.integrators.base import ProgressFn
from repro.registry import Declared, experiment_kind
from repro.results import Result

_COLUMNS = frozenset({"t", "mu1_re", "mu1_im", "mu2_re", "mu2_im"})
_SCALARS = frozenset({"period", "multipliers_re", "multipliers_im", "multipliers_abs", "monodromy",
                      "stability", "det_monodromy"})


def declare_reference_floquet(cfg: DictConfig) -> Declared:
    """The eigenvalue paths and the multipliers; builds the model and the trajectory."""
    model = build(required(cfg, "model"))
    PerfectTrackingReference(model, build(required(cfg, "trajectory")))
    return Declared(_COLUMNS, _SCALARS)


def declare_simulated_floquet(cfg: DictConfig) -> Declared:
    """As declare_reference_floquet; refuses a model whose friction is not smoothed."""
    model = build(required(cfg, "model"))
    PerfectTrackingReference(model, build(required(cfg, "trajectory")), friction=True)
    return Declared(_COLUMNS, _SCALARS)


@experiment_kind("reference_floquet", declare=declare_reference_floquet)
def reference_floquet(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """Monodromy of the reference equation linearised along the desired motion without friction, as
    the paper's eq. (12) has it (eqs. 12-14)."""
    return _floquet(cfg, name, friction=False)


@experiment_kind("simulated_floquet", declare=declare_simulated_floquet)
def simulated_floquet(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """Monodromy of the reference equation that is simulated: eq. (21) with the model's smoothed
    friction, linearised about rho = 0 along the desired motion (eq. 14's procedure)."""
    return _floquet(cfg, name, friction=True)


def _floquet(cfg: DictConfig, name: str, friction: bool) -> Result:
    """Data: the eigenvalues of the fundamental matrix Phi(t, 0) over one period (their paths end at the
    Floquet multipliers); scalars: the multipliers, their moduli, det Phi(T) and the monodromy matrix."""
    start = time.perf_counter()
    model = build(required(cfg, "model"))
    trajectory = build(required(cfg, "trajectory"))
    period = float(trajectory.period)
    ref = PerfectTrackingReference(model, trajectory, friction=friction)
    result = floquet(ref.jacobian, period)
    t = np.linspace(0.0, period, 201)
    phis = fundamental_matrix(ref.jacobian, t)
    eig = np.array([np.sort_complex(np.linalg.eigvals(p)) for p in phis])
    data = pd.DataFrame({"t": t, "mu1_re": eig[:, 0].real, "mu1_im": eig[:, 0].imag,
                         "mu2_re": eig[:, 1].real, "mu2_im": eig[:, 1].imag})
    mu = result.multipliers
    scalars = {"period": period, "multipliers_re": mu.real.tolist(), "multipliers_im": mu.imag.tolist(),
               "multipliers_abs": np.abs(mu).tolist(), "monodromy": result.monodromy.tolist(),
               "stability": result.stability,
               "det_monodromy": float(np.linalg.det(result.monodromy))}
    return Result(name, data, scalars, "ok", "", time.perf_counter() - start, period)
