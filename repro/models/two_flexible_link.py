"""Planar two-flexible-link arm, one assumed clamped-mass mode per link (raouf2013 sec. 2, App. B; De Luca and
Siciliano 1990/1991).

Coordinates ``q = [q_r1, q_r2, q_f1, q_f2]``: ``q_r1`` [rad] angle of the hub-1 (clamped base) tangent of
link 1 from the x axis, ``q_r2`` [rad] angle of link 2's clamped base relative to the tip tangent of link 1,
``q_f1``, ``q_f2`` [-] modal coordinates (deflection ``w_i(x, t) = phi_i(x) q_fi``). Horizontal plane, no
gravity.

Kinematics (small deflection, assumed modes)
--------------------------------------------
A point at abscissa x on link i is ``p_i(x) = o_i + R(theta_i) [x, phi_i(x) q_fi]`` with ``o_1 = 0``,
``theta_1 = q_r1``, ``o_2 = p_1(L_1)`` and ``theta_2 = q_r1 + q_r2 + phi_1'(L_1) q_f1``: link 2's base is
rotated by the tip slope of link 1 (De Luca-Siciliano's choice, included here). The tip output is ``p_2(L_2)``
(with both deflections).

Kinetic energy (everything in closed form from the modal integrals)
-------------------------------------------------------------------
* hub 1: ``1/2 J_h1 q_r1'^2``; hub 2 (rotor clamped to link 2): ``1/2 J_h2 theta_2'^2``;
* motor 2: a point mass ``m_h2`` at the tip of link 1 (Table 1 gives none: default 0, configurable);
* the links: ``1/2 int rho_i |p_i'(x)|^2 dx`` (distributed, exact for the assumed field);
* payload: a point mass ``m_p`` at ``p_2(L_2)`` and an inertia ``J_p`` turning at
  ``theta_2 + phi_2'(L_2) q_f2``.

Each body's velocity, in its own link frame, is ``J(x) q'`` with columns ``a_k + x b_k + phi(x) c_k``, so its
inertia is ``Z^T (W kron I_2) Z`` with ``Z = [A; B; C]`` and ``W`` the 3 x 3 matrix of mass moments
``int [1, x, phi]^T [1, x, phi] dm`` (modal integrals). ``A``, ``C`` depend on ``q_r2``, ``q_f1``, ``q_f2``
through ``cos``/``sin`` of ``delta = q_r2 + phi_1'(L_1) q_f1`` and linearly on ``q_f``; their partial
derivatives are written out, so ``dM/dq`` is analytic (product rule).

Modes: link 1's mode carries at its tip everything beyond it, ``M_L1 = m_h2 + rho_2 L_2 + m_p`` and
``J_L1 = J_h2 + rho_2 L_2^3/3 + J_p + m_p L_2^2`` (link 2 straight; the static-moment cross term is neglected
in the boundary conditions as in De Luca-Siciliano, it stays in the Lagrangian); link 2's carries the payload,
``M_L2 = m_p``, ``J_L2 = J_p``. Each is normalised to the link mass ``m_link_i`` (= ``rho_i L_i``).
Stiffness ``K = diag(0, 0, k_1, k_2)`` with ``k_i = int EI_i phi_i''^2 = omega_i^2 m_link_i``; modal damping
``D = diag(0, 0, 2 zeta_i omega_i m_link_i, ...)`` (default zeta = 0.01, the paper gives none); ``H`` puts
the motor torques on ``q_r``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from repro.models.base import MechanicalModel, as_number, require_positive
from repro.models.float_solve import solve_spd
from repro.models.last_call import last_call
from repro.models.beam_modes import BeamMode, first_clamped_mass_mode

_H = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0], [0.0, 0.0]])


def _rot(a: float) -> np.ndarray:
    c, s = np.cos(a), np.sin(a)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True)
class _FloatTerms:
    """The constants of the float route (``TwoFlexibleLink.inertia_floats``) as Python floats."""

    L1: float  # [m] length of link 1
    phi1: float  # phi_1(L_1)
    dphi1: float  # phi_1'(L_1)
    w1: tuple[float, float, float]  # W1[x, x], W1[x, phi], W1[phi, phi]
    w2: tuple[float, ...]  # W2[1, 1], W2[1, x], W2[1, phi], W2[x, x], W2[x, phi], W2[phi, phi]
    rot: tuple[tuple[float, ...], ...]  # the constant rotational part of M (4 x 4)
    k: tuple[float, float]  # modal stiffnesses k_1, k_2
    d: tuple[float, float]  # modal dampers D_33, D_44


@dataclass(frozen=True)
class _StackTerms:
    """M(q) and dM/dq_k as constant matrices times monomials ``c^a s^b q_f1^i q_f2^j`` of
    (c, s) = (cos, sin)(delta) and the modal coordinates (``TwoFlexibleLink.inertia_stack``)."""

    dphi1: float  # phi_1'(L_1): delta = q_r2 + phi_1'(L_1) q_f1
    trig: np.ndarray  # (K,) index into [1, c, s] of each monomial
    p1: np.ndarray  # (K,) power of q_f1
    p2: np.ndarray  # (K,) power of q_f2
    mass: np.ndarray  # (K, 16): M = sum_p monomial_p mass[p]
    derivatives: np.ndarray  # (K, 64): dM/dq_k [i, j] = sum_p monomial_p derivatives[p, 16 k + 4 i + j]


def _stack_terms(f: _FloatTerms) -> _StackTerms:
    """The monomial coefficients of M from ``inertia_floats``'s entries with ``c^2 + s^2 = 1`` (the A-rows of
    link 2 are a rotation of fixed vectors: their inner products do not depend on delta), and of dM/dq_k by
    differentiating each monomial: ``d/d q_r2 = d/d delta``, ``d/d q_f1 = phi_1'(L_1) d/d delta + the
    explicit q_f1``, ``d/d q_f2`` explicit (exponents (a, b, i, j) of ``c^a s^b q_f1^i q_f2^j``)."""
    L1, phi1, dp = f.L1, f.phi1, f.dphi1
    x11, x1p, xpp = f.w1
    n00, n01, n02, n11, n12, n22 = f.w2
    r = f.rot
    one, qf1sq, qf2sq, c, sqf1, cqf1qf2, sqf2 = ((0, 0, 0, 0), (0, 0, 2, 0), (0, 0, 0, 2), (1, 0, 0, 0),
                                                (0, 1, 1, 0), (1, 0, 1, 1), (0, 1, 0, 1))
    H0 = {sqf1: n01 * phi1, c: n01 * L1, cqf1qf2: n02 * phi1, sqf2: -n02 * L1}
    H2 = {c: n01 * phi1, sqf2: -n02 * phi1}

    def entry(constant: float, *parts: tuple[float, dict]) -> dict:
        terms = {one: constant}
        for scale, poly in parts:
            for mono, v in poly.items():
                terms[mono] = terms.get(mono, 0.0) + scale * v
        return terms

    upper = {
        (0, 0): entry(r[0][0] + n00 * L1 * L1 + n11 + x11, (n00 * phi1 * phi1 + xpp, {qf1sq: 1.0}),
                      (n22, {qf2sq: 1.0}), (2.0, H0)),
        (0, 1): entry(r[0][1] + n11, (n22, {qf2sq: 1.0}), (1.0, H0)),
        (0, 2): entry(r[0][2] + n00 * phi1 * L1 + n11 * dp + x1p, (n22 * dp, {qf2sq: 1.0}), (dp, H0), (1.0, H2)),
        (0, 3): entry(r[0][3] + n12, (n02 * phi1, {sqf1: 1.0}), (n02 * L1, {c: 1.0})),
        (1, 1): entry(r[1][1] + n11, (n22, {qf2sq: 1.0})),
        (1, 2): entry(r[1][2] + n11 * dp, (n22 * dp, {qf2sq: 1.0}), (1.0, H2)),
        (1, 3): entry(r[1][3] + n12),
        (2, 2): entry(r[2][2] + n00 * phi1 * phi1 + n11 * dp * dp + xpp, (n22 * dp * dp, {qf2sq: 1.0}),
                      (2.0 * dp, H2)),
        (2, 3): entry(r[2][3] + n12 * dp, (n02 * phi1, {c: 1.0})),
        (3, 3): entry(r[3][3] + n22),
    }

    def d_delta(mono: tuple[int, int, int, int]) -> dict:
        a, b, i, j = mono
        return {(0, 1, i, j): -1.0} if a else {(1, 0, i, j): 1.0} if b else {}

    def derivative(mono: tuple[int, int, int, int], k: int) -> dict:
        a, b, i, j = mono
        if k == 1:
            return d_delta(mono)
        if k == 2:
            out = {m: dp * v for m, v in d_delta(mono).items()}
            if i:
                out[(a, b, i - 1, j)] = out.get((a, b, i - 1, j), 0.0) + i
            return out
        if k == 3 and j:
            return {(a, b, i, j - 1): float(j)}
        return {}

    mass: dict = {}
    derivs: dict = {}
    for (i, j), terms in upper.items():
        for mono, v in terms.items():
            for ii, jj in {(i, j), (j, i)}:
                mass.setdefault(mono, np.zeros(16))[4 * ii + jj] += v
                for k in range(4):
                    for dmono, dv in derivative(mono, k).items():
                        derivs.setdefault(dmono, np.zeros(64))[16 * k + 4 * ii + jj] += dv * v
    basis = sorted(set(mass) | set(derivs))
    return _StackTerms(dphi1=dp, trig=np.array([1 if a else 2 if b else 0 for a, b, _, _ in basis]),
                       p1=np.array([mono[2] for mono in basis]), p2=np.array([mono[3] for mono in basis]),
                       mass=np.array([mass.get(mono, np.zeros(16)) for mono in basis]),
                       derivatives=np.array([derivs.get(mono, np.zeros(64)) for mono in basis]))


def _moments(m0: float, m1: float, p0: float, m2: float, p1: float, p2: float) -> np.ndarray:
    """W = int [1, x, phi]^T [1, x, phi] dm."""
    return np.array([[m0, m1, p0], [m1, m2, p1], [p0, p1, p2]])


@dataclass(frozen=True)
class TwoFlexibleLink(MechanicalModel):
    """Two-flexible-link planar arm of raouf2013 Table 1, one clamped-mass mode per link.

    ``M(q) q'' + C(q, q') q' + K q + D q' = H u`` with ``q = [q_r1, q_r2, q_f1, q_f2]``.
    """

    J_h: tuple[float, float] = (0.1, 0.1)  # [kg m^2] hub (motor rotor) inertias J_h1, J_h2
    L: tuple[float, float] = (0.5, 0.5)  # [m] link lengths
    rho: tuple[float, float] = (1.0, 1.0)  # [kg/m] linear densities
    EI: tuple[float, float] | float = (10.0, 10.0)  # [N m^2] flexural rigidities (one number: both links)
    m_link: tuple[float, float] = (0.5, 0.5)  # [kg] link masses (must equal rho_i L_i; mode normalisation)
    m_h2: float = 0.0  # [kg] mass of motor 2 at the tip of link 1 (not in Table 1)
    m_p: float = 0.1  # [kg] payload mass
    J_p: float = 0.0005  # [kg m^2] payload inertia
    zeta: tuple[float, float] = (0.01, 0.01)  # [-] modal damping ratios
    n: int = field(default=4, init=False)
    m: int = field(default=2, init=False)
    _modes: tuple = field(default=(), init=False, repr=False, compare=False)
    _inertia: tuple = field(default=(), init=False, repr=False, compare=False)  # (G1, G2, Mrot), cached
    _terms: tuple = field(default=(), init=False, repr=False, compare=False)  # (beta, K, D), cached
    _floats: _FloatTerms | None = field(default=None, init=False, repr=False, compare=False)
    _stack: _StackTerms | None = field(default=None, init=False, repr=False, compare=False)

    output_names = ("x", "y")  # names of the entries of output(q)

    def __post_init__(self) -> None:
        if np.ndim(self.EI) == 0:  # one rigidity for both links (``model.EI=5`` on the command line)
            ei = as_number("model.EI", self.EI)
            object.__setattr__(self, "EI", (ei, ei))  # type: ignore[arg-type]
        for name in ("J_h", "L", "rho", "EI", "m_link", "zeta"):
            values = tuple(getattr(self, name))
            if len(values) != 2:
                raise ValueError(f"model.{name} must have 2 entries (one per link), got {list(values)}")
            for i, v in enumerate(values):
                require_positive(f"model.{name}[{i}]", v, allow_zero=(name == "zeta"))
            object.__setattr__(self, name, tuple(float(v) for v in values))
        for name in ("m_h2", "m_p", "J_p"):
            require_positive(f"model.{name}", getattr(self, name), allow_zero=True)
            object.__setattr__(self, name, float(getattr(self, name)))
        for i in range(2):
            if not np.isclose(self.m_link[i], self.rho[i] * self.L[i], rtol=1e-9, atol=0.0):
                raise ValueError(f"model.m_link[{i}] = {self.m_link[i]!r} must equal rho[{i}] * L[{i}] = "
                                 f"{self.rho[i] * self.L[i]!r} (uniform link)")
        L2, rho2 = self.L[1], self.rho[1]
        M_L1 = self.m_h2 + rho2 * L2 + self.m_p
        J_L1 = self.J_h[1] + rho2 * L2**3 / 3.0 + self.J_p + self.m_p * L2**2
        mode1 = first_clamped_mass_mode(self.L[0], self.rho[0], self.EI[0], M_L1, J_L1, self.m_link[0],
                                        prefix="model.link1.")
        mode2 = first_clamped_mass_mode(L2, rho2, self.EI[1], self.m_p, self.J_p, self.m_link[1],
                                        prefix="model.link2.")
        object.__setattr__(self, "_modes", (mode1, mode2))
        W1, W2, Mrot = self._weights()
        object.__setattr__(self, "_inertia", (np.kron(W1, np.eye(2)), np.kron(W2, np.eye(2)), Mrot))
        beta = np.array([md.phi_L / md.L for md in self.modes])
        K = np.diag([0.0, 0.0, mode1.stiffness, mode2.stiffness])
        D = np.diag([0.0, 0.0, *(2.0 * z * md.omega * md.modal_mass for z, md in zip(self.zeta, self.modes))])
        object.__setattr__(self, "_terms", (beta, K, D))
        object.__setattr__(self, "_floats", _FloatTerms(
            L1=self.L[0], phi1=mode1.phi_L, dphi1=mode1.dphi_L, w1=(W1[1, 1], W1[1, 2], W1[2, 2]),
            w2=tuple(W2[i, j] for i, j in ((0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2))),
            rot=tuple(tuple(row) for row in Mrot.tolist()), k=(K[2, 2], K[3, 3]), d=(D[2, 2], D[3, 3])))
        object.__setattr__(self, "_stack", _stack_terms(self._floats))

    # --- modal data ------------------------------------------------------------------------------
    @property
    def modes(self) -> tuple[BeamMode, BeamMode]:
        """The clamped-mass modes of link 1 and link 2."""
        return self._modes  # type: ignore[return-value]

    @property
    def natural_frequencies(self) -> np.ndarray:
        """Clamped-mass natural frequencies omega_i [rad/s]."""
        return np.array([md.omega for md in self.modes])

    @property
    def beta(self) -> np.ndarray:
        """beta_i = phi_i(L_i) / L_i [1/m] (eqs. 4-5)."""
        return self._terms[0].copy()

    def virtual_angles(self, q: np.ndarray) -> np.ndarray:
        """Q_i = q_ri + beta_i q_fi [rad] (eqs. 4-5)."""
        q = np.asarray(q, dtype=float)
        return q[:2] + self.beta * q[2:]

    # --- inertia assembly ------------------------------------------------------------------------
    def _weights(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Moment matrices W1 (link-1 frame), W2 (link-2 frame) and the constant rotational part."""
        md1, md2 = self.modes
        L1, L2 = self.L
        r1, r2 = self.rho
        W1 = _moments(r1 * L1, r1 * L1**2 / 2, md1.int_rho_phi, r1 * L1**3 / 3, md1.int_rho_x_phi,
                      md1.int_rho_phi2)
        W2 = _moments(r2 * L2, r2 * L2**2 / 2, md2.int_rho_phi, r2 * L2**3 / 3, md2.int_rho_x_phi,
                      md2.int_rho_phi2)
        W2 = W2 + self.m_h2 * _moments(1.0, 0.0, 0.0, 0.0, 0.0, 0.0)  # motor 2 at o_2 (x = 0 of link 2)
        e = np.array([1.0, L2, md2.phi_L])
        W2 = W2 + self.m_p * np.outer(e, e)  # payload at x = L_2
        g1 = np.array([1.0, 0.0, 0.0, 0.0])
        g2 = np.array([1.0, 1.0, md1.dphi_L, 0.0])
        gp = np.array([1.0, 1.0, md1.dphi_L, md2.dphi_L])
        Mrot = self.J_h[0] * np.outer(g1, g1) + self.J_h[1] * np.outer(g2, g2) + self.J_p * np.outer(gp, gp)
        return W1, W2, Mrot

    def _frame_parts(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Z1, Z2 (..., 6, 4: rows [A; B; C] in the link frames) and dZ1, dZ2 (..., 4, 6, 4: d/dq_k) at the
        configurations q (..., 4); every entry is an elementwise expression of q, so one configuration
        gives the same numbers alone or in a stack."""
        md1 = self.modes[0]
        L1, phi1, dphi1 = self.L[0], md1.phi_L, md1.dphi_L
        lead = q.shape[:-1]
        qf1, qf2 = q[..., 2], q[..., 3]
        Z1 = np.zeros(lead + (6, 4))
        Z1[..., 3, 0] = 1.0  # B1 row 2: x q_r1'
        Z1[..., 4, 0] = -qf1  # C1 row 1: -phi q_f1 q_r1'
        Z1[..., 5, 2] = 1.0  # C1 row 2: phi q_f1'
        dZ1 = np.zeros(lead + (4, 6, 4))
        dZ1[..., 2, 4, 0] = -1.0
        delta = q[..., 1] + dphi1 * qf1
        c, s = np.cos(delta), np.sin(delta)
        g = np.array([1.0, 1.0, dphi1, 0.0])
        Z2 = np.zeros(lead + (6, 4))
        Z2[..., 0, 0] = -c * phi1 * qf1 + s * L1  # u = R(-delta) [-phi1 qf1, L1]
        Z2[..., 1, 0] = s * phi1 * qf1 + c * L1
        Z2[..., 0, 2] = s * phi1  # R(-delta) [0, phi1]
        Z2[..., 1, 2] = c * phi1
        Z2[..., 3, :] = g  # B2 row 2
        Z2[..., 4, :] = -qf2[..., None] * g  # C2 row 1
        Z2[..., 5, 3] = 1.0  # C2 row 2
        dA_ddelta = np.zeros(lead + (2, 4))
        dA_ddelta[..., 0, 0] = s * phi1 * qf1 + c * L1
        dA_ddelta[..., 1, 0] = c * phi1 * qf1 - s * L1
        dA_ddelta[..., 0, 2] = c * phi1
        dA_ddelta[..., 1, 2] = -s * phi1
        ddelta = np.array([0.0, 1.0, dphi1, 0.0])
        dZ2 = np.zeros(lead + (4, 6, 4))
        for k in range(4):
            dZ2[..., k, 0:2, :] = ddelta[k] * dA_ddelta
        dZ2[..., 2, 0, 0] += -c * phi1  # explicit q_f1 in u
        dZ2[..., 2, 1, 0] += s * phi1
        dZ2[..., 3, 4, :] = -g
        return Z1, Z2, dZ1, dZ2

    def _frame_parts_one(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``_frame_parts`` at one configuration q (4,): the same entries by the same operations on the same
        scalars (the same floats, zeros' signs included; tested), the matrices built from their rows instead
        of entry by entry (an evaluation of the closed loop needs them once)."""
        md1 = self.modes[0]
        L1, phi1, dphi1 = self.L[0], md1.phi_L, md1.dphi_L
        qf1, qf2 = q[2], q[3]
        delta = q[1] + dphi1 * qf1
        c, s = np.cos(delta), np.sin(delta)
        g = [1.0, 1.0, dphi1, 0.0]
        zero = [0.0, 0.0, 0.0, 0.0]
        Z1 = np.array([zero, zero, zero, [1.0, 0.0, 0.0, 0.0], [-qf1, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]])
        dZ1 = np.zeros((4, 6, 4))
        dZ1[2, 4, 0] = -1.0
        a00, a10 = s * phi1 * qf1 + c * L1, c * phi1 * qf1 - s * L1  # dA/d delta, column 0
        Z2 = np.array([[-c * phi1 * qf1 + s * L1, 0.0, s * phi1, 0.0], [a00, 0.0, c * phi1, 0.0], zero, g,
                       [-qf2 * v for v in g], [0.0, 0.0, 0.0, 1.0]])
        dA_ddelta = np.array([[a00, 0.0, c * phi1, 0.0], [a10, 0.0, -s * phi1, 0.0]])
        dZ2 = np.zeros((4, 6, 4))
        dZ2[:, 0:2, :] = np.array([0.0, 1.0, dphi1, 0.0])[:, None, None] * dA_ddelta
        dZ2[2, 0, 0] += -c * phi1  # explicit q_f1 in u
        dZ2[2, 1, 0] += s * phi1
        dZ2[3, 4, :] = [-v for v in g]
        return Z1, Z2, dZ1, dZ2

    @last_call
    def _frames(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """``_frame_parts`` at one q (``_frame_parts_one``) or a stack, kept for the last q (M and dM/dq
        share them)."""
        return self._frame_parts_one(q) if q.shape == (4,) else self._frame_parts(q)

    @last_call
    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q) (4 x 4), symmetric positive definite; depends on q_r2, q_f1, q_f2. Kept for the last q (the
        controller and the plant ask for it at the same state)."""
        G1, G2, Mrot = self._inertia
        Z1, Z2, _, _ = self._frames(q)
        M = Z1.T @ G1 @ Z1 + Z2.T @ G2 @ Z2 + Mrot
        return 0.5 * (M + M.T)

    @last_call
    def mass_matrix_derivatives(self, q: np.ndarray) -> np.ndarray:
        """dM/dq_k (4, 4, 4), analytic (product rule on Z^T G Z), kept for the last q."""
        G1, G2, _ = self._inertia
        Z1, Z2, dZ1, dZ2 = self._frames(q)
        T = np.transpose(dZ1, (0, 2, 1)) @ (G1 @ Z1) + np.transpose(dZ2, (0, 2, 1)) @ (G2 @ Z2)
        return T + np.transpose(T, (0, 2, 1))

    @last_call
    def coriolis_matrix(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """C(q, q') from the Christoffel symbols of M (``MechanicalModel``), kept for the last (q, q')."""
        return super().coriolis_matrix(q, qd)

    @last_call
    def mass_matrices(self, q: np.ndarray) -> np.ndarray:
        """M(q) at a stack of configurations q (m, 4) -> (m, 4, 4) (the batched ``mass_matrix``: equal to it
        to rounding, the products being taken on stacks), kept for the last stack."""
        G1, G2, Mrot = self._inertia
        Z1, Z2, _, _ = self._frames(q)
        M = np.swapaxes(Z1, -1, -2) @ G1 @ Z1 + np.swapaxes(Z2, -1, -2) @ G2 @ Z2 + Mrot
        return 0.5 * (M + np.swapaxes(M, -1, -2))

    @last_call
    def coriolis_forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """C(q, q') q' at a stack of states (m, 4) -> (m, 4): with the Christoffel symbols of M,
        [C q']_i = sum_jk (dM_k[i, j] - 1/2 dM_i[j, k]) q'_j q'_k (dM_k = dM/dq_k, symmetric); kept for the
        last stack."""
        G1, G2, _ = self._inertia
        Z1, Z2, dZ1, dZ2 = self._frames(q)
        T = (np.swapaxes(dZ1, -1, -2) @ (G1 @ Z1)[..., None, :, :]
             + np.swapaxes(dZ2, -1, -2) @ (G2 @ Z2)[..., None, :, :])
        dM = T + np.swapaxes(T, -1, -2)  # (m, 4, 4, 4): dM[:, k] = dM/dq_k
        dM_qd = (dM @ qd[:, None, :, None])[..., 0]  # (m, 4, 4): [k, i] = (dM_k q')_i
        mdot_qd = np.sum(dM_qd * qd[:, :, None], axis=1)  # sum_k q'_k dM_k q'
        return mdot_qd - 0.5 * np.sum(dM_qd * qd[:, None, :], axis=2)

    @last_call
    def inertia_stack(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(M, C q') at a stack of states (m, 4) -> (m, 4, 4), (m, 4) from the monomials of ``_stack_terms``
        (two matrix products), [C q']_i = sum_k q'_k (dM_k q')_i - 1/2 q'^T dM_i q'; ``mass_matrices`` and
        ``coriolis_forces`` to rounding (tested), kept for the last stack (the stacked law and forward
        dynamics of ``ClosedLoop.loop_jacobian`` ask at the same stack)."""
        st = self._stack
        assert st is not None
        m = q.shape[0]
        delta = q[:, 1] + st.dphi1 * q[:, 2]
        ones = np.ones(m)
        monomials = (np.stack([ones, np.cos(delta), np.sin(delta)], axis=1)[:, st.trig]
                     * np.stack([ones, q[:, 2], q[:, 2] ** 2], axis=1)[:, st.p1]
                     * np.stack([ones, q[:, 3], q[:, 3] ** 2], axis=1)[:, st.p2])
        M = (monomials @ st.mass).reshape(m, 4, 4)
        dM_qd = np.einsum("mkij,mj->mki", (monomials @ st.derivatives).reshape(m, 4, 4, 4), qd)
        return M, np.einsum("mki,mk->mi", dM_qd, qd) - 0.5 * np.einsum("mij,mj->mi", dM_qd, qd)

    def batched_accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics q'' = M^-1 (H u - C q' - K q - D q') at a stack of states (m, 4), inputs (m, 2)
        (``inertia_stack``; ``accelerations`` to rounding)."""
        q, qd, u = (np.asarray(v, dtype=float) for v in (q, qd, u))
        _, K, D = self._terms
        M, cq = self.inertia_stack(q, qd)
        rhs = u @ _H.T - cq - q @ K.T - qd @ D.T
        return np.linalg.solve(M, rhs[..., None])[..., 0]

    # --- the float route (ClosedLoop: one conversion of the state per evaluation) ---------------------
    def inertia_floats(self, q: Sequence[float],
                       qd: Sequence[float]) -> tuple[tuple[tuple[float, ...], ...], tuple[float, ...]]:
        """(M(q), C(q, q') q') on Python floats at one state (``mass_matrix`` and ``coriolis_matrix(q, q')
        @ q'`` to rounding, by another route; tested), kept for the last (q, q'): the law and the forward
        dynamics of the float route ask at the same state.

        From ``Z^T (W kron I_2) Z`` and the rows of Z (sym(x y^T) = x y^T + y x^T, e_i the unit vectors):

        * link 1: ``M_1 = (W1_xx + W1_pp q_f1^2) e0 e0^T + W1_xp sym(e0 e2^T) + W1_pp e2 e2^T``;
        * link 2, with a0, a1 the rows of A2 and g that of B2:
          ``M_2 = n00 (a0 a0^T + a1 a1^T) + sym(h g^T) + sym(k e3^T) + gam g g^T + n22 e3 e3^T``,
          ``h = n01 a1 - n02 q_f2 a0``, ``k = n02 a1 + n12 g``, ``gam = n11 + n22 q_f2^2`` (n = W2).

        The Coriolis vector ``(C q')_i = (sum_k q'_k dM_k q')_i - 1/2 q'^T dM_i q'`` (the Christoffel symbols
        contracted twice with q') from the derivatives of these terms (``d a0/d delta = a1``,
        ``d a1/d delta = -a0`` plus q_f1's explicit part), each contracted with q' by dot products:
        ``sym(x y^T) q' = x (y.q') + y (x.q')``.
        """
        key = (tuple(q), tuple(qd))
        last = self.__dict__.get("_last_inertia_floats")
        if last is not None and last[0] == key:
            return last[1]
        f = self._floats
        assert f is not None
        L1, phi1, dp = f.L1, f.phi1, f.dphi1
        x11, x1p, xpp = f.w1
        n00, n01, n02, n11, n12, n22 = f.w2
        qf1, qf2 = q[2], q[3]
        delta = q[1] + dp * qf1
        c, s = math.cos(delta), math.sin(delta)
        # the nonzero entries (0 and 2) of a0, a1, h; g = (1, 1, dp, 0)
        A0, A2 = -c * phi1 * qf1 + s * L1, s * phi1
        B0, B2 = s * phi1 * qf1 + c * L1, c * phi1
        H0, H2 = n01 * B0 - n02 * qf2 * A0, n01 * B2 - n02 * qf2 * A2
        gam = n11 + n22 * qf2 * qf2
        (r00, r01, r02, r03), (_, r11, r12, r13), (_, _, r22, r23), (_, _, _, r33) = f.rot
        M02 = r02 + n00 * (A0 * A2 + B0 * B2) + H0 * dp + H2 + gam * dp + x1p
        M03, M12, M23 = r03 + n02 * B0 + n12, r12 + H2 + gam * dp, r23 + n02 * B2 + n12 * dp
        M01, M13 = r01 + H0 + gam, r13 + n12
        M = ((r00 + n00 * (A0 * A0 + B0 * B0) + 2.0 * H0 + gam + x11 + xpp * qf1 * qf1, M01, M02, M03),
             (M01, r11 + gam, M12, M13),
             (M02, M12, r22 + n00 * (A2 * A2 + B2 * B2) + 2.0 * H2 * dp + gam * dp * dp + xpp, M23),
             (M03, M13, M23, r33 + n22))
        qd0, qd1, qd2, qd3 = qd
        pa0, pa1, pg = A0 * qd0 + A2 * qd2, B0 * qd0 + B2 * qd2, qd0 + qd1 + dp * qd2

        def part(D0: float, D2: float, E0: float, E2: float, dq: float) -> tuple[float, ...]:
            """(dM_k q', q'^T dM_k q') of link 2 for d a0 = (D0, 0, D2, 0), d a1 = (E0, 0, E2, 0), d q_f2."""
            dH0, dH2 = n01 * E0 - n02 * (dq * A0 + qf2 * D0), n01 * E2 - n02 * (dq * A2 + qf2 * D2)
            dgam = 2.0 * n22 * qf2 * dq
            pda0, pda1, pdh = D0 * qd0 + D2 * qd2, E0 * qd0 + E2 * qd2, dH0 * qd0 + dH2 * qd2
            pdk = n02 * pda1
            return (n00 * (D0 * pa0 + A0 * pda0 + E0 * pa1 + B0 * pda1) + dH0 * pg + pdh + n02 * E0 * qd3
                    + dgam * pg,
                    pdh + dgam * pg,
                    n00 * (D2 * pa0 + A2 * pda0 + E2 * pa1 + B2 * pda1) + dH2 * pg + dp * pdh + n02 * E2 * qd3
                    + dgam * dp * pg,
                    pdk,
                    2.0 * (n00 * (pda0 * pa0 + pda1 * pa1) + pdh * pg + pdk * qd3) + dgam * pg * pg)

        d1 = part(B0, B2, -A0, -A2, 0.0)  # q_r2: d a0 / d delta = a1, d a1 / d delta = -a0
        d2 = part(dp * B0 - c * phi1, dp * B2, -dp * A0 + s * phi1, -dp * A2, 0.0)  # q_f1 (delta and explicit)
        d3 = part(0.0, 0.0, 0.0, 0.0, 1.0)  # q_f2
        # link 1's own term: d M_1 / d q_f1 = 2 W1_pp q_f1 e0 e0^T
        e1 = 2.0 * xpp * qf1 * qd0
        cq = (qd1 * d1[0] + qd2 * (d2[0] + e1) + qd3 * d3[0],
              qd1 * d1[1] + qd2 * d2[1] + qd3 * d3[1] - 0.5 * d1[4],
              qd1 * d1[2] + qd2 * d2[2] + qd3 * d3[2] - 0.5 * (d2[4] + e1 * qd0),
              qd1 * d1[3] + qd2 * d2[3] + qd3 * d3[3] - 0.5 * d3[4])
        value = (M, cq)
        object.__setattr__(self, "_last_inertia_floats", (key, value))
        return value

    def accelerations_floats(self, q: list[float], qd: list[float], u: list[float]) -> list[float]:
        """q'' = M^-1 (H u - C q' - K q - D q') on Python floats (``inertia_floats``, a Cholesky solve; the
        closed loop's float route, ``MechanicalModel.accelerations`` to rounding)."""
        M, cq = self.inertia_floats(q, qd)
        f = self._floats
        assert f is not None
        (k1, k2), (d1, d2) = f.k, f.d
        rhs = [u[0] - cq[0], u[1] - cq[1], -cq[2] - (k1 * q[2] + d1 * qd[2]), -cq[3] - (k2 * q[3] + d2 * qd[3])]
        return solve_spd(M, rhs)

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics q'' (``accelerations_floats``: the floats of the closed loop's float route)."""
        return np.array(self.accelerations_floats(np.asarray(q, dtype=float).tolist(),
                                                  np.asarray(qd, dtype=float).tolist(),
                                                  np.asarray(u, dtype=float).tolist()))

    def stiffness_matrix(self) -> np.ndarray:
        """K = diag(0, 0, k_1, k_2) [N m / unit q_f^2]."""
        return self._terms[1].copy()

    def damping_matrix(self) -> np.ndarray:
        """D = diag(0, 0, 2 zeta_i omega_i m_link_i) (modal damping)."""
        return self._terms[2].copy()

    def forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Everything but the inputs: K q + D q'."""
        _, K, D = self._terms
        return K @ np.asarray(q, dtype=float) + D @ np.asarray(qd, dtype=float)

    def input_matrix(self, q: np.ndarray) -> np.ndarray:
        """H = [[1, 0], [0, 1], [0, 0], [0, 0]] (motor torques on the joint angles)."""
        return _H.copy()

    def potential_energy(self, q: np.ndarray) -> float:
        """Elastic energy 1/2 (k_1 q_f1^2 + k_2 q_f2^2) [J]."""
        q = np.asarray(q, dtype=float)
        return 0.5 * float(q @ self.stiffness_matrix() @ q)

    # --- kinematics ------------------------------------------------------------------------------
    def link_angles(self, q: np.ndarray) -> tuple[float, float]:
        """(theta_1, theta_2): base-tangent angles of link 1 and link 2 from the x axis [rad]."""
        q = np.asarray(q, dtype=float)
        return float(q[0]), float(q[0] + q[1] + self.modes[0].dphi_L * q[2])

    def point(self, q: np.ndarray, link: int, x: float) -> np.ndarray:
        """Position [m] of the point at abscissa x [m] of link 1 or 2 (deflected)."""
        q = np.asarray(q, dtype=float)
        th1, th2 = self.link_angles(q)
        md1, md2 = self.modes
        if link == 1:
            return _rot(th1) @ np.array([x, md1.phi(x) * q[2]])
        o2 = _rot(th1) @ np.array([self.L[0], md1.phi_L * q[2]])
        return o2 + _rot(th2) @ np.array([x, md2.phi(x) * q[3]])

    def output(self, q: np.ndarray) -> np.ndarray:
        """Tip position [x, y] [m], with the deflections."""
        return self.point(q, 2, self.L[1])

    def rigid_output(self, q: np.ndarray) -> np.ndarray:
        """Tip position of the rigid arm at the joint angles q_r (deflections ignored) [m]."""
        q = np.asarray(q, dtype=float)
        return np.array([self.L[0] * np.cos(q[0]) + self.L[1] * np.cos(q[0] + q[1]),
                         self.L[0] * np.sin(q[0]) + self.L[1] * np.sin(q[0] + q[1])])

    def signals(self, q: np.ndarray, qd: np.ndarray) -> dict[str, float]:
        """Virtual angles, their rates and the tip deflections w_i(L_i) [m]."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        Q = self.virtual_angles(q)
        Qd = qd[:2] + self.beta * qd[2:]
        return {"Q1": float(Q[0]), "Q2": float(Q[1]), "Q1_dot": float(Qd[0]), "Q2_dot": float(Qd[1]),
                "w1_tip": float(self.modes[0].phi_L * q[2]), "w2_tip": float(self.modes[1].phi_L * q[3])}


__all__ = ["TwoFlexibleLink"]
