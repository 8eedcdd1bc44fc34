"""repro.config.data: plain resolved config data back into a config, literally."""

from __future__ import annotations

from omegaconf import OmegaConf

from repro.config.data import from_data


def test_a_literal_interpolation_text_is_kept_not_resolved_again() -> None:
    """Resolved data can hold the text "${...}" (an escaped interpolation, resolved once); the config made
    from it holds the same text, where OmegaConf.create alone would resolve it a second time (here against
    a key of another value, and in a list)."""
    data = {"alternatives": {"atol_is_tol": ["integrator.atol=${integrator.rtol}"]}, "integrator": {"rtol": 1e-6},
            "note": "a ${b} c", "n": 3, "flag": None}
    cfg = from_data(data)
    assert OmegaConf.to_container(cfg, resolve=True) == data
    naive = OmegaConf.create({k: data[k] for k in ("alternatives", "integrator")})
    assert OmegaConf.to_container(naive, resolve=True)["alternatives"]["atol_is_tol"] == [
        "integrator.atol=1e-06"]  # what from_data avoids


def test_the_data_is_not_shared_with_the_config() -> None:
    data = {"a": [1.0, 2.0], "b": {"c": "x"}}
    cfg = from_data(data)
    cfg.a[0] = 5.0
    cfg.b.c = "y"
    assert data == {"a": [1.0, 2.0], "b": {"c": "x"}}
