"""A reference to an earlier wash that restates its count is that wash once more.

"Repeat the wash as in step 12 (4 washes of 300 uL)" after a step 12 that already says
"Repeat for a total of 4 washes" is one more 4-wash step (with that step's blot); read as
"repeat step 12 four times" it was four 4-wash steps (16 washes where the text gives 4).
"Repeat steps 3 and 4 twice" / "repeat step 3 three times" still run the steps that often.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.quantities import find_repeats
from plateflow.parse.restated_counts import in_brackets, restates

_BEFORE = """Plate assay

1. Add 100 uL of sample to each well.
2. Incubate for 1 hour at 37 C.
3. Wash: aspirate each well and add 300 uL of wash buffer per well. Aspirate. Repeat for a total
   of 3 washes. After the last wash, invert the plate and blot it on paper towels.
4. Add 100 uL of conjugate to each well. Incubate 30 minutes.
"""


def _washes_after_step_4(reference: str) -> tuple[list[int], int]:
    """(the repeats of each wash after step 4's addition, how many hand steps follow it)."""
    steps = parse_protocol(f"{_BEFORE}5. {reference}\n6. Add 100 uL of TMB to each well.\n"
                           ).instrument
    conjugate = next(i for i, s in enumerate(steps)
                     if s.op == "dispense" and "conjugate" in s.reagent)
    tail = steps[conjugate + 1:]
    return [s.repeats for s in tail if s.op == "wash"], sum(s.op == "hand" for s in tail)


@pytest.mark.parametrize("reference", [
    "Repeat the wash as in step 3 (3 washes of 300 uL).",
    "Repeat the wash of step 3 (three washes, 300 uL each).",
    "Repeat step 3 (3 x 300 uL wash buffer).",
    "Repeat the washing described in step 3, 3 washes of 300 uL.",
    "As before, repeat step 3: three rinse cycles with 300 uL.",
])
def test_a_restated_count_is_the_step_once_more(reference: str) -> None:
    washes, hands = _washes_after_step_4(reference)
    assert washes == [3]  # one wash of that step's 3 cycles, not 3 copies of it
    assert hands == 1  # and its blot, once


@pytest.mark.parametrize(("reference", "copies"), [
    ("Repeat step 3 three times.", 3),
    ("Repeat step 3 twice.", 2),
    ("Repeat step 3.", 1),
    ("Repeat step 3 (twice).", 2),  # a bracketed count that is not the wash's own: runs
])
def test_a_count_of_runs_still_repeats_the_step(reference: str, copies: int) -> None:
    washes, hands = _washes_after_step_4(reference)
    assert washes == [3] * copies
    assert hands == copies


def test_the_referenced_steps_run_that_often_with_the_count_outside_brackets() -> None:
    steps = parse_protocol(f"{_BEFORE}5. Repeat steps 3 and 4 twice.\n").instrument
    assert [s.op for s in steps].count("wash") == 3  # step 3's own, then two copies
    assert sum(s.op == "dispense" and "conjugate" in s.reagent for s in steps) == 3


@pytest.mark.parametrize(("text", "word", "inside"), [
    ("Repeat step 4 (4 washes of 300 uL)", "4 washes", True),
    ("Repeat step 4 [two times] as above", "two times", True),
    ("Repeat step 4 three times (see note 2)", "three times", False),
])
def test_in_brackets(text: str, word: str, inside: bool) -> None:
    assert in_brackets(text, text.index(word)) is inside


@pytest.mark.parametrize(("text", "washing", "restated"), [
    ("Repeat step 4, 4 washes in all", True, True),  # a count of washes
    ("Repeat step 4 four times", True, False),  # a count of runs
    ("Repeat step 4 (4 times with 300 uL)", True, True),  # the wash described, in brackets
    ("Repeat step 4 (2 times)", True, False),  # a bracketed count of runs
    ("Repeat step 2 for 3 cycles", False, False),  # no wash named: the cycles are runs
])
def test_a_count_of_washes_restates_a_wash(text: str, washing: bool, restated: bool) -> None:
    hit = next(h for h in find_repeats(text) if h.role == "plain")
    assert restates(text, hit, washing) is restated
