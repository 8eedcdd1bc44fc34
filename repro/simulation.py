"""The closed loop of a model and a controller as one ``System`` for the integrators.

State x = [q, q', z] (plant coordinates, velocities, controller state). The controller is evaluated once
per distinct (t, x) (the integrators ask for the input and, under a zero-order hold, for z' at the same
point), except on the float route: a law and a model written on Python floats (``FloatLaw``,
``FloatDynamics``; a pure law; no plant effects but noise and saturation) are evaluated on the floats of
x, converted once, which gives the same floats as the array route and costs less than the cache.

Optional ``plant`` effects (``repro.plant.PlantEffects``: measurement noise, actuator saturation, Coulomb
friction) sit between the controller and the model; without them the loop is exactly model + controller.
The float route applies the noise and the saturation on the floats, in the array route's order (noise on
[q, q'] before the law, saturation on its input before the model; ``PlantEffects.measured_floats``,
``applied_floats``); Coulomb friction (a linear solve with M(q)) keeps a loop on the array route.
The controller's ``sample(t, q, qd, z)`` is given each sample when the integrator asks for the input at a
sample instant (a sampled differentiator keeps it; a continuous law ignores it).
"""

from __future__ import annotations

import numpy as np

from repro.controllers.base import BatchedLaw, ControlOutput, Controller, FloatLaw
from repro.integrators.base import Jacobian
from repro.models.base import BatchedDynamics, FloatDynamics, Model
from repro.plant import PlantEffects


