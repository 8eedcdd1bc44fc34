"""Checks before any work: the command line composes, and the output folders can be written.

``check_overrides`` composes a sweep's overrides with Hydra's compose API, as ``hydra.main`` is about to
(every job, before the first starts: the first in full, the others' swept values applied to a copy of it
by Hydra's own override step where they are plain values); a single run's are only parsed
(``check_syntax``), since ``hydra.main`` composes them at once and the command line maps its errors the
same way. Both turn Hydra's and OmegaConf's multi-line errors
into one ``UserError`` line that names the key: ``model.k=abc``, ``model.kk=1``, ``~model.k``,
``integrator=nosuch``, ``cache=maybe``, ``experiment=fig3,fig4`` without ``-m`` all exit 2 before any
work. ``check_writable`` refuses a ``results_dir`` (and, with the cache on, a ``cache_dir``) that cannot be
written, before the experiments run rather than after.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING, Iterable

from omegaconf import DictConfig
from omegaconf.errors import ConfigAttributeError, ConfigKeyError

from repro.errors import UserError, one_line

if TYPE_CHECKING:
    from hydra.core.override_parser.types import Override

#: a sweep with more jobs than this is checked value by value (each swept value once) instead of job by job
MAX_JOBS_CHECKED = 16

_NOISE = ("object_type=", "reference_type=", "See https://", "Set the environment variable HYDRA_FULL_ERROR",
          "To append to your config use", "full_key:")


def hydra_message(exc: BaseException) -> str:
    """One line from a Hydra/OmegaConf error and its cause: what is wrong, the key, what exists."""
    cause = exc.__cause__ if exc.__cause__ is not None else exc
    key = getattr(cause, "full_key", None)
    if key and str(cause).strip():
        first = str(cause).strip().splitlines()[0].rstrip(".")
        message = f"{key}: {first}"
        parent = getattr(cause, "parent_node", None)
        if isinstance(cause, (ConfigAttributeError, ConfigKeyError)) and parent is not None:
            where = key.rpartition(".")[0] or "the config"
            try:
                keys = [str(k) for k in parent.keys() if not str(k).startswith("_")]
            except Exception:  # noqa: BLE001 - the listing is a courtesy
                keys = []
            if keys:
                message = f"{key}: no such key; {where} has: {', '.join(keys)}"
        return one_line(message)
    return _generic_message(exc)


def _generic_message(exc: BaseException) -> str:
    parts: list[str] = []
    key = None
    seen = set()
    for e in (exc, exc.__cause__):
        if e is None or id(e) in seen:
            continue
        seen.add(id(e))
        text = str(e).split("Config search path:")[0]
        lines = [ln.strip() for ln in text.splitlines()]
        i = 0
        while i < len(lines):
            line = lines[i]
            i += 1
            if line.startswith("full_key:"):
                key = key or line.split(":", 1)[1].strip()
            if not line or line.startswith(_NOISE):
                continue
            if line.startswith("Available options in") and line.endswith(":"):
                options = []
                while i < len(lines) and lines[i] and not lines[i].endswith(":"):
                    options.append(lines[i])
                    i += 1
                group = line[len("Available options in"):].strip(" ':")
                parts.append(f"{group} has: {', '.join(options)}")
                continue
            parts.append(line.rstrip("."))
    message = "; ".join(p for p in parts if p)
    if key and key not in message:
        message += f" (key {key})"
    return one_line(message)


def _parse(overrides: list[str]) -> list:
    """Hydra's parsed overrides; an unparsable one is refused, named."""
    from hydra.core.override_parser.overrides_parser import OverridesParser
    from hydra.errors import HydraException

    parser = OverridesParser.create()
    parsed = []
    for o in overrides:
        try:
            parsed.extend(parser.parse_overrides([o]))
        except HydraException as exc:
            first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise UserError(f"cannot parse the override {o!r}: {first} (https://hydra.cc/docs/advanced/"
                            "override_grammar/basic/)") from None
    return parsed


def jobs_to_check(overrides: list[str], multirun: bool) -> list[list[str]]:
    """The override lists to compose: the single run's, or the jobs of a sweep (every job when there are
    at most ``MAX_JOBS_CHECKED``, otherwise each swept value once, the other keys at their first value)."""
    parsed = _parse(overrides)
    if not multirun:
        return [overrides]
    from hydra._internal.core_plugins.basic_sweeper import BasicSweeper
    from hydra.errors import HydraException

    try:
        jobs = [job for batch in BasicSweeper.split_arguments(parsed, None) for job in batch]
    except HydraException as exc:
        raise UserError(hydra_message(exc)) from None
    if len(jobs) <= MAX_JOBS_CHECKED:
        return jobs
    columns = list(zip(*jobs))
    first = list(jobs[0])
    checks: list[list[str]] = []
    for i, column in enumerate(columns):
        for value in dict.fromkeys(column):
            job = first[:i] + [value] + first[i + 1:]
            if job not in checks:
                checks.append(job)
    return checks


