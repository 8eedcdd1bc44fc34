"""A results folder whose inputs did not change is not written again (``<cache_dir>/reports/``).

A paper's folder (REPORT.md, metrics.json, figures/, data/, config/, SENSITIVITY.md) is a function of
its Plan's inputs and its Results. A stamp records, per folder, the digest of those inputs (the files
under ``conf/``, the paper's claims and notes, the command line but ``jobs=``, the ``repro`` source, the
dependencies' versions, and every run's content address, with which alternative readings the cache held)
and the sha256 of every file the folder held when it was written. When the inputs digest equals the stamp's,
every Result the run needs is in the cache, and the folder still holds exactly the stamped files, the
folder is current: the run reads no Result and writes nothing, and says so (``<folder>/: unchanged (...)``). A
changed input (a claim's tolerance, one run's config), a missing Result or an edited, added or removed
file of the folder is a rewrite. Partial runs (``experiment=``) are always written.

The Results themselves are not read for this: a folder is current when the Results it was written from
(content-addressed) are still the ones the plan asks for. A cache entry altered since is found, and
recomputed, on the next run that reads it.
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any, Mapping

from repro.cache import ResultCache, canonical, code_digest, dependencies_digest
from repro.plan import ROOT, Plan
from repro.plan_memo import conf_digest

_VERSION = 1


def _file_sha(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _bytes_sha(path: Path) -> str:
    try:
        return _file_sha(path)
    except OSError:
        return "absent"


def folder_files(folder: Path) -> dict[str, str]:
    """sha256 of every file under ``folder`` (relative POSIX paths)."""
    return {p.relative_to(folder).as_posix(): _file_sha(p) for p in sorted(folder.rglob("*")) if p.is_file()}


def _mpl_version() -> str:
    try:
        return metadata.version("matplotlib")
    except metadata.PackageNotFoundError:
        return "absent"


def _shaping(command: str) -> str:
    """The command line without ``jobs=``: how many processes ran is not an input of any result."""
    return " ".join(w for w in command.split(" ") if not w.startswith("jobs="))


def inputs_digest(plan: Plan, command: str, present: Mapping[str, bool]) -> str:
    """The digest of everything the paper's folder is written from (module docstring); ``present``:
    per lookup-only run (an alternative reading without ``sensitivity=true``), whether the cache holds
    its Result."""
    paper_dir = ROOT / "papers" / plan.key
    parts = {"conf": conf_digest(), "code": code_digest(), "dependencies": dependencies_digest(),
             "matplotlib": _mpl_version(), "claims": _bytes_sha(paper_dir / "claims.yaml"),
             "notes": _bytes_sha(paper_dir / "NOTES.md"), "command": _shaping(command),
             "selected": list(plan.selected), "sensitivity": plan.sensitivity,
             "runs": sorted([rid, run.role, run.cache_key().value, present.get(rid, True)]
                            for rid, run in plan.runs.items())}
    return hashlib.sha256(canonical(parts).encode()).hexdigest()


@dataclass(frozen=True)
class Stamp:
    """What a folder was written from, what it held, and what the run that wrote it concluded."""

    inputs: str
    files: dict[str, str]
    outcome: dict[str, Any]


class ReportStamps:
    """The stamps of results folders, under ``root/reports/`` (module docstring). Reading or writing
    one never fails a run: an unreadable stamp means the folder is written again."""

    def __init__(self, root: Path) -> None:
        self.root = Path(root) / "reports"

    def _path(self, folder: Path) -> Path:
        name = hashlib.sha256(str(Path(folder).resolve()).encode()).hexdigest()
        return self.root / f"{name}.json"

    def current(self, plan: Plan, command: str, cache: ResultCache, folder: Path) -> Stamp | None:
        """The folder's stamp when the folder is current for this plan (module docstring), else None."""
        if plan.partial:
            return None
        if not all(cache.holds(run.cache_key()) for run in plan.compute):
            return None
        try:
            data = json.loads(self._path(folder).read_text())
        except (OSError, ValueError):
            return None
        if not isinstance(data, dict) or data.get("version") != _VERSION:
            return None
        present = {run.id: cache.holds(run.cache_key()) for run in plan.lookup_only}
        if data.get("inputs") != inputs_digest(plan, command, present):
            return None
        try:
            if folder_files(Path(folder)) != data.get("files"):
                return None
        except OSError:
            return None
        return Stamp(str(data["inputs"]), dict(data["files"]), dict(data.get("outcome") or {}))

    def record(self, plan: Plan, command: str, cache: ResultCache, folder: Path,
               outcome: Mapping[str, Any]) -> None:
        """Stamp a folder just written (atomically; a failure only costs the next run a rewrite)."""
        if plan.partial:
            return
        present = {run.id: cache.holds(run.cache_key()) for run in plan.lookup_only}
        path = self._path(folder)
        try:
            data = {"version": _VERSION, "folder": str(Path(folder).resolve()),
                    "inputs": inputs_digest(plan, command, present), "files": folder_files(Path(folder)),
                    "outcome": dict(outcome)}
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=path.parent)
            with os.fdopen(fd, "w") as fh:
                json.dump(data, fh, indent=1, sort_keys=True)
            os.replace(tmp, path)
        except OSError:
            return


__all__ = ["ReportStamps", "Stamp", "folder_files", "inputs_digest"]
