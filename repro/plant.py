"""Effects of the real plant that the controller does not model (Tenbult 1993, sec. 3.2.5).

``PlantEffects`` sits between the controller and the model in ``repro.simulation.ClosedLoop``:

* **measurement noise**: the controller sees x_i + V_w n_i with n_i standard normal (fig. 16), drawn from
  a seeded generator once per noise interval ``noise_dt`` and held over it (a sampled measurement; a
  noise that changed at every evaluation would make the continuous ODE non-smooth);
* **actuator saturation**: each input is clipped to +-``saturation[i]`` before it reaches the plant;
* **Coulomb friction** ``coulomb[i] sign(q_i')`` on each coordinate, in the plant only (fig. 17),
  regularised as ``coulomb[i] tanh(q_i' / friction_velocity)`` so that the ODE stays Lipschitz.

The defaults (no noise, no saturation, no friction) leave the plant exactly the model.

``measured_floats`` and ``applied_floats`` are ``measured`` and ``applied`` on lists of Python floats (the
closed loop's float route): the same additions of the same noise sample and the same comparisons as
numpy's ``x + n`` and ``np.clip``, so the same floats (tested, signed zeros included).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Optional

import numpy as np


#: noise intervals drawn at once (1 s at noise_dt = 0.01 s)
_NOISE_BLOCK = 100


def _vector_or_none(name: str, values: Any) -> Optional[np.ndarray]:
    if values is None:
        return None
    v = np.atleast_1d(np.asarray(values, dtype=float)).reshape(-1)
    if not np.all(np.isfinite(v)) or np.any(v < 0):
        raise ValueError(f"plant.{name} entries must be finite and >= 0, got {v.tolist()}")
    return v


@dataclass(frozen=True)
class PlantEffects:
    """Noise, saturation and friction of the plant (all off by default).

    Parameters
    ----------
    noise_std
        V_w, standard deviation of the measurement noise on every entry of [q, q'] (0: none).
    noise_seed
        Seed of the numpy Generator of the noise.
    noise_dt
        [s] interval over which one noise sample is held.
    saturation
        |u_i| <= saturation[i] (None: no saturation); one entry per input.
    coulomb
        Coulomb friction levels on each coordinate [N, N m] (None: none); one entry per coordinate.
    friction_velocity
        [m/s, rad/s] velocity scale of the tanh regularisation of sign(q').
    """

    noise_std: float = 0.0
    noise_seed: int = 0
    noise_dt: float = 0.01
    saturation: Optional[list[float]] = None
    coulomb: Optional[list[float]] = None
    friction_velocity: float = 1e-3
    _sat: Optional[np.ndarray] = field(init=False, repr=False, default=None)
    _fc: Optional[np.ndarray] = field(init=False, repr=False, default=None)
    _sat_floats: Optional[tuple[list[float], list[float]]] = field(init=False, repr=False, default=None)
    #: the noise samples by interval index: as an array and as floats (drawn once, on first use)
    _table: dict[int, tuple[np.ndarray, list[float]]] = field(init=False, repr=False, default_factory=dict)

    def __post_init__(self) -> None:
        if not (np.isfinite(self.noise_std) and self.noise_std >= 0):
            raise ValueError(f"plant.noise_std must be finite and >= 0, got {self.noise_std!r}")
        if not (np.isfinite(self.noise_dt) and self.noise_dt > 0):
            raise ValueError(f"plant.noise_dt must be finite and > 0, got {self.noise_dt!r}")
        if not (np.isfinite(self.friction_velocity) and self.friction_velocity > 0):
            raise ValueError(f"plant.friction_velocity must be finite and > 0, got "
                             f"{self.friction_velocity!r}")
        object.__setattr__(self, "_sat", _vector_or_none("saturation", self.saturation))
        object.__setattr__(self, "_fc", _vector_or_none("coulomb", self.coulomb))
        if self._sat is not None:
            object.__setattr__(self, "_sat_floats", ((-self._sat).tolist(), self._sat.tolist()))

    @property
    def active(self) -> bool:
        """Does the plant differ from the model?"""
        return self.noise_std > 0 or self._sat is not None or self._fc is not None

    def check_sizes(self, n: int, m: int) -> None:
        """Refuse saturation / friction vectors of the wrong length for a model with n coordinates and
        m inputs."""
        if self._sat is not None and self._sat.size != m:
            raise ValueError(f"plant.saturation needs {m} entries (one per input), got {self._sat.tolist()}")
        if self._fc is not None and self._fc.size != n:
            raise ValueError(f"plant.coulomb needs {n} entries (one per coordinate), got {self._fc.tolist()}")

    def _noise(self, t: float, size: int) -> tuple[np.ndarray, list[float]]:
        """The noise sample of the interval containing t, as an array and as floats. Interval k's sample
        is drawn from the generator seeded with [noise_seed, k], whatever the order of the draws; they
        are drawn ``_NOISE_BLOCK`` intervals at a time (a run visits them in order), which costs less than
        one generator between two evaluations of the loop."""
        k = math.floor(t / self.noise_dt + 1e-9)
        sample = self._table.get(k)
        if sample is None:
            for j in range(k, k + _NOISE_BLOCK):
                if j not in self._table:
                    rng = np.random.default_rng([int(self.noise_seed), max(j, 0)])
                    drawn = self.noise_std * rng.standard_normal(size)
                    self._table[j] = (drawn, drawn.tolist())
            sample = self._table[k]
        return sample

    def measured(self, t: float, x: np.ndarray) -> np.ndarray:
        """The state [q, q'] as the controller measures it at time t (noise held over noise_dt)."""
        if self.noise_std == 0:
            return x
        return x + self._noise(t, x.size)[0]

    def measured_floats(self, t: float, x: list[float]) -> list[float]:
        """``measured`` on floats: the same sums, entry by entry."""
        if self.noise_std == 0:
            return x
        return [a + b for a, b in zip(x, self._noise(t, len(x))[1])]

    def applied(self, u: np.ndarray) -> np.ndarray:
        """The input that reaches the plant (saturated)."""
        if self._sat is None:
            return u
        return np.clip(u, -self._sat, self._sat)

    def applied_floats(self, u: list[float]) -> list[float]:
        """``applied`` on floats: numpy's clip, ``min(max(u, lo), hi)`` with its comparisons (max keeps
        u if u > lo or u is NaN, else lo; min keeps it if it is < hi or NaN, else hi), so that even the
        signed zeros are numpy's."""
        if self._sat_floats is None:
            return u
        out = []
        for v, lo, hi in zip(u, *self._sat_floats):
            v = v if v > lo or v != v else lo
            out.append(v if v < hi or v != v else hi)
        return out

    @property
    def has_friction(self) -> bool:
        """Does the plant add Coulomb friction?"""
        return self._fc is not None

    def friction(self, qd: np.ndarray) -> np.ndarray:
        """Coulomb friction forces on the coordinates, ~ coulomb sign(q')."""
        if self._fc is None:
            return np.zeros_like(qd)
        return self._fc * np.tanh(qd / self.friction_velocity)


__all__ = ["PlantEffects"]
