"""Clamped-mass modes of a uniform Euler-Bernoulli beam (assumed-modes shape functions of a flexible link).

Beam equation and boundary conditions
-------------------------------------
A uniform beam of length ``L`` [m], linear density ``rho`` [kg/m] and rigidity ``EI`` [N m^2], clamped at the
hub (x = 0) and carrying at its tip (x = L) a point mass ``M_L`` [kg] with rotary inertia ``J_L`` [kg m^2],
has the Lagrangian

    T = 1/2 int rho w_t^2 dx + 1/2 M_L w_t(L)^2 + 1/2 J_L w_xt(L)^2,      V = 1/2 int EI w_xx^2 dx.

Hamilton's principle (two integrations by parts of ``int EI w_xx dw_xx``) gives
``rho w_tt + EI w_xxxx = 0`` and at the tip ``M_L w_tt(L) = EI w_xxx(L)`` (shear force) and
``J_L w_xtt(L) = -EI w_xx(L)`` (bending moment).
With ``w = phi(x) e^{i w t}`` these are the signs of the brief:

    EI phi''(L) = J_L w^2 phi'(L),      EI phi'''(L) = -M_L w^2 phi(L),      w^2 = EI b^4 / rho,

and ``phi(x) = C1 (cos bx - cosh bx) + C2 (sin bx - sinh bx)`` satisfies ``phi(0) = phi'(0) = 0``. The two
tip conditions are a 2 x 2 linear system in (C1, C2) whose determinant, written in lambda = b L with the
mass ratio mu = M_L / (rho L) and inertia ratio iota = J_L / (rho L^3), is the frequency equation

    row 1 (moment / b^2): phi''/b^2 - iota lambda^3 phi'/b = 0,
    row 2 (shear / b^3):  phi'''/b^3 + mu lambda phi = 0.

It equals ``2 (1 + cos lambda cosh lambda)`` for a free tip and 4 at lambda = 0 (no spurious root at zero).
Roots are bracketed on a fine grid in lambda and refined with ``scipy.optimize.brentq``.

Normalisation (De Luca and Siciliano): ``int rho phi^2 + M_L phi(L)^2 + J_L phi'(L)^2 = modal_mass``
(default: the beam mass rho L), sign chosen so that ``phi(L) > 0``. Integrals use a 96-point Gauss-Legendre
rule, exact to round-off for these entire functions at the low wavenumbers involved.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from repro.models.base import require_positive

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(96)


def _basis(lam: np.ndarray | float, xi: np.ndarray | float) -> np.ndarray:
    """Rows [phi, phi'/b, phi''/b^2, phi'''/b^3] of the two basis functions at xi = x/L, shape (4, 2, ...)."""
    z = np.asarray(lam) * np.asarray(xi)
    c, s, ch, sh = np.cos(z), np.sin(z), np.cosh(z), np.sinh(z)
    return np.array([[c - ch, s - sh],
                     [-s - sh, c - ch],
                     [-c - ch, -s - sh],
                     [s - sh, -c - ch]])


def _tip_matrix(lam: float, mu: float, iota: float) -> np.ndarray:
    """The 2 x 2 matrix of the tip conditions (scaled rows, see the module docstring)."""
    f = _basis(lam, 1.0)
    return np.array([f[2] - iota * lam**3 * f[1], f[3] + mu * lam * f[0]])


def frequency_determinant(lam: float, mu: float, iota: float) -> float:
    """Determinant of the clamped-mass frequency equation at lambda = b L (zero at a natural frequency)."""
    return float(np.linalg.det(_tip_matrix(lam, mu, iota)))


def frequency_roots(mu: float, iota: float, n_roots: int = 1, lam_max: float = 60.0) -> np.ndarray:
    """The first ``n_roots`` roots lambda = b L of the frequency equation (bracketing + brentq)."""
    from scipy.optimize import brentq  # here, not at import: scipy.optimize is ~0.2 s of every command

    grid = np.linspace(1e-6, lam_max, 6001)
    # scale by the growth e^lambda so the scan does not lose sign information for large lambda
    f = _basis(grid, 1.0)
    r1 = f[2] - iota * grid**3 * f[1]
    r2 = f[3] + mu * grid * f[0]
    vals = (r1[0] * r2[1] - r1[1] * r2[0]) * np.exp(-grid)
    roots: list[float] = []
    for a, b, fa, fb in zip(grid[:-1], grid[1:], vals[:-1], vals[1:]):
        if fa == 0.0:
            roots.append(float(a))
        elif fa * fb < 0:
            roots.append(brentq(frequency_determinant, a, b, args=(mu, iota), xtol=1e-14, rtol=1e-15))
        if len(roots) >= n_roots:
            break
    if len(roots) < n_roots:
        raise ValueError(f"found only {len(roots)} roots of the frequency equation below lambda = {lam_max}")
    return np.array(roots[:n_roots])


@dataclass(frozen=True)
class BeamMode:
    """One normalised clamped-mass mode and the modal integrals the assumed-modes Lagrangian needs."""

    L: float  # [m] beam length
    rho: float  # [kg/m] linear density
    EI: float  # [N m^2] flexural rigidity
    M_L: float  # [kg] tip mass
    J_L: float  # [kg m^2] tip rotary inertia
    lam: float  # [-] lambda = b L, root of the frequency equation
    C1: float  # [-] coefficient of (cos bx - cosh bx) after normalisation
    C2: float  # [-] coefficient of (sin bx - sinh bx) after normalisation
    omega: float  # [rad/s] natural frequency sqrt(EI/rho) b^2
    modal_mass: float  # [kg] int rho phi^2 + M_L phi(L)^2 + J_L phi'(L)^2 (the normalisation)
    stiffness: float  # [N m^2 / m^2 = N/m per unit q_f^2] k = int EI phi''^2 dx (= omega^2 modal_mass)
    phi_L: float  # [-] phi(L), tip deflection per unit modal coordinate
    dphi_L: float  # [1/m] phi'(L), tip slope per unit modal coordinate
    int_rho_phi: float  # [kg] int rho phi dx
    int_rho_x_phi: float  # [kg m] int rho x phi dx (the coupling of the mode to the rigid rotation)
    int_rho_phi2: float  # [kg] int rho phi^2 dx (beam part of the modal mass)

    @property
    def b(self) -> float:
        """Wavenumber b = lambda / L [1/m]."""
        return self.lam / self.L

    @property
    def frequency_hz(self) -> float:
        """Natural frequency [Hz]."""
        return self.omega / (2.0 * np.pi)

    def derivative(self, x: np.ndarray | float, order: int = 0) -> np.ndarray:
        """d^order phi / dx^order at x [m] (order 0..3)."""
        f = _basis(self.lam, np.asarray(x, dtype=float) / self.L)[order]
        return self.b**order * (self.C1 * f[0] + self.C2 * f[1])

    def phi(self, x: np.ndarray | float) -> np.ndarray:
        """The mode shape phi(x) [-]."""
        return self.derivative(x, 0)

    def boundary_residuals(self) -> np.ndarray:
        """[phi(0), phi'(0), EI phi''(L) - J_L w^2 phi'(L), EI phi'''(L) + M_L w^2 phi(L)] (all ~0)."""
        w2 = self.omega**2
        return np.array([self.derivative(0.0, 0), self.derivative(0.0, 1),
                         self.EI * self.derivative(self.L, 2) - self.J_L * w2 * self.derivative(self.L, 1),
                         self.EI * self.derivative(self.L, 3) + self.M_L * w2 * self.derivative(self.L, 0)])

    def mass_inner(self, other: "BeamMode") -> float:
        """Mass-operator inner product int rho phi psi + M_L phi(L) psi(L) + J_L phi'(L) psi'(L)."""
        x, w = gauss_rule(self.L)
        return float(self.rho * np.sum(w * self.phi(x) * other.phi(x))
                     + self.M_L * self.phi_L * other.phi_L + self.J_L * self.dphi_L * other.dphi_L)


def gauss_rule(L: float) -> tuple[np.ndarray, np.ndarray]:
    """Gauss-Legendre nodes and weights on [0, L]."""
    return 0.5 * L * (_GAUSS_X + 1.0), 0.5 * L * _GAUSS_W


def clamped_mass_modes(L: float, rho: float, EI: float, M_L: float = 0.0, J_L: float = 0.0,
                       n_modes: int = 1, modal_mass: float | None = None,
                       prefix: str = "") -> list[BeamMode]:
    """The first ``n_modes`` normalised clamped-mass modes; ``prefix`` names parameters in errors."""
    for name, value, zero in (("L", L, False), ("rho", rho, False), ("EI", EI, False),
                              ("M_L", M_L, True), ("J_L", J_L, True)):
        require_positive(f"{prefix}{name}", float(value), allow_zero=zero)
    mass = float(rho * L) if modal_mass is None else float(modal_mass)
    require_positive(f"{prefix}modal_mass", mass)
    mu, iota = M_L / (rho * L), J_L / (rho * L**3)
    x, w = gauss_rule(L)
    modes = []
    for lam in frequency_roots(mu, iota, n_modes):
        A = _tip_matrix(lam, mu, iota)
        # null vector of A: (C1, C2) proportional to (A12, -A11) or (A22, -A21), whichever is larger
        v = np.array([A[0, 1], -A[0, 0]]) if np.abs(A[0]).sum() >= np.abs(A[1]).sum() else \
            np.array([A[1, 1], -A[1, 0]])
        v = v / np.linalg.norm(v)
        b = lam / L
        f = _basis(lam, x / L)
        fL = _basis(lam, 1.0)
        phi, d2 = f[0].T @ v, b**2 * (f[2].T @ v)
        phiL, dphiL = float(fL[0] @ v), float(b * (fL[1] @ v))
        scale_sq = rho * np.sum(w * phi**2) + M_L * phiL**2 + J_L * dphiL**2
        s = np.sqrt(mass / scale_sq) * (1.0 if phiL >= 0 else -1.0)
        v, phi, d2, phiL, dphiL = s * v, s * phi, s * d2, s * phiL, s * dphiL
        modes.append(BeamMode(
            L=float(L), rho=float(rho), EI=float(EI), M_L=float(M_L), J_L=float(J_L), lam=float(lam),
            C1=float(v[0]), C2=float(v[1]), omega=float(np.sqrt(EI / rho) * b**2), modal_mass=mass,
            stiffness=float(EI * np.sum(w * d2**2)), phi_L=phiL, dphi_L=dphiL,
            int_rho_phi=float(rho * np.sum(w * phi)), int_rho_x_phi=float(rho * np.sum(w * x * phi)),
            int_rho_phi2=float(rho * np.sum(w * phi**2))))
    return modes


def first_clamped_mass_mode(L: float, rho: float, EI: float, M_L: float = 0.0, J_L: float = 0.0,
                            modal_mass: float | None = None, prefix: str = "") -> BeamMode:
    """The first normalised clamped-mass mode (see ``clamped_mass_modes``)."""
    return clamped_mass_modes(L, rho, EI, M_L, J_L, 1, modal_mass, prefix)[0]


__all__ = ["BeamMode", "clamped_mass_modes", "first_clamped_mass_mode", "frequency_determinant",
           "frequency_roots", "gauss_rule"]
