"""A content-addressed cache of experiment Results.

An experiment's Result is stored under a key made from (1) its fully resolved configuration in
canonical JSON, output locations and the paper's figure declarations left out, (2) the source of the
``repro`` package, and (3) the processor's signature (:func:`cpu_signature`: numpy, OpenBLAS and the C
library pick their kernels by its instruction set, and the kernels round differently) and the versions of
Python and of the numerical dependencies. Nothing else influences a Result, so an unchanged key means an
unchanged Result, to the last bit; any change of one part is a miss.
An index remembers the parts of the last key per experiment, so that a miss can say what changed.
Every entry carries a manifest of its files' sha256 digests, checked on read: a truncated, altered or
planted file is a miss ("cache entry corrupt: ...: recomputed"). Entries are written atomically, and a
failure to use the cache is a warning, never a lost run.
"""

from __future__ import annotations

import errno
import hashlib
import json
import os
import platform
import secrets
import shutil
import sys
import time
from dataclasses import dataclass
from functools import lru_cache
from importlib import metadata
from pathlib import Path
from typing import Any

from repro.results import FileLock, Result, load_result, save_result

PACKAGE_DIR = Path(__file__).resolve().parent
_DEPENDENCIES = ("numpy", "scipy", "pandas", "hydra-core", "omegaconf", "cvxpy", "clarabel", "highspy")


def _digest(text: str) -> str:
    return hashlib.sha256(text.encode()).hexdigest()


def canonical(data: Any) -> str:
    """Canonical JSON: sorted keys, no whitespace, floats by repr."""
    return json.dumps(data, sort_keys=True, separators=(",", ":"), default=str)


