"""Speed rewrites of parser patterns find exactly what the plain formulations find.

Each fast path here (a first-character guard, a gate on a frame's first words, a search that
starts at its capital) must give the answers of the pattern it replaced; the plain
formulation is written out in the test, so that a later edit of either side is caught.
"""

from __future__ import annotations

import re

from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.parse import clean, numbers, quantity_hits, sentences, serial_dilution

_PLAIN_NUMBER = (
    rf"(?:\d+\s+\d+/\d+|\d+/\d+(?!\d)|\d*[½¼¾⅓⅔]|{numbers.DIGITS}"
    rf"|(?<![A-Za-z-])(?=[zotfsenhaZOTFSENHA])(?:{numbers._WORDS}|an|a)(?![A-Za-z]))"
)
"""numbers.NUMBER before its digit branches were put behind a first-character guard."""

_PLAIN_HEDGE = quantity_hits._HEDGE.replace("(?=[~≈∼≥≤arcmnu<>ARCMNU])(?:", "", 1).replace(
    "<=|<))?", "<=|<)?", 1)
"""quantity_hits._HEDGE without its first-character guard."""

_NUMBER_TEXT = st.lists(st.sampled_from(
    ["1", "10", "0.5", "1,000", "2,5", ".5", "1/2", "1 1/2", "½", "3¾", "two", "Twenty-one",
     "half an", "an", "a", "one and a half", " ", "-", "µL", "min", "x", "to", "or", ",", "."]),
    max_size=8).map("".join)


@settings(max_examples=300, deadline=None)
@given(_NUMBER_TEXT)
def test_guarded_number_matches_as_the_plain_alternation(text: str) -> None:
    for flags in (0, re.I):
        plain = re.compile(rf"(?P<n>{_PLAIN_NUMBER})\s*(?:µL|min)?", flags)
        fast = re.compile(rf"(?P<n>{numbers.NUMBER})\s*(?:µL|min)?", flags)
        assert [m.span("n") for m in plain.finditer(text)] == \
            [m.span("n") for m in fast.finditer(text)]


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(
    ["about ", "approx. ", "~", "≥ ", "at least ", "up to ", "ca. ", "no more than ", "< ",
     "roughly ", "Around ", "5", "20", " µL", " min", "a ", "x", " "]), max_size=6).map("".join))
def test_guarded_hedge_matches_as_the_plain_hedge(text: str) -> None:
    for flags in (0, re.I):
        tail = rf"(?P<a>{numbers.NUMBER})\s*(?:µL|min)"
        plain = re.compile(rf"{quantity_hits._LEFT}{_PLAIN_HEDGE}{tail}", flags)
        fast = re.compile(rf"{quantity_hits._LEFT}{quantity_hits._HEDGE}{tail}", flags)
        assert [(m.span(), m.group("hedge")) for m in plain.finditer(text)] == \
            [(m.span(), m.group("hedge")) for m in fast.finditer(text)]


def _plain_names_series(text: str) -> bool:
    low = re.sub(r"[\s-]+", " ", text.lower())
    return any(re.search(rf"(?<!\w){re.escape(f)}(?!\w)", low)
               for f in serial_dilution._lexicon()["frames"])


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(
    ["serial", "Serially", "dilution", "dilutions", "dilute", "series", "titrate", "two-fold",
     "twofold", " ", "  ", "-", "\n", "s", "a", ".", "make a "]), max_size=8).map("".join))
def test_series_frames_found_as_with_one_search_per_frame(text: str) -> None:
    assert serial_dilution.names_series(text) == _plain_names_series(text)


def test_series_frames_in_sentences() -> None:
    assert serial_dilution.names_series("Perform a two-fold serial  dilution down the plate.")
    assert serial_dilution.names_series("Serially-diluted standards go in column 1.")
    assert serial_dilution.names_series("Titrate the antibody across row A.")
    assert not serial_dilution.names_series("Dilute the serum 1:100 in assay buffer.")
    assert not serial_dilution.names_series("Add the serial number to the sheet.")


@settings(max_examples=500, deadline=None)
@given(st.text(alphabet="abcXYZ Q1", max_size=14))
def test_camel_point_is_found_exactly_where_the_camel_glue_is(text: str) -> None:
    assert (clean._CAMEL_POINT.search(text) is None) == (clean._CAMEL_GLUE.search(text) is None)


@settings(max_examples=400, deadline=None)
@given(st.lists(st.sampled_from(
    ["Add", "Wash", "Read", " ", "\n", "the", "a", "5", ")", "x", "overnight", ".", "Mix"]),
    max_size=8).map("".join))
def test_a_glued_verb_is_never_in_the_first_two_characters(text: str) -> None:
    """sentences._split_sentences looks for glued verbs only where raw[2:] holds one."""
    held = any(word in text[2:] for word in sentences._GLUED_VERB_WORDS)
    if sentences._GLUED_VERB.search(text):
        assert held, text
    assert (sentences._GLUED_VERB_WORD.search(text, 2) is not None) == held, text


@settings(max_examples=300, deadline=None, derandomize=True)
@given(st.lists(st.sampled_from(
    ["adde", "Dispence", "addd", " ", "well", "standarts", "a", "d", "e", "controll", "-", "é"]),
    max_size=8).map("".join))
def test_the_spelling_search_finds_a_word_where_a_test_per_word_does(text: str) -> None:
    _pattern, words, anywhere = clean._spelling()
    low = text.lower()
    assert (anywhere.search(low) is not None) == any(word in low for word in words), text


def test_glued_verbs_still_split_their_sentences() -> None:
    text = "Leave the plate overnight Add the substrate to each well"
    assert [text[a:b].strip() for a, b in sentences._split_sentences(text)] == [
        "Leave the plate overnight", "Add the substrate to each well"]
    assert len(sentences._split_sentences("Add the buffer to each well")) == 1
    assert len(sentences._split_sentences("Mix gently 3 Wash the wells twice")) == 2


_END_TEXT = st.lists(st.sampled_from(
    ["Add", " ", "  ", "x", "ab", ".", "!", "?", "1.5", "\"", ")", "*", "_", "\n", "Note", "NOTE:",
     " Caution :", "Notes", "e.g.", "M.", "well", "A", "\t"]), max_size=10).map("".join)


@settings(max_examples=400, deadline=None, derandomize=True)
@given(_END_TEXT)
def test_a_sentence_end_needs_a_mark_before_a_character_or_a_note_word(text: str) -> None:
    """The test before _SENTENCE_END's search: a text it skips has no sentence end at all."""
    skipped = not any(map(text[:-1].__contains__, sentences._END_MARKS)) and not any(
        map(text.__contains__, sentences._NOTE_WORDS))
    if skipped:
        assert sentences._SENTENCE_END.search(text) is None, text


def test_sentences_still_split_at_their_ends() -> None:
    for text, pieces in (
        ("Add 50 µL of conjugate to each well.", 1),
        ("Add 50 µL. Incubate 1 h.", 2),
        ("Wash twice! Then blot", 2),
        ("Add buffer Note: keep cold", 2),
    ):
        assert len(sentences._split_sentences(text)) == pieces, text
