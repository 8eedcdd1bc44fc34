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
from repro.experiments import declare_closed_loop, run_closed_loop, simulate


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
