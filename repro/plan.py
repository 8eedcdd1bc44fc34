"""The plan stage: a composed paper config and the command line in, every run to do out, all checked.

Before any simulation the plan

- expands the paper's experiments (bases, grids) and selects the ones asked for;
- composes each run (the experiment's overrides, then the command line's, then a control's or an
  alternative's) and builds every part of it through its kind's ``declare``, so a bad value fails here
  with the key named, and learns the columns and scalars its Result will carry;
- bounds the work (samples = sim.duration / integrator.dt, at most ``max_samples``);
- checks every claim (its experiments exist, its metric and arguments, the signals and scalars it reads
  are declared), every figure (its kind is registered, its experiments and signals exist) and every
  negative control (it must change an input of the claim's experiments) and assumption.

Each input error raises :class:`repro.errors.UserError` with a one-line message naming the key.
"""

from __future__ import annotations

import copy
import json
import math
import os
import tempfile
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

from hydra import compose
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.errors import HydraException, InstantiationException
from omegaconf import DictConfig, OmegaConf, open_dict
from omegaconf.errors import OmegaConfBaseException

from repro.cache import CacheKey, canonical, code_digest, dependencies_digest
from repro.claims import Claim, load_claims
from repro.config.data import from_data
from repro.errors import UserError
from repro.metrics import metric_inputs
from repro.plan_memo import PlanMemo, memo_name
from repro.plotting import panel_runs
from repro.registry import Declared, get_experiment_kind, get_figure_kind

ROOT = Path(__file__).resolve().parents[1]
#: command-line keys that select what to run or where to write, not what an experiment is
RUN_KEYS = ("experiment", "results_dir", "cache", "cache_dir", "sensitivity", "jobs", "max_samples")
EXPECTS = ("ok", "diverged")


def override_key(override: str) -> str:
    """The key of a Hydra override string (``+a.b=1`` -> ``a.b``)."""
    return override.split("=", 1)[0].lstrip("+~")


def merge_overrides(first: Iterable[str], then: Iterable[str]) -> list[str]:
    """Overrides with the later ones replacing earlier ones of the same key, order kept."""
    merged: dict[str, str] = {}
    for o in list(first) + list(then):
        merged.pop(override_key(o), None)
        merged[override_key(o)] = o
    return list(merged.values())


def user_overrides(task_overrides: Iterable[str]) -> list[str]:
    """The command-line overrides that shape experiments (not hydra.*, paper or the run keys)."""
    return [o for o in task_overrides
            if not override_key(o).startswith("hydra") and override_key(o) not in (*RUN_KEYS, "paper")]


# --- experiments: bases and grids -----------------------------------------------------------------
@dataclass(frozen=True)
class Experiment:
    """An experiment after bases and grids are expanded."""

    id: str
    kind: str
    overrides: tuple[str, ...]
    description: str
    expect: str = "ok"
    group: str | None = None  # the grid it belongs to
    grid: tuple[tuple[str, Any], ...] = ()  # its grid values (key, value)


def _fmt(value: Any) -> str:
    return f"{value:g}" if isinstance(value, float) else str(value)


def _override(key: str, value: Any) -> str:
    if isinstance(value, (list, tuple)):
        return f"{key}=[{','.join(_fmt(v) for v in value)}]"
    return f"{key}={_fmt(value) if isinstance(value, float) else value}"


