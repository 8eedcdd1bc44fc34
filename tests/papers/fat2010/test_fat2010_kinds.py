"""fat2010's experiment kind: the known-robot baseline built from the FAT controller config."""

import pytest
from omegaconf import OmegaConf

from repro.papers.fat2010.kinds import KNOWN_TARGET, known_robot_config


def _cfg(controller):
    return OmegaConf.create({"controller": controller, "sim": {"duration": 1.0}})


def test_shared_keys_go_to_the_known_robot_and_fat_keys_are_dropped():
    fat = {"_target_": "repro.controllers.fat.FATAdaptive", "Lambda": [5.0, 5.0], "K_d": [0.1, 0.1],
           "omega_r": 150.0, "zeta_r": 1.0, "elbow": 1, "n_terms": 11, "gamma_g": 500.0}
    out = known_robot_config(_cfg(fat))
    assert OmegaConf.to_container(out.controller) == {
        "_target_": KNOWN_TARGET, "Lambda": [5.0, 5.0], "K_d": [0.1, 0.1], "omega_r": 150.0, "zeta_r": 1.0,
        "elbow": 1}
    assert out.sim.duration == 1.0


def test_a_known_robot_config_runs_unchanged():
    cfg = _cfg({"_target_": KNOWN_TARGET, "K_d": [5.0, 5.0]})
    assert known_robot_config(cfg) is cfg


def test_a_controller_without_the_shared_keys_is_named():
    with pytest.raises(ValueError, match="Lambda"):
        known_robot_config(_cfg({"_target_": "x.Y", "K_d": [1.0, 1.0]}))
