"""Tests for repro.analysis.reference_equation: the perfect-tracking reference dynamics (eqs. 14, 21)."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from repro.analysis.floquet import floquet
from repro.analysis.reference_equation import (PerfectTrackingReference, UnactuatedRowFloats,
                                               unactuated_row)
from repro.models.xy_table import XYTable
from repro.trajectories.circle import Circle


@pytest.fixture(scope="module")
def reference() -> PerfectTrackingReference:
    """Default table (friction on) on the paper's circle, period 2 s."""
    return PerfectTrackingReference(XYTable(), Circle())


def test_jacobian_and_forcing_are_periodic(reference: PerfectTrackingReference) -> None:
    """R(t + T) = R(t) and s(t + T) = s(t), T the period of the desired motion."""
    T = reference.trajectory.period
    rng = np.random.default_rng(31)
    for t in rng.uniform(0.0, T, 8):
        R = reference.jacobian(t)
        assert_allclose(reference.jacobian(t + T), R, rtol=1e-6, atol=1e-6 * np.abs(R).max())
        assert_allclose(reference.jacobian(t + 3 * T), R, rtol=1e-6, atol=1e-6 * np.abs(R).max())
        s = reference.forcing(t)
        assert_allclose(reference.forcing(t + T), s, rtol=1e-9, atol=1e-12)
        assert_allclose(R[0], [0.0, 1.0], rtol=0, atol=1e-9)  # first-order form of a 2nd-order ODE


def closed_form_jacobian(model: XYTable, traj: Circle, t: float, friction: bool = False) -> np.ndarray:
    """R(t) of the linearised reference equation, derived by virtual work (NOTES sec. 5),
    independently of the Lagrangian code: a displacement of phi3 alone moves x_L and turns the
    transverse about the end-effector's fixed (x, y),

        mu(t) rho'' + 2 mu'(t) rho' + [mu''(t) + k d + kappa(t)] rho = forcing,
        mu = m_s (y + d/2) + m_t y / 2 + m_t l^2 / (12 d),   kappa = -m_e y'' (y + d/2) / d (rigid), 0 (sheared),

    i.e. (mu rho)'' + (k d + kappa) rho = forcing: kappa is the end-effector's inertial force along the
    transverse, m_e y'', acting on the lever rho (y + d/2) / d of a rigid transverse. With the smoothed
    friction w3 tanh(x_L'/v_s) of the left slide, x_L' = x' - (y + d/2) rho' - y' rho adds
    c_f [(y + d/2) rho' + y' rho], c_f = (w3 / v_s) sech^2(x'/v_s): a damping of rho.
    """
    (_, y), (x_dot, yd), (_, ydd) = traj(t)
    d = model.d
    mu = model.m_s * (y + d / 2) + model.m_t * y / 2 + model.m_t * model.l**2 / (12 * d)
    mud, mudd = (model.m_s + model.m_t / 2) * yd, (model.m_s + model.m_t / 2) * ydd
    kappa = -model.m_e * ydd * (y + d / 2) / d if model.is_rigid else 0.0
    v_s = model.friction_smoothing
    c_f = model.w[2] / v_s / np.cosh(x_dot / v_s) ** 2 if friction else 0.0
    return np.array([[0.0, 1.0], [-(mudd + model.k * d + kappa + c_f * yd) / mu,
                                  -(2.0 * mud + c_f * (y + d / 2)) / mu]])


@pytest.mark.parametrize("friction", [False, True], ids=["frictionless", "friction"])
@pytest.mark.parametrize("kinematics", ["rigid", "sheared"])
@pytest.mark.parametrize("k", [0.0, 0.46, 460.0])
def test_jacobian_matches_virtual_work(kinematics: str, k: float, friction: bool) -> None:
    """R(t) from the model's unactuated row equals the closed form derived by virtual work."""
    traj = Circle()
    model = XYTable(k=k, kinematics=kinematics)
    ref = PerfectTrackingReference(model, traj, friction=friction)
    for t in np.concatenate([np.linspace(0.0, 2.0, 9), [0.003, 0.999]]):  # near x' = 0 too
        R = closed_form_jacobian(model, traj, t, friction)
        assert_allclose(ref.jacobian(t), R, rtol=1e-6, atol=1e-6 * np.abs(R).max())


