"""In-plate serial dilutions end to end: the reviewer's BCA run sheets (the project's own,
tests/validate/dilution_data) verify, and a dilution that is physically wrong is refused."""

from __future__ import annotations

from pathlib import Path

import pytest
from verify_cases import run

from plateflow.model.layout_io import parse_layout_csv
from plateflow.model.outcome import Outcome
from plateflow.model.protocol import RemoveStep, TransferStep

DATA = Path(__file__).resolve().parent / "dilution_data"
SHEETS = ["b_bca_robot", "b2_bca_robot", "b3_bca_robot", "b4_bca_robot"]
STANDARD_COLUMNS = [f"{r}{c}" for r in "ABCDEFG" for c in (1, 2, 3)]


def _layout():
    return parse_layout_csv((DATA / "b_layout.csv").read_text("utf-8"))


def _sheet(name: str) -> str:
    return (DATA / f"{name}.txt").read_text("utf-8")


@pytest.mark.parametrize("name", SHEETS)
def test_bca_run_sheets_with_an_in_plate_standard_curve_verify(name: str) -> None:
    outcome, checks, record = run(_sheet(name), _layout())
    assert outcome is Outcome.VERIFIED, checks
    protocol = record.final.protocol
    (series,) = [s for s in protocol.instrument if isinstance(s, TransferStep)]
    # A->B ... F->G in the three standard columns only, 5 mixes each, in chain order
    assert list(zip(series.sources, series.targets, strict=True))[:3] == [
        ("A1", "B1"), ("A2", "B2"), ("A3", "B3")]
    assert set(series.sources) | set(series.targets) == set(STANDARD_COLUMNS)
    assert series.mix_cycles == 5 and series.volume_ul == 50
    discard = protocol.instrument[protocol.instrument.index(series) + 1]
    assert isinstance(discard, RemoveStep) and discard.target == ["G1", "G2", "G3"]
    # F9: the working reagent's "mix 3x" mixes its wells; the cool-down is a plate wait
    assert any(getattr(s, "mix_cycles", 0) == 3 for s in protocol.instrument)
    waits = [s for s in protocol.instrument if s.op == "incubate"]
    assert [w.duration_s for w in waits] == [1800, 600]
    assert not any("cool" in m.text.lower() for m in protocol.manual)
    assert "source.unused_quantity" not in checks


def test_mixing_volume_is_the_stated_one() -> None:
    _, _, record = run(_sheet("b_bca_robot"), _layout())
    mixes = [c for c in record.final.sequence.commands
             if type(c).__name__ == "Mix" and c.step == 2]
    assert mixes and all(m.volume_ul == 40 for m in mixes)


def _b3(**swap: str) -> str:
    text = _sheet("b3_bca_robot")
    for old, new in swap.items():
        assert old in text
        text = text.replace(old, new)
    return text


@pytest.mark.parametrize("swap", [
    # 25 µL into 50 µL is a 3-fold series: the layout's 2-fold levels are wrong
    {"Transfer 50 uL from A1-A3": "Transfer 25 uL from A1-A3",
     "Discard 50 uL": "Discard 25 uL"},
    # 100 µL of diluent per well: the same 50 µL transfer makes a 3-fold series
    {"dispense 50 uL PBS diluent": "dispense 100 uL PBS diluent"},
])
def test_a_series_at_another_factor_than_the_layout_is_refused(swap: dict[str, str]) -> None:
    outcome, checks, _ = run(_b3(**{k: v for k, v in swap.items()}), _layout())
    assert outcome is Outcome.REFUSED
    assert "layout.dilution_level" in checks


@pytest.mark.parametrize("swap", [
    # down into the blank row H
    {"Continue to row G.": "Continue to row H.",
     "Discard 50 uL from G1-G3. Row H = blank (diluent only).": "Discard 50 uL from H1-H3."},
    # across into the sample columns
    {"from A1-A3 to B1-B3": "from A1-A3 to A4-A6", "Continue to row G.": "Continue to column 9.",
     "Discard 50 uL from G1-G3": "Discard 50 uL from A7-A9"},
])
def test_a_series_into_the_wrong_wells_is_refused(swap: dict[str, str]) -> None:
    outcome, checks, _ = run(_b3(**swap), _layout())
    assert outcome is Outcome.REFUSED
    assert checks & {"layout.twice", "layout.no_sample"}


def test_a_transfer_that_overfills_its_wells_is_refused() -> None:
    outcome, checks, record = run(_b3(**{"dispense 50 uL PBS diluent": "dispense 320 uL PBS "
                                                                        "diluent"}), _layout())
    assert outcome is Outcome.REFUSED
    assert record.final.protocol is not None
