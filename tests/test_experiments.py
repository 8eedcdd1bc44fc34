"""repro.experiments: the simulate kind's hook for a paper's own signals."""

from __future__ import annotations

from collections.abc import Iterator

import numpy as np
import pandas as pd
import pytest
from hydra import compose, initialize_config_dir
from numpy.testing import assert_allclose

from repro.cli import CONF_DIR
from repro.config.schema import register
from repro import experiments
from repro.controllers.base import BatchedSignals
from repro.experiments import declare_closed_loop, prepare, run_closed_loop, signals_frame, simulate


@pytest.fixture()
def cfg() -> Iterator[object]:
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        yield compose(config_name="config", overrides=["paper=veldpaus1996", "sim.duration=0.05"])


def test_extra_signals_join_the_run(cfg: object) -> None:
    """``extra`` sees the finished run: its columns are aligned with the samples, its scalars added."""
    def extra(loop, trajectory, sol):  # noqa: ANN001, ANN202 - the ExtraSignals signature
        q = sol.x[:, :loop.model.n]
        return pd.DataFrame({"q_norm": np.linalg.norm(q, axis=1)}), {"samples": len(sol.t)}

    plain = simulate(cfg, "fig3")
    res = run_closed_loop(cfg, "fig3", extra=extra)
    assert res.scalars["samples"] == len(res.data) == len(plain.data)
    assert list(res.data.columns) == [*plain.data.columns, "q_norm"]
    assert_allclose(res.data.drop(columns="q_norm").to_numpy(), plain.data.to_numpy(), rtol=0, atol=0)
    q = plain.data[["q1", "q2", "q3"]].to_numpy()  # the XY-table's three coordinates
    assert_allclose(res.data["q_norm"], np.linalg.norm(q, axis=1), rtol=1e-9)


def test_declared_columns_are_the_run_columns(cfg: object) -> None:
    """What the kind declares at plan time (one evaluation at the initial state) is what the run logs."""
    declared = declare_closed_loop(cfg)
    res = simulate(cfg, "fig3")
    assert declared.columns == frozenset(res.data.columns)
    assert declared.scalars == frozenset(res.scalars)


def _frame_by_rows(loop, trajectory, sol) -> pd.DataFrame:  # noqa: ANN001 - the signals_frame signature
    """The frame built sample by sample, one dict a row (how signals_frame built it before)."""
    n, model, controller = loop.n, loop.model, loop.controller
    cols = {"t": sol.t}
    for i in range(n):
        cols[f"q{i + 1}"], cols[f"qd{i + 1}"] = sol.x[:, i], sol.x[:, n + i]
    cols.update({f"z{i + 1}": sol.x[:, 2 * n + i] for i in range(loop.n_z)})
    cols.update({f"u{i + 1}": sol.u[:, i] for i in range(loop.n_u)})
    rows = []
    for t, x in zip(sol.t, sol.x):
        q, qd, z = loop.split(x)
        y, y_d = model.output(q), trajectory(t)[0]
        row = {nm: float(v) for nm, v in zip(model.output_names, y)}
        row.update({f"{nm}_d": float(v) for nm, v in zip(model.output_names, y_d)})
        row.update({f"e_{nm}": float(vd - v) for nm, v, vd in zip(model.output_names, y, y_d)})
        row.update(model.signals(q, qd))
        row.update(controller.signals(t, q, qd, z))
        rows.append(row)
    return pd.concat([pd.DataFrame(cols), pd.DataFrame(rows, index=range(len(sol.t)))], axis=1)


@pytest.mark.parametrize("paper, more", [("veldpaus1996", []), ("tenbult1993", ["sim.duration=0.5"]),
                                         ("tenbult1993", ["experiment=fig15", "sim.duration=0.3"]),
                                         ("fat2010", ["sim.duration=0.2"]), ("raouf2013", ["sim.duration=0.2"])])
def test_frame_by_columns_is_the_frame_by_rows(paper: str, more: list[str]) -> None:
    """signals_frame builds its columns at once (and takes a BatchedSignals controller's in one call):
    the same columns in the same order, the same dtypes and the same floats as row by row."""
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        cfg = compose(config_name="config", overrides=[f"paper={paper}", "sim.duration=0.05", *more])
    prep = prepare(cfg)
    sol = prep.integrator.integrate(prep.loop, prep.x0, prep.t0, prep.t0 + prep.duration)
    assert len(sol.t) > 5
    assert isinstance(prep.loop.controller, BatchedSignals) == (paper == "tenbult1993")
    pd.testing.assert_frame_equal(signals_frame(prep.loop, prep.trajectory, sol),
                                  _frame_by_rows(prep.loop, prep.trajectory, sol), check_exact=True)


def test_columns_infer_what_a_frame_of_rows_infers() -> None:
    """Rows of floats, ints, bools and mixed numbers give pandas' dtypes; rows that differ in their names
    are left to pandas (the gaps NaN)."""
    rows = [{"a": 1.5, "b": 2, "c": True, "d": 1}, {"a": -0.0, "b": 3, "c": False, "d": 2.5}]
    frame = pd.DataFrame(rows)
    cols = experiments._columns(rows)
    assert list(cols) == list(frame.columns)
    for name in frame.columns:
        assert cols[name].dtype == frame[name].dtype
        np.testing.assert_array_equal(cols[name], frame[name].to_numpy())
    assert np.signbit(cols["a"][1])
    uneven = experiments._columns([{"a": 1.0}, {"a": 2.0, "b": 3.0}])
    np.testing.assert_array_equal(uneven["b"], [np.nan, 3.0])
    assert experiments._columns([]) == {}
