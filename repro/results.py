"""Results: data (a DataFrame of time series plus scalars) and how they are stored.

Figures and claims read Results only; re-plotting never re-simulates. A results folder is replaced
atomically: everything is written into a sibling temporary folder which is then swapped in, so an
interrupted run leaves the previous results whole; writers of one folder take turns (a lock file beside
it).
"""

from __future__ import annotations

import ctypes
import errno
import json
import math
import os
import secrets
import shutil
import sys
import zipfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

try:
    import fcntl
except ImportError:  # not POSIX: writers are not serialized
    fcntl = None  # type: ignore[assignment]


@dataclass(frozen=True)
class Result:
    """The outcome of one experiment.

    ``data`` holds time series (a ``t`` column [s] first), ``scalars`` named numbers; ``status`` is
    ``ok``, ``diverged`` (stopped at ``sim_s``) or ``failed`` (an error, in ``message``); ``expect`` is
    what the experiment declares (``diverged`` when its point is to diverge).
    """

    experiment: str
    data: pd.DataFrame
    scalars: dict[str, Any] = field(default_factory=dict)
    status: str = "ok"
    message: str = ""
    wall_s: float = 0.0  # [s] wall-clock time of the run
    sim_s: float = 0.0  # [s] simulated time reached
    expect: str = "ok"

    @property
    def ok(self) -> bool:
        """True when the experiment ran to its end."""
        return self.status == "ok"

    @property
    def as_expected(self) -> bool:
        """True when the run ended as its experiment declares (to its end, or diverged if expected)."""
        return self.status == self.expect

    @property
    def usable(self) -> bool:
        """True when claims may read it: it ran to its end, or diverged as expected."""
        return self.status == "ok" or (self.status == "diverged" and self.expect == "diverged")

    def summary(self) -> dict[str, Any]:
        """The ``experiments`` entry of metrics.json."""
        return {"status": self.status, "expect": self.expect, "wall_s": round(self.wall_s, 3),
                "sim_s": round(self.sim_s, 6), "message": self.message}


def _jsonable(value: Any, finite_only: bool = True) -> Any:
    if isinstance(value, dict):
        return {str(k): _jsonable(v, finite_only) for k, v in value.items()}
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return _jsonable(value.item(), finite_only)
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_jsonable(v, finite_only) for v in value]
    if isinstance(value, (np.floating, float)):
        v = float(value)
        return v if math.isfinite(v) or not finite_only else None
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.bool_,)):
        return bool(value)
    return value


def to_json(value: Any, finite_only: bool = True) -> str:
    """JSON text with numpy values converted; non-finite numbers as null (standard JSON, what other tools
    read), or with ``finite_only=False`` as Python's ``Infinity``/``NaN`` tokens, which read back as the same
    floats (a Result's own scalars: a claim reading an infinite value must get it back from the cache)."""
    return json.dumps(_jsonable(value, finite_only), indent=2, sort_keys=False) + "\n"


def save_result(result: Result, folder: Path) -> None:
    """Write ``data/<id>.npz`` (every column as a NumPy array of its own dtype: the values to the last bit)
    and ``data/<id>.json`` (the column names, scalars and status) under ``folder``: the cache's format.

    Binary, not CSV: writing the shortest round-trip text of every float of a cold ``paper=all`` (21 M
    values) took about 40 s of CPU in the process that collects the results, an ``.npz`` well under 1 s.
    Only numeric and boolean columns are stored (an object column would need pickle, which a reader
    refuses): ``ValueError`` otherwise, before anything is written."""
    if not result.data.columns.is_unique:
        raise ValueError(f"{result.experiment}: duplicate column names")
    arrays = {}
    for i, name in enumerate(result.data.columns):
        values = result.data[name].to_numpy()
        if values.dtype.kind not in "biuf":
            raise ValueError(f"{result.experiment}: column {name!r} is {values.dtype}, not numeric")
        arrays[f"c{i}"] = values
    data_dir = folder / "data"
    data_dir.mkdir(parents=True, exist_ok=True)
    with open(data_dir / f"{result.experiment}.npz", "wb") as fh:
        np.savez(fh, **arrays)
    meta = {"experiment": result.experiment, "columns": [str(c) for c in result.data.columns],
            "scalars": result.scalars, **result.summary()}
    (data_dir / f"{result.experiment}.json").write_text(to_json(meta, finite_only=False))


def load_result(folder: Path, experiment: str) -> Result | None:
    """Read a Result stored by :func:`save_result`, or None when it is missing or unreadable."""
    arrays, meta = folder / "data" / f"{experiment}.npz", folder / "data" / f"{experiment}.json"
    try:
        info = json.loads(meta.read_text())
        if not isinstance(info, dict) or not isinstance(info.get("columns"), list):
            return None
        names = [str(c) for c in info["columns"]]
        with np.load(arrays, allow_pickle=False) as stored:
            if sorted(stored.files) != sorted(f"c{i}" for i in range(len(names))):
                return None
            data = pd.DataFrame({name: stored[f"c{i}"] for i, name in enumerate(names)})
    except (OSError, ValueError, EOFError, zipfile.BadZipFile):
        return None
    return Result(experiment, data, info.get("scalars") or {}, info.get("status", "ok"),
                  info.get("message", ""), float(info.get("wall_s") or 0.0),
                  float(info.get("sim_s") or 0.0))


