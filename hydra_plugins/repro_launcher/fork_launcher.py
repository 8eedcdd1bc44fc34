"""``hydra/launcher=fork``: a sweep's jobs in worker processes forked from this one (Linux).

Hydra's joblib launcher starts loky workers, fresh interpreters that import Hydra, repro and its
dependencies again before their first job (about 1.4 s on this machine, for a sweep whose jobs take a few
seconds each). Forked workers start with everything this process has imported and composed. Each job is
what Hydra's own launchers make of it: its config composed from the sweep's overrides
(``load_sweep_config``), its ``hydra.job.id`` and ``num``, then ``hydra.core.utils.run_job`` in the
worker, whose JobReturn comes back here; the jobs are independent and deterministic, so a job gives in a
worker what it gives in a serial sweep. Ctrl-C reaches this process only (the workers ignore it) and
stops the workers (:func:`repro.runner.worker_pool`).

Only where ``fork`` exists (Linux; macOS has it but its system libraries are not safe to fork); elsewhere
use ``hydra/launcher=joblib``.
"""

from __future__ import annotations

import dataclasses
import logging
import multiprocessing
from pathlib import Path
from typing import Sequence

from hydra.core.hydra_config import HydraConfig
from hydra.core.utils import JobReturn, configure_log, filter_overrides, run_job, setup_globals
from hydra.plugins.launcher import Launcher
from hydra.types import HydraContext, TaskFunction
from omegaconf import DictConfig, OmegaConf, open_dict

log = logging.getLogger(__name__)


class ForkLauncher(Launcher):
    """The sweep's jobs in ``n_jobs`` forked workers (0: one per core), in the order Hydra gives them."""

    def __init__(self, n_jobs: int = 0) -> None:
        super().__init__()
        if not isinstance(n_jobs, int) or isinstance(n_jobs, bool) or n_jobs < 0:
            raise ValueError(f"hydra.launcher.n_jobs must be a whole number >= 0 (0: one per core), got {n_jobs!r}")
        if "fork" not in multiprocessing.get_all_start_methods():
            raise ValueError("hydra/launcher=fork needs the 'fork' start method (Linux); use hydra/launcher=joblib")
        self.n_jobs = n_jobs
        self.config: DictConfig | None = None
        self.task_function: TaskFunction | None = None
        self.hydra_context: HydraContext | None = None

    def setup(self, *, hydra_context: HydraContext, task_function: TaskFunction, config: DictConfig) -> None:
        self.config = config
        self.hydra_context = hydra_context
        self.task_function = task_function

    def launch(self, job_overrides: Sequence[Sequence[str]], initial_job_idx: int) -> Sequence[JobReturn]:
        """Run the jobs (module docstring); their JobReturns in the order of ``job_overrides``."""
        from repro.runner import jobs_for, worker_pool  # on use: Hydra imports every plugin at start-up

        setup_globals()
        assert self.config is not None and self.hydra_context is not None and self.task_function is not None
        configure_log(self.config.hydra.hydra_logging, self.config.hydra.verbose)
        sweep_dir = Path(str(self.config.hydra.sweep.dir))
        sweep_dir.mkdir(parents=True, exist_ok=True)
        workers = jobs_for(self.n_jobs, len(job_overrides))
        log.info(f"Launching {len(job_overrides)} jobs on {workers} forked workers, sweep output dir: {sweep_dir}")
        jobs = [(initial_job_idx + i, list(overrides)) for i, overrides in enumerate(job_overrides)]
        for idx, overrides in jobs:
            log.info(f"\t#{idx} : {' '.join(filter_overrides(overrides))}")
        if workers <= 1:
            return [self._run(idx, overrides) for idx, overrides in jobs]
        _ACTIVE[0] = self  # what the forked workers read (a launcher's context does not pickle)
        try:
            with worker_pool(workers) as pool:
                return list(pool.map(_run_in_worker, jobs))
        finally:
            _ACTIVE[0] = None

    def _run(self, idx: int, overrides: list[str]) -> JobReturn:
        """One job, as Hydra's basic launcher runs it."""
        assert self.config is not None and self.hydra_context is not None and self.task_function is not None
        sweep_config = self.hydra_context.config_loader.load_sweep_config(self.config, overrides)
        with open_dict(sweep_config):
            sweep_config.hydra.job.id = f"{sweep_config.hydra.job.name}_{idx}"
            sweep_config.hydra.job.num = idx
        HydraConfig.instance().set_config(sweep_config)
        ret = run_job(hydra_context=self.hydra_context, task_function=self.task_function, config=sweep_config,
                      job_dir_key="hydra.sweep.dir", job_subdir_key="hydra.sweep.subdir")
        configure_log(self.config.hydra.hydra_logging, self.config.hydra.verbose)
        return ret


#: the launcher whose jobs the forked workers run (set by ForkLauncher.launch before they fork)
_ACTIVE: list[ForkLauncher | None] = [None]


def _run_in_worker(job: tuple[int, list[str]]) -> JobReturn:
    launcher = _ACTIVE[0]
    assert launcher is not None, "a fork launcher's job outside its workers"
    setup_globals()
    return _portable(launcher._run(*job))


def _portable(ret: JobReturn) -> JobReturn:
    """The JobReturn with its configs as plain DictConfigs: the composed ones hold the schema's
    structured-config classes, made at run time, which do not pickle (loky's cloudpickle copes). What the
    sweeper reads of it (status, return value, overrides) is unchanged."""
    return dataclasses.replace(ret, cfg=_plain(ret.cfg), hydra_cfg=_plain(ret.hydra_cfg))


def _plain(cfg: DictConfig | None) -> DictConfig | None:
    return None if cfg is None else OmegaConf.create(OmegaConf.to_container(cfg, resolve=False))
