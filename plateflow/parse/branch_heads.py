"""Case-insensitive alternations whose branches ``_sre`` can pass over at a glance.

An alternation tries its branches in turn at each place.  ``_sre`` passes a branch over
without entering it when the branch opens with a plain literal or a plain character set
that the next character is not (a test in the branch loop itself); a branch that opens with
a case-insensitive literal (``LITERAL_UNI_IGNORE``: every letter of a ``re.IGNORECASE``
pattern) is entered, its state saved, the letter lowered and compared, and the state
restored - several times the cost, for each branch at each place tried.  The parser's word
tables become such alternations (tries of words under ``re.IGNORECASE``, ``(?:here|now|then
|so|...)``), and most places fail in the first letter of every branch.

:func:`case_sensitive_heads` compiles the pattern again with each branch's first letter
written as the plain set of the characters that letter matches under ``re.IGNORECASE``
(``a`` -> ``(?-i:[Aa])``; ``i``, ``k`` and ``s`` have Unicode partners: ``İ ı``, the Kelvin
sign, ``ſ``): the same characters, so the same matches, groups and spans, but a branch that
cannot start here is passed over in the loop.  Used by the parser's compile hook
(:func:`plateflow.parse.first_chars.start_program`), whose programs are kept on disk.
"""

from __future__ import annotations

import re
import re._compiler as _compiler
import re._constants as sre
import re._parser as sre_parse
from typing import Any

_UNICODE_PARTNERS = {"i": "\u0130\u0131", "k": "\u212a", "s": "\u017f"}
"""Non-ASCII characters that an ASCII letter matches under ``re.IGNORECASE`` (a test checks
this against ``re`` over every code point)."""
_REPEATS = (sre.MAX_REPEAT, sre.MIN_REPEAT, sre.POSSESSIVE_REPEAT)


def letter_class(code: int) -> list[str] | None:
    """Every character the ASCII letter ``chr(code)`` matches under ``re.IGNORECASE``, or
    None for any other character."""
    char = chr(code)
    if not (char.isascii() and char.isalpha()):
        return None
    low = char.lower()
    return sorted({low, low.upper(), *_UNICODE_PARTNERS.get(low, "")})


def _plain_set(state: Any, letters: list[str]) -> tuple[Any, Any]:
    """``(?-i:[...])``: a group without a number, so its set is the branch's first op."""
    body = sre_parse.SubPattern(state, [(sre.IN, [(sre.LITERAL, ord(c)) for c in letters])])
    return sre.SUBPATTERN, (None, 0, sre.SRE_FLAG_IGNORECASE, body)


def _rewrite(items: Any, state: Any) -> tuple[list[Any], bool]:
    """``items`` with the first letter of each branch within made plain; True if any was."""
    out: list[Any] = []
    changed = False
    for op, av in items:
        if op is sre.BRANCH:
            branches = []
            for branch in av[1]:
                body, inner = _rewrite(branch, state)
                changed |= inner
                if body and body[0][0] is sre.LITERAL:
                    letters = letter_class(body[0][1])
                    if letters:
                        body = [_plain_set(state, letters), *body[1:]]
                        changed = True
                branches.append(sre_parse.SubPattern(state, body))
            out.append((op, (av[0], branches)))
            continue
        body, inner = None, False
        if op is sre.SUBPATTERN and not (av[1] or av[2]):  # (flags of its own: left alone)
            body, inner = _rewrite(av[3], state)
            av = (av[0], av[1], av[2], sre_parse.SubPattern(state, body))
        elif op is sre.ATOMIC_GROUP:
            body, inner = _rewrite(av, state)
            av = sre_parse.SubPattern(state, body)
        elif op in _REPEATS or op in (sre.ASSERT, sre.ASSERT_NOT):
            body, inner = _rewrite(av[-1], state)
            av = (*av[:-1], sre_parse.SubPattern(state, body))
        changed |= inner
        out.append((op, av))
    return out, changed


def case_sensitive_heads(pattern: str, flags: int, parsed: Any) -> list[int] | None:
    """The program of ``pattern`` (parsed as ``parsed``) with the first letter of every
    branch as a plain character set, or None where nothing changes (a case-sensitive or
    locale pattern, or no branch that opens with a letter)."""
    every = flags | parsed.state.flags
    if not every & re.IGNORECASE or every & re.LOCALE:
        return None
    items, changed = _rewrite(list(parsed), parsed.state)
    if not changed:
        return None
    return list(map(int, _compiler._code(sre_parse.SubPattern(parsed.state, items), flags)))
