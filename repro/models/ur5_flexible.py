"""A UR5 with an elastic first joint (penafernandez_dcsv, CASES 1 and 2).

Six revolute joints in Universal Robots' standard Denavit-Hartenberg convention; the first joint is a
spring-damper (stiffness K, damping C) between the motor angle ``theta1`` and the link angle ``q1``.

Sources
-------
* Kinematics: Universal Robots, "DH parameters for calculations of kinematics and dynamics" (UR5):
  ``d = [0.089159, 0, 0, 0.10915, 0.09465, 0.0823]`` m, ``a = [0, -0.425, -0.39225, 0, 0, 0]`` m,
  ``alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]``.
* Masses: ``[3.7, 8.393, 2.275, 1.219, 1.219, 0.1879]`` kg (Universal Robots' URDF).
* Centres of mass, in the DH link frames, as carried by Corke's toolboxes:
  ``[0, -0.02561, 0.00193]``, ``[0.2125, 0, 0.11336]``, ``[0.15, 0, 0.0265]``, ``[0, -0.0018, 0.01634]``,
  ``[0, -0.0018, 0.01634]``, ``[0, 0, -0.001159]`` m.

Conventions
-----------
Standard DH: ``T_{i-1,i} = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)``, base frame 0 with ``z`` up; gravity
``g`` acts along ``-z`` of the base frame. At ``q = 0`` the frame origins are
``o1 = (0, 0, d1)``, ``o2 = (a2, 0, d1)``, ``o3 = (a2 + a3, 0, d1)``, ``o4 = (a2 + a3, -d4, d1)``,
``o5 = (a2 + a3, -d4, d1 - d5)``, ``o6 = (a2 + a3, -(d4 + d6), d1 - d5)``
``= (-0.81725, -0.19145, -0.005491)`` m (``z1 = z2 = z3 = -y0``, ``z4 = -z0``, ``z5 = -y0``).

Inertia approximation (Universal Robots publish no UR5 inertia tensors)
----------------------------------------------------------------------
Each link is a homogeneous solid cylinder of its mass, centred at its published centre of mass, as
Universal Robots' own ``ur_description`` URDF does (``cylinder_inertial``): radius ``r_i`` and length
``L_i`` (fields ``radius`` and ``length``; defaults from that URDF: the upper arm and forearm are as long
as ``|a2|`` and ``|a3|``, the shoulder 0.15 m, the wrists 0.12 m, the flange 0.0345 m; radii 0.06, 0.06,
0.06, 0.045, 0.045, 0.0375 m -- the URDF's 0.6 m wrist radius is its known typo for 0.06, and 0.045 is its
``wrist_radius``). The cylinder axis is along the link's long direction in its DH frame: ``x_i`` for the
upper arm and the forearm (links 2, 3, which extend along ``a_i``), ``z_i`` (the next joint's axis, the
motor housing) for links 1, 4, 5, 6. About the centre of mass, in the DH frame,
``I_axis = m r^2 / 2`` and ``I_perp = m (3 r^2 + L^2) / 12``.

Every link tensor is positive definite and every joint axis is a unit vector, so the link part of ``M`` is
positive definite for all ``q`` (``omega_1 = z0 q1' = 0`` forces ``q1' = 0``, then ``omega_2 = 0`` forces
``q2' = 0``, and so on), including at the kinematic singularities.

Coordinates and equations
-------------------------
``q = [q1, ..., q6, theta1]`` [rad], ``n = 7``, ``m = 6``::

    M(q) = blockdiag(sum_i m_i Jv_i^T Jv_i + Jw_i^T R_i I_i R_i^T Jw_i,  J_m),
    forces(q, q') = [g(q) + (K (q1 - theta1) + C (q1' - theta1')) e1,  -(K (q1 - theta1) + C (q1' - theta1'))],
    H = [[0, 0, 0, 0, 0, 0], [0, 1, 0, ...], ..., [0, ..., 0, 1], [1, 0, 0, 0, 0, 0]]

(``u[0]`` is the motor torque on ``theta1``; ``u[1:]`` are the joint torques of joints 2-6 acting on
``q2..q6`` directly). ``J_m`` is the rotor inertia of motor 1 reflected to the link side; the default 0.1
kg m^2 is a chosen value (not published; of the order of a 100:1 harmonic-drive reflection of a small
servo rotor). The motor is a pure rotor: it carries no link mass, so it is not coupled to ``q`` in ``M``.

How the terms are computed
--------------------------
Two routes, one for speed and one as its check (the paper prints no matrices: "widely available in the
current literature", sec. V, so the model is ours and so are the algorithms):

* Fast, used by the controllers (``mass_matrix``, ``link_bias_torques``, ``body_jacobian_rate``): the link
  part of ``M`` by the composite-rigid-body algorithm and ``C(q, q') q' + g(q)`` by the recursive
  Newton-Euler algorithm (Featherstone, *Rigid Body Dynamics Algorithms*, 2008, sec. 6.2 (CRBA) and
  sec. 5.3 (RNEA); here in base-frame coordinates, where the forward recursions are cumulative sums over
  the chain and the backward ones reverse sums, so each pass is a handful of vectorised numpy
  operations). ``accelerations_arrays`` evaluates the kinematics once for both. ``body_jacobian_rate``
  (``J_b'(q, q') q'``) is the end-effector acceleration of the same forward recursion at ``q'' = 0``.
* Fastest, used by the simulation (``accelerations``, ``accelerations_floats``): the same two algorithms
  on Python floats, link by link (``link_dynamics_floats``), and a Cholesky solve; at n = 7 the numpy
  route's cost is the overhead of its few dozen small array operations, which the float route does not
  pay (about 4x less per evaluation). It agrees with the array route to rounding (tested), not to the
  bit (other summation orders).
* Reference: ``_link_mass_matrix`` (``M`` from the centre-of-mass Jacobians, the formula above) and
  ``mass_matrix_derivatives`` by complex-step differentiation of it: ``dM/dq_k = Im M(q + i h e_k) / h``
  with ``h = 1e-30``, exact to round-off (no subtraction). Every operation in ``_link_mass_matrix`` (sin,
  cos, matmul, einsum, cross, products) is analytic and supported for complex numpy arrays; no ``abs``,
  ``conj`` or real casts are used on the differentiated path. The six perturbed evaluations are batched
  into one call. ``coriolis_matrix`` (the full ``C``, from the Christoffel symbols, with ``M' - 2 C``
  skew-symmetric) is built from it; nothing in the simulation or the controllers needs more than
  ``C q'``, which the tests check equal to the RNEA's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from repro.models.base import MechanicalModel, require_positive
from repro.models.float_solve import solve_spd

_H = np.zeros((7, 6))
_H[6, 0] = 1.0
for _i in range(1, 6):
    _H[_i, _i] = 1.0

_LOWER = np.tril(np.ones((6, 6)))  # _LOWER[i, j] = 1 when joint j moves link i (j <= i)
_UPPER = np.triu(np.ones((6, 6), dtype=bool))  # j <= k
_STEP = 1e-30  # complex step


def _spatial_cross_tensors() -> tuple[np.ndarray, np.ndarray]:
    """Constant tensors of the spatial cross products (Featherstone 2008, ch. 2) for
    ``V = [w; v]``: ``(V x m)_i = X_M[i, j, k] V_j m_k`` with ``V x [a; b] = [w x a; w x b + v x a]`` and
    ``(V x* f)_i = X_F[i, j, k] V_j f_k`` with ``V x* [n; f] = [w x n + v x f; w x f]``."""
    eps = np.zeros((3, 3, 3))  # Levi-Civita symbol
    eps[0, 1, 2] = eps[1, 2, 0] = eps[2, 0, 1] = 1.0
    eps[0, 2, 1] = eps[2, 1, 0] = eps[1, 0, 2] = -1.0
    x_m, x_f = np.zeros((6, 6, 6)), np.zeros((6, 6, 6))
    x_m[:3, :3, :3] = eps
    x_m[3:, :3, 3:] = eps
    x_m[3:, 3:, :3] = eps
    x_f[:3, :3, :3] = eps
    x_f[:3, 3:, 3:] = eps
    x_f[3:, :3, 3:] = eps
    return x_m, x_f


_X_M, _X_F = _spatial_cross_tensors()
_EPS = np.ascontiguousarray(_X_M[:3, :3, :3])  # Levi-Civita symbol: (a x b)_i = eps_ijk a_j b_k
_SKEW = _EPS.transpose(1, 0, 2).reshape(3, 9)  # (c @ _SKEW).reshape(3, 3) = [c], [c]_ik = eps_ijk c_j


def _cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """a x b of two 3-vectors (np.cross's generality costs ten times more at this size)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


def _reverse_cumsum(x: np.ndarray) -> np.ndarray:
    """out[i] = sum_{j >= i} x[j] along the first axis (sums over the subtree of link i)."""
    return np.cumsum(x[::-1], axis=0)[::-1]


@dataclass(frozen=True)
class LinkKinematics:
    """Base-frame kinematics of the six links at one configuration (everything the dynamics needs).

    Spatial vectors are in Plucker coordinates at the base origin, ordered [angular; linear]
    (Featherstone 2008, ch. 2).
    """

    R: np.ndarray  # (6, 3, 3) rotations R_0i of the DH frames 1..6
    o: np.ndarray  # (6, 3) [m] origins o_1..o_6
    axes: np.ndarray  # (6, 6) joint i's motion s_i = [z_{i-1}; o_{i-1} x z_{i-1}]
    inertia: np.ndarray  # (6, 6, 6) spatial inertias of the links at the base origin


@dataclass(frozen=True)
class LinkMotion:
    """Spatial velocities V_i and accelerations A_i of the six links (at the base origin, [angular;
    linear]; A_i includes the base acceleration the recursion started from)."""

    V: np.ndarray  # (6, 6) [rad/s, m/s]
    A: np.ndarray  # (6, 6) [rad/s^2, m/s^2]


@dataclass(frozen=True)
class UR5Flexible(MechanicalModel):
    """UR5 with a spring-damper first joint; ``q = [q1..q6, theta1]`` (see the module docstring)."""

    d: tuple[float, ...] = (0.089159, 0.0, 0.0, 0.10915, 0.09465, 0.0823)  # [m] DH offsets d_i
    a: tuple[float, ...] = (0.0, -0.425, -0.39225, 0.0, 0.0, 0.0)  # [m] DH lengths a_i
    alpha: tuple[float, ...] = (math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0)  # [rad] DH twists
    masses: tuple[float, ...] = (3.7, 8.393, 2.275, 1.219, 1.219, 0.1879)  # [kg] link masses
    com: tuple[tuple[float, float, float], ...] = (  # [m] centres of mass in the DH link frames
        (0.0, -0.02561, 0.00193),
        (0.2125, 0.0, 0.11336),
        (0.15, 0.0, 0.0265),
        (0.0, -0.0018, 0.01634),
        (0.0, -0.0018, 0.01634),
        (0.0, 0.0, -0.001159),
    )
    radius: tuple[float, ...] = (0.06, 0.06, 0.06, 0.045, 0.045, 0.0375)  # [m] cylinder radii
    length: tuple[float, ...] = (0.15, 0.425, 0.39225, 0.12, 0.12, 0.0345)  # [m] cylinder lengths
    J_m: float = 0.1  # [kg m^2] rotor inertia of motor 1, reflected to the link side
    K: float = 9.025  # [N m/rad] stiffness of joint 1 (CASE 2; CASE 1: 1e11)
    C: float = 6.650  # [N m s/rad] damping of joint 1 (CASE 2; CASE 1: 1e4)
    g: float = 9.81  # [m/s^2] gravitational acceleration, along -z of the base frame
    n: int = field(default=7, init=False)
    m: int = field(default=6, init=False)

    output_names = ("x", "y", "z")  # names of the entries of output(q)

    def __post_init__(self) -> None:
        for name in ("d", "a", "alpha", "masses", "radius", "length"):
            values = tuple(getattr(self, name))
            if len(values) != 6:
                raise ValueError(f"model.{name} must have 6 entries (one per link), got {list(values)}")
            for i, v in enumerate(values):
                if name in ("masses", "radius", "length"):
                    require_positive(f"model.{name}[{i}]", float(v))
                elif not np.isfinite(float(v)):
                    raise ValueError(f"model.{name}[{i}] must be finite, got {v!r}")
            object.__setattr__(self, name, tuple(float(v) for v in values))
        com = tuple(tuple(c) for c in self.com)
        if len(com) != 6 or any(len(c) != 3 for c in com):
            raise ValueError(f"model.com must be 6 points of 3 coordinates, got {[list(c) for c in com]}")
        for i, c in enumerate(com):
            if not all(np.isfinite(float(v)) for v in c):
                raise ValueError(f"model.com[{i}] must be finite, got {list(c)}")
        object.__setattr__(self, "com", tuple(tuple(float(v) for v in c) for c in com))
        require_positive("model.J_m", float(self.J_m))
        require_positive("model.K", float(self.K))
        require_positive("model.C", float(self.C), allow_zero=True)
        require_positive("model.g", float(self.g), allow_zero=True)
        # constant arrays used by the vectorised kinematics
        m = np.array(self.masses)
        r = np.array(self.radius)
        L = np.array(self.length)
        i_axis = 0.5 * m * r**2
        i_perp = m * (3.0 * r**2 + L**2) / 12.0
        inertia = np.zeros((6, 3))
        for i in range(6):
            ax = 0 if i in (1, 2) else 2  # cylinder along x_i (upper arm, forearm) or z_i
            inertia[i] = i_perp[i]
            inertia[i, ax] = i_axis[i]
        object.__setattr__(self, "_inertia", inertia)
        object.__setattr__(self, "_com", np.array(self.com))
        object.__setattr__(self, "_m", m)
        object.__setattr__(self, "_mass_blocks", m[:, None, None] * np.eye(3))  # m_i 1 of the spatial inertias
        # the DH transform A_i(q) = cos(q) _dh_cos[i] + sin(q) _dh_sin[i] + _dh_const[i], entries
        # [[c, -s ca, s sa, a c], [s, c ca, -c sa, a s], [0, sa, ca, d], [0, 0, 0, 1]]
        ca, sa = np.cos(np.array(self.alpha)), np.sin(np.array(self.alpha))
        a, d = np.array(self.a), np.array(self.d)
        dh_cos, dh_sin, dh_const = np.zeros((6, 4, 4)), np.zeros((6, 4, 4)), np.zeros((6, 4, 4))
        dh_cos[:, 0, 0], dh_cos[:, 0, 3], dh_cos[:, 1, 1], dh_cos[:, 1, 2] = 1.0, a, ca, -sa
        dh_sin[:, 0, 1], dh_sin[:, 0, 2], dh_sin[:, 1, 0], dh_sin[:, 1, 3] = -ca, sa, 1.0, a
        dh_const[:, 2, 1], dh_const[:, 2, 2], dh_const[:, 2, 3], dh_const[:, 3, 3] = sa, ca, d, 1.0
        object.__setattr__(self, "_dh_cos", dh_cos)
        object.__setattr__(self, "_dh_sin", dh_sin)
        object.__setattr__(self, "_dh_const", dh_const)
        # per link, the constants of the float route: (d, a, cos alpha, sin alpha, m, centre of mass in the
        # DH frame, principal inertias about it along x_i, y_i, z_i)
        object.__setattr__(self, "_float_links", tuple(
            (self.d[i], self.a[i], float(ca[i]), float(sa[i]), self.masses[i], *self.com[i],
             *(float(v) for v in inertia[i])) for i in range(6)))

    # --- kinematics (batched, real or complex) ------------------------------------------------
    def _frames(self, qs: np.ndarray) -> np.ndarray:
        """Base-frame transforms T_0i, i = 1..6, for a batch of link angles: shape (B, 6, 4, 4)."""
        ct, st = np.cos(qs)[..., None, None], np.sin(qs)[..., None, None]
        A = ct * self._dh_cos + st * self._dh_sin + self._dh_const  # Rz(q) Tz(d) Tx(a) Rx(alpha)
        T = np.empty_like(A)
        T[:, 0] = A[:, 0]
        for i in range(1, 6):
            T[:, i] = T[:, i - 1] @ A[:, i]
        return T

    def _jacobians(self, qs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(T, p_c, Jv, Jw) for a batch: centre-of-mass positions (B, 6, 3) and the centre-of-mass
        Jacobians Jv[b, i, j] = z_{j-1} x (p_ci - o_{j-1}), Jw[b, i, j] = z_{j-1} (j <= i), (B, 6, 6, 3)."""
        T = self._frames(qs)
        B = qs.shape[0]
        R, o = T[..., :3, :3], T[..., :3, 3]
        z_prev = np.zeros((B, 6, 3), dtype=qs.dtype)
        o_prev = np.zeros((B, 6, 3), dtype=qs.dtype)
        z_prev[:, 0, 2] = 1.0
        z_prev[:, 1:] = R[:, :5, :, 2]
        o_prev[:, 1:] = o[:, :5]
        p_c = o + np.einsum("bixy,iy->bix", R, self._com)
        arm = p_c[:, :, None, :] - o_prev[:, None, :, :]
        zz = np.broadcast_to(z_prev[:, None, :, :], arm.shape)
        Jv = np.cross(zz, arm) * _LOWER[None, :, :, None]
        Jw = zz * _LOWER[None, :, :, None]
        return T, p_c, Jv, Jw

    def _link_mass_matrix(self, qs: np.ndarray) -> np.ndarray:
        """Link part of M for a batch of link angles (B, 6) -> (B, 6, 6); complex-safe."""
        T, _, Jv, Jw = self._jacobians(qs)
        R = T[..., :3, :3]
        Ib = np.einsum("bixy,iy,bizy->bixz", R, self._inertia, R)
        Mv = np.einsum("i,bijx,bikx->bjk", self._m, Jv, Jv)
        Mw = np.einsum("bijx,bixy,biky->bjk", Jw, Ib, Jw)
        return Mv + Mw

    # --- dynamics by spatial recursions (real, one configuration) -----------------------------
    def link_kinematics(self, q: np.ndarray) -> LinkKinematics:
        """Frames, joint axes and spatial link inertias at q (6 or 7 entries).

        Link i's spatial inertia at the base origin, with centre of mass c and base-frame inertia tensor
        I_c about it: ``[[I_c + m [c]^T [c], m [c]], [m [c]^T, m 1]]`` (Featherstone 2008, ch. 2).
        """
        T = self._frames(self._links(q)[None, :])[0]
        R, o = T[:, :3, :3], T[:, :3, 3]
        z = np.empty((6, 3))
        z[0] = (0.0, 0.0, 1.0)
        z[1:] = R[:5, :, 2]
        axes = np.zeros((6, 6))
        axes[:, :3] = z
        axes[1:, 3:] = np.einsum("ijk,nj,nk->ni", _EPS, o[:5], z[1:])  # o_{i-1} x z_{i-1}
        c = o + (R @ self._com[:, :, None])[:, :, 0]
        cx = (c @ _SKEW).reshape(6, 3, 3)  # [c]
        mcx = self._m[:, None, None] * cx
        inertia = np.empty((6, 6, 6))
        inertia[:, :3, :3] = (R * self._inertia[:, None, :]) @ R.transpose(0, 2, 1) - mcx @ cx
        inertia[:, :3, 3:] = mcx
        inertia[:, 3:, :3] = -mcx
        inertia[:, 3:, 3:] = self._mass_blocks
        return LinkKinematics(R, o, axes, inertia)

    @staticmethod
    def link_motion(kin: LinkKinematics, qd: np.ndarray, a_0: np.ndarray) -> LinkMotion:
        """Forward recursion of the RNEA in base coordinates at ``q'' = 0`` (Featherstone 2008, sec. 5.3, the
        form in base coordinates): ``V_i = V_{i-1} + s_i q_i'``, ``A_i = A_{i-1} + V_i x s_i q_i'``
        (``s_i' = V_i x s_i``: the axis is fixed in link i), ``V_0 = 0``, ``A_0 = a_0`` (``[0; g e_z]`` puts
        gravity in, as a base accelerating upwards). Each recursion is a cumulative sum over the chain.
        """
        sq = kin.axes * qd[:6, None]
        V = np.cumsum(sq, axis=0)
        A = a_0 + np.cumsum(np.einsum("ijk,nj,nk->ni", _X_M, V, sq), axis=0)
        return LinkMotion(V, A)

    def _rnea(self, kin: LinkKinematics, qd: np.ndarray) -> np.ndarray:
        """Bias torques C_L(q, q') q_L' + g(q) of the links: the RNEA (Featherstone 2008, sec. 5.3), q'' = 0.

        Backward recursion as a reverse sum: link i needs the spatial force ``F_i = I_i A_i + V_i x* I_i V_i``
        (the Newton-Euler equation in spatial form, Featherstone 2008, ch. 2); joint i carries its
        subtree: ``tau_i = s_i . sum_{j >= i} F_j``.
        """
        a_0 = np.array([0.0, 0.0, 0.0, 0.0, 0.0, self.g])
        mo = self.link_motion(kin, qd, a_0)
        IV = (kin.inertia @ mo.V[:, :, None])[:, :, 0]
        F = (kin.inertia @ mo.A[:, :, None])[:, :, 0] + np.einsum("ijk,nj,nk->ni", _X_F, mo.V, IV)
        return np.einsum("ix,ix->i", kin.axes, _reverse_cumsum(F))

    @staticmethod
    def _crba(kin: LinkKinematics) -> np.ndarray:
        """Link part of M by the composite-rigid-body algorithm (Featherstone 2008, sec. 6.2): the composite
        inertia of the subtree of link k, ``I^c_k = sum_{i >= k} I_i``, gives ``M_jk = s_j^T I^c_k s_k`` for
        ``j <= k`` (M symmetric)."""
        F = (_reverse_cumsum(kin.inertia) @ kin.axes[:, :, None])[:, :, 0]
        P = kin.axes @ F.T  # P[j, k] = s_j . (I^c_k s_k), M[j, k] for j <= k
        return np.where(_UPPER, P, P.T)

    def link_bias_torques(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """C_L(q, q') q_L' + g(q) (6,) [N m]: the RNEA at q'' = 0 (only the link angles and rates enter)."""
        return self._rnea(self.link_kinematics(q), np.asarray(qd, float))

    def body_jacobian_rate(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """J_b'(q, q') q' (6,) for the body Jacobian J_b = blockdiag(R_06^T, R_06^T) J (twists [v; omega]).

        Frame 6's spatial velocity ``[w; v_0]`` and acceleration ``[w'; a_0]`` at ``q'' = 0`` (``link_motion``
        without gravity) give its origin p: ``p' = v_0 + w x p``, ``p'' = a_0 + w' x p + w x p'``
        (spatial to classical acceleration, Featherstone 2008, ch. 2). ``V_b = [R^T p'; R^T w]`` with
        ``R' = [w] R`` gives ``V_b' = [R^T p'' - w_b x v_b; R^T w']`` (w_b, v_b the parts of V_b), which at
        ``q'' = 0`` is ``J_b' q'``.
        """
        kin = self.link_kinematics(q)
        mo = self.link_motion(kin, np.asarray(qd, float), np.zeros(6))
        p = kin.o[5]
        w, w_dot = mo.V[5, :3], mo.A[5, :3]
        p_dot = mo.V[5, 3:] + _cross3(w, p)
        p_ddot = mo.A[5, 3:] + _cross3(w_dot, p) + _cross3(w, p_dot)
        Rt = kin.R[5].T
        v_b, w_b = Rt @ p_dot, Rt @ w
        return np.concatenate([Rt @ p_ddot - _cross3(w_b, v_b), Rt @ w_dot])

    # --- dynamics on Python floats (the route of the simulation) --------------------------------------
    def link_dynamics_floats(self, q: Sequence[float], qd: Sequence[float]
                             ) -> tuple[list[list[float]], list[float]]:
        """(M_L(q), C_L(q, q') q_L' + g(q)): the link part of M (6 x 6 rows) and the bias torques (6) on
        Python floats, for the link angles and rates q[:6], qd[:6] (the float route of ``accelerations``).

        The same algorithms as ``_crba`` and ``_rnea``, written per link in classical base-frame vectors:

        * frames: ``T_0i = T_0,i-1 Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`` column by column,
          ``x_i = c x + s y``, ``y' = c y - s x``, ``o_i = o_{i-1} + d_i z + a_i x_i``,
          ``y_i = ca y' + sa z``, ``z_i = ca z - sa y'`` (x, y, z the columns of R_0,i-1);
        * Newton-Euler at ``q'' = 0`` (Featherstone 2008, sec. 5.3, with classical accelerations; gravity
          as the base accelerating up, ``a_0 = g e_z``): ``w_i = w_{i-1} + e_i q_i'``,
          ``w_i' = w_{i-1}' + w_{i-1} x e_i q_i'``, ``a_i = a_{i-1} + w_i' x r + w_i x (w_i x r)`` for the
          origins (``r = o_i - o_{i-1}``) and likewise for the centre of mass ``c_i`` from ``o_i``; link force
          ``f_i = m_i a_ci`` and moment ``n_i = I_i w_i' + w_i x I_i w_i`` (``I_i = R_i diag(I) R_i^T``,
          about ``c_i``); joint j carries ``tau_j = s_j . sum_{i >= j} [n_i + c_i x f_i; f_i]`` with the
          joint's motion ``s_j = [e_j; p_j x e_j]`` (axis ``e_j = z_{j-1}`` through ``p_j = o_{j-1}``);
        * composite rigid bodies (Featherstone 2008, sec. 6.2): the subtree of link k (mass ``m^c``, first
          moment ``h^c = sum m_i c_i``, inertia ``I^c_O = sum I_i + m_i (|c_i|^2 1 - c_i c_i^T)`` about the
          base origin) turning at unit rate about joint k has the momentum
          ``[I^c_O e_k + h^c x v_k; m^c v_k + e_k x h^c]``, ``v_k = p_k x e_k``, and
          ``M_jk = s_j . momentum_k`` for ``j <= k``.

        Agrees with the array route to rounding (tested), not to the bit (other summation orders).
        """
        x0, x1, x2, y0, y1, y2, z0, z1, z2 = 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0  # R_0,i-1
        o0 = o1 = o2 = 0.0  # o_{i-1}
        w0 = w1 = w2 = b0 = b1 = b2 = 0.0  # angular velocity and acceleration of link i-1
        a0, a1, a2 = 0.0, 0.0, self.g  # acceleration of o_{i-1}
        motions = []  # s_j = (e_j, v_j = p_j x e_j)
        bodies = []  # per link: its inertia about the base origin (m, m c, I_O) and its force [n + c x f; f]
        for (d, a, ca, sa, m, px, py, pz, ix, iy, iz), qi, qdi in zip(self._float_links, q, qd):
            e0, e1, e2 = z0, z1, z2
            motions.append((e0, e1, e2, o1 * e2 - o2 * e1, o2 * e0 - o0 * e2, o0 * e1 - o1 * e0))
            c, s = math.cos(qi), math.sin(qi)
            x0, x1, x2, y0, y1, y2 = c * x0 + s * y0, c * x1 + s * y1, c * x2 + s * y2, \
                c * y0 - s * x0, c * y1 - s * x1, c * y2 - s * x2
            r0, r1, r2 = d * z0 + a * x0, d * z1 + a * x1, d * z2 + a * x2  # o_i - o_{i-1}
            o0, o1, o2 = o0 + r0, o1 + r1, o2 + r2
            y0, y1, y2, z0, z1, z2 = ca * y0 + sa * z0, ca * y1 + sa * z1, ca * y2 + sa * z2, \
                ca * z0 - sa * y0, ca * z1 - sa * y1, ca * z2 - sa * y2
            # velocities and accelerations (q'' = 0)
            u0, u1, u2 = e0 * qdi, e1 * qdi, e2 * qdi
            b0, b1, b2 = b0 + w1 * u2 - w2 * u1, b1 + w2 * u0 - w0 * u2, b2 + w0 * u1 - w1 * u0
            w0, w1, w2 = w0 + u0, w1 + u1, w2 + u2
            t0, t1, t2 = w1 * r2 - w2 * r1, w2 * r0 - w0 * r2, w0 * r1 - w1 * r0
            a0 += b1 * r2 - b2 * r1 + w1 * t2 - w2 * t1
            a1 += b2 * r0 - b0 * r2 + w2 * t0 - w0 * t2
            a2 += b0 * r1 - b1 * r0 + w0 * t1 - w1 * t0
            r0, r1, r2 = px * x0 + py * y0 + pz * z0, px * x1 + py * y1 + pz * z1, px * x2 + py * y2 + pz * z2
            c0, c1, c2 = o0 + r0, o1 + r1, o2 + r2  # centre of mass c_i
            t0, t1, t2 = w1 * r2 - w2 * r1, w2 * r0 - w0 * r2, w0 * r1 - w1 * r0
            f0 = m * (a0 + b1 * r2 - b2 * r1 + w1 * t2 - w2 * t1)
            f1 = m * (a1 + b2 * r0 - b0 * r2 + w2 * t0 - w0 * t2)
            f2 = m * (a2 + b0 * r1 - b1 * r0 + w0 * t1 - w1 * t0)
            # I_i = ix x x^T + iy y y^T + iz z z^T about c_i, in the base frame
            X0, X1, X2, Y0, Y1, Y2, Z0, Z1, Z2 = ix * x0, ix * x1, ix * x2, iy * y0, iy * y1, iy * y2, \
                iz * z0, iz * z1, iz * z2
            I00, I01, I02 = X0 * x0 + Y0 * y0 + Z0 * z0, X0 * x1 + Y0 * y1 + Z0 * z1, X0 * x2 + Y0 * y2 + Z0 * z2
            I11, I12, I22 = X1 * x1 + Y1 * y1 + Z1 * z1, X1 * x2 + Y1 * y2 + Z1 * z2, X2 * x2 + Y2 * y2 + Z2 * z2
            h0, h1, h2 = I00 * w0 + I01 * w1 + I02 * w2, I01 * w0 + I11 * w1 + I12 * w2, \
                I02 * w0 + I12 * w1 + I22 * w2
            n0 = I00 * b0 + I01 * b1 + I02 * b2 + w1 * h2 - w2 * h1 + c1 * f2 - c2 * f1
            n1 = I01 * b0 + I11 * b1 + I12 * b2 + w2 * h0 - w0 * h2 + c2 * f0 - c0 * f2
            n2 = I02 * b0 + I12 * b1 + I22 * b2 + w0 * h1 - w1 * h0 + c0 * f1 - c1 * f0
            mc0, mc1, mc2 = m * c0, m * c1, m * c2
            bodies.append((m, mc0, mc1, mc2, I00 + mc1 * c1 + mc2 * c2, I01 - mc0 * c1, I02 - mc0 * c2,
                           I11 + mc0 * c0 + mc2 * c2, I12 - mc1 * c2, I22 + mc0 * c0 + mc1 * c1,
                           n0, n1, n2, f0, f1, f2))
        # backward: subtree sums, the bias torques and the composite momenta
        M = [[0.0] * 6 for _ in range(6)]
        bias = [0.0] * 6
        m_c = h0 = h1 = h2 = J00 = J01 = J02 = J11 = J12 = J22 = N0 = N1 = N2 = F0 = F1 = F2 = 0.0
        for k in range(5, -1, -1):
            m, mc0, mc1, mc2, I00, I01, I02, I11, I12, I22, n0, n1, n2, f0, f1, f2 = bodies[k]
            m_c += m
            h0, h1, h2 = h0 + mc0, h1 + mc1, h2 + mc2
            J00, J01, J02, J11, J12, J22 = J00 + I00, J01 + I01, J02 + I02, J11 + I11, J12 + I12, J22 + I22
            N0, N1, N2, F0, F1, F2 = N0 + n0, N1 + n1, N2 + n2, F0 + f0, F1 + f1, F2 + f2
            e0, e1, e2, v0, v1, v2 = motions[k]
            bias[k] = e0 * N0 + e1 * N1 + e2 * N2 + v0 * F0 + v1 * F1 + v2 * F2
            p0 = J00 * e0 + J01 * e1 + J02 * e2 + h1 * v2 - h2 * v1
            p1 = J01 * e0 + J11 * e1 + J12 * e2 + h2 * v0 - h0 * v2
            p2 = J02 * e0 + J12 * e1 + J22 * e2 + h0 * v1 - h1 * v0
            l0, l1, l2 = m_c * v0 + e1 * h2 - e2 * h1, m_c * v1 + e2 * h0 - e0 * h2, m_c * v2 + e0 * h1 - e1 * h0
            for j in range(k + 1):
                s0, s1, s2, s3, s4, s5 = motions[j]
                M[j][k] = M[k][j] = s0 * p0 + s1 * p1 + s2 * p2 + s3 * l0 + s4 * l1 + s5 * l2
        return M, bias

    def accelerations_floats(self, q: list[float], qd: list[float], u: list[float]) -> list[float]:
        """q'' = M^-1 (H u - C q' - forces) on Python floats (``FloatDynamics``): the link part by
        ``link_dynamics_floats`` and a Cholesky solve, the motor by its own row."""
        M, bias = self.link_dynamics_floats(q, qd)
        tau = self.K * (q[6] - q[0]) + self.C * (qd[6] - qd[0])
        rhs = [-bias[0] + tau, u[1] - bias[1], u[2] - bias[2], u[3] - bias[3], u[4] - bias[4], u[5] - bias[5]]
        qdd = solve_spd(M, rhs)
        qdd.append((u[0] - tau) / self.J_m)
        return qdd

    @staticmethod
    def _links(q: np.ndarray) -> np.ndarray:
        q = np.asarray(q, dtype=float)
        if q.shape not in ((6,), (7,)):
            raise ValueError(f"q must have 6 link angles (or 7 coordinates), got shape {q.shape}")
        return q[:6]

    def forward_kinematics(self, q: np.ndarray) -> list[np.ndarray]:
        """Base-frame transforms [T_01, ..., T_06] (4 x 4 each) of the DH link frames."""
        T = self._frames(self._links(q)[None, :])[0]
        return [T[i].copy() for i in range(6)]

    def com_positions(self, q: np.ndarray) -> np.ndarray:
        """Centres of mass of the six links in the base frame, shape (6, 3) [m]."""
        return self._jacobians(self._links(q)[None, :])[1][0]

    def jacobian(self, q: np.ndarray) -> np.ndarray:
        """Geometric Jacobian (6 x 6) of the DH frame 6 origin: [v; omega] = J [q1' .. q6']."""
        T = self._frames(self._links(q)[None, :])[0]
        z = np.vstack([[0.0, 0.0, 1.0], T[:5, :3, 2]])
        o = np.vstack([[0.0, 0.0, 0.0], T[:5, :3, 3]])
        return np.vstack([np.cross(z, T[5, :3, 3] - o).T, z.T])

    def output(self, q: np.ndarray) -> np.ndarray:
        """End-effector position (DH frame 6 origin) [x, y, z] in the base frame [m]."""
        return self._frames(self._links(q)[None, :])[0, 5, :3, 3].copy()

    # --- the model contract ---------------------------------------------------------------------
    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """M(q) = blockdiag(link inertia matrix (6 x 6, CRBA), J_m) (7 x 7) [kg m^2]."""
        M = np.zeros((7, 7))
        M[:6, :6] = self._crba(self.link_kinematics(q))
        M[6, 6] = self.J_m
        return M

    def mass_matrix_derivatives(self, q: np.ndarray) -> np.ndarray:
        """dM/dq_k (7, 7, 7) by complex-step differentiation (exact to round-off); dM/dtheta1 = 0."""
        links = self._links(q)
        qs = np.tile(links.astype(complex), (6, 1)) + 1j * _STEP * np.eye(6)
        dM = np.zeros((7, 7, 7))
        dM[:6, :6, :6] = self._link_mass_matrix(qs).imag / _STEP
        return dM

    def gravity_potential(self, q: np.ndarray) -> float:
        """Potential energy of the links in gravity, g sum_i m_i z_ci [J]."""
        return float(self.g * self._m @ self.com_positions(q)[:, 2])

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """Gravity torques g(q) = sum_i m_i g Jv_i^T e_z (6 entries) [N m], by the RNEA at rest."""
        return self._rnea(self.link_kinematics(q), np.zeros(6))

    def transmission_torque(self, q: np.ndarray, qd: np.ndarray) -> float:
        """Torque of the joint-1 spring-damper on the link, K (theta1 - q1) + C (theta1' - q1') [N m]."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        return float(self.K * (q[6] - q[0]) + self.C * (qd[6] - qd[0]))

    def forces(self, q: np.ndarray, qd: np.ndarray) -> np.ndarray:
        """Everything but the inputs: [g(q) - tau e1, tau] with tau = transmission_torque [N m]."""
        tau = self.transmission_torque(q, qd)
        f = np.zeros(7)
        f[:6] = self.gravity(q)
        f[0] -= tau
        f[6] = tau
        return f

    def accelerations(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics q'' = M^-1 (H u - C q' - forces) on the float route (``accelerations_floats``;
        ``accelerations_arrays`` is its check)."""
        q, qd, u = np.asarray(q, dtype=float), np.asarray(qd, dtype=float), np.asarray(u, dtype=float)
        if q.shape != (7,) or qd.shape != (7,) or u.shape != (6,):
            raise ValueError(f"q, qd, u must have 7, 7, 6 entries, got shapes {q.shape}, {qd.shape}, {u.shape}")
        return np.array(self.accelerations_floats(q.tolist(), qd.tolist(), u.tolist()))

    def accelerations_arrays(self, q: np.ndarray, qd: np.ndarray, u: np.ndarray) -> np.ndarray:
        """Forward dynamics by the array route, the check of ``accelerations``: M by the CRBA and C q' + g by
        the RNEA (``_crba``, ``_rnea``) on one evaluation of the kinematics, and LAPACK's solve."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        kin = self.link_kinematics(q)
        tau = self.transmission_torque(q, qd)
        rhs = _H @ np.asarray(u, dtype=float)
        rhs[:6] -= self._rnea(kin, qd)
        rhs[0] += tau
        qdd = np.empty(7)
        qdd[:6] = np.linalg.solve(self._crba(kin), rhs[:6])
        qdd[6] = (rhs[6] - tau) / self.J_m
        return qdd

    def input_matrix(self, q: np.ndarray) -> np.ndarray:
        """H (7 x 6): u[0] on theta1 (motor 1), u[i] on q_{i+1} for i = 1..5."""
        return _H.copy()

    def potential_energy(self, q: np.ndarray) -> float:
        """Gravity plus spring energy V_g(q) + 1/2 K (q1 - theta1)^2 [J]."""
        q = np.asarray(q, dtype=float)
        return self.gravity_potential(q) + 0.5 * self.K * float((q[0] - q[6]) ** 2)

    def energy(self, q: np.ndarray, qd: np.ndarray) -> float:
        """Total mechanical energy T + V [J]; dE/dt = q'^T H u - C (q1' - theta1')^2."""
        return self.kinetic_energy(q, qd) + self.potential_energy(q)

    def spring_matrices(self) -> tuple[np.ndarray, np.ndarray]:
        """(K_s, C_s) (7 x 7): the joint-1 spring-damper part of ``forces``, ``K_s q + C_s q'``."""
        a = np.zeros(7)
        a[0], a[6] = 1.0, -1.0
        return self.K * np.outer(a, a), self.C * np.outer(a, a)

    def constraint_matrix(self, q: np.ndarray) -> np.ndarray:
        """A(q) (7 x 1): orthonormal basis of the complement of the rigid motions (penafernandez_dcsv,
        item ii).

        A rigid arm moves with ``q' = S(q) q_L'``, ``S = [I_6; e_1^T]`` (the motor turns with link 1), so
        ``A^T(q) S(q) = 0`` with ``A = (e_1 - e_7) / sqrt(2)``: ``A^T q' = (q1' - theta1') / sqrt(2)``
        is the violation of the kinematic constraint, zero for the rigid arm.
        """
        A = np.zeros((7, 1))
        A[0, 0], A[6, 0] = 1.0 / math.sqrt(2.0), -1.0 / math.sqrt(2.0)
        return A

    def constraint_violation(self, q: np.ndarray, qd: np.ndarray) -> float:
        """||A^T(q) q'||_inf = |q1' - theta1'| / sqrt(2) [rad/s] (fig. 6 of penafernandez_dcsv; written
        out so that a rigid motion gives exactly 0)."""
        qd = np.asarray(qd, dtype=float)
        return abs(float(qd[0] - qd[6])) / math.sqrt(2.0)

    def signals(self, q: np.ndarray, qd: np.ndarray) -> dict[str, float]:
        """Named quantities worth logging: joint-1 deflection and transmission torque, end-effector velocity."""
        q = np.asarray(q, dtype=float)
        qd = np.asarray(qd, dtype=float)
        v = self.jacobian(q)[:3] @ qd[:6]
        return {"deflection1": float(q[6] - q[0]), "tau1": self.transmission_torque(q, qd),
                "x_dot": float(v[0]), "y_dot": float(v[1]), "z_dot": float(v[2])}


__all__ = ["LinkKinematics", "LinkMotion", "UR5Flexible"]
