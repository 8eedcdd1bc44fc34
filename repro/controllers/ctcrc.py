"""Adaptive Computed Torque Computed Reference Control (CTCRC) of the flexible RT-robot (Tenbult 1993, ch. 2).

Coordinates q = [q_s, q_e, q_u] (stiff link, elastic link, motor). With the desired link motion
q_kd = [q_sd, q_ed] (a joint-space trajectory with ``joint(t, order)``):

    e   = q_kd - q_k,   q_kr' = q_kd' + Lambda(t) e              virtual reference, links only (2.4)
    e_r = q_r' - q',    q_r' = [q_sr', q_er', q_ur']             reference velocity error

and the law (2.5) in component form (2.32)-(2.34), with the estimated parameters p^ through the regressor
W (``RTRobot.regressor``: W p = M q_r'' + C(q, q') q_r'):

    F = W_s p^ + b_s q_s' + K_r,s e_rs                                       (2.32)
    0 = W_e p^ + b_e q_e' + k (q_er - q_ur) + K_r,e e_re                     (2.33), unactuated row
    M = W_u p^ + b_u q_u' - k (q_er - q_ur) + K_r,u e_ru                     (2.33), motor row

The unactuated row gives the motor reference algebraically (2.34),
``q_ur = q_er + (W_e p^ + b_e q_e' + K_r,e e_re) / k``; q_ur' and q_ur'' (needed for e_ru and
W_u = [0, 0, 0, q_ur'']) are its exact time derivatives (``derivatives="analytical"``, the report's
theoretical case, sec. 3.2): every signal is carried as a truncated Taylor jet in t, and the link
accelerations q_k'' and jerks q_k''' that the derivatives need are taken from the plant's equations of
motion with the TRUE parameters (the text: "the true parameters p are substituted in the equations of
motion. Obviously this method can only be applied during simulations"); p^' and p^'' come from the
adaptation law. The dependencies are triangular (q_ur^(n) needs q_k^(n+1) and q_u^(n-1)), so a few
fixed-point passes over the jets give every needed derivative exactly (``passes``; tested).

q_er, the elastic link's reference *position*, is by default (``elastic_reference="integral"``) the
integral of q_er' (a controller state), so that e_k and the spring term are consistent with e_r: the
error equation is then ``M e_r' + C e_r + K eps + K_r e_r = -W p~`` with eps = q_ref - q, eps' = e_r,
p~ = p^ - p, and the Lyapunov function (2.12) ``V = 1/2 e_r^T M e_r + 1/2 eps^T K eps
+ 1/2 p~^T Gamma^-1 p~`` has ``V' = -e_r^T K_r e_r - p~^T (W^T e_r - Gamma^-1 p^')``; hence the direct law
(2.19) **p^' = + Gamma W^T e_r** (the sign follows from e_r = q_r' - q' and p~ = p^ - p) gives
V' = -e_r^T K_r e_r <= 0. ``elastic_reference="desired"`` uses q_er = q_ed instead (V then is not
guaranteed to decrease).

Composite adaptation (2.27): ``p^' = Gamma (W^T e_r - Y^T e_p)`` with the estimation model (2.20)-(2.21)
z = H u - B q' - K q = M q'' + C q' = Y p, Y = W(q, q', q', q''), prediction e_p = Y p^ - z = Y p~
(the accelerations are the plant's, exact: the theoretical case).

Time-varying sliding surface (3.5): Lambda(t) = Lmax t / t_max - Lmax / (2 pi) sin(2 pi t / t_max) for
t <= t_max, Lmax after (``lambda_schedule="time_varying"``).

Other derivatives of q_ur (``derivatives``, sec. 3.2.3-3.2.4, App. C; ``repro.controllers.differentiators``):
``weak``: two cascaded continuous filters a s/(s + a) (3.7)-(3.9) on q_ur give q_ur' and q_ur'' (two more
controller states w1, w2); ``numerical``: a sampled controller (integrator with ``hold=true``) keeps the
samples of q_ur and differentiates them at each sample instant with the O(h^2) Lagrange backward
difference (C.7) (``numerical_method="lagrange"``) or the filtered differentiator (C.1)-(C.3)
(``"filtered"``), the values being held between samples. Neither needs the true parameters.

Controller state z = [q_er, p^1, p^2, p^3, p^4] (+ [w1, w2] for weak differentiation).
"""

from __future__ import annotations

import bisect
import dataclasses
import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from repro.controllers.base import ControlOutput
from repro.controllers.differentiators import (backward_difference, filtered_update, weak_initial_state,
                                               weak_output, weak_rate)

_ORDER = 3  # jets carry orders 0..3: q_ur'' needs the third derivatives of q_r' and q_k (q_kd^(4) via q_kd')


