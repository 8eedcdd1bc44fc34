"""A parametrised linear programme compiled once from cvxpy, and two solvers called on its data directly.

cvxpy canonicalises a DPP problem (Parameters entering affinely) into a ``ParamConeProg`` whose data
are an affine function of the parameter vector ``p = [vec(P_1), ..., vec(P_k), 1]`` (each Parameter
flattened column-major at its column ``param_id_to_col``, the constant 1 last). :class:`CompiledLP`
extracts that map once from ``problem.get_problem_data("CLARABEL")``:

* ``reduced_A.reduced_mat`` (rows: the stored entries of the stacked matrix ``[A_c | b]``, in CSC order,
  with its ``problem_data_index`` = (row indices, column pointers, shape)) gives A's values and b;
  cvxpy's internal ``A_c`` is the negative of the solver's ``A`` (``ConicSolver.apply``: data A = -A_c);
* the objective tensor ``q`` gives ``[c; d]`` (``d`` the constant term).

Stacked into one sparse matrix ``M``, one product ``M p`` gives ``[A.data, b, c, d]`` of the LP in
Clarabel's form

    min c^T y + d   s.t.   A y + s = b,   s in {0}^z x R_+^(m - z),

with A's sparsity pattern fixed: every entry a Parameter can reach is stored, also when its value is
zero at a step, so a solver's data can be updated in place. The decision variables' offsets in ``y``
come from cvxpy's ``var_id_to_col``.

Solvers (:class:`LPSolver`), each built once and re-solved per step:

* :class:`ClarabelLP` -- Clarabel's own API with the settings cvxpy passes (the defaults, quiet, and
  :data:`CLARABEL_OPTIONS`), the data updated in place (``DefaultSolver.update`` with the new values)
  when Clarabel allows it (it does unless presolve or chordal decomposition changed the problem), else a
  new solver object;
* :class:`HighsLP` -- HiGHS's dual simplex (highspy), restarted each step from the previous step's
  optimal basis (a warm start: a few pivots, often none, instead of a solve from scratch).

The objective reported is ``c^T y + d`` at the primal solution, as cvxpy's ``problem.value`` is (cvxpy
evaluates the objective at the returned variables, not the solver's own objective estimate).
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Mapping, Protocol

import numpy as np
import scipy.sparse as sp

__all__ = ["CLARABEL_OPTIONS", "ClarabelLP", "CompiledLP", "HighsLP", "LPData", "LPSolution", "LPSolver",
           "highs_optimum"]

#: Clarabel settings other than its defaults, the same for its own API and for cvxpy's
#: ``problem.solve(solver="CLARABEL", **CLARABEL_OPTIONS)``. Iterative refinement off: on the MPC's LPs
#: (equality rows with large prediction entries) refinement never reaches Clarabel's default residual
#: tolerance (1e-13 relative), so every KKT solve ran its 10 refinement steps, about half (aux16) to
#: two thirds (aux16N) of the solver's time; without it the iterations are the same (median 19, max 24 on
#: aux16N) and the optimum is as close to HiGHS's vertex optimum as before (relative gap median 5.4e-8,
#: max 2.1e-7, against 6.1e-8 and 1.9e-7 with refinement), the first move within 1.5e-7 of the refined
#: one (|v_0| up to 0.64). Measured on the 201 states of benchmarks/mpc.py; NOTES.md of penafernandez_dcsv.
CLARABEL_OPTIONS: Mapping[str, Any] = {"iterative_refinement_enable": False}


@dataclass(frozen=True)
class LPData:
    """One instance of ``min c^T y + d, A y + s = b, s in {0}^n_eq x R_+^(m - n_eq)``; A as its CSC
    arrays (``values`` at rows ``indices``, columns delimited by ``indptr``), the structure shared by
    every step."""

    values: np.ndarray
    indices: np.ndarray  # int32
    indptr: np.ndarray  # int32
    shape: tuple[int, int]
    b: np.ndarray
    c: np.ndarray
    d: float
    n_eq: int

    @property
    def A(self) -> sp.csc_array:
        """A as a scipy matrix (built on each call)."""
        return sp.csc_array((self.values, self.indices, self.indptr), shape=self.shape)


@dataclass(frozen=True)
class LPSolution:
    """Primal solution ``y``, objective ``c^T y + d``, the wall time of the solver call [s] (after the data
    are passed) and iterations; status
    ``optimal``, ``optimal_inaccurate`` (Clarabel's AlmostSolved, as cvxpy maps it) or the solver's own."""

    y: np.ndarray
    objective: float
    solve_time: float
    iterations: int
    status: str


class LPSolver(Protocol):
    """A solver kept across steps of one LP structure."""

    def solve(self, data: LPData) -> LPSolution:
        """Solve this step's data (same sparsity pattern every step)."""
        ...


@dataclass(frozen=True)
class CompiledLP:
    """The affine map ``p -> [A.data, b, c, d]`` of a DPP cvxpy LP (module docstring)."""

    map: sp.csr_array  # (nnz(A) + m + n + 1, len(p))
    indices: np.ndarray  # A's CSC row indices (int32)
    indptr: np.ndarray  # A's CSC column pointers (int32)
    shape: tuple[int, int]  # (m, n) of A
    n_eq: int  # leading equality rows
    param_columns: Mapping[int, tuple[int, int]]  # Parameter id -> (column in p, size)
    var_columns: Mapping[int, tuple[int, int]]  # Variable id -> (offset in y, size)
    n_params: int  # len(p), the constant 1 included

    @classmethod
    def from_problem(cls, problem: Any) -> "CompiledLP":
        """Compile a DPP cvxpy problem with only zero and non-negative cones (an LP)."""
        import cvxpy as cp
        from cvxpy.lin_ops.lin_op import CONSTANT_ID

        if not problem.is_dpp() or not problem.parameters():
            raise ValueError("CompiledLP needs a DPP problem with Parameters (entering affinely)")
        data = problem.get_problem_data(cp.CLARABEL)[0]
        prog = data[cp.settings.PARAM_PROB]
        dims = data["dims"]
        if (dims.soc or dims.psd or dims.exp or getattr(dims, "p3d", None) or data.get("P") is not None
                or data.get("lower_bounds") is not None or data.get("upper_bounds") is not None):
            raise ValueError("CompiledLP handles linear programmes only (zero and non-negative cones, no "
                             "variable bounds passed apart)")
        prog.reduced_A.cache()
        R = sp.csr_array(prog.reduced_A.reduced_mat)
        indices, indptr, (m, n1) = prog.reduced_A.problem_data_index
        n = n1 - 1
        nnz_A = int(indptr[n])
        # entries of the last column of [A_c | b] are b's stored entries: scatter them to all m rows
        b_rows = np.asarray(indices[nnz_A:], int)
        scatter = sp.csr_array((np.ones(len(b_rows)), (b_rows, np.arange(len(b_rows)))), shape=(m, len(b_rows)))
        q = sp.csr_array(prog.q)  # (n + 1, len(p)): c, then the constant d
        big = sp.vstack([-R[:nnz_A], scatter @ R[nnz_A:], q], format="csr")
        ids = {par.id for par in problem.parameters()}
        params = {}
        for pid, col in prog.param_id_to_col.items():
            if pid == CONSTANT_ID:  # the trailing 1 of p
                continue
            if pid not in ids:
                raise ValueError("a compiled parameter is not one of the problem's (reduced by cvxpy)")
            params[int(pid)] = (int(col), int(prog.param_id_to_size[pid]))
        if prog.param_id_to_col.get(CONSTANT_ID) != prog.total_param_size:
            raise ValueError("unexpected layout of cvxpy's parameter vector (constant not last)")
        sizes = {v.id: v.size for v in prog.variables}
        var_cols = {int(vid): (int(col), int(sizes[vid])) for vid, col in prog.var_id_to_col.items()}
        return cls(big, np.asarray(indices[:nnz_A], np.int32), np.asarray(indptr[:n + 1], np.int32), (int(m), int(n)),
                   int(dims.zero), params, var_cols, int(prog.total_param_size) + 1)

    def parameter_vector(self, values: Mapping[int, np.ndarray]) -> np.ndarray:
        """``p`` from Parameter values by id (each flattened column-major, as cvxpy does)."""
        if set(values) != set(self.param_columns):
            raise ValueError("values needed for exactly the compiled parameters")
        p = np.empty(self.n_params)
        for pid, (col, size) in self.param_columns.items():
            v = np.asarray(values[pid], float)
            if v.size != size:
                raise ValueError(f"parameter {pid}: {size} values expected, got {v.size}")
            p[col:col + size] = v.ravel(order="F")
        p[-1] = 1.0
        return p

    def data(self, p: np.ndarray) -> LPData:
        """The LP at parameter vector ``p``: one sparse product."""
        m, n = self.shape
        nnz = len(self.indices)
        out = self.map @ p
        return LPData(out[:nnz], self.indices, self.indptr, self.shape, out[nnz:nnz + m], out[nnz + m:nnz + m + n],
                      float(out[-1]), self.n_eq)

    def variable(self, y: np.ndarray, var_id: int) -> np.ndarray:
        """The entries of one cvxpy Variable (flattened column-major) in a solution ``y``."""
        col, size = self.var_columns[var_id]
        return y[col:col + size]


class ClarabelLP:
    """Clarabel (interior point) on :class:`LPData`, its solver object kept and updated in place.

    ``update=False`` builds a new solver object every step (for comparison; same result).
    """

    def __init__(self, update: bool = True) -> None:
        self._update = update
        self._solver: Any = None
        self.rebuilds = 0  # solver objects built

    @staticmethod
    def settings() -> Any:
        """The settings cvxpy passes to Clarabel with :data:`CLARABEL_OPTIONS`: those, the defaults
        otherwise, not verbose."""
        import clarabel

        s = clarabel.DefaultSettings()
        s.verbose = False
        for name, value in CLARABEL_OPTIONS.items():
            setattr(s, name, value)
        return s

    def solve(self, data: LPData) -> LPSolution:
        import clarabel

        m, n = data.shape
        if self._update and self._solver is not None and self._solver.is_data_update_allowed():
            self._solver.update(q=data.c, A=data.values, b=data.b)
        else:
            cones = [clarabel.ZeroConeT(data.n_eq), clarabel.NonnegativeConeT(m - data.n_eq)]
            self._solver = clarabel.DefaultSolver(sp.csc_array((n, n)), data.c, data.A, data.b, cones,
                                                  self.settings())
            self.rebuilds += 1
        start = time.perf_counter()
        sol = self._solver.solve()
        wall = time.perf_counter() - start  # Clarabel's own solve_time adds its setup timer (construction)
        y = np.array(sol.x)
        status = {"Solved": "optimal", "AlmostSolved": "optimal_inaccurate"}.get(str(sol.status), str(sol.status))
        return LPSolution(y, float(data.c @ y + data.d), wall, int(sol.iterations), status)


class HighsLP:
    """HiGHS's dual simplex on :class:`LPData`, warm-started from the previous step's optimal basis.

    Each step passes the model's arrays in one call (``passModel``, ~40 us here; HiGHS's
    ``changeCoeff`` takes one entry per call, and the ~400 (aux16) to ~1700 (aux16N) parameter-dependent
    entries made that 2x slower, measured) and then the previous step's basis (``setBasis``): the dual
    simplex starts from it and skips presolve. ``warm=False``: no basis, a solve from scratch (presolve
    included), for comparison. Feasibility tolerances 1e-10 (HiGHS's default 1e-7 leaves ~1e-6 relative
    in the optimum here: the equality rows carry large prediction entries).
    """

    def __init__(self, warm: bool = True, tolerance: float = 1e-10) -> None:
        import highspy

        self._highspy = highspy
        self._h = highspy.Highs()
        for option, value in (("output_flag", False), ("solver", "simplex"), ("simplex_strategy", 1),  # dual
                              ("primal_feasibility_tolerance", tolerance),
                              ("dual_feasibility_tolerance", tolerance)):
            self._h.setOptionValue(option, value)
        self._warm = warm
        self._solved = False

    def solve(self, data: LPData) -> LPSolution:
        hp = self._highspy
        m, n = data.shape
        inf = hp.kHighsInf
        basis = self._h.getBasis() if self._warm and self._solved else None  # a copy
        row_lower = np.concatenate([data.b[:data.n_eq], np.full(m - data.n_eq, -inf)])
        self._h.passModel(n, m, len(data.values), int(hp.MatrixFormat.kColwise), int(hp.ObjSense.kMinimize),
                          data.d, data.c, np.full(n, -inf), np.full(n, inf), row_lower, data.b, data.indptr,
                          data.indices, data.values, np.zeros(n, np.int32))
        if basis is not None:
            self._h.setBasis(basis)
        start = time.perf_counter()
        self._h.run()
        wall = time.perf_counter() - start
        status = self._h.getModelStatus()
        if status != hp.HighsModelStatus.kOptimal:
            self._solved = False
            raise RuntimeError(f"HiGHS did not solve the LP: {self._h.modelStatusToString(status)}")
        self._solved = True
        y = np.array(self._h.getSolution().col_value)
        iterations = int(self._h.getInfo().simplex_iteration_count)
        return LPSolution(y, float(data.c @ y + data.d), wall, iterations, "optimal")


def highs_optimum(data: LPData) -> float:
    """Optimum of the LP by HiGHS through ``scipy.optimize.linprog`` (a solve from scratch): the per-step
    cross-check of another solver. Feasibility tolerances 1e-10 (as :class:`HighsLP`)."""
    from scipy.optimize import linprog

    A, z = data.A.tocsr(), data.n_eq
    res = linprog(data.c, A_ub=A[z:], b_ub=data.b[z:], A_eq=A[:z] if z else None, b_eq=data.b[:z] if z else None,
                  bounds=(None, None), method="highs",
                  options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10})
    if res.status != 0:
        raise RuntimeError(f"HiGHS did not solve the LP: {res.message}")
    return float(res.fun) + data.d
