"""The ``repro`` command: compose the paper's config, plan (check everything), run, report.

Plan, run and report meet only here: the plan (repro.plan) checks every input and lists the runs, the
runner (repro.runner) turns them into Results, the report (repro.report) reads the plan and the Results.

    repro paper=veldpaus1996                 # everything of one paper -> results/veldpaus1996/
    repro paper=veldpaus1996 experiment=fig4 # one experiment and the figures that use it
    repro -m paper=veldpaus1996 experiment=fig3 model.k=0.2,0.46,1,5   # a Hydra multirun
    repro paper=all                          # every paper, and results/README.md
"""

from __future__ import annotations

import functools
import os
import shlex
import signal
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Generator, Mapping

import hydra
import yaml
from hydra import compose
from hydra.core.hydra_config import HydraConfig
from hydra.errors import HydraException
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf.errors import OmegaConfBaseException

from repro import figure_jobs, report, table_store
from repro.cache import ResultCache
from repro.config.data import from_data
from repro.config.schema import register
from repro.errors import EXIT_BAD_INPUT, EXIT_INTERNAL, EXIT_INTERRUPTED, EXIT_OK, UserError, describe
from repro.figure_store import FigureStore
from repro.plan import Plan, make_plan
from repro.plan_memo import PlanMemo
from repro.preflight import check_overrides, check_syntax, check_writable, hydra_message, overrides_of
from repro.report_stamp import ReportStamps
from repro.results import Result
from repro.runner import DoneFn, FollowUp, Ran, execute, execute_all, jobs_for, worker_pool
from repro.sweep import RESULTS_POINTER, gather_interrupted, write_job_status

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


def _announce(planned: Plan) -> None:
    roles = {r: sum(run.role == r for run in planned.compute) for r in ("experiment", "control", "alternative")}
    _log(f"{planned.key}: {len(planned.selected)} experiment(s), {roles['control']} control run(s)"
         + (f", {roles['alternative']} alternative run(s)" if planned.sensitivity else ""))


def _done(progress: Progress) -> DoneFn:
    def done(run_id: str, res: Result, source: str, count: int, total: int) -> None:
        progress.clear()
        _log(f"  [{count}/{total}] {run_id}: {res.status} in {res.wall_s:.2f} s, {source}"
             + (f" ({res.message})" if res.message else ""))
    return done


def _command(task: list[str]) -> str:
    return "repro " + " ".join(shlex.quote(o) for o in task)


@dataclass(frozen=True)
class _Stores:
    """The stores of one command under ``cache_dir`` (all None with ``cache=false``), opened once: the
    Result cache reads its index once per process."""

    results: ResultCache | None
    stamps: ReportStamps | None
    figures: FigureStore | None

    @staticmethod
    def of(cfg: DictConfig) -> "_Stores":
        if not cfg.cache:
            return _Stores(None, None, None)
        root = Path(str(cfg.cache_dir))
        return _Stores(ResultCache(root), ReportStamps(root), FigureStore.beside(root))


def _report(cfg: DictConfig, task: list[str], planned: Plan, ran: Mapping[str, Ran],
            stores: _Stores) -> report.Outcome:
    """Write one paper's results folder and say what it holds; its figures are drawn in ``cfg.jobs``
    processes."""
    outcome = report.write(planned, {k: v.result for k, v in ran.items()},
                           {k: v.source for k, v in ran.items()}, Path(str(cfg.results_dir)), _command(task),
                           stores.figures, int(cfg.jobs))
    _say_report(planned, outcome)
    return outcome


def _say_report(planned: Plan, outcome: report.Outcome) -> None:
    """What a paper's report holds: the figures drawn and taken from the store, the claims' counts."""
    drawn = len(planned.figures) - len(outcome.figures_reused) - len(outcome.figures_failed)
    _log(f"figures: {drawn} drawn, {len(outcome.figures_reused)} unchanged (taken from the figure store)")
    _log(f"wrote {outcome.folder}/REPORT.md; claims: {report.summary_line(outcome.counts)}")
    _say_outcome(outcome)


def _say_outcome(outcome: report.Outcome) -> None:
    if outcome.claims_failed:
        _log(f"failing claims: {', '.join(outcome.claims_failed)} (causes in the report)")
    if outcome.experiments_not_ok:
        _log(f"experiments not as declared: {', '.join(outcome.experiments_not_ok)}")
    if outcome.figures_failed:
        _log(f"figures not drawn: {', '.join(outcome.figures_failed)} (errors in the report)")


