"""The memoryless non-linearity psi(t, y) of raouf2013's prop. 4 and its sector bounds, eqs. (47)-(52).

In the flexible error dynamics of link 2, (46) and (49)-(50), the joint angle of link 2 departs from its
desired value by ``q_r2 - q_rd2 = -alpha2 beta2 (q_f2 - q_fd2) = -y`` (the output y_2 is held on y_d2), and
the terms of the q_f2 row whose coefficients depend on q_r2, ``g(t, q_r2) = [M(q) q_d'' + C(q, q_d') q_d']_4``
(M41 q_r1'', M43 q_f1'' and the Coriolis/centrifugal terms; M42, M44 do not depend on q), change with it.
The planar kinematics make g a first harmonic of q_r2 (one relative rotation enters M once, and C holds
its derivatives):

    g(t, theta) = a(t) sin(theta) + b(t) cos(theta) + e(t)                                  (cf. 47-48)

so that, with theta_d = q_rd2(t), the non-linearity of (48) is

    psi(t, y) = g(t, theta_d) - g(t, theta_d - y)
              = 2 a(t) cos(theta_d - y/2) sin(y/2) - 2 b(t) sin(theta_d - y/2) sin(y/2)        (51)

and, as |2 sin(y/2)| <= |y|, ``-k y^2 <= y psi(t, y) <= k y^2`` with ``k = sup_t (|a(t)| + |b(t)|)`` (52)
(the paper's "k = b + a-bar"); the sharper ``sup_t sqrt(a^2 + b^2)`` follows from the same identity.
a, b, e are found here from g at theta_d, theta_d + pi/2, theta_d + pi (exact for a first harmonic; the
harmonic structure itself is tested at other angles). The rates and the flexible coordinates are held
on their desired values, as in the paper's Taylor step after (46) (the dependence of M41 on q_f2 is second
order there).

With psi in the symmetric sector [-k, k], the circle criterion for the connection (50), with the stable
``G(s) = C_f^T (sI - A_f0)^-1 B_f`` of fig. 6a, reduces to the small-gain condition
``k sup_w |G(jw)| < 1``: that is the sufficient condition prop. 4 needs (ours, not printed). It is stored
as the margin ``inf_w |1/G(jw)| / k > 1`` (finite also where G has an undamped resonance: 0 there).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.models.two_flexible_link import TwoFlexibleLink

_F, _R = 3, 1  # the q_f2 row and the q_r2 coordinate (0-based)


def row_terms(model: TwoFlexibleLink, q_d: np.ndarray, qd_d: np.ndarray, qdd_d: np.ndarray, theta: float) -> float:
    """g(t, theta) = [M(q) q_d'' + C(q, q_d') q_d']_4 with q_r2 = theta and everything else desired [N m]."""
    q = np.array(q_d, dtype=float)
    q[_R] = theta
    return float(model.mass_matrix(q)[_F] @ qdd_d + (model.coriolis_matrix(q, qd_d) @ qd_d)[_F])


def harmonic_coefficients(model: TwoFlexibleLink, q_d: np.ndarray, qd_d: np.ndarray,
                          qdd_d: np.ndarray) -> tuple[float, float, float]:
    """(a, b, e) of g(t, theta) = a sin(theta) + b cos(theta) + e [N m], from three angles."""
    th = float(q_d[_R])
    g0, g1, g2 = (row_terms(model, q_d, qd_d, qdd_d, th + d) for d in (0.0, np.pi / 2, np.pi))
    e = 0.5 * (g0 + g2)
    # g0 - e = a sin th + b cos th; g1 - e = a cos th - b sin th
    a = (g0 - e) * np.sin(th) + (g1 - e) * np.cos(th)
    b = (g0 - e) * np.cos(th) - (g1 - e) * np.sin(th)
    return float(a), float(b), float(e)


def psi(a: float, b: float, theta_d: float, y: np.ndarray) -> np.ndarray:
    """psi(t, y) of (51) from the harmonic coefficients [N m]."""
    y = np.asarray(y, dtype=float)
    s = np.sin(y / 2)
    return 2 * a * np.cos(theta_d - y / 2) * s - 2 * b * np.sin(theta_d - y / 2) * s


@dataclass(frozen=True)
class SectorAlongMotion:
    """a(t), b(t) and the sector gains of (52) along the desired motion."""

    t: np.ndarray  # [s]
    a: np.ndarray  # [N m] coefficient of sin(q_r2) in g
    b: np.ndarray  # [N m] coefficient of cos(q_r2) in g
    theta_d: np.ndarray  # [rad] q_rd2(t)

    @property
    def k_paper(self) -> float:
        """sup_t (|a| + |b|) [N m / rad], the paper's k = b + a-bar (52)."""
        return float(np.max(np.abs(self.a) + np.abs(self.b)))

    @property
    def k_tight(self) -> float:
        """sup_t sqrt(a^2 + b^2) [N m / rad]."""
        return float(np.max(np.hypot(self.a, self.b)))


def sector_along(model: TwoFlexibleLink, t: np.ndarray, q: np.ndarray, qd: np.ndarray,
                 qdd: np.ndarray) -> SectorAlongMotion:
    """The harmonic coefficients at every instant of the desired motion (rows of q, qd, qdd)."""
    coef = np.array([harmonic_coefficients(model, qk, qdk, qddk) for qk, qdk, qddk in zip(q, qd, qdd)])
    return SectorAlongMotion(t=np.asarray(t, dtype=float), a=coef[:, 0], b=coef[:, 1], theta_d=q[:, _R].copy())


def inverse_hinf_second_order(gain: float, m: float, d: float, k: float) -> float:
    """1 / sup_w |G(jw)| = inf_w |k - m w^2 + j d w| / |gain| for G = gain / (m s^2 + d s + k), m, k > 0,
    d >= 0 (closed form: the minimum at w^2 = k/m - d^2/(2 m^2) when that is positive, else at w = 0;
    0 for d = 0, the undamped resonance)."""
    w2 = k / m - d**2 / (2 * m**2)
    if w2 <= 0.0:
        return k / abs(gain)
    return float(abs(k - m * w2 + 1j * d * np.sqrt(w2)) / abs(gain))


__all__ = ["SectorAlongMotion", "harmonic_coefficients", "inverse_hinf_second_order", "psi", "row_terms",
           "sector_along"]
