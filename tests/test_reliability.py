"""Reliability (issue 13): exit codes that mean one thing, a cache that verifies what it serves, results
folders safe under concurrent and killed writers, sweeps that always gather, checks before any work.

Each test reproduces one way a run used to lose work, serve wrong data or fail without naming why.
"""

from __future__ import annotations

import errno
import json
import multiprocessing as mp
import os
import signal
import stat
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from pandas.testing import assert_frame_equal

from repro import cache as cache_mod
from repro import results as results_mod
from repro.cache import CacheKey, ResultCache, verify
from repro.errors import EXIT_BAD_INPUT, EXIT_INTERNAL, UserError, describe
from repro.preflight import check_writable_dir, hydra_message, jobs_to_check
from repro.results import AtomicFolder, FileLock, Result, exchange
from repro.sweep import JOB_STATUS, gather, sweep_exit_code, write_job_status

ROOT = Path(__file__).resolve().parents[1]
CONFIG = {"model": {"k": 0.46}, "integrator": {"dt": 0.01}}
VERSIONS = {"python": "3.11", "numpy": "2"}
IS_ROOT = hasattr(os, "geteuid") and os.geteuid() == 0


def env() -> dict[str, str]:
    """The environment of a repro subprocess: this checkout first, one BLAS thread."""
    return {**os.environ, "PYTHONPATH": str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""),
            "OPENBLAS_NUM_THREADS": "1"}


def repro(*args: str, cwd: Path = ROOT, timeout: float = 300) -> subprocess.CompletedProcess[str]:
    """``python -m repro.cli ARGS``."""
    return subprocess.run([sys.executable, "-m", "repro.cli", *args], cwd=cwd, env=env(),
                          capture_output=True, text=True, timeout=timeout)


def sample(n: int = 400, seed: int = 3) -> Result:
    """A Result with floats that 10 significant digits do not round-trip."""
    rng = np.random.default_rng(seed)
    t = 0.01 * np.arange(n)
    data = pd.DataFrame({"t": t, "x": rng.normal(size=n) / 3.0, "e": 1e-9 * rng.normal(size=n)})
    return Result("fig3", data, {"mu": 1.0 / 3.0, "n": n}, "ok", "", 0.25, float(t[-1]))


def stored(tmp_path: Path) -> tuple[ResultCache, CacheKey, Path]:
    """A cache holding one entry: (cache, key, entry folder)."""
    cache = ResultCache(tmp_path / "cache")
    key = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    cache.put("p/fig3", key, sample())
    return cache, key, tmp_path / "cache" / key.value[:2] / key.value


# --------------------------------------------------------------------------------------------------
# the cache verifies what it serves
# --------------------------------------------------------------------------------------------------


