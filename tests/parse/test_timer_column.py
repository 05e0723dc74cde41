"""A timer printed in a column after the step's sentence (protocols.io) is that step's time;
a read that names its reader program ("protocol BCA562") is still a read; reading a
document is the person's step."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep, ReadStep
from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.time_stamps import timers_into_steps

FIRST = "ELISA\n\n1   Add 100 µL of sample per well.\n"


@pytest.mark.parametrize("line, seconds", [
    ("2   Incubate at room temperature.   01:00:00", 3600),
    ("2   Cover and incubate at 37 °C.      00:30:00", 1800),
    ("2   Incubate, protected from light.  00:20:00", 1200),
    ("2   Seal the plate and incubate at 4 °C.   Overnight", None),
])
def test_the_timer_column_is_the_steps_time(line: str, seconds: int | None) -> None:
    waits = [s for s in parse_protocol(FIRST + line + "\n").instrument
             if isinstance(s, IncubateStep)]
    assert len(waits) == 1
    if seconds is not None:
        assert resolve(waits[0].duration_s) == seconds
    else:
        assert waits[0].duration_s is not None  # overnight, once


def test_the_rewrite_keeps_every_offset() -> None:
    text = "Incubate at RT.   01:00:00\nWash 3 times.\nA ratio 1:10:00 in a sentence stays."
    moved = timers_into_steps(text)
    assert len(moved) == len(text)
    assert moved.splitlines()[0] == "Incubate at RT   01:00:00."
    assert moved.splitlines()[1:] == text.splitlines()[1:]


@pytest.mark.parametrize("sentence", [
    'Measure the absorbance at 562 nm on the reader (protocol "BCA562").',
    'Read the plate at 450 nm using the "ELISA-450" protocol.',
    "Read the absorbance at 595 nm as described in section 7.",
])
def test_a_read_naming_a_program_is_a_read(sentence: str) -> None:
    steps = parse_protocol(FIRST + "2   " + sentence + "\n").instrument
    assert [s for s in steps if isinstance(s, ReadStep)]


@pytest.mark.parametrize("sentence", [
    "Read the kit insert carefully before starting.",
    "Please read the instructions for use before you run the assay.",
    "Read this manual and the SDS first.",
])
def test_reading_a_document_is_no_read_and_is_listed_for_the_person(sentence: str) -> None:
    protocol = parse_protocol(FIRST + "2   " + sentence + "\n")
    assert not [s for s in protocol.instrument if isinstance(s, ReadStep)]
    # the person's step, never dropped without a word
    listed = [m.text for m in protocol.manual]
    assert any(sentence.rstrip(".")[:20] in text for text in listed), listed
