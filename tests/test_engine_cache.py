"""The derivation cache: keyed by every input, atomic, corrupted entries rebuilt."""

import json

import pytest

from chapman import cache
from chapman.spec import MonoSpec


def test_key_changes_exactly_when_an_input_changes():
    base = MonoSpec(3, 2)
    variants = [
        MonoSpec(2, 2),
        MonoSpec(3, 3),
        MonoSpec(3, 2, "hcs"),
        MonoSpec(3, 2, hcs_cumulants=2),
    ]
    keys = {cache._key(base, "linear")} | {cache._key(v, "linear") for v in variants}
    keys.add(cache._key(base, "full"))
    assert len(keys) == len(variants) + 2
    assert cache._key(MonoSpec(3, 2), "linear") == cache._key(base, "linear")


def test_corrupted_entry_is_detected_and_rebuilt(tmp_path, monkeypatch):
    monkeypatch.setenv("CHAPMAN_CACHE", str(tmp_path))
    spec = MonoSpec(2, 1)
    first = cache.cached_exact(spec)
    entry = tmp_path / f"{cache._key(spec, 'linear')}.json"
    data = json.loads(entry.read_text())
    data["payload"]["eta"][0][0] = "12345"  # silently wrong numbers
    entry.write_text(json.dumps(data))
    with pytest.warns(UserWarning, match="corrupted"):
        again = cache.cached_exact(spec)
    assert again == first
    entry.write_text('{"key": "trunc')  # a half-written file
    with pytest.warns(UserWarning, match="corrupted"):
        assert cache.cached_exact(spec) == first
    assert json.loads(entry.read_text())["key"]  # rebuilt entry is whole


def test_cached_system_round_trip(tmp_path, monkeypatch):
    monkeypatch.setenv("CHAPMAN_CACHE", str(tmp_path))
    fresh = cache.cached_system(3, 3, "hcs", "thermal")  # derives and writes
    loaded = cache.cached_system(3, 3, "hcs", "thermal")  # reads
    assert "collision_matrix" in loaded.__dict__  # really served from disk
    for name in cache.SYSTEM_FIELDS:
        assert getattr(loaded, name) == getattr(fresh, name)


def test_cache_can_be_disabled(tmp_path, monkeypatch):
    monkeypatch.setenv("CHAPMAN_CACHE", "off")
    assert cache.cache_dir() is None
    assert cache.cached_exact(MonoSpec(3, 1))["eta"] is not None
