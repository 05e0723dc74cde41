"""The compiler's rules, one behaviour at a time, and its refusals with the step named."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol, format_listing
from plateflow.compile.grouping import group_wells, plan_blocks
from plateflow.errors import CompileError
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    LidStep,
    ReadStep,
    RemoveStep,
    ReservoirAssignment,
    ShakeStep,
    StructuredProtocol,
    TransferStep,
    WashStep,
)
from plateflow.model.quantities import Range, room_temperature
from plateflow.simulate import simulate


def layout_of(*wells: str, role=WellRole.SAMPLE, size=96, sample=None) -> PlateLayout:
    return PlateLayout(plate=PlateFormat(size=size), wells=[
        WellAssignment(well=w, role=role, sample=sample) for w in wells])


def compiled(steps, layout, platform, **kwargs):
    protocol = StructuredProtocol(instrument=steps, **kwargs.pop("protocol", {}))
    sequence = compile_protocol(protocol, layout, platform, **kwargs)
    result = simulate(sequence, platform)
    assert result.ok, result.rejection
    return sequence, result


def ops(sequence, op):
    return [c for c in sequence.commands if c.op == op]


# --- tier 1: grouping -------------------------------------------------------------------

def test_groups_of_four_in_a_row_then_single_wells():
    assert group_wells(["A1", "A2", "A3", "A4", "A5", "A6", "B1"], 4) == [
        ["A1", "A2", "A3", "A4"], ["A5"], ["A6"], ["B1"]]


def test_grouping_ignores_input_order_and_duplicates():
    assert group_wells(["a4", "A3", "A02", "A1", "A1"], 4) == [["A1", "A2", "A3", "A4"]]


def test_a_gap_breaks_a_run():
    assert group_wells(["A1", "A2", "A3", "A5", "A6", "A7", "A8"], 4) == [
        ["A5", "A6", "A7", "A8"], ["A1"], ["A2"], ["A3"]]


def test_an_eight_channel_head_groups_columns():
    wells = [f"{r}{c}" for r in "ABCDEFGH" for c in (1, 2)] + ["A3"]
    groups = group_wells(wells, 8, axis="column")
    assert groups[:2] == [[f"{r}1" for r in "ABCDEFGH"], [f"{r}2" for r in "ABCDEFGH"]]
    assert groups[2:] == [["A3"]]


def test_stride_two_groups_every_second_well():
    plate = PlateFormat(size=384)
    wells = [f"A{c}" for c in range(1, 9)]
    assert group_wells(wells, 4, plate=plate, stride=2) == [
        ["A1", "A3", "A5", "A7"], ["A2", "A4", "A6", "A8"]]


def test_head_width_comes_from_the_platform(bioforge):
    flex = load_platform("opentrons-flex")
    column = [f"{r}1" for r in "ABCDEFGH"]
    ((head, groups),) = plan_blocks(column, flex, PlateFormat())
    assert head.channels == 8 and groups == [column]
    blocks = plan_blocks(column, bioforge, PlateFormat())
    assert [(h.channels, len(g)) for h, g in blocks] == [(1, 8)]


# --- tier 2: liquid handling ------------------------------------------------------------

def test_a_volume_above_the_tip_is_split_into_equal_trips(bioforge):
    sequence, result = compiled([DispenseStep(reagent="buffer", volume_ul=350)],
                                layout_of("A1"), bioforge)
    assert [c.volume_ul for c in ops(sequence, "DISPENSE")] == [175.0, 175.0]
    assert result.wells["A1"].final_volume_ul == 350


def test_ranges_resolve_to_one_number(bioforge):
    sequence, result = compiled(
        [DispenseStep(reagent="buffer", volume_ul=Range(min=90, max=110, nominal=100))],
        layout_of("A1"), bioforge)
    assert result.wells["A1"].final_volume_ul == 100


def test_remove_aspirates_what_the_wells_hold(bioforge):
    steps = [DispenseStep(reagent="a", volume_ul=120), DispenseStep(reagent="b", volume_ul=30),
             RemoveStep()]
    sequence, result = compiled(steps, layout_of("A1", "A2", "A3", "A4"), bioforge)
    removes = [c for c in sequence.commands if c.rule == "2.2 remove" and c.op == "ASPIRATE"]
    assert [c.volume_ul for c in removes] == [150.0]
    assert result.wells["A1"].final_volume_ul == 0
    assert result.bill_of_materials.solution_waste_ul == 4 * 150


def test_wash_empties_full_wells_first(bioforge):
    steps = [DispenseStep(reagent="a", volume_ul=100), WashStep(repeats=2, volume_ul=300)]
    sequence, result = compiled(steps, layout_of("A1"), bioforge)
    wash = [(c.op, getattr(c, "source", getattr(c, "dest", None)).kind, c.volume_ul)
            for c in sequence.commands if c.rule == "2.3 wash"]
    assert wash[:2] == [("ASPIRATE", "plate", 100.0), ("DISPENSE", "waste", 100.0)]
    assert len(wash) == 2 + 2 * 4
    assert result.wells["A1"].final_volume_ul == 0
    assert result.wells["A1"].added("wash buffer") == 600


def test_transfer_moves_liquid_between_wells_and_mixes(bioforge):
    steps = [DispenseStep(reagent="standard", volume_ul=200),
             TransferStep(volume_ul=100, sources=["A1", "A2", "A3", "A4"],
                          targets=["B1", "B2", "B3", "B4"], mix_cycles=3)]
    layout = layout_of("A1", "A2", "A3", "A4")
    sequence, result = compiled(steps, layout, bioforge)
    moves = [c for c in sequence.commands if c.rule == "2.4 transfer"]
    assert [c.op for c in moves] == ["ASPIRATE", "DISPENSE", "MIX"]
    assert moves[0].source.wells == ["A1", "A2", "A3", "A4"]
    listing = format_listing(StructuredProtocol(instrument=steps), sequence)
    assert "pairs=4, mix=3" in listing and "MIX(plate B1,B2,B3,B4, 100 µL, cycles=3)" in listing
    assert result.wells["B3"].contents == {"standard": 100.0}
    assert result.wells["A3"].final_volume_ul == 100


def test_a_serial_dilution_chain_keeps_its_order(bioforge):
    steps = [DispenseStep(reagent="diluent", volume_ul=100, target=["A2", "A3"]),
             DispenseStep(reagent="standard", volume_ul=200, target=["A1"]),
             TransferStep(volume_ul=100, sources=["A1", "A2"], targets=["A2", "A3"])]
    sequence, result = compiled(steps, layout_of("A1", "A2", "A3"), bioforge)
    moves = [c.source.wells for c in sequence.commands
             if c.rule == "2.4 transfer" and c.op == "ASPIRATE"]
    assert moves == [["A1"], ["A2"]]
    # A2 held 100 diluent + 100 standard; half of that mixture went on to A3.
    assert result.wells["A3"].contents == pytest.approx({"diluent": 150.0, "standard": 50.0})


def test_sample_like_dispense_draws_each_liquid_from_its_own_position(bioforge):
    layout = PlateLayout(wells=[
        WellAssignment(well="A1", role=WellRole.BLANK),
        WellAssignment(well="A2", role=WellRole.CALIBRANT, level=1),
        WellAssignment(well="A3", role=WellRole.CALIBRANT, level=1),
        WellAssignment(well="B1", role=WellRole.SAMPLE, sample="S1"),
        WellAssignment(well="B2", role=WellRole.SAMPLE, sample="S1"),
        WellAssignment(well="B3", role=WellRole.SAMPLE, sample="S1"),
        WellAssignment(well="B4", role=WellRole.SAMPLE, sample="S1"),
    ])
    steps = [DispenseStep(reagent="standard or sample", volume_ul=50, from_layout=True,
                          target="sample_like"),
             DispenseStep(reagent="TMB", volume_ul=100)]
    sequence, result = compiled(steps, layout, bioforge,
                                protocol={"reservoirs": [ReservoirAssignment(reservoir=3,
                                                                             reagent="TMB")]})
    # The mapped reagent keeps its position; layout liquids the 1-channel head takes go
    # to the source plate (positions 16 on) in loading order (calibrants, then blanks, then
    # samples), whatever their plate order.  S1 fills B1-B4 with the 4-channel head, and
    # four tips do not fit one well: it takes a trough (here 1: no wash, so it is free).
    assert sequence.reservoirs == {1: "sample S1", 3: "TMB", 16: "calibrant 1", 17: "blank"}
    assert result.wells["A3"].contents == {"calibrant 1": 50.0, "TMB": 100.0}
    assert result.bill_of_materials.reservoirs[-1].dead_volume_ul == 20  # a source well's
    step0 = [c for c in sequence.commands if c.step == 0]
    # Every liquid has its own tips.
    assert [c.tips for c in step0 if c.op == "INSTALL"] == [[0], [1], [2, 3, 4, 5]]


def test_too_many_layout_liquids_is_a_clear_error(bioforge):
    plate = PlateFormat(size=384)
    wells = plate.wells()[:120]
    layout = PlateLayout(plate=plate, wells=[WellAssignment(well=w, role=WellRole.SAMPLE,
                                                            sample=w) for w in wells])
    protocol = StructuredProtocol(instrument=[
        DispenseStep(reagent="sample", volume_ul=50, from_layout=True)])
    # samples="robot": the default ("auto") hands these to the user instead
    # (tests/core/test_samples_by_hand.py).  15 troughs and 96 source-plate wells.
    with pytest.raises(CompileError, match=r"needs 120 reservoir positions .* has 111: pool") \
            as info:
        compile_protocol(protocol, layout, bioforge, samples="robot")
    assert info.value.step == 0


# --- tier 3: tips -----------------------------------------------------------------------

TWO_STEPS = [DispenseStep(reagent="buffer", volume_ul=50),
             DispenseStep(reagent="buffer", volume_ul=50)]
EIGHT = [f"A{c}" for c in range(1, 9)] + ["B1"]


@pytest.mark.parametrize(("policy", "installs", "tips"), [
    ("per-liquid", 4, 10),   # one per head per step
    ("per-well", 6, 18),     # one per group: 2 groups of 4 + 1 single, twice
    ("reuse", 2, 5),         # clean tips stay on for the second step
])
def test_tip_policies(policy, installs, tips, bioforge):
    sequence, result = compiled(TWO_STEPS, layout_of(*EIGHT), bioforge, tip_policy=policy)
    assert len(ops(sequence, "INSTALL")) == installs
    assert result.bill_of_materials.tips == {"300 µL tip": tips}
    assert len(ops(sequence, "EJECT")) == installs


def test_reuse_takes_fresh_tips_for_another_liquid_or_after_touching_liquid(bioforge):
    steps = [DispenseStep(reagent="a", volume_ul=50), DispenseStep(reagent="b", volume_ul=50),
             DispenseStep(reagent="b", volume_ul=50)]
    sequence, _ = compiled(steps, layout_of("A1"), bioforge, tip_policy="reuse")
    # a: fresh; b: fresh (other liquid); b again: the tips touched filled wells -> fresh.
    assert len(ops(sequence, "INSTALL")) == 3


def test_running_out_of_tips_is_a_compile_error(bioforge):
    layout = layout_of(*PlateFormat().wells())
    steps = [WashStep(repeats=1, volume_ul=100)] * 5
    with pytest.raises(CompileError, match="tips") as info:
        compile_protocol(StructuredProtocol(instrument=steps), layout, bioforge,
                         tip_policy="per-well", wash_policy="seed")
    assert info.value.step == 4  # 96 tips a step, 384 in the racks: the fifth runs out


def test_unknown_tip_policy(bioforge):
    with pytest.raises(CompileError, match="tip policy"):
        compile_protocol(StructuredProtocol(instrument=TWO_STEPS), layout_of("A1"), bioforge,
                         tip_policy="never")


# --- tiers 4 and 5 ----------------------------------------------------------------------

def test_pipetting_after_a_read_takes_the_lid_off_again(bioforge):
    steps = [ReadStep(wavelength_nm=562), DispenseStep(reagent="stop", volume_ul=50)]
    sequence, result = compiled(steps, layout_of("A1"), bioforge)
    step1 = [c.op for c in sequence.commands if c.step == 1]
    assert step1[0] == "CAP_OPEN"
    assert result.wells["A1"].final_volume_ul == 50


def test_lid_steps_and_covered_incubation(bioforge):
    steps = [LidStep(action="on"), LidStep(action="off"),
             IncubateStep(duration_s=600, temperature_c=37, covered=True)]
    sequence, result = compiled(steps, layout_of("A1"), bioforge)
    assert [(c.step, c.op) for c in sequence.commands if c.rule == "4.4 lid"] == [
        (0, "CAP_CLOSE"), (1, "CAP_OPEN"), (2, "CAP_CLOSE")]
    assert result.lid_on


def test_incubate_with_shaking_uses_the_shaker(bioforge):
    steps = [IncubateStep(duration_s=1800, temperature_c=room_temperature(), shake_rpm=500)]
    sequence, _ = compiled(steps, layout_of("A1"), bioforge)
    assert [c.op for c in sequence.commands] == [
        "TRANS", "SHAKE_ON", "WAIT", "SHAKE_OFF", "TRANS"]
    assert sequence.commands[0].dest.slot == "shaker"


def test_incubate_without_temperature_waits_in_place(bioforge):
    sequence, _ = compiled([IncubateStep(duration_s=300)], layout_of("A1"), bioforge)
    assert [(c.op, c.rule) for c in sequence.commands] == [("WAIT", "5.1 incubate")]


def test_shake_step(bioforge):
    sequence, result = compiled([ShakeStep(duration_s=30, speed_rpm=300)], layout_of("A1"),
                                bioforge)
    assert [c.op for c in sequence.commands][1:4] == ["SHAKE_ON", "WAIT", "SHAKE_OFF"]
    assert result.estimated_time_s >= 30


@pytest.mark.parametrize(("step", "words"), [
    (IncubateStep(temperature_c=37), "no incubation duration"),
    (IncubateStep(duration_s=60, temperature_c=120), "120 °C is outside"),
    # Heated shaking on the unheated shaker is no longer refused: it incubates on the
    # heating plate without shaking (tests/core/test_heated_shaking.py). A stated range
    # wholly outside the heating plate is.
    (IncubateStep(duration_s=60, temperature_c=Range(min=0, max=2)), "no value the text"),
    (IncubateStep(duration_s=60, shake_rpm=5000), "5000 rpm is outside"),
    (ShakeStep(speed_rpm=5000), "5000 rpm is outside"),
    (ShakeStep(duration_s=-1), "cannot be negative"),
    (ReadStep(), "no absorbance wavelength"),
    (ReadStep(wavelength_nm=1200), "1200 nm is outside"),
    (ReadStep(wavelength_nm=450, reference_nm=[100]), "100 nm is outside"),
    (ReadStep(mode="fluorescence"), "excitation and emission"),
    (DispenseStep(reagent="x"), "no dispense volume"),
    (DispenseStep(reagent="x", volume_ul=400), "would hold 400 µL"),
    (DispenseStep(reagent="x", volume_ul=50, target="standards"), "selects no well"),
    (DispenseStep(reagent="x", volume_ul=50, target=["A13"]), "unknown well A13"),
    (DispenseStep(reagent="x", volume_ul=50, reservoir=112), "reservoir 112 does not exist"),
    (WashStep(repeats=3, volume_ul=400), "does not fit"),
    (RemoveStep(), "holds nothing this run put there"),
    (TransferStep(volume_ul=10, sources=["A1"], targets=[]), "as many source wells"),
    (TransferStep(volume_ul=10, sources=["A1"], targets=["A2"]), "holds 0 µL"),
])
def test_impossible_steps_are_refused_naming_the_step(step, words, bioforge):
    protocol = StructuredProtocol(instrument=[LidStep(action="off"), step])
    with pytest.raises(CompileError) as info:
        compile_protocol(protocol, layout_of("A1", "A2"), bioforge)
    assert info.value.step == 1
    assert str(info.value).startswith(f"step 2 ({step.op}): ")
    assert words in str(info.value)


def test_reservoir_map_conflicts_are_refused(bioforge):
    protocol = StructuredProtocol(
        instrument=[WashStep(volume_ul=100), DispenseStep(reagent="TMB", volume_ul=50)],
        reservoirs=[ReservoirAssignment(reservoir=1, reagent="TMB")])
    with pytest.raises(CompileError, match="wash position"):
        compile_protocol(protocol, layout_of("A1"), bioforge)
    clash = StructuredProtocol(instrument=[
        DispenseStep(reagent="TMB", volume_ul=50, reservoir=3),
        DispenseStep(reagent="stop", volume_ul=50, reservoir=3)])
    with pytest.raises(CompileError, match="cannot hold both") as info:
        compile_protocol(clash, layout_of("A1"), bioforge)
    assert info.value.step == 1


def test_wash_liquid_goes_to_the_platform_wash_position(bioforge):
    protocol = {"reservoirs": [ReservoirAssignment(reservoir=4, reagent="wash buffer",
                                                   role="wash")]}
    sequence, _ = compiled([WashStep(volume_ul=100), DispenseStep(reagent="TMB", volume_ul=50)],
                           layout_of("A1"), bioforge, protocol=protocol)
    assert sequence.reservoirs[bioforge.reservoir.wash_position] == "wash buffer"
    assert sequence.reservoirs[2] == "TMB"


def test_a_wash_entry_of_the_map_spelled_differently_is_still_the_wash(bioforge):
    protocol = {"reservoirs": [ReservoirAssignment(reservoir=1, reagent="Wash Buffer (1X)",
                                                   role="wash"),
                               ReservoirAssignment(reservoir=2, reagent="TMB")]}
    sequence, _ = compiled([WashStep(volume_ul=100), DispenseStep(reagent="TMB", volume_ul=50)],
                           layout_of("A1"), bioforge, protocol=protocol)
    assert sequence.reservoirs == {1: "wash buffer", 2: "TMB"}


def test_an_empty_protocol_and_a_missing_plate_geometry(bioforge):
    with pytest.raises(CompileError, match="no INSTRUMENT steps"):
        compile_protocol(StructuredProtocol(), layout_of("A1"), bioforge)
    only_96 = bioforge.model_copy(update={"plates": {96: bioforge.plates[96]}})
    with pytest.raises(CompileError, match="no 384-well plate geometry"):
        compile_protocol(StructuredProtocol(instrument=TWO_STEPS), layout_of("A1", size=384),
                         only_96)


def test_every_command_names_its_step_and_a_known_rule(fig5_protocol, fig5_layout, bioforge):
    from plateflow.compile.rules import ALL_RULES

    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge)
    assert all(c.step is not None and c.rule in ALL_RULES for c in sequence.commands)
    steps = [c.step for c in sequence.commands]
    assert steps == sorted(steps)


def test_an_eight_channel_platform_compiles_and_simulates():
    flex = load_platform("opentrons-flex")
    layout = layout_of(*[f"{r}{c}" for r in "ABCDEFGH" for c in (1, 2, 3)], "A4")
    steps = [DispenseStep(reagent="buffer", volume_ul=100), WashStep(volume_ul=200),
             ReadStep(wavelength_nm=450)]
    sequence = compile_protocol(StructuredProtocol(instrument=steps), layout, flex)
    result = simulate(sequence, flex)
    assert result.ok, result.rejection
    groups = [c.dest.wells for c in sequence.commands
              if c.op == "DISPENSE" and c.dest.kind == "plate" and c.step == 0]
    assert groups[:3] == [[f"{r}{c}" for r in "ABCDEFGH"] for c in (1, 2, 3)]
    assert groups[3:] == [["A4"]]
