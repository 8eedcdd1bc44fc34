"""The UR5 gravity torques pinned by a route independent of the model's code (issue 19).

The model's own test checks ``gravity`` against the gradient of its own potential, which shares the
centre-of-mass code. Here the forward kinematics is written again from the published numbers (standard
DH ``T = Rz(q) Tz(d) Tx(a) Rx(alpha)``, Universal Robots' UR5 DH table, URDF masses, Corke's centres of
mass in the DH link frames), and the generalised gravity force of joint j is the moment of the weights
of links j..6 about joint j's axis, ``g_j = -z_{j-1} . sum_{i >= j} (p_ci - o_{j-1}) x (-m_i g e_z)``
(the geometric route, no Jacobian of the model and no differentiation).
"""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.models.ur5_flexible import UR5Flexible

_D = (0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823)  # [m]
_A = (0.0, -0.425, -0.39225, 0.0, 0.0, 0.0)  # [m]
_ALPHA = (np.pi / 2, 0.0, 0.0, np.pi / 2, -np.pi / 2, 0.0)  # [rad]
_MASS = (3.7, 8.393, 2.275, 1.219, 1.219, 0.1879)  # [kg]
_COM = ((0.0, -0.02561, 0.00193), (0.2125, 0.0, 0.11336), (0.15, 0.0, 0.0265), (0.0, -0.0018, 0.01634),
        (0.0, -0.0018, 0.01634), (0.0, 0.0, -0.001159))  # [m], DH link frames
_G = 9.81  # [m/s^2]


def _dh(theta: float, d: float, a: float, alpha: float) -> np.ndarray:
    ct, st, ca, sa = np.cos(theta), np.sin(theta), np.cos(alpha), np.sin(alpha)
    return np.array([[ct, -st * ca, st * sa, a * ct], [st, ct * ca, -ct * sa, a * st],
                     [0.0, sa, ca, d], [0.0, 0.0, 0.0, 1.0]])


def _gravity_by_moments(q: np.ndarray) -> np.ndarray:
    frames = [np.eye(4)]
    for i in range(6):
        frames.append(frames[-1] @ _dh(q[i], _D[i], _A[i], _ALPHA[i]))
    p_c = [frames[i + 1][:3, :3] @ np.array(_COM[i]) + frames[i + 1][:3, 3] for i in range(6)]
    tau = np.zeros(6)
    for j in range(6):
        z, o = frames[j][:3, 2], frames[j][:3, 3]
        for i in range(j, 6):
            tau[j] -= z @ np.cross(p_c[i] - o, np.array([0.0, 0.0, -_MASS[i] * _G]))
    return tau


#: configurations [rad] and their gravity torques [N m], pinned from the route above (10 digits)
_PINNED = [
    ((0.0, 0.0, 0.0, 0.0, 0.0, 0.0), (0.0, -53.4402008752, -15.5108659253, 0.0, 0.0, 0.0)),
    ((0.0, -np.pi / 2, 0.0, 0.0, 0.0, 0.0), (0.0, -1.5232550585, -1.5232550585, -1.5232550585, 0.3449672168, 0.0)),
    ((0.3, -0.8, 1.2, -0.5, 0.9, 0.4), (0.0, -41.133019603, -14.707397463, -0.42094387577, 0.021407784755, 0.0)),
    ((0.0, 0.0, -np.pi / 2, np.pi / 2, 0.0, 0.0), (0.0, -37.92933495, 0.0, 0.0, 0.0, 0.0)),
]


def test_closed_form_at_the_stretched_arm() -> None:
    """q = 0, arm stretched along -x of the base: joint 3 carries links 3..6 at the levers of their
    centres of mass, -0.24225 m (forearm) and -0.39225 m (wrists, their offsets being along y, z)."""
    tau3 = _G * (_MASS[2] * (_A[2] + _COM[2][0]) + sum(_MASS[3:]) * _A[2])
    assert_allclose(_gravity_by_moments(np.zeros(6))[2], tau3, rtol=1e-12)
    assert_allclose(tau3, -15.5108659253, rtol=1e-10)


@pytest.mark.parametrize(("q", "tau"), _PINNED)
def test_model_gravity_matches_the_independent_route(q: tuple[float, ...], tau: tuple[float, ...]) -> None:
    model = UR5Flexible()
    q = np.array(q)
    assert_allclose(_gravity_by_moments(q), tau, rtol=1e-9, atol=1e-9)
    assert_allclose(model.gravity(np.concatenate([q, [0.0]])), tau, rtol=1e-9, atol=1e-9)
