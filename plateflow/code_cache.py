"""The code :mod:`dataclasses` and :class:`typing.ForwardRef` compile, compiled once and kept
on disk.

A ``@dataclass`` writes the source of its ``__init__``, ``__repr__``, ``__eq__`` (and, when
frozen, ``__setattr__``, ``__delattr__``, ``__hash__``) and compiles each with ``exec``:
~1 ms of CPU per class, the compiling nearly all of it.  A ``plateflow translate`` creates
about 90 dataclasses (its own, typer's, pydantic's, annotated_types'), ~50 ms of each run
(issue 15).  A pydantic model of a module with postponed annotations compiles each field's
annotation text (a :class:`typing.ForwardRef`): ~1400 in a translate, ~25 ms.
:func:`install` gives both modules a ``exec`` / ``compile`` of their own that takes the
code object of a text seen before from ``$PLATEFLOW_HOME/code-cache-v1-<python
version>.marshal`` (beside the regex cache, and off with the same ``PLATEFLOW_YAML_CACHE=0``)
and uses it as the builtin uses the text: the same code (compiled as they compile it: file
name ``<string>``, no inherited ``__future__`` flags), the same globals and namespace, so
the same methods and the same annotations.

The file (:class:`plateflow.disk_cache.MarshalCache`, as the regex cache's) is tied to the
interpreter (``sys.hexversion`` and the bytecode magic number, in its name and its header),
each entry to the exact source text; its first bytes are a checksum of the rest.  Since code
objects run, the file is read only when it belongs to this user and no one else may write
it (as written: mode 0600); any other file, a damaged or foreign one, means compiling as
usual (and a damaged file is replaced at exit).  The file is written once, when the process
ends and only if it learned something.  Only the CLI installs this
(:mod:`plateflow.cli.main`, before anything that defines a dataclass is imported); a library
user's process is left as it is.
"""

from __future__ import annotations

import builtins
import marshal
import sys
from types import CodeType
from typing import Any

from plateflow.cache_home import cache_file
from plateflow.disk_cache import MarshalCache

__all__ = ["cache_path", "install"]

FORMAT = "plateflow-code-cache-v1"
MAX_ENTRIES = 2048
"""Past this many entries the file keeps only the texts this process compiled or read (a
translate uses about 360; an edited dataclass writes new texts, the old ones age out so)."""

try:  # the bytecode's version: code objects of another one must never be read back
    from importlib.util import MAGIC_NUMBER as _MAGIC
except ImportError:  # pragma: no cover - an interpreter without it: no cache
    _MAGIC = None

Entry = bytes
"""A code object as ``marshal.dumps`` writes it: read back only when its text is run (the
file's few hundred entries load in ~1 ms; their code objects together would take ~7)."""
_memo: dict[str, CodeType] = {}  # this process's code objects, by mode and text
_installed = False


def cache_path() -> Any:
    """The cache file (a :class:`pathlib.Path`), or None where the cache is off."""
    if _MAGIC is None or sys.implementation.name != "cpython":
        return None
    return cache_file(f"code-cache-v1-{sys.hexversion:x}.marshal")


def _valid(entries: Any) -> bool:
    return isinstance(entries, dict) and all(type(entry) is bytes for entry in entries.values())


def _prune(merged: dict[str, Entry], extra: tuple[Any, ...]) -> tuple[dict[str, Entry], tuple]:
    if len(merged) > MAX_ENTRIES:
        merged = {key: entry for key, entry in merged.items() if key in _memo}
    return merged, ()


_cache = MarshalCache(cache_path, FORMAT, _MAGIC, valid=_valid, prune=_prune, owner_only=True)
"""The file's entries (by mode and text) and what this process learned, written at exit."""


def install() -> None:
    """Let :mod:`dataclasses` and :class:`typing.ForwardRef` compile through the cache
    (idempotent; nothing where the cache is off, and each only where its module compiles as
    the one this was written for: by the name ``exec``, ``compile``, looked up globally)."""
    global _installed
    import dataclasses
    import typing

    if _installed or cache_path() is None:
        return
    _installed = True
    create = getattr(dataclasses, "_create_fn", None)
    if create is not None and "exec" in create.__code__.co_names:
        dataclasses.exec = _exec  # type: ignore[attr-defined] - shadows the builtin there only
    if "compile" in typing.ForwardRef.__init__.__code__.co_names:
        typing.compile = _compile  # type: ignore[attr-defined]


def _exec(source: Any, globals: Any = None, locals: Any = None) -> None:  # noqa: A002
    """``exec(source, globals, locals)`` for :mod:`dataclasses` (which always passes its
    globals), a source text's code object from the cache."""
    if type(source) is str:
        source = _code(source, "exec")
    builtins.exec(source, globals, locals)


def _compile(source: Any, filename: Any, mode: str, flags: int = 0,
             dont_inherit: bool = False, optimize: int = -1) -> Any:
    """``compile`` for :class:`typing.ForwardRef` (an annotation's text, such as
    ``"float | None"``: pydantic makes one for every field of every model of a module that
    postpones its annotations, ~1400 in a translate, 375 different texts)."""
    if type(source) is str and filename == "<string>" and not flags and optimize == -1:
        return _code(source, mode)
    # typing has no __future__ flags to pass on: as if called from there
    return builtins.compile(source, filename, mode, flags, True, optimize)


def _code(source: str, mode: str) -> CodeType:
    """The code object of ``source`` compiled in ``mode`` as ``exec`` or ``compile`` called
    from a module without ``__future__`` imports compiles it (file name ``<string>``)."""
    key = f"{mode}:{source}"
    code = _memo.get(key)
    if code is None:
        code = _from_cache(key)
        if code is None:  # (a SyntaxError is the caller's, as from compile itself)
            code = builtins.compile(source, "<string>", mode, dont_inherit=True)
            _cache.learn(key, marshal.dumps(code))
        _memo[key] = code
    return code


def _from_cache(key: str) -> CodeType | None:
    entry = _cache.entries().get(key)
    if entry is None:
        return None
    try:
        code = marshal.loads(entry)
        if type(code) is not CodeType:
            raise TypeError("not a code object")
    except Exception:  # noqa: BLE001 - a damaged entry: compile it again, rewrite the file
        _cache.drop(key)
        return None
    return code


def _write() -> None:
    """What the process does at exit (:meth:`MarshalCache.write`)."""
    _cache.write()
