"""The pipette set for plates whose columns are short (a cell plate using rows B-G).

With a volume under 20 µL the OT-2 used to mount a p300 multi and a p20 single, and all
the single-well work (100 µL removals included) went to the p20 in five trips.  The
multi cannot take a 6-well column there (no partial pickup on the OT-2 deck), so two
singles are mounted: the p300 takes the large volumes, the p20 the small ones.
"""

from __future__ import annotations

import re

import pytest

from plateflow.export import build_export
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol


def _cell_plate(rows: str = "BCDEFG", columns: range = range(2, 8)) -> PlateLayout:
    return PlateLayout(name="cell plate", wells=[
        WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample=f"S{c}")
        for c in columns for r in rows])


def _treatment(small_ul: float) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "cell treatment", "instrument": [
        {"op": "dispense", "reagent": "medium", "volume_ul": 100},
        {"op": "dispense", "reagent": "compound", "volume_ul": small_ul},
        {"op": "incubate", "duration_s": 600},
        {"op": "remove"},
        {"op": "dispense", "reagent": "detection reagent", "volume_ul": 50}]})


@pytest.mark.parametrize(("rows", "small_ul"), [("BCDEFG", 10), ("CDEF", 5), ("ABCDEFG", 15)])
def test_short_columns_on_the_ot2_mount_two_singles_and_say_why(rows, small_ul):
    result = build_export(_treatment(small_ul), _cell_plate(rows), "opentrons-ot2")
    assert result.plan.pipettes.label.startswith("p300 single + p20 single")
    assert "p300_multi_gen2" not in result.script
    choice = next(w for w in result.warnings if "is mounted" in w)
    assert "quickest" in choice and "p300 multi + p20 single" in choice  # the alternative
    # the 100 µL removal is one p300 trip per well, the small volume the p20's
    removal = [a for a in result.lowered.actions
               if type(a).__name__ == "Aspirate" and a.step == 3]
    assert {a.pipette for a in removal} == {"p300_single_gen2"}
    assert len(removal) == len(rows) * 6
    small = [a for a in result.lowered.actions if type(a).__name__ == "Dispense" and a.step == 1]
    assert {a.pipette for a in small} == {"p20_single_gen2"}


def test_full_columns_keep_the_multi_beside_the_p20():
    result = build_export(_treatment(10), _cell_plate("ABCDEFGH", range(1, 11)),
                          "opentrons-ot2")
    assert result.plan.pipettes.label.startswith("p300 multi + p20 single")


def test_two_singles_are_faster_than_the_multi_and_p20_they_replace():
    result = build_export(_treatment(10), _cell_plate(), "opentrons-ot2")
    choice = next(w for w in result.warnings if "is mounted" in w)
    minutes = [int(m) for m in re.findall(r"(\d+) min\b", choice)]
    assert len(minutes) == 3 and minutes[0] == min(minutes)  # chosen first, then the others


@pytest.mark.robots
def test_two_singles_run_on_the_opentrons_simulator_with_agreeing_ledgers():
    result = build_export(_treatment(10), _cell_plate(), "opentrons-ot2", verify=True)
    assert result.replay is not None and result.replay.differences == []
