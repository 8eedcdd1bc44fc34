"""Search of the sinusoid family for the desired trajectory of Tenbult (1993), scored by the printed axes.

    python -m repro.papers.tenbult1993.trajectory_search [skip] > /tmp/search.tsv

Runs, per candidate (A_s, A_e, w), the experiments that carry the criteria of
``repro.papers.tenbult1993.trajectory_criteria`` (figs. 4, 6, 8, 12, 14 over the 20 s of their e_r and u
panels, the saturated fig. 16 over its 50 s) with the trajectory overridden, and prints one row per
candidate: the criteria's values, the number violated and the sum of violations. No claim is evaluated.
"""

from __future__ import annotations

import itertools
import sys

from hydra import compose, initialize_config_dir
from hydra.core.global_hydra import GlobalHydra

from repro.config.schema import CONF_DIR, register
from repro.models.rt_robot import RTRobot
from repro.plan import make_plan
from repro.results import Result
from repro.runner import run_one
from repro.trajectories.sinusoid import Sinusoid

from .trajectory_criteria import E_R_RUNS, ESTIMATE_RUN, INPUT_RUNS, PANEL_END, rank_key, score

AMPLITUDES_S = (0.1, 0.25, 0.5)  # [m]
AMPLITUDES_E = (0.25, 0.5, 1.0)  # [rad]
# [rad/s], the same for q_s and q_e; w = 1.5 and 2 were measured in the first pass (|M| 2.5e3 and 1.7e5
# N m on fig. 4, far past every input axis) and are left out to keep the search within the machine's time
FREQUENCIES = (0.5, 0.7, 1.0)
CH4_FORM = (0.1, 0.5, 0.2, 0.1)  # (4.2): A_t, w_t, A_r, w_r


def _run(experiment: str, overrides: list[str]) -> Result:
    task = ["paper=tenbult1993", *overrides]
    if GlobalHydra.instance().is_initialized():
        GlobalHydra.instance().clear()
    with initialize_config_dir(config_dir=str(CONF_DIR), version_base=None):
        cfg = compose(config_name="config", overrides=[*task, f"experiment={experiment}", "cache=false"])
        plan = make_plan(cfg, task)
    return run_one(plan.runs[experiment])


def candidate(a_s: float, w_s: float, a_e: float, w_e: float) -> list[str]:
    traj = [f"trajectory.A_s={a_s}", f"trajectory.w_s={w_s}", f"trajectory.A_e={a_e}", f"trajectory.w_e={w_e}"]
    results = {e: _run(e, [*traj, f"sim.duration={PANEL_END}"]) for e in sorted({*E_R_RUNS, *INPUT_RUNS})}
    results[ESTIMATE_RUN] = _run(ESTIMATE_RUN, [*traj, "sim.duration=50.0"])
    crit = score(results, Sinusoid(A_s=a_s, w_s=w_s, A_e=a_e, w_e=w_e), RTRobot())
    n_bad, total, _ = rank_key(crit)
    return [f"{a_s}", f"{w_s}", f"{a_e}", f"{w_e}", *(f"{c.value:.4g}" for c in crit), str(n_bad), f"{total:.4g}"]


def main(skip: int = 0) -> None:
    """Print the table; ``skip`` leaves out the first candidates (a resumed search)."""
    register()
    header = ["A_s", "w_s", "A_e", "w_e", *(f"e_r {e}" for e in E_R_RUNS), *(f"input {e}" for e in INPUT_RUNS),
              "p_hat max fig16_saturation", "-p_hat min fig16_saturation", "excitation", "violated", "sum"]
    print("\t".join(header), flush=True)
    grid = [(a_s, w, a_e, w) for a_s, a_e, w in itertools.product(AMPLITUDES_S, AMPLITUDES_E, FREQUENCIES)]
    for i, cand in enumerate([*grid, CH4_FORM]):
        if i < skip:
            continue
        print("\t".join(candidate(*cand)), flush=True)
        print(f"candidate {i + 1}/{len(grid) + 1} done", file=sys.stderr, flush=True)


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 0)