def test_simulated_equation_is_dissipative() -> None:
    """With the smoothed friction the one-period map contracts area: det Phi(T) = exp(int_0^T tr R dt)
    (Liouville) with tr R = -(2 mu' + c_f (y + d/2)) / mu from the closed form; mu' integrates to zero
    over a period, so det Phi(T) < 1 comes from the friction alone, and both |mu_i| < 1."""
    traj = Circle()
    model = XYTable()
    res = floquet(PerfectTrackingReference(model, traj, friction=True).jacobian, traj.period)
    t = np.linspace(0.0, traj.period, 20001)
    tr = np.array([np.trace(closed_form_jacobian(model, traj, ti, True)) for ti in t])
    liouville = np.exp(np.sum(0.5 * (tr[1:] + tr[:-1]) * np.diff(t)))
    assert_allclose(np.linalg.det(res.monodromy), liouville, rtol=1e-4)
    assert liouville < 1e-6
    assert np.all(np.abs(res.multipliers) < 1.0)
    assert res.classify() == "asymptotically stable"
    with pytest.raises(ValueError, match="friction_smoothing"):
        PerfectTrackingReference(XYTable(friction_smoothing=0.0), traj, friction=True)


def test_no_spring_free_particle_only_for_the_sheared_transverse() -> None:
    """With k = 0 the sheared model's equation is (mu rho)'' = forcing: a free particle in mu rho, both
    multipliers 1 (a unit Jordan block). The rigid transverse keeps the end-effector's lever term
    kappa(t) = -m_e y'' (y + d/2)/d, so (mu rho)'' + kappa rho = forcing is a Hill equation; for the
    paper's circle it lies in an instability tongue: a real reciprocal pair (1.23, 0.81), det Phi = 1.
    """
    traj = Circle()
    sheared = floquet(PerfectTrackingReference(XYTable(k=0.0, kinematics="sheared"), traj).jacobian,
                      traj.period)
    assert_allclose(sheared.multipliers, [1.0, 1.0], rtol=0, atol=1e-3)
    assert_allclose(np.linalg.det(sheared.monodromy), 1.0, rtol=0, atol=1e-6)
    rigid = floquet(PerfectTrackingReference(XYTable(k=0.0), traj).jacobian, traj.period)
    mu = np.sort(rigid.multipliers.real)[::-1]
    assert_allclose(rigid.multipliers.imag, 0.0, rtol=0, atol=1e-9)
    assert_allclose(mu, [1.233, 0.811], rtol=0, atol=2e-3)
    assert_allclose(np.prod(mu), 1.0, rtol=0, atol=1e-6)
    # the same monodromy from the closed-form equation
    closed = floquet(lambda t: closed_form_jacobian(XYTable(k=0.0), traj, t), traj.period)
    assert_allclose(np.sort(closed.multipliers.real)[::-1], mu, rtol=1e-5)


@pytest.mark.parametrize("traj", [Circle(), Circle(radius=0.08, omega=2.0, center=(0.05, 0.03))],
                         ids=["paper-circle", "offset-circle"])
def test_default_multipliers_on_unit_circle(traj: Circle) -> None:
    """With the spring the multipliers lie on the unit circle and det(monodromy) = 1 (no dissipation).

    The XY-table model has Coulomb friction only (no viscous term), which R(t) leaves out, so the
    linearised zero dynamics are conservative; the damped variant is not applicable to this model.
    """
    ref = PerfectTrackingReference(XYTable(), traj)
    res = floquet(ref.jacobian, traj.period)
    assert_allclose(np.abs(res.multipliers), [1.0, 1.0], rtol=0, atol=1e-6)
    assert_allclose(np.linalg.det(res.monodromy), 1.0, rtol=0, atol=1e-6)
    assert abs(res.multipliers[0].imag) > 1e-3  # an elliptic (oscillating) pair, not +-1
    assert res.classify() == "marginal"


