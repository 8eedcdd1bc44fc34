"""The closed loop (repro.simulation): its fused continuous routes against the two calls they replace."""

from __future__ import annotations

import dataclasses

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
    # noise and saturation on the float route (fig. 16); limits low enough that the inputs are clipped
    "ctcrc_noise": (lambda: ClosedLoop(RTRobot(), _ctcrc("analytical"),
                                       PlantEffects(noise_std=1e-3, noise_seed=2)), True),
    "ctcrc_saturation": (lambda: ClosedLoop(RTRobot(), _ctcrc("analytical"),
                                            PlantEffects(saturation=[1.0, 2.0])), True),
    "ctcrc_noise_saturation": (lambda: ClosedLoop(
        RTRobot(), _ctcrc("analytical"), PlantEffects(noise_std=1e-3, noise_seed=2, saturation=[1.0, 2.0])),
        True),
    "ctcrc_weak_noise_saturation": (lambda: ClosedLoop(
        RTRobot(), _ctcrc("weak"), PlantEffects(noise_std=1e-3, noise_seed=2, saturation=[1.0, 2.0])), True),
    "crctc_online_rigid": (lambda: ClosedLoop(XYTable(), DirectCRCTC(XYTable(), Circle())), True),
    "crctc_online_sheared": (lambda: ClosedLoop(XYTable(kinematics="sheared", com_ratio=1.25), DirectCRCTC(
        XYTable(kinematics="sheared", com_ratio=1.25), Circle())), True),
    "crctc_saturation": (lambda: ClosedLoop(XYTable(), DirectCRCTC(XYTable(), Circle()),
                                            PlantEffects(saturation=[0.5, 0.5])), True),
    "crctc_friction": (lambda: ClosedLoop(XYTable(), DirectCRCTC(XYTable(), Circle()),
                                          PlantEffects(coulomb=[0.1, 0.1, 0.1])), False),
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
    other's cache; the loops without plant effects or with noise and saturation only take the float route
    (``FloatLaw``, ``FloatDynamics``), those with friction the fused array route."""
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
            np.testing.assert_array_equal(fused.control(t, x), split.control(t, x))
        u = rng.standard_normal(fused.n_u)  # a held input (zero-order hold): dynamics alone
        np.testing.assert_array_equal(fused.dynamics(t, x, u), split.dynamics(t, x, u))
        fused.control(t, x)  # the sample's input at this point: dynamics reads its z' (a first stage)
        np.testing.assert_array_equal(fused.dynamics(t, x, u), split.dynamics(t, x, u))


#: the plant effects of the fig. 16 family (noise, saturation, both) and of fig. 17 (friction: array route)
PLANTS = {
    "noise": PlantEffects(noise_std=1e-3, noise_seed=1, noise_dt=0.01),
    "saturation": PlantEffects(saturation=[1.0, 10.0]),
    "noise_saturation": PlantEffects(noise_std=1e-3, noise_seed=1, noise_dt=0.01, saturation=[1.0, 10.0]),
    "friction": PlantEffects(coulomb=[0.5, 0.5, 0.5]),
}


@pytest.mark.parametrize("hold", [True, False])
@pytest.mark.parametrize("plant", sorted(PLANTS))
def test_a_run_with_plant_effects_is_the_array_routes_to_the_bit(plant: str, hold: bool) -> None:
    """A 2 s RK4 run of the adaptive CTCRC (fig. 16's Lambda = 20; p^(0) = 0; limits 1 N, 10 N m, below
    what this start asks, so that both act) gives the array route's states and inputs
    exactly, with the input held (fig. 16: the sample's z' reused at the first stage) and recomputed at
    every stage; friction keeps the loop on the array route."""
    from repro.integrators.fixed_step import RK4

    def run(float_route: bool):
        model = RTRobot()
        law = AdaptiveCTCRC(model, Sinusoid(w_s=1.0, w_e=0.5), Lambda=(20.0, 20.0),
                            Gamma=(1.0, 1.0, 1.0, 1.0))
        effects = PlantEffects(**{f.name: getattr(PLANTS[plant], f.name) for f in dataclasses.fields(
            PlantEffects) if f.init})  # a fresh noise table per run
        loop = ClosedLoop(model, law, effects)
        assert (loop.float_route is not None) == (plant != "friction")
        if not float_route:
            loop.float_route = None
        q0, qd0 = law.desired_state(0.0)
        x0 = loop.initial_state(0.0, q0, qd0)
        return RK4(dt=0.01, hold=hold).integrate(loop, x0, 0.0, 2.0)

    fast, arrays = run(True), run(False)
    assert fast.status == "ok" and fast.t_end == pytest.approx(2.0)
    np.testing.assert_array_equal(fast.x, arrays.x)
    np.testing.assert_array_equal(fast.u, arrays.u)
    if "saturation" in plant:
        assert np.any(np.abs(fast.u) == np.array([1.0, 10.0]), axis=0).all()  # the limits act
