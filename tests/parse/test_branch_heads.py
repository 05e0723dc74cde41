"""Branch heads as plain sets (plateflow.parse.branch_heads): a case-insensitive alternation's
branches open with the set of characters their first letter matches, so ``_sre`` passes a
branch over in its loop - and every answer stays ``re``'s own."""

from __future__ import annotations

import gc
import re
import sys
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from regex_answers import answers

from plateflow import regex_cache
from plateflow.parse import parse_protocol
from plateflow.parse.branch_heads import case_sensitive_heads, letter_class
from plateflow.parse.first_chars import start_program
from plateflow.parse.lazy import LazyPattern

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
_EVERY_CHARACTER = "".join(chr(c) for c in range(sys.maxunicode + 1)
                           if not 0xD800 <= c <= 0xDFFF)


def _program(pattern: str, flags: int) -> tuple[object, list[int]]:
    parsed = re._parser.parse(pattern, flags)
    return parsed, list(map(int, re._compiler._code(parsed, flags)))


def _headed(pattern: str, flags: int) -> bool:
    parsed, _program_ = _program(pattern, flags)
    return case_sensitive_heads(pattern, flags, parsed) is not None


def _parser_patterns() -> list[tuple[str, int]]:
    """Every lazy pattern of the parser after the bundled examples were read."""
    for path in sorted(EXAMPLES.glob("*.txt")):
        parse_protocol(path.read_text(encoding="utf-8"))
    return sorted({obj._source for obj in gc.get_objects() if isinstance(obj, LazyPattern)})


HEADED = [(p, f) for p, f in _parser_patterns() if _headed(p, f)]


@pytest.mark.parametrize("letter", "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ")
def test_a_letter_class_is_what_the_letter_matches_ignoring_case(letter: str) -> None:
    """Over every code point: İ and ı for i, the Kelvin sign for k, ſ for s, else the pair."""
    assert sorted(re.findall(letter, _EVERY_CHARACTER, re.I)) == letter_class(ord(letter))


def test_only_letters_have_a_class() -> None:
    assert letter_class(ord("1")) is None and letter_class(ord("é")) is None
    assert letter_class(ord(" ")) is None


def test_most_case_insensitive_alternations_of_the_parser_are_headed() -> None:
    assert len(HEADED) >= 150  # the word tables, the trie alternations, the anchored notes




@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck),
          derandomize=True)
@given(data=st.data())
def test_a_headed_pattern_answers_as_re(data: st.DataObject) -> None:
    """Texts made from a parser pattern, in any case, with odd case folds around them."""
    pattern, flags = data.draw(st.sampled_from(HEADED), label="pattern")
    plain = re.compile(pattern, flags)
    core = data.draw(st.from_regex(plain, fullmatch=False).map(lambda t: t[:160]), label="core")
    around = st.text(alphabet="aZ 1.,;-(µ°ſKİıéKs\n\t", max_size=8)
    text = data.draw(around) + data.draw(st.sampled_from(
        [core, core.upper(), core.lower(), core.title()])) + data.draw(around)
    headed = regex_cache.compile(pattern, flags, start=start_program)
    assert answers(headed, text) == answers(plain, text), text


@pytest.mark.parametrize(("pattern", "flags", "text"), [
    (r"(?:note|notes|caution)\s*:", re.I, "NOTES: x; Caution : y; note:"),
    (r"\b(?:ſtir|kelvin|ice)\b", re.I, "STIR, \u212aelvin, İCE, ıce and Stir"),
    (r"(?P<w>wash(?:es)?|rinse)(?:\s+(?P<n>\d+)x)?", re.I, "Wash 3x, RINSE 2x, washes"),
    (r"(?i)^(?:then|next),?\s+(add|mix)", 0, "Next, ADD it"),
    (r"a(?:bout|pprox\.?)|ca\.", re.I, "About 5, APPROX. 6, Ca. 7"),
])
def test_examples_answer_as_re(pattern: str, flags: int, text: str) -> None:
    assert _headed(pattern, flags)
    headed = regex_cache.compile(pattern, flags, start=start_program)
    assert headed != re.compile(pattern, flags)  # a program of its own
    assert answers(headed, text) == answers(re.compile(pattern, flags), text)


@pytest.mark.parametrize(("pattern", "flags"), [
    (r"(?:tubes?|vials?)", 0),  # case-sensitive: a plain literal head already
    (r"(?:\d+|\s+)", re.I),  # no branch opens with a letter
    (r"(?i:wells?|plates?)", 0),  # flags of its own: left alone
    (r"well", re.I),  # no branch at all
])
def test_patterns_left_as_they_are(pattern: str, flags: int) -> None:
    assert not _headed(pattern, flags)
