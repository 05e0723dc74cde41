"""plateflow.parse.alternation: a word table as a trie-shaped alternation matches exactly what
the longest-first alternation of the same words matches (spans, preference, backtracking)."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.parse.alternation import longest_first, trie_alternation

_LETTERS = st.text(alphabet="abc -", min_size=1, max_size=5).filter(lambda w: w.strip() == w
                                                                   and w.strip())


def _plain(words: list[str], gap: str | None, capital_first: bool = False) -> str:
    def atom(index: int, char: str) -> str:
        if char == " " and gap is not None:
            return gap
        if capital_first and index == 0 and char.isalpha():
            return f"[{char.lower()}{char.upper()}]"
        return re.escape(char)
    return "|".join("".join(atom(i, c) for i, c in enumerate(w)) for w in longest_first(words))


@settings(max_examples=400, deadline=None)
@given(words=st.lists(_LETTERS, min_size=1, max_size=8),
       text=st.text(alphabet="abcAB -x", max_size=24),
       gap=st.sampled_from([None, r"\s+", r"[\s-]+"]),
       flags=st.sampled_from([0, re.I]),
       tail=st.sampled_from(["", r"(?![a-z])", r"\b", "c"]))
def test_the_trie_matches_as_the_longest_first_list(words: list[str], text: str,
                                                    gap: str | None, flags: int,
                                                    tail: str) -> None:
    """Every match (its span) of ``(?:trie)tail`` is that of ``(?:plain)tail``: a tail that
    rejects the longest word makes both fall back to the next-longest prefix."""
    plain = re.compile(f"(?:{_plain(words, gap)}){tail}", flags)
    trie = re.compile(f"(?:{trie_alternation(words, gap)}){tail}", flags)
    assert [m.span() for m in trie.finditer(text)] == [m.span() for m in plain.finditer(text)]


@settings(max_examples=200, deadline=None)
@given(words=st.lists(_LETTERS, min_size=1, max_size=6), text=st.text(alphabet="abcABC ",
                                                                    max_size=20))
def test_a_capital_first_letter_is_read_as_the_plain_list_reads_it(words: list[str],
                                                                     text: str) -> None:
    plain = re.compile(f"(?:{_plain(words, None, capital_first=True)})")
    trie = re.compile(f"(?:{trie_alternation(words, None, capital_first=True)})")
    assert [m.span() for m in trie.finditer(text)] == [m.span() for m in plain.finditer(text)]


def test_three_tables_in_three_shapes() -> None:
    """A shared stem becomes one test: number words, phrases with gaps, words of one letter."""
    assert trie_alternation(["twenty", "twenty one", "two", "ten"], gap=None) == \
        r"t(?:w(?:enty(?:\ one)?|o)|en)"
    assert trie_alternation(["wash buffer", "wash solution", "wash"]) == \
        r"wash(?:\s+(?:solution|buffer))?"
    assert re.fullmatch(trie_alternation(["a", "b", "c"]), "b")
    # a gap that matches a written-out character of another word: the plain list, unchanged
    assert trie_alternation(["x-y", "x z"], gap=r"[\s-]+") == r"x[\s-]+z|x\-y"


def test_an_empty_word_is_refused() -> None:
    with pytest.raises(ValueError, match="empty"):
        trie_alternation(["a", ""])