def _unchanged(cfg: DictConfig, task: list[str], planned: Plan, stores: _Stores) -> report.Outcome | None:
    """The outcome of the paper's folder when it is current (:mod:`repro.report_stamp`), else None."""
    if stores.stamps is None or stores.results is None:
        return None
    folder = Path(str(cfg.results_dir)) / planned.key
    stamp = stores.stamps.current(planned, _command(task), stores.results, folder)
    if stamp is None:
        return None
    outcome = report.outcome_of(folder, stamp.outcome)
    if outcome is None:
        return None
    _log(f"{folder}/: unchanged (every input and Result as when it was written; nothing read or redrawn); "
         f"claims: {report.summary_line(outcome.counts)}")
    _say_outcome(outcome)
    return outcome


def _stamp(task: list[str], planned: Plan, outcome: report.Outcome, stores: _Stores) -> None:
    if stores.stamps is not None and stores.results is not None:
        stores.stamps.record(planned, _command(task), stores.results, outcome.folder,
                             report.outcome_record(outcome, planned.figures))


def run_paper(cfg: DictConfig, task: list[str]) -> report.Outcome:
    """Plan (every check), run (or take from the cache) and report one paper; a folder that is current
    is left as it is."""
    planned = make_plan(cfg, task)
    _announce(planned)
    stores = _Stores.of(cfg)
    unchanged = _unchanged(cfg, task, planned, stores)
    if unchanged is not None:
        return unchanged
    progress = Progress()
    ran = execute(planned, stores.results, int(cfg.jobs), progress, _done(progress))
    progress.clear()
    outcome = _report(cfg, task, planned, ran, stores)
    _stamp(task, planned, outcome, stores)
    return outcome


def _paper_config(cache: bool, cache_dir: str, overrides: list[str]) -> DictConfig:
    """The composed config of one paper of ``paper=all`` (from the plan memo when it holds it)."""
    if not cache:
        return compose(config_name="config", overrides=overrides)

    def composed(o: list[str]) -> dict:
        data = OmegaConf.to_container(compose(config_name="config", overrides=o), resolve=True)
        assert isinstance(data, dict)
        return data
    return from_data(PlanMemo(Path(cache_dir)).top_config(overrides, composed))


def _plan_of(job: tuple[str, bool, str, list[str], list[str]]) -> Plan:
    """One paper's plan of ``paper=all``: (key, cache, cache_dir, the task's overrides, the settings)."""
    key, cache, cache_dir, keep, settings = job
    task = [f"paper={key}", *keep]
    return make_plan(_paper_config(cache, cache_dir, [*task, *settings]), task)


def _plan_all(cfg: DictConfig, keep: list[str], settings: list[str]) -> list[Plan]:
    """Every paper's plan, in worker processes (one per core, ``jobs=``) when the cache is on: a cold
    plan builds every run's controller (veldpaus1996's periodic reference, the MPC compilations), 30 s
    of CPU one paper after another. The tables a plan builds reach the runs through the table store
    (beside the cache, so only with the cache on). A plan that fails raises here, in paper order."""
    jobs = [(key, bool(cfg.cache), str(cfg.cache_dir), keep, settings) for key in papers()]
    workers = jobs_for(int(cfg.jobs), len(jobs)) if cfg.cache else 1
    if workers <= 1:
        return [_plan_of(job) for job in jobs]
    with worker_pool(workers) as pool:
        return list(pool.map(_plan_of, jobs))


