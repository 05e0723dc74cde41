"""Lab-notebook prose: "For each well that is used, pipette ...", sentences whose emphasis
closes on the period ("**plate.** For ..."), and how long an instrument takes."""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.segment import segment
from plateflow.parse.word_order import for_each_well


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize(("sentence", "liquid", "volume"), [
    ("For each well that is going to be used (blanks plus samples), pipette 150 µl of the "
     "dye mix.", "dye mix", 150.0),
    ("For every well you planned, add 100 µL of reaction buffer.", "reaction buffer", 100.0),
    ("For all the wells in use, dispense 80 µl of developer.", "developer", 80.0),
])
def test_a_fronted_for_each_well(sentence: str, liquid: str, volume: float) -> None:
    assert for_each_well(sentence).lower().startswith(("pipette", "add", "dispense"))
    steps = _steps(f"1. Use a clear 96-well plate.\n2. {sentence}\n3. Read at 570 nm.\n")
    dispense = next(s for s in steps if s["op"] == "dispense")
    assert liquid in dispense["reagent"] and dispense["volume_ul"] == volume


@pytest.mark.parametrize("text", [
    "Use a **white 96-well plate.** Add 50 µL of reagent to each well.",
    "Take the *clear plate.* Pipette 20 µl of buffer into all wells.",
    "Work on ice __at all times.__ Add 10 µL of lysate per well.",
])
def test_emphasis_closing_on_the_period_ends_the_sentence(text: str) -> None:
    raws = [s.raw for s in segment(f"Notes\n\n1. {text}\n").sentences]
    assert any(r.startswith(("Add", "Pipette")) for r in raws)


@pytest.mark.parametrize("sentence", [
    "It takes less than a minute to read, then export the data.",
    "It takes about 3 minutes to warm up the lamp.",
    "It takes 2 min to run the plate program.",
])
def test_how_long_the_instrument_takes_is_no_wait(sentence: str) -> None:
    steps = _steps(f"Add 50 µL of substrate to each well.\n{sentence}\nRead at 450 nm.\n")
    assert "incubate" not in [s["op"] for s in steps]


def test_how_long_the_colour_takes_is_still_a_wait() -> None:
    steps = _steps("Add 50 µL of substrate to each well.\nIt takes 15 minutes for the colour "
                   "to develop.\nRead at 450 nm.\n")
    assert [s["op"] for s in steps] == ["dispense", "incubate", "read"]
