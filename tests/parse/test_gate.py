"""Gated patterns (plateflow.parse.gate): the needles are a necessary condition of each
pattern, so a gate never changes what the parser finds."""

from __future__ import annotations

import importlib
import pkgutil
import re

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import plateflow.parse
from plateflow.parse.alternation import trie_alternation
from plateflow.parse.gate import Gated, gated, phrase_needles
from plateflow.parse.numbers import WORD_NUMBERS


def _parser_gates() -> list[tuple[str, Gated]]:
    """Every Gated pattern of the parser: module constants and the lexicon patterns."""
    found: dict[int, tuple[str, Gated]] = {}
    for info in pkgutil.iter_modules(plateflow.parse.__path__):
        module = importlib.import_module(f"plateflow.parse.{info.name}")
        for name, value in vars(module).items():
            values = [value]
            if name in {"_lexicon", "_pattern"} and callable(value):
                result = value()
                values = list(result) if isinstance(result, tuple) else [result]
            for item in values:
                if isinstance(item, Gated):
                    found[id(item)] = (f"{info.name}.{name}", item)
    return sorted(found.values(), key=lambda pair: pair[0])


GATES = _parser_gates()


def test_the_parser_has_gates() -> None:
    names = {name.split(".")[-1] for name, _ in GATES}  # a constant imported elsewhere is one
    assert {"PLATE_RE", "_TEMPERATURE_HINT", "_lexicon"} <= names


@pytest.mark.parametrize(("name", "gate"), GATES, ids=[name for name, _ in GATES])
@settings(max_examples=60, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_every_match_passes_the_gate(name: str, gate: Gated, data: st.DataObject) -> None:
    """A text the pattern matches (made from the pattern, in any case, with text around it)
    always passes the gate, and the gated answers equal the pattern's own."""
    # made from the pattern as written (the compiled form may open with a first-character
    # lookahead, parse.first_chars, which the generator cannot follow)
    written = re.compile(gate.pattern, gate.compiled.flags)
    core = data.draw(st.from_regex(written, fullmatch=False), label="core")
    around = st.text(alphabet="aZ 1.-(µ°", max_size=6)
    text = data.draw(around) + data.draw(st.sampled_from([core, core.upper(), core.title()])) \
        + data.draw(around)
    if gate.regex.search(text):
        assert gate.could_match(text), (name, text)
    assert [m.span() for m in gate.finditer(text)] == \
        [m.span() for m in gate.regex.finditer(text)]
    assert gate.sub("#", text) == gate.regex.sub("#", text)
    found, plain = gate.search(text), gate.regex.search(text)
    assert (found and found.span()) == (plain and plain.span())


@pytest.mark.parametrize("text", [
    "Shake the plate at 500 rpm.",
    "SHAKE THE PLATE.",
    "the plate goes on the orbital shaker",
])
def test_a_gated_pattern_finds_what_the_pattern_finds(text: str) -> None:
    gate = gated(r"\b(?:shak\w*|orbital)\b", ("shak", "orbital"), re.I)
    assert gate.search(text) is not None
    assert gate.findall(text) == gate.regex.findall(text)
    assert gate.split(text) == gate.regex.split(text)


@pytest.mark.parametrize("text", [
    "Wash the wells three times with 300 µL of wash buffer.",
    "Add the detection antibody to each well of the strip plate.",
    "Incubate the covered plate for 1 h at room temperature.",
])
def test_a_text_without_a_needle_skips_the_pattern(text: str) -> None:
    gate = gated(r"\b(?:shak\w*|orbital)\b", ("shak", "orbital"), re.I)
    assert not gate.could_match(text)
    assert gate.search(text) is None and gate.sub("#", text) == text
    assert list(gate.finditer(text)) == [] and gate.split(text) == [text]


def test_odd_case_folds_run_the_pattern() -> None:
    """Under re.IGNORECASE a long s matches "s": such a text is not gated by lower-casing."""
    gate = gated(r"shake", ("shake",), re.I)
    assert gate.search("Then ſhake the plate for five minutes on the bench top.") is not None


def test_a_short_text_runs_the_pattern_itself() -> None:
    """A few words: the pattern is as quick as the gate, so the gate is not asked."""
    gate = gated(r"\bplate\b", ("plate",), re.I)
    assert gate.could_match("Wash twice.") and gate.search("Wash twice.") is None
    assert gate.search("Seal the plate.") is not None


def test_needles_must_be_lower_case() -> None:
    with pytest.raises(ValueError, match="lower-case"):
        gated(r"Plate", ("Plate",))


def test_phrase_needles_keep_the_shortest_first_words() -> None:
    assert phrase_needles(["mix", "mixing", "mixed well", "triturate", "up and down"]) == \
        ("up", "mix", "triturate")


_NUMBER_WORDS = sorted((w for w in WORD_NUMBERS if w not in {"a", "an"}), key=len, reverse=True)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from([*_NUMBER_WORDS, "A", "Half", "Twenty", "Fifty", " ", "-", "x",
                                 "hour", "and"]),
                max_size=6).map("".join))
def test_number_words_as_a_trie_match_as_the_plain_alternation(text: str) -> None:
    """The number words' trie (numbers._WORDS): the same matches, in the same order of
    preference, as the plain alternation of the words and their capitalised forms (a
    sentence's first word)."""
    both = [v for w in _NUMBER_WORDS for v in (w, w[:1].upper() + w[1:])]
    plain = "|".join(map(re.escape, both))
    for flags in (0, re.I):
        old = re.compile(rf"(?:{plain}|an|a)", flags)
        words = trie_alternation(_NUMBER_WORDS, gap=None, capital_first=True)
        new = re.compile(rf"(?:{words}|an|a)", flags)
        assert [m.span() for m in old.finditer(text)] == [m.span() for m in new.finditer(text)]
