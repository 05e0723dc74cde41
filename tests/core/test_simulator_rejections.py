"""Each class of impossible command is rejected at its index, with a reason that says why."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.commands import (
    AnalyzerOpen,
    AnalyzerStart,
    Aspirate,
    CapClose,
    CapOpen,
    Dispense,
    Eject,
    Get,
    Install,
    PlateWells,
    Put,
    ReservoirPosition,
    Select1Channel,
    Select4Channel,
    ShakeOn,
    SlotRef,
    SolutionWaste,
    TempPlateOn,
    Trans,
)
from plateflow.simulate import simulate

HOME = SlotRef(deck="main", slot="sample_plate")
HEATER = SlotRef(deck="main", slot="heating_plate")
A_HOME = SlotRef(deck="analyzer", slot="sample_plate")
READER = SlotRef(deck="analyzer", slot="plate_reader")
RES = {2: "buffer"}


def res(volume: float, position: int = 2) -> Aspirate:
    return Aspirate(source=ReservoirPosition(position=position), volume_ul=volume)


def plate(*wells: str) -> PlateWells:
    return PlateWells(wells=list(wells))


def _rejected(result, index: int, op: str, *words: str) -> None:
    assert not result.ok
    assert result.rejection is not None
    assert (result.rejection.index, result.rejection.op) == (index, op), result.rejection
    for word in words:
        assert word in result.rejection.reason, result.rejection.reason
    assert result.commands_run == index


CASES = {
    "aspirate without a tip": (
        [Select1Channel(), res(50)], 1, "ASPIRATE", ["without a tip", "INSTALL"]),
    "no head selected": (
        [Install(tips=[0])], 0, "INSTALL", ["no head is selected"]),
    "over tip capacity": (
        [Select1Channel(), Install(tips=[0]), res(200), res(150)], 3, "ASPIRATE",
        ["300 µL tip", "trips"]),
    "more than the source well holds": (
        [Select1Channel(), Install(tips=[0]), Aspirate(source=plate("A1"), volume_ul=10)],
        2, "ASPIRATE", ["well A1 holds 0 µL"]),
    "dispense more than held": (
        [Select1Channel(), Install(tips=[0]), res(50), Dispense(dest=plate("A1"), volume_ul=60)],
        3, "DISPENSE", ["holds only 50 µL"]),
    "well overfilled": (
        [Select1Channel(), Install(tips=[0]), res(200), Dispense(dest=plate("A1"), volume_ul=200),
         res(200), Dispense(dest=plate("A1"), volume_ul=200)],
        5, "DISPENSE", ["overfilled", "360 µL"]),
    "plate not on a pipettable slot": (
        [Trans(source=HOME, dest=HEATER), Select1Channel(), Install(tips=[0]), res(50),
         Dispense(dest=plate("A1"), volume_ul=50)],
        4, "DISPENSE", ["heating_plate", "cannot pipette"]),
    "pipetting with the lid on": (
        [CapClose(), Select1Channel(), Install(tips=[0]), res(50),
         Dispense(dest=plate("A1"), volume_ul=50)],
        4, "DISPENSE", ["lid is on", "CAP_OPEN"]),
    "read with the lid on": (
        [CapClose(), Get(source=HOME), Put(dest=A_HOME), AnalyzerOpen(),
         Trans(module="plate_loader", source=A_HOME, dest=READER),
         AnalyzerStart(wavelength_nm=450)],
        5, "ANALYZER_START", ["lid on"]),
    "read with the plate elsewhere": (
        [AnalyzerStart(wavelength_nm=450)], 0, "ANALYZER_START", ["not in the reader"]),
    "too few wells for the 4-channel head": (
        [Select4Channel(), Install(tips=[0, 1, 2, 3]), res(50),
         Dispense(dest=plate("A1", "A2"), volume_ul=50)],
        3, "DISPENSE", ["wrong head", "2 well(s)", "4-channel"]),
    "non-neighbouring wells for the 4-channel head": (
        [Select4Channel(), Install(tips=[0, 1, 2, 3]), res(50),
         Dispense(dest=plate("A1", "A2", "A3", "A5"), volume_ul=50)],
        3, "DISPENSE", ["wrong head", "do not sit in a line"]),
    "a column for the row head": (
        [Select4Channel(), Install(tips=[0, 1, 2, 3]), res(50),
         Dispense(dest=plate("A1", "B1", "C1", "D1"), volume_ul=50)],
        3, "DISPENSE", ["do not sit in a line"]),
    "out of tips": (
        [Select1Channel(), Install(tips=[384])], 1, "INSTALL", ["out of tips", "384 tips"]),
    "a used tip": (
        [Select1Channel(), Install(tips=[0]), Eject(), Install(tips=[0])], 3, "INSTALL",
        ["already used"]),
    "INSTALL with tips already on": (
        [Select1Channel(), Install(tips=[0]), Install(tips=[1])], 2, "INSTALL",
        ["already on", "EJECT first"]),
    "INSTALL with the wrong tip count": (
        [Select4Channel(), Install(tips=[0])], 1, "INSTALL", ["exactly 4"]),
    "EJECT without tips": (
        [Select1Channel(), Eject()], 1, "EJECT", ["without tips"]),
    "unloaded reservoir": (
        [Select1Channel(), Install(tips=[0]), res(50, position=7)], 2, "ASPIRATE",
        ["reservoir 7 holds nothing"]),
    "reservoir outside the grid": (
        [Select1Channel(), Install(tips=[0]), res(50, position=112)], 2, "ASPIRATE",
        ["does not exist"]),
    "liquid label does not match the reservoir": (
        [Select1Channel(), Install(tips=[0]),
         Aspirate(source=ReservoirPosition(position=2), volume_ul=5, liquid="TMB")],
        2, "ASPIRATE", ["expects 'TMB'", "holds 'buffer'"]),
    "dispensing back into a reservoir": (
        [Select1Channel(), Install(tips=[0]), res(50),
         Dispense(dest=ReservoirPosition(position=2), volume_ul=50)],
        3, "DISPENSE", ["contaminate"]),
    "aspirating from the waste": (
        [Select1Channel(), Install(tips=[0]), Aspirate(source=SolutionWaste(), volume_ul=5)],
        2, "ASPIRATE", ["solution waste"]),
    "TRANS from where the plate is not": (
        [Trans(source=HEATER, dest=HOME)], 0, "TRANS", ["plate is at main/sample_plate"]),
    "TRANS across decks": (
        [Trans(source=HOME, dest=A_HOME)], 0, "TRANS", ["GET/PUT"]),
    "TRANS onto a slot that holds no plate": (
        [Trans(source=HOME, dest=SlotRef(deck="main", slot="tip_waste"))], 0, "TRANS",
        ["cannot hold a plate"]),
    "TRANS into a closed reader": (
        [CapClose(), Get(source=HOME), Put(dest=A_HOME),
         Trans(module="plate_loader", source=A_HOME, dest=READER)], 3, "TRANS",
        ["reader is closed"]),
    "GET from a slot the transporter cannot reach": (
        [Trans(source=HOME, dest=HEATER), Get(source=HEATER)], 1, "GET", ["only reaches"]),
    "PUT without a plate": (
        [Put(dest=A_HOME)], 0, "PUT", ["GET it first"]),
    "pipetting while the transporter holds the plate": (
        [Get(source=HOME), Select1Channel(), Install(tips=[0]), res(5),
         Dispense(dest=plate("A1"), volume_ul=5)], 4, "DISPENSE", ["plate transporter"]),
    "CAP_CLOSE where the lid is not": (
        [CapClose(), Get(source=HOME), Put(dest=A_HOME), CapOpen(module="plate_loader"),
         Get(source=A_HOME), Put(dest=HOME), CapClose()], 6, "CAP_CLOSE",
        ["parked on analyzer/lid_holder"]),
    "CAP_OPEN by the other deck's handler": (
        [CapClose(), CapOpen(module="plate_loader")], 1, "CAP_OPEN", ["main"]),
    "CAP_OPEN with the lid already off": (
        [CapOpen()], 0, "CAP_OPEN", ["already off"]),
    "shaking a plate that is not on the shaker": (
        [ShakeOn(speed_rpm=300)], 0, "SHAKE_ON", ["not on the shaker"]),
    "heating beyond the module": (
        [TempPlateOn(temperature_c=120)], 0, "TEMPPLATE_ON", ["outside", "95"]),
    "absorbance outside the reader's range": (
        [CapClose(), Get(source=HOME), Put(dest=A_HOME), CapOpen(module="plate_loader"),
         AnalyzerOpen(), Trans(module="plate_loader", source=A_HOME, dest=READER),
         AnalyzerStart(wavelength_nm=1200)], 6, "ANALYZER_START", ["1200 nm", "outside"]),
    "fluorescence emission beyond the reader's optics": (
        [CapClose(), Get(source=HOME), Put(dest=A_HOME), CapOpen(module="plate_loader"),
         AnalyzerOpen(), Trans(module="plate_loader", source=A_HOME, dest=READER),
         AnalyzerStart(mode="fluorescence", excitation_nm=485, emission_nm=1100)],
        6, "ANALYZER_START", ["emission", "1100 nm", "fluorescence range"]),
    "fluorescence excitation below the reader's optics": (
        [CapClose(), Get(source=HOME), Put(dest=A_HOME), CapOpen(module="plate_loader"),
         AnalyzerOpen(), Trans(module="plate_loader", source=A_HOME, dest=READER),
         AnalyzerStart(mode="fluorescence", excitation_nm=200, emission_nm=460)],
        6, "ANALYZER_START", ["excitation", "200 nm"]),
}


@pytest.mark.parametrize("name", list(CASES))
def test_broken_sequence_is_rejected_with_the_right_reason(name, sequence_of, bioforge):
    commands, index, op, words = CASES[name]
    result = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    _rejected(result, index, op, *words)


def test_reservoir_over_capacity_is_rejected_at_the_draw_that_exceeds_it(
        sequence_of, bioforge):
    # 60 mL position, 2 mL dead volume: 48 draws of 4 x 300 µL = 57.6 mL fit, the 49th not.
    commands = [Select4Channel(), Install(tips=[0, 1, 2, 3])]
    for _ in range(49):
        commands += [res(300), Dispense(dest=SolutionWaste(), volume_ul=300)]
    # Back to the source after the waste: only the seed wash policy lets that run.
    result = simulate(sequence_of(*commands, reservoirs=RES, wash_policy="seed"), bioforge)
    _rejected(result, 2 + 48 * 2, "ASPIRATE", "over capacity", "60000")


def test_the_state_before_a_rejection_is_reported(sequence_of, bioforge):
    commands = [Select1Channel(), Install(tips=[0]), res(50),
                Dispense(dest=plate("A1"), volume_ul=50), Eject(), Eject()]
    result = simulate(sequence_of(*commands, reservoirs=RES), bioforge)
    _rejected(result, 5, "EJECT", "without tips")
    assert result.wells["A1"].final_volume_ul == 50
    assert result.bill_of_materials.reservoirs[0].drawn_ul == 50


def test_a_plate_size_the_platform_lacks_is_rejected_not_raised(sequence_of, bioforge):
    result = simulate(sequence_of(Select1Channel(), plate_size=24), bioforge)
    assert not result.ok and "24-well" in result.rejection.reason


def test_preload_beyond_the_well_is_rejected(sequence_of, bioforge):
    result = simulate(sequence_of(Select1Channel(), preloaded={"A1": 500}), bioforge)
    assert not result.ok and "does not fit" in result.rejection.reason


@pytest.mark.parametrize(("drop", "fails_at", "word"), [
    ("INSTALL", "ASPIRATE", "without a tip"),
    ("CAP_OPEN", "ANALYZER_START", "lid on"),
    ("ANALYZER_OPEN", "TRANS", "reader is closed"),
    ("GET", "PUT", "GET it first"),
])
def test_dropping_a_needed_command_from_fig5_is_caught(
        drop, fails_at, word, fig5_protocol, fig5_layout, bioforge):
    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge)
    index = next(i for i, c in enumerate(sequence.commands) if c.op == drop)
    kept = sequence.commands[:index] + sequence.commands[index + 1:]
    result = simulate(sequence.model_copy(update={"commands": kept}), bioforge)
    assert not result.ok
    expected = next(i for i in range(index, len(kept)) if kept[i].op == fails_at)
    assert (result.rejection.index, result.rejection.op) == (expected, fails_at)
    assert word in result.rejection.reason


def test_channels_line_up_on_a_384_plate_every_second_well(sequence_of, bioforge):
    # 9 mm channel spacing on a 4.5 mm pitch: A1, A3, A5, A7 is one group, A1-A4 is not.
    good = [Select4Channel(), Install(tips=[0, 1, 2, 3]), res(20),
            Dispense(dest=plate("A1", "A3", "A5", "A7"), volume_ul=20)]
    assert simulate(sequence_of(*good, reservoirs=RES, plate_size=384), bioforge).ok
    bad = good[:3] + [Dispense(dest=plate("A1", "A2", "A3", "A4"), volume_ul=20)]
    result = simulate(sequence_of(*bad, reservoirs=RES, plate_size=384), bioforge)
    _rejected(result, 3, "DISPENSE", "do not sit in a line")


def test_a_missing_eject_is_caught_when_that_head_next_takes_tips(
        fig5_protocol, fig5_layout, bioforge):
    sequence = compile_protocol(fig5_protocol, fig5_layout, bioforge)
    index = next(i for i, c in enumerate(sequence.commands) if c.op == "EJECT")  # 4-channel
    kept = sequence.commands[:index] + sequence.commands[index + 1:]
    result = simulate(sequence.model_copy(update={"commands": kept}), bioforge)
    # The 1-channel block still runs; the wash's 4-channel INSTALL finds the old tips on.
    next_four = next(i for i in range(index, len(kept)) if kept[i].op == "SELECT_4_CHANNEL")
    assert (result.rejection.index, result.rejection.op) == (next_four + 1, "INSTALL")
    assert "already on" in result.rejection.reason