def expand_experiments(paper: DictConfig) -> tuple[dict[str, Experiment], dict[str, list[str]]]:
    """The paper's runnable experiments (bases resolved, grids expanded) and its grids (name -> ids)."""
    specs = {str(k): v for k, v in paper.experiments.items()}

    def resolve(name: str, chain: tuple[str, ...] = ()) -> tuple[str | None, list[str], str | None]:
        if name in chain:
            raise UserError(f"paper.experiments.{name}.base: a cycle ({' -> '.join(chain + (name,))})")
        if name not in specs:
            raise UserError(f"paper.experiments.{chain[-1]}.base: unknown experiment {name!r}; "
                            f"the paper has: {', '.join(specs)}")
        spec = specs[name]
        kind, overrides, expect = None, [], None
        if spec.base is not None:
            kind, overrides, expect = resolve(str(spec.base), chain + (name,))
        overrides = merge_overrides(overrides, [str(o) for o in spec.overrides])
        return (spec.kind or kind), overrides, (spec.expect or expect)

    experiments: dict[str, Experiment] = {}
    grids: dict[str, list[str]] = {}
    for name, spec in specs.items():
        if spec.abstract:
            continue
        kind, overrides, expect = resolve(name)
        expect = expect or "ok"
        if expect not in EXPECTS:
            raise UserError(f"paper.experiments.{name}.expect must be one of {EXPECTS}, got {expect!r}")
        grid = {str(k): list(v) for k, v in (spec.grid or {}).items()}
        if not grid:
            experiments[name] = Experiment(name, kind or "simulate", tuple(overrides), str(spec.description),
                                           expect)
            continue
        combos: list[list[tuple[str, Any]]] = [[]]
        for key, values in grid.items():
            if not values:
                raise UserError(f"paper.experiments.{name}.grid.{key}: an empty list of values")
            combos = [c + [(key, v)] for c in combos for v in values]
        members = []
        for combo in combos:
            if spec.id:
                member = str(spec.id)
                for key, value in combo:
                    member = member.replace("{" + key + "}", _fmt(value))
            else:
                member = "_".join([name] + [_fmt(v) for _, v in combo])
            if member in experiments or member in specs:
                raise UserError(f"paper.experiments.{name}.grid: the run id {member!r} is taken")
            description = str(spec.description)
            for key, value in combo:
                description = description.replace("{" + key + "}", _fmt(value))
            merged = merge_overrides(overrides, [_override(k, v) for k, v in combo])
            experiments[member] = Experiment(member, kind or "simulate", tuple(merged), description, expect,
                                             name, tuple(combo))
            members.append(member)
        grids[name] = members
    return experiments, grids


def expand_ids(names: Iterable[str], experiments: Mapping[str, Experiment], grids: Mapping[str, list[str]],
               where: str) -> list[str]:
    """Experiment ids with grid names replaced by their members; UserError for an unknown one."""
    out: list[str] = []
    for name in names:
        if name in grids:
            out.extend(m for m in grids[name] if m not in out)
        elif name in experiments:
            if name not in out:
                out.append(name)
        else:
            raise UserError(f"{where}: unknown experiment {name!r}; the paper has: "
                            f"{', '.join([*experiments, *grids])}")
    return out


# --- runs ----------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Run:
    """One composed run: an experiment, or an experiment under a control or an alternative reading."""

    id: str  # "fig3", "fig3@control:rigid", "fig3@alt:k_units/si"
    experiment: str
    kind: str
    #: the run's composed config, resolved, as plain data (no ``paper`` node); read, never changed
    config: Mapping[str, Any]
    expect: str = "ok"
    grid: tuple[tuple[str, Any], ...] = ()
    role: str = "experiment"  # "experiment", "control" or "alternative"
    overrides: tuple[str, ...] = ()  # the experiment's own (bases and grid expanded)
    #: the content address, computed once (resolving a config costs ~10 ms and a plan asks often)
    key: CacheKey | None = field(default=None, compare=False, repr=False)

    @cached_property
    def cfg(self) -> DictConfig:
        """The config as an OmegaConf node, built on first use (a warm plan's runs are mostly never run;
        a worker process gets the plain data)."""
        return from_data(dict(self.config))

    def resolved(self) -> dict[str, Any]:
        """The run's resolved config without the run keys, with the experiment's override list."""
        data = {k: v for k, v in self.config.items() if k not in (*RUN_KEYS, "paper")}
        data["overrides"] = list(self.overrides)
        return data

    def cache_key(self) -> CacheKey:
        """The content address of the run's Result (memoised: a Run's config is not changed after it is
        built)."""
        if self.key is None:
            object.__setattr__(self, "key", CacheKey.of(self.experiment, self.resolved()))
        assert self.key is not None
        return self.key

    def __getstate__(self) -> dict[str, Any]:
        # to a worker: the plain data only (the OmegaConf node, when built, is rebuilt there)
        return {k: v for k, v in self.__dict__.items() if k != "cfg"}