def test_rhs_solves_unactuated_row(reference: PerfectTrackingReference) -> None:
    """rho'' = rhs[1] makes the phi3 row of M q'' + C q' + K q + w vanish on the desired motion."""
    mdl = reference.model
    rng = np.random.default_rng(32)
    for _ in range(20):
        t = rng.uniform(0.0, 4.0)
        g = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.5, 0.5)])
        dg = reference.rhs(t, g)
        assert_allclose(dg[0], g[1], rtol=0, atol=0)
        pos, vel, acc = reference.trajectory(t)
        p = np.array([pos[0], pos[1], g[0]])
        pd = np.array([vel[0], vel[1], g[1]])
        pdd = np.array([acc[0], acc[1], dg[1]])
        q = mdl.from_end_effector(p)
        Psi = mdl.psi_jacobian(p)
        qd = Psi @ pd
        qdd = Psi @ pdd + mdl.psi_jacobian_rate(p, pd) @ pd
        terms = [mdl.mass_matrix(q) @ qdd, mdl.coriolis_matrix(q, qd) @ qd, mdl.forces(q, qd)]
        scale = max(abs(term[2]) for term in terms)
        assert scale > 0
        assert_allclose(sum(terms)[mdl.unactuated[0]], 0.0, rtol=0, atol=1e-12 * scale)
        # the rigid coordinates are on the circle: perfect tracking
        assert_allclose(mdl.output(q), pos, rtol=0, atol=1e-14)


# --- the row of eq. (21) against the former route, from the full matrices --------------------------


def matrix_rhs(model: XYTable, trajectory: Circle, t: float, g: np.ndarray) -> np.ndarray:
    """g' of eq. (21) as it was computed before the closed-form row: A = M Psi and
    G = M Psi' + C Psi in full, C the Christoffel matrix of ``coriolis_matrix``."""
    pos, vel, acc = trajectory(t)
    p = np.array([pos[0], pos[1], g[0]])
    pd = np.array([vel[0], vel[1], g[1]])
    q = model.from_end_effector(p)
    Psi = model.psi_jacobian(p)
    qd = Psi @ pd
    M = model.mass_matrix(q)
    A = M @ Psi
    G = M @ model.psi_jacobian_rate(p, pd) + model.coriolis_matrix(q, qd) @ Psi
    row, fl, rig = model.unactuated[0], model.flexible[0], list(model.rigid)
    num = A[row, rig] @ acc + G[row] @ pd + model.forces(q, qd)[row]
    return np.array([g[1], -num / A[row, fl]])


@dataclass(frozen=True)
class ThroughMatrices:
    """An XYTable seen only through the matrices of the model contract (no ``unactuated_row``), so that
    the reference takes the generic route of ``unactuated_row(model, ...)``."""

    kinematics: str = "rigid"
    w: tuple[float, float, float] = (30.0, 9.0, 20.0)
    k: float = 460.0
    _table: XYTable = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_table", XYTable(kinematics=self.kinematics, w=self.w, k=self.k))

    def __getattr__(self, name: str) -> Any:
        if name == "unactuated_row" or name.startswith("__"):
            raise AttributeError(name)
        return getattr(self._table, name)


MODELS = {f"{kin}-{fric}": (kin, w) for kin in ("rigid", "sheared")
          for fric, w in (("friction", (30.0, 9.0, 20.0)), ("frictionless", (0.0, 0.0, 0.0)))}


@pytest.mark.parametrize("case", list(MODELS))
def test_rhs_matches_the_matrix_route(case: str) -> None:
    """rhs by the model's closed-form row (XYTable) and by the generic row from M and dM/dq
    (C q' = sum_jk (dM_k[i, j] - 1/2 dM_i[j, k]) q'_j q'_k) equal the former full-matrix expression at
    random times and states, for both kinematics, with and without friction; rhs_stacked gives rhs's
    floats row by row, and R(t) agrees with the central differences of the former route."""
    kinematics, w = MODELS[case]
    traj = Circle()
    table = XYTable(kinematics=kinematics, w=w, k=460.0)
    generic = ThroughMatrices(kinematics=kinematics, w=w)
    assert isinstance(table, UnactuatedRowFloats) and not isinstance(generic, UnactuatedRowFloats)
    closed, through = PerfectTrackingReference(table, traj), PerfectTrackingReference(generic, traj)
    rng = np.random.default_rng(33)
    times = rng.uniform(0.0, 4.0, 30)
    states = np.column_stack([rng.uniform(-0.05, 0.05, 30), rng.uniform(-0.5, 0.5, 30)])
    for t, g in zip(times, states):
        old = matrix_rhs(table, traj, t, g)
        assert_allclose(closed.rhs(t, g), old, rtol=1e-12, atol=0.0)
        assert_allclose(through.rhs(t, g), old, rtol=1e-12, atol=0.0)
        stacked = closed.rhs_stacked(t, np.array([g, -g, 2.0 * g]))
        for row, gi in zip(stacked, (g, -g, 2.0 * g)):
            assert_array_equal(row, closed.rhs(t, gi))
    free = dataclasses.replace(table, w=(0.0, 0.0, 0.0))  # R(t) of eq. (12): the friction-free model
    h = closed.fd_step
    for t in times[:8]:
        R_old = np.column_stack([(matrix_rhs(free, traj, t, e) - matrix_rhs(free, traj, t, -e)) / (2.0 * h)
                                 for e in (np.array([h, 0.0]), np.array([0.0, h]))])
        assert_allclose(closed.jacobian(t), R_old, rtol=1e-6, atol=1e-6 * np.abs(R_old).max())
        assert_allclose(through.jacobian(t), R_old, rtol=1e-6, atol=1e-6 * np.abs(R_old).max())


