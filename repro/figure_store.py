"""Drawn figures kept beside the Result cache (``<cache_dir>/figures/``), content-addressed like the
Results: a figure whose declaration, runs (their content addresses), code and dependencies did not change
is copied, not redrawn (drawing is most of a warm run's time).

An entry is the PNG and a JSON record with the figure's notes (captions) and the PNG's sha256, checked on
read: a truncated or altered entry is a miss and the figure is drawn again. Writes are atomic; a failure
to read or write costs nothing but the saving.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import tempfile
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path
from typing import Any, Mapping

from repro.cache import CacheKey, canonical, code_digest, dependency_versions


def figure_key(figure_id: str, spec: Mapping[str, Any], runs: Mapping[str, CacheKey]) -> str:
    """The content address of a figure: its id and declaration, the content addresses of the Results it
    draws, the package's code and the dependencies (matplotlib's version among them)."""
    try:
        mpl = metadata.version("matplotlib")
    except metadata.PackageNotFoundError:
        mpl = "absent"
    text = canonical({"figure": figure_id, "spec": dict(spec), "runs": {n: k.value for n, k in runs.items()},
                      "code": code_digest(), "dependencies": dependency_versions(), "matplotlib": mpl})
    return hashlib.sha256(text.encode()).hexdigest()


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


@dataclass(frozen=True)
class FigureStore:
    """Figures by content address (module docstring)."""

    root: Path

    @staticmethod
    def beside(cache_dir: Path) -> "FigureStore":
        """The store of a Result cache folder."""
        return FigureStore(Path(cache_dir) / "figures")

    def _paths(self, key: str) -> tuple[Path, Path]:
        folder = self.root / key[:2]
        return folder / f"{key}.png", folder / f"{key}.json"

    def get(self, key: str, dest: Path) -> list[str] | None:
        """Copy the stored figure to ``dest`` and return its notes; None (and ``dest`` untouched) when
        there is no intact entry."""
        png, record = self._paths(key)
        try:
            data = json.loads(record.read_text())
            notes = data["notes"]
            if not isinstance(notes, list) or _sha256(png) != data["sha256"]:
                return None
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=dest.parent)
            os.close(fd)
            shutil.copyfile(png, tmp)
            os.replace(tmp, dest)
        except (OSError, ValueError, KeyError, TypeError):
            return None
        return [str(n) for n in notes]

    def put(self, key: str, drawn: Path, notes: list[str]) -> None:
        """Keep a drawn figure and its notes (atomically: the PNG first, the record that vouches for it
        last)."""
        png, record = self._paths(key)
        try:
            png.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=png.parent)
            os.close(fd)
            shutil.copyfile(drawn, tmp)
            os.replace(tmp, png)
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=png.parent)
            with os.fdopen(fd, "w") as fh:
                json.dump({"notes": list(notes), "sha256": _sha256(png)}, fh)
            os.replace(tmp, record)
        except OSError:
            return