class Jet:
    """A truncated Taylor polynomial in t: ``c[i] = f^(i)(t) / i!``, i = 0.._ORDER (= 3).

    The four coefficients are plain floats and every operation is written out (no numpy). Products and
    quotients are truncated at order 3, so each output order is exact given the same orders of the
    operands (tested against numpy's polynomial arithmetic). The jets carry the general route of the
    analytical derivatives (``passes > 3``) and the reference of the default one: for ``passes = 3`` the
    same operations are written out on floats (``AdaptiveCTCRC._motor_reference_derivatives``), since
    creating some 130 jets per evaluation cost more than their arithmetic.
    """

    __slots__ = ("a0", "a1", "a2", "a3")

    def __init__(self, a0: float, a1: float = 0.0, a2: float = 0.0, a3: float = 0.0) -> None:
        self.a0, self.a1, self.a2, self.a3 = a0, a1, a2, a3

    @property
    def c(self) -> np.ndarray:
        """The coefficients [f, f', f''/2, f'''/6]."""
        return np.array([self.a0, self.a1, self.a2, self.a3])

    @staticmethod
    def from_derivatives(d: Any) -> Jet:
        """From [f, f', f'', f'''] (missing orders are 0, orders above 3 are dropped)."""
        v = [float(x) for x in d[: _ORDER + 1]]
        v += [0.0] * (_ORDER + 1 - len(v))
        return Jet(v[0], v[1], v[2] / 2.0, v[3] / 6.0)

    def derivatives(self) -> np.ndarray:
        """[f, f', f'', f''']."""
        return np.array([self.a0, self.a1, 2.0 * self.a2, 6.0 * self.a3])

    def d(self) -> Jet:
        """The jet of f' (its top order is 0: not valid)."""
        return Jet(self.a1, 2.0 * self.a2, 3.0 * self.a3)

    def integral(self, c0: float) -> Jet:
        """The jet of c0 + int_t f (orders 1..3 from orders 0..2 of f)."""
        return Jet(c0, self.a0, self.a1 / 2.0, self.a2 / 3.0)

    def integral2(self, c0: float, c1: float) -> Jet:
        """The jet of a signal with value c0, rate c1 and second derivative f (orders 2, 3 from 0, 1 of f)."""
        return Jet(c0, c1, self.a0 / 2.0, self.a1 / 6.0)

    def __add__(self, o: Any) -> Jet:
        if isinstance(o, Jet):
            return Jet(self.a0 + o.a0, self.a1 + o.a1, self.a2 + o.a2, self.a3 + o.a3)
        return Jet(self.a0 + o, self.a1, self.a2, self.a3)

    __radd__ = __add__

    def __neg__(self) -> Jet:
        return Jet(-self.a0, -self.a1, -self.a2, -self.a3)

    def __sub__(self, o: Any) -> Jet:
        if isinstance(o, Jet):
            return Jet(self.a0 - o.a0, self.a1 - o.a1, self.a2 - o.a2, self.a3 - o.a3)
        return Jet(self.a0 - o, self.a1, self.a2, self.a3)

    def __rsub__(self, o: Any) -> Jet:
        return Jet(o - self.a0, -self.a1, -self.a2, -self.a3)

    def __mul__(self, o: Any) -> Jet:
        a0, a1, a2, a3 = self.a0, self.a1, self.a2, self.a3
        if isinstance(o, Jet):
            b0, b1, b2, b3 = o.a0, o.a1, o.a2, o.a3
            return Jet(a0 * b0, a0 * b1 + a1 * b0, a0 * b2 + a1 * b1 + a2 * b0,
                       a0 * b3 + a1 * b2 + a2 * b1 + a3 * b0)
        return Jet(a0 * o, a1 * o, a2 * o, a3 * o)

    __rmul__ = __mul__

    def __truediv__(self, o: Any) -> Jet:
        if not isinstance(o, Jet):
            return Jet(self.a0 / o, self.a1 / o, self.a2 / o, self.a3 / o)
        b0, b1, b2, b3 = o.a0, o.a1, o.a2, o.a3
        h0 = self.a0 / b0
        h1 = (self.a1 - h0 * b1) / b0
        h2 = (self.a2 - h0 * b2 - h1 * b1) / b0
        h3 = (self.a3 - h0 * b3 - h1 * b2 - h2 * b1) / b0
        return Jet(h0, h1, h2, h3)


def _positive_vector(name: str, values: Any, size: int, allow_zero: bool = False) -> np.ndarray:
    """A diagonal gain: a scalar (repeated) or ``size`` entries, finite and > 0 (>= 0)."""
    try:
        v = np.atleast_1d(np.array(values, dtype=float)).reshape(-1)
    except (TypeError, ValueError):
        raise ValueError(f"controller.{name} must be numbers, got {values!r}") from None
    if v.size == 1:
        v = np.repeat(v, size)
    if v.shape != (size,):
        raise ValueError(f"controller.{name} needs 1 or {size} diagonal entries, got {v.tolist()}")
    bad = ~np.isfinite(v) | (v < 0) | ((v == 0) & (not allow_zero))
    if bad.any():
        bound = ">= 0" if allow_zero else "> 0"
        raise ValueError(f"controller.{name} entries must be finite and {bound}, got {v.tolist()}")
    return v


#: Taylor coefficients [f, f', f''/2, f^(3)/6] of a signal at t, as floats
Coefficients = tuple[float, float, float, float]


@dataclass(frozen=True)
class _LawConstants:
    """The law's constants as Python floats and its options as flags, formed once per controller (the
    law reads them at every evaluation, where numpy scalars and string comparisons cost more than the
    arithmetic)."""

    p1: float  # TRUE parameters (analytical derivatives, composite prediction error)
    p2: float
    p3: float
    p4: float
    b_s: float
    b_e: float
    b_u: float
    k: float
    kr_s: float
    kr_e: float
    kr_u: float
    g1: float
    g2: float
    g3: float
    g4: float
    adapt: bool
    composite: bool
    integral: bool
    lambda_fixed: tuple[Coefficients, Coefficients]  # Lambda of the constant schedule, or (3.5) after t_max


@dataclass(frozen=True)
class _TimeTerms:
    """What the law reads that depends on t alone, at every sample of a run (``signals_batch``): the rows
    of the desired motion (``Sinusoid.joint_rows``), the coefficients of Lambda_s, Lambda_e and the held
    q_ur', q_ur'' of numerical differentiation, each entry an array over the samples."""

    jd: list[list[np.ndarray]]
    Ls: tuple[np.ndarray, ...]
    Le: tuple[np.ndarray, ...]
    held: tuple[np.ndarray, np.ndarray]


#: the law's quantities that ``signals`` logs
_SIGNALS = ("e_s", "e_e", "ed_s", "ed_e", "e_rs", "e_re", "e_ru", "q_ur", "q_ur_dot", "q_ur_ddot", "q_er", "V",
            "lambda_s")
_ADAPTATIONS = ("direct", "composite", "none")
_SCHEDULES = ("constant", "time_varying")
_DERIVATIVES = ("analytical", "weak", "numerical")
_NUMERICAL = ("lagrange", "filtered")
_ELASTIC_REFS = ("integral", "desired")


