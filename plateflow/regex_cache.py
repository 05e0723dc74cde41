"""``re.compile`` for plateflow's own patterns, with the compiled programs kept on disk.

CPython compiles a regular expression in pure Python: ``re._parser.parse`` reads the
pattern and ``re._compiler._code`` turns it into a list of integers, the program that
``_sre.compile`` then wraps in a :class:`re.Pattern` (a C call of a few microseconds).  A
``plateflow translate`` compiles over a thousand patterns this way, about a quarter of its
CPU time (issue 15), in every process.  :func:`compile` keeps each program with its flags
and group names in ``$PLATEFLOW_HOME/regex-cache-v1-<python version>.marshal`` (beside the
run store and the YAML cache, and off with the same ``PLATEFLOW_YAML_CACHE=0``), and
rebuilds the pattern from it with ``_sre.compile``.

What comes back is the pattern ``re.compile`` gives (they compare equal: CPython compares
pattern text, flags and program).  The file is tied to the interpreter that wrote it
(``sys.hexversion`` and ``_sre.MAGIC``, in its name and in its header), each entry to the
exact pattern text and flags; anything that does not fit - another version, a damaged or
foreign file (its first bytes are a checksum of the rest), an entry ``_sre.compile`` refuses,
an interpreter without these internals - means ``re.compile`` as usual, and a damaged
file is replaced at exit.  The file is
written once, when the process ends and only if it learned something, through a
temporary file and a rename (two processes writing at once leave one whole file).

``compile(pattern, flags, start=hook)`` lets the caller rewrite the program once, before it
is kept: the parser (:func:`plateflow.parse.first_chars.start_program`) gives a pattern the
set of characters a match can start with, which ``_sre`` uses to skip other places (same
matches, a different program, so such a pattern is kept under a key of its own and is not
put in ``re``'s cache: ``re.compile`` of the same text still gives ``re``'s program).
"""

from __future__ import annotations

import atexit
import contextlib
import marshal
import re
import sys
import zlib
from array import array
from collections.abc import Callable
from typing import Any

from plateflow.cache_home import cache_file, write_atomic

__all__ = ["compile", "cache_path"]

try:  # CPython's internals (3.11+); without them this module is just re.compile
    import _sre
    from re import _compiler, _parser  # type: ignore[attr-defined]

    _MAGIC: int | None = int(_sre.MAGIC)
    _code = _compiler._code
    _parse = _parser.parse
    if array("I").itemsize != _sre.CODESIZE:
        raise ImportError("the program's word size is not 32 bits")
except (ImportError, AttributeError):  # pragma: no cover - another implementation
    _MAGIC = None

FORMAT = "plateflow-regex-cache-v1"
MAX_ENTRIES = 2048
"""Past this many entries the file keeps only the patterns this process used (a translate
uses about 300, some of them built from the lexicon: an edited table, or a parser that
builds a pattern differently from run to run, adds new ones; one entry is ~2 kB)."""
KEEP_WRITES = 64
"""An entry that none of the last this-many writing processes used is dropped: the file
does not grow with patterns nobody compiles any more (each write counts one generation;
a process that learned nothing writes nothing, so a settled cache keeps everything)."""

_DIGEST = 4  # the file starts with a CRC-32 of the rest: a flipped bit must not become a
# different program that _sre.compile would accept (it checks a program's form, not its sense)
_WORD = "I"  # a program is kept as the bytes of an array of unsigned 32-bit words (_sre's
# CODESIZE): marshal reads one bytes object far faster than a list of ints
_BYPASS = re.DEBUG | re.TEMPLATE  # flags whose side effects (printing, warnings) re keeps
Entry = tuple[int, bytes, int, dict[str, int], tuple[Any, ...]]
"""(flags, program, groups - 1, group index, index group): ``_sre.compile``'s arguments."""

_memo: dict[tuple[str, int], re.Pattern[str]] = {}  # this process's patterns, as re._cache
_started: dict[tuple[str, int], re.Pattern[str]] = {}  # those compiled with a start hook
_START_KEY = 1 << 30
"""Added to the flags of the key (not of the pattern) of a program rewritten by a start hook:
the file keeps it apart from ``re``'s own program of the same text (re's flags are < 1 << 9)."""
StartHook = Callable[[str, int, Any, list[int]], "list[int] | None"]
"""``hook(pattern, flags, parsed, program)``: the rewritten program, or None to keep it; its
``version`` attribute (0 to 1023) is part of the key, so a hook that changes is given a new
number and the programs of its old version are not read back."""
_disk: dict[tuple[str, int], Entry] | None = None  # the file's entries; None: not read yet
_learned: dict[tuple[str, int], Entry] = {}  # entries this process added, written at exit
_rewrite = False  # the file was damaged or foreign: write it even if nothing was learned
_generation = 0  # the file's count of writes
_stamps: dict[tuple[str, int], int] = {}  # the generation that last used each entry


def cache_path() -> Any:
    """The cache file (a :class:`pathlib.Path`), or None where the cache is off."""
    if _MAGIC is None:
        return None
    return cache_file(f"regex-cache-v1-{sys.hexversion:x}-{_MAGIC}.marshal")


