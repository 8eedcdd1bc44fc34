"""The sinusoidal joint-space trajectory (Tenbult 1993 stand-in for the lost eq. 3.3)."""

import numpy as np
import pytest

from repro.trajectories.sinusoid import Sinusoid


def test_joint_derivatives_match_finite_differences():
    tr = Sinusoid(A_s=0.5, w_s=2.0, offset_s=1.0, A_e=1.0, w_e=1.5, offset_e=0.2)
    h = 1e-5
    for t in (0.0, 0.7, 3.1):
        j = tr.joint(t, 4)
        assert np.allclose(j[0], [1.0 + 0.5 * np.sin(2.0 * t), 0.2 + np.sin(1.5 * t)])
        for i in range(4):
            fd = (tr.joint(t + h, 4)[i] - tr.joint(t - h, 4)[i]) / (2 * h)
            assert np.allclose(fd, j[i + 1], atol=1e-5 * 1.5 ** (i + 2) * 10)


def test_call_is_the_rt_robot_output_of_the_joint_motion():
    from repro.models.rt_robot import RTRobot

    tr, m, h = Sinusoid(), RTRobot(), 1e-5
    for t in (0.3, 2.0):
        j = tr.joint(t, 1)
        pos, vel, acc = tr(t)
        assert np.allclose(pos, m.output(np.array([j[0, 0], j[0, 1], 0.0])))
        assert np.allclose(vel, m.output_velocity(np.array([j[0, 0], j[0, 1], 0.0]),
                                                  np.array([j[1, 0], j[1, 1], 0.0])))
        assert np.allclose(acc, (tr(t + h)[1] - tr(t - h)[1]) / (2 * h), atol=1e-5)


def test_bad_values_name_the_key():
    with pytest.raises(ValueError, match="trajectory.w_s"):
        Sinusoid(w_s=-1.0)
    with pytest.raises(ValueError, match="trajectory.offset_e"):
        Sinusoid(offset_e=float("nan"))


def test_joint_rows_are_the_joint_array():
    """joint_rows (lists of floats, the controller's fast route) and joint (an array) hold the same floats,
    equal to numpy's sin of the phase-shifted argument."""
    tr = Sinusoid(A_s=0.5, w_s=0.7, offset_s=1.0, A_e=0.5, w_e=0.7, offset_e=0.1)
    for t in (0.0, 0.37, np.float64(12.5)):
        rows = tr.joint_rows(t, 4)
        np.testing.assert_array_equal(np.array(rows), tr.joint(t, 4))
        by_numpy = [0.5 * 0.7**i * np.sin(0.7 * t + i * np.pi / 2.0) for i in range(5)]
        by_numpy[0] += 1.0
        np.testing.assert_allclose([r[0] for r in rows], by_numpy, rtol=1e-15, atol=1e-16)
        assert all(isinstance(v, float) for row in rows for v in row)
