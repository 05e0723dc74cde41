"""A phrase that says when in the run a step happens ("Next morning add ...", "The following
day, aspirate ...", "In the morning, add ...") stands before the verb; it is no part of the
liquid's name (verbs._LEAD)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

START = "Seed 100 µL per well of a 96-well plate.\nIncubate overnight at 37 °C.\n"


@pytest.mark.parametrize("lead", ["Next morning", "The next day,", "The following morning",
                                  "In the morning,", "Tomorrow"])
def test_a_when_phrase_before_the_verb(lead):
    steps = parse_protocol(START + f"{lead} add 50 µL of MTT to each well.\n").instrument
    assert [s.op for s in steps] == ["dispense", "incubate", "dispense"]
    assert steps[-1].reagent == "MTT" and steps[-1].volume_ul == 50


def test_an_emptying_after_a_when_phrase():
    steps = parse_protocol(START + "The following day, aspirate the medium.\n").instrument
    assert [s.op for s in steps] == ["dispense", "incubate", "remove"]
