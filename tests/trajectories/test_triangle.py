"""The workspace triangle of raouf2013 (fig. 5): rest-to-rest edges, derivatives, box, period."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from numpy.polynomial import polynomial as P

from repro.trajectories.triangle import Triangle, timing_law


@pytest.mark.parametrize("order", range(5))
def test_timing_law_is_numpys_polyval_to_the_bit(order: int) -> None:
    """The Horner loop on floats gives polyval's floats (the simulation's desired motion is unchanged)."""
    coefficients = P.polyder([0.0, 0.0, 0.0, 0.0, 0.0, 126.0, -420.0, 540.0, -315.0, 70.0], order)
    tau = np.random.default_rng(order).uniform(0.0, 1.0, 2000).tolist() + [0.0, 0.5, 1.0]
    got = np.array([timing_law(x, order) for x in tau])
    np.testing.assert_array_equal(got, [float(P.polyval(x, coefficients)) for x in tau])


def test_timing_law_is_rest_to_rest_to_fourth_order() -> None:
    assert timing_law(0.0) == 0.0
    assert_allclose(timing_law(1.0), 1.0, rtol=0, atol=1e-12)
    for order in range(1, 5):
        assert_allclose([timing_law(0.0, order), timing_law(1.0, order)], [0.0, 0.0], atol=1e-9)
    assert_allclose(timing_law(0.5), 0.5, atol=1e-12)  # symmetric law
    tau = np.linspace(0.0, 1.0, 201)
    assert np.all(np.diff([timing_law(x) for x in tau]) >= 0)  # monotone: the edge is not overshot


def test_vertices_at_edge_times_and_at_rest() -> None:
    tr = Triangle()
    for k, v in enumerate(tr.vertices + tr.vertices[:1]):
        pos, vel, acc = tr(k * tr.edge_time)
        assert_allclose(pos, v, atol=1e-12)
        assert_allclose(np.concatenate([vel, acc]), 0.0, atol=1e-9)


def test_derivatives_match_finite_differences() -> None:
    tr, h = Triangle(), 1e-5
    for t in (0.3, 1.0, 2.2, 3.9):
        d = tr.derivatives(t, 4)
        for k in range(4):
            fd = (tr.derivatives(t + h, 4)[k] - tr.derivatives(t - h, 4)[k]) / (2 * h)
            assert_allclose(fd, d[k + 1], rtol=1e-5, atol=1e-6 * 10**k)


def test_path_stays_in_the_box_and_on_the_edges() -> None:
    tr = Triangle()
    p = np.array([tr(t)[0] for t in np.linspace(0.0, 4.0, 401)])
    assert p.min() >= 0.3 - 1e-12 and p.max() <= 0.4 + 1e-12
    # every point lies on one of the three edges (y = 0.3, x = 0.3 or x + y = 0.7)
    on_edge = np.minimum(np.minimum(np.abs(p[:, 1] - 0.3), np.abs(p[:, 0] - 0.3)), np.abs(p.sum(1) - 0.7))
    assert on_edge.max() < 1e-12


def test_periodic() -> None:
    tr = Triangle(period=3.0)
    for t in (0.1, 1.7, 2.9):
        assert_allclose(np.array(tr(t)), np.array(tr(t + 3.0)), atol=1e-12)


@pytest.mark.parametrize("kwargs, key", [({"period": 0.0}, "trajectory.period"),
                                         ({"vertices": ((0.3, 0.3), (0.4, 0.3))}, "trajectory.vertices"),
                                         ({"vertices": ((0.3, 0.3), (0.4,), (0.3, 0.4))}, "trajectory.vertices")])
def test_bad_input_names_the_key(kwargs: dict, key: str) -> None:
    with pytest.raises(ValueError, match=key):
        Triangle(**kwargs)
