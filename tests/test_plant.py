"""Plant effects (Tenbult 1993, sec. 3.2.5): noise, saturation and Coulomb friction in the loop."""

import numpy as np
import pytest

from repro.controllers.ctcrc import AdaptiveCTCRC
from repro.models.rt_robot import RTRobot
from repro.plant import PlantEffects
from repro.simulation import ClosedLoop
from repro.trajectories.sinusoid import Sinusoid


def test_defaults_are_the_bare_model():
    p = PlantEffects()
    assert not p.active
    x = np.arange(6.0)
    assert p.measured(0.3, x) is x
    np.testing.assert_array_equal(p.applied(np.array([1e9, -1e9])), [1e9, -1e9])
    np.testing.assert_array_equal(p.friction(np.array([1.0, -2.0, 0.0])), 0.0)


def test_noise_is_seeded_held_over_its_interval_and_of_the_stated_size():
    p = PlantEffects(noise_std=0.001, noise_seed=3, noise_dt=0.01)
    x = np.zeros(6)
    a, b, c = p.measured(0.011, x), p.measured(0.019, x), p.measured(0.021, x)
    np.testing.assert_array_equal(a, b)  # held over [0.01, 0.02)
    assert not np.array_equal(a, c)
    np.testing.assert_array_equal(PlantEffects(noise_std=0.001, noise_seed=3).measured(0.011, x), a)
    samples = np.array([p.measured(0.01 * k, x) for k in range(2000)])
    assert np.std(samples) == pytest.approx(0.001, rel=0.05)


def test_saturation_and_friction():
    p = PlantEffects(saturation=[10.0, 50.0], coulomb=[0.5, 0.5, 0.5])
    np.testing.assert_array_equal(p.applied(np.array([20.0, -60.0])), [10.0, -50.0])
    np.testing.assert_array_equal(p.applied(np.array([3.0, -4.0])), [3.0, -4.0])
    np.testing.assert_allclose(p.friction(np.array([1.0, -1.0, 0.0])), [0.5, -0.5, 0.0], atol=1e-12)


def test_interval_k_is_drawn_from_the_generator_seeded_with_seed_and_k_in_any_order():
    """The noise of interval k is noise_std * default_rng([noise_seed, k]).standard_normal(2n), whichever
    intervals were asked before (they are drawn in blocks), and [seed, 0] before t = 0."""
    p = PlantEffects(noise_std=0.002, noise_seed=7, noise_dt=0.01)
    x = np.zeros(6)
    for t in (2.505, 0.0, 0.031, 2.519, 2.995, 1.0, 3.011, 2.5, -0.2):
        k = max(int(np.floor(t / 0.01 + 1e-9)), 0)
        expected = 0.002 * np.random.default_rng([7, k]).standard_normal(6)
        assert p.measured(t, x).tobytes() == (x + expected).tobytes(), t


def test_the_float_effects_are_the_array_effects_to_the_bit():
    """``measured_floats`` and ``applied_floats`` (the closed loop's float route) give the floats of
    ``measured`` and ``applied`` (numpy's sum and clip): the noise at times in and across intervals, drawn
    first by either route, and the clip at and beyond the limits, at signed zeros (a limit of 0), infinities
    and NaN."""
    rng = np.random.default_rng(5)
    for first in ("arrays", "floats"):
        p = PlantEffects(noise_std=0.001, noise_seed=4, noise_dt=0.01)
        for t in (0.0, 0.004, 0.01, 0.0199, 0.02, 0.37, 0.3700000001, 12.345):
            x = rng.standard_normal(6)
            floats = p.measured_floats(t, x.tolist()) if first == "floats" else None
            arrays = p.measured(t, x)
            floats = p.measured_floats(t, x.tolist()) if floats is None else floats
            assert np.array(floats).tobytes() == arrays.tobytes()
    x = [1.0, -2.0]
    assert PlantEffects().measured_floats(0.3, x) is x
    values = [0.0, -0.0, 1.0, -1.0, 10.0, -10.0, 10.5, -10.5, 50.0, -50.0, 60.0, np.inf, -np.inf, np.nan]
    for limits in ([10.0, 50.0], [0.0, 50.0], [0.0, 0.0]):
        p = PlantEffects(saturation=limits)
        for a in values:
            for b in values:
                u = np.array([a, b])
                floats = np.array(p.applied_floats(u.tolist()))
                assert floats.tobytes() == p.applied(u).tobytes(), (limits, a, b)
    assert PlantEffects().applied_floats(x) is x


