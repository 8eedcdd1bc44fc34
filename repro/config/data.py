"""Plain resolved config data (a plan memo's record, a plan sent from a worker process, a run's config)
back into an OmegaConf config, literally.

``OmegaConf.to_container(cfg, resolve=True)`` turns an escaped ``\\${...}`` into the literal text
``${...}``; ``OmegaConf.create`` would read that text as an interpolation again and resolve it a second
time, against another root (an override string such as ``integrator.atol=\\${integrator.rtol}`` in a
paper's assumptions). :func:`from_data` escapes it once more, so that the config holds what the data holds.
"""

from __future__ import annotations

from typing import Any

from omegaconf import DictConfig, OmegaConf


def _escaped(value: Any) -> Any:
    """``value`` with every ``${`` of its strings escaped (dicts and lists walked)."""
    if isinstance(value, str):
        return value.replace("${", "\\${")
    if isinstance(value, dict):
        return {k: _escaped(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_escaped(v) for v in value]
    return value


def from_data(data: dict[str, Any]) -> DictConfig:
    """The config of plain resolved ``data``: every string as the data holds it (no interpolation)."""
    cfg = OmegaConf.create(_escaped(data))
    assert isinstance(cfg, DictConfig)
    return cfg


__all__ = ["from_data"]