def _cause(exc: BaseException) -> str:
    while isinstance(exc, InstantiationException) and exc.__cause__ is not None:
        exc = exc.__cause__
    text = str(exc).strip().splitlines()
    first = text[0] if text else type(exc).__name__
    return first if isinstance(exc, (ValueError, UserError)) else f"{type(exc).__name__}: {first}"


_PARSER = OverridesParser.create()
#: config groups: an override of one (``integrator=rk4``) needs a full composition
_GROUPS = ("model", "controller", "integrator", "trajectory", "paper", "hydra")


def _is_value(override: str) -> bool:
    """A plain ``a.b=value`` override of an existing key (no group choice, addition or deletion)."""
    if override.startswith(("+", "~")) or "=" not in override:
        return False
    key = override.split("=", 1)[0]
    if "/" in key or "@" in key:  # a nested group or a package
        return False
    return "." in key and key.split(".", 1)[0] not in ("hydra", "paper") or \
        ("." not in key and key not in _GROUPS and key not in RUN_KEYS)


class _Composer:
    """Composes and declares runs once per distinct override list (memoised)."""

    def __init__(self, key: str, experiments: Mapping[str, Experiment], extra: list[str],
                 max_samples: int, store: DeclarationStore | None = None, memo: PlanMemo | None = None) -> None:
        self.key = key
        self.experiments = experiments
        self.extra = extra
        self.max_samples = max_samples
        self.store = store
        self._cfg: dict[tuple[str, tuple[str, ...]], DictConfig] = {}
        self._declared: dict[str, Declared] = {}
        self._groups: dict[tuple[str, ...], DictConfig] = {}
        self._memo = memo
        self._memo_name = memo_name("runs", key, list(extra)) if memo is not None else ""
        #: composed run configs (plain resolved data, content address) and compositions that failed
        self._records: dict[str, dict[str, Any]] = memo.load(self._memo_name) if memo is not None else {}
        self._loaded = len(self._records)
        self._runs: dict[str, tuple[dict[str, Any], CacheKey]] = {}

    def compose(self, name: str, more: tuple[str, ...] = (), where: str = "") -> DictConfig:
        """The composed config of experiment ``name`` under ``more``; UserError naming ``where``."""
        try:
            return self._typed(name, more)
        except (HydraException, OmegaConfBaseException) as exc:
            raise UserError(f"{where or 'experiment ' + repr(name)}: {_cause(exc)}") from None

    def _typed(self, name: str, more: tuple[str, ...]) -> DictConfig:
        key = (name, more)
        if key not in self._cfg:
            self._cfg[key] = self._values_on(name, more) if more and all(map(_is_value, more)) \
                else self._split(name, more)
        return self._cfg[key]

    def _merged(self, name: str, more: tuple[str, ...]) -> list[str]:
        exp = self.experiments[name]
        return merge_overrides([f"paper={self.key}", *exp.overrides], [*self.extra, *more])

    def _compose(self, name: str, more: tuple[str, ...]) -> DictConfig:
        """Hydra's composition of the merged override list: the reference the fast paths equal (with its
        ``paper`` node, which the runs' configs leave to the Plan)."""
        return compose(config_name="config", overrides=self._merged(name, more))

    def _split(self, name: str, more: tuple[str, ...]) -> DictConfig:
        """Hydra composes the group choices (memoised: most experiments of a paper share them), and the
        value overrides are set on a copy in their order, as Hydra applies them after the defaults (equal
        to :meth:`_compose`, tested for every experiment of every paper; a composition costs ~0.5 s)."""
        merged = self._merged(name, more)
        groups = tuple(o for o in merged if not _is_value(o))
        if groups not in self._groups:
            base = compose(config_name="config", overrides=list(groups))
            with open_dict(base):
                # the paper's declarations are the Plan's (Plan.paper), not part of a run: without them a
                # run's config is a tenth of the size, and so is every copy of it
                base.pop("paper")
            self._groups[groups] = base
        return self._set(self._groups[groups], [o for o in merged if _is_value(o)])

    def _values_on(self, name: str, more: tuple[str, ...]) -> DictConfig:
        """The experiment's composed config with value overrides set on a copy: what Hydra's compose of
        the merged override list gives (the same parser, the schema's types and key checks), without a
        full composition per control or alternative (tested against compose)."""
        return self._set(self._typed(name, ()), more)

    @staticmethod
    def _set(base: DictConfig, overrides: Iterable[str]) -> DictConfig:
        cfg = copy.deepcopy(base)
        for override in overrides:
            parsed = _PARSER.parse_override(override)
            OmegaConf.update(cfg, parsed.key_or_group, parsed.value(), merge=False)
        return cfg

    def record(self, name: str, more: tuple[str, ...] = (), where: str = "") -> tuple[dict[str, Any], CacheKey]:
        """The resolved config (plain data) and content address of experiment ``name`` under ``more``:
        from the plan memo, or composed (and recorded, failures too: the same UserError each time)."""
        exp = self.experiments[name]
        rkey = canonical([name, list(exp.overrides), list(more)])
        if rkey not in self._runs:
            entry = self._records.get(rkey)
            if entry is None:
                try:
                    cfg = self._typed(name, more)
                except (HydraException, OmegaConfBaseException) as exc:
                    entry = self._records[rkey] = {"error": _cause(exc)}
                    raise UserError(f"{where or 'experiment ' + repr(name)}: {entry['error']}") from None
                data = OmegaConf.to_container(cfg, resolve=True)
                assert isinstance(data, dict)
                key = Run(name, name, exp.kind, data, overrides=exp.overrides).cache_key()
                entry = self._records[rkey] = {"config": data, "key": key.config}
            if "error" in entry:
                raise UserError(f"{where or 'experiment ' + repr(name)}: {entry['error']}")
            self._runs[rkey] = (entry["config"], CacheKey(str(entry["key"]), code_digest(),
                                                          dependencies_digest()))
        return self._runs[rkey]

    def run(self, run_id: str, name: str, more: tuple[str, ...], role: str, where: str) -> Run:
        """The Run of experiment ``name`` under the overrides ``more`` (:meth:`record`)."""
        exp = self.experiments[name]
        data, key = self.record(name, more, where)
        return Run(run_id, name, exp.kind, data, exp.expect, exp.grid, role, exp.overrides, key)

    def save(self) -> None:
        """Keep what this plan composed for the next one (when it composed anything new)."""
        if self._memo is not None and len(self._records) > self._loaded:
            self._memo.save(self._memo_name, self._records)

    def declare(self, run: Run, where: str) -> Declared:
        key = run.cache_key()
        digest = key.config
        if digest not in self._declared:
            try:
                kind = get_experiment_kind(run.kind)
            except KeyError as exc:
                raise UserError(f"paper.experiments.{run.experiment}.kind: {exc.args[0]}") from None
            self._check_work(run.config, where)
            known = self.store.get(key) if self.store is not None else None
            if known is not None:  # built before from this very config, code and dependencies
                self._declared[digest] = known
                return known
            try:
                self._declared[digest] = kind.declare(run.cfg)
            except UserError:
                raise
            except Exception as exc:  # noqa: BLE001 - any failure to build a part is bad input
                raise UserError(f"{where}: {_cause(exc)}") from None
            if self.store is not None:
                self.store.put(key, self._declared[digest])
        return self._declared[digest]

    def _check_work(self, cfg: Mapping[str, Any], where: str) -> None:
        duration = float(cfg["sim"]["duration"])
        if not (math.isfinite(duration) and duration > 0):
            raise UserError(f"{where}: sim.duration must be finite and > 0, got {cfg['sim']['duration']}")
        integrator = cfg.get("integrator")
        if integrator is None or integrator.get("dt") is None:
            return
        dt = float(integrator["dt"])
        if not (math.isfinite(dt) and dt > 0):
            raise UserError(f"{where}: integrator.dt must be finite and > 0, got {integrator['dt']}")
        samples = duration / dt
        if samples > self.max_samples:
            raise UserError(f"{where}: sim.duration / integrator.dt = {samples:.3g} samples, more than "
                            f"max_samples={self.max_samples} (raise max_samples= to run it anyway)")


