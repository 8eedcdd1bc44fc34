"""The LP data map compiled from cvxpy, against cvxpy's own data and solve; Clarabel and HiGHS on it."""

from __future__ import annotations

import cvxpy as cp
import numpy as np
import pytest
from numpy.testing import assert_allclose

from repro.analysis.compiled_lp import CLARABEL_OPTIONS, ClarabelLP, CompiledLP, HighsLP, highs_optimum


def _lp() -> tuple[cp.Problem, dict[str, cp.Parameter], cp.Variable]:
    """A DPP LP with parameters in A (G @ x), in b (h) and in the objective (w, and a constant term),
    equalities and inequalities, a box: bounded and feasible for the values of :func:`_values`."""
    G, h, w = cp.Parameter((6, 4), name="G"), cp.Parameter(6, name="h"), cp.Parameter(4, name="w")
    x, t = cp.Variable(4, name="x"), cp.Variable(6, name="t")
    cons = [G @ x - h <= t, -(G @ x - h) <= t, cp.sum(x) == 1.0, x <= 2.0, x >= -2.0]
    problem = cp.Problem(cp.Minimize(cp.sum(t) + w @ x + 3.0 * cp.sum(w)), cons)
    return problem, {"G": G, "h": h, "w": w}, x


def _values(rng: np.random.Generator, zero_entry: bool = False) -> dict[str, np.ndarray]:
    G = rng.normal(size=(6, 4))
    if zero_entry:
        G[2, 1] = 0.0  # a parameter entry at zero: the sparsity pattern must not change
    return {"G": G, "h": rng.normal(size=6), "w": 0.3 * rng.normal(size=4)}


def _load(params: dict[str, cp.Parameter], values: dict[str, np.ndarray]) -> None:
    for key, par in params.items():
        par.value = values[key]


def test_compiled_data_are_cvxpys_problem_data() -> None:
    """A, b, c bit for bit as cvxpy builds them for Clarabel, the constant term as its offset; the
    pattern of A fixed (also with a parameter entry at zero)."""
    rng = np.random.default_rng(0)
    problem, params, _ = _lp()
    _load(params, _values(rng))
    comp = CompiledLP.from_problem(problem)
    for zero_entry in (False, True):
        vals = _values(rng, zero_entry)
        _load(params, vals)
        data = comp.data(comp.parameter_vector({par.id: par.value for par in params.values()}))
        ref, _, inverse = problem.get_problem_data(cp.CLARABEL)
        assert np.array_equal(data.A.toarray(), ref["A"].toarray())
        assert np.array_equal(data.b, ref["b"]) and np.array_equal(data.c, ref["c"])
        assert data.n_eq == ref["dims"].zero
        assert len(data.values) == len(comp.indices)
        assert_allclose(data.d, 3.0 * vals["w"].sum(), rtol=1e-15)
        assert (data.values == 0).any() == zero_entry  # the zero is stored, not dropped


@pytest.mark.parametrize("update,rtol", [(True, 1e-12), (False, 1e-7)])
def test_clarabel_native_equals_cvxpys_solve(update: bool, rtol: float) -> None:
    """Same data, same settings, same solver. Updated in place each step, as cvxpy's warm start does: the
    solution and objective of ``problem.solve`` to round-off (rtol 1e-12; c^T y + d is summed in another
    order). Rebuilt each step: Clarabel's iterates differ from an updated solver's at ~1e-10 (measured
    2.5e-10), within its 1e-8 tolerances, so 1e-7."""
    rng = np.random.default_rng(1)
    problem, params, x = _lp()
    _load(params, _values(rng))
    comp = CompiledLP.from_problem(problem)
    solver = ClarabelLP(update=update)
    for _ in range(4):
        _load(params, _values(rng))
        sol = solver.solve(comp.data(comp.parameter_vector({par.id: par.value for par in params.values()})))
        problem.solve(solver=cp.CLARABEL, **CLARABEL_OPTIONS)
        assert sol.status == "optimal"
        assert_allclose(comp.variable(sol.y, x.id), x.value, rtol=rtol, atol=rtol)
        assert_allclose(sol.objective, problem.value, rtol=rtol)
    assert solver.rebuilds == (1 if update else 4)


def test_highs_warm_start_gives_the_cold_optimum() -> None:
    """HiGHS from the previous basis: the optimum of a solve from scratch (HighsLP cold and scipy's
    linprog) on a sequence of nearby LPs, with fewer simplex iterations in total."""
    rng = np.random.default_rng(2)
    problem, params, x = _lp()
    base = _values(rng)
    _load(params, base)
    comp = CompiledLP.from_problem(problem)
    warm, cold, iters = HighsLP(), HighsLP(warm=False), np.zeros(2)
    for k in range(6):
        vals = {key: v * (1 + 0.01 * k * rng.normal(size=v.shape)) for key, v in base.items()}
        data = comp.data(comp.parameter_vector({params[key].id: v for key, v in vals.items()}))
        a, b = warm.solve(data), cold.solve(data)
        assert_allclose(a.objective, b.objective, rtol=1e-9, atol=1e-12)
        assert_allclose(a.objective, highs_optimum(data), rtol=1e-9, atol=1e-12)
        iters += [a.iterations, b.iterations]
    assert iters[0] < iters[1]


def test_only_dpp_linear_programmes_compile() -> None:
    x, p = cp.Variable(2), cp.Parameter(2, value=np.ones(2))
    with pytest.raises(ValueError, match="linear programmes only"):
        CompiledLP.from_problem(cp.Problem(cp.Minimize(cp.norm(x - p, 2))))
    q = cp.Parameter(value=1.0)
    with pytest.raises(ValueError, match="DPP"):
        CompiledLP.from_problem(cp.Problem(cp.Minimize(cp.sum(x)), [q * q * x >= 1.0]))
    problem, params, _ = _lp()
    _load(params, _values(np.random.default_rng(3)))
    comp = CompiledLP.from_problem(problem)
    with pytest.raises(ValueError, match="exactly the compiled parameters"):
        comp.parameter_vector({params["G"].id: params["G"].value})
