"""The file both compiled-code caches keep in ``$PLATEFLOW_HOME``: read once, merged back at
exit.

:mod:`plateflow.regex_cache` (regular-expression programs) and :mod:`plateflow.code_cache`
(the code :mod:`dataclasses` and :class:`typing.ForwardRef` compile) each keep a dict of
entries in one file of their own: a CRC-32 of the rest (a flipped bit must never become a
different program or code object that is then run), then ``marshal`` of ``(format,
sys.hexversion, magic, entries, *extra)``.  The file is tied to the interpreter that wrote
it (its version and the bytecode or ``_sre`` magic number, in the header and in the file's
name); anything that does not fit - another version, a damaged or foreign file - reads as
no file, and such a file is replaced at exit.  A cache ``owner_only`` (code that runs) reads
its file only when it belongs to this user and no one else may write it (as written: mode
0600).  The file is written once, when the process ends and only if it learned something,
whole, through :func:`plateflow.cache_home.write_atomic`, merged with the file as it is then
(another process may have written it meanwhile).
"""

from __future__ import annotations

import atexit
import marshal
import os
import sys
import zlib
from collections.abc import Callable
from pathlib import Path
from typing import Any

from plateflow.cache_home import write_atomic

__all__ = ["MarshalCache", "digest"]

_DIGEST = 4  # bytes of the CRC-32 the file starts with

Prune = Callable[[dict[Any, Any], tuple[Any, ...]], tuple[dict[Any, Any], tuple[Any, ...]]]
"""``prune(merged, extra)``: the entries and extra values to write, from everything known at
exit (the file's entries and this process's) and the file's extra values."""


def digest(payload: bytes) -> bytes:
    """The checksum the file starts with: a CRC-32 of ``payload``, the rest of the file."""
    return zlib.crc32(payload).to_bytes(_DIGEST, "little")


def _trusted(stat: os.stat_result) -> bool:
    """The file is this user's and only this user may write it."""
    getuid = getattr(os, "getuid", None)
    return (getuid is None or stat.st_uid == getuid()) and not stat.st_mode & 0o022


class MarshalCache:
    """The entries of one cache file, as this process knows them.

    ``path()`` names the file (None: caching is off); ``valid(entries, *extra)`` says whether
    what a file holds has this cache's form; ``extra`` is what a cache keeps beside its
    entries when there is no file (the regex cache's count of writes and its stamps);
    ``prune`` decides what is written (see :data:`Prune`).
    """

    def __init__(self, path: Callable[[], Path | None], form: str, magic: Any, *,
                 valid: Callable[..., bool], prune: Prune, extra: tuple[Any, ...] = (),
                 owner_only: bool = False) -> None:
        self.path = path
        self.head = (form, sys.hexversion, magic)
        self.valid = valid
        self.prune = prune
        self.no_extra = extra
        self.owner_only = owner_only
        self._registered = False
        self.forget()

    def forget(self) -> None:
        """Know nothing, as a new process (the file is read again on first use)."""
        self.disk: dict[Any, Any] | None = None  # the file's entries; None: not read yet
        self.learned: dict[Any, Any] = {}  # entries this process added, written at exit
        self.rewrite = False  # the file was damaged or foreign: write it even if nothing new
        self.extra = self.no_extra

    def entries(self) -> dict[Any, Any]:
        """The file's entries and those learned since (the file is read on first use)."""
        if self.disk is None:
            self.disk = self._read()
        return self.disk

    def learn(self, key: Any, entry: Any) -> None:
        """Keep ``entry`` under ``key``, for this process and for the file at exit."""
        self.entries()[key] = self.learned[key] = entry
        self._register()

    def drop(self, key: Any) -> None:
        """Forget a damaged entry; the file is rewritten at exit."""
        self.entries().pop(key, None)
        self.damaged()

    def damaged(self) -> None:
        """The file is to be replaced at exit, even if nothing new is learned."""
        self.rewrite = True
        self._register()

    def _read(self) -> dict[Any, Any]:
        self.extra = self.no_extra
        path = self.path()
        if path is None:
            return {}
        try:
            with open(path, "rb") as handle:
                if self.owner_only and not _trusted(os.fstat(handle.fileno())):
                    return {}
                data = handle.read()
        except OSError:
            return {}  # none yet, or unreadable
        try:
            if data[:_DIGEST] != digest(data[_DIGEST:]):
                raise ValueError("a damaged cache file")
            read = marshal.loads(data[_DIGEST:])
            if type(read) is not tuple or read[:3] != self.head or \
                    len(read) != 4 + len(self.no_extra) or not self.valid(*read[3:]):
                raise ValueError("a foreign cache file")
        except Exception:  # noqa: BLE001 - marshal raises EOFError, ValueError, TypeError ...
            self.damaged()
            return {}
        self.extra = read[4:]
        return read[3]

    def _register(self) -> None:
        if not self._registered:
            self._registered = True
            atexit.register(self.write)

    def write(self) -> None:
        """Merge what this process learned into the file as it is now and replace it whole
        (nothing where caching is off or nothing is to be written)."""
        path = self.path()
        if path is None or not (self.learned or self.rewrite):
            return
        self.disk = None
        merged, extra = self.prune({**self.entries(), **self.learned}, self.extra)
        try:
            payload = marshal.dumps((*self.head, merged, *extra))
        except ValueError:  # pragma: no cover - a value marshal cannot write: no cache
            return
        if write_atomic(path, digest(payload) + payload):
            self.learned.clear()
            self.rewrite = False
