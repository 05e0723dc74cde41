"""The layout's standards and samples stand in a sample rack, in the order a person loads them.

A trough loses millilitres of dead volume, a tube or source-plate well tens of µL: the
reference robot's platform file has a 96 deep-well source plate after its reservoir grid,
and the robot exports (whose compiler view does not know tubes) move such liquids into
their backends' tube racks.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.compile import compile_protocol
from plateflow.compile.reservoirs import loading_order
from plateflow.export.plan import prepare
from plateflow.export.report import load_lines
from plateflow.loop.outputs import bom_text
from plateflow.model.commands import Aspirate, ReservoirPosition
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import DispenseStep, ReservoirAssignment, StructuredProtocol, WashStep
from plateflow.simulate import simulate


def kit_layout() -> PlateLayout:
    """Six standards and a blank in duplicate (columns 1-2), three samples (columns 3-4);
    the samples come first in plate order on row A, so loading order is not plate order."""
    wells = []
    for level, row in enumerate("ABCDEF", start=1):
        for column in (1, 2):
            wells.append(WellAssignment(well=f"{row}{column}", role=WellRole.CALIBRANT,
                                        level=level, concentration=1000 / 2 ** (level - 1)))
    wells += [WellAssignment(well=f"G{c}", role=WellRole.BLANK) for c in (1, 2)]
    for row, sample in zip("ABC", ("S1", "S2", "S3"), strict=True):
        wells += [WellAssignment(well=f"{row}{c}", role=WellRole.SAMPLE, sample=sample)
                  for c in (3, 4)]
    return PlateLayout(wells=wells)


def elisa(sample_ul: float = 100) -> StructuredProtocol:
    return StructuredProtocol(instrument=[
        WashStep(reagent="wash buffer", repeats=2, volume_ul=300),
        DispenseStep(reagent="standards and samples", volume_ul=sample_ul, from_layout=True,
                     target="sample_like"),
        DispenseStep(reagent="conjugate", volume_ul=100)])


def rack_draws(sequence, platform) -> list[tuple[int, int]]:
    """(position, head channels) of every aspirate from a sample-rack well."""
    channels, draws = 1, []
    for command in sequence.commands:
        if command.op == "SELECT_4_CHANNEL":
            channels = 4
        elif command.op == "SELECT_1_CHANNEL":
            channels = 1
        elif isinstance(command, Aspirate) and isinstance(command.source, ReservoirPosition) \
                and platform.reservoir.is_sample_well(command.source.position):
            draws.append((command.source.position, channels))
    return draws


def test_standards_and_samples_go_to_the_source_plate_highest_standard_first(bioforge):
    layout = kit_layout()
    sequence = compile_protocol(elisa(), layout, bioforge)
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection
    # Reagents in troughs (the wash at 1), the layout's liquids in the source plate from 16.
    assert sequence.reservoirs == {
        1: "wash buffer", 2: "conjugate",
        16: "calibrant 1", 17: "calibrant 2", 18: "calibrant 3", 19: "calibrant 4",
        20: "calibrant 5", 21: "calibrant 6", 22: "blank",
        23: "sample S1", 24: "sample S2", 25: "sample S3"}
    loads = {load.position: load for load in result.bill_of_materials.reservoirs}
    assert (loads[16].dead_volume_ul, loads[16].load_ul, loads[16].place) == (
        20, 220, "source plate A1")
    assert loads[23].place == "source plate A8"
    assert (loads[2].dead_volume_ul, loads[2].place) == (2000, "trough 2")
    assert {channels for _, channels in rack_draws(sequence, bioforge)} == {1}


def test_the_bill_of_materials_says_where_and_names_each_standards_concentration(bioforge):
    layout = kit_layout()
    sequence = compile_protocol(elisa(), layout, bioforge)
    text = bom_text(simulate(sequence, bioforge), "abc", layout)
    lines = text.splitlines()
    header = next(line for line in lines if line.startswith("Position"))
    assert header.split()[:3] == ["Position", "Where", "Liquid"]
    row = next(line for line in lines if "calibrant 2" in line)
    assert row.split()[:7] == ["17", "source", "plate", "A2", "calibrant", "2",
                               "(concentration"]
    assert "500)" in row
    # Every volume column lines up under its heading, whatever the liquid's name length.
    column = header.index("Load (µL)") + len("Load (µL)")
    assert all(line[:column].rstrip()[-1].isdigit() for line in lines
               if line[:8].strip().isdigit())
    # Without a layout, or for a name that carries its value, nothing is added.
    assert "concentration" not in bom_text(simulate(sequence, bioforge))


def test_a_liquid_larger_than_a_source_well_keeps_a_trough(bioforge):
    # 250 µL into 8 wells is 2000 µL, more than a 2 mL deep well holds with its dead volume.
    wells = [WellAssignment(well=f"A{c}", role=WellRole.SAMPLE, sample="pool") for c in range(1, 9)]
    wells.append(WellAssignment(well="B1", role=WellRole.SAMPLE, sample="small"))
    layout = PlateLayout(wells=wells)
    protocol = StructuredProtocol(instrument=[DispenseStep(
        reagent="sample", volume_ul=250, from_layout=True, target="sample_like")])
    sequence = compile_protocol(protocol, layout, bioforge)
    assert simulate(sequence, bioforge).ok
    where = {liquid: position for position, liquid in sequence.reservoirs.items()}
    assert not bioforge.reservoir.is_sample_well(where["sample pool"])
    assert bioforge.reservoir.is_sample_well(where["sample small"])


def test_a_liquid_the_four_channel_head_draws_keeps_a_trough(bioforge):
    # B1-B4 line up for the reference robot's 4-channel head (it spans a row).
    wells = [WellAssignment(well=f"B{c}", role=WellRole.SAMPLE, sample="row") for c in range(1, 5)]
    wells.append(WellAssignment(well="D1", role=WellRole.SAMPLE, sample="alone"))
    sequence = compile_protocol(StructuredProtocol(instrument=[DispenseStep(
        reagent="sample", volume_ul=50, from_layout=True)]), PlateLayout(wells=wells), bioforge)
    where = {liquid: position for position, liquid in sequence.reservoirs.items()}
    assert not bioforge.reservoir.is_sample_well(where["sample row"])
    assert bioforge.reservoir.is_sample_well(where["sample alone"])


def test_a_liquid_the_text_maps_to_a_source_well_is_drawn_one_tip_at_a_time(bioforge):
    # The reagent fills whole rows, which the 4-channel head would take; in one well it can't.
    protocol = StructuredProtocol(
        instrument=[DispenseStep(reagent="detergent", volume_ul=20)],
        reservoirs=[ReservoirAssignment(reservoir=30, reagent="detergent")])
    layout = PlateLayout(wells=[WellAssignment(well=f"A{c}", role=WellRole.SAMPLE, sample="s")
                                for c in range(1, 9)])
    sequence = compile_protocol(protocol, layout, bioforge)
    assert simulate(sequence, bioforge).ok
    draws = rack_draws(sequence, bioforge)
    assert len(draws) == 8 and {channels for _, channels in draws} == {1}


def test_reagents_take_troughs_and_overflow_into_the_rack_only_when_the_troughs_are_full(
        bioforge):
    reagents = [DispenseStep(reagent=f"reagent {i}", volume_ul=10) for i in range(17)]
    layout = PlateLayout(wells=[WellAssignment(well="A1", role=WellRole.SAMPLE, sample="s")])
    sequence = compile_protocol(StructuredProtocol(instrument=reagents), layout, bioforge)
    assert simulate(sequence, bioforge).ok
    positions = sorted(sequence.reservoirs)
    assert positions == [*range(1, 16), 16, 17]  # 15 troughs (no wash here), then the rack


@st.composite
def layouts(draw) -> PlateLayout:
    wells = PlateFormat(size=96).wells()
    chosen = draw(st.lists(st.sampled_from(wells), min_size=1, max_size=30, unique=True))
    items = []
    for well in chosen:
        role = draw(st.sampled_from([WellRole.CALIBRANT, WellRole.SAMPLE, WellRole.BLANK,
                                     WellRole.CONTROL]))
        if role is WellRole.CALIBRANT:
            level = draw(st.integers(1, 8))
            items.append(WellAssignment(well=well, role=role, level=level,
                                        concentration=1000 / 2 ** level))
        else:
            items.append(WellAssignment(well=well, role=role,
                                        sample=draw(st.sampled_from(["S1", "S2", "S3", "S4"]))))
    return PlateLayout(wells=items)


@settings(max_examples=60, deadline=None)
@given(layout=layouts(), volume=st.sampled_from([10, 50, 100, 200]))
def test_the_rack_holds_layout_liquids_in_loading_order_and_only_single_tips_reach_it(
        layout, volume):
    bioforge = load_platform("bioforge")
    sequence = compile_protocol(elisa(volume), layout, bioforge, samples="robot")
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection  # no tube drawn past what it holds
    grid = bioforge.reservoir
    assert {channels for _, channels in rack_draws(sequence, bioforge)} <= {1}
    in_rack = [sequence.reservoirs[p] for p in sorted(sequence.reservoirs)
               if grid.is_sample_well(p)]
    order = loading_order(layout)
    assert in_rack == [name for name in order if name in in_rack]
    assert all(name in order for name in in_rack)  # reagents stay in the 14 free troughs


def test_a_full_plate_runs_from_the_source_plate_with_nothing_by_hand(bioforge):
    """8 standards and 40 samples in duplicate: 48 liquids, more than the 15 troughs."""
    wells = PlateFormat(size=96).wells()
    items = [WellAssignment(well=wells[i], role=WellRole.CALIBRANT, level=i // 2 + 1,
                            concentration=2000 / 2 ** (i // 2)) for i in range(16)]
    items += [WellAssignment(well=wells[i], role=WellRole.SAMPLE, sample=f"S{(i - 16) // 2 + 1}")
              for i in range(16, 96)]
    layout = PlateLayout(wells=items)
    sequence = compile_protocol(elisa(), layout, bioforge)
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection
    assert not any(c.op == "PAUSE" for c in sequence.commands)  # nobody pipettes
    assert [sequence.reservoirs[p] for p in range(16, 16 + 48)] == loading_order(layout)
    assert sequence.reservoirs[16] == "calibrant 1" and sequence.reservoirs[63] == "sample S40"


def test_the_ot2_tube_racks_hold_the_standards_first_then_the_samples():
    plan = prepare(elisa(), kit_layout(), "opentrons-ot2")
    backend = plan.platform.backend
    tubes = [(position, liquid) for position, liquid in sorted(plan.sequence.reservoirs.items())
             if not backend.labware[backend.position(position)[0]].multichannel]
    assert [liquid for _, liquid in tubes] == loading_order(kit_layout())
    assert tubes[0][0] == 14  # tube rack A, A1: the first tube position
    # The script header's loading list names each standard with its concentration.
    lines = load_lines(plan, {})
    first = next(line for line in lines if "calibrant 1" in line)
    assert first.startswith("tube rack A A1: ") and "calibrant 1 (concentration 1000)" in first
    assert any("sample S1 (position" in line for line in lines)
