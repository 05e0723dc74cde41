"""Each tip type in the BOM with its count and racks, as the script loads them; each small
transfer on the pipette that holds it well (Flex: the 50 µL beside the 1000 µL)."""

from __future__ import annotations

import re

import pytest

from plateflow.export import build_export
from plateflow.export.tips import tip_rack_lines
from plateflow.loop.outputs import bom_text
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol

ROWS = "ABCDEFGH"


def _layout() -> PlateLayout:
    """Two standards and six samples in duplicate, columns 1-2."""
    names = ["cal 1", "cal 2", *(f"S{n}" for n in range(1, 7))]
    wells = []
    for i, name in enumerate(names):
        for column in (1, 2):
            role = WellRole.CALIBRANT if name.startswith("cal") else WellRole.SAMPLE
            extra = {"level": i + 1} if role is WellRole.CALIBRANT else {"sample": name}
            wells.append(WellAssignment(well=f"{ROWS[i]}{column}", role=role, **extra))
    return PlateLayout(wells=wells, name="two columns")


def _protocol(sample_ul: float, reagent_ul: float = 100) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "small volumes", "instrument": [
        {"op": "dispense", "reagent": "diluent", "volume_ul": reagent_ul},
        {"op": "dispense", "reagent": "sample", "from_layout": True, "volume_ul": sample_ul},
        {"op": "incubate", "duration_s": 1800},
        {"op": "wash", "repeats": 3, "volume_ul": 300},
        {"op": "dispense", "reagent": "conjugate", "volume_ul": reagent_ul}]})


def _script_racks(script: str) -> dict[str, list[str]]:
    """Tip rack load name -> the slots the script loads it in."""
    found: dict[str, list[str]] = {}
    for name, slot in re.findall(r"load_labware\('(\w*tiprack\w*)', '(\w+)'\)", script):
        found.setdefault(name, []).append(slot)
    return found


@pytest.mark.parametrize(("platform", "sample_ul", "small"), [
    ("opentrons-ot2", 15, "20 µL tip"),
    ("opentrons-ot2", 8, "20 µL tip"),
    ("opentrons-flex", 5, "50 µL tip"),
    ("opentrons-flex", 8, "50 µL tip"),
])
def test_the_bom_lists_each_tip_type_with_its_racks_as_the_script_loads_them(
        platform, sample_ul, small):
    result = build_export(_protocol(sample_ul), _layout(), platform)
    plan = result.plan
    bom = plan.simulation.bill_of_materials
    assert set(bom.tips) == {small, "300 µL tip" if platform.endswith("ot2") else "1000 µL tip"}
    assert bom.tips[small] == 8  # a tip per standard or sample (per-liquid tips)
    racks = tip_rack_lines(plan.sequence, plan.platform)
    loaded = _script_racks(result.script)
    for text in racks.values():
        names = re.findall(r"(\w*tiprack\w*) in slot ([\w, ]+) for", text)
        assert names, text
        for name, slots in names:
            assert set(slots.split(", ")) <= set(loaded[name])
    listed = {n for text in racks.values() for n in re.findall(r"\w*tiprack\w*", text)}
    assert listed == set(loaded)  # every rack the script loads, and no other
    plan.simulation.bill_of_materials.tip_racks = racks
    text = bom_text(plan.simulation)
    for kind, count in bom.tips.items():
        assert f"Tips: {count} x {kind} ({racks[kind]})" in text


@pytest.mark.parametrize(("platform", "sample_ul", "pipette"), [
    ("opentrons-flex", 5, "flex_1channel_50"),
    ("opentrons-flex", 8, "flex_1channel_50"),
    ("opentrons-flex", 12, "flex_1channel_50"),
    ("opentrons-ot2", 15, "p20_single_gen2"),
])
def test_a_small_transfer_goes_to_the_smallest_pipette_that_holds_it(
        platform, sample_ul, pipette):
    result = build_export(_protocol(sample_ul), _layout(), platform)
    samples = [a for a in result.lowered.actions
               if type(a).__name__ == "Dispense" and a.step == 1]
    assert samples and {a.pipette for a in samples} == {pipette}
    # The large volumes keep the large pipette (whole columns, one trip).
    diluent = [a for a in result.lowered.actions
               if type(a).__name__ == "Dispense" and a.step == 0]
    assert diluent and all("50" not in a.pipette and "p20" not in a.pipette
                           for a in diluent)


def test_the_flex_keeps_the_1000_ul_pair_where_every_volume_is_accurate_on_it():
    result = build_export(_protocol(50), _layout(), "opentrons-flex")
    assert result.plan.pipettes.label.startswith("Flex 1000 uL pair")
    assert "flex_1channel_50" not in result.script


def test_the_floor_choice_is_said_in_the_plan():
    plan = build_export(_protocol(8), _layout(), "opentrons-flex").plan
    assert any("8 µL is at the floor of the flex_1channel_1000" in w for w in plan.warnings)
