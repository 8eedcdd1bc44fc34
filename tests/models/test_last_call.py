"""repro.models.last_call: a kept model term equals the computed one, for the same and for new arguments."""

from __future__ import annotations

import dataclasses

import numpy as np
from numpy.testing import assert_array_equal

from repro.models.last_call import last_call
from repro.models.xy_table import XYTable


@dataclasses.dataclass(frozen=True)
class _Counting:
    scale: float = 2.0

    @last_call
    def term(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        object.__setattr__(self, "calls", self.__dict__.get("calls", 0) + 1)
        return self.scale * q, np.outer(q, qd)


def test_repeated_arguments_are_computed_once_and_new_ones_again() -> None:
    m = _Counting()
    q, qd = np.array([1.0, 2.0]), np.array([3.0, -1.0])
    first = m.term(q, qd)
    again = m.term(q.copy(), list(qd))
    assert m.calls == 1
    for a, b in zip(first, again):
        assert_array_equal(a, b)
    m.term(q, np.nextafter(qd, np.inf))  # q' one bit apart: computed
    assert m.calls == 2
    assert_array_equal(m.term(np.array([-0.0, 2.0]), qd)[0], [-0.0, 4.0])  # -0.0 is not 0.0
    assert m.calls == 3


def test_a_changed_result_does_not_change_the_kept_value() -> None:
    m = _Counting()
    q, qd = np.array([1.0, 2.0]), np.array([3.0, -1.0])
    m.term(q, qd)[0][:] = 99.0
    assert_array_equal(m.term(q, qd)[0], [2.0, 4.0])


def test_the_kept_value_is_no_field() -> None:
    a, b = _Counting(), _Counting()
    a.term(np.ones(2), np.ones(2))
    assert a == b and hash(a) == hash(b)
    assert "calls" not in {f.name for f in dataclasses.fields(dataclasses.replace(a))}


def test_xy_table_terms_equal_those_of_a_fresh_model() -> None:
    """Second route: the kept M, dM/dq, C after other calls equal those of a model that never saw them."""
    rng = np.random.default_rng(3)
    for kinematics in ("rigid", "sheared"):
        used = XYTable(kinematics=kinematics)
        states = [(rng.normal(size=3), rng.normal(size=3)) for _ in range(5)]
        for q, qd in states + states[::-1]:
            used.mass_matrix(q + 1.0)  # another q in between
            for name, args in (("mass_matrix", (q,)), ("mass_matrix_derivatives", (q,)),
                               ("coriolis_matrix", (q, qd))):
                fresh = XYTable(kinematics=kinematics)
                assert_array_equal(getattr(used, name)(*args), getattr(fresh, name)(*args))
                assert_array_equal(getattr(used, name)(*args), getattr(fresh, name)(*args))
