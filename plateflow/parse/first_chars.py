"""A case-insensitive pattern behind a look at its first character: most places skip at once.

Python's ``re`` searches a pattern that starts with a literal or a character set by scanning
for that character in C.  Under ``re.IGNORECASE`` it finds no such start (a letter is two
characters then), so it tries the whole pattern at every position of the text: an
alternation of twenty words costs twenty failed branches per character, tens of
microseconds per sentence.  :func:`guarded_source` writes the characters a match can start
with as a lookahead in front (``(?=[tvb])(?:tubes?|vials?|bottles?)``), so that a position
where none of them stands fails after one set test.

The lookahead is a necessary condition, so matches, groups and spans stay the pattern's own
(``tests/parse/test_first_chars.py`` compares both forms on random text): the set holds every
character a non-empty match can start with, read from the parsed pattern, and it is
compiled with the pattern's own flags, so it folds case exactly as the pattern does.  A
pattern is left as it is where the guard cannot help or cannot be exact: case-sensitive
patterns (``re`` scans for their start itself), patterns anchored at the start of the text,
patterns that already open with a lookahead, patterns that can match the empty string, and
those whose first character can be almost anything (``.``, ``[^...]``, a backreference).

The parser's lazy patterns (:mod:`plateflow.parse.lazy`) now get the same set of first
characters inside their compiled program instead (:func:`start_program`): ``_sre`` skips to
those characters in C, for case-sensitive patterns too, and tries no lookahead at each place.
"""

from __future__ import annotations

import re
import re._compiler as _compiler
import re._constants as sre
import re._parser as sre_parse
from typing import Any

from plateflow.parse.branch_heads import case_sensitive_heads

_CATEGORIES = {
    sre.CATEGORY_DIGIT: r"\d", sre.CATEGORY_NOT_DIGIT: r"\D",
    sre.CATEGORY_SPACE: r"\s", sre.CATEGORY_NOT_SPACE: r"\S",
    sre.CATEGORY_WORD: r"\w", sre.CATEGORY_NOT_WORD: r"\W",
}
_ZERO_WIDTH = (sre.AT, sre.ASSERT, sre.ASSERT_NOT)
_REPEATS = (sre.MAX_REPEAT, sre.MIN_REPEAT, sre.POSSESSIVE_REPEAT)


class _AnyStart(Exception):
    """The pattern can start with (nearly) any character: no guard."""


def _char(code: int) -> str:
    return f"\\U{code:08x}"  # valid in a class for every code point, special or not


def _sequence(items: Any, out: set[str]) -> bool:
    """Add the first characters of a sequence of parsed items; True if it can match empty."""
    for op, av in items:
        if op in _ZERO_WIDTH:
            continue  # anchors and lookarounds consume nothing: the next item starts
        if not _item(op, av, out):
            return False
    return True


def _item(op: Any, av: Any, out: set[str]) -> bool:
    """Add one parsed item's first characters; True if the item can match empty."""
    if op is sre.LITERAL:
        out.add(_char(av))
        return False
    if op is sre.IN:
        for member, value in av:
            if member is sre.LITERAL:
                out.add(_char(value))
            elif member is sre.RANGE:
                out.add(f"{_char(value[0])}-{_char(value[1])}")
            elif member is sre.CATEGORY and value in _CATEGORIES:
                out.add(_CATEGORIES[value])
            else:
                raise _AnyStart  # a negated set or another category
        return False
    if op is sre.CATEGORY and av in _CATEGORIES:
        out.add(_CATEGORIES[av])
        return False
    if op is sre.BRANCH:
        empty = False
        for alternative in av[1]:
            empty |= _sequence(alternative, out)
        return empty
    if op is sre.SUBPATTERN:
        _group, add_flags, del_flags, body = av
        if add_flags or del_flags:
            raise _AnyStart  # "(?-i:...)": the set would fold otherwise than its body
        return _sequence(body, out)
    if op is sre.ATOMIC_GROUP:
        return _sequence(av, out)
    if op in _REPEATS:
        low, _high, body = av
        return _sequence(body, out) or low == 0
    raise _AnyStart


def first_char_class(pattern: str, flags: int = 0) -> str | None:
    """The character class of every character a non-empty match of ``pattern`` can start
    with (``"[...]"``), or None where no such class is known or the match can be empty."""
    try:
        parsed = sre_parse.parse(pattern, flags)
        starts: set[str] = set()
        if _sequence(list(parsed), starts) or not starts:
            return None
    except (_AnyStart, re.error, RecursionError, OverflowError):
        return None
    return "[" + "".join(sorted(starts)) + "]"


