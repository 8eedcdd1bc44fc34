"""The Polya-relaxed LPV-MPC linear programme: DPP, a second solver, the polynomial predictions, and the
worst-case bound it certifies; the UR5 controller's steps."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from scipy.optimize import linprog

from repro.analysis.lpv import combine, discretize
from repro.analysis.polya import polya_linear_constraints
from repro.controllers.aux02 import pose
from repro.analysis.compiled_lp import ClarabelLP, highs_optimum
from repro.controllers.lpv_mpc import (LPVMPC, PolyaLPVMPC, predicted_coefficients,
                                      predicted_coefficients_varying, reference_configurations, scheduled_terms,
                                      simplex_coordinates, simplex_edge, ur5_error_model)
from repro.models.ur5_flexible import UR5Flexible
from repro.trajectories.line_se3 import LineSE3


def _random_lpv(rng: np.random.Generator, n_z: int = 4, n_v: int = 2, nv: int = 2):
    A = [np.eye(n_z) + 0.1 * rng.normal(size=(n_z, n_z)) for _ in range(nv)]
    B = [0.3 * rng.normal(size=(n_z, n_v)) for _ in range(nv)]
    e = [0.05 * rng.normal(size=n_z) for _ in range(nv)]
    lam = rng.dirichlet(np.ones(nv))
    A0, B0, e0 = combine(lam, A), combine(lam, B), combine(lam, e)
    return A, B, e, A0, B0, e0, rng.normal(size=n_z)


def _problem(horizon: int, polya_degree: int, n_z: int = 4, n_v: int = 2) -> PolyaLPVMPC:
    q = np.ones(n_z)
    return PolyaLPVMPC(n_z, n_v, 2, horizon, polya_degree, q, 0.1 * np.ones(n_v), 5 * q, 2.0, (0, 1),
                       (3.0, 3.0), 10.0)


def _prediction(A, B, e, A0, B0, e0, z0, x, theta, horizon, n_v):
    """Direct recursion of the LPV model at one theta (frozen over the horizon)."""
    nv = len(A)
    At, Bt, et = combine(theta, A), combine(theta, B), combine(theta, e)
    z = [A0 @ z0 + B0 @ x[:n_v] + e0]
    for j in range(1, horizon):
        vj = sum(theta[i] * x[n_v * (1 + (j - 1) * nv + i): n_v * (2 + (j - 1) * nv + i)] for i in range(nv))
        z.append(At @ z[-1] + Bt @ vj + et)
    return z


def test_predicted_polynomials_match_the_recursion() -> None:
    rng = np.random.default_rng(3)
    A, B, e, A0, B0, e0, z0 = _random_lpv(rng)
    N, n_v = 4, 2
    coeffs = predicted_coefficients(A, B, e, A0, B0, e0, z0, N)
    x = rng.normal(size=n_v * (1 + (N - 1) * 2))
    for _ in range(5):
        theta = rng.dirichlet(np.ones(2))
        direct = _prediction(A, B, e, A0, B0, e0, z0, x, theta, N, n_v)
        for j in range(N):
            poly = sum(np.prod(theta ** np.array(a)) * (F @ x + f) for a, (F, f) in coeffs[j].items())
            assert_allclose(poly, direct[j], rtol=1e-10, atol=1e-12)


@pytest.mark.parametrize("horizon,polya_degree", [(2, 2), (3, 5)])
def test_dpp_and_highs_gives_the_same_optimum(horizon: int, polya_degree: int) -> None:
    rng = np.random.default_rng(horizon)
    mpc = _problem(horizon, polya_degree)
    assert mpc.problem.is_dpp()
    for _ in range(3):
        mpc.set_parameters(*_random_lpv(rng))
        _, stats = mpc.solve()
        assert_allclose(highs_optimum(mpc.lp_data()), stats["objective"], rtol=1e-6, atol=1e-7)


def _full_lp_optimum(data, horizon: int, polya_degree: int, n_z: int = 4, n_v: int = 2) -> float:
    """The LP of :func:`_problem` written out in full, as first formulated: every Polya coefficient row
    of every constraint (no implied rows left out), the dense prediction maps in every row, |v| <= v_max
    and non-negative slacks stated explicitly; solved by HiGHS. Decisions
    y = [x, s_1..s_N, eps_1..eps_N, r_0..r_{N-1}]."""
    nv, N = 2, horizon
    n_x = n_v * (1 + (N - 1) * nv)
    i_s, i_e, i_r = n_x, n_x + N * n_z, n_x + N * n_z + N
    n_y = i_r + N * n_v
    q, r, p = np.ones(n_z), 0.1 * np.ones(n_v), 5 * np.ones(n_z)
    coeffs = predicted_coefficients(*data, N)
    A_ub, b_ub = [], []

    def add(blocks: dict) -> None:  # blocks: alpha -> (M, m), meaning sum_alpha theta^alpha (M y - m) >= 0
        A, b = polya_linear_constraints(blocks, polya_degree, normalize=True)
        A_ub.append(-A)
        b_ub.append(-b)

    zero = (0, 0)
    for j, stage in enumerate(coeffs):
        W = np.diag(p if j == N - 1 else q)
        for sign in (1.0, -1.0):
            blocks = {}
            for a, (F, f) in stage.items():
                M = np.zeros((n_z, n_y))
                M[:, :n_x] = -sign * W @ F
                blocks[a] = (M, sign * W @ f)
            M0, m0 = blocks.get(zero, (np.zeros((n_z, n_y)), np.zeros(n_z)))
            M0 = M0.copy()
            M0[:, i_s + j * n_z:i_s + (j + 1) * n_z] += np.eye(n_z)
            blocks[zero] = (M0, m0)
            add(blocks)
        for s1 in (1.0, -1.0):
            for s2 in (1.0, -1.0):
                blocks = {}
                for a, (F, f) in stage.items():
                    row = -(s1 * F[0] / 3.0 + s2 * F[1] / 3.0)
                    M = np.zeros((1, n_y))
                    M[0, :n_x] = row
                    blocks[a] = (M, np.array([s1 * f[0] / 3.0 + s2 * f[1] / 3.0]))
                M0, m0 = blocks.get(zero, (np.zeros((1, n_y)), np.zeros(1)))
                M0 = M0.copy()
                M0[0, i_e + j] += 1.0
                blocks[zero] = (M0, m0 - 1.0)
                add(blocks)
    for j in range(N):  # r_j >= |R v_j^[i]| at every vertex (r_0: v_0)
        cols = [slice(0, n_v)] if j == 0 else [slice(n_v * (1 + (j - 1) * nv + i), n_v * (2 + (j - 1) * nv + i))
                                               for i in range(nv)]
        for c in cols:
            for sign in (1.0, -1.0):
                M = np.zeros((n_v, n_y))
                M[:, i_r + j * n_v:i_r + (j + 1) * n_v] = np.eye(n_v)
                M[:, c] -= sign * np.diag(r)
                A_ub.append(-M)
                b_ub.append(np.zeros(n_v))
    cost = np.concatenate([np.zeros(n_x), np.ones(N * n_z), 10.0 * np.ones(N), np.ones(N * n_v)])
    bounds = [(-2.0, 2.0)] * n_x + [(0, None)] * (n_y - n_x)
    res = linprog(cost, A_ub=np.vstack(A_ub), b_ub=np.concatenate(b_ub), bounds=bounds, method="highs")
    assert res.status == 0
    return float(res.fun)


@pytest.mark.parametrize("horizon,polya_degree", [(1, 3), (2, 0), (2, 2), (3, 5)])
def test_reduced_lp_has_the_optimum_of_the_full_formulation(horizon: int, polya_degree: int) -> None:
    """Leaving out the implied Polya rows and sign constraints, and writing the Polya coefficients as
    variables, changes the size of the LP, not its optimum."""
    rng = np.random.default_rng(10 + horizon)
    mpc = _problem(horizon, polya_degree)
    for _ in range(3):
        data = _random_lpv(rng)
        mpc.set_parameters(*data)
        _, stats = mpc.solve()
        assert_allclose(stats["objective"], _full_lp_optimum(data, horizon, polya_degree), rtol=1e-6, atol=1e-7)


def test_objective_bounds_the_cost_at_every_parameter() -> None:
    """The epigraph + Polya certificate: the LP optimum bounds the 1-norm cost for every theta in the
    simplex (frozen over the horizon), and a higher Polya degree never raises the optimum."""
    rng = np.random.default_rng(7)
    data = _random_lpv(rng)
    N, n_v = 3, 2
    values = []
    for N_p in (0, 3):
        mpc = _problem(N, N_p)
        mpc.set_parameters(*data)
        _, stats = mpc.solve()
        values.append(stats["objective"])
        x = mpc.x_value
        q, r, p = np.ones(4), 0.1 * np.ones(n_v), 5 * np.ones(4)
        for _ in range(50):
            theta = rng.dirichlet(np.ones(2))
            z = _prediction(*data, x, theta, N, n_v)
            cost = sum(np.abs(q * zj).sum() for zj in z[:-1]) + np.abs(p * z[-1]).sum()
            cost += np.abs(r * x[:n_v]).sum()
            for j in range(1, N):
                vj = sum(theta[i] * x[n_v * (1 + (j - 1) * 2 + i): n_v * (2 + (j - 1) * 2 + i)] for i in range(2))
                cost += np.abs(r * vj).sum()
            assert cost <= stats["objective"] + 1e-6
    assert values[1] <= values[0] + 1e-7


def test_bad_settings_name_the_key() -> None:
    with pytest.raises(ValueError, match="controller.horizon"):
        _problem(0, 2)
    with pytest.raises(ValueError, match="controller.polya_degree"):
        _problem(2, -1)
    with pytest.raises(ValueError, match="controller.v_max"):
        LPVMPC(UR5Flexible(), LineSE3(), v_max=0.0)


def test_ur5_controller_step_matches_highs_and_logs() -> None:
    model = UR5Flexible()
    ctrl = LPVMPC(model, LineSE3(), horizon=2, polya_degree=2)
    lo, hi = ctrl.rho_bounds
    assert 0 < lo < hi
    q = np.array([0.01, 0.1, -0.4, 0.3, 0.05, 0.0, 0.02])
    qd = np.array([0.05, 0.1, -0.2, 0.1, 0.0, 0.0, 0.1])
    out = ctrl.evaluate(0.5, q, qd, np.zeros(0))
    assert out.u.shape == (6,) and np.all(np.isfinite(out.u))
    assert ctrl.problem.problem.is_dpp()
    assert_allclose(highs_optimum(ctrl.problem.lp_data()), ctrl.log[0.5]["objective"], rtol=1e-6)
    sig = ctrl.signals(0.5, q, qd, np.zeros(0))
    assert np.isfinite(sig["mpc_solve_time"]) and sig["mpc_v_norm"] <= ctrl.v_max + 1e-6
    assert np.isnan(ctrl.signals(0.7, q, qd, np.zeros(0))["mpc_wall"])


def test_every_step_of_a_closed_loop_agrees_with_highs() -> None:
    """aux16N on CASE 2 for 0.1 s (RK4, 10 ms hold): each step's Clarabel optimum (interior point,
    tolerances 1e-8) against the per-step cross-check (HiGHS's dual simplex, its own warm start), within
    1e-6, and not identical (two solvers). That the warm-started HiGHS gives the optimum of a solve from
    scratch is tested below on 30 real steps (rtol 1e-9)."""
    solver, rtol = "clarabel", 1e-6
    from repro.integrators import RK4
    from repro.simulation import ClosedLoop

    model = UR5Flexible()
    ctrl = LPVMPC(model, LineSE3(), horizon=3, polya_degree=5, cross_check=True, solver=solver)
    loop = ClosedLoop(model, ctrl)
    sol = RK4(dt=0.01).integrate(loop, loop.initial_state(0.0, *ctrl.desired_state(0.0)), 0.0, 0.1)
    assert sol.status == "ok" and len(ctrl.log) == 11
    diffs = [s["highs_rel_diff"] for s in ctrl.log.values()]
    assert max(diffs) < rtol and max(diffs) > 0.0


@pytest.fixture(scope="module")
def case2_states() -> tuple[np.ndarray, np.ndarray]:
    """(t, x) of the aux02 CASE 2 run (RK4, 10 ms, 0-2 s): the states of benchmarks/mpc.py."""
    from repro.controllers.aux02 import Aux02
    from repro.integrators import RK4
    from repro.simulation import ClosedLoop

    model = UR5Flexible()
    ctrl = Aux02(model, LineSE3())
    loop = ClosedLoop(model, ctrl)
    sol = RK4(dt=0.01).integrate(loop, loop.initial_state(0.0, *ctrl.desired_state(0.0)), 0.0, 2.0)
    return sol.t, sol.x


# steps along the task; 173-186 near the stop, where the LP's optimal first move is not unique
_REAL_STEPS = (1, 40, 90, 140, 173, 181, 182, 183, 186, 199)


def _load_step(ctrl: LPVMPC, t: float, x: np.ndarray) -> None:
    n = ctrl.model.n
    d = ctrl.step_data(t, x[:n], x[n:])
    A, B, e = ([[v[k] for v in step] for step in d["steps"]] for k in range(3))
    ctrl.problem.set_step_parameters(A, B, e, *d["current"], d["z0"])


def _optimum_with_first_move(mpc: PolyaLPVMPC, v0: np.ndarray) -> float:
    """HiGHS's optimum of the loaded step's LP with v_0 fixed (linprog, tolerances 1e-10)."""
    data = mpc.lp_data()
    A, z = data.A.tocsr(), data.n_eq
    bounds = [(None, None)] * data.shape[1]
    offset = mpc.compiled.var_columns[mpc.x.id][0]
    for i, v in enumerate(v0):
        bounds[offset + i] = (v, v)
    res = linprog(data.c, A_ub=A[z:], b_ub=data.b[z:], A_eq=A[:z], b_eq=data.b[:z], bounds=bounds, method="highs",
                  options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10})
    assert res.status == 0
    return float(res.fun) + data.d


@pytest.mark.parametrize("horizon,polya_degree", [(2, 2), (3, 5)])
def test_native_clarabel_is_the_cvxpy_path(horizon: int, polya_degree: int, case2_states) -> None:
    """The compiled map + Clarabel's own API against ``problem.solve`` (the old path, cvxpy updating its
    Clarabel solver in place) on random LPV data and on real steps: the same data bit for bit (the map is
    cvxpy's own) and the same solver history, so v_0 and the objective agree to round-off (rtol 1e-12,
    atol 1e-12 m/s^2; measured: v_0 identical, objective within 5e-16)."""
    rng = np.random.default_rng(20 + horizon)
    mpc = _problem(horizon, polya_degree)
    for _ in range(3):
        mpc.set_parameters(*_random_lpv(rng))
        (v_cl, s_cl), (v_cp, s_cp) = mpc.solve("clarabel"), mpc.solve("cvxpy")
        assert_allclose(v_cl, v_cp, rtol=1e-12, atol=1e-12)
        assert_allclose(s_cl["objective"], s_cp["objective"], rtol=1e-12)
    t, x = case2_states
    ctrl = LPVMPC(UR5Flexible(), LineSE3(), horizon=horizon, polya_degree=polya_degree)
    for k in _REAL_STEPS:
        _load_step(ctrl, float(t[k]), x[k])
        (v_cl, s_cl), (v_cp, s_cp) = ctrl.problem.solve("clarabel"), ctrl.problem.solve("cvxpy")
        assert_allclose(v_cl, v_cp, rtol=1e-12, atol=1e-12)
        assert_allclose(s_cl["objective"], s_cp["objective"], rtol=1e-12)


@pytest.mark.parametrize("horizon,polya_degree", [(2, 2), (3, 5)])
def test_highs_and_clarabel_agree_on_real_steps(horizon: int, polya_degree: int, case2_states) -> None:
    """The two solvers on the same steps: objectives within 1e-6 (relative to max(1, |J|); Clarabel stops
    at its 1e-8 tolerances, measured <= 3.5e-7). v_0 within 1e-6 m/s^2, or, where the LP's optimal first
    move is not unique (the interior point returns a point inside the optimal face, the simplex a
    vertex; measured near the stop: up to 1.3e-3 m/s^2 apart), Clarabel's v_0 is an optimal first move
    of HiGHS's LP: fixing it costs at most 1e-7 of the optimum (measured <= 1.1e-8)."""
    t, x = case2_states
    ctrl = LPVMPC(UR5Flexible(), LineSE3(), horizon=horizon, polya_degree=polya_degree)
    mpc, unique = ctrl.problem, 0
    for k in _REAL_STEPS:
        _load_step(ctrl, float(t[k]), x[k])
        (v_cl, s_cl), (v_hi, s_hi) = mpc.solve("clarabel"), mpc.solve("highs")
        scale = max(1.0, abs(s_hi["objective"]))
        assert abs(s_cl["objective"] - s_hi["objective"]) <= 1e-6 * scale
        if np.abs(v_cl - v_hi).max() <= 1e-6:
            unique += 1
        else:
            assert _optimum_with_first_move(mpc, v_cl) - s_hi["objective"] <= 1e-7 * scale
    assert 0 < unique < len(_REAL_STEPS), unique  # both cases occur on these steps