def compile(pattern: str, flags: int = 0,  # noqa: A001 - re's name
            start: StartHook | None = None) -> re.Pattern[str]:
    """``re.compile(pattern, flags)``, from the on-disk cache where it holds the program.

    ``start`` may rewrite the program once (see the module's docstring); the pattern it gives
    must match exactly as ``re.compile``'s.  Errors are ``re.compile``'s own (a bad pattern
    raises :class:`re.error`)."""
    flags = int(flags)
    if start is not None:
        return _compile_started(pattern, flags, start)
    key = (pattern, flags)
    found = _memo.get(key)
    if found is not None:
        return found
    if _MAGIC is None or type(pattern) is not str or flags & _BYPASS:
        compiled = re.compile(pattern, flags)
    else:
        compiled = _from_cache(key) or _fresh(key)
        _share(pattern, flags, compiled)
    _memo[key] = compiled
    return compiled


def _compile_started(pattern: str, flags: int, start: StartHook) -> re.Pattern[str]:
    # the hook's version is in the key too: a program a changed hook wrote is not read back
    key = (pattern, flags | _START_KEY | (int(getattr(start, "version", 0)) % 1024) << 20)
    found = _started.get(key)
    if found is not None:
        return found
    if _MAGIC is None or type(pattern) is not str or flags & (_BYPASS | ~0x1FF):
        compiled = re.compile(pattern, flags)  # no internals to rewrite: re's own program
    else:
        compiled = _from_cache(key) or _fresh(key, flags, start)
    _started[key] = compiled
    return compiled


def _share(pattern: str, flags: int, compiled: re.Pattern[str]) -> None:
    """Put the pattern in ``re``'s own cache as ``re.compile`` would have: a later
    ``re.compile`` or ``re.search`` of the same text gets this very object."""
    cache = getattr(re, "_cache", None)
    if not isinstance(cache, dict):
        return  # pragma: no cover - another implementation of re
    if len(cache) >= getattr(re, "_MAXCACHE", 512):
        with contextlib.suppress(StopIteration, RuntimeError, KeyError):  # another thread
            del cache[next(iter(cache))]  # re drops its oldest entry too
    cache[type(pattern), pattern, flags] = compiled


def _from_cache(key: tuple[str, int]) -> re.Pattern[str] | None:
    global _rewrite
    entry = _entries().get(key)
    if entry is None:
        return None
    try:
        flags, program, groups, groupindex, indexgroup = entry
        return _sre.compile(key[0], flags, array(_WORD, program).tolist(), groups,
                            groupindex, indexgroup)
    except Exception:  # noqa: BLE001 - a damaged entry: compile it again, rewrite the file
        del _entries()[key]
        _rewrite = True
        _register()
        return None


def _fresh(key: tuple[str, int], flags: int | None = None,
           start: StartHook | None = None) -> re.Pattern[str]:
    """Compile as ``re._compiler.compile`` does (then ``start``'s rewrite, if any), keeping
    the program for the file under ``key``."""
    pattern = key[0]
    flags = key[1] if flags is None else flags
    try:
        parsed = _parse(pattern, flags)
        state = parsed.state
        program = list(map(int, _code(parsed, flags)))  # opcodes are int subclasses
        if start is not None:
            program = start(pattern, flags, parsed, program) or program
        indexgroup: list[Any] = [None] * state.groups
        for name, index in state.groupdict.items():
            indexgroup[index] = name
        compiled = _sre.compile(pattern, flags | state.flags, program, state.groups - 1,
                                state.groupdict, tuple(indexgroup))
        entry: Entry = (flags | state.flags, array(_WORD, program).tobytes(),
                        state.groups - 1, dict(state.groupdict), tuple(indexgroup))
    except Exception:  # noqa: BLE001 - re.compile raises the error the user should see
        return re.compile(pattern, flags)
    if cache_path() is not None:
        _entries()[key] = entry
        _learned[key] = entry
        _register()
    return compiled


def _digest(payload: bytes) -> bytes:
    return zlib.crc32(payload).to_bytes(_DIGEST, "little")


def _read() -> dict[tuple[str, int], Entry]:
    """The file's entries; {} where there is none, and {} (marked for rewriting) where it
    is damaged or was written by another interpreter."""
    global _rewrite, _generation, _stamps
    _generation, _stamps = 0, {}
    path = cache_path()
    if path is None:
        return {}
    try:
        data = path.read_bytes()
    except OSError:
        return {}  # none yet, or unreadable
    try:
        if data[:_DIGEST] != _digest(data[_DIGEST:]):
            raise ValueError("a damaged cache file")
        head, version, magic, entries, generation, stamps = marshal.loads(data[_DIGEST:])
        if (head, version, magic) != (FORMAT, sys.hexversion, _MAGIC) or \
                not isinstance(entries, dict) or not isinstance(stamps, dict):
            raise ValueError("a foreign cache file")
    except Exception:  # noqa: BLE001 - marshal raises EOFError, ValueError, TypeError ...
        _rewrite = True
        _register()
        return {}
    _generation, _stamps = int(generation), stamps
    return entries


def _entries() -> dict[tuple[str, int], Entry]:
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
    generation = _generation + 1
    stamps = {key: _stamps.get(key, generation) for key in merged}
    used = [*_memo, *_started]
    stamps.update((key, generation) for key in used if key in merged)  # used now
    merged = {key: entry for key, entry in merged.items()
              if stamps[key] > generation - KEEP_WRITES}
    if len(merged) > MAX_ENTRIES:
        merged = {key: merged[key] for key in used if key in merged}
    stamps = {key: stamps[key] for key in merged}
    try:
        payload = marshal.dumps((FORMAT, sys.hexversion, _MAGIC, merged, generation, stamps))
    except ValueError:  # pragma: no cover - a value marshal cannot write: no cache
        return
    if write_atomic(path, _digest(payload) + payload):
        _learned.clear()
        _rewrite = False
