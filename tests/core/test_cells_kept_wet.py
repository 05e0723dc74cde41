"""Cells never stand dry: a removal over cells and the addition after it alternate.

Protocols of our own in three wordings (an MTT step, a medium change, a resazurin
step); a compound per plate map; a wash in between (not interleaved); a plate without
cells (not interleaved).  The longest empty-well time is the simulator's own figure.
"""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.compile import compile_protocol
from plateflow.export.plan import prepare
from plateflow.model.commands import PlateWells, ReservoirPosition
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole, default_layout
from plateflow.model.plate_start import PlateStart
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.parse import parse_protocol
from plateflow.simulate import simulate
from plateflow.validate.order import check_command_order

MTT = """Cell viability (MTT)

HeLa cells were seeded the day before, 10,000 cells in 100 µL of growth medium per well.

1. Remove the growth medium from all wells.
2. Add 100 µL of MTT working solution (0.5 mg/mL in medium) to each well.
3. Incubate for 3 h at 37 °C.
4. Read absorbance at 570 nm.
"""

CHANGE = """Medium change

Cells were seeded the previous day in 150 µL of DMEM per well.

1. Carefully remove the culture medium from the cells.
2. Dispense 150 µL of fresh medium into every well.
3. Incubate 1 h at 37 °C.
"""

RESAZURIN = """Resazurin, full plate

The plate holds cells seeded the day before in 100 µL medium per well.

1. Aspirate the medium from each well.
2. Add 120 µL of resazurin working solution to all wells.
3. Incubate 2 h at 37 °C.
4. Read fluorescence, excitation 560 nm, emission 590 nm.
"""

TEXTS = {"mtt": MTT, "change": CHANGE, "resazurin": RESAZURIN}


def _plate_events(sequence) -> list[tuple[str, tuple[str, ...]]]:
    """("out"/"in", wells) for every aspirate from and dispense into the plate, in order."""
    events = []
    for command in sequence.commands:
        if command.op == "ASPIRATE" and isinstance(command.source, PlateWells):
            events.append(("out", tuple(command.source.wells)))
        elif command.op == "DISPENSE" and isinstance(command.dest, PlateWells):
            events.append(("in", tuple(command.dest.wells)))
    return events


@pytest.mark.parametrize("name", sorted(TEXTS))
def test_full_plate_on_the_ot2_stands_empty_under_a_minute(name):
    protocol = parse_protocol(TEXTS[name])
    plan = prepare(protocol, default_layout(), "opentrons-ot2")
    assert plan.simulation.ok
    # Removing all 96 wells first left the first column empty for minutes.
    assert 0 < plan.simulation.longest_empty_s <= 60
    assert not plan.simulation.warnings


@pytest.mark.parametrize("name", sorted(TEXTS))
def test_reference_robot_keeps_the_wells_wet_too(name):
    platform = load_platform("bioforge")
    sequence = compile_protocol(parse_protocol(TEXTS[name]), default_layout(), platform)
    result = simulate(sequence, platform)
    assert result.ok and not result.warnings
    assert result.longest_empty_s <= 60
    assert check_command_order(sequence, platform) == []


@pytest.mark.parametrize("name", sorted(TEXTS))
def test_each_column_is_filled_before_the_next_is_emptied(name):
    plan = prepare(parse_protocol(TEXTS[name]), default_layout(), "opentrons-ot2")
    events = _plate_events(plan.sequence)
    emptied: set[str] = set()
    for kind, wells in events:
        if kind == "out":
            # no other well may stand empty while these are emptied
            assert emptied <= set(wells), f"{sorted(emptied)} still empty before {wells}"
            emptied |= set(wells)
        else:
            emptied -= set(wells)
    assert not emptied
    columns = [wells for kind, wells in events if kind == "out"]
    assert len(columns) == 12 and all(len(w) == 8 for w in columns)  # 8-channel, by column


def test_the_assumption_line_says_why_even_where_the_text_empties_all_wells_first():
    sequence = compile_protocol(parse_protocol(MTT), default_layout(),
                                load_platform("opentrons-ot2"))
    notes = [a.message for a in sequence.assumptions if a.source == "cells kept wet"]
    assert len(notes) == 1
    assert "column by column" in notes[0] and "instead of emptying every well" in notes[0]
    assert "must not dry" in notes[0]


