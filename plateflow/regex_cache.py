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

import contextlib
import re
import sys
from array import array
from collections.abc import Callable
from typing import Any

from plateflow.cache_home import cache_file
from plateflow.disk_cache import MarshalCache

__all__ = ["compile", "cache_path", "install"]

try:  # CPython's internals (3.11+); without them this module is just re.compile
    import _sre
    from re import _compiler, _parser  # type: ignore[attr-defined]

    _MAGIC: int | None = int(_sre.MAGIC)
    _code = _compiler._code
    _plain = _compiler.compile  # re's own compiler, which install() puts this cache in front of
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


_hooked = 0  # start hooks running now (they compile probes of their own)


def install() -> None:
    """Put the cache in front of ``re``'s own compiler, for every pattern the process compiles
    from then on: the standard library's and pydantic's at import, the parser's inline
    ``re.search``/``re.sub`` texts (~110 patterns of a CLI translate, ~27 ms, were compiled in
    every process).  ``re`` still keeps each pattern in its own cache; a pattern whose text
    or flags this cache does not take (bytes, DEBUG), a start hook's probes and every
    pattern past MAX_ENTRIES in one process (a server building patterns from what it is
    sent) are compiled by ``re`` as usual.  Idempotent; only the CLI installs it, when it
    loads a command (:func:`plateflow.cli.main._load`)."""
    if _MAGIC is not None and cache_path() is not None and _compiler.compile is _plain:
        _compiler.compile = _through_cache


def _through_cache(pattern: Any, flags: int = 0) -> re.Pattern[Any]:
    """``re._compiler.compile(pattern, flags)``, as ``re`` calls it (flags an int; ``re``
    keeps what this returns in its own cache)."""
    if type(pattern) is not str or flags & _BYPASS or len(_memo) >= MAX_ENTRIES or _hooked:
        # (a start hook's own probes are made once per program it rewrites: not worth keeping)
        return _plain(pattern, flags)
    key = (pattern, flags)
    found = _memo.get(key)
    if found is None:
        found = _memo[key] = _from_cache(key) or _fresh(key)
    return found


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
    entry = _cache.entries().get(key)
    if entry is None:
        return None
    try:
        flags, program, groups, groupindex, indexgroup = entry
        return _sre.compile(key[0], flags, array(_WORD, program).tolist(), groups,
                            groupindex, indexgroup)
    except Exception:  # noqa: BLE001 - a damaged entry: compile it again, rewrite the file
        _cache.drop(key)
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
            global _hooked
            _hooked += 1
            try:
                program = start(pattern, flags, parsed, program) or program
            finally:
                _hooked -= 1
        indexgroup: list[Any] = [None] * state.groups
        for name, index in state.groupdict.items():
            indexgroup[index] = name
        compiled = _sre.compile(pattern, flags | state.flags, program, state.groups - 1,
                                state.groupdict, tuple(indexgroup))
        entry: Entry = (flags | state.flags, array(_WORD, program).tobytes(),
                        state.groups - 1, dict(state.groupdict), tuple(indexgroup))
    except Exception:  # noqa: BLE001 - re's compiler raises the error the user should see
        return _plain(pattern, flags)  # (not re.compile: install() routes that back here)
    if cache_path() is not None:
        _cache.learn(key, entry)
    return compiled


def _valid(entries: Any, generation: Any, stamps: Any) -> bool:
    """A file's entries, count of writes and stamps have this cache's form."""
    return isinstance(entries, dict) and type(generation) is int and isinstance(stamps, dict)


def _prune(merged: dict[tuple[str, int], Entry], extra: tuple[Any, ...]
           ) -> tuple[dict[tuple[str, int], Entry], tuple[Any, ...]]:
    """The entries used by one of the last KEEP_WRITES writing processes (this one counts
    as the next), at most MAX_ENTRIES of them; with the file's count of writes and stamps."""
    written, old_stamps = extra
    generation = int(written) + 1
    stamps = {key: old_stamps.get(key, generation) for key in merged}
    used = [*_memo, *_started]
    stamps.update((key, generation) for key in used if key in merged)  # used now
    merged = {key: entry for key, entry in merged.items()
              if stamps[key] > generation - KEEP_WRITES}
    if len(merged) > MAX_ENTRIES:
        merged = {key: merged[key] for key in used if key in merged}
    return merged, (generation, {key: stamps[key] for key in merged})


_cache = MarshalCache(cache_path, FORMAT, _MAGIC, valid=_valid, prune=_prune, extra=(0, {}))
"""The file's entries, its count of writes (``extra[0]``) and the generation that last used
each entry (``extra[1]``), and what this process learned, written at exit."""


def _write() -> None:
    """What the process does at exit (:meth:`MarshalCache.write`)."""
    _cache.write()
