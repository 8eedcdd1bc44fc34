"""Tests for repro.controllers.crctc (direct CRCTC, Veldpaus 1996 sec. 4): the closed loop it promises."""

from __future__ import annotations

import dataclasses

from dataclasses import dataclass

import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.controllers.crctc import DirectCRCTC
from repro.integrators import RK4
from repro.models.xy_table import XYTable
from repro.simulation import ClosedLoop
from repro.trajectories.circle import Circle

LAMBDA = (5.0, 4.0)
K_D = (20.0, 15.0, 0.8)
K_P = (100.0, 80.0, 1.5)


def m_star(model: XYTable, p: np.ndarray) -> np.ndarray:
    """M*(p) = Psi^T M(psi(p)) Psi."""
    Psi = model.psi_jacobian(p)
    return Psi.T @ model.mass_matrix(model.from_end_effector(p)) @ Psi


def c_star(model: XYTable, p: np.ndarray, pd: np.ndarray) -> np.ndarray:
    """C*(p, p') = Psi^T M Psi' + Psi^T C Psi."""
    q = model.from_end_effector(p)
    Psi = model.psi_jacobian(p)
    M = model.mass_matrix(q)
    return Psi.T @ M @ model.psi_jacobian_rate(p, pd) + Psi.T @ model.coriolis_matrix(q, Psi @ pd) @ Psi


@dataclass
class LoopState:
    """The closed-loop quantities of eq. (5) at one instant, computed here from the model alone."""

    p: np.ndarray
    pd: np.ndarray
    pdd: np.ndarray
    e: np.ndarray
    e_dot: np.ndarray
    e_r: np.ndarray
    e_r_dot: np.ndarray
    u: np.ndarray
    z_dot: np.ndarray