def _tips_and_places(sequence):
    """tip index -> the places it aspirated from ("plate" or a reservoir position)."""
    held: list[int] = []
    places: dict[int, set] = {}
    for command in sequence.commands:
        if command.op == "INSTALL":
            held = list(command.tips)
        elif command.op == "ASPIRATE":
            where = (command.source.position if isinstance(command.source, ReservoirPosition)
                     else "plate")
            for tip in held:
                places.setdefault(tip, set()).add(where)
    return places


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "bioforge"])
def test_emptying_tips_never_draw_from_a_source(platform_id):
    platform = load_platform(platform_id)
    sequence = compile_protocol(parse_protocol(MTT), default_layout(), platform)
    for tip, places in _tips_and_places(sequence).items():
        assert places == {"plate"} or "plate" not in places, (tip, places)


def _compound_plate() -> tuple[StructuredProtocol, PlateLayout]:
    """Columns 2-11 of rows B-G hold cells; each column takes its own compound."""
    wells = [WellAssignment(well=f"{row}{column}", role=WellRole.SAMPLE,
                            sample=f"compound {column - 1}")
             for column in range(2, 12) for row in "BCDEFG"]
    layout = PlateLayout(wells=wells, name="compounds")
    protocol = StructuredProtocol.model_validate({
        "plate_start": [{"liquid": "medium", "volume_ul": 100, "on": "cells",
                         "how": "seeded", "target": "all"}],
        "instrument": [
            {"op": "remove"},
            {"op": "dispense", "reagent": "compound", "from_layout": True, "volume_ul": 100},
            {"op": "incubate", "duration_s": 3600, "temperature_c": 37}]})
    return protocol, layout


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex", "bioforge"])
def test_compounds_per_plate_map_keep_their_own_liquids_and_tips(platform_id):
    protocol, layout = _compound_plate()
    if platform_id == "bioforge":
        platform = load_platform(platform_id)
        sequence = compile_protocol(protocol, layout, platform)
        result = simulate(sequence, platform)
    else:
        plan = prepare(protocol, layout, platform_id)
        sequence, result = plan.sequence, plan.simulation
    assert result.ok and not result.warnings
    assert result.longest_empty_s <= 60
    for name, ledger in result.wells.items():
        added = {e.liquid for e in ledger.entries if e.kind == "add" and e.index >= 0}
        assert added == {layout.get(name).liquid()}, (name, added)
    sources = [p for p in _tips_and_places(sequence).values() if "plate" not in p]
    assert sources and all(len(p) == 1 for p in sources)  # one compound per tip
    # a tip set per compound, not one per well: 1-4 tips on the reference robot, the 6
    # tips of a partial column on the Flex and the OT-2 (whose 8-channel takes the 6 wells)
    assert len(sources) <= 10 * (4 if platform_id == "bioforge" else 6)


def test_a_wash_in_between_is_not_interleaved():
    protocol = StructuredProtocol.model_validate({
        "plate_start": [{"liquid": "medium", "volume_ul": 100, "on": "cells",
                         "how": "seeded", "target": "all"}],
        "instrument": [{"op": "remove"},
                       {"op": "wash", "repeats": 1, "volume_ul": 200, "reagent": "PBS"},
                       {"op": "dispense", "reagent": "MTT solution", "volume_ul": 100}]})
    sequence = compile_protocol(protocol, default_layout(), load_platform("opentrons-ot2"))
    steps = [c.step for c in sequence.commands if c.step is not None]
    assert steps == sorted(steps)  # the removal ends before the wash starts
    assert not any(a.source == "cells kept wet" for a in sequence.assumptions)


def test_a_plate_without_cells_keeps_the_text_order():
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "buffer", "volume_ul": 100},
        {"op": "remove"},
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100}]})
    sequence = compile_protocol(protocol, default_layout(), load_platform("opentrons-ot2"))
    steps = [c.step for c in sequence.commands if c.step is not None]
    assert steps == sorted(steps)


def test_a_partial_removal_leaves_the_cells_covered_and_keeps_the_order():
    protocol = StructuredProtocol.model_validate({
        "plate_start": [{"liquid": "medium", "volume_ul": 150, "on": "cells",
                         "how": "seeded", "target": "all"}],
        "instrument": [{"op": "remove", "volume_ul": 50},
                       {"op": "dispense", "reagent": "medium", "volume_ul": 50}]})
    sequence = compile_protocol(protocol, default_layout(), load_platform("opentrons-ot2"))
    steps = [c.step for c in sequence.commands if c.step is not None]
    assert steps == sorted(steps)


