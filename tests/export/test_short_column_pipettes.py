"""The pipette set for plates whose columns are short (a cell plate using rows B-G).

With a volume under 20 µL the OT-2 used to mount a p300 multi and a p20 single, and all
the single-well work (100 µL removals included) went to the p20 in five trips; then two
singles (the p300 for the large volumes).  Since the OT-2 deck takes partial pickups, the
p300 multi takes a 6-well column with six nozzles beside the p20 single, which is the
quickest; the export mounts the quickest set and names the others.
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
def test_short_columns_on_the_ot2_keep_the_multi_with_fewer_nozzles(rows, small_ul):
    # the OT-2 deck takes partial pickups now: the multi empties a short column in one
    # trip, quicker than two singles well by well
    result = build_export(_treatment(small_ul), _cell_plate(rows), "opentrons-ot2")
    assert result.plan.pipettes.label.startswith("p300 multi + p20 single")
    end = "ABCDEFGH"[8 - len(rows)]
    assert f"PARTIAL_COLUMN, start='H1', end='{end}1'" in result.script
    choice = next(w for w in result.warnings if "is mounted" in w)
    assert "quickest" in choice and "p300 single + p20 single" in choice  # the alternative
    removal = [a for a in result.lowered.actions
               if type(a).__name__ == "Aspirate" and a.step == 3]
    assert {a.pipette for a in removal} == {"p300_multi_gen2"}
    assert len(removal) == 6  # one trip per column
    small = [a for a in result.lowered.actions if type(a).__name__ == "Dispense" and a.step == 1]
    assert {a.pipette for a in small} == {"p20_single_gen2"}


def test_full_columns_keep_the_multi_beside_the_p20():
    result = build_export(_treatment(10), _cell_plate("ABCDEFGH", range(1, 11)),
                          "opentrons-ot2")
    assert result.plan.pipettes.label.startswith("p300 multi + p20 single")


def test_the_quickest_set_is_mounted_and_the_others_are_listed():
    result = build_export(_treatment(10), _cell_plate(), "opentrons-ot2")
    choice = next(w for w in result.warnings if "is mounted" in w)
    minutes = [int(m) for m in re.findall(r"(\d+) min\b", choice)]
    assert len(minutes) == 3 and minutes[0] == min(minutes)  # chosen first, then the others


@pytest.mark.robots
def test_short_columns_with_a_p20_run_on_the_opentrons_simulator_with_agreeing_ledgers():
    result = build_export(_treatment(10), _cell_plate(), "opentrons-ot2", verify=True)
    assert "PARTIAL_COLUMN" in result.script
    assert result.replay is not None and result.replay.differences == []
