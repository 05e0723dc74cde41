"""In-plate serial dilutions, pipette mixing after an addition and plate-side cool-downs
(reviewer F9, F10), each on sentences of our own in several wordings."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    RemoveStep,
    StructuredProtocol,
    TransferStep,
)
from plateflow.parse import parse_protocol
from plateflow.parse.serial_dilution import chain, dilution_factor, mix_volume

DOWN = """1. Add 50 uL diluent to wells B1-H3.
2. Add 100 uL standard to A1, A2, A3.
"""
ACROSS = """1. Add 100 uL buffer to columns 2-12.
2. Add 150 uL compound to column 1.
"""
DOWN_PAIRS = [(f"{a}{c}", f"{b}{c}") for a, b in zip("ABCDEF", "BCDEFG", strict=True)
              for c in (1, 2, 3)]


def _series(text: str) -> tuple[TransferStep, StructuredProtocol]:
    protocol = parse_protocol(text)
    series = [s for s in protocol.instrument if isinstance(s, TransferStep)]
    assert len(series) == 1, protocol.instrument
    return series[0], protocol


def _pairs(step: TransferStep) -> list[tuple[str, str]]:
    return list(zip(step.sources, step.targets, strict=True))


@pytest.mark.parametrize("line", [
    "3. Transfer 50 uL from row A to row B, mix 5 times, and continue to row G.",
    "3. Transfer 50 µL from row A to row B and mix 5 times. Repeat down the column to row G.",
    "3. Serial dilution: transfer 50 µl from row A to row B, mixing 5 times; continue B to C, "
    "C to D, D to E, E to F and F to G.",
])
def test_row_to_row_runs_in_the_filled_columns_to_the_last_row(line: str) -> None:
    step, protocol = _series(DOWN + line)
    assert sorted(_pairs(step)) == sorted(DOWN_PAIRS)  # columns 1-3 only, not all twelve
    assert _pairs(step)[:3] == [("A1", "B1"), ("A2", "B2"), ("A3", "B3")]
    assert step.volume_ul == 50 and step.mix_cycles == 5
    assert not protocol.manual


@pytest.mark.parametrize("line", [
    "3. Transfer 50 uL from A1-A3 to B1-B3 and mix 5 times.\n4. Continue to row G.",
    "3. Transfer 50 uL from a1-a3 to b1-b3 and mix 5 times.\n"
    "4. Continue the 2-fold serial dilution down to row G.",
    "3. Transfer 50 uL from wells A1, A2, A3 to wells B1, B2, B3, mixing 5 times. Repeat 5 "
    "times down the column to row G.",
])
def test_explicit_wells_then_continue_make_one_chain(line: str) -> None:
    step, protocol = _series(DOWN + line)
    assert _pairs(step) == DOWN_PAIRS
    assert step.mix_cycles == 5
    assert not [s for s in protocol.instrument if isinstance(s, DispenseStep)
                and "unnamed" in s.reagent]
    assert not protocol.manual


@pytest.mark.parametrize("line, volume, cycles, factor", [
    ("3. Perform a 2-fold serial dilution down the column from row A to row G, transferring "
     "50 uL and mixing 5 times.", 50, 5, 2),
    ("3. Make twofold serial dilutions from A1-A3 down to G1-G3 (mix 4x).", 50, 4, 2),
    ("3. Serially dilute the standard 1:2 from row A through row G, 50 uL per transfer.",
     50, 0, 2),
    ("3. Prepare a dilution series from A1-A3 to row G (2-fold, mix 3 times with 40 uL).",
     50, 3, 2),
])
def test_a_serial_dilution_frame_is_one_chained_transfer(line: str, volume: float,
                                                         cycles: int, factor: float) -> None:
    step, _ = _series(DOWN + line)
    assert _pairs(step) == DOWN_PAIRS
    assert (step.volume_ul, step.mix_cycles, step.dilution_factor) == (volume, cycles, factor)
    assert step.reagent == "standard"


@pytest.mark.parametrize("line", [
    "3. Serially dilute 1:3 across columns 1-11.",
    "3. Perform 3-fold serial dilutions from column 1 to column 11, mixing 3 times.",
    "3. Titrate the compound across the plate from column 1 to column 11 (50 uL, 3-fold).",
])
def test_a_series_across_columns(line: str) -> None:
    step, _ = _series(ACROSS + line)
    assert _pairs(step)[:8] == [(f"{r}1", f"{r}2") for r in "ABCDEFGH"]
    assert _pairs(step)[-1] == ("H10", "H11") and len(step.sources) == 80
    # unstated: 3-fold into 100 µL of buffer moves 50 µL (50 / 150 = 1/3)
    assert step.volume_ul == 50 and step.dilution_factor == 3


def test_an_unstated_volume_is_derived_and_said() -> None:
    step, _ = _series(ACROSS + "3. Serially dilute 1:3 across columns 1-11.")
    assert any("not stated" in w and "100 µL" in w for w in step.warnings)


@pytest.mark.parametrize("text", [
    # Spanish, then German kit wording, through the word tables
    "1. Añada 50 µL de diluyente a los pocillos B1-H3.\n"
    "2. Añada 100 µL de estándar a los pocillos A1-A3.\n"
    "3. Transfiera 50 µL de la fila A a la fila B, mezcle 5 veces y continúe hasta la fila G.\n"
    "4. Deseche 50 µL de los pocillos G1-G3.\n",
    "1. Añada 50 µL de diluyente a los pocillos B1-H3.\n"
    "2. Añada 100 µL de estándar a los pocillos A1-A3.\n"
    "3. Realice diluciones seriadas 1:2 desde la fila A hasta la fila G, transfiriendo 50 µL y "
    "mezclando 5 veces.\n4. Deseche 50 µL de los pocillos G1-G3.\n",
    "1. Geben Sie 50 µl Verdünnungspuffer in die Vertiefungen B1-H3.\n"
    "2. Geben Sie 100 µl Standard in die Vertiefungen A1-A3.\n"
    "3. Übertragen Sie 50 µl aus den Vertiefungen A1-A3 in die Vertiefungen B1-B3 und mischen "
    "Sie 5-mal.\n4. Wiederholen Sie dies bis Reihe G.\n"
    "5. Verwerfen Sie 50 µl aus den Vertiefungen G1-G3.\n",
])
def test_other_languages(text: str) -> None:
    step, protocol = _series(text)
    assert _pairs(step) == DOWN_PAIRS and step.mix_cycles == 5 and step.volume_ul == 50
    discard = protocol.instrument[protocol.instrument.index(step) + 1]
    assert isinstance(discard, RemoveStep) and discard.target == ["G1", "G2", "G3"]


@pytest.mark.parametrize("line", [
    "Draw 100 uL from row F and discard it.",
    "Take 100 uL out of row F and discard it.",
    "Aspirate 100 uL from row F and discard.",
    "Remove 100 uL from wells F1 and F2 and discard.",
])
def test_the_surplus_of_the_last_row_goes_to_waste(line: str) -> None:
    text = ("1. Add 100 uL diluent to wells B1-G2.\n2. Add 200 uL standard to A1 and A2.\n"
            f"3. Transfer 100 uL from row A to row B and continue to row F.\n4. {line}\n")
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["dispense", "dispense", "transfer", "remove"]
    discard = protocol.instrument[-1]
    assert discard.target == ["F1", "F2"] and discard.volume_ul == 100
    assert not protocol.manual


@pytest.mark.parametrize("text, cycles", [
    ("1. Add 200 uL working reagent to A1-H12, mix 3x.\n", 3),
    ("1. Add 100 uL of reagent to each well.\n2. Mix 4 times.\n", 4),
    ("1. Add 100 uL of reagent to all wells, mixing 2 times.\n", 2),
    ("1. P300 8-channel: add 150 uL buffer to columns 1-12 and mix 6 times.\n", 6),
])
def test_counted_mixing_after_an_addition_is_its_pipette_mixing(text: str, cycles: int) -> None:
    protocol = parse_protocol(text + "3. Read absorbance at 562 nm.\n")
    (add,) = [s for s in protocol.instrument if isinstance(s, DispenseStep)]
    assert add.mix_cycles == cycles
    assert not protocol.manual
    assert not [s for s in protocol.instrument if s.op == "shake"]


def test_mixing_a_tube_is_no_pipette_mixing_of_the_plate() -> None:
    protocol = parse_protocol("1. Add 100 uL reagent to each well.\n"
                              "2. Mix the standard tube by vortexing.\n")
    assert protocol.instrument[0].mix_cycles == 0


@pytest.mark.parametrize("line, seconds", [
    ("Cool 10 min at room temp.", 600),
    ("Cool for 15 minutes at room temperature.", 900),
    ("Warm 5 min at 37 C.", 300),
])
def test_a_bare_cool_down_after_plate_work_is_a_plate_wait(line: str, seconds: int) -> None:
    protocol = parse_protocol("1. Add 100 uL reagent to each well.\n2. Incubate 30 min at "
                              f"37 C.\n3. {line}\n4. Read absorbance at 562 nm.\n")
    waits = [s for s in protocol.instrument if isinstance(s, IncubateStep)]
    assert [w.duration_s for w in waits] == [1800, seconds]
    assert not protocol.manual


def test_a_cool_down_before_plate_work_stays_manual() -> None:
    protocol = parse_protocol("1. Thaw the buffer.\n2. Cool 10 min at room temp.\n"
                              "3. Add 100 uL buffer to each well.\n")
    assert any("Cool" in m.text for m in protocol.manual)


@pytest.mark.parametrize("text, fold", [("2-fold", 2), ("a twofold series", 2), ("1:3", 3),
                                        ("1 in 10", 10), ("no factor", None)])
def test_dilution_factor(text: str, fold: float | None) -> None:
    assert dilution_factor(text) == fold


def test_mix_volume() -> None:
    assert mix_volume("mix 5 times with 40 uL") == 40
    assert mix_volume("mixing 3x using 25,5 µl") == 25.5
    assert mix_volume("transfer 50 uL and mix 5 times") is None


@given(rows=st.integers(1, 8), start=st.integers(1, 6), steps=st.integers(1, 5))
def test_a_chain_moves_each_line_once_along_itself(rows: int, start: int, steps: int) -> None:
    first = [f"{chr(ord('A') + r)}{start}" for r in range(rows)]
    sources, targets = chain(first, 0, 1, steps)
    assert len(sources) == len(targets) == rows * steps
    for index, source in enumerate(sources):  # every later source was filled before
        assert index < rows or source in targets[:index]
    assert {int(t[1:]) for t in targets} == set(range(start + 1, start + steps + 1))
