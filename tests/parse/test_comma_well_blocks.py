"""A notebook's addition with its wells after a comma and no "to" (issue 13): "50 ul plasma
per well, A-H x cols 1-3", "20 ul std, A1-B12"; and the pipette a liquid goes in with is no
part of its name ("CaCl2 with 8-ch pipette").
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.reagents import clean_phrase
from plateflow.parse.terse import terse_to_prose


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("text, expected", [
    ("40 ul serum per well, A-D x cols 1-6", "40 ul serum per well to rows A-D x cols 1-6"),
    ("20 ul std, A1-B12", "20 ul std to A1-B12"),
    ("10 ul blank buffer, cols 11-12", "10 ul blank buffer to cols 11-12"),
    ("25 ul lysate, rows B-G", "25 ul lysate to rows B-G"),
])
def test_a_well_block_after_a_comma_is_the_destination(text: str, expected: str) -> None:
    assert terse_to_prose(text) == expected


@pytest.mark.parametrize("text", [
    "100 ul TMB, then wait 15 min",
    "50 ul sample, in duplicate",
    "wash 3x, 300 ul",
])
def test_other_tails_after_a_comma_stay(text: str) -> None:
    assert " to " not in terse_to_prose(text)


def test_the_block_is_the_steps_wells() -> None:
    ops = _ops("Plate:\n1) 40 ul serum per well, A-D x cols 1-6 (duplicates)\n2) read A450\n")
    assert ops[0]["op"] == "dispense" and len(ops[0]["wells"]) == 24
    assert {"A1", "D6"} <= set(ops[0]["wells"]) and "E1" not in ops[0]["wells"]


@pytest.mark.parametrize("phrase, name", [
    ("100 ul CaCl2 with 8-ch pipette", "CaCl2"),
    ("50 ul TMB with the 12-channel", "TMB"),
    ("30 ul substrate with 8ch", "substrate"),
])
def test_the_pipette_is_no_part_of_the_liquid(phrase: str, name: str) -> None:
    assert clean_phrase(phrase) == name


def test_a_liquid_with_an_additive_keeps_it() -> None:
    assert clean_phrase("20 ul buffer with 0.1% BSA") == "buffer with 0.1% BSA"
