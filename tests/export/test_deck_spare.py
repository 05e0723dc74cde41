"""A full plate on the OT-2 and the Flex: standards and samples past the 47 tubes of racks A
and B go to spare tube racks or source plates in the slots the run leaves free, never to a
15 mL reservoir channel; the BOM, the script header and the stored plan agree."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from plateflow.compile.home import plate_home
from plateflow.export import build_export
from plateflow.export.deck_spare import choose, free_spare_slots
from plateflow.export.plan import load_export_platform
from plateflow.export.report import load_lines
from plateflow.loop.outputs import bom_text
from plateflow.model.backend import SpareSource
from plateflow.model.commands import CommandSequence, SelectChannels, ShakeOn, TempPlateOn
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol
from tests.export.full_plate import full_plate_layout


def _elisa(sample_ul: float = 100, incubate: dict | None = None, reagent_ul: float = 100,
           wash_ul: float = 300) -> StructuredProtocol:
    first = {"op": "incubate", "duration_s": 3600, **(incubate or {})}
    wash = {"op": "wash", "repeats": 3, "volume_ul": wash_ul}
    return StructuredProtocol.model_validate({"kit_title": "full plate", "instrument": [
        {"op": "dispense", "reagent": "assay diluent", "volume_ul": reagent_ul / 2},
        {"op": "dispense", "reagent": "standard or sample", "from_layout": True,
         "volume_ul": sample_ul},
        first, wash,
        {"op": "dispense", "reagent": "conjugate", "volume_ul": reagent_ul},
        {"op": "incubate", "duration_s": 3600}, wash,
        {"op": "dispense", "reagent": "substrate", "volume_ul": reagent_ul},
        {"op": "incubate", "duration_s": 900},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": reagent_ul / 2}]})


def _with_concentrations(layout: PlateLayout) -> PlateLayout:
    """The full plate with calibrant concentrations (level 1 highest, level 8 the zero)."""
    wells = []
    for item in layout.wells:
        if item.role is WellRole.CALIBRANT:
            item = item.model_copy(update={"concentration": 2000 / 2 ** (item.level - 1)
                                           if item.level < 8 else 0.0})
        wells.append(item)
    return layout.model_copy(update={"wells": wells})


def _layout_384(samples: int) -> PlateLayout:
    rows = "ABCDEFGHIJKLMNOP"
    wells = [f"{r}{c}" for c in range(1, 25) for r in rows]
    items = [WellAssignment(well=wells[2 * level + rep], role=WellRole.CALIBRANT,
                            level=level + 1) for level in range(8) for rep in (0, 1)]
    items += [WellAssignment(well=wells[16 + 2 * n + rep], role=WellRole.SAMPLE,
                             sample=f"U{n + 1:03d}") for n in range(samples) for rep in (0, 1)]
    return PlateLayout.model_validate({"plate": {"size": 384}, "wells": [
        i.model_dump() for i in items], "name": "384 many samples"})


def _layout_positions(result, layout: PlateLayout) -> dict[str, int]:
    liquids = {item.liquid() for item in layout.wells if item.role is not WellRole.EMPTY}
    return {liquid: n for n, liquid in result.plan.sequence.reservoirs.items()
            if liquid in liquids}


def _assert_in_tubes_and_listed(result, layout: PlateLayout) -> None:
    backend = result.plan.backend
    positions = _layout_positions(result, layout)
    assert len(positions) == len({i.liquid() for i in layout.wells})
    for liquid, n in positions.items():  # no standard or sample in a 15 mL channel
        labware = backend.labware[backend.position(n)[0]]
        assert not labware.multichannel, (liquid, n, labware.label)
    # The header's load lines, the BOM's places and the digest are one and the same plan.
    for line in load_lines(result.plan, result.levels):
        assert line in result.script
    bom = bom_text(result.plan.simulation, result.plan.sequence.digest(), layout)
    for load in result.plan.simulation.bill_of_materials.reservoirs:
        labware, well = backend.position(load.position)
        assert load.place == f"{backend.labware[labware].label} {well}"
        assert f"(position {load.position})" in result.script
    assert result.plan.sequence.digest() in result.script
    assert f"Plan digest: {result.plan.sequence.digest()}" in bom


@pytest.mark.parametrize(("platform", "slot"), [("opentrons-ot2", "7"),
                                                ("opentrons-flex", "D1")])
def test_a_full_plate_puts_every_standard_and_sample_in_a_tube(platform, slot):
    layout = _with_concentrations(full_plate_layout())  # 8 levels + 40 samples: 48 tubes
    result = build_export(_elisa(), layout, platform)
    assert result.plan.sequence.spare_labware == [f"tubes@{slot}"]
    assert (f"load_labware('opentrons_24_tuberack_nest_1.5ml_snapcap', '{slot}', "
            "label='tube rack C')") in result.script
    _assert_in_tubes_and_listed(result, layout)
    # Loading order: calibrants from the highest concentration down, then the samples.
    positions = _layout_positions(result, layout)
    calibrants = [positions[f"calibrant {level}"] for level in range(1, 9)]
    assert calibrants == sorted(calibrants)
    assert max(calibrants) < min(n for liquid, n in positions.items()
                                 if not liquid.startswith("calibrant"))


def test_a_stored_full_plate_plan_is_lowered_onto_the_deck_it_was_made_for():
    layout = full_plate_layout()
    first = build_export(_elisa(), layout, "opentrons-ot2")
    again = build_export(first.plan.protocol, layout, "opentrons-ot2",
                         sequence=first.plan.sequence)
    assert again.plan.sequence.digest() == first.plan.sequence.digest()
    # The same deck, loads and commands (the header's plan notes are the planner's only).
    assert load_lines(again.plan, again.levels) == load_lines(first.plan, first.levels)
    assert again.script.split('"""', 2)[2] == first.script.split('"""', 2)[2]
    assert "tube rack C" in again.script


def test_a_plate_a_module_uses_keeps_its_slot():
    """A 37 °C incubation needs the OT-2's Temperature Module in 7: the rack goes elsewhere."""
    result = build_export(_elisa(incubate={"temperature_c": 37}), full_plate_layout(),
                          "opentrons-ot2")
    spares = result.plan.sequence.spare_labware
    assert spares and all(not s.endswith("@7") for s in spares)
    assert "load_module('temperature module gen2', '7')" in result.script
    _assert_in_tubes_and_listed(result, full_plate_layout())


