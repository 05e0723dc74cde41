"""A UTF-8 text that went through Windows-1252 ('Âµl', 'Â°C', 'â€“') is read as written: its
volumes, temperatures and names come back (issue 13: text pasted from PDFs and drives)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.mojibake import repair_mojibake

CLEAN = ("Kit procedure\n\n1. Add 50 µl of standard – or sample – to each well.\n"
         "2. Incubate 30 min at 37 °C (don’t shake).\n")


@pytest.mark.parametrize("codec", ["cp1252", "latin-1"])
def test_a_text_read_through_the_wrong_code_page_parses_like_the_clean_one(codec):
    damaged = CLEAN.encode("utf-8").decode(codec, errors="replace")
    if codec == "latin-1":
        damaged = CLEAN.replace("–", "-").replace("’", "'").encode("utf-8").decode(codec)
    assert damaged != CLEAN
    steps = parse_protocol(damaged).instrument
    assert isinstance(steps[0], DispenseStep) and steps[0].volume_ul == 50
    assert steps[0].reagent.startswith("standard")
    assert isinstance(steps[1], IncubateStep) and steps[1].temperature_c == 37


@pytest.mark.parametrize("text", [
    CLEAN,
    "Add 50 µL at 37 °C – done, “ok”, café, Ångström, Â alone",
    "Plain ASCII: add 100 uL, 37 C, 1 h.",
])
def test_clean_text_is_left_as_it_is(text):
    assert repair_mojibake(text) == text
