"""Shared fixtures."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from hydra import initialize_config_dir

from repro.cli import CONF_DIR
from repro.config.schema import register


@pytest.fixture
def hydra_context() -> Iterator[None]:
    """An initialised Hydra with the project's config folder and schemas (a module asks for it with
    ``pytestmark = pytest.mark.usefixtures("hydra_context")``)."""
    register()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        yield