def run_all(cfg: DictConfig, task: list[str]) -> int:
    """Every paper: all of them planned first (every check of every paper before any work), their runs
    in one pool of workers, each paper's report as soon as its runs are done (its figures drawn in the
    same workers, ahead of the other papers' runs still queued; the rest of the folder in this process),
    then results/README.md; the worst exit status. Folders that are current are left as they are."""
    if cfg.experiment is not None:
        raise UserError("experiment= names an experiment of one paper; use it with paper=<key>")
    keep = [o for o in task if not o.startswith("paper=")]
    settings = [f"results_dir={cfg.results_dir}", f"cache={str(bool(cfg.cache)).lower()}",
                f"cache_dir={cfg.cache_dir}", f"sensitivity={str(bool(cfg.sensitivity)).lower()}",
                f"jobs={int(cfg.jobs)}", f"max_samples={int(cfg.max_samples)}"]
    plans, tasks = [], []
    codes: list[int] = []
    stores = _Stores.of(cfg)  # every paper's cache_dir is cfg's (settings above)
    for planned in _plan_all(cfg, keep, settings):
        paper_task = [f"paper={planned.key}", *keep]
        _announce(planned)
        unchanged = _unchanged(cfg, paper_task, planned, stores)  # cfg's folders are every paper's
        if unchanged is not None:
            codes.append(unchanged.exit_code)
            continue
        plans.append(planned)
        tasks.append(paper_task)

    def report_of(i: int, ran: dict[str, Ran]) -> FollowUp:
        """Paper i's report once its runs are done: its figures drawn in the workers, ahead of the
        other papers' runs still queued, then the rest of its folder here."""
        steps = report.writing(plans[i], {k: v.result for k, v in ran.items()},
                               {k: v.source for k, v in ran.items()}, Path(str(cfg.results_dir)),
                               _command(tasks[i]), stores.figures)
        writing.append(steps)
        order = figure_jobs.longest_first(next(steps))

        def then(drawn: list[tuple[bool, list[str]]]) -> None:
            progress.clear()
            outcome = report.finish(steps, {job.figure: out for job, out in zip(order, drawn)})
            _say_report(plans[i], outcome)
            _stamp(tasks[i], plans[i], outcome, stores)
            codes.append(outcome.exit_code)
        return FollowUp(tuple(functools.partial(figure_jobs.draw_one, job) for job in order), then)

    progress = Progress()
    writing: list[Generator[Any, Any, report.Outcome]] = []
    try:
        if plans:
            execute_all(plans, stores.results, int(cfg.jobs), progress, _done(progress), report_of)
    finally:  # a report cut short (Ctrl-C, a failure) leaves its folder as it was, at once
        for steps in writing:
            steps.close()
    progress.clear()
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
    check_writable(cfg)  # a folder that cannot be written is bad input, found before any work
    # the tables runs build before they start are kept beside the cache (repro.table_store)
    # (through the module: ``python -m repro.cli`` makes this module __main__, whose globals a sweep's
    # launcher pickles by value, and a ContextVar does not pickle)
    with table_store.using(table_store.TableStore.beside(Path(str(cfg.cache_dir))) if cfg.cache else None):
        if cfg.paper.key == "all":
            return run_all(cfg, task)
        return run_paper(cfg, task).exit_code


def _clear_progress_line() -> None:
    if sys.stderr.isatty():
        print("\r\033[K", end="", file=sys.stderr, flush=True)


def _say_error(code: int, message: str) -> None:
    """The one line that ends a failed run."""
    _clear_progress_line()
    prefix = "repro: " if code == EXIT_INTERNAL else "repro: error: "
    print(prefix + message, file=sys.stderr, flush=True)


def _outcome(exc: Exception) -> tuple[int, str]:
    """The exit status and one line for an exception that ended a run: a config that does not compose
    (``paper=all`` with an override one paper lacks) is bad input; see ``repro.errors.describe``."""
    if isinstance(exc, HydraException):
        return EXIT_BAD_INPUT, hydra_message(exc)
    return describe(exc)


def run_job(cfg: DictConfig) -> int:
    """One job of a multirun: its exit status, recorded with its reason in ``<job>/status.json`` for the
    gatherer. It never raises (but for Ctrl-C), so one bad job does not stop the sweep."""
    job_dir = Path(HydraConfig.get().runtime.output_dir)
    reason = ""
    try:
        code = run(cfg)
    except Exception as exc:  # noqa: BLE001 - recorded as the job's row; the other jobs still run
        code, reason = _outcome(exc)
        _say_error(code, f"job {HydraConfig.get().job.num}: {reason}")
    write_job_status(job_dir, code, reason)
    return code


@hydra.main(version_base=None, config_path=str(CONF_DIR), config_name="config")
def _hydra_main(cfg: DictConfig) -> int:
    if HydraConfig.get().mode == RunMode.MULTIRUN:
        return run_job(cfg)
    try:
        code = run(cfg)
    except Exception as exc:  # noqa: BLE001 - one line and its exit status (a bug: traceback to a file)
        code, message = _outcome(exc)
        _say_error(code, message)
    sys.exit(code)