def _load_renameat2() -> Any:
    """glibc's ``renameat2`` (Linux 3.15+, glibc 2.28+), or None."""
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        fn = libc.renameat2
    except (OSError, AttributeError, TypeError):
        return None
    fn.argtypes = [ctypes.c_int, ctypes.c_char_p, ctypes.c_int, ctypes.c_char_p, ctypes.c_uint]
    fn.restype = ctypes.c_int
    return fn


_RENAMEAT2 = _load_renameat2() if sys.platform.startswith("linux") else None
_AT_FDCWD = -100
_RENAME_EXCHANGE = 2


def exchange(a: Path, b: Path) -> bool:
    """Swap two existing paths in one step (``renameat2(RENAME_EXCHANGE)``); False when the system or
    the filesystem cannot (the caller then falls back to two renames)."""
    if _RENAMEAT2 is None:
        return False
    if _RENAMEAT2(_AT_FDCWD, os.fsencode(a), _AT_FDCWD, os.fsencode(b), _RENAME_EXCHANGE) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP, errno.EOPNOTSUPP):
        return False
    raise OSError(err, os.strerror(err), str(b))


class FileLock:
    """An exclusive ``fcntl.flock`` on a lock file, held between ``acquire`` and ``release`` (blocking).

    The lock file is never removed (removing it would let two processes lock two different files). The
    kernel releases the lock when its holder dies, so a killed run never leaves it held. Without fcntl
    (not POSIX) the lock is a no-op.
    """

    def __init__(self, path: Path) -> None:
        self.path = Path(path)
        self._fd: int | None = None

    def acquire(self) -> "FileLock":
        """Wait for the lock and take it."""
        if fcntl is None:
            return self
        try:
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o666)
        except PermissionError:  # someone else's lock file: a read-only descriptor can lock too
            fd = os.open(self.path, os.O_RDONLY)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX)
        except OSError as exc:
            os.close(fd)
            if exc.errno not in (errno.ENOLCK, errno.EOPNOTSUPP, errno.ENOTSUP, errno.EINVAL):
                raise
            # a filesystem without locks (some network mounts): go on unlocked rather than lose the run
            print(f"[repro] warning: cannot lock {self.path} ({exc.strerror}); writers are not "
                  "serialized", file=sys.stderr)
            return self
        except BaseException:
            os.close(fd)
            raise
        self._fd = fd
        return self

    def release(self) -> None:
        """Let the next waiter in."""
        if self._fd is not None:
            fd, self._fd = self._fd, None
            os.close(fd)  # closing the descriptor releases the flock

    def __enter__(self) -> "FileLock":
        return self.acquire()

    def __exit__(self, *exc: Any) -> None:
        self.release()


def _remove(path: Path) -> None:
    """Remove a folder tree, or a file or link, quietly (what is left is removed by the next writer)."""
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path, ignore_errors=True)
    else:
        try:
            os.unlink(path)
        except OSError:
            pass


class AtomicFolder:
    """Write a folder's new content beside it, then swap it in (``with AtomicFolder(path) as tmp:``).

    ``keep=True`` starts the temporary folder as a copy of the current content (for partial updates).
    On an exception the temporary folder is removed and the old content stays.

    Writers of one target serialize on ``.<name>.lock`` beside it, held from before the copy of the
    current content to the end of the swap, so two partial runs into one folder both land (the second
    starts from the first's result). Temporary folders left by a killed writer (``.<name>.new-*``,
    ``.<name>.old-*``) are removed by the next writer, under the lock (so none belongs to a live writer).
    On Linux the swap is one ``renameat2(RENAME_EXCHANGE)``: the target is never missing.
    """

    def __init__(self, target: Path, keep: bool = False) -> None:
        self.target = Path(target)
        self.keep = keep
        self.tmp: Path | None = None
        self._lock = FileLock(self.target.parent / f".{self.target.name}.lock")

    def _strays(self) -> list[Path]:
        prefixes = (f".{self.target.name}.new-", f".{self.target.name}.old-")
        return [p for p in self.target.parent.iterdir() if p.name.startswith(prefixes)]

    def __enter__(self) -> Path:
        self.target.parent.mkdir(parents=True, exist_ok=True)
        self._lock.acquire()
        try:
            for stray in self._strays():
                _remove(stray)
            # os.mkdir, not mkdtemp: the folder gets the umask's permissions (mkdtemp's are 0700)
            self.tmp = self.target.parent / f".{self.target.name}.new-{os.getpid()}-{secrets.token_hex(4)}"
            os.mkdir(self.tmp)
            if self.keep and self.target.is_dir():
                shutil.copytree(self.target, self.tmp, dirs_exist_ok=True)
        except BaseException:
            if self.tmp is not None:
                _remove(self.tmp)
            self._lock.release()
            raise
        return self.tmp

    def __exit__(self, exc_type: Any, exc: Any, tb: Any) -> None:
        assert self.tmp is not None
        try:
            if exc_type is None:
                self._swap()
        finally:
            # after an exception: the new content; after an exchange: the old one
            if os.path.lexists(self.tmp):
                _remove(self.tmp)
            self._lock.release()

    def _swap(self) -> None:
        assert self.tmp is not None
        if not os.path.lexists(self.target):
            os.rename(self.tmp, self.target)
            return
        if exchange(self.tmp, self.target):
            return
        old = self.target.parent / f".{self.target.name}.old-{os.getpid()}-{secrets.token_hex(4)}"
        os.rename(self.target, old)
        os.rename(self.tmp, self.target)
        _remove(old)
