"""Tests for repro.models.planar2_flexible_joint: Spong's flexible-joint 2-link arm (fat2010, sec. 3)."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose
from omegaconf import OmegaConf
from scipy.integrate import solve_ivp
from scipy.optimize import fsolve

from repro.models.planar2_flexible_joint import Planar2FlexibleJoint

CONF = Path(__file__).resolve().parents[2] / "conf" / "model" / "planar2_flexible_joint.yaml"
Q0_LINKS = np.array([-0.184, 1.94])  # [rad] initial link (and motor) angles of sec. 3


@pytest.fixture(scope="module")
def model() -> Planar2FlexibleJoint:
    """The arm of fat2010, sec. 3."""
    return Planar2FlexibleJoint()


def random_state(rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """A configuration with joint deflections of up to 0.1 rad and velocities of a few rad/s."""
    links = rng.uniform(-np.pi, np.pi, size=2)
    q = np.concatenate([links, links + rng.uniform(-0.1, 0.1, size=2)])
    return q, rng.uniform(-3.0, 3.0, size=4)


def test_link_mass_matrix_closed_form(model: Planar2FlexibleJoint) -> None:
    """D(q) is the textbook closed form, and M = blockdiag(D, J)."""
    m1, m2, l1, lc1, lc2, I1, I2 = 0.5, 0.5, 0.75, 0.375, 0.375, 0.09375, 0.046975
    for q2 in np.linspace(-4.0, 4.0, 17):
        c2 = np.cos(q2)
        d11 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * c2) + I1 + I2
        d12 = m2 * (lc2**2 + l1 * lc2 * c2) + I2
        d22 = m2 * lc2**2 + I2
        D = np.array([[d11, d12], [d12, d22]])
        assert_allclose(model.link_mass_matrix(q2), D, rtol=1e-14)
        M = model.mass_matrix(np.array([0.3, q2, -1.0, 2.0]))
        assert_allclose(M[:2, :2], D, rtol=1e-14)
        assert_allclose(M[2:, 2:], np.diag([0.02, 0.01]), rtol=0, atol=0)
        assert_allclose(M[:2, 2:], 0.0, atol=0)


def test_brief_checks_d22_and_d11_range(model: Planar2FlexibleJoint) -> None:
    """True D22 = m2 lc2^2 + I2 = 0.1172 kg m^2; D11 over q2 in [0, 2 pi] spans about [0.28, 0.84]."""
    D22 = model.link_mass_matrix(0.0)[1, 1]
    assert D22 == pytest.approx(0.1172, rel=1e-3)
    assert D22 == pytest.approx(0.1172875, rel=1e-12)
    d11 = np.array([model.link_mass_matrix(q2)[0, 0] for q2 in np.linspace(0.0, 2 * np.pi, 2001)])
    # min at q2 = pi: 0.5626 - 0.28125 = 0.28135; max at q2 = 0: 0.5626 + 0.28125 = 0.84385
    assert d11.min() == pytest.approx(0.28135, rel=1e-9)
    assert d11.max() == pytest.approx(0.84385, rel=1e-9)
    assert d11.min() == pytest.approx(0.28, abs=0.005)
    assert d11.max() == pytest.approx(0.84, abs=0.005)


def test_mass_matrix_symmetric_positive_definite(model: Planar2FlexibleJoint) -> None:
    """M(q) is symmetric and positive definite everywhere."""
    for q2 in np.linspace(0.0, 2 * np.pi, 73):
        M = model.mass_matrix(np.array([0.0, q2, 0.0, 0.0]))
        assert_allclose(M, M.T, rtol=0, atol=0)
        assert np.linalg.eigvalsh(M).min() > 1e-3


def test_mass_matrix_derivatives_match_finite_differences(model: Planar2FlexibleJoint) -> None:
    """dM/dq_k equals central differences of mass_matrix."""
    rng = np.random.default_rng(2)
    h = 1e-5
    for _ in range(10):
        q, _ = random_state(rng)
        dM = model.mass_matrix_derivatives(q)
        assert dM.shape == (4, 4, 4)
        for k in range(4):
            e = np.zeros(4)
            e[k] = h
            fd = (model.mass_matrix(q + e) - model.mass_matrix(q - e)) / (2 * h)
            assert_allclose(dM[k], fd, rtol=0, atol=1e-10)


def test_mdot_minus_2c_skew_and_link_coriolis(model: Planar2FlexibleJoint) -> None:
    """d/dt M - 2 C is skew-symmetric, and C's link block is link_coriolis (zeros elsewhere)."""
    rng = np.random.default_rng(3)
    for _ in range(20):
        q, qd = random_state(rng)
        C = model.coriolis_matrix(q, qd)
        Mdot = np.einsum("kij,k->ij", model.mass_matrix_derivatives(q), qd)
        S = Mdot - 2 * C
        assert_allclose(S, -S.T, rtol=0, atol=1e-14)
        assert_allclose(C[:2, :2], model.link_coriolis(q, qd), rtol=0, atol=1e-14)
        assert_allclose(C[2:, :], 0.0, atol=0)
        assert_allclose(C[:, 2:], 0.0, atol=0)
        S2 = Mdot[:2, :2] - 2 * model.link_coriolis(q[:2], qd[:2])
        assert_allclose(S2, -S2.T, rtol=0, atol=1e-14)