def test_generic_row_is_the_closed_form_one() -> None:
    """unactuated_row(model, p, p') from the matrices and XYTable's closed form agree to rounding."""
    rng = np.random.default_rng(34)
    for kinematics in ("rigid", "sheared"):
        table = XYTable(kinematics=kinematics, com_ratio=1.25, k=460.0)
        for _ in range(20):
            p = np.array([rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.5, 0.5)])
            pd = rng.uniform(-0.5, 0.5, 3)
            a, b = unactuated_row(table, p, pd)
            a_closed, b_closed = table.unactuated_row(p.tolist(), pd.tolist())
            assert_allclose(a_closed, a, rtol=1e-13, atol=0.0)
            assert_allclose(b_closed, b, rtol=1e-12, atol=0.0)


class MatrixRouteReference(PerfectTrackingReference):
    """The reference as it was: rhs from the full matrices (``matrix_rhs``), one call per state, and
    R(t) by central differences of that rhs on the friction-free model."""

    def rhs(self, t: float, g: np.ndarray) -> np.ndarray:
        return matrix_rhs(self.model, self.trajectory, t, np.asarray(g, dtype=float))

    def rhs_stacked(self, t: float, G: np.ndarray) -> np.ndarray:
        return np.array([self.rhs(t, g) for g in G])

    def jacobian(self, t: float) -> np.ndarray:
        free = dataclasses.replace(self.model, w=(0.0, 0.0, 0.0))
        h = self.fd_step
        return np.column_stack([(matrix_rhs(free, self.trajectory, t, e)
                                 - matrix_rhs(free, self.trajectory, t, -e)) / (2.0 * h)
                                for e in (np.array([h, 0.0]), np.array([0.0, h]))])


@pytest.mark.slow
@pytest.mark.parametrize(("kinematics", "w", "solver"), [
    ("rigid", (30.0, 9.0, 20.0), "nonlinear"), ("rigid", (0.0, 0.0, 0.0), "nonlinear"),
    ("sheared", (30.0, 9.0, 20.0), "linear")], ids=["rigid-friction", "rigid-frictionless", "sheared-linear"])
def test_periodic_table_matches_the_matrix_route(monkeypatch: pytest.MonkeyPatch, kinematics: str,
                                                 w: tuple[float, float, float], solver: str) -> None:
    """The periodic reference tables (rho, rho', rho'' on 801 points: sec. 8.2's BVP, Newton shooting
    on eq. (21)) of the closed-form row and stacked evaluations equal those of the former route to
    1e-9 of each column's size (they differ by the rounding of the row, amplified by R(t)'s differences
    and the shooting's tolerances)."""
    import repro.controllers.crctc as crctc

    model, traj = XYTable(kinematics=kinematics, w=w, k=460.0), Circle()
    new = crctc.periodic_reference_table.__wrapped__(model, traj, solver)
    monkeypatch.setattr(crctc, "PerfectTrackingReference", MatrixRouteReference)
    old = crctc.periodic_reference_table.__wrapped__(model, traj, solver)
    assert_array_equal(new.x, old.x)
    for column in range(3):
        ref = old(old.x)[:, column]
        assert_allclose(new(new.x)[:, column], ref, rtol=1e-9, atol=1e-9 * np.abs(ref).max())
