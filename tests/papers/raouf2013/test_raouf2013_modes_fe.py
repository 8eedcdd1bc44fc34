"""Second routes to raouf2013's modal model (issue 17), written without the project's mode-shape code.

* The tip-inertia case of the mode shapes: the closed-form frequency equation of a cantilever with tip
  mass and tip rotary inertia (textbook form, nondimensional mu = M/(rho L), iota = J/(rho L^3)),
      1 + cos l cosh l + l mu (cos l sinh l - sin l cosh l) - l^3 iota (sin l cosh l + cos l sinh l)
        + l^4 mu iota (1 - cos l cosh l) = 0,
  solved by bracketing here, against the roots the model uses (link 1's mode carries most of its
  modal mass in the tip inertia, J_L1 phi'(L)^2 = 0.383 of 0.5 kg).
* The one-mode truncation against a Hermite finite-element frame of the arm with both joints locked
  (cubic bending, linear axial with a stiff EA for the inextensible links, rotor J_h2 at the elbow,
  payload at the tip): the first frequency agrees to 0.2 %, the second is 11 % (straight arm) and 24-26 %
  (the triangle's configurations) too high: the paper's one-mode choice.
* The bare-cantilever lower bound of the critical weight: alpha_c = int phi^2 / (beta int x phi) with the
  clamped-free mode (lambda = 1.8751) is 0.879 > 0.85.
"""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.integrate import quad
from scipy.linalg import eigh
from scipy.optimize import brentq

from repro.analysis.internal_dynamics import singular_alpha
from repro.models.two_flexible_link import TwoFlexibleLink


def _frequency_equation(lam: float, mu: float, iota: float) -> float:
    c, ch, s, sh = np.cos(lam), np.cosh(lam), np.sin(lam), np.sinh(lam)
    return (1.0 + c * ch + lam * mu * (c * sh - s * ch) - lam**3 * iota * (s * ch + c * sh)
            + lam**4 * mu * iota * (1.0 - c * ch))


def _first_root(mu: float, iota: float) -> float:
    grid = np.linspace(1e-3, 6.0, 6001)
    values = np.array([_frequency_equation(x, mu, iota) for x in grid])
    k = int(np.flatnonzero(np.sign(values[:-1]) != np.sign(values[1:]))[0])
    return float(brentq(_frequency_equation, grid[k], grid[k + 1], args=(mu, iota), xtol=1e-14))


def test_closed_form_frequency_equation_bare_cantilever() -> None:
    assert_allclose(_first_root(0.0, 0.0), 1.8751040687, rtol=1e-9)


@pytest.mark.parametrize("m_h2, m_p, J_p", [(0.0, 0.1, 0.0005), (0.5, 0.1, 0.0005), (0.0, 0.0, 0.0),
                                            (0.0, 0.3, 0.02)])
def test_model_roots_match_closed_form_with_tip_inertia(m_h2: float, m_p: float, J_p: float) -> None:
    model = TwoFlexibleLink(m_h2=m_h2, m_p=m_p, J_p=J_p)
    for mode in model.modes:
        mu, iota = mode.M_L / (mode.rho * mode.L), mode.J_L / (mode.rho * mode.L**3)
        assert_allclose(mode.lam, _first_root(mu, iota), rtol=1e-10)
        assert_allclose(mode.omega, np.sqrt(mode.EI / mode.rho) * (_first_root(mu, iota) / mode.L) ** 2,
                        rtol=1e-10)


def test_table1_roots_regression() -> None:
    # link 1: mu = 1.2, iota = 1.33733 (tip inertia dominates); link 2: mu = 0.2, iota = 0.004
    assert_allclose([_first_root(1.2, 0.16716666666666666 / 0.125), _first_root(0.2, 0.004)],
                    [0.8737630750, 1.6089309056], rtol=1e-9)


def _frame_element(EI: float, EA: float, rho: float, l: float, angle: float) -> tuple[np.ndarray, np.ndarray]:
    """Stiffness and consistent mass of a planar frame element (u, w, theta at both nodes), global axes."""
    kb = EI / l**3 * np.array([[12, 6 * l, -12, 6 * l], [6 * l, 4 * l * l, -6 * l, 2 * l * l],
                               [-12, -6 * l, 12, -6 * l], [6 * l, 2 * l * l, -6 * l, 4 * l * l]])
    mb = rho * l / 420 * np.array([[156, 22 * l, 54, -13 * l], [22 * l, 4 * l * l, 13 * l, -3 * l * l],
                                   [54, 13 * l, 156, -22 * l], [-13 * l, -3 * l * l, -22 * l, 4 * l * l]])
    K, M = np.zeros((6, 6)), np.zeros((6, 6))
    ax, bend = [0, 3], [1, 2, 4, 5]
    K[np.ix_(ax, ax)] = EA / l * np.array([[1, -1], [-1, 1]])
    M[np.ix_(ax, ax)] = rho * l / 6 * np.array([[2, 1], [1, 2]])
    K[np.ix_(bend, bend)], M[np.ix_(bend, bend)] = kb, mb
    c, s = np.cos(angle), np.sin(angle)
    T = np.kron(np.eye(2), np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]]))
    return T.T @ K @ T, T.T @ M @ T