class DeclarationStore:
    """What a run declares, kept beside the Result cache (``<cache_dir>/declared/``) under the run's
    content address: a config that built before, with the same code and dependencies, builds again, so a
    warm plan need not rebuild every controller (a periodic BVP, an MPC compilation). Unreadable entries
    are ignored, writes are atomic, and a failure to write costs nothing but the saving."""

    def __init__(self, root: Path) -> None:
        self.root = Path(root) / "declared"

    def _path(self, key: CacheKey) -> Path:
        return self.root / key.value[:2] / f"{key.value}.json"

    def get(self, key: CacheKey) -> Declared | None:
        """The stored declaration, or None."""
        try:
            data = json.loads(self._path(key).read_text())
            return Declared(frozenset(data["columns"]), frozenset(data["scalars"]))
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def put(self, key: CacheKey, declared: Declared) -> None:
        """Store a declaration (atomically; a failure is ignored)."""
        path = self._path(key)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=path.parent)
            with os.fdopen(fd, "w") as fh:
                json.dump({"columns": sorted(declared.columns), "scalars": sorted(declared.scalars)}, fh)
            os.replace(tmp, path)
        except OSError:
            return


# --- assumptions ----------------------------------------------------------------------------------------
@dataclass(frozen=True)
class Assumption:
    """An unprinted or ambiguous input (DESIGN.md, "Assumptions")."""

    id: str
    text: str
    reading: str
    why: str
    alternatives: tuple[tuple[str, tuple[str, ...]], ...]


