"""The wells first, then the verb and its liquid ("Every well add 35 uL buffer", "to blank
well add 50 uL diluent"), as a kit translated from Chinese words its steps, read as the same
additions to those wells (plateflow/parse/topic_wells.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.topic_wells import topic_wells_last


def steps(text: str) -> list[tuple[str, float | None, str]]:
    return [(s.op, getattr(s, "volume_ul", None), getattr(s, "reagent", "") or "")
            for s in parse_protocol(text).instrument]


@pytest.mark.parametrize("text, expected", [
    ("(1) Every well add 40uL assay buffer.\n(2) Each well add 20uL enzyme liquid.\n"
     "(3) Use microplate reader at 405nm to measure.",
     [("dispense", 40.0, "assay buffer"), ("dispense", 20.0, "enzyme liquid"),
      ("read", None, "")]),
    ("1. To standard well add 25uL standard, to test well add 25uL serum.\n"
     "2. All wells add 100uL chromogen solution, react 10min.",
     [("dispense", 25.0, "standard"), ("dispense", 25.0, "serum"),
      ("dispense", 100.0, "chromogen solution"), ("incubate", None, "")]),
    ("1. Each well add 50 ul sample.\n2. Control wells add additional 10 ul diluent.\n"
     "3. Each well add 50 ul stop liquid for terminate.\n4. Read OD at 450 nm.",
     [("dispense", 50.0, "sample"), ("dispense", 10.0, "diluent"),
      ("dispense", 50.0, "stop liquid"), ("read", None, "")]),
])
def test_topic_first_additions_are_read(text, expected):
    found = steps(text)
    assert [(op, vol) for op, vol, _ in found] == [(op, vol) for op, vol, _ in expected]
    for (_, _, reagent), (_, _, name) in zip(found, expected, strict=True):
        assert name.lower() in reagent.lower()


@pytest.mark.parametrize("text, said", [
    ("Every well add 35uL buffer.", "Add 35uL buffer to every well."),
    ("Except blank well, each well add 30uL enzyme, mix.",
     "Add 30uL enzyme to each well except blank well, mix."),
    ("Blank well add additional 30uL buffer (no enzyme).",
     "Add additional 30uL buffer to the blank well (no enzyme)."),
    ("Take the plate, to sample well add 50uL sample.",
     "Take the plate, add 50uL sample to the sample well."),
    # the wells narrowed after them (a Czech kit's order: "Do všech jamek kromě blanku ...")
    ("To all wells except the blank add 100 µL TMB.",
     "Add 100 µL TMB to all wells except the blank."),
    ("Into all wells including blank pipette 50 ul stop solution.",
     "Pipette 50 ul stop solution to all wells including blank."),
    ("To all wells excluding A1 and B1 dispense 100 µl conjugate.",
     "Dispense 100 µl conjugate to all wells excluding A1 and B1."),
])
def test_the_clause_is_said_verb_first(text, said):
    assert topic_wells_last(text) == said


@pytest.mark.parametrize("text", [
    "The wells add up to 96.",  # no volume after the verb
    "Wells add 50 uL",  # the bare noun, no group: left to the readers
    "To the wells, add 50 µL of X.",  # the comma order the readers read already
    "Add 50 µL of X to each well.",
])
def test_other_sentences_are_unchanged(text):
    assert topic_wells_last(text) == text
