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
from typing import Callable, Protocol, Sequence, runtime_checkable

import numpy as np

RowFunction = Callable[[Sequence[float], Sequence[float]], tuple[Sequence[float], float]]


class ReferenceModel(Protocol):
    """What the reference equation needs of a model: its terms of eq. (1) and the end-effector
    coordinates of eq. (3) (``psi``, Psi = d psi/d p and its rate), the indices of the rigid and the
    flexible coordinate in p and of the unactuated row, and (for ``friction=True``) the smoothing of
    its friction. The friction-free model is ``dataclasses.replace(model, w=(0, ...))``."""

    n: int
    rigid: tuple[int, ...]
    flexible: tuple[int, ...]
    unactuated: tuple[int, ...]
    friction_smoothing: float

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q), (n, n)."""

    def mass_matrix_derivatives(self, q: np.ndarray) -> np.ndarray:
        """dM/dq_k, (n, n, n)."""

    def forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Everything but the inputs, (n,)."""

    def from_end_effector(self, p: np.ndarray) -> np.ndarray:
        """q = psi(p)."""

    def psi_jacobian(self, p: np.ndarray) -> np.ndarray:
        """Psi = d psi / d p at p."""

    def psi_jacobian_rate(self, p: np.ndarray, pd: np.ndarray) -> np.ndarray:
        """Psi' = d/dt Psi along p'."""


@runtime_checkable
class UnactuatedRowFloats(Protocol):
    """A model that gives the unactuated row of eq. (7) itself, in closed form on Python floats."""

    def unactuated_row(self, p: Sequence[float], pd: Sequence[float]) -> tuple[Sequence[float], float]:
        """(a, b) with a . p'' + b the unactuated row of M q'' + C q' + forces at q = psi(p), q' = Psi p':
        a = (M Psi)[row], b = (M Psi' p' + C q' + forces)[row] (eq. 7, A p'' + G p' + K q + w)."""


def unactuated_row(model: ReferenceModel, p: Sequence[float],
                   pd: Sequence[float]) -> tuple[np.ndarray, float]:
    """(a, b) of :class:`UnactuatedRowFloats` from the model's matrices, for any model.

    Only the row of A = M Psi and of G p' = M Psi' p' + C(q, q') Psi p' (eq. 7) enter, and of the latter
    only the vector C q', which (unlike C) is unique: (C q')_i = sum_jk (dM_k[i, j] - 1/2 dM_i[j, k])
    q'_j q'_k, the Christoffel symbols of ``christoffel_coriolis`` contracted twice with q'.
    """
    p = np.asarray(p, dtype=float)
    pd = np.asarray(pd, dtype=float)
    row = model.unactuated[0]
    q = model.from_end_effector(p)
    Psi = model.psi_jacobian(p)
    qd = Psi @ pd
    m_row = model.mass_matrix(q)[row]
    dM = model.mass_matrix_derivatives(q)
    cqd = qd @ (dM[:, row, :] @ qd) - 0.5 * (qd @ dM[row] @ qd)
    b = m_row @ (model.psi_jacobian_rate(p, pd) @ pd) + cqd + model.forces(q, qd)[row]
    return m_row @ Psi, float(b)


def _row_function(model: ReferenceModel) -> RowFunction:
    """The model's own closed-form row when it has one, else the generic one from its matrices."""
    if isinstance(model, UnactuatedRowFloats):
        return model.unactuated_row
    return lambda p, pd: unactuated_row(model, p, pd)


@dataclass(frozen=True)
class PerfectTrackingReference:
    """The perfect-tracking reference dynamics of a model with end-effector coordinates.

    Parameters
    ----------
    model
        A :class:`ReferenceModel`; one that is also :class:`UnactuatedRowFloats` gives its row itself.
    trajectory
        Callable ``t -> (pos, vel, acc)`` of the rigid coordinates.
    fd_step
        Step of the central differences for R(t) (the state is O(1e-3)).
    friction
        False: R(t) of the friction-free model (the paper's eq. 12, which has no friction term);
        True: R(t) of the model itself, the equation that is simulated, with its smoothed friction
        (needs a model whose friction is smooth: ``friction_smoothing > 0``).
    """

    model: ReferenceModel
    trajectory: Callable[[float], tuple[np.ndarray, np.ndarray, np.ndarray]]
    fd_step: float = 1e-7
    friction: bool = False
    _row: RowFunction = field(init=False, repr=False, compare=False)  # the model's unactuated row
    _linearised_row: RowFunction = field(init=False, repr=False, compare=False)  # of the model of R(t)

    def __post_init__(self) -> None:
        if self.friction and not float(self.model.friction_smoothing) > 0.0:
            raise ValueError("the reference equation with friction is linearised only for a smoothed "
                             "friction (model.friction_smoothing > 0): sign() has no derivative at 0")
        linearised = self.model if self.friction else dataclasses.replace(self.model, w=(0.0, 0.0, 0.0))
        object.__setattr__(self, "_row", _row_function(self.model))
        object.__setattr__(self, "_linearised_row", _row_function(linearised))

    def _accelerations(self, t: float, states: Sequence[Sequence[float]], row_of: RowFunction) -> list[float]:
        """rho'' of eq. (21) at the states [rho, rho'] at time t (the desired motion taken once):
        rho'' = -(a[rigid] . th_d'' + b) / a[flexible] with (a, b) the unactuated row ``row_of``."""
        pos, vel, acc = (np.asarray(v, dtype=float).tolist() for v in self.trajectory(t))
        rig, fl = self.model.rigid, self.model.flexible[0]
        p = [0.0] * self.model.n
        pd = [0.0] * self.model.n
        for i, k in enumerate(rig):
            p[k] = pos[i]
            pd[k] = vel[i]
        out = []
        for rho, rho_d in states:
            p[fl] = rho
            pd[fl] = rho_d
            a, b = row_of(p, pd)
            known = b
            for i, k in enumerate(rig):
                known += a[k] * acc[i]
            out.append(-known / a[fl])
        return out

    def rhs(self, t: float, g: np.ndarray) -> np.ndarray:
        """g' = [rho', rho''] from eq. (21)."""
        g0, g1 = (float(v) for v in g)
        (rho_dd,) = self._accelerations(t, ((g0, g1),), self._row)
        return np.array([g1, rho_dd])

    def rhs_stacked(self, t: float, G: np.ndarray) -> np.ndarray:
        """``rhs`` at the states G (m, 2) at one time, row by row the same floats, (m, 2)."""
        return self._stacked(t, G, self._row)

    def _stacked(self, t: float, G: np.ndarray, row_of: RowFunction) -> np.ndarray:
        states = np.asarray(G, dtype=float).tolist()
        rho_dd = self._accelerations(t, states, row_of)
        return np.array([[s[1], a] for s, a in zip(states, rho_dd)])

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
        The four states +-h e_j are evaluated at once (one evaluation of the desired motion).
        """
        h = self.fd_step
        F = self._stacked(t, np.array([[h, 0.0], [-h, 0.0], [0.0, h], [0.0, -h]]), self._linearised_row)
        return np.column_stack([(F[0] - F[1]) / (2.0 * h), (F[2] - F[3]) / (2.0 * h)])
