"""What the operator does meanwhile is no part of the plate's step.

"plate to 37 °C for 10 min while you finish the dilutions": the verbless wait is the step;
"finish" is what the person does in the meantime, and read as the clause's verb it made
the wait bench work (no step).
"""

from __future__ import annotations

import pytest

from plateflow.parse.parallel_work import strip_parallel_work
from tests.parse.step_shapes import shapes


@pytest.mark.parametrize("line", [
    "plate to 37 deg for 10 min while you finish the dilutions",
    "the plate 20 min at RT, while we prepare the substrate",
    "plate B at 4 C for 30 min while they label the tubes",
])
def test_a_wait_with_parallel_work_is_the_wait(line: str) -> None:
    text = f"Note\n\n1. 50 ul buffer into every well\n2. {line}\n3. read at 405 nm\n"
    assert [s[0] for s in shapes(text)] == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("text", [
    "While you wait, prepare the TMB.",
    "Incubate 30 min while shaking at 300 rpm.",
    "Shake while the reader warms up.",
])
def test_other_while_clauses_stay(text: str) -> None:
    assert strip_parallel_work(text) == text


def test_the_clause_ends_at_its_comma() -> None:
    assert strip_parallel_work("10 min at RT while you thaw the sera, then add 50 ul") == \
        "10 min at RT, then add 50 ul"
