"""Indented lines under a step that each give a part of the plate its own liquid are read
one by one: the second liquid is no part of the first one's name.  Lines written for these
tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.labelled_lines import split_labelled_lines

_HEAD = "1) Add 100 uL serum to each well.\n2) Incubate 1 h at RT.\n"


@pytest.mark.parametrize("body, doses", [
    ("3) Elution:\n   rows A-D: 100 uL 6 M guanidine\n   rows E-H: 100 uL buffer only\n"
     "   leave 15 min RT\n",
     [("6 M guanidine", "A1", 48), ("buffer", "E1", 48)]),
    ("3) Treatment\n    columns 1-6 = 50 uL drug in medium\n    columns 7-12 = 50 uL medium\n",
     [("drug", "A1", 48), ("medium", "A7", 48)]),
    ("3) controls\n   A1-A3: 20 uL positive control\n   B1-B3: 20 uL negative control\n"
     "   H12: 20 uL water\n",
     [("positive control", "A1", 3), ("negative control", "B1", 3), ("water", "H12", 1)]),
])
def test_each_labelled_line_is_its_own_addition(body: str, doses) -> None:
    steps = [s for s in parse_protocol(_HEAD + body).instrument if isinstance(s, DispenseStep)]
    got = [(s.reagent, s.target[0], len(s.target)) for s in steps[1:]]
    assert [(r.split(" (")[0].removesuffix(" only"), w, n) for r, w, n in got] == doses


def test_the_line_after_the_labels_is_read_too() -> None:
    text = _HEAD + ("3) Elution:\n   rows A-D: 100 uL urea\n   rows E-H: 100 uL PBS\n"
                    "   leave 10 min RT\n")
    waits = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert [w.duration_s for w in waits] == [3600, 600]


@pytest.mark.parametrize("text", [
    "3) Elution:\n   rows A-D: 100 uL urea\n",  # one labelled line: nothing to tell apart
    "rows A-D: 100 uL urea\nrows E-H: 100 uL PBS\n",  # not indented under an item
    "3) x\n  rows A-D: 100 uL urea\n  rows E-H: 100 uL PBS\n",  # no room for a nested bullet
])
def test_what_is_no_run_of_labelled_lines_stays(text: str) -> None:
    assert split_labelled_lines(text) == text


def test_the_bullets_keep_every_offset() -> None:
    text = "9) x\n   rows A-D: 100 uL urea\n   rows E-H: 100 uL PBS\n   wait 5 min\n"
    out = split_labelled_lines(text)
    assert out != text and len(out) == len(text) and out.count("\n") == text.count("\n")