def _locked_arm_frequencies(model: TwoFlexibleLink, q_r2: float, n: int = 8, EA: float = 1.0e6) -> np.ndarray:
    """The lowest two natural frequencies [rad/s] of the arm with both joints locked, clamped at hub 1,
    link 2 at angle q_r2 to link 1, by ``n`` Hermite frame elements per link."""
    l = model.L[0] / n
    ndof = 3 * (2 * n + 1)
    K, M = np.zeros((ndof, ndof)), np.zeros((ndof, ndof))
    for e in range(2 * n):
        link = 0 if e < n else 1
        ke, me = _frame_element(model.EI[link], EA, model.rho[link], l, 0.0 if link == 0 else q_r2)
        K[3 * e:3 * e + 6, 3 * e:3 * e + 6] += ke
        M[3 * e:3 * e + 6, 3 * e:3 * e + 6] += me
    elbow = 3 * n
    M[elbow, elbow] += model.m_h2
    M[elbow + 1, elbow + 1] += model.m_h2
    M[elbow + 2, elbow + 2] += model.J_h[1]  # locked joint: rotor 2 turns with the elbow section
    M[-3, -3] += model.m_p
    M[-2, -2] += model.m_p
    M[-1, -1] += model.J_p
    return np.sqrt(eigh(K[3:, 3:], M[3:, 3:], eigvals_only=True)[:2])


def _one_mode_frequencies(model: TwoFlexibleLink, q_r2: float) -> np.ndarray:
    M = model.mass_matrix(np.array([0.0, q_r2, 0.0, 0.0]))
    return np.sqrt(eigh(model.stiffness_matrix()[2:, 2:], M[2:, 2:], eigvals_only=True))


def test_finite_elements_converged() -> None:
    model = TwoFlexibleLink()
    assert_allclose(_locked_arm_frequencies(model, 2.265, n=8), _locked_arm_frequencies(model, 2.265, n=16),
                    rtol=1e-6)


@pytest.mark.parametrize("q_r2, first, second, ratio2", [
    (0.0, 7.9242, 45.608, 1.110),     # straight arm
    (2.094, 10.778, 29.365, 1.240),   # the triangle's vertices B, C (Q2 = 2.094 rad, the smallest)
    (2.265, 11.222, 28.399, 1.2565),  # its first vertex A (Q2 = 2.265 rad, the largest)
])
def test_one_mode_truncation_against_finite_elements(q_r2: float, first: float, second: float,
                                                      ratio2: float) -> None:
    model = TwoFlexibleLink()
    fe = _locked_arm_frequencies(model, q_r2)
    one = _one_mode_frequencies(model, q_r2)
    assert_allclose(fe, [first, second], rtol=2e-4)
    assert_allclose(one[0], fe[0], rtol=2.5e-3)  # the first locked frequency is right (0.1-0.2 %)
    assert_allclose(one[1] / fe[1], ratio2, rtol=2e-3)  # the second is 11 % to 26 % too high


def _bare_cantilever_alpha_c() -> float:
    """int phi^2 / (beta int x phi), beta = phi(L)/L, clamped-free first mode (L = 1: it is scale-free)."""
    lam = _first_root(0.0, 0.0)
    sigma = (np.cosh(lam) + np.cos(lam)) / (np.sinh(lam) + np.sin(lam))

    def phi(x: float) -> float:
        return np.cosh(lam * x) - np.cos(lam * x) - sigma * (np.sinh(lam * x) - np.sin(lam * x))

    return quad(lambda x: phi(x) ** 2, 0.0, 1.0)[0] / (phi(1.0) * quad(lambda x: x * phi(x), 0.0, 1.0)[0])


def test_bare_cantilever_lower_bound_above_paper_alpha1_c() -> None:
    a_c = _bare_cantilever_alpha_c()
    assert_allclose(a_c, 0.879004, rtol=1e-5)
    assert a_c > 0.85 + 0.01  # above the paper's alpha1_c and its printed last digit
    # the model's link 2 without payload is that bare cantilever (its base is a hub, no tip load)
    bare = TwoFlexibleLink(m_p=0.0, J_p=0.0)
    assert_allclose(singular_alpha(bare, np.array([0.0, 2.094, 0.0, 0.0]), 2), a_c, rtol=1e-6)


def test_single_link_alpha_c_grows_with_tip_loads() -> None:
    """Over a grid of tip loads (mass and rotary inertia, up to 4 link masses and 4 rho L^3) a single
    clamped link's singular weight (M_ff / (beta M_fr) with the mode of its own tip loads) never falls
    below the bare cantilever's 0.879: the lower bound holds over the variants, not as a proof."""
    base = _bare_cantilever_alpha_c()
    for mu in (0.0, 0.2, 1.2, 4.0):
        for iota in (0.0, 0.004, 0.3, 1.34, 4.0):
            lam = _first_root(mu, iota)
            # phi = (cosh - cos) - sigma (sinh - sin), sigma from the tip-moment condition phi'' = iota lam^4 phi'
            ch, c, sh, s = np.cosh(lam), np.cos(lam), np.sinh(lam), np.sin(lam)
            d1 = lam * (sh + s), lam * (ch - c)   # phi'(1) parts
            d2 = lam**2 * (ch + c), lam**2 * (sh + s)  # phi''(1) parts
            sigma = (d2[0] - iota * lam**4 * d1[0]) / (d2[1] - iota * lam**4 * d1[1])

            def phi(x: float, lam: float = lam, sigma: float = sigma) -> float:
                return np.cosh(lam * x) - np.cos(lam * x) - sigma * (np.sinh(lam * x) - np.sin(lam * x))

            phi1, dphi1 = phi(1.0), d1[0] - sigma * d1[1]
            m_ff = quad(lambda x: phi(x) ** 2, 0.0, 1.0)[0] + mu * phi1**2 + iota * dphi1**2
            m_fr = quad(lambda x: x * phi(x), 0.0, 1.0)[0] + mu * phi1 + iota * dphi1
            assert m_ff / (phi1 * m_fr) >= base - 1e-9, (mu, iota)
