"""What a plan composed before, kept beside the Result cache (``<cache_dir>/plans/``), so that a warm plan
composes nothing.

A composition (Hydra's defaults list, the schemas' type checks, the overrides set on a copy) is a pure
function of the files under ``conf/``, the ``repro`` source, the dependencies' versions and the override
list. A record holds, for one paper and one command line, every run config the plan composed as plain
resolved data with its content address, and every override list that failed to compose with its error
(an alternative reading that names a key another experiment lacks fails the same way each time). The
record's name is the digest of those inputs, so any change of one is a new record; a record is written
atomically and carries the sha256 of its entries, checked on read (an altered or truncated record is
ignored, and the plan composes again).

The paper-level configs of ``paper=all`` (one Hydra composition per paper) are kept the same way
(:meth:`PlanMemo.top_config`).
"""

from __future__ import annotations

import hashlib
import json
import os
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable, Mapping

from repro.cache import canonical, code_digest, dependencies_digest

CONF_DIR = Path(__file__).resolve().parents[1] / "conf"
_VERSION = 1


@lru_cache(maxsize=1)
def conf_digest() -> str:
    """Digest of every file under ``conf/`` (path and content): what Hydra composes from."""
    h = hashlib.sha256()
    for path in sorted(p for p in CONF_DIR.rglob("*") if p.is_file()):
        h.update(path.relative_to(CONF_DIR).as_posix().encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def memo_name(*parts: Any) -> str:
    """The record name of a composition context: conf files, code, dependencies and ``parts``."""
    return hashlib.sha256(canonical({"conf": conf_digest(), "code": code_digest(),
                                     "dependencies": dependencies_digest(), "parts": list(parts)})
                          .encode()).hexdigest()


def _sha(entries: Mapping[str, Any]) -> str:
    return hashlib.sha256(canonical(entries).encode()).hexdigest()


class PlanMemo:
    """Records under ``root/plans/<name>.json`` (module docstring). Reading or writing one never fails a
    run: an unreadable record is a miss, a record that cannot be written is not kept."""

    def __init__(self, root: Path) -> None:
        self.root = Path(root) / "plans"

    def _path(self, name: str) -> Path:
        return self.root / f"{name}.json"

    def load(self, name: str) -> dict[str, Any]:
        """The record's entries (empty when absent, unreadable or not matching its checksum)."""
        try:
            data = json.loads(self._path(name).read_text())
        except (OSError, ValueError):
            return {}
        if not isinstance(data, dict) or data.get("version") != _VERSION:
            return {}
        entries = data.get("entries")
        if not isinstance(entries, dict) or data.get("sha256") != _sha(entries):
            return {}
        return entries

    def save(self, name: str, entries: Mapping[str, Any]) -> None:
        """Write the record atomically (a failure is ignored: the memo only saves work)."""
        path = self._path(name)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=path.parent)
            with os.fdopen(fd, "w") as fh:
                json.dump({"version": _VERSION, "sha256": _sha(entries), "entries": entries}, fh,
                          separators=(",", ":"))
            os.replace(tmp, path)
        except OSError:
            return

    def top_config(self, overrides: list[str], compose: Callable[[list[str]], dict[str, Any]]
                   ) -> dict[str, Any]:
        """The resolved top-level config of ``overrides``: from the record, or ``compose(overrides)``
        (plain resolved data) and then recorded."""
        name = memo_name("top", overrides)
        entries = self.load(name)
        if "config" in entries:
            return entries["config"]
        config = compose(overrides)
        self.save(name, {"config": config})
        return config


__all__ = ["CONF_DIR", "PlanMemo", "conf_digest", "memo_name"]