def load_assumptions(paper: DictConfig) -> list[Assumption]:
    """The paper's ``paper.assumptions``, checked."""
    out = []
    node = paper.get("assumptions")
    raw = OmegaConf.to_container(node, resolve=True) if node else {}
    assert isinstance(raw, dict)
    for aid, spec in raw.items():
        where = f"paper.assumptions.{aid}"
        if not isinstance(spec, dict):
            raise UserError(f"{where}: an assumption is {{text, reading, why, alternatives}}")
        unknown = set(spec) - {"text", "reading", "why", "alternatives"}
        if unknown:
            raise UserError(f"{where}: unknown fields {sorted(unknown)}")
        alts = spec.get("alternatives") or {}
        if not isinstance(alts, dict) or not alts:
            raise UserError(f"{where}.alternatives: at least one alternative reading {{id: [overrides]}}")
        pairs = []
        for alt, overrides in alts.items():
            if not isinstance(overrides, list) or not overrides or not all(isinstance(o, str) for o in overrides):
                raise UserError(f"{where}.alternatives.{alt}: a non-empty list of override strings")
            pairs.append((str(alt), tuple(overrides)))
        out.append(Assumption(str(aid), str(spec.get("text", "")), str(spec.get("reading", "")),
                              str(spec.get("why", "")), tuple(pairs)))
    return out