def loop_state(ctrl: DirectCRCTC, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> LoopState:
    """Apply the controller's u to the plant and form e, e_r and their rates (online reference)."""
    mdl = ctrl.model
    lam = np.diag(ctrl.Lambda)
    out = ctrl.evaluate(t, q, qd, z)
    qdd = mdl.accelerations(q, qd, out.u)
    p = mdl.to_end_effector(q)
    pd = mdl.end_effector_velocity(q, qd)
    Psi = mdl.psi_jacobian(p)
    pdd = np.linalg.solve(Psi, qdd - mdl.psi_jacobian_rate(p, pd) @ pd)
    th_d, th_d_dot, th_d_ddot = ctrl.trajectory(t)
    pr_d = np.concatenate([th_d_dot + lam @ (th_d - p[:2]), [z[1]]])
    pr_dd = np.concatenate([th_d_ddot + lam @ (th_d_dot - pd[:2]), [out.z_dot[1]]])
    e = np.concatenate([th_d - p[:2], [z[0] - p[2]]])
    e_dot = np.concatenate([th_d_dot - pd[:2], [out.z_dot[0] - pd[2]]])
    return LoopState(p, pd, pdd, e, e_dot, pr_d - pd, pr_dd - pdd, out.u, out.z_dot)


def lyapunov(ctrl: DirectCRCTC, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> float:
    """V = 1/2 e_r^T M* e_r + 1/2 e^T K_P e."""
    mdl = ctrl.model
    p = mdl.to_end_effector(q)
    pd = mdl.end_effector_velocity(q, qd)
    th_d, th_d_dot, _ = ctrl.trajectory(t)
    lam = np.diag(ctrl.Lambda)
    e = np.concatenate([th_d - p[:2], [z[0] - p[2]]])
    e_r = np.concatenate([th_d_dot + lam @ (th_d - p[:2]), [z[1]]]) - pd
    return 0.5 * e_r @ m_star(mdl, p) @ e_r + 0.5 * e @ np.diag(ctrl.K_P) @ e


def random_point(ctrl: DirectCRCTC, rng: np.random.Generator) -> tuple[float, np.ndarray, np.ndarray,
                                                                       np.ndarray]:
    """(t, q, qd, z) near the desired motion: cm position errors, mrad rotations."""
    mdl = ctrl.model
    t = rng.uniform(0.0, 2.0)
    pos, vel, _ = ctrl.trajectory(t)
    p = np.concatenate([pos + rng.uniform(-0.02, 0.02, 2), [rng.uniform(-0.05, 0.05)]])
    pd = np.concatenate([vel + rng.uniform(-0.05, 0.05, 2), [rng.uniform(-0.1, 0.1)]])
    z = np.array([rng.uniform(-0.05, 0.05), rng.uniform(-0.1, 0.1)])
    return t, mdl.from_end_effector(p), mdl.psi_jacobian(p) @ pd, z


@pytest.fixture(scope="module")
def online() -> DirectCRCTC:
    """Online CRCTC of the default table (friction on) on the paper's circle."""
    return DirectCRCTC(XYTable(), Circle(), Lambda=LAMBDA, K_D=K_D, K_P=K_P, reference="online")


def test_closed_loop_obeys_error_equation(online: DirectCRCTC) -> None:
    """M* e_r' + C* e_r + K_D e_r + K_P e = 0 (eq. 5) for the plant driven by the computed u."""
    rng = np.random.default_rng(21)
    mdl = online.model
    KD, KP = np.diag(K_D), np.diag(K_P)
    for _ in range(20):
        t, q, qd, z = random_point(online, rng)
        s = loop_state(online, t, q, qd, z)
        terms = [m_star(mdl, s.p) @ s.e_r_dot, c_star(mdl, s.p, s.pd) @ s.e_r, KD @ s.e_r, KP @ s.e]
        scale = max(np.abs(term).max() for term in terms)
        assert scale > 1e-3
        assert_allclose(sum(terms), np.zeros(3), rtol=0, atol=1e-9 * scale)


def test_online_reference_residual_is_zero(online: DirectCRCTC) -> None:
    """With the on-line reference the unactuated row of A p_r'' + h vanishes (eq. 9)."""
    rng = np.random.default_rng(22)
    for _ in range(20):
        t, q, qd, z = random_point(online, rng)
        u = online.evaluate(t, q, qd, z).u
        sig = online.signals(t, q, qd, z)
        assert_allclose(sig["residual"], 0.0, rtol=0, atol=1e-12 * (1.0 + np.abs(u).max()))
        assert_allclose(sig["rho_r"], z[0], rtol=0, atol=0)
        assert_allclose(sig["rho_r_dot"], z[1], rtol=0, atol=0)


def test_lyapunov_derivative_identity(online: DirectCRCTC) -> None:
    """dV/dt = -e_r^T K_D e_r - e^T K_P Lambda_full e, with dM*/dt by differences along the motion."""
    rng = np.random.default_rng(23)
    mdl = online.model
    KD, KP = np.diag(K_D), np.diag(K_P)
    lam_full = np.diag([*LAMBDA, 0.0])
    h = 1e-6
    for _ in range(20):
        t, q, qd, z = random_point(online, rng)
        s = loop_state(online, t, q, qd, z)
        Ms_dot = (m_star(mdl, s.p + h * s.pd) - m_star(mdl, s.p - h * s.pd)) / (2 * h)
        terms = [s.e_r @ m_star(mdl, s.p) @ s.e_r_dot, 0.5 * s.e_r @ Ms_dot @ s.e_r, s.e @ KP @ s.e_dot]
        expected = -s.e_r @ KD @ s.e_r - s.e @ KP @ lam_full @ s.e
        assert expected < 0
        assert_allclose(sum(terms), expected, rtol=0, atol=1e-7 * max(abs(x) for x in terms))


def test_lyapunov_function_does_not_increase_in_simulation() -> None:
    """Along a friction-free closed-loop run (RK4, continuous control, dt = 1 ms) V never increases.

    dV/dt <= -c V < 0 away from e = e_r = 0, so an increase over a step could only come from the
    integration error; RK4 at dt = 1e-3 s keeps that far below 1e-9 V(0) per step.
    """
    model = XYTable(w=(0.0, 0.0, 0.0))
    traj = Circle()
    ctrl = DirectCRCTC(model, traj, Lambda=LAMBDA, K_D=K_D, K_P=K_P, reference="online")
    loop = ClosedLoop(model, ctrl)
    pos, vel, _ = traj(0.0)
    p0 = np.array([pos[0] + 0.01, pos[1] - 0.01, 0.002])
    pd0 = np.array([vel[0] - 0.02, vel[1] + 0.01, 0.0])
    q0 = model.from_end_effector(p0)
    qd0 = model.psi_jacobian(p0) @ pd0
    x0 = loop.initial_state(0.0, q0, qd0)
    sol = RK4(dt=1e-3, hold=False).integrate(loop, x0, 0.0, 0.5)
    assert sol.status == "ok"
    V = np.array([lyapunov(ctrl, t, *loop.split(x)) for t, x in zip(sol.t, sol.x)])
    assert V[0] > 0
    tol = 1e-9 * V[0]
    assert np.max(np.diff(V)) <= tol
    assert V[-1] < 0.5 * V[0]  # and it does decrease substantially
    # quantitatively: V(t1) - V(0) is the integral of dV/dt = -e_r^T K_D e_r - e^T K_P Lambda_full e
    lam_full = np.diag([*LAMBDA, 0.0])
    rates = []
    for t, x in zip(sol.t, sol.x):
        s = loop_state(ctrl, t, *loop.split(x))
        rates.append(-s.e_r @ np.diag(K_D) @ s.e_r - s.e @ np.diag(K_P) @ lam_full @ s.e)
    rates = np.array(rates)
    integral = float(np.sum(0.5 * (rates[1:] + rates[:-1]) * np.diff(sol.t)))
    assert_allclose(V[-1] - V[0], integral, rtol=1e-4)  # trapezoid error ~ dt^2 / 12


@pytest.fixture(scope="module")
def periodic() -> DirectCRCTC:
    """Periodic-reference CRCTC of the default table on the circle (off-line BVP, slow to build)."""
    return DirectCRCTC(XYTable(), Circle(), Lambda=LAMBDA, K_D=K_D, K_P=K_P, reference="periodic")


@pytest.mark.slow
def test_periodic_reference(periodic: DirectCRCTC) -> None:
    """No controller state; desired_state is on the circle; the residual vanishes only on the orbit."""
    mdl = periodic.model
    traj = periodic.trajectory
    assert periodic.n_z == 0
    assert periodic.initial_state(0.0, np.zeros(3), np.zeros(3)).shape == (0,)
    q, qd = periodic.desired_state(0.0)
    pos, vel, _ = traj(0.0)
    assert_allclose(mdl.output(q), pos, rtol=0, atol=1e-14)
    assert_allclose(mdl.end_effector_velocity(q, qd)[:2], vel, rtol=0, atol=1e-14)
    assert_allclose(np.hypot(*mdl.output(q)), traj.radius, rtol=1e-12)
    assert periodic.evaluate(0.0, q, qd, np.zeros(0)).z_dot.shape == (0,)

    rng = np.random.default_rng(24)
    for t in rng.uniform(0.0, 2.0 * traj.period, 5):
        # on the desired motion (perfect tracking of rho_d) eq. (21) holds, up to the spline error
        q, qd = periodic.desired_state(t)
        u = periodic.evaluate(t, q, qd, np.zeros(0)).u
        assert_allclose(periodic.signals(t, q, qd, np.zeros(0))["residual"], 0.0, rtol=0,
                        atol=1e-7 * np.abs(u).max())
        # off it the unactuated row is not satisfied: u is a least-squares solution (eq. 23)
        p = mdl.to_end_effector(q) + np.array([0.01, -0.01, 0.02])
        pd = mdl.end_effector_velocity(q, qd) + np.array([0.02, 0.01, -0.05])
        q_off, qd_off = mdl.from_end_effector(p), mdl.psi_jacobian(p) @ pd
        u_off = periodic.evaluate(t, q_off, qd_off, np.zeros(0)).u
        assert abs(periodic.signals(t, q_off, qd_off, np.zeros(0))["residual"]) > 1e-4 * np.abs(u_off).max()


@pytest.mark.slow
def test_flexible_reference_is_the_spline_to_the_bit(periodic: DirectCRCTC) -> None:
    """The periodic flexible reference the law reads (on floats) is the periodic spline's value at t
    modulo the period, to the bit, over several periods."""
    spline = periodic.periodic_reference()
    period = float(periodic.trajectory.period)
    for t in np.random.default_rng(73).uniform(0.0, 5.0 * period, 200):
        assert list(periodic.flexible_reference(t, np.zeros(0))) == spline(t % period).tolist()


@pytest.mark.slow
def test_periodic_reference_from_the_table_store_is_the_computed_one(periodic: DirectCRCTC,
                                                                      tmp_path) -> None:  # noqa: ANN001
    """The table kept in a table store (as a command keeps it beside its cache) gives the spline the
    solver gives, bit for bit, without solving again (repro.table_store)."""
    from repro.controllers.crctc import periodic_reference_table
    from repro.table_store import TABLES, TableStore

    solved = periodic.periodic_reference()
    token = TABLES.set(TableStore.beside(tmp_path))
    try:
        periodic_reference_table.cache_clear()
        written = periodic.periodic_reference()  # solved again, and stored
        (path,) = (tmp_path / "tables").rglob("*.npy")
        periodic_reference_table.cache_clear()
        read = periodic.periodic_reference()
    finally:
        TABLES.reset(token)
        periodic_reference_table.cache_clear()
    for spline in (written, read):
        assert spline.c.tobytes() == solved.c.tobytes() and spline.x.tobytes() == solved.x.tobytes()
    assert path.stat().st_size > 801 * 4 * 8


@pytest.mark.slow
def test_projected_law_satisfies_all_three_equations(periodic: DirectCRCTC) -> None:
    """Eq. (25): with the flexible reference acceleration from the unactuated row, A p_r'' + h = H u holds
    in all three rows (tau[row] = 0), u differs from the least-squares (23), and the logged residual is
    the same A[row, fl] (rho_d'' - row's rho'') as (23)'s tau[row] (the size of (26)'s right-hand side)."""
    projected = dataclasses.replace(periodic, periodic_law="projected")
    mdl = periodic.model
    rng = np.random.default_rng(25)
    for t in rng.uniform(0.0, 4.0, 5):
        q, qd = periodic.desired_state(t)
        p = mdl.to_end_effector(q) + np.array([0.01, -0.01, 0.02])
        pd = mdl.end_effector_velocity(q, qd) + np.array([0.02, 0.01, -0.05])
        q_off, qd_off = mdl.from_end_effector(p), mdl.psi_jacobian(p) @ pd
        z = np.zeros(0)
        ls, pr = periodic._solve(t, q_off, qd_off, z), projected._solve(t, q_off, qd_off, z)
        assert pr["tau"][pr["row"]] == 0.0 or abs(pr["tau"][pr["row"]]) < 1e-15 * np.abs(pr["tau"]).max()
        assert_allclose(pr["residual"], ls["residual"], rtol=1e-10)
        assert abs(pr["residual"]) > 1e-6
        assert np.abs(pr["u"] - ls["u"]).max() > 1e-6


@dataclass(frozen=True)
class SineReference(DirectCRCTC):
    """DirectCRCTC whose periodic flexible reference is a given sinusoid instead of the off-line table (the
    law's algebra does not depend on where rho_d comes from, and the table takes seconds per model)."""

    def flexible_reference(self, t: float, z: np.ndarray) -> tuple[float, float, float | None]:
        if self.reference == "online":
            return super().flexible_reference(t, z)
        w = np.pi
        return 0.02 * np.sin(w * t), 0.02 * w * np.cos(w * t), -0.02 * w * w * np.sin(w * t)


def array_law(ctrl: DirectCRCTC, t: float, q: np.ndarray, qd: np.ndarray,
              z: np.ndarray) -> tuple[np.ndarray, np.ndarray, float]:
    """(u, z', residual) of eqs. (5)-(10), (23), (25) from the model's array terms: A = M Psi,
    G = M Psi' + C Psi with the Christoffel C of ``coriolis_matrix``, numpy's solve and pseudo-inverse (the
    route the law took before it was written on floats)."""
    mdl = ctrl.model
    rig, fl, row = list(mdl.rigid), mdl.flexible[0], mdl.unactuated[0]
    lam, kd, kp = ctrl._lam, ctrl._kd, ctrl._kp
    p = mdl.to_end_effector(q)
    pd = mdl.end_effector_velocity(q, qd)
    pos, vel, acc = ctrl.trajectory(t)
    rho_r, rho_rd, rho_rdd = ctrl.flexible_reference(t, z)
    pr_d = np.concatenate([vel + lam @ (pos - p[rig]), [rho_rd]])
    e = np.concatenate([pos - p[rig], [rho_r - p[fl]]])
    Psi = mdl.psi_jacobian(p)
    M = mdl.mass_matrix(q)
    A = M @ Psi
    G = M @ mdl.psi_jacobian_rate(p, pd) + mdl.coriolis_matrix(q, qd) @ Psi
    h = G @ pr_d + np.linalg.solve(Psi.T, kd @ (pr_d - pd) + kp @ e) + mdl.forces(q, qd)
    pr_dd = np.concatenate([acc + lam @ (vel - pd[rig]), [0.0]])
    row_rdd = -(A[row, rig] @ pr_dd[rig] + h[row]) / A[row, fl]
    projected = rho_rdd is not None and ctrl.periodic_law == "projected"
    pr_dd[fl] = row_rdd if rho_rdd is None or projected else rho_rdd
    tau = A @ pr_dd + h
    u = np.linalg.pinv(mdl.input_matrix(q)) @ tau
    residual = float(A[row, fl] * (rho_rdd - row_rdd)) if projected else float(tau[row])
    return u, np.array([rho_rd, pr_dd[fl]]), residual


@pytest.mark.parametrize("law", ["online", "least_squares", "projected"])
@pytest.mark.parametrize("friction", [True, False], ids=["friction", "frictionless"])
@pytest.mark.parametrize("com_ratio", [1.0, 1.25])
@pytest.mark.parametrize("kinematics", ["rigid", "sheared"])
def test_law_on_floats_is_the_array_law(kinematics: str, com_ratio: float, friction: bool, law: str) -> None:
    """The law on floats (``_law``, the closed loop's float route, also behind ``evaluate``) gives the u, z'
    and residual of the same equations from the model's matrices (``array_law``) to 1e-12, for both
    kinematics, both centres of mass, with and without friction, for the on-line reference and the periodic
    one with the least-squares (23) and projected (25) laws, with a full (non-diagonal) K_P, at states off
    the desired motion. The on-line residual tau[row] vanishes to rounding (compared to 1e-12 of |tau|)."""
    model = XYTable(kinematics=kinematics, com_ratio=com_ratio, w=(30.0, 9.0, 20.0) if friction else (0.0,) * 3)
    ref, periodic_law = ("online", "least_squares") if law == "online" else ("periodic", law)
    ctrl = SineReference(model, Circle(), Lambda=LAMBDA, K_D=K_D,
                         K_P=[[100.0, 5.0, 0.0], [5.0, 80.0, 0.0], [0.0, 0.0, 1.5]], reference=ref,
                         periodic_law=periodic_law)
    rng = np.random.default_rng(67)
    for _ in range(20):
        t, q, qd, z = random_point(ctrl, rng)
        z = z if ref == "online" else np.zeros(0)
        u_ref, z_dot_ref, residual_ref = array_law(ctrl, t, q, qd, z)
        out = ctrl.evaluate(t, q, qd, z)
        sol = ctrl._solve(t, q, qd, z)
        assert_allclose(out.u, u_ref, rtol=1e-12, atol=0.0)
        assert_allclose(sol["z_dot"], z_dot_ref, rtol=1e-12, atol=0.0)
        assert_allclose(out.z_dot, z_dot_ref if ref == "online" else np.zeros(0), rtol=1e-12, atol=0.0)
        scale = 1e-12 * np.abs(sol["tau"]).max() if law == "online" else 0.0
        assert_allclose(sol["residual"], residual_ref, rtol=1e-12, atol=scale)
        assert ctrl.evaluate_floats(t, q.tolist(), qd.tolist(), z.tolist()) == (out.u.tolist(), out.z_dot.tolist())


def test_model_without_float_terms_raises() -> None:
    """A model that lacks the terms on floats (``EndEffectorFloats``) is refused with a clear error."""
    with pytest.raises(ValueError, match="EndEffectorFloats"):
        DirectCRCTC(object(), Circle())


@pytest.mark.parametrize(("kwargs", "key"), [
    ({"Lambda": (5.0, 5.0, 5.0)}, r"controller\.Lambda"),
    ({"K_D": (20.0, -1.0, 1.0)}, r"controller\.K_D"),
    ({"K_P": [[1.0, 0.0], [0.0, 1.0]]}, r"controller\.K_P"),
    ({"reference": "foo"}, r"controller\.reference"),
    ({"periodic_law": "foo"}, r"controller\.periodic_law"),
])
def test_bad_gains_raise(kwargs: dict, key: str) -> None:
    """Meaningless gains or an unknown reference raise ValueError naming the key."""
    with pytest.raises(ValueError, match=key):
        DirectCRCTC(XYTable(), Circle(), **kwargs)