@lru_cache(maxsize=1)
def code_digest() -> str:
    """Digest of every Python source file of the package (path and content)."""
    h = hashlib.sha256()
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        h.update(str(path.relative_to(PACKAGE_DIR)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()


def dependency_versions() -> dict[str, str]:
    """The processor's signature and the versions of Python and the numerical dependencies (a fresh copy
    of what a process reads once: reading a package's metadata costs ~2 ms, and every content address
    needs all of them)."""
    return dict(_dependency_versions())


@lru_cache(maxsize=1)
def _dependency_versions() -> tuple[tuple[str, str], ...]:
    versions = [("cpu", cpu_signature()), ("python", sys.version.split()[0])]
    for pkg in _DEPENDENCIES:
        try:
            versions.append((pkg, metadata.version(pkg)))
        except metadata.PackageNotFoundError:
            versions.append((pkg, "absent"))
    return tuple(versions)


#: the instruction-set extensions that decide which kernels numpy and OpenBLAS run (x86-64-v3: AVX2 and
#: FMA; x86-64-v4: the AVX-512 base set), hence the rounding of their reductions and products
_KERNEL_FLAGS = ("avx2", "fma", "avx512f", "avx512cd", "avx512bw", "avx512dq", "avx512vl", "avx512_vnni",
                 "avx512ifma", "avx512_vbmi2", "avx512_bitalg")


def cpu_signature(cpuinfo: Path = Path("/proc/cpuinfo")) -> str:
    """The processor as the numerical kernels see it: vendor, model, family and the instruction-set
    extensions of ``_KERNEL_FLAGS`` it has (from /proc/cpuinfo; ``platform.machine()`` elsewhere). Two
    machines with the same signature run the same kernels; between others, results differ at rounding
    and, where a run amplifies rounding, more (tests/test_regeneration.py measures how much)."""
    try:
        text = cpuinfo.read_text()
    except OSError:
        return platform.machine() or "unknown"
    fields: dict[str, str] = {}
    for line in text.splitlines():
        if not line.strip():
            break  # the first processor's block
        name, _, value = line.partition(":")
        fields[name.strip()] = value.strip()
    flags = set(fields.get("flags", "").split())
    have = " ".join(f for f in _KERNEL_FLAGS if f in flags) or "no avx2"
    return (f"{fields.get('model name', platform.machine() or 'unknown')} (family {fields.get('cpu family', '?')}, "
            f"model {fields.get('model', '?')}): {have}")


@lru_cache(maxsize=1)
def dependencies_digest() -> str:
    """The dependency part of a content address (:func:`dependency_versions` digested, once per process)."""
    return _digest(canonical(dependency_versions()))


@dataclass(frozen=True)
class CacheKey:
    """The three parts of a key and the key itself."""

    config: str
    code: str
    dependencies: str

    @property
    def value(self) -> str:
        """The content address."""
        return _digest(self.config + self.code + self.dependencies)

    @staticmethod
    def of(experiment: str, config: dict[str, Any], versions: dict[str, str] | None = None,
           code: str | None = None) -> "CacheKey":
        """The key of an experiment's resolved config (as plain data)."""
        return CacheKey(_digest(canonical({"experiment": experiment, "config": config})),
                        code if code is not None else code_digest(),
                        _digest(canonical(versions)) if versions is not None else dependencies_digest())


@dataclass(frozen=True)
class Lookup:
    """A cache answer: the Result (None on a miss) and why."""

    result: Result | None
    reason: str


#: the least time between two writes of index.json by one process, but for ``flush()`` [s]
FLUSH_S = 1.0
MANIFEST = "manifest.json"  # in each entry: the sha256 of every other file of the entry
_STALE_TMP_S = 3600.0  # a cache writer's temporary folder older than this was left by a killed run


def _file_digest(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for block in iter(lambda: fh.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def _files(folder: Path) -> list[str]:
    """The files under ``folder`` (relative POSIX paths), the manifest left out."""
    return sorted(p.relative_to(folder).as_posix() for p in folder.rglob("*")
                  if not p.is_dir() and p.name != MANIFEST)


def write_manifest(folder: Path) -> None:
    """Record the sha256 of every file under ``folder`` in ``folder/manifest.json``."""
    files = {name: _file_digest(folder / name) for name in _files(folder)}
    (folder / MANIFEST).write_text(json.dumps({"version": 1, "files": files}, indent=1, sort_keys=True))


def verify(folder: Path) -> str | None:
    """None when ``folder`` holds exactly the files its manifest lists, each with its digest; otherwise
    what is wrong. An OSError (an entry that cannot be read) propagates."""
    try:
        manifest = json.loads((folder / MANIFEST).read_text())
    except FileNotFoundError:
        return "no manifest"
    except (ValueError, UnicodeDecodeError):
        return "manifest unreadable"
    listed = manifest.get("files") if isinstance(manifest, dict) else None
    if not isinstance(listed, dict) or not listed:
        return "manifest unreadable"
    present = _files(folder)
    extra = sorted(set(present) - set(listed))
    if extra:
        return f"unexpected file {extra[0]}"
    for name, digest in sorted(listed.items()):
        path = folder / name
        if name not in present:
            return f"{name} missing"
        if _file_digest(path) != digest:
            return f"{name} does not match its checksum"
    return None


def _warn(message: str) -> None:
    print(f"[repro] warning: {message}", file=sys.stderr, flush=True)


class ResultCache:
    """Results on disk under ``root/<key[:2]>/<key>/``, plus ``root/index.json``.

    An entry is ``data/result.npz`` (the columns as NumPy arrays: cached and fresh values agree to the
    last bit), ``data/result.json`` and a manifest of their sha256 digests, checked on every read: a
    truncated, altered or planted file makes the entry a miss that says so, and the Result is
    recomputed and stored again. Entries are built in a temporary folder and renamed into place, with
    the umask's permissions; an existing valid entry of the same key
    (another writer was first) is success. The cache only ever saves work: a failure to read or write it
    (a read-only or full ``cache_dir``, another user's entry) is a warning on stderr and the run goes on.
    """

    def __init__(self, root: Path) -> None:
        self.root = Path(root)
        self._warned: set[str] = set()
        self._seen: dict[str, Any] | None = None  # index.json as this process last read or wrote it
        self._pending: dict[str, dict[str, str]] = {}  # records not yet in index.json (:meth:`flush`)
        self._flushed = time.monotonic()

    def _warn_once(self, what: str, exc: BaseException) -> None:
        if what not in self._warned:
            self._warned.add(what)
            detail = exc.strerror if isinstance(exc, OSError) and exc.strerror else str(exc)
            where = f" ({exc.filename})" if isinstance(exc, OSError) and exc.filename else ""
            _warn(f"cache_dir={self.root}: {what}: {detail}{where}; the run goes on without it")

    def _entry(self, key: CacheKey) -> Path:
        return self.root / key.value[:2] / key.value

    def _index(self) -> dict[str, Any]:
        try:
            data = json.loads((self.root / "index.json").read_text())
        except (OSError, ValueError):
            return {}
        return data if isinstance(data, dict) else {}

    def holds(self, key: CacheKey) -> bool:
        """Whether an entry of ``key`` is stored (its manifest is there; not read or verified: that is
        :meth:`get`'s, when the Result is needed)."""
        try:
            return (self._entry(key) / MANIFEST).is_file()
        except OSError:
            return False

    def get(self, scope: str, key: CacheKey) -> Lookup:
        """The stored Result of ``key`` (``scope`` names the experiment, e.g. ``paper/fig3``)."""
        entry = self._entry(key)
        try:
            present = entry.is_dir()
        except OSError:
            present = False
        if present:
            try:
                problem = verify(entry)
                res = load_result(entry, "result") if problem is None else None
            except OSError as exc:
                self._warn_once("cannot read an entry", exc)
                return Lookup(None, f"cache entry unreadable ({exc.strerror or exc}): recomputed")
            if problem is None and (res is None or res.status not in ("ok", "diverged")):
                problem = "result unreadable"
            if problem is None:
                assert res is not None
                self._remember(scope, key)
                return Lookup(res, f"cached (key {key.value[:12]})")
            return Lookup(None, f"cache entry corrupt: {problem}: recomputed")
        last = self._pending.get(scope) or self._index().get(scope)
        if not last:
            return Lookup(None, "no cache entry (first run)")
        changed = [part for part in ("config", "code", "dependencies") if last.get(part) != getattr(key, part)]
        return Lookup(None, "computed: " + (", ".join(changed) + " changed" if changed else
                                            "cache entry missing"))

    def put(self, scope: str, key: CacheKey, result: Result) -> None:
        """Store a Result (failed ones are not stored) and record the key parts for ``scope``; never
        raises for an I/O failure or data it cannot hold (a warning on stderr instead)."""
        if result.status == "failed":
            return
        try:
            self._store(key, result)
        except (OSError, ValueError) as exc:  # ValueError: data the format cannot hold (a text column)
            self._warn_once(f"cannot store {scope}", exc)
            return
        self._remember(scope, key)

    def _store(self, key: CacheKey, result: Result) -> None:
        entry = self._entry(key)
        entry.parent.mkdir(parents=True, exist_ok=True)
        # os.mkdir, not mkdtemp: the umask's permissions, so that a shared cache stays shared
        tmp = entry.parent / f".tmp-{key.value[:12]}-{os.getpid()}-{secrets.token_hex(4)}"
        os.mkdir(tmp)
        try:
            stored = Result("result", result.data, result.scalars, result.status, result.message,
                            result.wall_s, result.sim_s)
            save_result(stored, tmp)  # binary: cached == fresh to the last bit
            write_manifest(tmp)
            self._install(tmp, entry)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
        self._sweep_stale(entry.parent)

    def _install(self, tmp: Path, entry: Path) -> None:
        """Rename ``tmp`` to ``entry``; a valid entry already there is success, a corrupt one is
        replaced."""
        for _ in range(3):
            try:
                os.rename(tmp, entry)
                return
            except OSError as exc:
                if exc.errno not in (errno.ENOTEMPTY, errno.EEXIST):
                    raise
            if verify(entry) is None:  # another writer stored this key first: same key, same Result
                return
            trash = entry.parent / f".tmp-{entry.name[:12]}-corrupt-{os.getpid()}-{secrets.token_hex(4)}"
            try:
                os.rename(entry, trash)
            except FileNotFoundError:  # another writer moved it first
                continue
            shutil.rmtree(trash, ignore_errors=True)
        raise OSError(errno.EEXIST, "an entry kept reappearing while it was being replaced", str(entry))

    @staticmethod
    def _sweep_stale(folder: Path) -> None:
        """Remove temporary folders that killed writers left (old enough not to be in use)."""
        now = time.time()
        try:
            for p in folder.iterdir():
                if p.name.startswith(".tmp-") and now - p.stat().st_mtime > _STALE_TMP_S:
                    shutil.rmtree(p, ignore_errors=True)
        except OSError:
            pass

    def _remember(self, scope: str, key: CacheKey) -> None:
        """Record the key parts of ``scope``'s latest run (on hits too, so a later miss says what
        changed since the Result in use). Records are written to index.json in batches: with a record
        that comes :data:`FLUSH_S` or more after the last write, and by :meth:`flush`
        (``repro.runner.execute_all`` calls it when it returns); a run of a thousand Results had rewritten
        the whole index a thousand times (5 s)."""
        parts = {"config": key.config, "code": key.code, "dependencies": key.dependencies}
        if self._seen is None:
            self._seen = self._index()  # read once: a warm run has ~1000 hits
        if self._seen.get(scope) == parts:
            return
        self._seen[scope] = parts
        self._pending[scope] = parts
        if time.monotonic() - self._flushed >= FLUSH_S:
            self.flush()

    def flush(self) -> None:
        """Write the records not yet in index.json, merged under its lock with what other writers put
        there; a failure is a warning (the index only names what changed on a later miss)."""
        self._flushed = time.monotonic()
        if not self._pending:
            return
        try:
            self.root.mkdir(parents=True, exist_ok=True)
            with FileLock(self.root / ".index.lock"):
                index = self._index()
                index.update(self._pending)
                self._seen = index
                name = self.root / f".index-{os.getpid()}-{secrets.token_hex(4)}"
                try:
                    with open(name, "x") as fh:  # the umask's permissions (mkstemp's are 0600)
                        json.dump(index, fh, indent=1, sort_keys=True)
                    os.replace(name, self.root / "index.json")
                finally:
                    if name.exists():
                        name.unlink()
        except OSError as exc:
            self._warn_once("cannot update index.json", exc)
        self._pending.clear()
