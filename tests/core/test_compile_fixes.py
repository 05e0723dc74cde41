"""A compile refusal's fix names the values the robot can do, not "as the reason says"."""

from __future__ import annotations

import pytest

from plateflow.loop.compile_fixes import compile_fix


@pytest.mark.parametrize(("reason", "said"), [
    ("step 10 (shake): 150 rpm is outside the shaker's 200 to 3000 rpm", "200 to 3000 rpm"),
    ("step 4 (incubate): 4 °C is outside the heating plate's 20 to 95 °C", "20 to 95 °C"),
    ("step 7 (read): 1000 nm is outside the reader's absorbance range 230 to 999 nm",
     "230 to 999 nm"),
])
def test_a_range_refusal_names_the_range_and_the_step(reason: str, said: str) -> None:
    fix = compile_fix(reason, 3)
    assert said in fix and "step [4]" in fix and "by hand" in fix


def test_another_refusal_keeps_the_plain_fix() -> None:
    assert compile_fix("step 2 (dispense): no tips left", 1) == \
        "correct step [2] as the reason says"
    assert compile_fix("no layout wells", None) == "correct the protocol as the reason says"

