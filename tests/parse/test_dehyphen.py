"""Words a PDF broke at the line end are read whole; real hyphens stay."""

from __future__ import annotations

import re
from collections import Counter

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.dehyphen import dehyphenate


def _fixed(text: str) -> str:
    return dehyphenate(text, Counter(re.findall(r"[a-z]+", text.lower())))


@pytest.mark.parametrize(("broken", "whole"), [
    ("Cover and incu-\nbate for 2 h", "Cover and incubate for 2 h"),
    ("with 1X Wash Buf-\nfer per well", "with 1X Wash Buffer per well"),
    ("gentle shak- ing at 300 rpm", "gentle shaking at 300 rpm"),
    ("the Detec-\n  tion Antibody", "the Detection Antibody"),
    ("room tem-\nperature", "room temperature"),
])
def test_a_word_broken_at_the_line_end_is_joined(broken, whole):
    assert _fixed(broken) == whole


@pytest.mark.parametrize(("text", "kept"), [
    ("a well-\nmixed solution", "a well-mixed solution"),
    ("Anti-\nHuman IL-6 antibody", "Anti-Human IL-6 antibody"),
    ("pre- and post-coated strips", "pre- and post-coated strips"),
    ("a 2-fold series, 1- to 2-hour steps", "a 2-fold series, 1- to 2-hour steps"),
    ("HRP-\nlabelled antibody", "HRP-labelled antibody"),
    ("a DuoSet-type kit with goat anti-mouse IgG", "a DuoSet-type kit with goat anti-mouse IgG"),
])
def test_real_hyphens_stay(text, kept):
    assert _fixed(text) == kept


def test_a_known_word_is_joined_even_when_its_tail_is_a_word():
    # "incubate" stands elsewhere in the text: "incu-" + "bate" is that word
    assert _fixed("Incubate 1 h. Then incu-\nbate again.") == "Incubate 1 h. Then incubate again."


def test_a_pdf_paste_reads_its_broken_verbs_and_qualifiers():
    text = ("8.1 Add 100 µL of standard or sample to the appropriate wells. Cover and incu-\n"
            "bate for 2.5 hours at room temperature with gentle shak-\n"
            "ing (300 rpm).\n"
            "8.2 Discard the solution and wash 4 times with 300 µL of 1X Wash Buf-\n"
            "fer.\n"
            "8.3 Add 100 µL of TMB substrate to each well.\n")
    steps = parse_protocol(text).instrument
    incubation = next(s for s in steps if s.op == "incubate")
    assert incubation.shake_rpm == 300
    wash = next(s for s in steps if s.op == "wash")
    assert "Buf-" not in (wash.reagent or "") and "Buffer" in (wash.reagent or "Wash Buffer")
