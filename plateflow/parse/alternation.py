"""A list of words or phrases as one regular-expression alternation, shaped as a trie.

``re`` tries the branches of ``one|two|twenty-one|...`` one after the other at every place it
tests, and a case-insensitive branch cannot be skipped on its first character (``_sre`` skips
only case-sensitive literals at once): a table of a hundred words costs a hundred tries per
place.  Sharing prefixes (``t(?:wenty(?:[- ](?:one|two))?|wo)``) makes a place that fails cost
a few tests instead.

The trie matches what the longest-first alternation matches, in the same order of preference:
at one place the phrases that can match are prefixes of one another, the longest-first list
tries the longer before the shorter, and so does the trie, whose optional tails are greedy.  So
it may stand only for a list ordered longest first (:func:`longest_first`), never for a list
whose order says which of two prefixes wins.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

_END = ""  # the key of a node's end of phrase (no atom is empty)


def longest_first(phrases: Iterable[str]) -> list[str]:
    """The phrases, each once, longest first (ties in a fixed order)."""
    return sorted(set(phrases), key=lambda p: (-len(p), p))


def trie_alternation(phrases: Iterable[str], gap: str = r"\s+",
                     capital_first: bool = False) -> str:
    """``phrases`` as the alternation ``longest_first(phrases)`` would give, as a trie.

    A space in a phrase becomes ``gap`` (``None``: the escaped space); ``capital_first``
    lets each phrase's first letter be a capital too (``[tT]wenty``), for patterns that are
    otherwise case-sensitive.  The result is a group-free fragment to put inside ``(?:...)``.
    """
    ordered = longest_first(phrases)
    root: dict = {}
    for phrase in ordered:
        if not phrase:
            raise ValueError("an empty phrase would match everywhere")
        node = root
        for index, char in enumerate(phrase):
            atom = _atom(char, gap, capital_first and index == 0)
            node = node.setdefault(atom, {})
        node[_END] = {}
    if gap is not None and _gap_overlaps(root, gap):
        # a gap that matches a character another phrase writes out ("[\\s-]+" and "-") lets
        # two branches match at one place: only the plain list keeps longest-first there
        return "|".join("".join(_atom(c, gap, capital_first and i == 0) for i, c in enumerate(p))
                        for p in ordered)
    return _render(root)


def _gap_overlaps(node: dict, gap: str) -> bool:
    atoms = [a for a in node if a != _END]
    if gap in atoms and any(a != gap and _one_char(a) and re.fullmatch(gap, _one_char(a))
                            for a in atoms):
        return True
    return any(_gap_overlaps(child, gap) for child in node.values())


def _one_char(atom: str) -> str:
    """The character an escaped one-character atom stands for ("" for a class or a gap)."""
    plain = atom[1:] if atom.startswith("\\") and len(atom) == 2 else atom
    return plain if len(plain) == 1 else ""


def _atom(char: str, gap: str | None, capital: bool) -> str:
    if char == " " and gap is not None:
        return gap
    if capital and char.isalpha() and char.lower() != char.upper():
        return f"[{re.escape(char.lower())}{re.escape(char.upper())}]"
    return re.escape(char)


def _render(node: dict) -> str:
    """The node's continuations, the longer ones first, then (optional) the end here."""
    branches = []
    for atom, child in node.items():
        if atom == _END:
            continue
        text, tail = atom, child
        # a chain of single continuations without an end is written out: no group per atom
        while len(tail) == 1 and _END not in tail:
            (next_atom, tail), = tail.items()
            text += next_atom
        branches.append(text + _render(tail))
    if not branches:
        return ""
    if _END in node:
        return f"(?:{'|'.join(branches)})?"
    return branches[0] if len(branches) == 1 else f"(?:{'|'.join(branches)})"


def phrase_alternation(phrases: Iterable[str], gap: str = r"\s+") -> str:
    """:func:`trie_alternation` of phrases whose words may stand apart by any run of
    whitespace in the table (each run read as one ``gap``)."""
    return trie_alternation((" ".join(str(p).split()) for p in phrases), gap=gap)