def test_truncated_result_arrays_are_not_served(tmp_path: Path) -> None:
    """A result.npz cut short is a miss that names its checksum, and storing again repairs the entry
    (issue: the half run's claims were reported as pass)."""
    cache, key, entry = stored(tmp_path)
    arrays = entry / "data" / "result.npz"
    arrays.write_bytes(arrays.read_bytes()[: arrays.stat().st_size // 2])
    miss = cache.get("p/fig3", key)
    assert miss.result is None
    assert miss.reason == "cache entry corrupt: data/result.npz does not match its checksum: recomputed"
    cache.put("p/fig3", key, sample())
    hit = cache.get("p/fig3", key)
    assert hit.result is not None and len(hit.result.data) == len(sample().data)


@pytest.mark.parametrize("damage, reason", [
    ("flip", "data/result.json does not match its checksum"),
    ("plant", "unexpected file data/planted.csv"),
    ("manifest", "no manifest"),
    ("missing", "data/result.npz missing"),
    ("garbled-manifest", "manifest unreadable"),
])
def test_damaged_entries_are_misses_that_say_so(tmp_path: Path, damage: str, reason: str) -> None:
    """An altered byte, a planted file, a lost manifest or file: a miss naming what is wrong."""
    cache, key, entry = stored(tmp_path)
    if damage == "flip":
        meta = entry / "data" / "result.json"
        assert '"wall_s": 0.25' in meta.read_text()
        meta.write_text(meta.read_text().replace('"wall_s": 0.25', '"wall_s": 0.5'))
    elif damage == "plant":
        (entry / "data" / "planted.csv").write_text("t,x\n0,1\n")
    elif damage == "manifest":
        (entry / cache_mod.MANIFEST).unlink()
    elif damage == "missing":
        (entry / "data" / "result.npz").unlink()
    else:
        (entry / cache_mod.MANIFEST).write_text("{")
    miss = cache.get("p/fig3", key)
    assert miss.result is None and miss.reason == f"cache entry corrupt: {reason}: recomputed"


def test_cached_values_are_bit_identical(tmp_path: Path) -> None:
    """Full precision: what the cache serves equals what was computed, to the last bit."""
    cache, key, _ = stored(tmp_path)
    hit = cache.get("p/fig3", key)
    assert hit.result is not None
    assert_frame_equal(hit.result.data, sample().data, check_exact=True)
    assert hit.result.scalars["mu"] == 1.0 / 3.0


def test_entries_have_the_umask_permissions(tmp_path: Path) -> None:
    """Entries, their files and the index are readable by the group and others under umask 022 (they
    were 0700/0600, so a shared cache_dir was not shared)."""
    old = os.umask(0o022)
    try:
        cache, _, entry = stored(tmp_path)
        cache.flush()  # the index records are written in batches
    finally:
        os.umask(old)
    modes = {p.relative_to(tmp_path).as_posix(): stat.S_IMODE(p.stat().st_mode)
             for p in [entry, entry / "data", entry / "data" / "result.npz", entry / cache_mod.MANIFEST,
                       tmp_path / "cache" / "index.json"]}
    assert modes[entry.relative_to(tmp_path).as_posix()] == 0o755, modes
    assert all(m in (0o755, 0o644) for m in modes.values()), modes


def _put_many(root: str, n: int) -> None:
    cache = ResultCache(Path(root))
    key = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    for _ in range(n):
        cache.put("p/fig3", key, sample())


def test_concurrent_writers_of_one_key(tmp_path: Path) -> None:
    """Four processes storing one key at once never fail (they did, about half the time, with
    ENOTEMPTY); the entry is whole and no temporary folder is left."""
    root = tmp_path / "cache"
    ctx = mp.get_context("fork")
    procs = [ctx.Process(target=_put_many, args=(str(root), 15)) for _ in range(4)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
    assert [p.exitcode for p in procs] == [0, 0, 0, 0]
    key = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    entry = root / key.value[:2] / key.value
    assert verify(entry) is None
    assert ResultCache(root).get("p/fig3", key).result is not None
    assert [p.name for p in entry.parent.iterdir()] == [key.value]


def test_existing_valid_entry_is_success(tmp_path: Path) -> None:
    """A writer that finds the entry already stored (rename: ENOTEMPTY) keeps it and succeeds."""
    cache, key, entry = stored(tmp_path)
    before = (entry / cache_mod.MANIFEST).stat().st_ino
    cache.put("p/fig3", key, sample())
    assert (entry / cache_mod.MANIFEST).stat().st_ino == before
    assert verify(entry) is None


def test_cache_io_failures_are_warnings(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    """A cache_dir that cannot hold an entry (a file in its place, a full disk) costs a warning, never
    the run."""
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    cache = ResultCache(blocker / "cache")
    key = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    assert cache.get("p/fig3", key).result is None
    cache.put("p/fig3", key, sample())  # no exception
    assert "warning: cache_dir=" in capsys.readouterr().err

    def full(*args: object, **kwargs: object) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(cache_mod, "save_result", full)
    cache = ResultCache(tmp_path / "full")
    cache.put("p/fig3", key, sample())
    err = capsys.readouterr().err
    assert "No space left on device" in err and "the run goes on" in err
    assert [p.name for p in (tmp_path / "full").rglob(".tmp-*")] == []


def test_unreadable_entry_is_a_warning_and_a_miss(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                  capsys: pytest.CaptureFixture[str]) -> None:
    """Another user's entry that cannot be read is recomputed with a warning."""
    cache, key, _ = stored(tmp_path)

    def denied(folder: Path) -> None:
        raise PermissionError(errno.EACCES, "Permission denied", str(folder))

    monkeypatch.setattr(cache_mod, "verify", denied)
    miss = cache.get("p/fig3", key)
    assert miss.result is None and miss.reason.startswith("cache entry unreadable (Permission denied)")
    assert "warning" in capsys.readouterr().err


def test_index_follows_hits(tmp_path: Path) -> None:
    """After a revert (a hit on an older key) a miss names only what changed since (it said 'config,
    code changed' because the index was updated on misses only)."""
    cache = ResultCache(tmp_path)
    k1 = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    k2 = CacheKey.of("fig3", {**CONFIG, "model": {"k": 1.0}}, VERSIONS, code="c1")
    cache.put("p/fig3", k1, sample())
    cache.put("p/fig3", k2, sample())
    assert cache.get("p/fig3", k1).result is not None  # back to k1
    miss = cache.get("p/fig3", CacheKey.of("fig3", CONFIG, VERSIONS, code="c2"))
    assert miss.reason == "computed: code changed"


# --------------------------------------------------------------------------------------------------
# results folders: lock, strays, swap
# --------------------------------------------------------------------------------------------------


def _partial_update(target: str, name: str, rounds: int, pause: float) -> None:
    for i in range(rounds):
        with AtomicFolder(Path(target), keep=True) as tmp:
            time.sleep(pause)  # the copy is taken; without the lock the other writer's update is lost
            (tmp / f"{name}.txt").write_text(str(i))


def test_concurrent_partial_updates_both_survive(tmp_path: Path) -> None:
    """Four processes updating one folder (keep=True) 20 times each: every update lands, nothing
    crashes, no stray folder is left (the unlocked writer crashed 88 times in 1200 and lost updates)."""
    target = tmp_path / "veldpaus1996"
    ctx = mp.get_context("fork")
    procs = [ctx.Process(target=_partial_update, args=(str(target), f"w{i}", 20, 0.001)) for i in range(4)]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
    assert [p.exitcode for p in procs] == [0, 0, 0, 0]
    assert {p.name: p.read_text() for p in target.iterdir()} == {f"w{i}.txt": "19" for i in range(4)}
    assert sorted(p.name for p in tmp_path.iterdir()) == [".veldpaus1996.lock", "veldpaus1996"]


_HOLD = """
import sys, time
from pathlib import Path
from repro.results import AtomicFolder
with AtomicFolder(Path(sys.argv[1]), keep=True) as tmp:
    (tmp / "a.txt").write_text("half-written new")
    print(tmp, flush=True)
    time.sleep(120)
"""


def test_kill_9_during_a_write(tmp_path: Path) -> None:
    """kill -9 while the new content is being written: the previous results are whole, the lock is
    free, and the next writer removes the stray folder."""
    target = tmp_path / "run"
    target.mkdir()
    (target / "a.txt").write_text("old a")
    proc = subprocess.Popen([sys.executable, "-c", _HOLD, str(target)], stdout=subprocess.PIPE, text=True,
                            env=env())
    stray = Path(proc.stdout.readline().strip())  # type: ignore[union-attr]
    assert stray.is_dir() and stray.name.startswith(".run.new-")
    proc.kill()
    proc.wait()
    assert (target / "a.txt").read_text() == "old a" and stray.is_dir()
    with AtomicFolder(target, keep=True) as tmp:  # would block forever if the lock were still held
        (tmp / "b.txt").write_text("b")
    assert not stray.exists()
    assert sorted(p.name for p in target.iterdir()) == ["a.txt", "b.txt"]
    assert (target / "a.txt").read_text() == "old a"


def test_live_writers_folder_is_left_alone(tmp_path: Path) -> None:
    """A second writer waits for the first (the first's temporary folder is not a stray)."""
    target = tmp_path / "run"
    entered = threading.Event()
    first = AtomicFolder(target, keep=True)
    tmp = first.__enter__()
    (tmp / "first.txt").write_text("1")

    def second() -> None:
        with AtomicFolder(target, keep=True) as t2:
            entered.set()
            (t2 / "second.txt").write_text("2")

    thread = threading.Thread(target=second)
    thread.start()
    time.sleep(0.3)
    assert not entered.is_set() and tmp.is_dir()
    first.__exit__(None, None, None)
    thread.join(10)
    assert sorted(p.name for p in target.iterdir()) == ["first.txt", "second.txt"]


def test_swap_never_leaves_the_target_missing(tmp_path: Path) -> None:
    """While 150 writes swap the folder, a reader never finds it missing (one renameat2 exchange)."""
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (tmp_path / "a" / "in-a").write_text("")
    if not exchange(tmp_path / "a", tmp_path / "b"):
        pytest.skip("no renameat2(RENAME_EXCHANGE) here: the fallback is two renames")
    assert [p.name for p in (tmp_path / "b").iterdir()] == ["in-a"]
    assert list((tmp_path / "a").iterdir()) == []
    target = tmp_path / "run"
    target.mkdir()
    missing, stop = [], threading.Event()

    def watch() -> None:
        while not stop.is_set():
            if not target.is_dir():
                missing.append(time.monotonic())

    thread = threading.Thread(target=watch)
    thread.start()
    try:
        for i in range(150):
            with AtomicFolder(target) as tmp:
                (tmp / "i.txt").write_text(str(i))
    finally:
        stop.set()
        thread.join()
    assert missing == []
    assert (target / "i.txt").read_text() == "149"


def test_swap_falls_back_to_two_renames(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Where the exchange is not available the swap still replaces the content."""
    monkeypatch.setattr(results_mod, "_RENAMEAT2", None)
    target = tmp_path / "run"
    for text in ("one", "two"):
        with AtomicFolder(target) as tmp:
            (tmp / "a.txt").write_text(text)
    assert (target / "a.txt").read_text() == "two"
    assert sorted(p.name for p in tmp_path.iterdir()) == [".run.lock", "run"]


def test_results_folder_has_the_umask_permissions(tmp_path: Path) -> None:
    """The swapped-in folder is not 0700 (mkdtemp's)."""
    old = os.umask(0o022)
    try:
        with AtomicFolder(tmp_path / "run") as tmp:
            (tmp / "a.txt").write_text("a")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "run").stat().st_mode) == 0o755


def test_file_lock_excludes(tmp_path: Path) -> None:
    """FileLock is exclusive between open file descriptions and free again after release."""
    import fcntl

    lock = FileLock(tmp_path / ".x.lock").acquire()
    fd = os.open(tmp_path / ".x.lock", os.O_RDONLY)
    try:
        with pytest.raises(BlockingIOError):
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        lock.release()
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    finally:
        os.close(fd)


def test_two_concurrent_partial_runs(tmp_path: Path) -> None:
    """``experiment=fig3 &`` and ``experiment=fig4 &`` into one results_dir: both experiments are in
    the folder afterwards (one of the two was lost, every time)."""
    args = ["sim.duration=0.2", "model.k=0.7", f"results_dir={tmp_path}", f"cache_dir={tmp_path}/cache"]
    procs = [subprocess.Popen([sys.executable, "-m", "repro.cli", f"experiment={e}", *args], cwd=ROOT,
                              env=env(), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for e in ("fig3", "fig4")]
    outs = [p.communicate(timeout=300) for p in procs]
    assert [p.returncode for p in procs] in ([0, 0], [0, 1], [1, 0], [1, 1]), outs
    metrics = json.loads((tmp_path / "veldpaus1996" / "metrics.json").read_text())
    assert set(metrics["experiments"]) == {"fig3", "fig4"}
    assert sorted(metrics["figures"]) == ["fig3", "fig4"]
    assert {p.name for p in (tmp_path / "veldpaus1996" / "data").iterdir()} >= {"fig3.csv.gz", "fig4.csv.gz"}


# --------------------------------------------------------------------------------------------------
# checks before any work
# --------------------------------------------------------------------------------------------------


def test_writable_checks(tmp_path: Path) -> None:
    """A folder, or one that can be created, passes; a file in its place or under a file is refused
    naming the key; nothing is created by the check."""
    check_writable_dir("results_dir", tmp_path)
    check_writable_dir("results_dir", tmp_path / "new" / "deeper")
    assert not (tmp_path / "new").exists() and list(tmp_path.iterdir()) == []
    blocker = tmp_path / "file"
    blocker.write_text("x")
    with pytest.raises(UserError, match=r"^results_dir=.*file is not a directory"):
        check_writable_dir("results_dir", blocker)
    with pytest.raises(UserError, match=r"^cache_dir=.*cannot be created: .*file is not a directory"):
        check_writable_dir("cache_dir", blocker / "sub")


@pytest.mark.skipif(IS_ROOT, reason="root ignores permissions: a read-only folder cannot be made")
def test_read_only_folder_is_refused(tmp_path: Path) -> None:
    """A read-only results_dir is refused before any work."""
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o555)
    try:
        with pytest.raises(UserError, match="results_dir=.* is not writable"):
            check_writable_dir("results_dir", ro / "results")
    finally:
        ro.chmod(0o755)


def test_unwritable_results_dir_exits_2_before_simulating(tmp_path: Path) -> None:
    """A file where results_dir should be: exit 2 naming results_dir, nothing simulated, nothing
    written (it used to be found only after simulating)."""
    blocker = tmp_path / "results"
    blocker.write_text("a file")
    out = repro("experiment=fig3", f"results_dir={blocker}", f"cache_dir={tmp_path}/cache")
    assert out.returncode == EXIT_BAD_INPUT, out.stderr
    assert out.stderr.strip().splitlines() == [f"repro: error: results_dir={blocker} is not a directory"]
    assert blocker.read_text() == "a file" and not (tmp_path / "cache").exists()


# --------------------------------------------------------------------------------------------------
# exit codes that mean one thing
# --------------------------------------------------------------------------------------------------

CONFIG_ERRORS = {
    "model.k=abc": "model.k",
    "model.kk=1": "model.kk",
    "~model.k": "model.k",
    "integrator=nosuch": "integrator",
    "model=nosuch": "model",
    "paper=nosuch": "paper",
    "cache=maybe": "cache",
    "experiment=fig3,fig4": "experiment=fig3,fig4",
    "controller.Lambda=abc": "controller.Lambda",
    "controller.Lambda=[1,x": "controller.Lambda",
}


@pytest.fixture(scope="module")
def refused(tmp_path_factory: pytest.TempPathFactory) -> dict[str, subprocess.CompletedProcess[str]]:
    """Every config error, run as a user would (two at a time: each is refused before any work)."""
    out = tmp_path_factory.mktemp("refused")

    def one(arg: str) -> subprocess.CompletedProcess[str]:
        return repro(arg, f"results_dir={out}", f"cache_dir={out}/cache", timeout=120)

    with ThreadPoolExecutor(max_workers=2) as pool:
        return dict(zip(CONFIG_ERRORS, pool.map(one, CONFIG_ERRORS)))


@pytest.mark.parametrize("arg", list(CONFIG_ERRORS))
def test_config_errors_exit_2_naming_the_key(refused: dict[str, subprocess.CompletedProcess[str]],
                                            arg: str) -> None:
    """Exit 2 (not 1, the code of 'claims differ'), one line, the key named, no traceback."""
    out = refused[arg]
    lines = out.stderr.strip().splitlines()
    assert out.returncode == EXIT_BAD_INPUT, out.stderr
    assert len(lines) == 1 and lines[0].startswith("repro: error: "), out.stderr
    assert CONFIG_ERRORS[arg] in lines[0], lines[0]
    assert "Traceback" not in out.stderr and out.stdout == ""


@pytest.mark.parametrize("paper, override, key", [
    ("tenbult1993", "model.p1=abc", "model.p1"),
    ("tenbult1993", "controller.p0=abc", "controller.p0"),
    ("raouf2013", "model.EI=abc", "model.EI"),
    ("raouf2013", "trajectory.vertices=[a,b]", "trajectory.vertices"),
    ("fat2010", "controller.D0=abc", "controller.D0"),
])
def test_non_numbers_in_untyped_keys_are_named(paper: str, override: str, key: str) -> None:
    """Keys the schema cannot type (lists or numbers) are checked when built, naming the key (they said
    'could not convert string to float' only)."""
    from hydra import compose, initialize_config_dir

    from repro.cli import CONF_DIR
    from repro.config.schema import register
    from repro.plan import make_plan as plan

    register()
    with initialize_config_dir(str(CONF_DIR), version_base=None):
        cfg = compose(config_name="config", overrides=[f"paper={paper}", override])
        first = next(n for n, e in cfg.paper.experiments.items() if not e.abstract)
        cfg = compose(config_name="config", overrides=[f"paper={paper}", f"experiment={first}", override])
        with pytest.raises(UserError, match=key.replace(".", r"\.")):
            plan(cfg, [override])


def test_hydra_messages_list_what_exists() -> None:
    """The one line lists the keys of the node or the options of the group."""
    from hydra import compose, initialize_config_dir
    from hydra.errors import HydraException

    from repro.cli import CONF_DIR
    from repro.config.schema import register

    register()
    with initialize_config_dir(str(CONF_DIR), version_base=None):
        for override, needle in [("sim.durationn=1", "sim has: duration, t0"),
                                 ("integrator=nosuch", "integrator has: euler, lsoda")]:
            with pytest.raises(HydraException) as info:
                compose(config_name="config", overrides=[override])
            assert needle in hydra_message(info.value)


def test_sweep_jobs_are_all_checked() -> None:
    """A sweep is checked job by job (small) or value by value (large)."""
    assert jobs_to_check(["model.k=1,2", "a=3"], multirun=True) == [["model.k=1", "a=3"], ["model.k=2", "a=3"]]
    many = jobs_to_check(["x=range(0,10)", "y=range(0,10)"], multirun=True)
    assert len(many) == 19 and ["x=9", "y=0"] in many and ["x=0", "y=9"] in many
    assert jobs_to_check(["x=1,2"], multirun=False) == [["x=1,2"]]


_CRASH = """
import sys
import repro.cli as cli
def boom(*args, **kwargs):
    raise RuntimeError("boom: a bug")
cli.make_plan = boom
sys.argv = ["repro", *sys.argv[1:]]
cli.main()
"""


def test_internal_error_exits_4_with_the_traceback_saved(tmp_path: Path) -> None:
    """An uncaught exception: exit 4, one line, the full traceback in the file it names."""
    proc = subprocess.run([sys.executable, "-c", _CRASH, "experiment=fig3", f"results_dir={tmp_path}",
                           f"cache_dir={tmp_path}/cache"], cwd=ROOT, env=env(), capture_output=True,
                          text=True, timeout=120)
    lines = proc.stderr.strip().splitlines()
    assert proc.returncode == EXIT_INTERNAL, proc.stderr
    assert len(lines) == 1 and lines[0].startswith("repro: internal error: RuntimeError: boom: a bug")
    saved = Path(lines[0].rsplit("full traceback in ", 1)[1])
    try:
        assert "Traceback (most recent call last)" in saved.read_text()
        assert "boom: a bug" in saved.read_text()
    finally:
        saved.unlink()


def test_describe() -> None:
    """ReproErrors keep their code and message; anything else is internal."""
    assert describe(UserError("model.k: bad\nvalue")) == (EXIT_BAD_INPUT, "model.k: bad value")
    code, message = describe(ValueError("x"))
    assert code == EXIT_INTERNAL and message.startswith("internal error: ValueError: x; full traceback in ")
    Path(message.rsplit("full traceback in ", 1)[1]).unlink()


def test_ctrl_c_exits_130_with_one_line(tmp_path: Path) -> None:
    """SIGINT during a simulation: exit 130, one line, no traceback, nothing written."""
    proc = subprocess.Popen([sys.executable, "-m", "repro.cli", "experiment=fig8", "cache=false",
                             "sim.duration=200", f"results_dir={tmp_path}"], cwd=ROOT, env=env(),
                            stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    assert "experiment(s)" in proc.stderr.readline()  # type: ignore[union-attr]
    time.sleep(0.3)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert err.strip() == "repro: interrupted"
    assert not (tmp_path / "veldpaus1996").exists()


def test_ctrl_c_in_a_sweep_still_gathers_the_jobs_done(tmp_path: Path) -> None:
    """SIGINT during a sweep's second job: exit 130, and sweep.csv holds the first job's row and the
    second as "no result" (the jobs already done are not lost with the table)."""
    proc = subprocess.Popen([sys.executable, "-m", "repro.cli", "-m", "experiment=fig8", "cache=false",
                             "sim.duration=0.2,200", f"hydra.sweep.dir={tmp_path}"], cwd=ROOT, env=env(),
                            stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 240
    while not (tmp_path / "0" / "status.json").exists() or not (tmp_path / "1").is_dir():
        assert proc.poll() is None and time.monotonic() < deadline, "the first job did not finish"
        time.sleep(0.1)
    # Ctrl-C again every 2 s until it stops, as a user would: Python drops a KeyboardInterrupt raised
    # inside a finaliser ("Exception ignored in ..."), and the job's runs take a minute
    err = ""
    for _ in range(30):
        time.sleep(0.5)
        proc.send_signal(signal.SIGINT)
        try:
            _, err = proc.communicate(timeout=2)
            break
        except subprocess.TimeoutExpired:
            continue
    assert proc.returncode == 130, err
    assert err.strip().splitlines()[-1] == "repro: interrupted; the sweep's 2 job(s) so far gathered in sweep.csv"
    table = pd.read_csv(tmp_path / "sweep.csv")
    assert list(table["job"]) == [0, 1]
    assert table.loc[0, "status"] in ("ok", "claims failed") and table.loc[0, "sim.duration"] == 0.2
    assert table.loc[1, "status"] == "no result"


def test_help_of_its_own(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    """``repro --help``: usage, the papers, the exit codes, short; Hydra's help is --hydra-help."""
    from repro import cli

    monkeypatch.setattr(sys, "argv", ["repro", "--help"])
    with pytest.raises(SystemExit) as info:
        cli.main()
    assert info.value.code == 0
    text = capsys.readouterr().out
    assert text.startswith("usage: repro") and len(text.splitlines()) <= 40
    for needle in ("veldpaus1996", "tenbult1993", "raouf2013", "fat2010", "penafernandez_dcsv",
                   "exit status", "130", "README.md", "results_dir=", "--hydra-help"):
        assert needle in text
    listed = text.split("\npapers")[1].split("\n\n")[0].splitlines()[1:]
    assert len(listed) == 5 and not any(line.split()[0] == "all" for line in listed)
    assert "powered by Hydra" not in text


# --------------------------------------------------------------------------------------------------
# sweeps that always gather
# --------------------------------------------------------------------------------------------------


def _job(root: Path, num: int, k: float, code: int | None, reason: str = "", value: float | None = None) -> None:
    job = root / str(num)
    (job / ".hydra").mkdir(parents=True)
    (job / ".hydra" / "overrides.yaml").write_text(f"- model.k={k}\n")
    if value is not None:
        folder = job / "results" / "veldpaus1996"
        folder.mkdir(parents=True)
        (folder / "metrics.json").write_text(json.dumps({
            "c1": {"value": value, "status": "fail" if code == 1 else "pass"},
            "experiments": {"fig3": {"status": "ok"}}}))
    if code is not None:
        write_job_status(job, code, reason)


def test_gather_rows_for_refused_crashed_and_killed_jobs(tmp_path: Path) -> None:
    """Every job is a row with its reason; the sweep's code is the worst job's."""
    _job(tmp_path, 0, -1.0, 2, "model.k must be finite and >= 0")
    _job(tmp_path, 1, 0.46, 0, value=1.0)
    _job(tmp_path, 2, 5.0, 4, "internal error: RuntimeError: boom")
    _job(tmp_path, 3, 7.0, None)  # killed: no status, no results
    _job(tmp_path, 4, 9.0, 1, value=2.0)
    (tmp_path / "5").mkdir()
    (tmp_path / "5" / JOB_STATUS).write_text("{garbage")
    table = gather(tmp_path, ["model.k"])
    assert list(table["status"]) == ["bad input", "ok", "internal error", "no result", "claims failed",
                                     "no result"]
    assert list(table["exit_code"]) == [2, 0, 4, 3, 1, 3]
    assert "finite" in table["why"][0] and "boom" in table["why"][2]
    assert sweep_exit_code(table) == 4
    assert sweep_exit_code(table[table["exit_code"] < 3]) == 2
    assert sweep_exit_code(table[table["exit_code"] < 2]) == 1
    assert (tmp_path / "sweep.csv").exists()


_SWEEP = """
import sys
import repro.cli as cli
real = cli.make_plan
def plan(cfg, task):
    if float(cfg.model.k) == 5.0:
        raise RuntimeError("boom at k=5")
    return real(cfg, task)
cli.make_plan = plan
sys.argv = ["repro", *sys.argv[1:]]
cli.main()
"""


def test_sweep_with_a_bad_and_a_crashing_job(tmp_path: Path) -> None:
    """``model.k=-1,0.46,5``: the refused first job and the crashing third are rows with their reason,
    the good job runs, sweep.csv is written, and the sweep exits 4 (the worst job's code)."""
    proc = subprocess.run([sys.executable, "-c", _SWEEP, "-m", "experiment=fig3", "model.k=-1,0.46,5",
                           "sim.duration=0.2", f"hydra.sweep.dir={tmp_path}", f"cache_dir={tmp_path}/cache"],
                          cwd=ROOT, env=env(), capture_output=True, text=True, timeout=300)
    assert proc.returncode == EXIT_INTERNAL, proc.stderr
    table = pd.read_csv(tmp_path / "sweep.csv")
    assert list(table["model.k"]) == [-1.0, 0.46, 5.0]
    assert list(table["status"][[0, 2]]) == ["bad input", "internal error"]
    assert table["status"][1] in ("ok", "claims failed") and table["fig3.status"][1] == "ok"
    assert "model.k" in table["why"][0] and "boom at k=5" in table["why"][2]
    assert "sweep: job 0 bad input" in proc.stderr and "sweep: job 2 internal error" in proc.stderr
    assert (tmp_path / "1" / "results" / "veldpaus1996" / "metrics.json").exists()