def check_syntax(overrides: list[str]) -> None:
    """Every override parses (a UserError naming the one that does not); what a single run checks before
    ``hydra.main``, which then composes them itself and whose errors are mapped the same way."""
    _parse(overrides)


def check_overrides(conf_dir: Path, overrides: list[str], multirun: bool, config_name: str = "config") -> None:
    """Compose ``overrides`` (each job of a sweep) as ``hydra.main`` will; a UserError naming the key and
    what exists when one does not compose.

    A sweep's jobs differ only in their swept values: the first job is composed by Hydra, and the values
    in which another job differs from it are applied to a copy by Hydra's own override step (what its
    compose does after the defaults) when they are plain values (not a group, ``hydra.*``, a dict,
    ``+``/``~``, nor a key another override also sets). Any other job, and any job that step refuses, is
    composed in full, so that a refusal and its message are always those of Hydra's compose (a 4-value
    sweep: 0.3 s instead of 1 s; Hydra's sweeper still composes each job once more before the first
    starts)."""
    from hydra import compose, initialize_config_dir
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException

    jobs = jobs_to_check(overrides, multirun)
    first: tuple[list[str], DictConfig] | None = None
    with initialize_config_dir(str(conf_dir), version_base=None):
        for job in jobs:
            if first is not None and _values_apply(*first, job):
                continue
            try:
                cfg = compose(config_name=config_name, overrides=job, return_hydra_config=True)
            except (HydraException, OmegaConfBaseException) as exc:
                prefix = f"sweep job {' '.join(job)}: " if multirun and len(jobs) > 1 else ""
                raise UserError(prefix + hydra_message(exc)) from None
            first = first or (job, cfg)


def _values_apply(first: list[str], composed: DictConfig, job: list[str]) -> bool:
    """Whether the overrides in which ``job`` differs from the first job ``first`` (composed: ``composed``)
    are plain values that Hydra's override step applies to a copy of ``composed`` without an error; False:
    compose the job in full."""
    import copy

    from hydra._internal.config_loader_impl import ConfigLoaderImpl
    from hydra.core.override_parser.types import ValueType
    from hydra.errors import HydraException
    from omegaconf.errors import OmegaConfBaseException

    if len(job) != len(first):
        return False
    differ = [i for i in range(len(job)) if job[i] != first[i]]
    parsed = _parse([job[i] for i in differ])
    others = [job[i].split("=", 1)[0].lstrip("+~") for i in range(len(job)) if i not in differ]
    groups = set(composed.hydra.runtime.choices.keys())

    def plain(override: Override) -> bool:
        key = str(override.key_or_group)
        overlaps = any(k == key or k.startswith(key + ".") or key.startswith(k + ".") for k in others)
        return (override.value_type is ValueType.ELEMENT and override.package is None
                and not (override.is_delete() or override.is_add() or override.is_force_add())
                and not isinstance(override.value(), dict) and not key.startswith("hydra")
                and "/" not in key and key not in groups and not overlaps)

    if not all(plain(o) for o in parsed):
        return False
    try:
        ConfigLoaderImpl._apply_overrides_to_config(parsed, copy.deepcopy(composed))
    except (HydraException, OmegaConfBaseException):
        return False
    return True


def check_writable_dir(key: str, path: str | Path) -> None:
    """A UserError naming ``key`` unless ``path`` is a directory this process can create files in, or
    can be created (its nearest existing ancestor is such a directory). Nothing is left behind."""
    target = Path(os.path.expanduser(str(path)))
    existing = target
    while not os.path.lexists(existing) and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        what = "is not a directory" if existing == target else f"cannot be created: {existing} is not a directory"
        raise UserError(f"{key}={path} {what}")
    try:
        with tempfile.TemporaryFile(dir=existing, prefix=".repro-write-check-"):
            pass
    except OSError as exc:
        where = "" if existing == target else f" (in {existing})"
        raise UserError(f"{key}={path} is not writable{where}: {exc.strerror or exc}") from None


def check_writable(cfg: DictConfig) -> None:
    """``results_dir``, and ``cache_dir`` when the cache is on, can be written (before any work)."""
    check_writable_dir("results_dir", str(cfg.results_dir))
    if cfg.get("cache"):
        try:
            check_writable_dir("cache_dir", str(cfg.cache_dir))
        except UserError as exc:
            raise UserError(f"{exc}; give another cache_dir, or cache=false") from None


def overrides_of(argv: Iterable[str]) -> tuple[list[str], dict]:
    """Hydra's reading of a command line: the overrides and the flags (``hydra.main``'s own parser)."""
    from hydra._internal.utils import get_args_parser

    args, _ = get_args_parser().parse_known_args(list(argv))
    return list(args.overrides or []), vars(args)