def test_a_layout_start_with_cells_counts_as_cells():
    wells = [WellAssignment(well=f"{row}{column}", role=WellRole.SAMPLE, sample="s",
                            start="medium over cells", start_volume_ul=100)
             for row in "ABCDEFGH" for column in (1, 2, 3)]
    layout = PlateLayout(wells=wells, name="three columns")
    protocol = StructuredProtocol.model_validate({"instrument": [
        {"op": "remove"}, {"op": "dispense", "reagent": "medium", "volume_ul": 100}]})
    plan = prepare(protocol, layout, "opentrons-ot2")
    assert plan.simulation.ok
    assert any(a.source == "cells kept wet" for a in plan.sequence.assumptions)
    assert plan.simulation.longest_empty_s <= 60


def test_a_plate_start_without_cells_is_not_interleaved():
    start = PlateStart(liquid="storage buffer", volume_ul=100, target="all", how="by hand")
    protocol = StructuredProtocol(plate_start=[start], instrument=[
        {"op": "remove"}, {"op": "dispense", "reagent": "blocking buffer", "volume_ul": 100}])
    sequence = compile_protocol(protocol, default_layout(), load_platform("opentrons-ot2"))
    assert not any(a.source == "cells kept wet" for a in sequence.assumptions)


def test_an_addition_that_mixes_takes_fresh_tips_per_column():
    protocol = StructuredProtocol.model_validate({
        "plate_start": [{"liquid": "medium", "volume_ul": 100, "on": "cells",
                         "how": "seeded", "target": "all"}],
        "instrument": [{"op": "remove"},
                       {"op": "dispense", "reagent": "DMSO", "volume_ul": 100,
                        "mix_cycles": 3}]})
    plan = prepare(protocol, default_layout(), "opentrons-ot2")
    assert plan.simulation.ok and not plan.simulation.warnings  # no mixed tip goes back
    assert plan.simulation.longest_empty_s <= 60
    places = _tips_and_places(plan.sequence)
    fill = [tip for tip, where in places.items() if "plate" not in where]
    assert len(fill) == 12 * 8  # a mixing tip never draws twice


def test_a_reagent_kept_dark_is_loaded_before_the_pair():
    text = ("Viability\n\nCells were seeded the day before in 100 µL medium per well.\n\n"
            "1. Remove the medium from all wells.\n"
            "2. Add 100 µL of resazurin solution, protected from light, to each well.\n"
            "3. Incubate 2 h at 37 °C.\n")
    plan = prepare(parse_protocol(text), default_layout(), "opentrons-ot2")
    commands = plan.sequence.commands
    first_pause = next(i for i, c in enumerate(commands) if c.op == "PAUSE")
    first_removal = next(i for i, c in enumerate(commands) if c.op == "ASPIRATE")
    assert first_pause < first_removal and "resazurin" in commands[first_pause].message
    late = [a.message for a in plan.sequence.assumptions if a.parameter == "late_load"]
    assert late and "alternate" in late[0] and "wash" not in late[0]


_WELLS = [f"{row}{column}" for row in "ABCDEFGH" for column in range(1, 13)]


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(cells=st.sets(st.sampled_from(_WELLS), min_size=1, max_size=40),
       data=st.data(),
       volume=st.sampled_from([20.0, 50.0, 150.0]),
       platform_id=st.sampled_from(["opentrons-ot2", "bioforge"]))
def test_any_cell_wells_stand_wet_and_end_with_the_addition(cells, data, volume,
                                                            platform_id):
    ordered = sorted(cells, key=_WELLS.index)
    removed = data.draw(st.lists(st.sampled_from(ordered), min_size=1, unique=True))
    added = data.draw(st.lists(st.sampled_from(_WELLS), min_size=0, max_size=8, unique=True))
    targets = sorted(set(added) | set(removed[: data.draw(st.integers(1, len(removed)))]),
                     key=_WELLS.index)
    protocol = StructuredProtocol.model_validate({
        "plate_start": [{"liquid": "medium", "volume_ul": 100, "on": "cells",
                         "how": "seeded", "target": ordered}],
        "instrument": [{"op": "remove", "target": removed},
                       {"op": "dispense", "reagent": "reagent", "volume_ul": volume,
                        "target": targets}]})
    platform = load_platform(platform_id)
    sequence = compile_protocol(protocol, default_layout(), platform)
    result = simulate(sequence, platform)
    assert result.ok and not result.warnings, result.rejection
    assert check_command_order(sequence, platform, protocol) == []
    for well in _WELLS:
        ledger = result.wells.get(well)
        final = ledger.final_volume_ul if ledger else 0.0
        expected = (0.0 if well in removed else 100.0 if well in cells else 0.0) + (
            volume if well in targets else 0.0)
        assert final == pytest.approx(expected), well
    # a well emptied and filled again waits at most one chunk's work
    assert result.longest_empty_s <= 90