@dataclass(frozen=True)
class IntegrationCheck:
    """``paper.integration_check``: one alternative of a declared assumption (a more accurate integration)
    whose overrides every other alternative reading is also run under. A cell of the sensitivity matrix
    whose status differs between the two integrations is decided by the integration, not by the reading."""

    assumption: str
    alternative: str
    overrides: tuple[str, ...]

    @property
    def id(self) -> str:
        """"<assumption>/<alternative>"."""
        return f"{self.assumption}/{self.alternative}"


def load_integration_check(paper: DictConfig, assumptions: Sequence[Assumption]) -> IntegrationCheck | None:
    """The paper's ``paper.integration_check`` (None when it declares none), checked against its
    assumptions."""
    named = paper.get("integration_check")
    if named is None:
        return None
    where = "paper.integration_check"
    aid, _, alt = str(named).partition("/")
    for a in assumptions:
        if a.id == aid:
            for alt_id, overrides in a.alternatives:
                if alt_id == alt:
                    return IntegrationCheck(aid, alt, overrides)
    known = [f"{a.id}/{alt_id}" for a in assumptions for alt_id, _ in a.alternatives]
    raise UserError(f"{where}: {named!r} is not an alternative of a declared assumption; one of {known}")


# --- the plan ---------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class ClaimPlan:
    """How one claim is judged: its runs, and the runs of each control and each alternative reading
    (and of each alternative under the paper's integration check, when it declares one)."""

    claim: Claim
    runs: dict[str, str]  # experiment -> run id
    controls: dict[str, dict[str, str]] = field(default_factory=dict)  # control id -> experiment -> run
    alternatives: dict[tuple[str, str], dict[str, str]] = field(default_factory=dict)  # (a, alt) -> ...
    checked: dict[tuple[str, str], dict[str, str]] = field(default_factory=dict)  # (a, alt) -> ... checked


@dataclass(frozen=True)
class Plan:
    """Everything a paper run will do, checked before any work."""

    key: str
    paper: DictConfig  # the composed paper node (title, citation, experiments, figures)
    experiments: dict[str, Experiment]  # every runnable experiment of the paper
    grids: dict[str, list[str]]
    selected: tuple[str, ...]  # the experiments this run runs
    runs: dict[str, Run]  # every run: the selected experiments, their controls and alternatives
    declared: dict[str, Declared]  # experiment id -> what its Result carries (selected ones)
    claims: tuple[Claim, ...]
    judged: dict[str, ClaimPlan]  # claims whose experiments all run
    figures: dict[str, dict[str, Any]]  # figure id -> its spec, grids expanded (figures this run draws)
    figure_reads: dict[str, frozenset[str] | None]  # figure id -> columns it reads (None: any)
    assumptions: tuple[Assumption, ...]
    sensitivity: bool
    partial: bool
    integration_check: IntegrationCheck | None = None

    def __getstate__(self) -> dict[str, Any]:
        """For a plan made in a worker process (``paper=all``): the paper node as plain data (the
        structured-config types it is checked against are made at run time and do not pickle)."""
        state = dict(self.__dict__)
        state["paper"] = OmegaConf.to_container(self.paper, resolve=True)
        return state

    def __setstate__(self, state: dict[str, Any]) -> None:
        self.__dict__.update({**state, "paper": from_data(state["paper"])})

    @property
    def compute(self) -> list[Run]:
        """The runs to compute (alternative readings only with sensitivity=true)."""
        return [r for r in self.runs.values() if self.sensitivity or r.role != "alternative"]

    @property
    def lookup_only(self) -> list[Run]:
        """The runs taken from the cache when there, never computed (alternatives without sensitivity)."""
        return [r for r in self.runs.values() if not self.sensitivity and r.role == "alternative"]


