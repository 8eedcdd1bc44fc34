"""Adaptive-step integration (scipy ``solve_ivp``) with a reporting interval equal to the sample time.

As in Veldpaus (1996, sec. 5.4) the variable-step routine is called once per sample interval: the
controller is sampled at t_k and, with ``hold=True``, its input is held over [t_k, t_k + dt] while the
method chooses its own steps inside. With ``hold=False`` the input is recomputed at every evaluation,
the method runs over the whole span in one call and the interval only sets where samples are reported.

The methods are scipy's explicit embedded Runge-Kutta pairs (RK45, RK23, DOP853) and its implicit or
stiffness-switching ones (Radau IIA of order 5, BDF, LSODA) for stiff closed loops: a very stiff joint
spring (penafernandez_dcsv CASE 1), the fast mode that the hierarchical laws of raouf2013 leave, the
stiff motor row of tenbult1993's composite adaptation. An implicit method needs the Jacobian of the
closed loop: the system's ``stiff_jacobian()`` supplies its stiff part (``repro.simulation.ClosedLoop``:
``d q''/dq ~ -M^-1 K_s``, ``d q''/dq' ~ -M^-1 C_s`` from the model's ``spring_matrices``); when it has
none, scipy estimates the Jacobian by finite differences.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from repro.integrators.base import Jacobian, ProgressFn, Recorder, Solution, System, sample_times

_EXPLICIT = ("RK45", "RK23", "DOP853")
_IMPLICIT = ("Radau", "BDF", "LSODA")
_METHODS = _EXPLICIT + _IMPLICIT


@dataclass(frozen=True)
class AdaptiveRK:
    """scipy ``solve_ivp``: an explicit embedded Runge-Kutta pair or an implicit (stiff) method."""

    dt: float = 0.01  # [s] reporting interval = sample time
    method: str = "RK45"  # Dormand-Prince 5(4); "RK23", "DOP853"; stiff: "Radau", "BDF", "LSODA"
    rtol: float = 1e-8
    atol: float | None = 1e-10  # None: equal to rtol (one threshold, as a printed "tol." of one number)
    hold: bool = True
    bound: float = 1e6

    def __post_init__(self) -> None:
        if not (np.isfinite(self.dt) and self.dt > 0):
            raise ValueError(f"integrator.dt must be finite and > 0, got {self.dt!r}")
        if self.method not in _METHODS:
            raise ValueError(f"integrator.method must be one of {list(_METHODS)}, got {self.method!r}")
        for name in ("rtol", "atol", "bound"):
            value = getattr(self, name)
            if not (name == "atol" and value is None) and not value > 0:
                raise ValueError(f"integrator.{name} must be > 0" + (" or null (= rtol)" if name == "atol" else "")
                                 + f", got {value!r}")

    @property
    def absolute_tolerance(self) -> float:
        """atol, or rtol when atol is None."""
        return self.rtol if self.atol is None else self.atol

    def integrate(self, system: System, x0: np.ndarray, t0: float, t1: float,
                  progress: ProgressFn | None = None) -> Solution:
        """Integrate from t0 to t1, sampling every dt."""
        from scipy.integrate import solve_ivp  # on first use: a warm run, which simulates nothing, skips it

        times = sample_times(t0, t1, self.dt)
        rec = Recorder(times, system.n_x, system.n_u, self.bound)
        x = np.array(x0, dtype=float)
        if not self.hold:
            return self._continuous(system, x, times, rec, progress)
        for k, t in enumerate(times):
            u = np.asarray(system.control(t, x), dtype=float)
            if not rec.record(x, u) or k == len(times) - 1:
                break
            def f(tt: float, xx: np.ndarray, _u: np.ndarray = u) -> np.ndarray:
                return system.dynamics(tt, xx, _u)
            sol = solve_ivp(f, (t, times[k + 1]), x, method=self.method, rtol=self.rtol,
                            atol=self.absolute_tolerance,
                            **self._jacobian(system))
            rec.n_evaluations += int(sol.nfev)
            if not sol.success:
                rec.fail(f"t = {t:.4g} s: {sol.message}")
                break
            x = sol.y[:, -1]
            if progress is not None:
                progress(float(times[k + 1]))
        return rec.solution()

    def _jacobian(self, system: System, continuous: bool = False) -> dict[str, Jacobian]:
        """``jac=`` for an implicit method: under a held input the stiff part from the model's spring
        matrices, for a continuous controller the loop's own (``System.loop_jacobian``); else nothing."""
        if self.method not in _IMPLICIT:
            return {}
        jac = system.loop_jacobian() if continuous else system.stiff_jacobian()
        return {} if jac is None else {"jac": jac}

    def _continuous(self, system: System, x0: np.ndarray, times: np.ndarray, rec: Recorder,
                    progress: ProgressFn | None) -> Solution:
        """A continuous controller: one call of the embedded pair over the whole span, sampled at the
        t_k; a state leaving the bound ends the integration there (a terminal event)."""
        from scipy.integrate import solve_ivp

        def f(tt: float, xx: np.ndarray) -> np.ndarray:
            if progress is not None:
                progress(float(tt))
            return system.loop_dynamics(tt, xx)

        def leaves_bound(tt: float, xx: np.ndarray) -> float:
            # bound - max|x| while x is finite, else -1 (max|x| is nan or inf exactly when x is not finite)
            big = float(np.abs(xx).max())
            return self.bound - big if big < math.inf else -1.0

        leaves_bound.terminal = True  # type: ignore[attr-defined]
        sol = solve_ivp(f, (times[0], times[-1]), x0, method=self.method, rtol=self.rtol,
                        atol=self.absolute_tolerance, t_eval=times, events=leaves_bound,
                        **self._jacobian(system, True))
        rec.n_evaluations += int(sol.nfev)
        for k in range(sol.y.shape[1]):
            x = sol.y[:, k]
            if not rec.record(x, np.asarray(system.control(float(times[k]), x), dtype=float)):
                break
        if rec.count < len(times) and not rec.message:
            t_stop = float(sol.t_events[0][0]) if sol.t_events and len(sol.t_events[0]) else sol.t[-1]
            rec.fail(f"t = {t_stop:.4g} s: " + ("state left the bound |x| <= "
                                                f"{self.bound:g}" if sol.status == 1 else sol.message))
        return rec.solution()
