"""The ``repro`` command: compose the paper's config, plan (check everything), run, report.

Plan, run and report meet only here: the plan (repro.plan) checks every input and lists the runs, the
runner (repro.runner) turns them into Results, the report (repro.report) reads the plan and the Results.

    repro paper=veldpaus1996                 # everything of one paper -> results/veldpaus1996/
    repro paper=veldpaus1996 experiment=fig4 # one experiment and the figures that use it
    repro -m paper=veldpaus1996 experiment=fig3 model.k=0.2,0.46,1,5   # a Hydra multirun
    repro paper=all                          # every paper, and results/README.md
"""

from __future__ import annotations

import shlex
import sys
import time
from pathlib import Path

import hydra
from hydra import compose
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, open_dict

from repro import report
from repro.cache import ResultCache
from repro.config.schema import register
from repro.errors import UserError
from repro.plan import make_plan
from repro.results import Result
from repro.runner import execute
from repro.sweep import RESULTS_POINTER

CONF_DIR = Path(__file__).resolve().parents[1] / "conf"


def _log(message: str) -> None:
    print(f"[repro] {message}", file=sys.stderr, flush=True)


class Progress:
    """Simulated time of the running experiment on one terminal line (silent when not a terminal)."""

    def __init__(self, every_s: float = 0.5) -> None:
        self.enabled = sys.stderr.isatty()
        self.every_s = every_s
        self._last = 0.0

    def __call__(self, name: str, t: float) -> None:
        """Report that experiment ``name`` has reached simulated time ``t``."""
        now = time.monotonic()
        if self.enabled and now - self._last >= self.every_s:
            self._last = now
            print(f"\r[repro]   {name}: t = {t:.2f} s ", end="", file=sys.stderr, flush=True)

    def clear(self) -> None:
        """Erase the progress line."""
        if self.enabled:
            print("\r\033[K", end="", file=sys.stderr, flush=True)


def papers() -> list[str]:
    """The paper keys of conf/paper/ (``all`` is not one)."""
    return sorted(p.stem for p in (CONF_DIR / "paper").glob("*.yaml") if p.stem != "all")


def run_paper(cfg: DictConfig, task: list[str]) -> report.Outcome:
    """Plan (every check), run (or take from the cache) and report one paper."""
    planned = make_plan(cfg, task)
    roles = {r: sum(run.role == r for run in planned.compute) for r in ("experiment", "control", "alternative")}
    _log(f"{planned.key}: {len(planned.selected)} experiment(s), {roles['control']} control run(s)"
         + (f", {roles['alternative']} alternative run(s)" if planned.sensitivity else ""))
    cache = ResultCache(Path(str(cfg.cache_dir))) if cfg.cache else None
    progress = Progress()

    def done(run_id: str, res: Result, source: str, count: int, total: int) -> None:
        progress.clear()
        _log(f"  [{count}/{total}] {run_id}: {res.status} in {res.wall_s:.2f} s, {source}"
             + (f" ({res.message})" if res.message else ""))

    ran = execute(planned, cache, int(cfg.jobs), progress, done)
    progress.clear()
    command = "repro " + " ".join(shlex.quote(o) for o in task)
    outcome = report.write(planned, {k: v.result for k, v in ran.items()},
                           {k: v.source for k, v in ran.items()}, Path(str(cfg.results_dir)), command)
    _log(f"wrote {outcome.folder}/REPORT.md; claims: {report.summary_line(outcome.counts)}")
    if outcome.claims_failed:
        _log(f"failing claims: {', '.join(outcome.claims_failed)} (causes in the report)")
    if outcome.experiments_not_ok:
        _log(f"experiments not as declared: {', '.join(outcome.experiments_not_ok)}")
    if outcome.figures_failed:
        _log(f"figures not drawn: {', '.join(outcome.figures_failed)} (errors in the report)")
    return outcome


def run_all(cfg: DictConfig, task: list[str]) -> int:
    """Every paper in turn (each plans before it runs), then results/README.md; the worst exit status."""
    if cfg.experiment is not None:
        raise UserError("experiment= names an experiment of one paper; use it with paper=<key>")
    keep = [o for o in task if not o.startswith("paper=")]
    settings = [f"results_dir={cfg.results_dir}", f"cache={str(bool(cfg.cache)).lower()}",
                f"cache_dir={cfg.cache_dir}", f"sensitivity={str(bool(cfg.sensitivity)).lower()}",
                f"jobs={int(cfg.jobs)}", f"max_samples={int(cfg.max_samples)}"]
    codes = []
    for key in papers():
        paper_cfg = compose(config_name="config", overrides=[f"paper={key}", *keep, *settings])
        codes.append(run_paper(paper_cfg, [f"paper={key}", *keep]).exit_code)
    index = report.write_index(Path(str(cfg.results_dir)), papers())
    _log(f"wrote {index}")
    return max(codes, default=0)


def run(cfg: DictConfig) -> int:
    """Run the selected paper (or all of them); the exit status (0: all ran, no claim failed)."""
    hc = HydraConfig.get()
    task = list(hc.overrides.task)
    if hc.mode == RunMode.MULTIRUN:
        # each job writes its own results: inside its job folder, or <results_dir>/<job number> when the
        # user gave one (jobs sharing one folder would overwrite each other); the gatherer finds either
        job_dir = Path(hc.runtime.output_dir)
        given = any(o.startswith("results_dir=") for o in task)
        with open_dict(cfg):
            cfg.results_dir = str(Path(str(cfg.results_dir)) / str(hc.job.num) if given
                                  else job_dir / "results")
            cfg.jobs = 1  # the launcher parallelises the jobs
        job_dir.mkdir(parents=True, exist_ok=True)
        (job_dir / RESULTS_POINTER).write_text(str(Path(str(cfg.results_dir)).resolve()) + "\n")
    if cfg.paper.key == "all":
        return run_all(cfg, task)
    return run_paper(cfg, task).exit_code


@hydra.main(version_base=None, config_path=str(CONF_DIR), config_name="config")
def _hydra_main(cfg: DictConfig) -> int:
    try:
        code = run(cfg)
    except UserError as exc:
        print(f"repro: error: {exc}", file=sys.stderr)
        sys.exit(2)
    if HydraConfig.get().mode == RunMode.RUN:
        sys.exit(code)
    return code


def main() -> None:
    """Console entry point."""
    if not CONF_DIR.is_dir():
        sys.exit(f"repro: error: no config folder at {CONF_DIR}; install the repository in editable "
                 "mode (pip install -e .)")
    register()
    _hydra_main()


if __name__ == "__main__":
    main()
