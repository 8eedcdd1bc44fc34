"""LPV-MPC on the DCSV polytope with a Polya relaxation (penafernandez_dcsv, eqs. (7), (13)-(21),
Algorithm 1): the settings "aux16" (N = 2, N_p = 2) and "aux16N" (N = 3, N_p = 5).

Two pieces:

* :class:`PolyaLPVMPC` -- a general linear programme, built once with cvxpy Parameters (DPP), compiled
  once to the affine map from its parameters to the LP data, and re-solved each step (solvers below).
  Prediction model: the discrete LPV system (7)
  ``z_{j+1} = A(theta) z_j + B(theta) v_j + e(theta)``, affine in barycentric coordinates ``theta`` on
  the simplex of ``n_vertices`` vertices. The first step uses the measured parameter (known model
  ``A_0, B_0, e_0``); from then on ``theta`` is unknown, taken constant over the horizon, and the
  controls are parameter-dependent laws ``v_j(theta) = sum_i theta_i v_j^[i]`` (the explicit
  parameter-dependent law (16)). The predicted states are then polynomials in ``theta`` of degree
  ``<= j``, with coefficients affine in the decisions. Costs are 1-norms (17), ``||P z_N||_1 + sum_j
  ||Q z_j||_1 + ||R v_j||_1``, and the worst case over ``theta`` is taken in epigraph form (19)/(21):
  slack vectors ``s_j >= |Q z_j(theta)|`` for every ``theta`` in the simplex. Each such polynomial
  inequality is replaced by Polya's certificate of degree ``N_p`` (Theorem 1, Algorithm 1 P2-P4:
  :func:`repro.analysis.polya.polya_transform`, normalised): all coefficients of
  ``(sum theta)^N_p`` times its homogenisation non-negative -- finitely many linear inequalities.
  The DCSV polytope Omega (13)-(14) on two entries ``(p_1, p_2)`` of the state is imposed the same way,
  softened by a penalised slack: ``|p_1| / r_1 + |p_2| / r_2 <= 1 + eps_j``.
* :class:`LPVMPC` -- the sampled controller on the UR5 with an elastic first joint: the inner loop (1)
  with ``eta = eta_aux (2) + [v; 0]`` and ``v`` the first MPC move (linear part). Its prediction model is
  :func:`ur5_error_model` (state ``z = [xi_p, zeta_p, sigma]``: translational SE(3) and twist errors,
  joint-1 spring torques), scheduled by ``rho(q) = (M_L^-1)_11`` on a two-vertex simplex.

The LP as Clarabel gets it (sizes before / after for aux16, aux16N in NOTES.md): the Polya coefficients
``c_beta`` of each predicted ``z_j`` (scaled by the cost weights) are variables, defined by one block
of equality rows ``c_j = G_j x + g_j`` whose Parameters ``G_j, g_j`` (the prediction maps mixed by the Polya weights,
computed in numpy each step) are dense only over the controls ``z_j`` depends on; every epigraph and DCSV
row is then a sparse row in ``c_beta`` and the slacks. Polya rows implied by the others
(:func:`repro.analysis.polya.implied_rows`: ``z_1`` is constant in ``theta``) are left out, and so are the
sign constraints of the 1-norm slacks (implied by the two-sided epigraph rows) and the epigraph of
``|v|`` (the box U is two rows per entry). None of this changes the feasible set of the decisions or the
optimum (tested against the full formulation, solved by HiGHS).

cvxpy's Parameters enter only through ``Parameter @ Variable`` products, so ``problem.is_dpp()`` holds
and the problem is canonicalised once, at construction: :class:`repro.analysis.compiled_lp.CompiledLP`
takes from cvxpy's compiled problem the affine map ``[G_j, g_j values; 1] -> [A's nonzeros (fixed CSC
pattern, structural zeros kept), b, c]`` of Clarabel's standard form ``min c^T y, A y + s = b, s in
{0}^z x R_+^l``, and the offsets of ``x`` in ``y``. Each step then computes the prediction coefficients
(:func:`prediction_arrays`, the recursion (7) with law (16) as array operations), mixes them by the
Polya weights into ``G_j, g_j`` (:meth:`PolyaLPVMPC.set_step_parameters`) and gets the LP data by one
sparse product (:meth:`PolyaLPVMPC.lp_data`); no cvxpy call per step. ``controller.solver`` (:data:`SOLVERS`):

* ``clarabel`` (default) -- Clarabel's own API, the solver object kept and its data updated in place,
  settings as cvxpy passes them (the defaults with iterative refinement off,
  :data:`repro.analysis.compiled_lp.CLARABEL_OPTIONS`): the very iterates of the cvxpy path, without its
  ~1.5-2.5 ms of per-solve work (tested: v_0 and objective equal to round-off);
* ``highs`` -- HiGHS's dual simplex restarted from the previous step's optimal basis (a few pivots,
  mostly none): the same optimum (to Clarabel's tolerance; tested), but where the LP's optimal first
  move is not unique (near the stop) a vertex of the optimal face instead of Clarabel's interior
  point, so the closed loop is not the same to the last digit;
* ``cvxpy`` -- the old path, ``problem.solve(solver="CLARABEL")`` (same options) with cvxpy's warm
  start (its Clarabel solver updated in place), kept for cross-checking.

``eps_j >= 0`` are rows of the LP rather than a ``nonneg`` attribute: cvxpy projects the values it
returns for sign-constrained variables onto their sign, so its ``problem.value`` would not be ``c^T y``
at the solver's solution (differences of ~4e-7 relative, from ``eps_j`` slightly below zero within the
solver's tolerance); as rows, all three paths report the same objective.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from repro.analysis.compiled_lp import CLARABEL_OPTIONS, ClarabelLP, CompiledLP, HighsLP, LPData, LPSolver
from repro.analysis.lpv import barycentric, discretize, scheduling_bounds
from repro.analysis.polya import implied_rows, multinomial, polya_cvxpy_constraints, polya_transform
from repro.controllers.aux02 import (auxiliary_law, body_jacobian, check_gains, dls_inverse, inner_loop, pose,
                                     task_state)
from repro.controllers.base import ContinuousLaw, ControlOutput
from repro.table_store import stored

Exponent = tuple[int, ...]

SOLVERS = ("clarabel", "highs", "cvxpy")  # controller.solver (module docstring)


def check_solver(name: str) -> str:
    """``name`` if it is one of :data:`SOLVERS`, else a ValueError naming the key."""
    if name not in SOLVERS:
        raise ValueError(f"controller.solver must be one of {', '.join(SOLVERS)}, got {name!r}")
    return name


def _unit(n: int, i: int) -> Exponent:
    return tuple(int(k == i) for k in range(n))


def _add(a: Exponent, b: Exponent) -> Exponent:
    return tuple(x + y for x, y in zip(a, b))


def stage_exponents(n_vertices: int, horizon: int) -> list[list[Exponent]]:
    """Exponents of theta in the predicted states z_1 .. z_N (z_1 has only the constant term)."""
    zero = (0,) * n_vertices
    stages = [[zero]]
    for _ in range(1, horizon):
        nxt: set[Exponent] = set()
        for a in stages[-1]:
            nxt.update(_add(a, _unit(n_vertices, i)) for i in range(n_vertices))
        for i in range(n_vertices):
            nxt.add(_unit(n_vertices, i))
            nxt.update(_add(_unit(n_vertices, i), _unit(n_vertices, k)) for k in range(n_vertices))
        stages.append(sorted(nxt, reverse=True))
    return stages


def predicted_coefficients(A: Sequence[np.ndarray], B: Sequence[np.ndarray], e: Sequence[np.ndarray],
                           A0: np.ndarray, B0: np.ndarray, e0: np.ndarray, z0: np.ndarray,
                           horizon: int) -> list[dict[Exponent, tuple[np.ndarray, np.ndarray]]]:
    """Coefficient maps of z_j(theta) = sum_alpha theta^alpha (Phi_alpha x + phi_alpha), j = 1..N, with
    the same vertex models at every step (:func:`predicted_coefficients_varying` with them repeated)."""
    steps = max(horizon - 1, 0)
    return predicted_coefficients_varying([list(A)] * steps, [list(B)] * steps, [list(e)] * steps,
                                          A0, B0, e0, z0, horizon, len(A))


@dataclass(frozen=True)
class PredictionIndex:
    """Where the recursion of :func:`prediction_arrays` puts its terms, per stage j = 2..N (entry j - 2):
    ``shift[i]`` the positions of ``alpha + e_i`` for the exponents alpha of stage j - 1 (multiplying by
    theta_i), ``unit[i]`` of ``e_i``, ``pair[i][k]`` of ``e_i + e_k``; positions in the order of
    :func:`stage_exponents`."""

    n_vertices: int
    horizon: int
    exponents: tuple[tuple[Exponent, ...], ...]
    shift: tuple[tuple[np.ndarray, ...], ...]
    unit: tuple[tuple[int, ...], ...]
    pair: tuple[tuple[tuple[int, ...], ...], ...]

    @classmethod
    def build(cls, n_vertices: int, horizon: int) -> "PredictionIndex":
        stages = stage_exponents(n_vertices, horizon)
        nv, shift, unit, pair = n_vertices, [], [], []
        for j in range(1, horizon):
            pos = {a: r for r, a in enumerate(stages[j])}
            shift.append(tuple(np.array([pos[_add(a, _unit(nv, i))] for a in stages[j - 1]]) for i in range(nv)))
            unit.append(tuple(pos[_unit(nv, i)] for i in range(nv)))
            pair.append(tuple(tuple(pos[_add(_unit(nv, i), _unit(nv, k))] for k in range(nv)) for i in range(nv)))
        return cls(nv, horizon, tuple(tuple(st) for st in stages), tuple(shift), tuple(unit), tuple(pair))


def prediction_arrays(A: Sequence[Sequence[np.ndarray]], B: Sequence[Sequence[np.ndarray]],
                      e: Sequence[Sequence[np.ndarray]], A0: np.ndarray, B0: np.ndarray, e0: np.ndarray,
                      z0: np.ndarray, index: PredictionIndex) -> list[tuple[np.ndarray, np.ndarray]]:
    """Coefficients of z_j(theta) = sum_alpha theta^alpha (Phi_alpha x + phi_alpha), j = 1..N, as arrays
    ``(Phi (n_alpha, n_z, n_x), phi (n_alpha, n_z))`` over the exponents of stage j (order of
    :func:`stage_exponents`); arguments as :func:`predicted_coefficients_varying`.

    Recursion (7) with the parameter-dependent law (16): z_{j+1} = sum_i theta_i (A_j^[i] z_j + e_j^[i]) +
    sum_{i,k} theta_i theta_k B_j^[i] v_j^[k]: a term theta^alpha of z_j moves to alpha + e_i, the
    affine terms to e_i and e_i + e_k.
    """
    N, nv = index.horizon, index.n_vertices
    if len(A) != N - 1 or len(B) != N - 1 or len(e) != N - 1:
        raise ValueError(f"need vertex models for {N - 1} steps, got {len(A)}, {len(B)}, {len(e)}")
    n_z, n_v = A0.shape[0], B0.shape[1]
    n_x = n_v * (1 + (N - 1) * nv)
    F = np.zeros((1, n_z, n_x))
    F[0, :, :n_v] = B0
    f = (A0 @ z0 + e0)[None, :]
    out = [(F, f)]
    for j in range(1, N):
        Aj, Bj, ej = A[j - 1], B[j - 1], e[j - 1]
        if not len(Aj) == len(Bj) == len(ej) == nv:
            raise ValueError(f"step {j}: {nv} vertices expected")
        n_alpha = len(index.exponents[j])
        Fn, fn = np.zeros((n_alpha, n_z, n_x)), np.zeros((n_alpha, n_z))
        for i in range(nv):
            rows = index.shift[j - 1][i]  # distinct: alpha -> alpha + e_i is one-to-one
            Fn[rows] += np.matmul(Aj[i], F)
            fn[rows] += f @ Aj[i].T
        for i in range(nv):
            fn[index.unit[j - 1][i]] += ej[i]
            for k in range(nv):
                col = n_v * (1 + (j - 1) * nv + k)
                Fn[index.pair[j - 1][i][k], :, col:col + n_v] += Bj[i]
        F, f = Fn, fn
        out.append((F, f))
    return out


def predicted_coefficients_varying(A: Sequence[Sequence[np.ndarray]], B: Sequence[Sequence[np.ndarray]],
                                   e: Sequence[Sequence[np.ndarray]], A0: np.ndarray, B0: np.ndarray,
                                   e0: np.ndarray, z0: np.ndarray, horizon: int, n_vertices: int
                                   ) -> list[dict[Exponent, tuple[np.ndarray, np.ndarray]]]:
    """Coefficient maps of z_j(theta) = sum_alpha theta^alpha (Phi_alpha x + phi_alpha), j = 1..N
    (:func:`prediction_arrays` keyed by exponent).

    ``x = [v_0, v_1^[1], ..., v_1^[n], ..., v_{N-1}^[n]]``; ``A[j - 1][i], B[j - 1][i], e[j - 1][i]``
    the vertex matrices of the step z_j -> z_{j+1} (j = 1..N-1: the vertices may move along the
    horizon, the barycentric coordinates theta being common to the steps); the first step uses the known
    ``A0, B0, e0``.
    """
    index = PredictionIndex.build(n_vertices, horizon)
    arrays = prediction_arrays(A, B, e, A0, B0, e0, z0, index)
    return [{a: (F[r], f[r]) for r, a in enumerate(exps)} for exps, (F, f) in zip(index.exponents, arrays)]


class PolyaLPVMPC:
    """The MPC linear programme (17)-(21) with Polya-relaxed worst-case constraints (module docstring).

    Parameters
    ----------
    n_z, n_v, n_vertices : int
        State, input and simplex sizes.
    horizon, polya_degree : int
        N (>= 1) and N_p (>= 0).
    q, r, p : sequence of float
        Diagonals of Q (n_z), R (n_v), P (n_z), all >= 0.
    v_max : float
        Input polytope U = {|v|_inf <= v_max} (9).
    dcsv_index : (int, int)
        Entries (p_1, p_2) of z bounded by the DCSV polytope; ``dcsv_radii`` (r_1, r_2) > 0;
        ``dcsv_weight`` the penalty of its slack.
    solver : str
        ``clarabel`` (default), ``highs`` or ``cvxpy`` (:data:`SOLVERS`, module docstring).
    """

    def __init__(self, n_z: int, n_v: int, n_vertices: int, horizon: int, polya_degree: int,
                 q: Sequence[float], r: Sequence[float], p: Sequence[float], v_max: float,
                 dcsv_index: tuple[int, int], dcsv_radii: tuple[float, float],
                 dcsv_weight: float, solver: str = "clarabel") -> None:
        import cvxpy as cp

        check_solver(solver)
        if horizon < 1:
            raise ValueError(f"controller.horizon must be >= 1, got {horizon!r}")
        if polya_degree < 0:
            raise ValueError(f"controller.polya_degree must be >= 0, got {polya_degree!r}")
        self.n_z, self.n_v, self.nv, self.N, self.N_p = n_z, n_v, n_vertices, int(horizon), int(polya_degree)
        self.index = PredictionIndex.build(n_vertices, self.N)
        self.exponents = [list(exps) for exps in self.index.exponents]
        n_x = n_v * (1 + (self.N - 1) * n_vertices)
        self.x = cp.Variable(n_x, name="v")
        # columns of x that z_j depends on: v_0 and the vertex controls v_1 .. v_{j-1}
        self.columns = [n_v * (1 + (j - 1) * n_vertices) for j in range(1, self.N + 1)]
        Q, R, P = np.diag(q), np.diag(r), np.diag(p)
        self.G: list[Any] = []  # per stage: Polya coefficient map of z_j, rows (beta, entry of z)
        self.g: list[Any] = []
        self.polya_rows: list[np.ndarray] = []  # per stage: normalised Polya weights of the exponents
        self.scales: list[np.ndarray] = []  # per stage: row scaling D of the coefficient variables
        # eps_j >= 0 stated as rows, not as nonneg=True: cvxpy projects the returned values of variables
        # with sign attributes onto their sign, so its problem.value would not be c^T y of the solution the
        # solver returned (the native solvers' objective); first in the list, where cvxpy puts such rows
        signs: list[Any] = []
        cons: list[Any] = [self.x <= v_max, self.x >= -v_max]  # U (9), a box: no |x| epigraph needed
        cost = 0
        zero = (0,) * n_vertices
        i1, i2 = dcsv_index
        for j, exps in enumerate(self.exponents, start=1):
            # Every constraint of stage j is "constant - (linear map of z_j(theta)) >= 0 on the simplex";
            # Polya (Algorithm 1 P2-P4, normalised) turns it into the same map of the coefficients
            # c_beta = sum_alpha T[beta, alpha] z_alpha of (sum theta)^N_p z_j(theta) homogenised, the
            # constants (s_j, 1 + eps_j) having the coefficient 1 in every normalised row.
            betas, T = polya_transform(n_vertices, [zero, *exps], self.N_p)
            T = T / np.array([float(multinomial(beta)) for beta in betas])[:, None]
            # rows the others imply are left out: same feasible set (z_1 is constant in theta: one row
            # instead of N_p + 1 identical ones)
            implied = set(implied_rows(T))
            self.polya_rows.append(T[[k for k in range(len(betas)) if k not in implied], 1:])
            n_c = self.polya_rows[-1].shape[0]
            # c_beta as variables (equality rows): the dense rows in x appear once per beta, not once
            # per constraint and sign; columns only of the controls z_j depends on (v_0 .. v_{j-1})
            G_j = cp.Parameter((n_c * n_z, self.columns[j - 1]), name=f"G_{j}")
            g_j = cp.Parameter(n_c * n_z, name=f"g_{j}")
            self.G.append(G_j)
            self.g.append(g_j)
            # the variables are the weighted coefficients D c_beta, D = the cost weights (1 where a weight
            # is 0): the epigraph rows get unit coefficients (fewer interior-point iterations)
            w = np.diag(P if j == self.N else Q)
            d = np.where(w > 0, w, 1.0)
            self.scales.append(d)
            c = cp.Variable((n_c, n_z), name=f"c_{j}")
            cons.append(cp.reshape(c, n_c * n_z, order="C") == G_j @ self.x[:self.columns[j - 1]] + g_j)
            # s_j >= |W z_j(theta)| (both signs) makes s_j >= 0: no sign constraint needed
            s = cp.Variable(n_z, name=f"s_{j}")
            eps = cp.Variable(name=f"eps_{j}")
            signs.append(eps >= 0)
            Wc = cp.multiply(c, (w / d)[None, :])
            s_row = cp.reshape(s, (1, n_z), order="C")
            cons += [Wc <= s_row, -Wc <= s_row]
            for s1 in (1.0, -1.0):
                for s2 in (1.0, -1.0):
                    cons.append(s1 * c[:, i1] / (d[i1] * dcsv_radii[0]) + s2 * c[:, i2] / (d[i2] * dcsv_radii[1])
                                <= 1.0 + eps)
            cost = cost + cp.sum(s) + dcsv_weight * eps
        # input costs ||R v_j(theta)||_1, worst case over the simplex (degree 1 in theta: the worst case is
        # at a vertex, so the coefficient test is exact and a higher Polya degree only adds implied rows)
        r0 = cp.Variable(n_v, name="r_0")
        cons += [r0 >= R @ self.x[:n_v], r0 >= -(R @ self.x[:n_v])]
        cost = cost + cp.sum(r0)
        for j in range(1, self.N):
            rj = cp.Variable(n_v, name=f"r_{j}")
            for sign in (1.0, -1.0):
                expr: dict[Exponent, Any] = {zero: rj}
                for i in range(n_vertices):
                    col = n_v * (1 + (j - 1) * n_vertices + i)
                    expr[_unit(n_vertices, i)] = -sign * (R @ self.x[col:col + n_v])
                # affine in theta: the vertex coefficients (Polya degree 0) are already exact
                cons += polya_cvxpy_constraints(expr, 0, normalize=True)
            cost = cost + cp.sum(rj)
        self.problem = cp.Problem(cp.Minimize(cost), signs + cons)
        # cvxpy's DPP canonicalisation, once: the affine map parameters -> LP data (Parameters at zero
        # meanwhile; the map does not depend on their values)
        for par in self.problem.parameters():
            par.value = np.zeros(par.shape)
        self.compiled = CompiledLP.from_problem(self.problem)
        self.solver = solver
        self._solvers: dict[str, LPSolver] = {}
        self._values: dict[int, np.ndarray] = {par.id: par.value for par in self.problem.parameters()}
        self.x_value: np.ndarray | None = None  # the decisions x of the last solve

    def set_parameters(self, A: Sequence[np.ndarray], B: Sequence[np.ndarray], e: Sequence[np.ndarray],
                       A0: np.ndarray, B0: np.ndarray, e0: np.ndarray, z0: np.ndarray) -> None:
        """Load one step's vertex models (the same over the horizon), current model and state."""
        steps = self.N - 1
        self.set_step_parameters([list(A)] * steps, [list(B)] * steps, [list(e)] * steps, A0, B0, e0, z0)

    def set_step_parameters(self, A: Sequence[Sequence[np.ndarray]], B: Sequence[Sequence[np.ndarray]],
                            e: Sequence[Sequence[np.ndarray]], A0: np.ndarray, B0: np.ndarray,
                            e0: np.ndarray, z0: np.ndarray) -> None:
        """Load vertex models per prediction step (``A[j - 1][i]``: step z_j -> z_{j+1}, vertex i), the
        current model and the state: the values of the Parameters G_j, g_j."""
        arrays = prediction_arrays(A, B, e, A0, B0, e0, z0, self.index)
        for j, (F, f) in enumerate(arrays):
            T, n, d = self.polya_rows[j], self.columns[j], self.scales[j]
            # G_j[beta, m, k] = sum_alpha T[beta, alpha] Phi_alpha[m, k] d_m, k over the controls z_j depends on
            G = (T @ F[:, :, :n].reshape(len(F), -1)).reshape(len(T), self.n_z, n) * d[None, :, None]
            self._values[self.G[j].id] = G.reshape(-1, n)
            self._values[self.g[j].id] = ((T @ f) * d[None, :]).reshape(-1)

    def lp_data(self) -> LPData:
        """The LP of the loaded step as the solvers get it (:meth:`CompiledLP.data`)."""
        return self.compiled.data(self.compiled.parameter_vector(self._values))

    def _native(self, solver: str) -> LPSolver:
        if solver not in self._solvers:
            self._solvers[solver] = ClarabelLP() if solver == "clarabel" else HighsLP()
        return self._solvers[solver]

    def solve(self, solver: str | None = None) -> tuple[np.ndarray, dict[str, float]]:
        """First move v_0 and statistics: ``wall`` (LP data + solve [s]), ``solve_time`` (the solver call
        [s]; for cvxpy Clarabel's own ``solve_time``, which also counts the setup of its solver object),
        ``objective``, ``iterations``. ``solver`` overrides the configured one for this call
        (each solver keeps its state, e.g. HiGHS's basis, across the calls that use it)."""
        name = self.solver if solver is None else check_solver(solver)
        start = time.perf_counter()
        if name == "cvxpy":
            for par in self.problem.parameters():
                par.value = self._values[par.id]
            self.problem.solve(solver="CLARABEL", **CLARABEL_OPTIONS)
            status = str(self.problem.status)
            if self.x.value is None or status not in ("optimal", "optimal_inaccurate"):
                raise RuntimeError(f"MPC problem not solved: {status}")
            st = self.problem.solver_stats
            x, objective = np.array(self.x.value), float(self.problem.value)
            solve_time, iterations = float(st.solve_time), int(st.num_iters)
        else:
            sol = self._native(name).solve(self.lp_data())
            if sol.status not in ("optimal", "optimal_inaccurate"):
                raise RuntimeError(f"MPC problem not solved: {sol.status}")
            x, objective = self.compiled.variable(sol.y, self.x.id).copy(), sol.objective
            solve_time, iterations = sol.solve_time, sol.iterations
        wall = time.perf_counter() - start
        self.x_value = x
        return x[:self.n_v].copy(), {"wall": wall, "solve_time": solve_time, "objective": objective,
                                     "iterations": float(iterations)}


