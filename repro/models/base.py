"""The model contract shared by every mechanical system (DESIGN.md, "Model").

Every model is a plain frozen dataclass whose fields are its physical parameters (units in comments). It
describes

    M(q) q'' + C(q, q') q' + forces(q, q') = H(q) u,

with ``M`` symmetric positive definite and ``d/dt M - 2 C`` skew-symmetric. A model supplies ``n``, ``m``,
``mass_matrix``, ``mass_matrix_derivatives`` (the partial derivatives dM/dq_k), ``forces``,
``input_matrix`` and ``output``; the Coriolis matrix is then built here from the Christoffel symbols of
the first kind, which makes the skew-symmetry hold by construction.
"""

from __future__ import annotations

from typing import Any, Protocol, Sequence, runtime_checkable

import numpy as np


class Model(Protocol):
    """The model contract (DESIGN.md, "Model"): M(q) q'' + C(q, q') q' + forces(q, q') = H(q) u."""

    n: int  # generalised coordinates
    m: int  # inputs
    output_names: tuple[str, ...]  # names of the entries of output(q)

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q), (n, n), symmetric positive definite."""

    def coriolis_matrix(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """C(q, q'), (n, n), with d/dt M - 2 C skew-symmetric."""

    def forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Everything but the inputs (stiffness, damping, gravity, friction), (n,)."""

    def input_matrix(self, q: np.ndarray) -> np.ndarray:
        """H(q), (n, m)."""

    def output(self, q: np.ndarray) -> np.ndarray:
        """The task-space output (end-effector position)."""

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics q''."""

    def signals(self, q: np.ndarray, qd: np.ndarray) -> dict[str, float]:
        """Named quantities worth logging at one sample (deformations, velocities)."""

    def spring_matrices(self) -> tuple[np.ndarray, np.ndarray] | None:
        """(K_s, C_s), the stiff spring and damper matrices, or None when nothing is stiff."""


@runtime_checkable
class FloatDynamics(Protocol):
    """A model whose forward dynamics is written on Python floats (the closed loop's float route: one
    conversion of the state per evaluation); ``accelerations`` gives the same floats as an array."""

    def accelerations_floats(self, q: list[float], qd: list[float], u: list[float]) -> list[float]:
        """q'' at (q, q', u), each a list of n, n, m floats."""


@runtime_checkable
class BatchedDynamics(Protocol):
    """A model that evaluates its forward dynamics on a stack of states at once (an implicit solver's
    finite-difference Jacobian: all columns in one call)."""

    def batched_accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """q'' at the states (m, n) for the inputs (m, n_u), (m, n)."""


@runtime_checkable
class EndEffectorCoordinates(Protocol):
    """A model whose motor coordinates follow from end-effector coordinates (an initial state given as
    ``sim.p0``)."""

    def from_end_effector(self, p: np.ndarray) -> np.ndarray:
        """Motor coordinates of the end-effector coordinates p."""

    def psi_jacobian(self, p: np.ndarray) -> np.ndarray:
        """d q / d p at p."""


@runtime_checkable
class EndEffectorFloats(Protocol):
    """A model with end-effector coordinates p (q = psi(p)) and a constant input matrix, whose terms a law
    in end-effector coordinates needs are written on Python floats (the CRCTC law's float route)."""

    n: int  # generalised coordinates

    def end_effector_floats(self, q: Sequence[float], qd: Sequence[float]
                            ) -> tuple[list[float], list[float], list[list[float]], list[list[float]]]:
        """(p, p', Psi(p), Psi'(p, p')) at (q, q'), Psi = d psi / d p."""

    def dynamics_floats(self, q: Sequence[float], qd: Sequence[float], w: Sequence[float]
                        ) -> tuple[list[list[float]], list[float], list[float]]:
        """(M(q), C(q, q') w, forces(q, q')) with the Christoffel C of ``coriolis_matrix``."""

    def input_matrix(self, q: np.ndarray) -> np.ndarray:
        """H, (n, m), the same at every q."""


def christoffel_coriolis(dM: np.ndarray, qd: np.ndarray) -> np.ndarray:
    """Coriolis matrix from the partial derivatives of the mass matrix.

    Parameters
    ----------
    dM : ndarray, shape (n, n, n)
        ``dM[k] = dM/dq_k``.
    qd : ndarray, shape (n,)
        Generalised velocities.

    Returns
    -------
    ndarray, shape (n, n)
        ``C[i, j] = sum_k 1/2 (dM[k][i, j] + dM[j][i, k] - dM[i][j, k]) qd[k]``, for which
        ``d/dt M - 2 C`` is skew-symmetric.
    """
    term1 = np.einsum("kij,k->ij", dM, qd)
    term2 = np.einsum("jik,k->ij", dM, qd)
    term3 = np.einsum("ijk,k->ij", dM, qd)
    return 0.5 * (term1 + term2 - term3)


class MechanicalModel:
    """Mixin giving the Coriolis matrix and the energy from the model's own mass matrix.

    Subclasses are frozen dataclasses that define ``n``, ``m``, ``mass_matrix(q)``,
    ``mass_matrix_derivatives(q)`` (shape (n, n, n)), ``forces(q, qd)``, ``input_matrix(q)`` and
    ``output(q)``.
    """

    n: int
    m: int

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def mass_matrix_derivatives(self, q: np.ndarray) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def coriolis_matrix(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Coriolis and centrifugal matrix C(q, q') from the Christoffel symbols of M."""
        return christoffel_coriolis(self.mass_matrix_derivatives(q), np.asarray(qd, dtype=float))

    def kinetic_energy(self, q: np.ndarray, qd: np.ndarray) -> float:
        """Kinetic energy T = 1/2 q'^T M(q) q' [J]."""
        qd = np.asarray(qd, dtype=float)
        return 0.5 * float(qd @ self.mass_matrix(q) @ qd)

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics q'' = M^-1 (H u - C q' - forces)."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        rhs = self.input_matrix(q) @ np.asarray(u, dtype=float) - self.coriolis_matrix(q, qd) @ qd
        rhs = rhs - self.forces(q, qd)
        return np.linalg.solve(self.mass_matrix(q), rhs)

    def forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def input_matrix(self, q: np.ndarray) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def spring_matrices(self) -> tuple[np.ndarray, np.ndarray] | None:
        """No stiff spring by default (a model with one overrides this)."""
        return None


def as_number(name: str, value: Any) -> float:
    """``float(value)``; a ValueError naming the parameter when it is not a number."""
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None


def require_positive(name: str, value: Any, *, allow_zero: bool = False) -> None:
    """Raise ``ValueError`` naming the parameter when a physical value is meaningless (or no number)."""
    value = as_number(name, value)
    if not np.isfinite(value) or value < 0 or (value == 0 and not allow_zero):
        bound = ">= 0" if allow_zero else "> 0"
        raise ValueError(f"{name} must be finite and {bound}, got {value!r}")
