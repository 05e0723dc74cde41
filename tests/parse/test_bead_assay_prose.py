"""Bead-array kit prose: washes that point at another section, analyzers named by brand,
beads resuspended on the plate shaker."""

from __future__ import annotations

import pytest

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol


def _after_first(sentence: str) -> list[dict]:
    text = f"Add 25 µL of beads to each well.\n{sentence}\n"
    return to_bench(parse_protocol(text))["instrument"][1:]


@pytest.mark.parametrize(("sentence", "repeats"), [
    ("Remove the liquid and wash the plate 3x following the washing instructions.", 3),
    ("Wash the plate 2x according to the Plate Washing section.", 2),
    ("Wash 4 times as described in the washing section.", 4),
])
def test_a_wash_that_points_at_a_section_keeps_its_count_and_no_liquid(sentence: str,
                                                                     repeats: int) -> None:
    wash = next(s for s in _after_first(sentence) if s["op"] == "wash")
    assert wash["repeats"] == repeats
    assert "section" not in wash["reagent"] and "instruction" not in wash["reagent"]


@pytest.mark.parametrize("sentence", [
    "Run the plate on a Luminex 200 instrument.",
    "Run plate on the Bio-Plex reader.",
    "Read the plate on a MAGPIX.",
])
def test_a_bead_analyzer_reads_fluorescence(sentence: str) -> None:
    steps = _after_first(sentence)
    assert steps and steps[-1] == {"op": "read", "mode": "fluorescence"}


@pytest.mark.parametrize(("sentence", "seconds"), [
    ("Resuspend the beads on a plate shaker for 5 minutes.", 300.0),
    ("Resuspend the microspheres on the shaker for 2 min.", 120.0),
    ("Resuspend the beads by shaking the plate at 800 rpm for 1 min.", 60.0),
])
def test_beads_resuspended_on_a_shaker_shake_the_plate(sentence: str, seconds: float) -> None:
    steps = _after_first(sentence)
    assert steps and steps[0]["op"] in {"shake", "incubate"}
    assert steps[0]["duration_s"] == seconds


def test_cells_resuspended_in_a_tube_stay_manual() -> None:
    assert _after_first("Resuspend the cells in 1 mL of medium in a tube on a shaker for 5 min.") \
        == []