def _checked_run(composer: "_Composer", runs: dict[str, Run], check: IntegrationCheck, name: str,
                 alt_run: str, alt_overrides: tuple[str, ...], where: str, sensitivity: bool) -> str:
    """The run of experiment ``name`` under an alternative (``alt_overrides``; none when the alternative
    does not touch it, whose run is then ``alt_run`` = ``name``) and the integration check: the check's
    own alternative run when the reading does not touch it, the alternative's run when the check does not
    (an integrator without the check's keys, such as a fixed step)."""
    run_id = f"{name}@alt:{alt_run.partition('@alt:')[2]}+{check.id}" if alt_overrides else f"{name}@alt:{check.id}"
    try:
        run = composer.run(run_id, name, alt_overrides + check.overrides, "alternative", where)
    except UserError:
        return alt_run  # the check is about a part this experiment does not have
    if run.cache_key().config == runs[alt_run].cache_key().config:
        return alt_run
    if sensitivity:
        composer.declare(run, where)
    runs.setdefault(run.id, run)
    return run.id


def _claims_path(key: str) -> Path:
    return ROOT / "papers" / key / "claims.yaml"


def make_plan(cfg: DictConfig, task_overrides: Iterable[str]) -> Plan:
    """Check everything and list the runs of one paper (module docstring)."""
    key = str(cfg.paper.key)
    paper = cfg.paper
    experiments, grids = expand_experiments(paper)
    if cfg.experiment is None:
        selected = list(experiments)
    else:
        selected = expand_ids([str(cfg.experiment)], experiments, grids, "experiment")
    store = DeclarationStore(Path(str(cfg.cache_dir))) if cfg.cache else None
    memo = PlanMemo(Path(str(cfg.cache_dir))) if cfg.cache else None
    composer = _Composer(key, experiments, user_overrides(task_overrides), int(cfg.max_samples), store, memo)
    runs: dict[str, Run] = {}
    declared: dict[str, Declared] = {}
    for name in selected:
        run = composer.run(name, name, (), "experiment", "")
        declared[name] = composer.declare(run, f"experiment {name!r}")
        runs[name] = run

    try:
        claims = load_claims(_claims_path(key)) if _claims_path(key).exists() else []
    except (OSError, ValueError) as exc:
        raise UserError(f"papers/{key}/claims.yaml: {exc}") from None
    assumptions = load_assumptions(paper)
    check = load_integration_check(paper, assumptions)
    judged: dict[str, ClaimPlan] = {}
    applied: set[tuple[str, str]] = set()  # the alternatives that compose for some claim's experiment
    for claim in claims:
        where = f"papers/{key}/claims.yaml: claim {claim.id!r}"
        names = expand_ids(claim.experiments, experiments, grids, f"{where}: experiments")
        if claim.status == "not-reproducible":
            continue
        if not names:
            raise UserError(f"{where}: experiments: name the experiments the metric reads")
        try:
            inputs = metric_inputs(str(claim.metric), claim.args)
        except ValueError as exc:
            raise UserError(f"{where}: {exc}") from None
        read = expand_ids(inputs.experiments, experiments, grids, f"{where}: args")
        stray = [e for e in read if e not in names]
        if stray:
            raise UserError(f"{where}: the metric reads {stray}, which experiments: does not list")
        if not all(n in runs for n in names):
            continue  # a partial run: not evaluated in this run
        for name in read or names:
            missing = [s for s in inputs.signals if s not in declared[name].columns]
            if missing:
                raise UserError(f"{where}: experiment {name!r} has no column {missing}; it declares "
                                f"{', '.join(sorted(declared[name].columns))}")
            absent = [s for s in inputs.scalars if s not in declared[name].scalars]
            if absent:
                raise UserError(f"{where}: experiment {name!r} has no scalar {absent}; it declares "
                                f"{', '.join(sorted(declared[name].scalars))}")
        cplan = ClaimPlan(claim, {n: n for n in names})
        for control in claim.controls:
            cwhere = f"{where}: control {control.id!r}"
            mapping = {}
            changed = False
            for name in names:
                run = composer.run(f"{name}@control:{control.id}", name, control.overrides, "control",
                                   cwhere)
                changed |= run.cache_key().config != runs[name].cache_key().config
                composer.declare(run, cwhere)
                runs.setdefault(run.id, run)
                mapping[name] = run.id
            if not changed:
                raise UserError(f"{cwhere}: {list(control.overrides)} changes no input of "
                                f"{', '.join(names)}; a control must change what the claim reads")
            cplan.controls[control.id] = mapping
        for assumption in assumptions:
            for alt, overrides in assumption.alternatives:
                awhere = f"paper.assumptions.{assumption.id}.alternatives.{alt}"
                mapping = {}
                for name in names:
                    try:
                        run = composer.run(f"{name}@alt:{assumption.id}/{alt}", name, overrides,
                                           "alternative", awhere)
                    except UserError:
                        # the reading is about a part this experiment does not have (a key of another
                        # controller): it does not touch it; an alternative that touches no experiment of
                        # the paper is refused below
                        mapping[name] = name
                        continue
                    applied.add((assumption.id, alt))
                    if run.cache_key().config == runs[name].cache_key().config:
                        mapping[name] = name  # the alternative does not touch this experiment
                        continue
                    if cfg.sensitivity:
                        composer.declare(run, awhere)
                    runs.setdefault(run.id, run)
                    mapping[name] = run.id
                cplan.alternatives[(assumption.id, alt)] = mapping
                if check is not None and assumption.id != check.assumption:
                    cplan.checked[(assumption.id, alt)] = {
                        name: _checked_run(composer, runs, check, name, mapping[name],
                                           overrides if mapping[name] != name else (), awhere, cfg.sensitivity)
                        for name in names}
        judged[claim.id] = cplan

    if cfg.experiment is None:
        for assumption in assumptions:
            for alt, overrides in assumption.alternatives:
                if judged and (assumption.id, alt) not in applied:
                    composer.record(selected[0], overrides, f"paper.assumptions.{assumption.id}.alternatives.{alt}")
    figures: dict[str, dict[str, Any]] = {}
    reads: dict[str, frozenset[str] | None] = {}
    for fid, spec_node in paper.figures.items():
        fid = str(fid)
        where = f"paper.figures.{fid}"
        spec = OmegaConf.to_container(spec_node, resolve=True)
        assert isinstance(spec, dict)
        try:
            kind = get_figure_kind(str(spec.get("kind", "panels")))
        except KeyError as exc:
            raise UserError(f"{where}.kind: {exc.args[0]}") from None
        if "experiments" not in spec or not spec["experiments"]:
            raise UserError(f"{where}.experiments: name the experiments the figure reads")
        spec["experiments"] = expand_ids(spec["experiments"], experiments, grids, f"{where}.experiments")
        for i, panel in enumerate(spec.get("panels") or []):
            if panel.get("runs"):
                panel["runs"] = expand_ids(panel["runs"], experiments, grids, f"{where}.panels[{i}].runs")
        names = panel_runs(spec)
        try:
            columns = kind.reads(spec) if kind.reads is not None else None
        except (KeyError, ValueError, TypeError) as exc:
            raise UserError(f"{where}: {_cause(exc)}") from None
        reads[fid] = columns
        if not any(n in selected for n in names):
            continue
        for name in names:
            if columns is not None and name in declared:
                missing = sorted(columns - declared[name].columns)
                if missing:
                    raise UserError(f"{where}: experiment {name!r} has no column {missing}")
        figures[fid] = spec
    composer.save()
    return Plan(key, paper, experiments, grids, tuple(selected), runs, declared, tuple(claims), judged,
                figures, reads, tuple(assumptions), bool(cfg.sensitivity), cfg.experiment is not None, check)
