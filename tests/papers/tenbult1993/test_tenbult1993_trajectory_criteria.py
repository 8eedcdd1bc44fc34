"""The desired-trajectory criteria of Tenbult (1993): violations, the ranking rule and the excitation."""

import numpy as np
import pytest

from repro.models.rt_robot import RTRobot
from repro.papers.tenbult1993.trajectory_criteria import Criterion, excitation, rank_key
from repro.trajectories.sinusoid import Sinusoid


def test_violation_is_relative_and_met_at_the_bound():
    assert Criterion("e_r", 0.6, 0.5).violation == pytest.approx(0.2)
    assert Criterion("e_r", 0.5, 0.5).met and not Criterion("e_r", 0.5000001, 0.5).met
    assert Criterion("excitation", 0.005, 0.01, upper=False).violation == pytest.approx(1.0)
    assert Criterion("excitation", 0.02, 0.01, upper=False).met


def test_rank_is_fewest_violated_then_smallest_sum_then_strongest_excitation():
    a = [Criterion("e_r", 0.9, 0.5), Criterion("excitation", 0.1, 0.01, upper=False)]  # one, 0.8
    b = [Criterion("e_r", 0.6, 0.5), Criterion("u", 120.0, 100.0),
         Criterion("excitation", 0.1, 0.01, upper=False)]  # two, 0.4
    c = [Criterion("e_r", 0.4, 0.5), Criterion("excitation", 0.05, 0.01, upper=False)]
    d = [Criterion("e_r", 0.4, 0.5), Criterion("excitation", 0.09, 0.01, upper=False)]
    assert sorted([a, b, c, d], key=rank_key) == [d, c, a, b]


def test_excitation_vanishes_without_radial_motion():
    """With q_s constant, p1 + q_s p2 + q_s^2 p3 has a zero regressor column (rows s and e of W), so p1,
    p2, p3 cannot be told apart: the smallest eigenvalue is 0; a radial excursion makes it positive."""
    robot = RTRobot()
    assert excitation(Sinusoid(A_s=0.0, w_s=0.7, A_e=0.5, w_e=0.7), robot, duration=20.0) == pytest.approx(0.0, abs=1e-9)
    moving = excitation(Sinusoid(A_s=0.5, w_s=0.7, A_e=0.5, w_e=0.7), robot, duration=20.0)
    assert 1e-3 < moving <= 1.0
    assert excitation(Sinusoid(A_s=0.25, w_s=0.7, A_e=0.5, w_e=0.7), robot, duration=20.0) < moving
    assert np.isfinite(moving)