def usage() -> str:
    """``repro --help``: usage, the papers, the common overrides, the exit codes, where to read more."""
    rows = []
    for key in papers():
        try:
            title = str((yaml.safe_load((CONF_DIR / "paper" / f"{key}.yaml").read_text()) or {})
                        .get("paper", {}).get("title", ""))
        except (OSError, yaml.YAMLError):
            title = ""
        rows.append(f"  {key:<20}{title[:70] + ('...' if len(title) > 70 else '')}")
    return "\n".join([
        "usage: repro [-m] [paper=<key>] [experiment=<id>] [<key>=<value> ...] [--cfg job] [--hydra-help]",
        "",
        "Reproduce a paper: run its experiments, draw its figures and check its claims against the paper;",
        "writes results/<key>/ (REPORT.md, figures/, metrics.json, data/, config/).",
        "",
        "papers (paper=<key>, default veldpaus1996; paper=all runs every one and writes results/README.md):",
        *rows,
        "",
        "common overrides:",
        "  experiment=<id>               one experiment and the figures that use it",
        "  model.k=1.0 integrator=rk4    any config value or group option (--cfg job shows them all)",
        "  sim.duration=<s>              a shorter or longer simulation",
        "  results_dir=<dir>             where results/<key>/ is written (default results)",
        "  cache=false, cache_dir=<dir>  recompute everything; move the Result cache (.repro-cache)",
        "  sensitivity=true              also every claim under each declared alternative reading",
        "  jobs=<n>, max_samples=<n>     runs in parallel (0: one per core); the bound on sim.duration/dt",
        "  -m model.k=0.2,1,5            a sweep (Hydra multirun): sweep.csv and sweep.png per sweep",
        "  -m hydra/launcher=fork        ... run its jobs in parallel (Linux; joblib anywhere; submitit_local,",
        "                                slurm: clusters)",
        "",
        "exit status:",
        "  0    every experiment ran as expected and every claim holds",
        "  1    the run completed; some claim differs from the paper (each, and why, in the report)",
        "  2    bad input: a config error, an unknown key or value, a folder that cannot be written",
        "  3    an experiment diverged or failed unexpectedly, or a figure could not be drawn",
        "  4    an internal error (a bug): one line, and the file where the traceback was saved",
        "  130  interrupted (Ctrl-C)",
        "  a sweep exits with the status of its worst job.",
        "",
        f"more: {CONF_DIR.parent / 'README.md'} (Use, A sweep, A cluster); --hydra-help for Hydra's help.",
    ])


#: Hydra flags after which the command line is not a run to check first
_NOT_A_RUN = ("hydra_help", "shell_completion", "info", "config_path", "config_name", "config_dir",
              "experimental_rerun")


def main() -> None:
    """Console entry point: every outcome is an exit status of repro.errors and at most one line."""
    if not CONF_DIR.is_dir():
        sys.exit(f"repro: error: no config folder at {CONF_DIR}; install the repository in editable "
                 "mode (pip install -e .)")
    try:
        overrides, flags = overrides_of(sys.argv[1:])
        if flags.get("help"):
            print(usage())
            sys.exit(EXIT_OK)
        modes = [f"--{m}" for m in ("run", "multirun", "cfg", "info", "shell_completion") if flags.get(m)]
        if len(modes) > 1:
            raise UserError(f"{' and '.join(modes)} cannot be given together: choose one")
        register()
        if not any(flags.get(f) for f in _NOT_A_RUN):
            if flags.get("multirun"):  # every job of a sweep composes before the first starts
                check_overrides(CONF_DIR, overrides, True)
            else:  # hydra.main composes a single run itself; its errors are mapped below (exit 2)
                check_syntax(overrides)
        # Hydra then raises instead of printing its own report and exiting 1; the cases are mapped below
        os.environ["HYDRA_FULL_ERROR"] = "1"
        _hydra_main()
    except BrokenPipeError:  # stdout closed early (repro --cfg job | head): quietly, as a shell would
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        sys.exit(128 + 13)
    except KeyboardInterrupt:
        _clear_progress_line()
        signal.signal(signal.SIGINT, signal.SIG_IGN)  # a second Ctrl-C does not cut the table short
        gathered = gather_interrupted()
        print("repro: interrupted" + ("" if gathered is None else
                                      f"; the sweep's {gathered} job(s) so far gathered in sweep.csv"),
              file=sys.stderr, flush=True)
        sys.exit(EXIT_INTERRUPTED)
    except (HydraException, OmegaConfBaseException) as exc:
        _say_error(EXIT_BAD_INPUT, hydra_message(exc))
        sys.exit(EXIT_BAD_INPUT)
    except Exception as exc:  # noqa: BLE001 - one line and its exit status (a bug: traceback to a file)
        code, message = describe(exc)
        _say_error(code, message)
        sys.exit(code)


if __name__ == "__main__":
    main()
