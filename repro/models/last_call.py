"""A model or controller term kept for the arguments of its last call.

Within one evaluation of a closed loop the controller and the plant ask for the same terms at the same
state (M(q), dM/dq, C(q, q') of a continuous law and of the forward dynamics; a model's M and dM/dq built
from the same kinematic parts). ``last_call`` keeps the value of a method for its last arguments, compared
by their shapes and bytes as float arrays, so that the term is computed once: the value is exactly the one
the method gives. A copy is returned, so a caller that changes the array does not change the kept one.
The value lives in the instance's ``__dict__`` (also of a frozen dataclass), not in a field, so it takes
no part in equality, hashing or ``dataclasses.replace``.
"""

from __future__ import annotations

import functools
from typing import Any, Callable, TypeVar

import numpy as np

F = TypeVar("F", bound=Callable[..., Any])


def _copied(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.copy()
    if isinstance(value, tuple):
        return tuple([_copied(v) for v in value])
    return value


def last_call(method: F) -> F:
    """Decorate a method of array arguments so that a repeated call returns the kept value."""
    slot = f"_last_call_{method.__name__}"

    @functools.wraps(method)
    def wrapper(self: Any, *args: Any) -> Any:
        arrays = [np.asarray(a, dtype=float) for a in args]  # (lists, not generators: this runs at every call)
        key = [(a.shape, a.tobytes()) for a in arrays]
        last = self.__dict__.get(slot)
        if last is None or last[0] != key:
            last = (key, method(self, *arrays))
            object.__setattr__(self, slot, last)
        return _copied(last[1])

    return wrapper  # type: ignore[return-value]


__all__ = ["last_call"]