@dataclass(frozen=True)
class AdaptiveCTCRC:
    """Adaptive CTCRC of the flexible RT-robot (Tenbult 1993, eqs. 2.4-2.5, 2.19, 2.27, 2.32-2.34, 3.5).

    Parameters
    ----------
    model
        The RT-robot (plant). Its B and k are known to the controller; its inertia parameters p are the
        TRUE ones, used only for the analytical derivatives of q_ur (theoretical case) and the composite
        prediction error.
    trajectory
        Desired link motion, ``joint(t, order)`` -> rows d^i/dt^i [q_sd, q_ed].
    Lambda
        [1/s] reference gain on [q_s, q_e] (constant schedule).
    K_r
        Gains on the reference velocity errors [e_rs, e_re, e_ru] [N s/m, N m s/rad, N m s/rad].
    Gamma
        Adaptation gains (diagonal, 4 entries, > 0 unless ``adaptation="none"``).
    p0
        Initial estimates p^(0) = [p1, p2, p3, p4].
    adaptation
        ``direct`` (2.19), ``composite`` (2.27) or ``none`` (p^ fixed at p0).
    lambda_schedule
        ``constant`` or ``time_varying`` (3.5) with ``Lambda_max`` and ``t_max``.
    derivatives
        How q_ur', q_ur'' are obtained: ``analytical`` (exact, with the true parameters), ``weak``
        (a s/(s + a) twice, break frequency ``a_weak``) or ``numerical`` (sampled; ``numerical_method``
        ``lagrange`` (C.7) or ``filtered`` (C.1-C.3, break frequency ``a_filter``)).
    a_weak, a_filter
        [rad/s] break frequencies of the weak and of the filtered differentiator.
    elastic_reference
        q_er: ``integral`` of q_er' (a state, Lyapunov-consistent) or ``desired`` (q_er = q_ed).
    passes
        Fixed-point passes over the Taylor jets for the analytical derivatives (3 give the exact jets,
        tested; default 3).
    """

    model: Any
    trajectory: Any
    Lambda: Any = (40.0, 40.0)
    K_r: Any = (20.0, 20.0, 20.0)
    Gamma: Any = (10.0, 10.0, 10.0, 10.0)
    p0: Any = (0.0, 0.0, 0.0, 0.0)
    adaptation: str = "direct"
    lambda_schedule: str = "constant"
    Lambda_max: Any = (20.0, 20.0)
    t_max: float = 10.0
    derivatives: str = "analytical"
    a_weak: float = 100.0
    numerical_method: str = "lagrange"
    a_filter: float = 100.0
    elastic_reference: str = "integral"
    passes: int = 3
    _lam: np.ndarray = field(init=False, repr=False)
    _lmax: np.ndarray = field(init=False, repr=False)
    _kr: np.ndarray = field(init=False, repr=False)
    _gam: np.ndarray = field(init=False, repr=False)
    _p0: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if self.adaptation not in _ADAPTATIONS:
            raise ValueError(f"controller.adaptation must be one of {list(_ADAPTATIONS)}, "
                             f"got {self.adaptation!r}")
        if self.lambda_schedule not in _SCHEDULES:
            raise ValueError(f"controller.lambda_schedule must be one of {list(_SCHEDULES)}, "
                             f"got {self.lambda_schedule!r}")
        if self.derivatives not in _DERIVATIVES:
            raise ValueError(f"controller.derivatives must be one of {list(_DERIVATIVES)}, got "
                             f"{self.derivatives!r}")
        if self.numerical_method not in _NUMERICAL:
            raise ValueError(f"controller.numerical_method must be one of {list(_NUMERICAL)}, got "
                             f"{self.numerical_method!r}")
        for name in ("a_weak", "a_filter"):
            v = float(getattr(self, name))
            if not (np.isfinite(v) and v > 0):
                raise ValueError(f"controller.{name} must be finite and > 0, got {getattr(self, name)!r}")
            object.__setattr__(self, name, v)
        if self.elastic_reference not in _ELASTIC_REFS:
            raise ValueError(f"controller.elastic_reference must be one of {list(_ELASTIC_REFS)}, "
                             f"got {self.elastic_reference!r}")
        object.__setattr__(self, "_lam", _positive_vector("Lambda", self.Lambda, 2))
        object.__setattr__(self, "_lmax", _positive_vector("Lambda_max", self.Lambda_max, 2))
        object.__setattr__(self, "_kr", _positive_vector("K_r", self.K_r, 3))
        object.__setattr__(self, "_gam", _positive_vector("Gamma", self.Gamma, 4,
                                                          allow_zero=self.adaptation == "none"))
        try:
            p0 = np.array(self.p0, dtype=float).reshape(-1)
        except (TypeError, ValueError):
            raise ValueError(f"controller.p0 must be numbers, got {self.p0!r}") from None
        if p0.shape != (4,) or not np.all(np.isfinite(p0)):
            raise ValueError(f"controller.p0 needs 4 finite entries [p1, p2, p3, p4], got {p0.tolist()}")
        object.__setattr__(self, "_p0", p0)
        t_max = float(self.t_max)
        if not (np.isfinite(t_max) and t_max > 0):
            raise ValueError(f"controller.t_max must be finite and > 0, got {self.t_max!r}")
        object.__setattr__(self, "t_max", t_max)
        if int(self.passes) < 3:
            raise ValueError(f"controller.passes must be >= 3 (exact jets), got {self.passes!r}")
        if float(self.model.k) <= 0:
            raise ValueError("controller: the model's spring k must be > 0 (q_ur = q_er + .../k)")
        if not hasattr(self.trajectory, "joint_rows"):
            raise ValueError("controller: the trajectory must be a joint-space one with joint(t, order) "
                             "and joint_rows(t, order) (e.g. trajectory=sinusoid)")

        object.__setattr__(self, "n_z", 7 if self.derivatives == "weak" else 5)
        object.__setattr__(self, "_samples", {})
        object.__setattr__(self, "_times", [])
        mdl = self.model
        lam = self._lam if self.lambda_schedule == "constant" else self._lmax
        object.__setattr__(self, "_c", _LawConstants(
            *(float(v) for v in mdl.parameters), float(mdl.b_s), float(mdl.b_e), float(mdl.b_u),
            float(mdl.k), *(float(v) for v in self._kr), *(float(v) for v in self._gam),
            self.adaptation != "none", self.adaptation == "composite", self.elastic_reference == "integral",
            ((float(lam[0]), 0.0, 0.0, 0.0), (float(lam[1]), 0.0, 0.0, 0.0))))

    n_z: int = field(default=5, init=False)
    _samples: dict = field(init=False, repr=False, default_factory=dict)
    _times: list = field(init=False, repr=False, default_factory=list)  # the keys of _samples, sorted
    _c: _LawConstants = field(init=False, repr=False, compare=False)

    @property
    def needs_hold(self) -> bool:
        """Numerical differentiation works on samples: the controller must be sampled (ZOH)."""
        return self.derivatives == "numerical"

    # --- reference gain ---------------------------------------------------------------------------
    def lambda_jets(self, t: float) -> list[Jet]:
        """Lambda_i(t) and its derivatives, per link coordinate."""
        return [Jet(*c) for c in self.lambda_coefficients(t)]

    def lambda_coefficients(self, t: float) -> tuple[Coefficients, Coefficients]:
        """The Taylor coefficients of Lambda_s(t), Lambda_e(t) (3.5) as floats (``math``: the same
        values as numpy's, without its per-call overhead)."""
        if self.lambda_schedule == "constant" or t > self.t_max:
            return self._c.lambda_fixed
        tm = self.t_max
        w = 2.0 * math.pi / tm
        s, c = math.sin(w * t), math.cos(w * t)
        out = []
        for lm in (float(v) for v in self._lmax):
            d = [lm * t / tm - lm / (2 * math.pi) * s, lm / tm * (1 - c), lm / tm * w * s,
                 lm / tm * w * w * c]
            out.append((d[0], d[1], d[2] / 2.0, d[3] / 6.0))
        return out[0], out[1]

    # --- the law -----------------------------------------------------------------------------------
    def initial_state(self, t0: float, q0: np.ndarray, qd0: np.ndarray) -> np.ndarray:
        """z(t0) = [q_er(t0) = q_ed(t0), p^(0)], and for weak differentiation the filter states at rest
        for the initial q_ur (outputs q_ur'(t0) = q_ur''(t0) = 0: the filters start in steady state)."""
        self._samples.clear()
        self._times.clear()
        z = np.concatenate([[float(self.trajectory.joint(t0, 0)[0, 1])], self._p0])
        if self.derivatives != "weak":
            return z
        q_ur = self._solve(t0, np.asarray(q0, float), np.asarray(qd0, float),
                           np.concatenate([z, [0.0, 0.0]]))["q_ur"]
        return np.concatenate([z, [weak_initial_state(q_ur, self.a_weak), 0.0]])

    def desired_state(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(q, q') on the desired motion: links on q_kd, the motor on the perfect-tracking reference
        with the true parameters (q_u = q_ur for p^ = p, e = 0)."""
        j = self.trajectory.joint(t, 3)
        q = np.array([j[0, 0], j[0, 1], 0.0])
        qd = np.array([j[1, 0], j[1, 1], 0.0])
        exact = dataclasses.replace(self, p0=tuple(float(v) for v in self.model.parameters),
                                    derivatives="analytical")
        z = np.concatenate([[j[0, 1]], self.model.parameters])
        q[2] = exact._solve(t, q, qd, z)["q_ur"]  # q_ur does not depend on (q_u, q_u')
        qd[2] = exact._solve(t, q, qd, z)["q_ur_dot"]  # q_ur' depends on q_u (through q_e''), not q_u'
        return q, qd

    def _solve(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray,
               lyapunov: bool = False, full: bool = True) -> dict[str, Any]:
        """The law at (t, q, q', z): inputs, z', the motor reference and its derivatives, the errors
        (and the Lyapunov function V (2.12) if ``lyapunov``); only the inputs and z' unless ``full``
        (``_law`` on the floats of the arrays)."""
        u, z_dot, more = self._law(t, q[:3].tolist(), qd[:3].tolist(), z.tolist(), lyapunov, full)
        return {"u": np.array(u), "z_dot": np.array(z_dot), **more}

    def _law(self, t: float, q: list[float], qd: list[float], z: list[float], lyapunov: bool,
             full: bool, given: _TimeTerms | None = None) -> tuple[list[float], list[float], dict[str, Any]]:
        """(u, z', the other quantities of ``_solve`` if ``full``) at (t, q, q', z) given as floats.

        The order-0 values (q_ur, F, e, e_r, the rates p^' and the plant's q_k'') are formed in closed
        form from (q, q'): this is all that weak and numerical differentiation need, and it is the
        first fixed-point pass of the analytical derivatives (``_motor_reference_derivatives``).
        All scalars are Python floats (numpy's per-call overhead would dominate). The body is arithmetic
        only, so it runs unchanged on arrays of samples (``signals_batch``): then ``given`` carries what
        depends on t alone (the desired motion, Lambda, the held derivatives) at every sample."""
        c = self._c
        p1, p2, p3, p4 = c.p1, c.p2, c.p3, c.p4
        b_s, b_e, b_u, k = c.b_s, c.b_e, c.b_u, c.k
        kr_s, kr_e, kr_u = c.kr_s, c.kr_e, c.kr_u
        q0, q1, q2 = q
        v0, v1, v2 = qd
        zl = z
        z0 = zl[0]
        ph = zl[1:5]
        adapt, composite, integral = c.adapt, c.composite, c.integral

        analytical = self.derivatives == "analytical"
        # rows: orders 0..4 of [q_sd, q_ed] (0..2 without the analytical derivatives)
        if given is None:
            jd = self.trajectory.joint_rows(t, _ORDER + 1 if analytical else 2)
            Ls, Le = self.lambda_coefficients(t)
        else:
            jd, Ls, Le = given.jd, given.Ls, given.Le
        # --- order 0 in closed form (the expressions of the jet pass below, at order 0) ---------------
        es0, es1, ee0, ee1 = jd[0][0] - q0, jd[1][0] - v0, jd[0][1] - q1, jd[1][1] - v1
        vs0, ve0 = jd[1][0] + Ls[0] * es0, jd[1][1] + Le[0] * ee0  # q_r' (2.4)
        as0 = jd[2][0] + Ls[0] * es1 + Ls[1] * es0  # q_r''
        ae0 = jd[2][1] + Le[0] * ee1 + Le[1] * ee0
        ers0, ere0, g0 = vs0 - v0, ve0 - v1, v1 * vs0 + v0 * ve0
        mu_h0 = ph[0] * q0 - ph[1]
        m_h0 = ph[0] * q0 * q0 - 2.0 * ph[1] * q0 + ph[2]
        q_er = z0 if integral else jd[0][1]
        q_ur = q_er + (m_h0 * ae0 + mu_h0 * g0 + b_e * v1 + kr_e * ere0) / k  # (2.34)
        u_s = ph[0] * as0 - mu_h0 * v1 * ve0 + b_s * v0 + kr_s * ers0  # (2.32)
        r0 = [(as0 - q0 * v1 * ve0) * ers0 + (q0 * q0 * ae0 + q0 * g0) * ere0,  # W_s^T e_rs + W_e^T e_re
              v1 * ve0 * ers0 + (-2.0 * q0 * ae0 - g0) * ere0, ae0 * ere0]
        rs0 = re0 = 0.0
        if composite or analytical:  # the plant's link accelerations with the TRUE parameters
            mu0 = p1 * q0 - p2
            rs0 = (u_s + mu0 * v1 * v1 - b_s * v0) / p1
            re0 = -(2.0 * mu0 * v0 * v1 + b_e * v1 + k * (q1 - q2)) / (p1 * q0 * q0 - 2.0 * p2 * q0 + p3)
        if composite:  # estimation model (2.21), e_p = Y p~
            gy0 = 2.0 * v1 * v0
            ys = [rs0 - q0 * v1 * v1, v1 * v1]
            ye = [q0 * q0 * re0 + q0 * gy0, -2.0 * q0 * re0 - gy0, re0]
            eps_s = ys[0] * (ph[0] - p1) + ys[1] * (ph[1] - p2)
            eps_e = ye[0] * (ph[0] - p1) + ye[1] * (ph[1] - p2) + ye[2] * (ph[2] - p3)
            r0 = [r0[0] - (ys[0] * eps_s + ye[0] * eps_e), r0[1] - (ys[1] * eps_s + ye[1] * eps_e),
                  r0[2] - ye[2] * eps_e]
        w_dot: list[float] = []
        if analytical:
            args = (jd, Ls, Le, (q0, q1, q2), (v0, v1, v2), z0, ph, rs0, re0, r0)
            q_ur_d, q_ur_dd = (self._motor_reference_derivatives(*args) if self.passes == 3
                               else self._motor_reference_derivatives_jets(*args))
        elif self.derivatives == "weak":  # (3.7)-(3.9), cascaded: y1 ~ q_ur', y2 ~ y1' ~ q_ur''
            a = self.a_weak
            q_ur_d = weak_output(zl[5], q_ur, a)
            q_ur_dd = weak_output(zl[6], q_ur_d, a)
            w_dot = [weak_rate(zl[5], q_ur, a), weak_rate(zl[6], q_ur_d, a)]
        else:  # numerical: held from the last sample instant
            q_ur_d, q_ur_dd = self._held(t) if given is None else given.held
        e_ru = q_ur_d - v2
        u_u = ph[3] * q_ur_dd + b_u * v2 + k * (q_ur - q_er) + kr_u * e_ru  # (2.33), motor row
        p_dot = [0.0, 0.0, 0.0, 0.0]
        if adapt:  # (2.19), (2.27)
            r4 = q_ur_dd * e_ru
            if composite:  # motor row of the estimation model: Y_u = q_u'' (plant), e_pu = Y_u p~4
                qdd_u = (u_u - b_u * v2 + k * (q1 - q2)) / p4
                r4 -= qdd_u * qdd_u * (ph[3] - p4)
            p_dot = [c.g1 * r0[0], c.g2 * r0[1], c.g3 * r0[2], c.g4 * r4]
        z_dot = [ve0 if integral else 0.0, *p_dot, *w_dot]
        if not full:
            return [u_s, u_u], z_dot, {}
        out = {"q_ur": q_ur, "q_ur_dot": q_ur_d,
               "q_ur_ddot": q_ur_dd, "e_s": es0, "e_e": ee0, "ed_s": es1, "ed_e": ee1,
               "e_rs": ers0, "e_re": ere0, "e_ru": e_ru, "q_er": q_er, "p_hat": np.array(ph),
               "lambda_s": Ls[0]}
        if lyapunov:  # (2.12): e_r^T M(q) e_r / 2 + eps^T K eps / 2 (+ p~^T Gamma^-1 p~ / 2), (A.5), (A.8)
            m_ee = p1 * q0 * q0 - 2.0 * p2 * q0 + p3  # M = diag(p1, m_ee, p4)
            d_eps = (q_er - q1) - (q_ur - q2)  # eps = [0, q_er - q_e, q_ur - q_u], eps^T K eps = k d_eps^2
            V = 0.5 * ((p1 * ers0 * ers0 + m_ee * ere0 * ere0) + p4 * e_ru * e_ru) + 0.5 * (k * d_eps * d_eps)
            if adapt:
                d = [ph[0] - p1, ph[1] - p2, ph[2] - p3, ph[3] - p4]
                V = V + 0.5 * (((d[0] * d[0] / c.g1 + d[1] * d[1] / c.g2) + d[2] * d[2] / c.g3)
                               + d[3] * d[3] / c.g4)
            out["V"] = V
        return [u_s, u_u], z_dot, out

    def _motor_reference_derivatives(self, jd: list, Ls: Coefficients, Le: Coefficients, q: tuple,
                                     v: tuple, z0: float, ph: list, rs0: float, re0: float,
                                     r0: list) -> tuple[float, float]:
        """q_ur' and q_ur'' exactly (the theoretical case) for ``passes = 3``: the two jet passes of
        ``_motor_reference_derivatives_jets`` written out on floats, each Taylor order formed only as far
        as the result needs it (an order of a truncated product or quotient depends on the same and
        lower orders of its operands only). Pass 2 needs orders 1, 2 of q_ur, hence orders 0..3 of
        q_er', 0..3 of q_k and 0..2 of p^; pass 1 supplies them as orders 0, 1 of q_k'' and of the rates
        of p^1..p^3. Every operation, with its operands in the same order, is the one the jets perform
        (terms that are zero there, like the order 3 of q_k in pass 1, are left out: adding an exact
        zero changes no float), so the results are the same floats (tested)."""
        c = self._c
        p1, p2, p3 = c.p1, c.p2, c.p3
        b_s, b_e, k, kr_s, kr_e = c.b_s, c.b_e, c.k, c.kr_s, c.kr_e
        g1, g2, g3 = c.g1, c.g2, c.g3
        q0, q1, q2 = q
        v0, v1, v2 = v
        ls0, ls1, ls2, _ = Ls
        le0, le1, le2, le3 = Le
        ph0, ph1, ph2 = ph[0], ph[1], ph[2]
        # the desired motion: orders of q_kd and of q_kd' (Jet.from_derivatives)
        sd0, sd1, sd2 = jd[0][0], jd[1][0], jd[2][0] / 2.0
        ed0, ed1, ed2, ed3 = jd[0][1], jd[1][1], jd[2][1] / 2.0, jd[3][1] / 6.0
        sv0, sv1, sv2 = jd[1][0], jd[2][0], jd[3][0] / 2.0
        ev0, ev1, ev2, ev3 = jd[1][1], jd[2][1], jd[3][1] / 2.0, jd[4][1] / 6.0
        # the estimates' jets p^_i = [ph_i, pa_i, pb_i] (order 3 unused)
        if c.adapt:
            pa0, pa1, pa2 = g1 * r0[0], g2 * r0[1], g3 * r0[2]
        else:
            pa0 = pa1 = pa2 = 0.0
        pb0 = pb1 = pb2 = 0.0
        # ---- pass 1: q_s = [q0, v0, s2], q_e = [q1, v1, e2] --------------------------------------------
        s2, e2 = rs0 / 2.0, re0 / 2.0
        Es0, Es1, Es2 = sd0 - q0, sd1 - v0, sd2 - s2
        Ee0, Ee1, Ee2 = ed0 - q1, ed1 - v1, ed2 - e2
        Vs0 = sv0 + ls0 * Es0
        Vs1 = sv1 + (ls0 * Es1 + ls1 * Es0)
        Vs2 = sv2 + (ls0 * Es2 + ls1 * Es1 + ls2 * Es0)
        Ve0 = ev0 + le0 * Ee0
        Ve1 = ev1 + (le0 * Ee1 + le1 * Ee0)
        Ve2 = ev2 + (le0 * Ee2 + le1 * Ee1 + le2 * Ee0)
        As0, As1 = Vs1, 2.0 * Vs2
        Ae0, Ae1 = Ve1, 2.0 * Ve2
        Qsv1, Qev1 = 2.0 * s2, 2.0 * e2  # orders 1 of q_s', q_e' (orders 0: v0, v1)
        Qs2_0, Qs2_1 = q0 * q0, q0 * v0 + v0 * q0
        QV0, QV1 = v1 * Ve0, v1 * Ve1 + Qev1 * Ve0  # q_e' q_er'
        G0 = v1 * Vs0 + v0 * Ve0
        G1 = (v1 * Vs1 + Qev1 * Vs0) + (v0 * Ve1 + Qsv1 * Ve0)
        U0, U1 = ph0 * q0 - ph1, (ph0 * v0 + pa0 * q0) - pa1  # mu^
        Ers0, Ers1 = Vs0 - v0, Vs1 - Qsv1
        Ere0, Ere1 = Ve0 - v1, Ve1 - Qev1
        F0 = ((ph0 * As0 - U0 * QV0) + v0 * b_s) + Ers0 * kr_s
        F1 = (((ph0 * As1 + pa0 * As0) - (U0 * QV1 + U1 * QV0)) + Qsv1 * b_s) + Ers1 * kr_s
        mu0, mu1 = q0 * p1 - p2, v0 * p1
        tp2 = 2.0 * p2
        Mee0, Mee1 = (Qs2_0 * p1 - q0 * tp2) + p3, Qs2_1 * p1 - v0 * tp2
        Q2_0, Q2_1 = v1 * v1, v1 * Qev1 + Qev1 * v1  # q_e'^2
        Rs0 = ((F0 + mu0 * Q2_0) - v0 * b_s) / p1
        Rs1 = ((F1 + (mu0 * Q2_1 + mu1 * Q2_0)) - Qsv1 * b_s) / p1
        tm0, tm1 = mu0 * 2.0, mu1 * 2.0
        T0, T1 = tm0 * v0, tm0 * Qsv1 + tm1 * v0
        N0 = (T0 * v1 + v1 * b_e) + (q1 - q2) * k
        N1 = ((T0 * Qev1 + T1 * v1) + Qev1 * b_e) + (v1 - v2) * k
        Re0 = -N0 / Mee0
        Re1 = (-N1 - Re0 * Mee1) / Mee0
        # regressor rows s, e (columns p1..p3) and the adaptation law for p^1..p^3
        Ws0_0, Ws0_1 = As0 - q0 * QV0, As1 - (q0 * QV1 + v0 * QV0)
        We0_0 = Qs2_0 * Ae0 + q0 * G0
        We0_1 = (Qs2_0 * Ae1 + Qs2_1 * Ae0) + (q0 * G1 + v0 * G0)
        m2_0, m2_1 = q0 * -2.0, v0 * -2.0
        We1_0, We1_1 = m2_0 * Ae0 - G0, (m2_0 * Ae1 + m2_1 * Ae0) - G1
        ra0 = Ws0_0 * Ers0 + We0_0 * Ere0
        rb0 = (Ws0_0 * Ers1 + Ws0_1 * Ers0) + (We0_0 * Ere1 + We0_1 * Ere0)
        ra1 = QV0 * Ers0 + We1_0 * Ere0
        rb1 = (QV0 * Ers1 + QV1 * Ers0) + (We1_0 * Ere1 + We1_1 * Ere0)
        ra2, rb2 = Ae0 * Ere0, Ae0 * Ere1 + Ae1 * Ere0
        if c.composite:
            Gy0 = v1 * v0 + v0 * v1
            Gy1 = (v1 * Qsv1 + Qev1 * v0) + (v0 * Qev1 + Qsv1 * v1)
            Ys0_0, Ys0_1 = Rs0 - q0 * Q2_0, Rs1 - (q0 * Q2_1 + v0 * Q2_0)
            Ye0_0 = Qs2_0 * Re0 + q0 * Gy0
            Ye0_1 = (Qs2_0 * Re1 + Qs2_1 * Re0) + (q0 * Gy1 + v0 * Gy0)
            Ye1_0, Ye1_1 = m2_0 * Re0 - Gy0, (m2_0 * Re1 + m2_1 * Re0) - Gy1
            d0, d1, d2 = ph0 - p1, ph1 - p2, ph2 - p3  # orders 0 of p~ (orders 1: pa0, pa1, pa2)
            Eps0 = Ys0_0 * d0 + Q2_0 * d1
            Eps1 = (Ys0_0 * pa0 + Ys0_1 * d0) + (Q2_0 * pa1 + Q2_1 * d1)
            Epe0 = (Ye0_0 * d0 + Ye1_0 * d1) + Re0 * d2
            Epe1 = ((Ye0_0 * pa0 + Ye0_1 * d0) + (Ye1_0 * pa1 + Ye1_1 * d1)) + (Re0 * pa2 + Re1 * d2)
            ra0 = ra0 - (Ys0_0 * Eps0 + Ye0_0 * Epe0)
            rb0 = rb0 - ((Ys0_0 * Eps1 + Ys0_1 * Eps0) + (Ye0_0 * Epe1 + Ye0_1 * Epe0))
            ra1 = ra1 - (Q2_0 * Eps0 + Ye1_0 * Epe0)
            rb1 = rb1 - ((Q2_0 * Eps1 + Q2_1 * Eps0) + (Ye1_0 * Epe1 + Ye1_1 * Epe0))
            ra2 = ra2 - Re0 * Epe0
            rb2 = rb2 - (Re0 * Epe1 + Re1 * Epe0)
        # the new orders of q_k (the plant) and p^ (the adaptation law)
        s2, s3, e2, e3 = Rs0 / 2.0, Rs1 / 6.0, Re0 / 2.0, Re1 / 6.0
        if c.adapt:
            pa0, pb0 = ra0 * g1, (rb0 * g1) / 2.0
            pa1, pb1 = ra1 * g2, (rb1 * g2) / 2.0
            pa2, pb2 = ra2 * g3, (rb2 * g3) / 2.0
        # ---- pass 2: orders 1, 2 of q_ur (orders 0, 1 of the errors and of q_r' are those of pass 1) ----
        Es2 = sd2 - s2
        Ee2, Ee3 = ed2 - e2, ed3 - e3
        Vs2 = sv2 + (ls0 * Es2 + ls1 * Es1 + ls2 * Es0)
        Ve2 = ev2 + (le0 * Ee2 + le1 * Ee1 + le2 * Ee0)
        Ve3 = ev3 + (le0 * Ee3 + le1 * Ee2 + le2 * Ee1 + le3 * Ee0)
        Ae1, Ae2 = 2.0 * Ve2, 3.0 * Ve3
        Qsv1, Qsv2 = 2.0 * s2, 3.0 * s3
        Qev1, Qev2 = 2.0 * e2, 3.0 * e3
        if c.integral:
            Qer1, Qer2 = Ve0, Ve1 / 2.0
        else:
            Qer1, Qer2 = ed1, ed2
        Qs2_2 = (q0 * s2 + v0 * v0) + s2 * q0
        G1 = (v1 * Vs1 + Qev1 * Vs0) + (v0 * Ve1 + Qsv1 * Ve0)
        G2 = ((v1 * Vs2 + Qev1 * Vs1) + Qev2 * Vs0) + ((v0 * Ve2 + Qsv1 * Ve1) + Qsv2 * Ve0)
        U0 = ph0 * q0 - ph1
        U1 = (ph0 * v0 + pa0 * q0) - pa1
        U2 = ((ph0 * s2 + pa0 * v0) + pb0 * q0) - pb1
        t0, t1, t2 = ph1 * 2.0, pa1 * 2.0, pb1 * 2.0
        Mh0 = (ph0 * Qs2_0 - t0 * q0) + ph2
        Mh1 = ((ph0 * Qs2_1 + pa0 * Qs2_0) - (t0 * v0 + t1 * q0)) + pa2
        Mh2 = (((ph0 * Qs2_2 + pa0 * Qs2_1) + pb0 * Qs2_0) - ((t0 * s2 + t1 * v0) + t2 * q0)) + pb2
        Ere1, Ere2 = Ve1 - Qev1, Ve2 - Qev2
        In1 = (((Mh0 * Ae1 + Mh1 * Ae0) + (U0 * G1 + U1 * G0)) + Qev1 * b_e) + Ere1 * kr_e
        In2 = ((((Mh0 * Ae2 + Mh1 * Ae1) + Mh2 * Ae0) + ((U0 * G2 + U1 * G1) + U2 * G0)) + Qev2 * b_e) \
            + Ere2 * kr_e
        return Qer1 + In1 / k, 2.0 * (Qer2 + In2 / k)

    def _motor_reference_derivatives_jets(self, jd: list, Ls: Coefficients, Le: Coefficients, q: tuple,
                                          v: tuple, z0: float, ph: list, rs0: float, re0: float,
                                          r0: list) -> tuple[float, float]:
        """q_ur' and q_ur'' exactly (the theoretical case): fixed-point passes 2.. over the Taylor jets,
        started from the closed-form order 0 (pass 1: the plant's q_k'' = rs0, re0 and the rates r0 of
        p^1..p^3). The last pass stops once q_ur is formed. The general route, for any ``passes``
        (``_motor_reference_derivatives`` is the same for ``passes = 3`` on floats)."""
        Ls, Le = Jet(*Ls), Jet(*Le)
        mdl = self.model
        p1, p2, p3 = float(mdl.p1), float(mdl.p2), float(mdl.p3)
        b_s, b_e, k = float(mdl.b_s), float(mdl.b_e), float(mdl.k)
        kr_s, kr_e = float(self._kr[0]), float(self._kr[1])
        gam = [float(g) for g in self._gam[:3]]
        composite = self.adaptation == "composite"
        q0, q1, q2 = q
        v0, v1, v2 = v
        Qsd, Qed = Jet.from_derivatives([r[0] for r in jd]), Jet.from_derivatives([r[1] for r in jd])
        Qsdv = Jet.from_derivatives([r[0] for r in jd[1:]])  # the jets of q_sd', q_ed' (orders 0..3)
        Qedv = Jet.from_derivatives([r[1] for r in jd[1:]])
        Qu = Jet(q2, v2)
        Qs, Qe = Jet(q0, v0, rs0 / 2.0), Jet(q1, v1, re0 / 2.0)
        if self.adaptation == "none":
            P = [Jet(ph[i]) for i in range(3)]
        else:
            P = [Jet(ph[i], gam[i] * r0[i]) for i in range(3)]
        n_pass = int(self.passes)
        for n in range(1, n_pass):
            Es, Ee = Qsd - Qs, Qed - Qe
            Vs, Ve = Qsdv + Ls * Es, Qedv + Le * Ee
            As, Ae = Vs.d(), Ve.d()
            Qsv, Qev = Qs.d(), Qe.d()
            Qer = Ve.integral(z0) if self.elastic_reference == "integral" else Qed
            Qs2, QevVe = Qs * Qs, Qev * Ve
            G = Qev * Vs + Qsv * Ve
            mu_h = P[0] * Qs - P[1]
            m_h = P[0] * Qs2 - 2.0 * P[1] * Qs + P[2]
            Ers, Ere = Vs - Qsv, Ve - Qev
            Qur = Qer + (m_h * Ae + mu_h * G + b_e * Qev + kr_e * Ere) / k
            if n == n_pass - 1:
                break  # the last pass needs no new orders of q_k, p^
            F = P[0] * As - mu_h * QevVe + b_s * Qsv + kr_s * Ers
            # plant link accelerations with the TRUE parameters (theoretical case, sec. 3.2)
            mu = p1 * Qs - p2
            Mee = p1 * Qs2 - 2.0 * p2 * Qs + p3
            Qev2 = Qev * Qev
            Rs = (F + mu * Qev2 - b_s * Qsv) / p1
            Re = -(2.0 * mu * Qsv * Qev + b_e * Qev + k * (Qe - Qu)) / Mee
            # regressor rows s, e (columns p1..p3) and the adaptation law for p^1..p^3 (W_s3 = 0)
            Ws = [As - Qs * QevVe, QevVe]
            We = [Qs2 * Ae + Qs * G, -2.0 * Qs * Ae - G, Ae]
            rate = [Ws[0] * Ers + We[0] * Ere, Ws[1] * Ers + We[1] * Ere, We[2] * Ere]
            if composite:
                Gy = Qev * Qsv + Qsv * Qev
                Ys = [Rs - Qs * Qev2, Qev2]
                Ye = [Qs2 * Re + Qs * Gy, -2.0 * Qs * Re - Gy, Re]
                Eps = Ys[0] * (P[0] - p1) + Ys[1] * (P[1] - p2)
                Epe = Ye[0] * (P[0] - p1) + Ye[1] * (P[1] - p2) + Ye[2] * (P[2] - p3)
                rate = [rate[0] - (Ys[0] * Eps + Ye[0] * Epe), rate[1] - (Ys[1] * Eps + Ye[1] * Epe),
                        rate[2] - Ye[2] * Epe]
            # update the unknown higher orders from the plant and the adaptation law
            Qs = Rs.integral2(q0, v0)
            Qe = Re.integral2(q1, v1)
            if self.adaptation != "none":
                P = [(gam[i] * rate[i]).integral(ph[i]) for i in range(3)]
        return Qur.a1, 2.0 * Qur.a2

    # --- numerical differentiation at the sample instants (App. C) --------------------------------
    def sample(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> None:
        """Take the sample of q_ur at the instant t (called once per sample by the closed loop) and
        differentiate the samples: C.7 (Lagrange, O(h^2)) or C.2 (filtered, twice). Before enough samples
        exist, q_ur is taken as constant before t0 (derivatives 0)."""
        if self.derivatives != "numerical":
            return
        t = float(t)
        if t in self._samples:
            return
        q_ur = float(self._solve(t, np.asarray(q, float), np.asarray(qd, float), np.asarray(z, float))
                     ["q_ur"])
        times = self._times
        if not times:
            self._samples[t] = (q_ur, 0.0, 0.0)
            times.append(t)
            return
        h = t - times[-1]
        hist = [self._samples[s][0] for s in times[-3:]]
        if self.numerical_method == "lagrange":
            f = [hist[0]] * (3 - len(hist)) + hist + [q_ur]
            d1 = backward_difference(f, h, 1)
            d2 = backward_difference(f, h, 2)
        else:
            old = self._samples[times[-1]]
            d1 = filtered_update(old[1], q_ur, old[0], self.a_filter, h)
            d2 = filtered_update(old[2], d1, old[1], self.a_filter, h)
        self._samples[t] = (q_ur, d1, d2)
        bisect.insort(times, t)  # (an append: the samples come in time order)

    def _held(self, t: float) -> tuple[float, float]:
        """(q_ur', q_ur'') of the last sample at or before t (0 before the first sample)."""
        v = self._samples.get(t)
        if v is None:  # between samples: the newest one (samples are taken in time order)
            if not self._samples:
                return 0.0, 0.0
            v = self._samples[next(reversed(self._samples))]
        return v[1], v[2]

    def evaluate_floats(self, t: float, q: list[float], qd: list[float],
                        z: list[float]) -> tuple[list[float], list[float]]:
        """``evaluate`` on floats (the closed loop's float route; a pure function of its arguments unless
        the derivatives are numerical, which the loop samples instead)."""
        u, z_dot, _ = self._law(t, q, qd, z, False, False)
        return u, z_dot

    def evaluate(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> ControlOutput:
        """Inputs [F, M] and z' = [q_er', p^']."""
        out = self._solve(t, np.asarray(q, float), np.asarray(qd, float), np.asarray(z, float), full=False)
        return ControlOutput(out["u"], out["z_dot"])

    def signals(self, t: float, q: np.ndarray, qd: np.ndarray, z: np.ndarray) -> dict[str, float]:
        """Joint tracking errors, reference velocity errors, motor reference, estimates, Lyapunov V
        (``_law`` on the floats of the arrays, as ``_solve``; the estimates are those floats of z)."""
        zl = np.asarray(z, float).tolist()
        out = self._law(t, np.asarray(q, float)[:3].tolist(), np.asarray(qd, float)[:3].tolist(), zl, True,
                        True)[2]
        sig = {key: float(out[key]) for key in _SIGNALS}
        ph = zl[1:5]
        sig.update({"p1_hat": ph[0], "p2_hat": ph[1], "p3_hat": ph[2], "p4_hat": ph[3],
                    "p34_hat": ph[2] + ph[3]})
        return sig

    def signals_batch(self, t: np.ndarray, q: np.ndarray, qd: np.ndarray,
                      z: np.ndarray) -> dict[str, np.ndarray]:
        """``signals`` at every sample in one pass of ``_law`` on arrays (the same operations in the same
        order, hence the same floats: tested); what depends on t alone is formed sample by sample. The
        jet route of ``passes != 3`` takes the samples one by one."""
        t = np.asarray(t, dtype=float)
        if self.derivatives == "analytical" and self.passes != 3:
            rows = [self.signals(ti, qi, vi, zi) for ti, qi, vi, zi in zip(t, q, qd, z)]
            return {key: np.array([r[key] for r in rows], dtype=float) for key in (rows[0] if rows else ())}
        order = _ORDER + 1 if self.derivatives == "analytical" else 2
        per = [self.trajectory.joint_rows(ti, order) for ti in t.tolist()]
        jd = [[np.array([r[i][j] for r in per], dtype=float) for j in range(2)] for i in range(order + 1)]
        lam = [self.lambda_coefficients(ti) for ti in t.tolist()]
        Ls = tuple(np.array([c[0][i] for c in lam], dtype=float) for i in range(4))
        Le = tuple(np.array([c[1][i] for c in lam], dtype=float) for i in range(4))
        held = (np.zeros(t.size), np.zeros(t.size))
        if self.derivatives == "numerical":
            pairs = [self._held(ti) for ti in t.tolist()]
            held = (np.array([p[0] for p in pairs], dtype=float), np.array([p[1] for p in pairs], dtype=float))
        Z = np.asarray(z, dtype=float)
        zl = [Z[:, i] for i in range(Z.shape[1])]
        Q, QD = np.asarray(q, dtype=float), np.asarray(qd, dtype=float)
        out = self._law(t, [Q[:, i] for i in range(3)], [QD[:, i] for i in range(3)], zl, True, True,
                        _TimeTerms(jd, Ls, Le, held))[2]
        sig = {key: np.broadcast_to(np.asarray(out[key], dtype=float), t.shape).copy() for key in _SIGNALS}
        ph = zl[1:5]
        sig.update({"p1_hat": ph[0].copy(), "p2_hat": ph[1].copy(), "p3_hat": ph[2].copy(),
                    "p4_hat": ph[3].copy(), "p34_hat": ph[2] + ph[3]})
        return sig
