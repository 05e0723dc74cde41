"""A message written in lower case has sentences: a verb and its object after a full stop.

Chat and quick notes write in lower case: "yes the coated plates. wash them 3x ..." holds
two sentences, the second one a step; read as one, it opened with "yes" and made no step.
An abbreviated name before a lower-case word ("det. mix to each well", "e.g. wash buffer")
goes on.
"""

from __future__ import annotations

import pytest

from plateflow.parse.sentences import _split_sentences
from tests.parse.step_shapes import shapes


@pytest.mark.parametrize("block", [
    "yes the coated plates. wash them 3x with 300 ul PBST first",
    "thanks, that works. add 100 ul TMB to every well after the last wash",
    "the reader is free after 3. read the plate at 450 nm then",
])
def test_a_lower_case_sentence_after_a_full_stop_starts_with_its_verb(block: str) -> None:
    assert len(_split_sentences(block)) == 2


def test_a_lower_case_step_after_a_remark_is_read() -> None:
    text = ("Chat\n\nyes the coated plates. wash them 3x with 300 ul PBST first\n\n"
            "then 100 ul of sample into the wells, 1 h RT\n")
    assert shapes(text) == [("wash",), ("dispense", 100.0), ("incubate", 3600.0)]


@pytest.mark.parametrize("block", [
    "Add 5 µL det. mix to each well",
    "Det. mix: Eu-Ab + acceptor-Ab in buffer",
    "use e.g. wash buffer from the kit for this",
])
def test_an_abbreviation_before_a_lower_case_word_goes_on(block: str) -> None:
    assert len(_split_sentences(block)) == 1
