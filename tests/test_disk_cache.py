"""The envelope tables kept on disk across processes (batlib/_disk_cache.py): an entry is
found again only for the same inputs and the same library code, and equals the table
solved afresh, bitwise."""

import numpy as np
import pytest

import batlib
from batlib import _disk_cache, envelope

SMALL = dict(grip=None, speeds=(100.0, 150.0), n_points=2, n_modes=4)   # a small table: seconds


def _solve_refused(*args, **kwargs):
    raise AssertionError("solved again: the table should have come from the disk")


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv(_disk_cache.ENV, str(tmp_path))
    monkeypatch.setattr(envelope, "_CACHE", {})
    return tmp_path


def test_a_table_is_solved_once_and_read_back_bitwise(cache, monkeypatch):
    first = batlib.envelope_table("optimized", **SMALL)
    assert len(list(cache.glob("envelope-*.npz"))) == 1
    monkeypatch.setattr(envelope, "_CACHE", {})               # another process: memory empty
    monkeypatch.setattr(envelope, "flexible_impact", _solve_refused)
    again = batlib.envelope_table("optimized", **SMALL)
    assert again is not first
    for name in ("a", "speed", "stress", "section", "efficiency", "stress_by_stiffness", "peak_time"):
        assert np.array_equal(getattr(again, name), getattr(first, name)), name
    assert again.length == first.length and again.wood == first.wood and again.grip is None


@pytest.mark.parametrize("change", [dict(damping=0.02), dict(speeds=(100.0, 151.0)), dict(wood="white ash"),
                                    dict(profile="uniform"), dict(duration=0.004)])
def test_another_input_is_solved_afresh(cache, monkeypatch, change):
    batlib.envelope_table("optimized", **SMALL)
    monkeypatch.setattr(envelope, "_CACHE", {})
    monkeypatch.setattr(envelope, "flexible_impact", _solve_refused)
    kw = dict(SMALL, **change)
    with pytest.raises(AssertionError, match="solved again"):
        batlib.envelope_table(kw.pop("profile", "optimized"), **kw)


def test_changed_library_code_is_solved_afresh(cache, monkeypatch):
    batlib.envelope_table("optimized", **SMALL)
    monkeypatch.setattr(envelope, "_CACHE", {})
    monkeypatch.setattr(envelope, "flexible_impact", _solve_refused)
    monkeypatch.setattr(_disk_cache, "code_digest", lambda: "another version of batlib")
    with pytest.raises(AssertionError, match="solved again"):
        batlib.envelope_table("optimized", **SMALL)


def test_the_code_digest_changes_with_any_module(monkeypatch):
    """One changed byte in any module of batlib (here the stepper) gives another digest."""
    from pathlib import Path

    _disk_cache.code_digest.cache_clear()
    before = _disk_cache.code_digest()
    read = Path.read_bytes
    monkeypatch.setattr(Path, "read_bytes",
                        lambda self: read(self) + (b" " if self.name == "_stepping.py" else b""))
    _disk_cache.code_digest.cache_clear()
    try:
        assert _disk_cache.code_digest() != before
    finally:
        monkeypatch.undo()
        _disk_cache.code_digest.cache_clear()
    assert _disk_cache.code_digest() == before


def test_off_without_the_variable(tmp_path, monkeypatch):
    monkeypatch.delenv(_disk_cache.ENV, raising=False)
    monkeypatch.setattr(envelope, "_CACHE", {})
    monkeypatch.chdir(tmp_path)
    batlib.envelope_table("optimized", **SMALL)
    assert _disk_cache.load("envelope", ("anything",)) is None
    assert not list(tmp_path.rglob("*.npz"))