def start_program(pattern: str, flags: int, parsed: Any, program: list[int]) -> list[int] | None:
    """``program`` (``re``'s compiled code of ``pattern``) with the set of characters a match
    can start with in its info block (:func:`start_set_program`) and, in a case-insensitive
    pattern, the first letter of each branch as a plain set
    (:func:`plateflow.parse.branch_heads.case_sensitive_heads`); None where neither applies.
    A hook of :func:`plateflow.regex_cache.compile` (``start=``)."""
    headed = case_sensitive_heads(pattern, flags, parsed)
    base = program if headed is None else headed
    return start_set_program(pattern, flags, parsed, base) or headed


def start_set_program(pattern: str, flags: int, parsed: Any,
                      program: list[int]) -> list[int] | None:
    """``program`` (``re``'s compiled code of ``pattern``) with the set of characters a match
    can start with in its info block, or None where it has a start of its own or none is known.

    ``re`` skips to a possible start by itself only where a pattern opens with a literal or a
    plain character set; a pattern that opens with a look-around (the guard above, a
    look-behind, ``\\b``) or with a repeat (``[A-Za-z]+``) is tried at every character.
    The info block's set is only where ``_sre`` may begin a try, so it may be wider than
    needed but never narrower: it holds every ASCII character the first-character class
    accepts (that class compiled with the pattern's own flags, so it folds case as the
    pattern does) and every non-ASCII character.  Patterns anchored at the start are left as
    they are (``re`` tries them at one place), and so are those that can match empty.
    """
    if not program or program[0] != sre.INFO or program[2] != 0:
        return None  # a literal prefix or a set of its own already (or no info block)
    items = list(parsed)
    if not items or (items[0][0] is sre.AT and items[0][1] in (sre.AT_BEGINNING,
                                                                sre.AT_BEGINNING_STRING)):
        return None
    low, high = parsed.getwidth()
    starts = first_char_class(pattern, flags)
    if low == 0 or starts is None:
        return None
    probe = re.compile(starts, (flags | parsed.state.flags) & ~re.VERBOSE)
    # written as "none of the ASCII characters that cannot start": one bitmap test per
    # character (a list of the possible ones plus every non-ASCII code became a two-level
    # table and a range, several tests per character)
    others = [(sre.LITERAL, code) for code in range(0x80) if not probe.match(chr(code))]
    if not others:
        return None  # any character may start: nothing to skip
    charset, _cased = _compiler._optimize_charset([(sre.NEGATE, None), *others])
    info = [sre.INFO, 0, sre.SRE_INFO_CHARSET, min(low, _compiler.MAXCODE),
            min(high, _compiler.MAXCODE)]
    _compiler._compile_charset(charset, 0, info)
    info[1] = len(info) - 1  # the skip to the code after the block, as re writes it
    return info + program[1 + program[1]:]


start_program.version = 3  # type: ignore[attr-defined]  # see plateflow.regex_cache.StartHook
# (3: the branch heads too)


def guarded_source(pattern: str, flags: int = 0) -> str:
    """``pattern`` with its first-character lookahead in front where that is exact and pays
    (see the module's docstring); else ``pattern`` itself."""
    if not isinstance(pattern, str) or flags & re.VERBOSE:
        return pattern  # in verbose mode a trailing comment would swallow the ")" added
    prefix, body = _global_flags(pattern)
    if "x" in prefix:
        return pattern
    try:
        parsed = sre_parse.parse(pattern, flags)
    except (re.error, RecursionError, OverflowError):
        return pattern  # compiling it raises the same error, where the caller sees it
    if not (flags | parsed.state.flags) & re.IGNORECASE:
        return pattern  # case-sensitive: re scans for a literal or set start by itself
    items = list(parsed)
    if not items:
        return pattern
    first_op, first_av = items[0]
    if first_op is sre.AT and first_av in (sre.AT_BEGINNING, sre.AT_BEGINNING_STRING):
        return pattern  # anchored: tried at one place, where it fails as fast
    if first_op is sre.ASSERT:
        return pattern  # the pattern opens with a guard of its own
    if first_op is sre.LITERAL and not _is_cased(first_av):
        return pattern  # "(" or a digit: re finds that start by itself
    starts = first_char_class(pattern, flags)
    if starts is None:
        return pattern
    return f"{prefix}(?={starts})(?:{body})"


def _global_flags(pattern: str) -> tuple[str, str]:
    """``("(?i)", rest)`` for a pattern that opens with global inline flags, else ``("", pattern)``
    (a string test: importing the parser compiles no pattern, tests/parse/test_lazy_patterns.py)."""
    if pattern.startswith("(?"):
        end = pattern.find(")")
        if end > 2 and all(c in "aiLmsux" for c in pattern[2:end]):
            return pattern[:end + 1], pattern[end + 1:]
    return "", pattern


def _is_cased(code: int) -> bool:
    char = chr(code)
    return char.lower() != char.upper()
