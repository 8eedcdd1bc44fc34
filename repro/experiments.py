"""The generic experiment kind ``simulate``: a composed experiment config in, a Result out.

``simulate`` runs a model under a controller with an integrator (plant effects optional). A paper's own
kinds live in ``repro.papers.<key>.kinds`` and are registered by short name (``repro.registry``).

Every part is built by :func:`prepare`, which the plan stage also calls (through the kind's
``declare``), so a bad value fails before any simulation, and the columns a run will carry are known
from one evaluation at the initial state.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable

import numpy as np
import pandas as pd
from hydra.utils import instantiate
from omegaconf import DictConfig

from repro.controllers.base import BatchedSignals, Controller
from repro.integrators.base import Integrator, ProgressFn, Solution
from repro.models.base import EndEffectorCoordinates, Model
from repro.plant import PlantEffects
from repro.registry import Declared, experiment_kind
from repro.results import Result
from repro.simulation import ClosedLoop
from repro.trajectories.base import Trajectory


def build(node: DictConfig, **objects: Any) -> Any:
    """Instantiate a group config with plain Python containers; ``objects`` (built parts such as the
    model) are passed to the constructor as they are."""
    if not objects:
        return instantiate(node, _convert_="all")
    return instantiate(node, _convert_="all", _partial_=True)(**objects)


def required(cfg: DictConfig, group: str) -> DictConfig:
    """The config node of ``group``; ValueError naming the group when the experiment has none."""
    node = cfg.get(group)
    if node is None:
        raise ValueError(f"{group} is required by this experiment kind (it was removed or never set)")
    return node


def initial_motor_state(sim: DictConfig, model: Model, controller: Controller
                        ) -> tuple[np.ndarray, np.ndarray]:
    """(q0, q0') from ``sim.initial``: on the desired motion, or given in motor or end-effector terms."""
    t0 = float(sim.t0)
    if sim.initial == "desired":
        return controller.desired_state(t0)
    if sim.initial != "given":
        raise ValueError(f"sim.initial must be 'desired' or 'given', got {sim.initial!r}")
    n = model.n
    if sim.p0 is not None:
        if not isinstance(model, EndEffectorCoordinates):
            raise ValueError(f"sim.p0: the model {type(model).__name__} has no end-effector coordinates; "
                             "give sim.q0 (motor coordinates)")
        p0 = np.asarray(sim.p0, dtype=float)
        pd0 = np.zeros(n) if sim.pd0 is None else np.asarray(sim.pd0, dtype=float)
        if p0.shape != (n,) or pd0.shape != (n,):
            raise ValueError(f"sim.p0 and sim.pd0 need {n} entries, got {len(p0)} and {len(pd0)}")
        return model.from_end_effector(p0), model.psi_jacobian(p0) @ pd0
    if sim.q0 is None:
        raise ValueError("sim.initial = 'given' needs sim.q0 (motor coordinates) or sim.p0")
    q0 = np.asarray(sim.q0, dtype=float)
    qd0 = np.zeros(n) if sim.qd0 is None else np.asarray(sim.qd0, dtype=float)
    if q0.shape != (n,) or qd0.shape != (n,):
        raise ValueError(f"sim.q0 and sim.qd0 need {n} entries, got {len(q0)} and {len(qd0)}")
    if not (np.all(np.isfinite(q0)) and np.all(np.isfinite(qd0))):
        raise ValueError("sim.q0 and sim.qd0 must be finite")
    return q0, qd0


def plant_effects(cfg: DictConfig, model: Model) -> PlantEffects | None:
    """The experiment's plant effects (``cfg.plant``), checked against the model's sizes; None when the
    config has none."""
    node = cfg.get("plant")
    if node is None:
        return None
    plant = build(node)
    plant.check_sizes(int(model.n), int(model.m))
    return plant


@dataclass(frozen=True)
class Prepared:
    """Every built part of a closed-loop experiment and its initial state."""

    model: Model
    trajectory: Trajectory
    controller: Controller
    integrator: Integrator
    loop: ClosedLoop
    x0: np.ndarray
    t0: float  # [s]
    duration: float  # [s]


def prepare(cfg: DictConfig) -> Prepared:
    """Build model, trajectory, controller, integrator and plant effects and the initial state; a
    ValueError names what is wrong."""
    model = build(required(cfg, "model"))
    trajectory = build(required(cfg, "trajectory"))
    controller = build(required(cfg, "controller"), model=model, trajectory=trajectory)
    integrator = build(required(cfg, "integrator"))
    duration = float(cfg.sim.duration)
    if not (np.isfinite(duration) and duration > 0):
        raise ValueError(f"sim.duration must be finite and > 0, got {duration!r}")
    if controller.needs_hold and not integrator.hold:
        raise ValueError("the controller differentiates samples: it needs a sampled controller "
                         "(integrator.hold=true)")
    loop = ClosedLoop(model, controller, plant_effects(cfg, model))
    q0, qd0 = initial_motor_state(cfg.sim, model, controller)
    t0 = float(cfg.sim.t0)
    return Prepared(model, trajectory, controller, integrator, loop, loop.initial_state(t0, q0, qd0), t0,
                    duration)


def signals_frame(loop: ClosedLoop, trajectory: Trajectory, sol: Solution) -> pd.DataFrame:
    """The logged time series of a run: states, inputs, outputs, desired outputs, errors, signals.

    Built column by column (the values of a frame built row by row, dtypes included: tested); the
    controller's signals in one call where it has them as arrays (``BatchedSignals``)."""
    n, model, controller = loop.n, loop.model, loop.controller
    cols: dict[str, Any] = {"t": sol.t}
    for i in range(n):
        cols[f"q{i + 1}"] = sol.x[:, i]
        cols[f"qd{i + 1}"] = sol.x[:, n + i]
    for i in range(loop.n_z):
        cols[f"z{i + 1}"] = sol.x[:, 2 * n + i]
    for i in range(loop.n_u):
        cols[f"u{i + 1}"] = sol.u[:, i]
    names = list(model.output_names)
    samples = [loop.split(x) for x in sol.x]
    shape = (len(sol.t), len(names))
    y = np.array([model.output(q) for q, _, _ in samples], dtype=float).reshape(shape)
    y_d = np.array([trajectory(t)[0] for t in sol.t], dtype=float).reshape(shape)
    signals: dict[str, Any] = {}
    for j, nm in enumerate(names):
        signals[nm] = y[:, j]
    for j, nm in enumerate(names):
        signals[f"{nm}_d"] = y_d[:, j]
    for j, nm in enumerate(names):
        signals[f"e_{nm}"] = y_d[:, j] - y[:, j]
    signals.update(_columns([model.signals(q, qd) for q, qd, _ in samples]))
    if isinstance(controller, BatchedSignals):
        signals.update(controller.signals_batch(sol.t, sol.x[:, :n], sol.x[:, n:2 * n], sol.x[:, 2 * n:]))
    else:
        signals.update(_columns([controller.signals(t, q, qd, z) for t, (q, qd, z) in zip(sol.t, samples)]))
    return pd.concat([pd.DataFrame(cols), pd.DataFrame(signals, index=range(len(sol.t)))], axis=1)


def _columns(rows: list[dict[str, Any]]) -> dict[str, Any]:
    """Per-sample dicts of named scalars as columns (pandas' inference of a frame built from the rows;
    rows that do not all carry the same names are left to pandas, which fills the gaps)."""
    if not rows:
        return {}
    names = list(rows[0])
    if any(list(row) != names for row in rows):
        frame = pd.DataFrame(rows)
        return {str(c): frame[c].to_numpy() for c in frame.columns}
    return {nm: pd.Series([row[nm] for row in rows]).to_numpy() for nm in names}


#: a paper's own signals of a closed-loop run: (loop, trajectory, solution) -> (columns, scalars)
ExtraSignals = Callable[[ClosedLoop, Trajectory, Solution], tuple[pd.DataFrame, dict[str, Any]]]


def _frame(prep: Prepared, sol: Solution, extra: ExtraSignals | None) -> tuple[pd.DataFrame, dict[str, Any]]:
    data = signals_frame(prep.loop, prep.trajectory, sol)
    scalars: dict[str, Any] = {"n_evaluations": sol.n_evaluations, "duration": prep.duration}
    if extra is not None:
        columns, more = extra(prep.loop, prep.trajectory, sol)
        data = pd.concat([data, columns.set_axis(data.index)], axis=1)
        scalars.update(more)
    return data, scalars


def run_closed_loop(cfg: DictConfig, name: str, progress: ProgressFn | None = None,
                    extra: ExtraSignals | None = None) -> Result:
    """Run the closed loop of ``cfg.model`` under ``cfg.controller`` with ``cfg.integrator``.

    ``extra`` (for a paper's own experiment kind) adds columns, one row per sample, and scalars computed
    from the run."""
    start = time.perf_counter()
    prep = prepare(cfg)
    sol = prep.integrator.integrate(prep.loop, prep.x0, prep.t0, prep.t0 + prep.duration, progress)
    data, scalars = _frame(prep, sol, extra)
    return Result(name, data, scalars, sol.status, sol.message, time.perf_counter() - start,
                  sol.t_end - prep.t0)


def declare_closed_loop(cfg: DictConfig, extra: ExtraSignals | None = None) -> Declared:
    """What a closed-loop run of ``cfg`` will carry, from the signals at its initial state (every part
    is built, so a bad value fails here)."""
    prep = prepare(cfg)
    u0 = prep.loop.control(prep.t0, prep.x0)
    one = Solution(np.array([prep.t0]), prep.x0[None, :], np.asarray(u0, dtype=float)[None, :], "ok",
                   prep.t0)
    data, scalars = _frame(prep, one, extra)
    return Declared(frozenset(data.columns), frozenset(scalars))


@experiment_kind("simulate", declare=declare_closed_loop)
def simulate(cfg: DictConfig, name: str, progress: ProgressFn | None = None) -> Result:
    """The closed loop of model, controller and integrator (:func:`run_closed_loop`)."""
    return run_closed_loop(cfg, name, progress)
