"""Tables a run builds before it starts, computed once per content address and kept beside the Result
cache (``<cache_dir>/tables/``).

veldpaus1996's periodic reference (a boundary-value problem and Newton shooting on the reference
equation, some 50,000 evaluations of it) is the same for every run, declaration and sweep job with the same
model and trajectory. :func:`stored` keeps such a table under the digest of its name, its inputs (their
``repr``: frozen dataclasses of floats, which print exactly), the source and the dependencies. A table is
one float array, written atomically with the sha256 of its bytes and verified on read; a file that is
missing, altered or unreadable is recomputed (and a failure to write costs nothing but the saving). The
array read back is the array written, bit for bit, so a run gives the same Result with or without it.

The store in use is the command's (:data:`TABLES`, set by the command line from ``cache_dir``; none with
``cache=false`` or in library use unless set), and forked workers inherit it.
"""

from __future__ import annotations

import hashlib
import io
import os
import tempfile
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterator

import numpy as np

from repro.cache import code_digest, dependencies_digest


@dataclass(frozen=True)
class TableStore:
    """Float arrays under ``root/<key[:2]>/<key>.npy`` (a sha256 line, then the array in .npy format)."""

    root: Path

    @staticmethod
    def beside(cache_dir: Path) -> "TableStore":
        """The store of a Result cache folder."""
        return TableStore(Path(cache_dir) / "tables")

    @staticmethod
    def key(name: str, inputs: str) -> str:
        """The content address of the table ``name`` of ``inputs`` under this source and dependencies."""
        text = "\0".join((name, inputs, code_digest(), dependencies_digest()))
        return hashlib.sha256(text.encode()).hexdigest()

    def _path(self, key: str) -> Path:
        return self.root / key[:2] / f"{key}.npy"

    def get(self, key: str) -> np.ndarray | None:
        """The stored array, or None (missing, altered or unreadable)."""
        try:
            raw = self._path(key).read_bytes()
            check, _, body = raw.partition(b"\n")
            if hashlib.sha256(body).hexdigest().encode() != check:
                return None
            table = np.load(io.BytesIO(body), allow_pickle=False)
        except (OSError, ValueError):
            return None
        return table if table.dtype == np.float64 else None

    def put(self, key: str, table: np.ndarray) -> None:
        """Store ``table`` (atomically; a failure is ignored)."""
        buffer = io.BytesIO()
        np.save(buffer, np.asarray(table, dtype=np.float64), allow_pickle=False)
        body = buffer.getvalue()
        path = self._path(key)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=path.parent)
            with os.fdopen(fd, "wb") as fh:
                fh.write(hashlib.sha256(body).hexdigest().encode() + b"\n" + body)
            os.replace(tmp, path)
        except OSError:
            return


#: the store of the running command (None: every table is computed)
TABLES: ContextVar[TableStore | None] = ContextVar("TABLES", default=None)


@contextmanager
def using(store: TableStore | None) -> Iterator[None]:
    """Make ``store`` the store of the code run inside (None: compute every table)."""
    token = TABLES.set(store)
    try:
        yield
    finally:
        TABLES.reset(token)


def stored(name: str, inputs: str, compute: Callable[[], np.ndarray]) -> np.ndarray:
    """The table ``name`` of ``inputs``: from the command's store, else ``compute()`` (then stored)."""
    store = TABLES.get()
    if store is None:
        return compute()
    key = store.key(name, inputs)
    found = store.get(key)
    if found is not None:
        return found
    table = np.asarray(compute(), dtype=np.float64)
    store.put(key, table)
    return table