def test_gravity_is_gradient_of_potential(model: Planar2FlexibleJoint) -> None:
    """g(q) = dV_g/dq (central differences), and forces(q, 0) is the gradient of the full potential
    V_g + 1/2 (theta - q)^T K (theta - q)."""
    rng = np.random.default_rng(4)
    h = 1e-6
    for _ in range(10):
        q, _ = random_state(rng)
        fd_g = np.zeros(2)
        fd_v = np.zeros(4)
        for k in range(4):
            e = np.zeros(4)
            e[k] = h
            fd_v[k] = (model.potential_energy(q + e) - model.potential_energy(q - e)) / (2 * h)
            if k < 2:
                fd_g[k] = (model.gravity_potential(q + e) - model.gravity_potential(q - e)) / (2 * h)
        assert_allclose(model.gravity(q), fd_g, rtol=0, atol=1e-7)
        assert_allclose(model.forces(q, np.zeros(4)), fd_v, rtol=0, atol=1e-7)
    # gravity along -y: the arm hanging straight down (q1 = -pi/2, q2 = 0) feels no gravity torque
    assert_allclose(model.gravity(np.array([-np.pi / 2, 0.0])), 0.0, atol=1e-15)


def test_power_balance_along_a_simulated_run(model: Planar2FlexibleJoint) -> None:
    """E(t) - E(0) = int (theta'^T u - theta'^T B theta') dt along a forced run (solve_ivp, rtol 1e-10)."""
    H = model.input_matrix(np.zeros(4))
    B = np.asarray(model.B)

    def u(t: float) -> np.ndarray:
        return np.array([2.0 * np.sin(3.0 * t) + 1.0, 0.8 * np.cos(5.0 * t)])

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        q, qd = x[:4], x[4:8]
        ut = u(t)
        qdd = model.accelerations(q, qd, ut)
        power = qd @ H @ ut - qd[2:] @ (B * qd[2:])
        return np.concatenate([qd, qdd, [power]])

    q0 = np.concatenate([Q0_LINKS, Q0_LINKS + [0.05, -0.03]])
    x0 = np.concatenate([q0, [0.5, -1.0, 0.0, 0.0], [0.0]])
    T = 1.5
    sol = solve_ivp(rhs, (0.0, T), x0, method="DOP853", rtol=1e-10, atol=1e-12, dense_output=True)
    assert sol.success
    E0 = model.energy(x0[:4], x0[4:8])
    for t in np.linspace(0.0, T, 7):
        x = sol.sol(t)
        E = model.energy(x[:4], x[4:8])
        assert E - E0 == pytest.approx(x[8], abs=1e-7 * (1.0 + abs(E0)))
    # the run did exchange energy (the check is not vacuous)
    assert abs(sol.y[8, -1]) > 0.1


def test_inverse_kinematics_round_trip(model: Planar2FlexibleJoint) -> None:
    """inverse_kinematics(output(q)) returns q on the matching elbow branch."""
    rng = np.random.default_rng(5)
    for _ in range(30):
        q1 = rng.uniform(-np.pi, np.pi)
        q2 = rng.uniform(0.05, np.pi - 0.05) * rng.choice([-1, 1])
        x, y = model.output(np.array([q1, q2, 0.0, 0.0]))
        sol = model.inverse_kinematics(x, y, elbow=int(np.sign(q2)))
        assert_allclose(np.angle(np.exp(1j * (sol - [q1, q2]))), 0.0, atol=1e-10)
        assert_allclose(model.output(np.concatenate([sol, [0.0, 0.0]])), [x, y], atol=1e-12)
    with pytest.raises(ValueError, match="out of reach"):
        model.inverse_kinematics(2.0, 0.0)
    with pytest.raises(ValueError, match="elbow"):
        model.inverse_kinematics(0.5, 0.5, elbow=0)


def test_initial_configuration_end_point(model: Planar2FlexibleJoint) -> None:
    """q(0) = [-0.184, 1.94] puts the end point at (0.6, 0.6) m (fig2): (0.59923, 0.59995) m."""
    p = model.output(np.concatenate([Q0_LINKS, Q0_LINKS]))
    assert_allclose(p, [0.6, 0.6], atol=0.01)
    assert_allclose(p, [0.599230, 0.599951], atol=1e-6)
    assert_allclose(model.inverse_kinematics(*p, elbow=1), Q0_LINKS, atol=1e-12)
    assert model.output_names == ("x", "y")
    assert model.n == 4 and model.m == 2
    assert_allclose(model.input_matrix(np.zeros(4)), [[0, 0], [0, 0], [1, 0], [0, 1]])


