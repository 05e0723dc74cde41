"""A list of liquids each with its own "each" keeps every member (issue 13: blind set m):
"100 µL of each standard and each diluted serum" names the serum too, while "standard
diluted 1:2 in buffer" is still cut before its description."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol


def _reagent(sentence: str) -> str:
    text = f"Procedure\n1. Coat the plate.\n2. {sentence}\n3. Read at 450 nm.\n"
    return parse_protocol(text).instrument[1].reagent


@pytest.mark.parametrize("sentence, word", [
    ("Pipette 50 µL of each calibrator and each diluted plasma in duplicate.", "plasma"),
    ("Put 100 µl of every blank and every diluted lysate into its wells.", "lysate"),
    ("Add 75 µL of all controls and all diluted specimens.", "specimens"),
])
def test_every_member_of_an_each_list_is_named(sentence, word):
    assert word in _reagent(sentence)


def test_a_description_after_the_name_is_still_cut():
    assert _reagent("Add 50 µL of standard diluted 1:2 in buffer.") == "standard"
