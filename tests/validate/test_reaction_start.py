"""The start of a reaction on the plan's clock (plan.reaction_start): an addition to every
well before a kinetic read, "as fast as possible" or "within 60 s across the plate", is
weighed by its spread from the first well to the last (review23 F1: a 16-minute start
before a 10-minute read was VERIFIED)."""

from __future__ import annotations

import pytest
from verify_cases import run

from plateflow.compile import compile_protocol
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.outcome import Outcome
from plateflow.model.platform import load_platform
from plateflow.model.protocol import DispenseStep, StructuredProtocol
from plateflow.model.render import step_text
from plateflow.parse import parse_protocol
from plateflow.simulate.clock import command_times
from plateflow.validate.command_index import command_index
from plateflow.validate.reaction_start import CHECK, check_reaction_start


def _layout(wells: int) -> PlateLayout:
    names = [f"{r}{c}" for r in "ABCDEFGH" for c in range(1, 13)][:wells]
    return PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE, sample=f"s{w}")
                              for w in names])


def _check(steps: list[dict], wells: int = 96, start: dict | None = None):
    """(findings, spread of the start addition) of a plan: sample, [start], ``steps``."""
    platform = load_platform("bioforge")
    protocol = StructuredProtocol.model_validate({"kit_title": "t", "instrument": [
        {"op": "dispense", "reagent": "substrate", "volume_ul": 10, **(start or {})},
        *steps]})
    sequence = compile_protocol(protocol, _layout(wells), platform)
    index = command_index(sequence)
    times = command_times(sequence, platform)
    spread = times[index.last_of(0, "DISPENSE")][1] - times[index.first_of(0, "DISPENSE")][0]
    return check_reaction_start(protocol, sequence, platform), spread


KINETIC = {"op": "read", "mode": "fluorescence", "excitation_nm": 358, "emission_nm": 455,
           "count": 21, "interval_s": 30}


def test_a_start_slower_than_the_read_interval_is_a_warning_naming_the_seconds():
    found, spread = _check([KINETIC])
    assert spread > 30
    assert [(f.check, f.severity, f.location.step) for f in found] == [(CHECK, "warning", 0)]
    assert f"{spread:.0f} s" in found[0].message and "read interval (30 s)" in found[0].message
    assert "channel" in found[0].fix and "pause" in found[0].fix


def test_a_start_within_the_read_interval_is_no_finding():
    found, spread = _check([KINETIC], wells=2)
    assert spread <= 30 and found == []


@pytest.mark.parametrize("between, flagged", [
    ({"op": "shake", "duration_s": 5, "speed_rpm": 500}, True),  # the read still follows
    ({"op": "incubate", "duration_s": 600}, False),  # not the start of the read's reaction
])
def test_only_a_read_that_follows_the_start_at_once_is_its_read(between, flagged):
    found, _ = _check([between, KINETIC])
    assert bool(found) is flagged


def test_a_single_read_after_an_unhedged_addition_is_no_finding():
    found, _ = _check([{op: v for op, v in KINETIC.items() if op not in ("count",
                                                                        "interval_s")}])
    assert found == []


@pytest.mark.parametrize("limit, severity", [(60, "error"), (36000, None)])
def test_a_stated_spread_is_an_error_when_broken(limit, severity):
    found, spread = _check([KINETIC], start={"spread_s": limit})
    assert [f.severity for f in found] == ([severity] if severity else [])
    if severity:
        assert "within 60 s across the plate" in found[0].message
        assert f"{spread:.0f} s" in found[0].message


@pytest.mark.parametrize("wells, flagged", [(96, True), (2, False)])
def test_as_fast_as_possible_is_a_warning_past_a_minute(wells, flagged):
    single = {k: v for k, v in KINETIC.items() if k not in ("count", "interval_s")}
    found, spread = _check([single], wells=wells, start={"promptly": True})
    assert (spread > 60) is flagged and bool(found) is flagged
    if flagged:
        assert "as fast as possible" in found[0].message


@pytest.mark.parametrize("sentence, spread, promptly", [
    ("Add 10 uL of substrate to all wells as fast as possible.", None, True),
    ("Add 10 uL of substrate to all wells within 60 s across the plate.", 60, False),
    ("Add 10 uL of substrate to all wells, within 1 min over the whole plate and as quickly "
     "as possible.", 60, True),
    ("Add 10 uL of substrate to all wells within 10 min of the samples.", None, False),
])
def test_the_parser_keeps_the_pace_of_an_addition_and_structured_txt_reads_back(
        sentence, spread, promptly):
    text = f"{sentence}\nRead fluorescence every 30 s for 10 min.\n"
    step = parse_protocol(text).instrument[0]
    assert isinstance(step, DispenseStep)
    assert (step.spread_s, step.promptly) == (spread, promptly)
    again = parse_protocol(step_text(step) + "\nRead fluorescence.\n").instrument[0]
    assert (again.spread_s, again.promptly) == (spread, promptly)


def test_a_kinetic_assay_started_on_a_whole_plate_is_not_verified():
    text = ("Kinetic enzyme assay.\n1. Add 20 uL of enzyme to each well as in the layout.\n"
            "2. Incubate 10 min at 25 C.\n"
            "3. Add 10 uL of substrate to all wells as fast as possible.\n"
            "4. Immediately read fluorescence (excitation 358 nm, emission 455 nm) every 30 s "
            "for 10 min at 25 C.\n")
    outcome, checks, record = run(text, _layout(96))
    assert outcome is not Outcome.VERIFIED and CHECK in checks
    finding = next(f for f in record.final.findings if f.check == CHECK)
    assert record.final.protocol.instrument[finding.location.step].reagent == "substrate"
