"""An ellipsis between the first and the last item of a numbered series ends no sentence.

"(S0 in row A ... S7 in row H)", "Std1 ... Std8 down column 1", "tubes T1 ... T12" run
through the series; cut there, the step lost the rest of its sentence and its liquid's
name kept "(S0" as its end.
"""

from __future__ import annotations

import pytest

from plateflow.parse.sentences import _split_sentences


@pytest.mark.parametrize("block", [
    "Load 10 ul standards (S0 in row A ... S7 in row H) into column 1",
    "Pipette 25 ul Std1 ... Std8 down column 1, blanks in column 2.",
    "Add 5 ul from tubes T1 ... T12 to row A",
])
def test_an_ellipsis_inside_a_series_keeps_one_sentence(block: str) -> None:
    assert len(_split_sentences(block)) == 1


@pytest.mark.parametrize("block", [
    "Add the standards S1 to S7 ... Then read at 450 nm.",
    "Mix the wells ... Add 50 ul stop solution.",
    "Fill tubes T1-T4 ... Next, add 5 ul to row A.",
])
def test_an_ellipsis_before_a_new_sentence_still_ends_one(block: str) -> None:
    assert len(_split_sentences(block)) == 2
