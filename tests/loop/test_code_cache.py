"""The on-disk cache of the code :mod:`dataclasses` and :class:`typing.ForwardRef` compile
(issue 15) gives the methods ``exec`` and the annotations ``compile`` would have made, or
is not used.

Each test has its own ``$PLATEFLOW_HOME`` and a fresh in-process state
(:mod:`tests.loop.cache_state`).  The cache is put in front of
:mod:`dataclasses` only for the test (the CLI installs it for good).
"""

from __future__ import annotations

import builtins
import dataclasses
import marshal
import os
import subprocess
import sys
import typing
import zlib
from pathlib import Path

import pytest

from plateflow import code_cache
from tests.loop.cache_state import next_process as _next_process

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture
def home(cache_home):
    """A home of the test's own (tests/loop/conftest.py)."""
    return cache_home


def _define(cached: bool, monkeypatch) -> tuple[type, type]:
    """A plain and a frozen dataclass, through the cache or through ``exec`` itself."""
    with monkeypatch.context() as patch:  # (the CLI, imported by another test, installs it)
        patch.setattr(dataclasses, "exec", code_cache._exec if cached else builtins.exec,
                      raising=False)

        @dataclasses.dataclass
        class Well:
            name: str
            volume: float = 0.0
            tags: list[str] = dataclasses.field(default_factory=list)

        @dataclasses.dataclass(frozen=True, order=True)
        class Spot:
            row: int
            column: int = 1

    return Well, Spot


METHODS = ("__init__", "__repr__", "__eq__", "__setattr__", "__delattr__", "__hash__",
           "__lt__", "__ge__")


def _same_classes(cached: tuple[type, type], plain: tuple[type, type]) -> None:
    for ours, theirs in zip(cached, plain, strict=True):
        for name in METHODS:
            mine, other = ours.__dict__.get(name), theirs.__dict__.get(name)
            assert (mine is None) == (other is None), name
            if mine is not None and hasattr(mine, "__code__"):
                assert mine.__code__ == other.__code__, name
                assert mine.__annotations__ == other.__annotations__, name  # not strings
                assert mine.__defaults__ == other.__defaults__, name
    well_class, spot_class = cached
    well = well_class("A1")
    assert (repr(well), well == well_class("A1", 0.0, []), well.tags) == \
        ("_define.<locals>.Well(name='A1', volume=0.0, tags=[])", True, [])
    assert well_class("A1").tags is not well.tags  # the factory runs per instance
    spot = spot_class(2)
    with pytest.raises(dataclasses.FrozenInstanceError):
        spot.row = 3  # type: ignore[misc]
    assert hash(spot) == hash(spot_class(2, 1)) and spot < spot_class(3)


def test_methods_made_through_the_cache_are_execs_own(home, monkeypatch):
    plain = _define(False, monkeypatch)
    first = _define(True, monkeypatch)
    assert code_cache._cache.learned  # compiled, to be written at exit
    _same_classes(first, plain)
    _next_process()
    second = _define(True, monkeypatch)
    assert not code_cache._cache.learned  # every text came back from the file
    _same_classes(second, plain)


def test_the_file_is_written_only_by_a_process_that_learned_something(home, monkeypatch):
    _define(True, monkeypatch)
    _next_process()
    path = code_cache.cache_path()
    written = path.stat().st_mtime_ns
    assert path.stat().st_mode & 0o777 == 0o600
    _define(True, monkeypatch)
    _next_process()
    assert path.stat().st_mtime_ns == written


@pytest.mark.parametrize("spoil", ["flip", "foreign", "not code", "open to others"])
def test_a_damaged_foreign_or_shared_file_is_not_read(home, monkeypatch, spoil):
    plain = _define(False, monkeypatch)
    _define(True, monkeypatch)
    _next_process()
    path = code_cache.cache_path()
    data = bytearray(path.read_bytes())
    if spoil == "flip":
        data[len(data) // 2] ^= 0x40
        path.write_bytes(bytes(data))
    elif spoil in ("foreign", "not code"):
        head, version, magic, entries = marshal.loads(bytes(data[4:]))
        payload = marshal.dumps(("plateflow-code-cache-v1", 0, b"????", {}) if spoil == "foreign"
                                else (head, version, magic, dict.fromkeys(entries,
                                                                          marshal.dumps(42))))
        path.write_bytes(zlib.crc32(payload).to_bytes(4, "little") + payload)
    else:
        path.chmod(0o666)  # anyone could have put code in it
    again = _define(True, monkeypatch)
    assert code_cache._cache.learned  # compiled as usual
    _same_classes(again, plain)
    _next_process()  # the file is replaced by a good one, this user's alone
    assert path.stat().st_mode & 0o777 == 0o600
    _define(True, monkeypatch)
    assert not code_cache._cache.learned


def test_annotations_compiled_through_the_cache_are_compiles_own(home, monkeypatch):
    texts = ["float | None", "list[tuple[int, str]]", "dict[str, 'Well']", "*tuple[int]"]
    plain = [typing.ForwardRef(text) for text in texts]
    for _ in range(2):
        monkeypatch.setattr(typing, "compile", code_cache._compile, raising=False)
        cached = [typing.ForwardRef(text) for text in texts]
        with pytest.raises(SyntaxError, match="Forward reference must be an expression"):
            typing.ForwardRef("float |")
        hints = typing.get_type_hints(_Hinted)  # (postponed: its annotations are texts)
        monkeypatch.undo()
        for ours, theirs in zip(cached, plain, strict=True):
            assert ours == theirs and ours.__forward_code__ == theirs.__forward_code__
        assert hints == {"a": float | None, "b": list[tuple[int, str]]}
        _next_process()
    assert not code_cache._cache.learned and code_cache.cache_path().exists()


class _Hinted:
    a: float | None
    b: list[tuple[int, str]]


def _installed(env: dict[str, str]) -> str:
    script = ("import dataclasses\nfrom plateflow.cli.main import app\n"
              "import typing\n"
              "print(getattr(dataclasses, 'exec', None) is not None, "
              "getattr(typing, 'compile', None) is not None)\n")
    done = subprocess.run([sys.executable, "-c", script], cwd=REPO, capture_output=True,
                          text=True, timeout=120, env={**os.environ, **env})
    assert done.returncode == 0, done.stderr
    return done.stdout.strip()


def test_the_cli_installs_it_unless_the_caches_are_off(tmp_path):
    home = str(tmp_path)
    assert _installed({"PLATEFLOW_HOME": home, "PLATEFLOW_YAML_CACHE": "1"}) == "True True"
    assert list(tmp_path.glob("code-cache-v1-*.marshal"))  # typer's dataclasses, at exit
    assert _installed({"PLATEFLOW_HOME": home, "PLATEFLOW_YAML_CACHE": "0"}) == "False False"