def test_large_stiffness_limit(model: Planar2FlexibleJoint) -> None:
    """With the motors held at theta, the static link angles approach theta as K grows, with
    deflection theta - q ~ K^-1 g(theta)."""
    theta = Q0_LINKS
    deflections = []
    for k in (1e2, 1e3, 1e4, 1e5):
        mk = dataclasses.replace(model, K=(k, k))

        def link_statics(ql: np.ndarray, mk: Planar2FlexibleJoint = mk) -> np.ndarray:
            return mk.forces(np.concatenate([ql, theta]), np.zeros(4))[:2]

        ql = fsolve(link_statics, theta, xtol=1e-13)
        assert_allclose(link_statics(ql), 0.0, atol=1e-9)
        q = np.concatenate([ql, theta])
        assert_allclose(mk.accelerations(q, np.zeros(4), mk.transmission_torque(q))[:2], 0.0, atol=1e-8)
        deflections.append(theta - ql)
        # K (theta - q) = g(q) = g(theta) + O(1/K): relative error ~ 26/K in the small second entry
        assert_allclose(k * (theta - ql), model.gravity(theta), rtol=30.0 / k)
    norms = np.linalg.norm(deflections, axis=1)
    assert np.all(np.diff(norms) < 0)
    assert_allclose(norms[:-1] / norms[1:], 10.0, rtol=0.05)


@pytest.mark.parametrize(
    ("key", "value"),
    [("m1", 0.0), ("l2", -0.75), ("I1", float("nan")), ("lc2", -0.1), ("g", -9.81), ("J", (0.02, 0.0)),
     ("K", (100.0, -1.0)), ("B", (-5.0, 4.0)), ("J", (0.02,))],
)
def test_bad_parameters_name_the_key(key: str, value: object) -> None:
    """A meaningless parameter is refused with its config key."""
    with pytest.raises(ValueError, match=rf"model\.{key}"):
        Planar2FlexibleJoint(**{key: value})


def test_zero_damping_and_gravity_allowed_and_tuples_normalised() -> None:
    """B = 0 and g = 0 are physical (undamped motors, horizontal plane); lists become float tuples."""
    mdl = Planar2FlexibleJoint(B=[0, 0], g=0.0, K=[50, 60])  # type: ignore[arg-type]
    assert mdl.B == (0.0, 0.0) and mdl.K == (50.0, 60.0)
    assert_allclose(mdl.gravity(np.array([0.3, 0.2])), 0.0)


def test_config_matches_the_dataclass() -> None:
    """conf/model/planar2_flexible_joint.yaml sets every init field to its default and builds the model."""
    cfg = OmegaConf.to_container(OmegaConf.load(CONF), resolve=True)
    assert isinstance(cfg, dict)
    cfg.pop("defaults")
    assert cfg.pop("_target_") == "repro.models.planar2_flexible_joint.Planar2FlexibleJoint"
    init_fields = {f.name for f in dataclasses.fields(Planar2FlexibleJoint) if f.init}
    assert set(cfg) == init_fields
    assert Planar2FlexibleJoint(**cfg) == Planar2FlexibleJoint()


def test_link_dynamics_rates_match_central_differences(model: Planar2FlexibleJoint) -> None:
    """D', C', g' of ``link_dynamics_rates`` against central differences along q(t) = q + t q' + t^2/2 q''."""
    rng = np.random.default_rng(11)
    q, qd, qdd = rng.uniform(-np.pi, np.pi, 2), rng.uniform(-3, 3, 2), rng.uniform(-5, 5, 2)
    h = 1e-6

    def at(t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        qt, qdt = q + t * qd + 0.5 * t * t * qdd, qd + t * qdd
        return model.link_mass_matrix(qt[1]), model.link_coriolis(qt, qdt), model.gravity(qt)

    rates = model.link_dynamics_rates(q, qd, qdd)
    for k in range(3):
        assert_allclose(rates[k], (at(h)[k] - at(-h)[k]) / (2 * h), rtol=1e-6, atol=1e-7)


def test_scalar_accelerations_equal_the_general_route(model: Planar2FlexibleJoint) -> None:
    """The scalar forward dynamics of (1)-(2) equal the mixin's M^-1 (H u - C q' - forces) (Christoffel C,
    4 x 4 solve) to rounding, also for other parameters and in a horizontal plane."""
    from repro.models.base import MechanicalModel

    rng = np.random.default_rng(11)
    other = dataclasses.replace(model, m2=1.3, lc2=0.2, J=(0.05, 0.03), B=(0.0, 2.0), K=(40.0, 900.0), g=0.0)
    for mdl in (model, other):
        for _ in range(200):
            q, qd = random_state(rng)
            u = rng.uniform(-20.0, 20.0, size=2)
            general = MechanicalModel.accelerations(mdl, q, qd, u)
            assert_allclose(mdl.accelerations(q, qd, u), general, rtol=1e-12, atol=1e-12 * np.max(np.abs(general)))
