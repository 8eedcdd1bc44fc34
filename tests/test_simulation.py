"""The closed loop (repro.simulation): its fused continuous routes against the two calls they replace."""

from __future__ import annotations

import numpy as np
import pytest

from repro.controllers.crctc import DirectCRCTC
from repro.controllers.ctcrc import AdaptiveCTCRC
from repro.controllers.output_redefinition import OutputRedefinition
from repro.models.rt_robot import RTRobot
from repro.models.two_flexible_link import TwoFlexibleLink
from repro.models.xy_table import XYTable
from repro.plant import PlantEffects
from repro.simulation import ClosedLoop
from repro.trajectories.circle import Circle
from repro.trajectories.sinusoid import Sinusoid
from repro.trajectories.triangle import Triangle


def _ctcrc(derivatives: str) -> AdaptiveCTCRC:
    return AdaptiveCTCRC(RTRobot(), Sinusoid(w_s=1.0, w_e=0.5), derivatives=derivatives, a_weak=1.0)


#: (loop, takes the float route)
LOOPS = {
    "ctcrc_weak": (lambda: ClosedLoop(RTRobot(), _ctcrc("weak")), True),
    "ctcrc_analytical": (lambda: ClosedLoop(RTRobot(), _ctcrc("analytical")), True),
    "ctcrc_noise_saturation_friction": (lambda: ClosedLoop(
        RTRobot(), _ctcrc("analytical"),
        PlantEffects(noise_std=1e-3, noise_seed=2, saturation=[10.0, 50.0], coulomb=[0.5, 0.5, 0.5])), False),
    "crctc_online_rigid": (lambda: ClosedLoop(XYTable(), DirectCRCTC(XYTable(), Circle())), True),
    "crctc_online_sheared": (lambda: ClosedLoop(XYTable(kinematics="sheared", com_ratio=1.25), DirectCRCTC(
        XYTable(kinematics="sheared", com_ratio=1.25), Circle())), True),
    "crctc_saturation": (lambda: ClosedLoop(XYTable(), DirectCRCTC(XYTable(), Circle()),
                                            PlantEffects(saturation=[0.5, 0.5])), False),
    "output_redefinition": (lambda: ClosedLoop(
        TwoFlexibleLink(), OutputRedefinition(TwoFlexibleLink(), Triangle(), dt_reference=0.05)), True),
    "output_redefinition_exact": (lambda: ClosedLoop(TwoFlexibleLink(EI=1.0e4), OutputRedefinition(
        TwoFlexibleLink(EI=1.0e4), Triangle(), coupling="exact", dt_reference=0.05)), True),
}


@pytest.mark.parametrize("name", sorted(LOOPS))
def test_loop_dynamics_is_dynamics_of_control_to_the_bit(name: str) -> None:
    """``loop_dynamics(t, x)`` gives the floats of ``dynamics(t, x, control(t, x))`` on the array route, and
    so does ``dynamics`` under a held input (a run's Result does not change), at states around the initial
    one, each point asked twice (the input's cache), with one loop per route so that neither route sees the
    other's cache; the loops without plant effects take the float route (``FloatLaw``,
    ``FloatDynamics``), the others the fused array route."""
    build, floats = LOOPS[name]
    fused, split = build(), build()
    assert (fused.float_route is not None) == floats
    split.float_route = None  # the array route: evaluate, accelerations, concatenate
    q0, qd0 = fused.controller.desired_state(0.3)
    x0 = fused.initial_state(0.3, q0, qd0)
    split.initial_state(0.3, q0, qd0)
    rng = np.random.default_rng(7)
    for k in range(40):
        t = 0.3 + 0.05 * k
        x = x0 + 0.05 * rng.standard_normal(x0.size)
        for _ in range(2):
            np.testing.assert_array_equal(fused.loop_dynamics(t, x), split.dynamics(t, x, split.control(t, x)))
        u = rng.standard_normal(fused.n_u)  # a held input (zero-order hold): dynamics alone
        np.testing.assert_array_equal(fused.dynamics(t, x, u), split.dynamics(t, x, u))
        fused.control(t, x)  # the sample's input at this point: dynamics reads its z' (a first stage)
        np.testing.assert_array_equal(fused.dynamics(t, x, u), split.dynamics(t, x, u))
