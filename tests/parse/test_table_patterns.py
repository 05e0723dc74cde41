"""The patterns the parser builds from its lexicon tables (plateflow.parse.lazy.compile_started)
carry the set of a match's first characters in their program, as the lazy patterns do, and
answer every call as ``re``'s own program of the same pattern."""

from __future__ import annotations

import re
from pathlib import Path

from regex_answers import answers

from plateflow import regex_cache
from plateflow.parse import parse_protocol
from plateflow.parse.hand_steps import _table as hand_table
from plateflow.parse.lazy import compile_started
from plateflow.parse.segment import segment

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def _has_start_set(compiled: re.Pattern[str]) -> bool:
    return compiled != re.compile(compiled.pattern, compiled.flags)


def _example_sentences() -> list[str]:
    sentences: list[str] = []
    for path in sorted(EXAMPLES.glob("*.txt")):
        text = path.read_text(encoding="utf-8")
        parse_protocol(text)  # (builds the table patterns the text needs)
        sentences.extend(s.raw for s in segment(text).sentences)
    return sentences


SENTENCES = _example_sentences()


def test_a_table_pattern_gets_its_start_set() -> None:
    combined = hand_table()["any"]  # every hand-step entry in one case-insensitive search
    assert _has_start_set(combined)
    assert compile_started(r"\b(?:blot|tap)\b", re.I).findall("BLOT it, then tap.") == \
        ["BLOT", "tap"]


def test_started_patterns_answer_as_re_on_the_examples() -> None:
    """Every pattern compiled with its start set so far (the lazy ones and the tables'), on
    every sentence of the bundled examples: the same answers as re's own program."""
    started = [c for c in regex_cache._started.values() if _has_start_set(c)]
    assert len(started) >= 150
    assert hand_table()["any"] in started
    for compiled in started:
        plain = re.compile(compiled.pattern, compiled.flags)
        for sentence in SENTENCES:
            assert answers(compiled, sentence) == answers(plain, sentence), (
                compiled.pattern[:80], sentence)
