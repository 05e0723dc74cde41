"""Patterns compiled on first use, not at import: the parser holds about 400 of them.

Compiling every pattern of the parser when ``plateflow.parse`` is imported costs most of that
import (a command that never parses pays it too).  :func:`lazy_re` returns a
:class:`LazyPattern`, which compiles its pattern the first time a method or attribute is
asked for and then puts the compiled pattern's own (C) methods on itself, so that each
later call costs what a call of the compiled pattern costs: no Python frame in between.
The compiled programs are kept on disk between processes (:mod:`plateflow.regex_cache`).
"""

from __future__ import annotations

import re
from typing import Any

from plateflow import regex_cache
from plateflow.parse.first_chars import start_program

_METHODS = ("search", "match", "fullmatch", "finditer", "findall", "sub", "subn", "split")


class LazyPattern:
    """A stand-in for ``re.compile(pattern, flags)`` that compiles on first use."""

    def __init__(self, pattern: str, flags: int = 0) -> None:
        self._source = (pattern, flags)

    @property
    def compiled(self) -> re.Pattern[str]:
        """The compiled pattern (compiled now if it was not yet)."""
        found = self.__dict__.get("_compiled")
        return found if found is not None else self._compile()

    def _compile(self) -> re.Pattern[str]:
        pattern, flags = self._source
        # the set of characters a match can start with goes into the program, where re has
        # none (first_chars.start_program): _sre skips the other places in C, which also
        # does what a first-character lookahead (first_chars.guarded_source) did for a
        # case-insensitive pattern, without the lookahead's test at each place it tries
        # (the program from disk where it can: plateflow.regex_cache)
        compiled = compile_started(pattern, flags)
        self._compiled = compiled
        for name in _METHODS:  # instance attributes: they shadow the methods below from now on
            setattr(self, name, getattr(compiled, name))
        return compiled

    # first calls only (afterwards the compiled pattern's methods answer directly)
    def search(self, *args: Any, **kwargs: Any) -> re.Match[str] | None:
        return self._compile().search(*args, **kwargs)

    def match(self, *args: Any, **kwargs: Any) -> re.Match[str] | None:
        return self._compile().match(*args, **kwargs)

    def fullmatch(self, *args: Any, **kwargs: Any) -> re.Match[str] | None:
        return self._compile().fullmatch(*args, **kwargs)

    def finditer(self, *args: Any, **kwargs: Any) -> Any:
        return self._compile().finditer(*args, **kwargs)

    def findall(self, *args: Any, **kwargs: Any) -> list:
        return self._compile().findall(*args, **kwargs)

    def sub(self, *args: Any, **kwargs: Any) -> str:
        return self._compile().sub(*args, **kwargs)

    def subn(self, *args: Any, **kwargs: Any) -> tuple[str, int]:
        return self._compile().subn(*args, **kwargs)

    def split(self, *args: Any, **kwargs: Any) -> list:
        return self._compile().split(*args, **kwargs)

    @property
    def pattern(self) -> str:
        """The pattern's source text, without compiling it."""
        return self._source[0]

    @property
    def flags(self) -> int:
        return self.compiled.flags

    @property
    def started(self) -> bool:
        """True when the compiled program holds the set of a match's first characters."""
        compiled = self.compiled
        return compiled != re.compile(compiled.pattern, self._source[1])

    @property
    def groups(self) -> int:
        return self.compiled.groups

    @property
    def groupindex(self) -> Any:
        return self.compiled.groupindex

    def __repr__(self) -> str:
        return f"lazy_re({self._source[0]!r}, {self._source[1]!r})"


def lazy_re(pattern: str, flags: int = 0) -> LazyPattern:
    """``re.compile(pattern, flags)``, compiled when it is first used."""
    return LazyPattern(pattern, flags)


def compile_started(pattern: str, flags: int = 0) -> re.Pattern[str]:
    """``re.compile(pattern, flags)`` now, with the set of characters a match can start with
    in its program (:func:`plateflow.parse.first_chars.start_program`), kept on disk.

    For the patterns the parser builds from its lexicon tables (long case-insensitive
    alternations, which ``re`` otherwise tries in full at every character): the same matches
    as ``re.compile``'s (``tests/parse/test_table_patterns.py``); the combined hand-step search,
    for one, took about a third of its time over the examples' sentences."""
    return regex_cache.compile(pattern, flags, start=start_program)