def test_a_384_well_plate_with_many_samples_takes_a_source_plate():
    layout = _layout_384(100)  # 108 liquids: 61 past racks A and B
    protocol = _elisa(sample_ul=10, reagent_ul=40, wash_ul=80)
    result = build_export(protocol, layout, "opentrons-ot2")
    assert any(s.startswith("source_plate@") for s in result.plan.sequence.spare_labware)
    assert "nest_96_wellplate_2ml_deep" in result.script
    _assert_in_tubes_and_listed(result, layout)
    # The source plate fills column by column: A1, B1, ... as a hand 8-channel loads it.
    backend = result.plan.backend
    plate = sorted(n for n in _layout_positions(result, layout).values()
                   if backend.position(n)[0].startswith("source_plate"))
    assert [backend.position(n)[1] for n in plate[:3]] == ["A1", "B1", "C1"]


TUBES = SpareSource(load_name="rack", label="tube rack", rows=4, columns=6,
                    well_capacity_ul=1500, dead_volume_ul=50)
PLATE = SpareSource(load_name="plate", label="source plate", rows=8, columns=12, by="column",
                    well_capacity_ul=2000, dead_volume_ul=30)


@given(shortage=st.integers(0, 400), slots=st.integers(0, 4))
def test_spare_sources_are_tubes_while_they_fit_and_never_more_than_the_free_slots(
        shortage, slots):
    names = [str(n) for n in range(slots)]
    chosen = choose(shortage, names, {"tubes": TUBES, "source_plate": PLATE})
    assert len(chosen) <= slots
    assert [c.split("@")[1] for c in chosen] == names[:len(chosen)]
    wells = sum(24 if c.startswith("tubes") else 96 for c in chosen)
    if shortage <= 96 * slots:
        assert wells >= shortage  # room for every liquid when the deck has it
    if shortage <= 24 * slots:
        assert all(c.startswith("tubes") for c in chosen)
    if shortage <= 0:
        assert chosen == []


@pytest.mark.parametrize(("commands", "free"), [
    ([], ["7", "11"]),                                   # the plate in 5, nothing else used
    ([TempPlateOn(temperature_c=37)], ["11"]),           # the Temperature Module in 7
    ([SelectChannels(channels=4)], ["7"]),               # idle nozzles over 11
    ([TempPlateOn(temperature_c=37), SelectChannels(channels=3)], []),
])
def test_a_spare_slot_is_one_the_run_leaves_free(commands, free):
    platform = load_export_platform("opentrons-ot2")
    sequence = CommandSequence(platform=platform.id, commands=commands)
    assert free_spare_slots(sequence, platform) == free


def test_the_plate_living_on_the_shaker_frees_its_own_slot():
    platform = plate_home(_elisa(incubate={"shake_rpm": 500}), load_export_platform(
        "opentrons-ot2"))
    sequence = CommandSequence(platform=platform.id, commands=[ShakeOn(speed_rpm=500)])
    assert free_spare_slots(sequence, platform) == ["7", "11", "5"]
