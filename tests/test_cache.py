"""The content-addressed Result cache: hits, misses and why, corrupt entries."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
from pandas.testing import assert_frame_equal

from repro.cache import CacheKey, ResultCache, canonical, code_digest, cpu_signature, dependency_versions
from repro.results import Result

CONFIG = {"model": {"k": 0.46, "w": [30.0, 9.0, 20.0]}, "integrator": {"dt": 0.01}}
VERSIONS = {"python": "3.11.7", "numpy": "2.4.6"}


def result() -> Result:
    """A small Result."""
    return Result("fig3", pd.DataFrame({"t": [0.0, 0.01], "x": [0.1, 0.0999]}), {"n": 2}, "ok", "",
                  0.5, 0.01)


def test_hit_when_nothing_changed(tmp_path: Path) -> None:
    """The same config, code and versions give the stored Result back."""
    cache = ResultCache(tmp_path)
    key = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    assert cache.get("p/fig3", key).result is None
    cache.put("p/fig3", key, result())
    found = cache.get("p/fig3", CacheKey.of("fig3", dict(CONFIG), dict(VERSIONS), code="c1"))
    assert found.result is not None and found.reason.startswith("cached")
    assert_frame_equal(found.result.data, result().data)
    assert found.result.scalars == {"n": 2}


def test_key_is_canonical() -> None:
    """Key order in the config does not matter; values do."""
    a = CacheKey.of("fig3", {"a": 1, "b": [1, 2]}, VERSIONS, code="c")
    b = CacheKey.of("fig3", {"b": [1, 2], "a": 1}, VERSIONS, code="c")
    assert a.value == b.value
    assert canonical({"b": 1, "a": 2}) == '{"a":2,"b":1}'


def test_misses_say_what_changed(tmp_path: Path) -> None:
    """A changed parameter, dependency version or source file is a miss that names the part."""
    cache = ResultCache(tmp_path)
    cache.put("p/fig3", CacheKey.of("fig3", CONFIG, VERSIONS, code="c1"), result())
    changed_config = {**CONFIG, "model": {"k": 1.0, "w": [30.0, 9.0, 20.0]}}
    miss = cache.get("p/fig3", CacheKey.of("fig3", changed_config, VERSIONS, code="c1"))
    assert miss.result is None and miss.reason == "computed: config changed"
    miss = cache.get("p/fig3", CacheKey.of("fig3", CONFIG, {**VERSIONS, "numpy": "9.9"}, code="c1"))
    assert miss.result is None and miss.reason == "computed: dependencies changed"
    miss = cache.get("p/fig3", CacheKey.of("fig3", CONFIG, VERSIONS, code="c2"))
    assert miss.result is None and miss.reason == "computed: code changed"


def test_corrupt_entry_is_ignored_and_rebuilt(tmp_path: Path) -> None:
    """An altered entry is a miss that says so; storing again repairs it."""
    cache = ResultCache(tmp_path)
    key = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    cache.put("p/fig3", key, result())
    entry = tmp_path / key.value[:2] / key.value
    (entry / "data" / "result.json").write_text("{not json")
    miss = cache.get("p/fig3", key)
    assert miss.result is None and miss.reason.startswith("cache entry corrupt")
    cache.put("p/fig3", key, result())
    assert cache.get("p/fig3", key).result is not None


def test_failed_results_are_not_stored(tmp_path: Path) -> None:
    """A failed experiment is recomputed next time."""
    cache = ResultCache(tmp_path)
    key = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    failed = Result("fig3", pd.DataFrame({"t": []}), {}, "failed", "boom", 0.1, 0.0)
    cache.put("p/fig3", key, failed)
    assert cache.get("p/fig3", key).result is None


def test_code_digest_covers_the_package() -> None:
    """The code digest is a stable hex digest of the package's sources."""
    assert code_digest() == code_digest() and len(code_digest()) == 64


def test_index_records_are_written_in_batches_and_merged_with_other_writers(tmp_path: Path,
                                                                           monkeypatch) -> None:  # noqa: ANN001
    """Within FLUSH_S a record waits in the process (its own misses already see it); flush() writes it,
    merged under the lock with another writer's; with FLUSH_S = 0 every record is written at once."""
    import json

    import repro.cache as cache_mod

    a, b = ResultCache(tmp_path), ResultCache(tmp_path)
    key = CacheKey.of("fig3", CONFIG, VERSIONS, code="c1")
    a.put("p/fig3", key, result())
    b.put("p/fig4", CacheKey.of("fig4", CONFIG, VERSIONS, code="c1"), result())
    assert not (tmp_path / "index.json").exists()
    moved = CacheKey.of("fig3", CONFIG, VERSIONS, code="c2")
    (tmp_path / key.value[:2] / key.value).rename(tmp_path / "gone")  # the entry lost: a miss
    assert a.get("p/fig3", moved).reason == "computed: code changed"  # its own record, not yet written
    a.flush()
    b.flush()
    assert set(json.loads((tmp_path / "index.json").read_text())) == {"p/fig3", "p/fig4"}
    monkeypatch.setattr(cache_mod, "FLUSH_S", 0.0)
    c = ResultCache(tmp_path)
    c.put("p/fig5", CacheKey.of("fig5", CONFIG, VERSIONS, code="c1"), result())
    assert set(json.loads((tmp_path / "index.json").read_text())) == {"p/fig3", "p/fig4", "p/fig5"}


def test_cpu_signature_names_the_model_and_the_kernel_extensions(tmp_path: Path) -> None:
    """The first processor's model, family and those of its flags that decide the numerical kernels, in a
    fixed order; elsewhere (no /proc/cpuinfo) the machine name."""
    info = tmp_path / "cpuinfo"
    info.write_text("processor\t: 0\nvendor_id\t: AuthenticAMD\ncpu family\t: 25\nmodel\t\t: 1\n"
                    "model name\t: AMD EPYC 7B13\nflags\t\t: fpu sse2 fma avx2 sha_ni\n\n"
                    "processor\t: 1\nmodel name\t: other\nflags\t\t: avx512f\n")
    assert cpu_signature(info) == "AMD EPYC 7B13 (family 25, model 1): avx2 fma"
    info.write_text("processor\t: 0\nmodel name\t: X\ncpu family\t: 6\nmodel\t: 85\n"
                    "flags\t: avx512vl avx512f fma avx2 avx512bw avx512dq avx512cd\n")
    assert cpu_signature(info) == "X (family 6, model 85): avx2 fma avx512f avx512cd avx512bw avx512dq avx512vl"
    info.write_text("processor\t: 0\nmodel name\t: old\nflags\t: sse2\n")
    assert cpu_signature(info).endswith(": no avx2")
    assert cpu_signature(tmp_path / "missing")  # the machine name, never an error


def test_the_processor_is_part_of_every_key() -> None:
    """A Result computed on another processor is not this one's (the kernels round differently): the
    signature is in the dependency part of every content address, first, as the provenance shows it."""
    versions = dependency_versions()
    assert list(versions)[0] == "cpu" and versions["cpu"] == cpu_signature()
    cfg = {"a": 1.0}
    other = {**versions, "cpu": "another processor (family 0, model 0): avx2 fma"}
    assert CacheKey.of("e", cfg).value == CacheKey.of("e", cfg, versions).value
    assert CacheKey.of("e", cfg).value != CacheKey.of("e", cfg, other).value
