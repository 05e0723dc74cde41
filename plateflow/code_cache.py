"""The methods :mod:`dataclasses` writes, compiled once and kept on disk.

A ``@dataclass`` writes the source of its ``__init__``, ``__repr__``, ``__eq__`` (and, when
frozen, ``__setattr__``, ``__delattr__``, ``__hash__``) and compiles each with ``exec``:
~1 ms of CPU per class, the compiling nearly all of it.  A ``plateflow translate`` creates
about 90 dataclasses (its own, typer's, pydantic's, annotated_types'), ~50 ms of each run
(issue 15).  :func:`install` gives the :mod:`dataclasses` module an ``exec`` of its own that
takes the code object of a source text it has seen before from
``$PLATEFLOW_HOME/code-cache-v1-<python version>.marshal`` (beside the regex cache, and off
with the same ``PLATEFLOW_YAML_CACHE=0``) and runs it as ``exec`` runs the text: the same
code (compiled as ``exec`` compiles it: file name ``<string>``, no inherited ``__future__``
flags), the same globals and namespace, so the same methods.

The file is tied to the interpreter (``sys.hexversion`` and the bytecode magic number, in its
name and its header), each entry to the exact source text; its first bytes are a checksum
of the rest.  Since code objects run, the file is read only when it belongs to this user
and no one else may write it (as written: mode 0600); any other file, a damaged or foreign
one, means compiling as usual (and a damaged file is replaced at exit).  The file is written
once, when the process ends and only if it learned something, through a temporary file and
a rename.  Only the CLI installs this (:mod:`plateflow.cli.main`, before anything that
defines a dataclass is imported); a library user's process is left as it is.
"""

from __future__ import annotations

import atexit
import builtins
import marshal
import os
import sys
import zlib
from types import CodeType
from typing import Any

from plateflow.cache_home import cache_file, write_atomic

__all__ = ["cache_path", "install"]

FORMAT = "plateflow-code-cache-v1"
MAX_ENTRIES = 2048
"""Past this many entries the file keeps only the texts this process compiled or read (a
translate uses about 360; an edited dataclass writes new texts, the old ones age out so)."""
_DIGEST = 4  # the file starts with a CRC-32 of the rest

try:  # the bytecode's version: code objects of another one must never be read back
    from importlib.util import MAGIC_NUMBER as _MAGIC
except ImportError:  # pragma: no cover - an interpreter without it: no cache
    _MAGIC = None

Entry = bytes
"""A code object as ``marshal.dumps`` writes it: read back only when its text is run (the
file's few hundred entries load in ~1 ms; their code objects together would take ~7)."""
_disk: dict[str, Entry] | None = None  # the file's entries; None: not read yet
_learned: dict[str, Entry] = {}  # entries this process compiled, written at exit
_used: set[str] = set()  # texts this process ran
_rewrite = False  # the file was damaged or foreign: write it even if nothing was learned
_installed = False


def cache_path() -> Any:
    """The cache file (a :class:`pathlib.Path`), or None where the cache is off."""
    if _MAGIC is None or sys.implementation.name != "cpython":
        return None
    return cache_file(f"code-cache-v1-{sys.hexversion:x}.marshal")


def install() -> None:
    """Let :mod:`dataclasses` compile through the cache (idempotent; nothing where the cache
    is off or this interpreter's :mod:`dataclasses` is not one this was written for)."""
    global _installed
    import dataclasses

    if _installed or cache_path() is None or not hasattr(dataclasses, "_create_fn"):
        return
    _installed = True
    dataclasses.exec = _exec  # type: ignore[attr-defined] - a module global shadows the builtin


def _exec(source: Any, globals: Any = None, locals: Any = None) -> None:  # noqa: A002
    """``exec(source, globals, locals)``, a source text's code object from the cache."""
    if type(source) is str:
        code = _from_cache(source)
        if code is None:
            # as exec compiles a text: "<string>", and dataclasses' own (no) future flags
            code = builtins.compile(source, "<string>", "exec", dont_inherit=True)
            _entries()[source] = _learned[source] = marshal.dumps(code)
            _register()
        _used.add(source)
        source = code
    builtins.exec(source, globals, locals)


def _from_cache(source: str) -> CodeType | None:
    global _rewrite
    entry = _entries().get(source)
    if entry is None:
        return None
    try:
        code = marshal.loads(entry)
        if type(code) is not CodeType:
            raise TypeError("not a code object")
    except Exception:  # noqa: BLE001 - a damaged entry: compile it again, rewrite the file
        del _entries()[source]
        _rewrite = True
        _register()
        return None
    return code


def _digest(payload: bytes) -> bytes:
    return zlib.crc32(payload).to_bytes(_DIGEST, "little")


def _trusted(stat: os.stat_result) -> bool:
    """The file is this user's and only this user may write it (it holds code that runs)."""
    getuid = getattr(os, "getuid", None)
    return (getuid is None or stat.st_uid == getuid()) and not stat.st_mode & 0o022


def _read() -> dict[str, Entry]:
    """The file's entries; {} where there is none or it is not to be trusted, and {}
    (marked for rewriting) where it is damaged or was written by another interpreter."""
    global _rewrite
    path = cache_path()
    if path is None:
        return {}
    try:
        with open(path, "rb") as handle:
            if not _trusted(os.fstat(handle.fileno())):
                return {}
            data = handle.read()
    except OSError:
        return {}  # none yet, or unreadable
    try:
        if data[:_DIGEST] != _digest(data[_DIGEST:]):
            raise ValueError("a damaged cache file")
        head, version, magic, entries = marshal.loads(data[_DIGEST:])
        if (head, version, magic) != (FORMAT, sys.hexversion, _MAGIC) or \
                not isinstance(entries, dict) or \
                not all(type(entry) is bytes for entry in entries.values()):
            raise ValueError("a foreign cache file")
    except Exception:  # noqa: BLE001 - marshal raises EOFError, ValueError, TypeError ...
        _rewrite = True
        _register()
        return {}
    return entries


def _entries() -> dict[str, Entry]:
    global _disk
    if _disk is None:
        _disk = _read()
    return _disk


_registered = False


def _register() -> None:
    global _registered
    if not _registered:
        _registered = True
        atexit.register(_write)


def _write() -> None:
    """Merge what this process learned into the file as it is now (another process may
    have written it meanwhile) and replace it whole."""
    global _rewrite, _disk
    path = cache_path()
    if path is None or not (_learned or _rewrite):
        return
    _disk = None
    merged = {**_entries(), **_learned}
    if len(merged) > MAX_ENTRIES:
        merged = {text: code for text, code in merged.items() if text in _used}
    payload = marshal.dumps((FORMAT, sys.hexversion, _MAGIC, merged))
    if write_atomic(path, _digest(payload) + payload):
        _learned.clear()
        _rewrite = False