class ClosedLoop:
    """Plant ``model`` under ``controller``: control(t, x) and dynamics(t, x, u) (a ``System``)."""

    def __init__(self, model: Model, controller: Controller, plant: PlantEffects | None = None) -> None:
        self.model = model
        self.controller = controller
        self.plant = plant if plant is not None and plant.active else None
        self.n = int(model.n)
        self.n_z = int(controller.n_z)
        self.n_x = 2 * self.n + self.n_z
        self.n_u = int(model.m)
        self._last: tuple[float, bytes, ControlOutput] | None = None
        # the float route of control, loop_dynamics and dynamics: a law and a model written on floats,
        # nothing in between but noise and saturation, and a law that keeps no samples (evaluate_floats is
        # then a pure function: no cache needed but the sample's z' for a held input's first stage)
        self.float_route: tuple[FloatLaw, FloatDynamics] | None = None
        self._sampled: tuple[float, bytes, list[float]] | None = None  # (t, x, z') of the last control
        if ((self.plant is None or not self.plant.has_friction) and not controller.needs_hold
                and isinstance(model, FloatDynamics) and isinstance(controller, FloatLaw)):
            self.float_route = (controller, model)

    def split(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(q, q', z) views of a state vector."""
        n = self.n
        return x[:n], x[n:2 * n], x[2 * n:]

    def _control(self, t: float, x: np.ndarray, seen: np.ndarray | None = None) -> ControlOutput:
        """The controller at (t, x), once per distinct point; ``seen`` is ``measured(t, x)`` when the
        caller has it."""
        key = x.tobytes()
        if self._last is not None and self._last[0] == t and self._last[1] == key:
            return self._last[2]
        q, qd, z = self.split(self.measured(t, x) if seen is None else seen)
        out = self.controller.evaluate(t, q, qd, z)
        self._last = (t, key, out)
        return out

    def measured(self, t: float, x: np.ndarray) -> np.ndarray:
        """The state as the controller sees it (with the plant's measurement noise on [q, q'])."""
        if self.plant is None:
            return x
        n2 = 2 * self.n
        return np.concatenate([self.plant.measured(t, x[:n2]), x[n2:]])

    def _evaluate_floats(self, law: FloatLaw, t: float, xs: list[float]) -> tuple[list[float], list[float]]:
        """The float route's (u, z') at (t, x) given as floats, the law fed the measured [q, q']; u
        before the saturation (as ``_control``'s). The route's callers make t a Python float too (an
        integrator's times are numpy scalars, whose arithmetic gives the same floats at a higher cost)."""
        n, n2 = self.n, 2 * self.n
        seen = xs[:n2] if self.plant is None else self.plant.measured_floats(t, xs[:n2])
        return law.evaluate_floats(t, seen[:n], seen[n:], xs[n2:])

    def control(self, t: float, x: np.ndarray) -> np.ndarray:
        """The controller's input at (t, x) (saturated by the plant, if it saturates)."""
        x = np.asarray(x, dtype=float)
        if self.float_route is not None:  # a pure law: it keeps no samples (needs_hold is False)
            t = float(t)
            u_f, z_dot_f = self._evaluate_floats(self.float_route[0], t, x.tolist())
            self._sampled = (t, x.tobytes(), z_dot_f)
            return np.array(u_f if self.plant is None else self.plant.applied_floats(u_f))
        seen = self.measured(t, x)
        self.controller.sample(t, *self.split(seen))
        u = self._control(t, x, seen).u
        return u if self.plant is None else self.plant.applied(u)

    def dynamics(self, t: float, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """[q', q'', z'] with the plant driven by u (on the floats of x for a float route: the same floats)."""
        x = np.asarray(x, dtype=float)
        if self.float_route is not None:
            law, model = self.float_route
            t, n, xs = float(t), self.n, x.tolist()
            q_f, qd_f = xs[:n], xs[n:2 * n]
            z_dot_f: list[float] = []
            if self.n_z:  # the sampled input's own z' when x is the sample's state (a first stage)
                last = self._sampled
                if last is not None and last[0] == t and last[1] == x.tobytes():
                    z_dot_f = last[2]
                else:
                    z_dot_f = self._evaluate_floats(law, t, xs)[1]
            return np.array(qd_f + model.accelerations_floats(q_f, qd_f, np.asarray(u, dtype=float).tolist())
                            + z_dot_f)
        q, qd, z = self.split(x)
        qdd = self._accelerations(q, qd, u)
        z_dot = self._control(t, x).z_dot if self.n_z else np.zeros(0)
        return np.concatenate([qd, qdd, z_dot])

    def _accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """q'' of the model driven by u, less the plant's Coulomb friction if it has any."""
        qdd = self.model.accelerations(q, qd, u)
        if self.plant is not None and self.plant.has_friction:
            qdd = qdd - np.linalg.solve(self.model.mass_matrix(q), self.plant.friction(qd))
        return qdd

    def loop_dynamics(self, t: float, x: np.ndarray) -> np.ndarray:
        """``dynamics(t, x, control(t, x))`` in one pass, for a continuous controller (the input recomputed
        at every evaluation): the same operations on the same operands, so the same floats (tested), without
        the second lookup of the input, the repeated conversions and splits of the two calls. A law and a
        model written on floats (``FloatLaw``, ``FloatDynamics``) are evaluated on the floats of x, converted
        once (with the plant's noise and saturation on the floats)."""
        x = np.asarray(x, dtype=float)
        n = self.n
        if self.float_route is not None:
            law, model = self.float_route  # a pure law: it keeps no samples (needs_hold is False)
            t, xs = float(t), x.tolist()
            q_f, qd_f = xs[:n], xs[n:2 * n]
            u_f, z_dot_f = self._evaluate_floats(law, t, xs)
            if self.plant is not None:
                u_f = self.plant.applied_floats(u_f)
            return np.array(qd_f + model.accelerations_floats(q_f, qd_f, u_f) + z_dot_f)
        seen = self.measured(t, x)
        self.controller.sample(t, seen[:n], seen[n:2 * n], seen[2 * n:])
        out = self._control(t, x, seen)
        u = out.u if self.plant is None else self.plant.applied(out.u)
        q, qd = x[:n], x[n:2 * n]
        return np.concatenate([qd, self._accelerations(q, qd, u), out.z_dot if self.n_z else np.zeros(0)])

    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """x(t0) with the controller's own initial state."""
        z0 = self.controller.initial_state(t0, q0, qd0)
        return np.concatenate([np.asarray(q0, float), np.asarray(qd0, float), z0])

    def loop_jacobian(self) -> Jacobian | None:
        """d x'/d x of the continuous loop x' = f(t, x, control(t, x)) (the input recomputed at every
        evaluation) by forward differences, all n_x perturbed states in one call of the model's and the
        controller's stacked evaluation (``BatchedDynamics``, ``BatchedLaw``): for a loop without controller
        state or plant effects; otherwise ``stiff_jacobian()``. Step ``sqrt(eps) max(|x_j|, 1)``; an
        implicit method needs the Jacobian for its Newton iterations only (its error estimate does not
        depend on it), and this one replaces the solver's own column-by-column differences."""
        if (self.n_z or self.plant is not None or not isinstance(self.model, BatchedDynamics)
                or not isinstance(self.controller, BatchedLaw)):
            return self.stiff_jacobian()
        n, model, controller = self.n, self.model, self.controller
        root_eps = float(np.sqrt(np.finfo(float).eps))

        def jac(t: float, x: np.ndarray) -> np.ndarray:
            x = np.asarray(x, dtype=float)
            h = root_eps * np.maximum(np.abs(x), 1.0)
            X = np.vstack([x, x + np.diag(h)])
            q, qd = X[:, :n], X[:, n:]
            F = np.hstack([qd, model.batched_accelerations(q, qd, controller.batched_torques(t, q, qd))])
            return ((F[1:] - F[0]) / h[:, None]).T

        return jac

    def stiff_jacobian(self) -> Jacobian | None:
        """The stiff part of the loop's Jacobian from the model's spring matrices (None without them).

        For ``x = [q, q', z]`` under a held input: ``d(q')/dq' = I``, ``d(q'')/dq ~ -M^-1 K_s`` and
        ``d(q'')/dq' ~ -M^-1 C_s`` (the spring-damper terms, which carry the stiffness; the others are
        left out, as is the controller state). An implicit method's Newton iterations converge with this
        approximation; its error estimate does not depend on it.
        """
        springs = self.model.spring_matrices()
        if springs is None:
            return None
        K_s, C_s = springs
        n, n_x, model = self.n, self.n_x, self.model

        def jac(t: float, x: np.ndarray) -> np.ndarray:
            J = np.zeros((n_x, n_x))
            J[:n, n:2 * n] = np.eye(n)
            Minv = np.linalg.inv(model.mass_matrix(x[:n]))
            J[n:2 * n, :n] = -Minv @ K_s
            J[n:2 * n, n:2 * n] = -Minv @ C_s
            return J

        return jac