def test_friction_acts_in_the_plant_only():
    """The closed loop's accelerations lose M^-1 f_c; the controller's input is unchanged."""
    m = RTRobot()
    c = AdaptiveCTCRC(m, Sinusoid(w_s=1.0, w_e=0.5))
    bare = ClosedLoop(m, c)
    rough = ClosedLoop(m, c, PlantEffects(coulomb=[0.5, 0.5, 0.5]))
    q0, qd0 = c.desired_state(0.0)
    x = bare.initial_state(0.0, q0, qd0)
    u = bare.control(0.0, x)
    np.testing.assert_array_equal(rough.control(0.0, x), u)
    diff = bare.dynamics(0.0, x, u) - rough.dynamics(0.0, x, u)
    np.testing.assert_allclose(diff[3:6], np.linalg.solve(m.mass_matrix(q0), 0.5 * np.tanh(qd0 / 1e-3)),
                               rtol=1e-10)


@pytest.mark.parametrize("kwargs, key", [({"noise_std": -1.0}, "plant.noise_std"),
                                         ({"noise_dt": 0.0}, "plant.noise_dt"),
                                         ({"saturation": [1.0, -2.0]}, "plant.saturation"),
                                         ({"coulomb": [float("nan")]}, "plant.coulomb"),
                                         ({"friction_velocity": 0.0}, "plant.friction_velocity")])
def test_bad_values_name_the_key(kwargs, key):
    with pytest.raises(ValueError, match=key):
        PlantEffects(**kwargs)


def test_sizes_are_checked_against_the_model():
    with pytest.raises(ValueError, match="plant.saturation needs 2"):
        PlantEffects(saturation=[1.0, 2.0, 3.0]).check_sizes(3, 2)
    with pytest.raises(ValueError, match="plant.coulomb needs 3"):
        PlantEffects(coulomb=[1.0]).check_sizes(3, 2)


def _noisy_saturated_run(seed):
    from repro.integrators.fixed_step import RK4
    m = RTRobot()
    c = AdaptiveCTCRC(m, Sinusoid(w_s=1.0, w_e=0.5), Lambda=(20.0, 20.0), Gamma=(1.0, 1.0, 1.0, 1.0))
    # limits below the 30 N m this start from p^(0) = 0 asks, so that the saturation acts (fig. 16: 10, 50)
    plant = PlantEffects(noise_std=0.001, noise_seed=seed, noise_dt=0.01, saturation=[10.0, 20.0])
    loop = ClosedLoop(m, c, plant)
    q0, qd0 = c.desired_state(0.0)
    return RK4(dt=0.01).integrate(loop, loop.initial_state(0.0, q0, qd0), 0.0, 3.0)


def test_closed_loop_with_noise_and_saturation_together_is_bounded_and_deterministic():
    """Both fig. 16 effects in one loop (sampled at 10 ms, input held): the applied input stays within
    the limits and reaches them, the run stays bounded, one seed gives one run and another seed another."""
    a, b, other = _noisy_saturated_run(1), _noisy_saturated_run(1), _noisy_saturated_run(2)
    assert a.status == "ok" and a.t_end == pytest.approx(3.0)
    np.testing.assert_array_equal(a.x, b.x)
    assert not np.array_equal(a.x, other.x)
    assert np.all(np.abs(a.u) <= np.array([10.0, 20.0]) + 1e-12)
    assert np.mean(np.abs(a.u[:, 1]) == 20.0) > 0.01  # the motor torque sits on its limit at times
    traj = Sinusoid(w_s=1.0, w_e=0.5)
    q_d = np.array([traj.joint(t, 0)[0] for t in a.t])
    assert np.all(np.isfinite(a.x)) and np.max(np.abs(a.x[:, :2] - q_d)) < 0.1  # link errors bounded
    assert np.max(np.abs(a.x[:, 7:11])) < 100.0  # estimates bounded
