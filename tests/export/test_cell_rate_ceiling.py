"""Over cells a rate has a ceiling in µL/s whatever the pipette (reviewer, stop 17): the cell
kinds' fractions of a Flex 1000 µL channel's 716 µL/s were 143 µL/s pulling over the
monolayer and 179 µL/s onto it, where an OT-2 p300 gives 19 and 24 µL/s.  The scripts and the
plan's clock run at the capped rate; other liquids keep their fractions."""

from __future__ import annotations

import re

import pytest

from plateflow.export import build_export
from plateflow.export.handling import EMPTYING, EMPTYING_CELLS, handling_table
from plateflow.model.handling import DEFAULT_KIND, ONTO_CELLS
from plateflow.model.layout import default_layout
from plateflow.parse import parse_protocol
from plateflow.simulate.clock import command_times

TEXTS = [
    ("Medium exchange\nHeLa cells were plated yesterday in 100 µL medium per well.\n"
     "Aspirate the medium from all wells.\nAdd 100 µL of fresh medium to each well."),
    ("PBS rinse\nThe plate holds adherent cells in 150 µL medium per well (seeded yesterday).\n"
     "Remove the medium.\nWash the cells twice with 200 µL PBS.\nAdd 100 µL of fixative."),
    ("Viability\nThe cells were seeded the day before in 90 µL medium per well.\n"
     "Add 10 µL of MTT to each well.\nIncubate 2 h at 37 °C.\nRead the absorbance at 570 nm."),
]


@pytest.mark.parametrize("defaults", [(716.0, 716.0), (94.0, 94.0), (35.0, 57.0)])
def test_the_cell_kinds_never_run_faster_than_their_ceiling(defaults) -> None:
    table = handling_table()
    pull = table.of(EMPTYING_CELLS).ul_s(*defaults)[0]
    jet = table.of(ONTO_CELLS).ul_s(*defaults)[1]
    assert pull <= table.of(EMPTYING_CELLS).max_aspirate_ul_s
    assert jet <= table.of(ONTO_CELLS).max_dispense_ul_s
    assert pull == min(defaults[0] * table.of(EMPTYING_CELLS).aspirate_rate, 20)
    # no ceiling on the rest: a plain emptying and an aqueous liquid keep their fractions
    assert table.of(EMPTYING).ul_s(*defaults)[0] == defaults[0] * table.of(EMPTYING).aspirate_rate
    assert table.of(DEFAULT_KIND).ul_s(*defaults) == defaults


@pytest.mark.parametrize("text", TEXTS)
def test_a_flex_script_caps_the_rates_over_cells(text: str) -> None:
    result = build_export(parse_protocol(text), default_layout(), "opentrons-flex")
    capped = re.findall(r"flow_rate\.(aspirate|dispense) = min\(default_rates\[.*?\]\[\d\] \* "
                        r"[\d.]+, (\d+)\)  # (\w+)", result.script)
    assert capped
    assert {(way, int(cap), kind) for way, cap, kind in capped} <= {
        ("aspirate", 20, EMPTYING_CELLS), ("dispense", 25, ONTO_CELLS)}


def test_the_plan_times_the_capped_rate(monkeypatch: pytest.MonkeyPatch) -> None:
    """The plan's clock runs the emptying over cells at the ceiling: without it the same Flex
    plan's commands end sooner, by what 20 µL/s costs over the fraction of 716 µL/s."""
    result = build_export(parse_protocol(TEXTS[0]), default_layout(), "opentrons-flex")
    sequence, platform = result.plan.sequence, result.plan.platform
    capped = command_times(sequence, platform)[-1][1]
    table = handling_table()
    loose = table.settings[EMPTYING_CELLS].model_copy(update={"max_aspirate_ul_s": None})
    monkeypatch.setitem(table.settings, EMPTYING_CELLS, loose)
    uncapped = command_times(sequence, platform)[-1][1]
    # 96 wells x (100 µL + 10 µL air): at 20 µL/s, not 143 µL/s
    assert capped - uncapped == pytest.approx(96 * 110 * (1 / 20 - 1 / (716 * 0.2)) / 8, rel=0.05)