@pytest.mark.parametrize("horizon,polya_degree", [(2, 2), (3, 5)])
def test_clarabel_without_refinement_is_as_accurate(horizon: int, polya_degree: int, case2_states,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    """CLARABEL_OPTIONS turns iterative refinement off (it never converged here and took most of the
    solver's time): on the real steps, the optimum with refinement off is within 1e-6 of HiGHS's as
    with it on (relative to max(1, |J|); measured <= 3.5e-7 both), the iterations the same within 2,
    and the refined solver (Clarabel's defaults) differs from it by at most 1e-6 in the objective."""
    t, x = case2_states
    ctrl = LPVMPC(UR5Flexible(), LineSE3(), horizon=horizon, polya_degree=polya_degree)
    plain, refined = ClarabelLP(), ClarabelLP()
    assert plain.settings().iterative_refinement_enable is False
    monkeypatch.setattr(refined, "settings", lambda: _clarabel_defaults())
    for k in _REAL_STEPS:
        _load_step(ctrl, float(t[k]), x[k])
        data = ctrl.problem.lp_data()
        a, b, best = plain.solve(data), refined.solve(data), highs_optimum(data)
        scale = max(1.0, abs(best))
        assert a.status == b.status == "optimal"
        assert abs(a.objective - best) <= 1e-6 * scale and abs(b.objective - best) <= 1e-6 * scale
        assert abs(a.objective - b.objective) <= 1e-6 * scale
        assert abs(a.iterations - b.iterations) <= 2


def _clarabel_defaults():
    """Clarabel's own defaults, quiet (iterative refinement on)."""
    import clarabel

    s = clarabel.DefaultSettings()
    s.verbose = False
    assert s.iterative_refinement_enable is True
    return s


def test_highs_warm_start_gives_the_cold_optimum_on_real_steps(case2_states) -> None:
    """aux16N on 30 consecutive steps: HiGHS from the previous step's basis against HiGHS from scratch
    (presolve, no basis): the same optimum (rtol 1e-9) and first move (atol 1e-8 m/s^2; measured over
    the 200 steps: 1e-11, 7e-11), in far fewer simplex iterations."""
    from repro.analysis.compiled_lp import HighsLP

    t, x = case2_states
    ctrl = LPVMPC(UR5Flexible(), LineSE3(), horizon=3, polya_degree=5, solver="highs")
    mpc, cold, iters = ctrl.problem, HighsLP(warm=False), np.zeros(2)
    offset = mpc.compiled.var_columns[mpc.x.id][0]
    for k in range(60, 90):
        _load_step(ctrl, float(t[k]), x[k])
        v_warm, s_warm = mpc.solve()
        other = cold.solve(mpc.lp_data())
        assert_allclose(s_warm["objective"], other.objective, rtol=1e-9)
        assert_allclose(v_warm, other.y[offset:offset + 3], atol=1e-8)
        iters += [s_warm["iterations"], other.iterations]
    assert iters[0] < 0.2 * iters[1]


def test_solver_names_are_checked() -> None:
    with pytest.raises(ValueError, match="controller.solver must be one of clarabel, highs, cvxpy"):
        LPVMPC(UR5Flexible(), LineSE3(), solver="gurobi")
    mpc = _problem(2, 1)
    with pytest.raises(ValueError, match="controller.solver"):
        mpc.solve("CLARABEL")
    with pytest.raises(ValueError, match="controller.solver"):
        PolyaLPVMPC(4, 2, 2, 2, 1, np.ones(4), np.ones(2), np.ones(4), 1.0, (0, 1), (1.0, 1.0), 1.0, solver="scs")


def test_predictions_with_vertices_moving_along_the_horizon_match_the_recursion() -> None:
    """Per-step vertex models (the task simplex's edge moves with the reference): z_j(theta) against
    the recursion z_{j+1} = A_j(theta) z_j + B_j(theta) v_j(theta) + e_j(theta), theta common."""
    rng = np.random.default_rng(7)
    N, n_v, n_z = 4, 2, 4
    steps = [_random_lpv(rng, n_z, n_v)[:3] for _ in range(N - 1)]
    A0, B0, e0, z0 = *_random_lpv(rng, n_z, n_v)[3:6], rng.normal(size=n_z)
    coeffs = predicted_coefficients_varying([s_[0] for s_ in steps], [s_[1] for s_ in steps],
                                            [s_[2] for s_ in steps], A0, B0, e0, z0, N, 2)
    x = rng.normal(size=n_v * (1 + (N - 1) * 2))
    for _ in range(5):
        theta = rng.dirichlet(np.ones(2))
        z = [A0 @ z0 + B0 @ x[:n_v] + e0]
        for j in range(1, N):
            A, B, e = (combine(theta, m) for m in steps[j - 1])
            vj = sum(theta[i] * x[n_v * (1 + (j - 1) * 2 + i): n_v * (2 + (j - 1) * 2 + i)] for i in range(2))
            z.append(A @ z[-1] + B @ vj + e)
        for j in range(N):
            poly = sum(np.prod(theta ** np.array(a)) * (F @ x + f) for a, (F, f) in coeffs[j].items())
            assert_allclose(poly, z[j], rtol=1e-10, atol=1e-12)
    # the same vertices at every step: the frozen form
    frozen = predicted_coefficients(*steps[0], A0, B0, e0, z0, N)
    again = predicted_coefficients_varying([steps[0][0]] * 3, [steps[0][1]] * 3, [steps[0][2]] * 3,
                                           A0, B0, e0, z0, N, 2)
    for a, b in zip(frozen, again):
        for key in a:
            assert_allclose(a[key][0], b[key][0])
            assert_allclose(a[key][1], b[key][1])


def test_simplex_coordinates_are_barycentric_hat_functions() -> None:
    nodes = np.linspace(0.0, 2.0, 6)
    for t in (-0.1, 0.0, 0.13, 0.4, 0.95, 1.99, 2.0, 2.5):
        theta = simplex_coordinates(t, nodes)
        assert theta.shape == (6,) and np.all(theta >= 0) and np.isclose(theta.sum(), 1.0)
        assert np.count_nonzero(theta) <= 2
        assert_allclose(theta @ nodes, np.clip(t, 0.0, 2.0), atol=1e-12)  # linear interpolation of t
        m, k = simplex_edge(t, nodes)
        assert k == m + 1 and set(np.flatnonzero(theta)) <= {m, k}
    assert simplex_edge(0.95, nodes) == (2, 3) and simplex_edge(2.0, nodes) == (4, 5)
    assert simplex_edge(-1.0, nodes) == (0, 1)


def test_reference_configurations_put_the_end_effector_on_the_reference() -> None:
    model, tr = UR5Flexible(), LineSE3()
    R_d = pose(model, np.zeros(6))[0]
    times = np.linspace(0.0, 2.0, 6)
    qs = reference_configurations(model, tr, R_d, np.zeros(6), times, 0.05)
    for t, q in zip(times, qs):
        R, p = pose(model, q)
        assert np.linalg.norm(p - tr(t)[0]) < 1.5e-3 and np.abs(R - R_d).max() < 1e-3
        assert q[6] == q[0]


def test_task_simplex_vertices_and_the_nominal_control() -> None:
    """task_simplex: step j's vertices are the node models of the edge bracketing t + j T_s; task_nominal:
    both at the predicted point, so no uncertainty is left and the Polya degree cannot change the optimum."""
    model = UR5Flexible()
    q = np.array([0.01, -0.4, 0.5, 0.3, 0.02, -0.3, 0.02])
    qd = np.array([0.05, -0.3, 0.3, 0.2, 0.0, -0.2, 0.1])
    ctrl = LPVMPC(model, LineSE3(), horizon=3, polya_degree=2)
    d = ctrl.step_data(0.785, q, qd)  # t + T_s = 0.795 (edge 1-2), t + 2 T_s = 0.805 (edge 2-3)
    nodes_q = reference_configurations(model, LineSE3(), pose(model, np.zeros(6))[0], np.zeros(6),
                                       np.linspace(0.0, 2.0, 6), 0.05)

    def node_model(i: int, tau: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        # discretised directly at the step's tau_L1 (the controller scales its tau_L1 = 1 model)
        return discretize(*ur5_error_model(model.K, model.C, model.J_m, 10.0, 18.0,
                                           *scheduled_terms(model, nodes_q[i], 0.05), tau), 0.01)

    assert abs(d["tau_link"]) > 0.1  # [N m]: the e part is not trivially zero
    for (j, vertex), node in {(0, 0): 1, (0, 1): 2, (1, 0): 2, (1, 1): 3}.items():
        A, B, e = node_model(node, d["tau_link"])
        assert_allclose(d["steps"][j][vertex][0], A, rtol=1e-12, atol=1e-14)
        assert_allclose(d["steps"][j][vertex][1], B, rtol=1e-12, atol=1e-14)
        assert_allclose(d["steps"][j][vertex][2], e, rtol=1e-12, atol=1e-14 * np.abs(e).max())
    assert not np.allclose(node_model(1)[1], node_model(2)[1], rtol=1e-3)  # the vertices differ
    optima = []
    for n_p in (0, 3):
        nominal = LPVMPC(model, LineSE3(), horizon=3, polya_degree=n_p, polytope="task_nominal")
        dn = nominal.step_data(0.785, q, qd)
        for step in dn["steps"]:
            assert all(np.array_equal(step[0][k], step[1][k]) for k in range(3))
        nominal.evaluate(0.785, q, qd, np.zeros(0))
        optima.append(nominal.log[0.785]["objective"])
    assert_allclose(optima[0], optima[1], rtol=1e-6)
    with pytest.raises(ValueError, match="controller.polytope"):
        LPVMPC(model, LineSE3(), polytope="box64")


def test_reference_configurations_from_the_table_store_are_the_computed_ones(tmp_path) -> None:  # noqa: ANN001
    """The task simplex's node configurations kept in a table store (as a command keeps them, for the
    plan's controller and each run's) are the computed ones, bit for bit, and a controller of another
    motion does not take them."""
    from repro.table_store import TABLES, TableStore

    def nodes(ctrl: LPVMPC) -> bytes:
        return b"".join(np.asarray(a).tobytes() for node in ctrl._nodes for a in node)

    computed = nodes(LPVMPC(UR5Flexible(), LineSE3(), horizon=2, polya_degree=1))
    token = TABLES.set(TableStore.beside(tmp_path))
    try:
        written = nodes(LPVMPC(UR5Flexible(), LineSE3(), horizon=2, polya_degree=1))
        (path,) = (tmp_path / "tables").rglob("*.npy")
        read = nodes(LPVMPC(UR5Flexible(), LineSE3(), horizon=3, polya_degree=2))  # other LP, same nodes
        other = LPVMPC(UR5Flexible(), LineSE3(duration=3.0), horizon=2, polya_degree=1)
    finally:
        TABLES.reset(token)
    assert written == read == computed
    assert len(list((tmp_path / "tables").rglob("*.npy"))) == 2 and path.exists()
    assert nodes(other) != computed