def ur5_error_model(K: float, C: float, J_m: float, K_p: float, K_d: float, rho: float,
                    g: np.ndarray, b: np.ndarray, tau_link: float
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Continuous prediction model (A_c, B_c, e_c) of the closed inner loop at one configuration.

    State ``z = [xi_p (3), zeta_p (3), sigma_1, sigma_2]``: the translational parts of the SE(3) error
    and of the twist error ``zeta = Ad(X_e) u - V_b``, and the joint-1 spring torques
    ``sigma = [K delta, C delta']`` (``delta = theta_1 - q_1``) [N m]. Input ``v`` (3): the MPC's
    addition to the linear part of ``eta`` of law (2) (the angular part is law (2) alone; the path keeps
    its orientation). With the computed torque (1) of the rigid arm the link-1 torque is the spring's
    ``sigma_1 + sigma_2`` instead of the needed ``tau_L1 + b^T v``; the mismatch
    ``m = sigma_1 + sigma_2 - tau_L1 - b^T v`` accelerates the twist by ``g m`` and the deflection by
    ``-(1/J_m + rho) m``::

        xi_p' = zeta_p,  zeta_p' = -K_p xi_p - K_d zeta_p - v - g m,
        sigma_1' = (K / C) sigma_2,  sigma_2' = -C (1/J_m + rho) m,

    with ``rho = (M_L^-1)_11``, ``g`` the linear rows of ``J_b M_L^-1 e_1``, ``b^T`` the first three
    entries of ``e_1^T M_L S_b`` and ``tau_L1`` the link-side torque (1) asks of joint 1 at v = 0 (held
    over the horizon: the known part of E(theta)). The angular error states do not feed back into these
    (the angular part of eta is law (2) alone, and m depends on sigma and v only), so the translational
    prediction is exact without them; the coupling is one-way: m also drives the angular twist error
    (by the angular rows of J_b M_L^-1 e_1, as large as g: ~1.2 rad/m along the task), and that effect
    of v is outside the MPC's cost (NOTES.md, "Orientation").
    """
    if not C > 0:
        raise ValueError(f"model.C must be > 0 for the MPC's spring-torque coordinates, got {C!r}")
    g, b = np.asarray(g, float), np.asarray(b, float)
    if g.shape != (3,) or b.shape != (3,):
        raise ValueError(f"g and b need 3 entries, got {g.shape} and {b.shape}")
    A = np.zeros((8, 8))
    B = np.zeros((8, 3))
    e = np.zeros(8)
    A[:3, 3:6] = np.eye(3)
    A[3:6, :3] = -K_p * np.eye(3)
    A[3:6, 3:6] = -K_d * np.eye(3)
    A[3:6, 6] = A[3:6, 7] = -g
    B[3:6] = -np.eye(3) + np.outer(g, b)
    e[3:6] = g * tau_link
    A[6, 7] = K / C
    c = C * (1.0 / J_m + rho)
    A[7, 6] = A[7, 7] = -c
    B[7] = c * b
    e[7] = c * tau_link
    return A, B, e


def scheduled_terms(model: Any, q: np.ndarray, damping: float) -> tuple[float, np.ndarray, np.ndarray]:
    """The configuration-dependent terms of :func:`ur5_error_model` at q: rho = (M_L^-1)_11
    [1/(kg m^2)], g = linear rows of J_b M_L^-1 e_1, b = first three entries of e_1^T M_L S_b."""
    q = np.asarray(q, float)
    J_b = body_jacobian(model, q)
    M_L = model.mass_matrix(q)[:6, :6]
    Minv = np.linalg.inv(M_L)
    S_b = dls_inverse(J_b, damping)
    return float(Minv[0, 0]), (J_b @ Minv[:, 0])[:3], (M_L @ S_b)[0, :3]


def link_inverse_inertia(model: Any, q: np.ndarray) -> float:
    """Scheduling parameter rho(q) = (M_L(q)^-1)_11 [1/(kg m^2)] (link part of M)."""
    return float(np.linalg.inv(model.mass_matrix(q)[:6, :6])[0, 0])


def reference_configurations(model: Any, trajectory: Any, R_d: np.ndarray, q_start: np.ndarray,
                             times: Sequence[float], damping: float, step: float = 0.005,
                             gain: float = 50.0) -> np.ndarray:
    """Joint configurations (len(times), 7) that put the end effector on the reference at ``times``
    (closed-loop resolved rates from ``q_start``: ``q' = S_b (Ad(X_e) u + gain xi)``, S_b the damped
    inverse of J_b, integrated by Euler at ``step`` [s]; theta1 = q1). The configurations along which the
    task simplex's vertex models are built."""
    q = np.concatenate([np.asarray(q_start, float), [float(q_start[0])]])
    out, t, zero = [], 0.0, np.zeros(7)
    for target in sorted(float(x) for x in times):
        while t < target - 1e-12:
            h = min(step, target - t)
            s = task_state(model, trajectory, R_d, t, q, zero)
            rate = dls_inverse(s.J_b, damping) @ (s.Ad_u + gain * s.xi)
            q = q + h * np.concatenate([rate, [rate[0]]])
            t += h
        out.append(q.copy())
    return np.array(out)


def simplex_edge(t: float, node_times: Sequence[float]) -> tuple[int, int]:
    """The edge (m, m + 1) of the task simplex whose nodes bracket time t (clipped to the first and
    last edges): where the barycentric coordinates of t (hat functions on the nodes) can be non-zero."""
    nodes = np.asarray(node_times, float)
    m = int(np.clip(np.searchsorted(nodes, t, side="right") - 1, 0, len(nodes) - 2))
    return m, m + 1


def simplex_coordinates(t: float, node_times: Sequence[float]) -> np.ndarray:
    """Barycentric coordinates of time t on the task simplex (one per node): hat functions, non-negative,
    summing to 1, at most two non-zero (t clipped to the nodes' range)."""
    nodes = np.asarray(node_times, float)
    m, k = simplex_edge(t, nodes)
    lam = float(np.clip((t - nodes[m]) / (nodes[k] - nodes[m]), 0.0, 1.0))
    theta = np.zeros(len(nodes))
    theta[m], theta[k] = 1.0 - lam, lam
    return theta


@dataclass(frozen=True)
class LPVMPC(ContinuousLaw):
    """Sampled controller: law (1) with eta = eta_aux (2) + v_0 of :class:`PolyaLPVMPC` (aux16, aux16N).

    Polytope of the prediction model (``polytope``); the first step always uses the measured model:

    * ``task_simplex`` (default): the paper's simplex of ``n_nodes`` = n_theta = 6 vertices. Vertex i is
      the error model :func:`ur5_error_model` with the scheduled terms (rho, g, b) at the configuration
      q_ref(t_i) that puts the end effector on the reference at the node time t_i = i T / 5
      (:func:`reference_configurations`); the barycentric coordinates of an instant are hat functions of
      time on the nodes (:func:`simplex_coordinates`). theta varies along the horizon: the step
      z_j -> z_{j+1} (time t + j T_s) is taken on the simplex edge whose nodes bracket t + j T_s
      (predicted from the reference's time law), the position on that edge unknown (Polya's
      worst case over it), the same over the horizon. tau_L1 is measured and held.
    * ``task_nominal`` (a control): the same, with theta at its predicted point (both vertices of each
      step at the hat-function interpolation at t + j T_s): no uncertainty left for Polya to act on.
    * ``rho_frozen`` (the first pass): two vertices rho in [rho_min, rho_max] (bounds along the joint
      segment q_start -> q_end, widened by ``rho_margin``), g, b measured and frozen over the horizon.

    The per-step solve statistics are kept in ``log`` (sample time -> stats) for the experiment.
    """

    model: Any
    trajectory: Any
    K_p: float = 10.0  # [1/s^2] (printed)
    K_i: float = 0.0  # [1/s^3] (printed; only 0 is supported here)
    K_d: float = 18.0  # [1/s] (printed)
    damping: float = 0.05  # [-] damped least-squares factor of S_b (as aux02)
    q_start: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)  # [rad]
    q_end: tuple[float, ...] = (0.0, 0.0, -1.5707963267948966, 1.5707963267948966, 0.0, 0.0)  # [rad]
    horizon: int = 2  # N
    polya_degree: int = 2  # N_p
    sample_time: float = 0.01  # [s] T_s of the prediction model (= the integrator's dt)
    discretization: str = "zoh"
    q_xi: tuple[float, ...] = (100.0, 100.0, 100.0)  # Q on xi_p [1/m]
    q_zeta: tuple[float, ...] = (10.0, 10.0, 10.0)  # Q on zeta_p [s/m]
    q_sigma: tuple[float, float] = (0.1, 0.1)  # Q on the spring torques [1/(N m)]
    r: float = 0.1  # R (all six)
    terminal: float = 10.0  # P = terminal * Q
    v_max: float = 1.0  # [m/s^2, rad/s^2] U
    dcsv_radii: tuple[float, float] = (5.0, 5.0)  # [N m] Omega: |K delta|/r_1 + |C delta'|/r_2 <= 1
    dcsv_weight: float = 100.0  # penalty of Omega's slack
    rho_margin: float = 0.25  # widening of the scheduling bounds along the task (rho_frozen)
    polytope: str = "task_simplex"  # task_simplex | task_nominal | rho_frozen (class docstring)
    n_nodes: int = 6  # vertices of the task simplex (n_theta = 6, as printed)
    cross_check: bool = False  # also solve each step's LP with HiGHS and log the relative difference (evaluate)
    solver: str = "clarabel"  # clarabel | highs | cvxpy (module docstring)
    n_z: int = field(default=0, init=False)

    def __post_init__(self) -> None:
        check_gains(self.K_p, self.K_d, self.K_i, self.damping)
        check_solver(self.solver)
        if self.K_i != 0:
            raise ValueError(f"controller.K_i: only 0 (as printed) is supported, got {self.K_i!r}")
        for name in ("sample_time", "v_max", "terminal", "dcsv_weight"):
            if not (np.isfinite(float(getattr(self, name))) and float(getattr(self, name)) > 0):
                raise ValueError(f"controller.{name} must be > 0, got {getattr(self, name)!r}")
        if self.r < 0 or any(v < 0 for v in (*self.q_xi, *self.q_zeta, *self.q_sigma)):
            raise ValueError("controller.q_xi, q_zeta, q_sigma and r must be >= 0")
        if len(self.q_xi) != 3 or len(self.q_zeta) != 3 or len(self.q_sigma) != 2:
            raise ValueError("controller.q_xi and q_zeta need 3 entries, q_sigma 2")
        if min(self.dcsv_radii) <= 0 or len(self.dcsv_radii) != 2:
            raise ValueError(f"controller.dcsv_radii needs 2 entries > 0, got {list(self.dcsv_radii)}")
        samples = [np.concatenate([s * np.asarray(self.q_end) + (1 - s) * np.asarray(self.q_start), [0.0]])
                   for s in np.linspace(0.0, 1.0, 21)]
        lo, hi = scheduling_bounds(lambda q: link_inverse_inertia(self.model, q), samples, self.rho_margin)
        if self.polytope not in ("task_simplex", "task_nominal", "rho_frozen"):
            raise ValueError(f"controller.polytope must be task_simplex, task_nominal or rho_frozen, "
                             f"got {self.polytope!r}")
        if int(self.n_nodes) < 2:
            raise ValueError(f"controller.n_nodes must be >= 2, got {self.n_nodes!r}")
        q_start = np.asarray(self.q_start, float)
        R_d = pose(self.model, q_start)[0]
        node_times = np.linspace(0.0, float(self.trajectory.duration), int(self.n_nodes))
        # the same configurations for every controller of this model, motion and damping (the plan's and
        # each run's): kept in the command's table store (repr of floats and frozen dataclasses is exact)
        configurations = stored(
            "lpv_mpc.reference_configurations",
            repr((self.model, self.trajectory, R_d.tolist(), q_start.tolist(), node_times.tolist(),
                  float(self.damping))),
            lambda: reference_configurations(self.model, self.trajectory, R_d, q_start, node_times,
                                             self.damping))
        nodes = [scheduled_terms(self.model, qn, self.damping) for qn in configurations]
        object.__setattr__(self, "_node_times", node_times)
        object.__setattr__(self, "_nodes", nodes)
        # the nodes' discrete models at tau_L1 = 1: A and B do not depend on tau_L1 and e is linear in it,
        # so a step's node model is (A_d, B_d, tau_L1 e_d) -- the same map without an expm per node and step
        # (equal to the direct discretisation to round-off: expm's scaling follows the whole matrix)
        object.__setattr__(self, "_node_unit", [
            discretize(*ur5_error_model(self.model.K, self.model.C, self.model.J_m, self.K_p, self.K_d, *n, 1.0),
                       self.sample_time, self.discretization) for n in nodes])
        q = np.array([*self.q_xi, *self.q_zeta, *self.q_sigma])
        mpc = PolyaLPVMPC(8, 3, 2, int(self.horizon), int(self.polya_degree), q, [self.r] * 3,
                          self.terminal * q, self.v_max, (6, 7), tuple(self.dcsv_radii), self.dcsv_weight,
                          self.solver)
        object.__setattr__(self, "_rho_bounds", (lo, hi))
        object.__setattr__(self, "_mpc", mpc)
        object.__setattr__(self, "_check", HighsLP() if self.cross_check else None)
        object.__setattr__(self, "_R_d", R_d)
        object.__setattr__(self, "log", {})

    @property
    def problem(self) -> PolyaLPVMPC:
        """The MPC linear programme."""
        return self._mpc  # type: ignore[attr-defined]

    @property
    def rho_bounds(self) -> tuple[float, float]:
        """Bounds of rho(q) along the task (the box of the polytope)."""
        lo, hi = self._rho_bounds  # type: ignore[attr-defined]
        return float(lo[0]), float(hi[0])

    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """No continuous controller state."""
        return np.zeros(0)

    def desired_state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """At rest at the start configuration."""
        return np.concatenate([self.q_start, [self.q_start[0]]]), np.zeros(7)

    def step_data(self, t: float, q: np.ndarray, qd: np.ndarray) -> dict[str, Any]:
        """Everything one MPC step needs: aux law, state z_0, vertex and current discrete models."""
        m = self.model
        s = task_state(m, self.trajectory, self._R_d, t, q, qd)  # type: ignore[attr-defined]
        eta = auxiliary_law(s, self.K_p, self.K_d)
        tau, M_r, S_b, acc = inner_loop(m, q, qd, s.J_b, eta, self.damping)
        M_L = M_r.copy()
        M_L[0, 0] -= m.J_m
        Minv = np.linalg.inv(M_L)
        tau_link = float(tau[0] - m.J_m * acc[0])  # link-side torque asked of joint 1
        g = (s.J_b @ Minv[:, 0])[:3]
        b = (M_L @ S_b)[0, :3]
        rho = float(Minv[0, 0])
        lo, hi = self.rho_bounds
        lam = barycentric(rho, lo, hi)

        def model_at(r_j: float, g_j: np.ndarray, b_j: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            return discretize(*ur5_error_model(m.K, m.C, m.J_m, self.K_p, self.K_d, r_j, g_j, b_j, tau_link),
                              self.sample_time, self.discretization)

        def node_model(i: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
            # node i of the task simplex: its model at tau_L1 = 1 scaled (__post_init__)
            A_d, B_d, e_d = self._node_unit[i]  # type: ignore[attr-defined]
            return A_d, B_d, tau_link * e_d

        A0, B0, e0 = model_at(rho, g, b)
        if self.polytope == "rho_frozen":
            steps = [[model_at(r_j, g, b) for r_j in (lo, hi)]] * (int(self.horizon) - 1)
        else:
            steps = [self._task_vertices(t + j * self.sample_time, model_at, node_model)
                     for j in range(1, int(self.horizon))]
        z0 = np.concatenate([s.xi[:3], (s.Ad_u - s.V_b)[:3], [m.K * (q[6] - q[0]), m.C * (qd[6] - qd[0])]])
        return {"tau": tau, "dtau_dv": (M_r @ S_b)[:, :3], "rho": rho, "lambda": lam, "steps": steps,
                "current": (A0, B0, e0), "z0": z0, "tau_link": tau_link}

    def _task_vertices(self, t: float, model_at: Any, node_model: Any
                       ) -> list[tuple[np.ndarray, np.ndarray, np.ndarray]]:
        """The two vertex models of the prediction step at time t on the task simplex (class docstring):
        ``model_at(rho, g, b)`` the discrete model at scheduled terms, ``node_model(i)`` at node i."""
        nodes = self._nodes  # type: ignore[attr-defined]
        if self.polytope == "task_nominal":
            theta = simplex_coordinates(t, self._node_times)  # type: ignore[attr-defined]
            point = model_at(*(sum(w * np.asarray(n[k], float) for w, n in zip(theta, nodes)) for k in range(3)))
            return [point, point]
        m, k = simplex_edge(t, self._node_times)  # type: ignore[attr-defined]
        return [node_model(m), node_model(k)]

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """Solve the MPC at this sample and apply law (1) with eta + v_0."""
        start = time.perf_counter()
        d = self.step_data(t, q, qd)
        A = [[v[0] for v in step] for step in d["steps"]]
        B = [[v[1] for v in step] for step in d["steps"]]
        e = [[v[2] for v in step] for step in d["steps"]]
        self._mpc.set_step_parameters(A, B, e, *d["current"], d["z0"])  # type: ignore[attr-defined]
        v0, stats = self._mpc.solve()  # type: ignore[attr-defined]
        tau = d["tau"] + d["dtau_dv"] @ v0  # law (1) is affine in eta
        stats.update({"rho": d["rho"], "lambda1": float(d["lambda"][0]),
                      "v_norm": float(np.max(np.abs(v0))), "step_wall": time.perf_counter() - start})
        if self._check is not None:  # type: ignore[attr-defined]  # after the step's timing
            # HiGHS's dual simplex on the same LP data, its own solver object restarted from its previous
            # step's basis (an exact vertex optimum, primal and dual feasible to 1e-10, as a solve from
            # scratch gives it: tested to 1e-9; ~0.5 ms against ~7 ms for scipy's linprog from scratch)
            other = self._check.solve(self._mpc.lp_data()).objective  # type: ignore[attr-defined]
            stats["highs_rel_diff"] = abs(other - stats["objective"]) / max(1.0, abs(stats["objective"]))
        self.log[round(float(t), 9)] = stats  # type: ignore[attr-defined]
        return ControlOutput(tau, np.zeros(0))

    def signals(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, float]:
        """The logged MPC statistics of the sample at t (NaN before it was solved)."""
        stats = self.log.get(round(float(t), 9), {})  # type: ignore[attr-defined]
        keys = ("wall", "solve_time", "objective", "rho", "lambda1", "v_norm", "step_wall", "highs_rel_diff")
        return {f"mpc_{k}": float(stats.get(k, np.nan)) for k in keys}


__all__ = ["LPVMPC", "PolyaLPVMPC", "PredictionIndex", "SOLVERS", "check_solver", "link_inverse_inertia",
           "predicted_coefficients", "predicted_coefficients_varying", "prediction_arrays", "reference_configurations",
           "scheduled_terms", "simplex_coordinates", "simplex_edge", "stage_exponents", "ur5_error_model"]
