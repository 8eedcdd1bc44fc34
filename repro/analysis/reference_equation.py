"""The reference equation of direct CRCTC under perfect tracking (Veldpaus 1996, eqs. 11-14 and 21).

With the end-effector on its desired path (e* = 0, theta_rigid = theta_d, flexible reference = actual
flexible coordinate rho), the unactuated row of A p'' + h = H u (eq. 7) is a scalar second-order ODE in
rho alone,

    N^T A N rho'' + N^T A H th_d'' + N^T (M Psi' + C Psi) p' + N^T (K q + w) = 0,        (21)

with q = psi([th_d, rho]) and p' = [th_d', rho']. In state form g = [rho, rho'], g' = F(t, g); about
rho = 0 it is g' ~ R(t) g + s(t) (eq. 14), with R and s of the period T of the desired motion.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np


@dataclass(frozen=True)
class PerfectTrackingReference:
    """The perfect-tracking reference dynamics of a model with end-effector coordinates.

    Parameters
    ----------
    model
        A model with ``from_end_effector``, ``psi_jacobian``, ``psi_jacobian_rate``, ``rigid``,
        ``flexible`` (one index) and ``unactuated`` (one row).
    trajectory
        Callable ``t -> (pos, vel, acc)`` of the rigid coordinates.
    fd_step
        Step of the central differences for R(t) (the state is O(1e-3)).
    friction
        False: R(t) of the friction-free model (the paper's eq. 12, which has no friction term);
        True: R(t) of the model itself, the equation that is simulated, with its smoothed friction
        (needs a model whose friction is smooth: ``friction_smoothing > 0``).
    """

    model: Any
    trajectory: Callable[[float], tuple[np.ndarray, np.ndarray, np.ndarray]]
    fd_step: float = 1e-7
    friction: bool = False
    _linearised: Any = field(init=False, repr=False, compare=False)  # the model R(t) is taken on

    def __post_init__(self) -> None:
        if self.friction and not float(self.model.friction_smoothing) > 0.0:
            raise ValueError("the reference equation with friction is linearised only for a smoothed "
                             "friction (model.friction_smoothing > 0): sign() has no derivative at 0")
        object.__setattr__(self, "_linearised", self.model if self.friction
                           else dataclasses.replace(self.model, w=(0.0, 0.0, 0.0)))

    def _p(self, t: float, g: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        pos, vel, acc = self.trajectory(t)
        p = np.empty(self.model.n)
        pd = np.empty(self.model.n)
        p[list(self.model.rigid)] = pos
        pd[list(self.model.rigid)] = vel
        p[self.model.flexible[0]] = g[0]
        pd[self.model.flexible[0]] = g[1]
        return p, pd, acc

    def rhs(self, t: float, g: np.ndarray, model: Any | None = None) -> np.ndarray:
        """g' = [rho', rho''] from eq. (21)."""
        mdl = self.model if model is None else model
        p, pd, acc = self._p(t, np.asarray(g, dtype=float))
        q = mdl.from_end_effector(p)
        Psi = mdl.psi_jacobian(p)
        qd = Psi @ pd
        M = mdl.mass_matrix(q)
        A = M @ Psi
        G = M @ mdl.psi_jacobian_rate(p, pd) + mdl.coriolis_matrix(q, qd) @ Psi
        row = mdl.unactuated[0]
        fl = mdl.flexible[0]
        rig = list(mdl.rigid)
        num = A[row, rig] @ acc + G[row] @ pd + mdl.forces(q, qd)[row]
        return np.array([g[1], -num / A[row, fl]])

    def forcing(self, t: float) -> np.ndarray:
        """s(t) = F(t, 0): the forcing of eq. (14), friction included."""
        return self.rhs(t, np.zeros(2))

    def jacobian(self, t: float) -> np.ndarray:
        """R(t) = dF/dg at g = 0 (eq. 14), by central differences.

        ``friction=False``: on the friction-free model. Exact Coulomb friction is piecewise constant in
        the velocities, so its derivative is zero away from velocity reversals (and the paper's eq. 12
        carries no friction term); differencing across a reversal would give a spurious spike.
        ``friction=True``: on the model itself; its tanh-smoothed friction has the derivative
        w3 / v_s sech^2(x_L'/v_s) in the left slide's velocity, a damping of the flexible coordinate.
        """
        smooth = self._linearised
        h = self.fd_step
        R = np.empty((2, 2))
        for j in range(2):
            e = np.zeros(2)
            e[j] = h
            R[:, j] = (self.rhs(t, e, smooth) - self.rhs(t, -e, smooth)) / (2.0 * h)
        return R
