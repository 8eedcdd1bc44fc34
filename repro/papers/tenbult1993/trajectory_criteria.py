"""The desired-trajectory criteria of Tenbult (1993), read from the printed axes (issue 16).

Eq. (3.3), the simulations' desired trajectory, is lost in the scan. The sinusoid family of ch. 4 (4.2),
q_sd = 1 + A_s sin(w_s t), q_ed = A_e sin(w_e t), is scored here only by printed evidence that no claim
reads (papers/tenbult1993/NOTES.md, "Desired trajectory"):

- ``e_r``: max |e_rs|, |e_re|, |e_ru| from t = 0 over the 0-20 s panels of figs. 4, 6, 8, 12 within the
  printed +-0.5;
- ``input``: max |F|, |M| over the 0-20 s panels of figs. 8, 12, 14 within the printed +-100 N m;
- ``estimates``: every p^_i of the saturated fig. 16 run within the printed estimate axis -20 .. 40;
- ``excitation``: the smallest eigenvalue of the normalised information matrix of p1, p2, p3 on the
  desired motion (the link rows of W(q_d, q_d', q_d', q_d'')), at least ``EXCITATION_MIN``: enough q_s
  excursion that q_s^2, q_s and 1 are told apart, so p1, p2 and p3 are identifiable separately.

A violation is measured as value / bound - 1 (> 0 when violated).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from repro.models.rt_robot import RTRobot
from repro.results import Result
from repro.trajectories.sinusoid import Sinusoid

E_R_BOUND = 0.5  # [m/s, rad/s] figs. 4, 6, 8, 12, reference velocity error panels
INPUT_BOUND = 100.0  # [N, N m] figs. 8, 12, 14, input panels
ESTIMATE_AXIS = (-20.0, 40.0)  # [-] fig. 16, estimate panel
EXCITATION_MIN = 1.0e-2  # [-] smallest eigenvalue of the normalised information matrix of p1..p3
PANEL_END = 20.0  # [s] the e_r and u panels end at 20 s
E_R_RUNS = ("fig4", "fig6", "fig8", "fig12")
INPUT_RUNS = ("fig8", "fig12", "fig14")
ESTIMATE_RUN = "fig16_saturation"


@dataclass(frozen=True)
class Criterion:
    """One criterion: its measured value against its bound (``upper``: value <= bound)."""

    name: str
    value: float
    bound: float
    upper: bool = True

    @property
    def violation(self) -> float:
        """value / bound - 1 for an upper bound, bound / value - 1 for a lower one; <= 0 when met."""
        if self.upper:
            return self.value / self.bound - 1.0
        return self.bound / max(self.value, 1e-300) - 1.0

    @property
    def met(self) -> bool:
        return self.violation <= 0.0


def excitation(traj: Sinusoid, robot: RTRobot, duration: float = 50.0, dt: float = 0.01) -> float:
    """Smallest eigenvalue of the normalised information matrix sum W^T W (p1, p2, p3 columns of the
    link rows of the regressor on the desired motion, scaled to a unit diagonal): 1 for orthogonal
    columns, 0 when one parameter cannot be told from the others."""
    rows = []
    for t in np.arange(0.0, duration, dt):
        j = traj.joint(float(t), 2)
        q = np.array([j[0, 0], j[0, 1], j[0, 1]])
        qd = np.array([j[1, 0], j[1, 1], j[1, 1]])
        qdd = np.array([j[2, 0], j[2, 1], j[2, 1]])
        rows.append(robot.regressor(q, qd, qd, qdd)[:2, :3])
    w = np.concatenate(rows)
    info = w.T @ w
    d = np.sqrt(np.diag(info))
    return float(np.linalg.eigvalsh(info / np.outer(d, d))[0])


def _peak(res: Result, signals: tuple[str, ...], t_end: float | None) -> float:
    mask = np.ones(len(res.data), dtype=bool) if t_end is None else res.data["t"].to_numpy() <= t_end + 1e-9
    return float(max(np.max(np.abs(res.data[s].to_numpy()[mask])) for s in signals))


def score(results: Mapping[str, Result], traj: Sinusoid, robot: RTRobot) -> list[Criterion]:
    """The criteria of the module docstring for one candidate's runs (ids as in the paper config)."""
    out = [Criterion(f"e_r {e}", _peak(results[e], ("e_rs", "e_re", "e_ru"), PANEL_END), E_R_BOUND)
           for e in E_R_RUNS]
    out += [Criterion(f"input {e}", _peak(results[e], ("u1", "u2"), PANEL_END), INPUT_BOUND) for e in INPUT_RUNS]
    est = results[ESTIMATE_RUN]
    p = np.column_stack([est.data[f"p{i}_hat"].to_numpy() for i in range(1, 5)])
    finite = bool(np.all(np.isfinite(p))) and est.status == "ok"
    out.append(Criterion("estimates fig16 (max)", float(np.max(p)) if finite else np.inf, ESTIMATE_AXIS[1]))
    out.append(Criterion("estimates fig16 (-min)", float(-np.min(p)) if finite else np.inf, -ESTIMATE_AXIS[0]))
    out.append(Criterion("excitation p1..p3", excitation(traj, robot), EXCITATION_MIN, upper=False))
    return out


def rank_key(criteria: list[Criterion]) -> tuple[int, float, float]:
    """The stated rule: fewest violated criteria, then the smallest sum of violations, then (between
    candidates that meet every criterion) the strongest excitation of p1..p3."""
    bad = [c.violation for c in criteria if not c.met]
    strength = [c.value for c in criteria if c.name.startswith("excitation")]
    return len(bad), float(sum(bad)), -max(strength, default=0.0)
