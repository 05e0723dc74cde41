"""First-character guards (plateflow.parse.first_chars): a guarded pattern finds exactly what
the pattern finds, and only the patterns where a guard is exact and pays get one."""

from __future__ import annotations

import gc
import re
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.parse import parse_protocol
from plateflow.parse.first_chars import first_char_class, guarded_source
from plateflow.parse.lazy import LazyPattern, lazy_re

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _parser_patterns() -> list[tuple[str, int]]:
    """The source and flags of every lazy pattern the parser holds, after it read the
    bundled examples (so that the patterns built from word tables exist too)."""
    for path in sorted(EXAMPLES.glob("*.txt")):
        parse_protocol(path.read_text(encoding="utf-8"))
    sources = {obj._source for obj in gc.get_objects() if isinstance(obj, LazyPattern)}
    return sorted(sources)


GUARDED = [(p, f) for p, f in _parser_patterns() if guarded_source(p, f) != p]


def test_the_parser_has_guarded_patterns() -> None:
    assert len(GUARDED) >= 50  # the case-insensitive alternations of the word tables


def _answers(compiled: re.Pattern[str], text: str) -> list:
    found = [(m.span(), m.groups(), m.groupdict()) for m in compiled.finditer(text)]
    match, whole = compiled.match(text), compiled.fullmatch(text)
    found.append(match and (match.span(), match.groups()))
    found.append(whole and whole.span())
    found.append(compiled.sub("#", text))
    middle = compiled.search(text, len(text) // 2)
    found.append(middle and middle.span())
    return found


def _check_one(data: st.DataObject) -> None:
    """Texts made from a guarded pattern itself, in any case, with odd case folds (long s,
    Kelvin sign, dotted and dotless i) and other text around them: every answer is the
    same with the guard as without it."""
    pattern, flags = data.draw(st.sampled_from(GUARDED), label="pattern")
    plain = re.compile(pattern, flags)
    guarded = re.compile(guarded_source(pattern, flags), flags)
    # at most 160 characters: the parser's patterns meet sentences, and a generated run of
    # thousands of characters can make a pattern backtrack for minutes (with or without guard)
    core = data.draw(st.from_regex(plain, fullmatch=False).map(lambda t: t[:160]), label="core")
    around = st.text(alphabet="aZ 1.,;-(µ°ſKİıé\n", max_size=8)
    text = data.draw(around) + data.draw(st.sampled_from(
        [core, core.upper(), core.lower(), core.title()])) + data.draw(around)
    assert _answers(guarded, text) == _answers(plain, text), text
    assert guarded.groups == plain.groups and guarded.groupindex == plain.groupindex


@settings(max_examples=400, deadline=None, suppress_health_check=list(HealthCheck),
          derandomize=True)  # the default run draws the same examples every time
@given(data=st.data())
def test_a_guarded_pattern_finds_what_the_pattern_finds(data: st.DataObject) -> None:
    _check_one(data)


@pytest.mark.long
@settings(max_examples=20_000, deadline=None, suppress_health_check=list(HealthCheck))
@given(data=st.data())
def test_a_guarded_pattern_finds_what_the_pattern_finds_long(data: st.DataObject) -> None:
    _check_one(data)


@pytest.mark.parametrize(("pattern", "starts"), [
    (r"\b(?:wells?|plates?|strips?)\b", {"w", "p", "s"}),
    (r"shak|agitat|\bplatform\b", {"s", "a", "p"}),
    (r"(?:an?\s+)?(?:tube|vial)", {"a", "t", "v"}),  # an optional opening adds what follows
    (r"(?<!\w)[µu]l\b", {"µ", "u"}),  # a lookbehind consumes nothing
])
def test_the_class_holds_every_first_character(pattern: str, starts: set[str]) -> None:
    found = first_char_class(pattern, re.I)
    assert found is not None
    assert {c for c in map(chr, range(0x250)) if re.fullmatch(found, c)} == starts


@pytest.mark.parametrize("pattern", [
    r"(?:wells?)?",  # can match the empty string: the guard would skip empty matches
    r".+well",  # any first character
    r"[^ ]+plate",  # a negated set
    r"(\w)\1",  # a backreference after a word character is fine, but \w alone ...
])
def test_no_guard_where_the_start_is_unknown_or_the_match_can_be_empty(pattern: str) -> None:
    if pattern == r"(\w)\1":
        assert first_char_class(pattern, re.I) == r"[\w]"
        return
    assert first_char_class(pattern, re.I) is None
    assert guarded_source(pattern, re.I) == pattern


@pytest.mark.parametrize(("pattern", "flags"), [
    (r"\b(?:wells?|plates?)\b", 0),  # case-sensitive: re finds its start itself
    (r"^\s*(?:note|caution)\b", re.I),  # anchored at the start
    (r"(?=[ab])(?:apple|banana)", re.I),  # opens with a guard of its own
    (r"\(\s*\d+\s*µl", re.I),  # an uncased first literal
    (r"wells? # the wells", re.I | re.X),  # verbose: a comment would swallow the bracket
])
def test_patterns_left_as_they_are(pattern: str, flags: int) -> None:
    assert guarded_source(pattern, flags) == pattern


def test_global_flags_stay_at_the_start() -> None:
    source = guarded_source(r"(?i)shak|agitat")
    assert source.startswith("(?i)(?=[")
    assert re.compile(source).search("AGITATE gently").span() == (0, 6)


@pytest.mark.parametrize("text", [
    "Place the plate on the orbital SHAKER for 5 min.",
    "Agitate gently.",
    "Mix on a rocking platform.",
])
def test_a_lazy_pattern_compiles_with_its_start_set(text: str) -> None:
    """A lazy pattern needs no guard: the start set in its program (first_chars.start_program)
    skips what the guard's lookahead skipped."""
    pattern = lazy_re(r"shak|agitat|orbital|\bplatform\b", re.I)
    assert pattern.started and pattern.compiled.pattern == pattern.pattern
    assert pattern.search(text) is not None
    assert pattern.findall(text) == re.findall(r"shak|agitat|orbital|\bplatform\b", text, re.I)
