"""Issue 15 point 10: a stated value the robot cannot run is refused, naming step and value.

A volume below the platform pipette's smallest and a time beyond any plate protocol step
are errors (``limits.volume``, ``assay.ranges`` for steps, ``limits.duration`` for the
commands of a direct mapping); values inside the limits still verify.
"""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.loop import translate
from plateflow.model.commands import CommandSequence, Wait
from plateflow.model.layout import default_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import DispenseStep, StructuredProtocol, WashStep
from plateflow.validate.limits import check_limits, limits_table, smallest_volume

BODY = """Small test protocol written for these tests

{line}
Incubate for 30 minutes at room temperature.
Read the absorbance at 450 nm.
"""


def _run(line: str, platform: str = "bioforge"):
    return translate(BODY.format(line=line), None, platform, store=None, attempts=1)


def _errors(record, check: str):
    return [f for f in record.final.findings if f.check == check and f.severity == "error"]


@pytest.mark.parametrize("line, shown", [
    ("Add 0.01 µL of Reagent A to each well.", "0.01 µL"),
    ("Pipette 0.5 ul of the enzyme mix into all wells.", "0.5 µL"),
    ("Dispense 0.00002 mL detection buffer per well.", "0.02 µL"),
    ("Each well receives 200 nL of conjugate.", "0.2 µL"),
])
def test_a_volume_below_the_pipettes_smallest_is_refused_naming_step_and_value(
        line: str, shown: str) -> None:
    record = _run(line)
    assert not record.passed
    (finding,) = _errors(record, "limits.volume")
    assert finding.location.step == 0 and finding.location.line == 3
    assert shown in finding.message and "step [1]" in finding.message
    assert "1 µL" in finding.message and "bioforge" in finding.message


@pytest.mark.parametrize("line", [
    "Add 1 µL of Reagent A to each well.",
    "Add 50 µL of Reagent A to each well.",
])
def test_a_volume_the_pipette_takes_passes(line: str) -> None:
    record = _run(line)
    assert not _errors(record, "limits.volume"), record.final.findings
    assert record.passed, [f.line() for f in record.final.findings]


def test_the_minimum_comes_from_the_platform() -> None:
    assert smallest_volume(load_platform("bioforge"))[0] == 1
    low, whose = smallest_volume(load_platform("opentrons-ot2"))
    assert low == 1 and "p20" in whose  # the smallest pipette of its pipette sets
    robot = load_platform("bioforge").model_copy(deep=True)
    robot.tips.min_volume_ul = None
    assert smallest_volume(robot)[0] == limits_table()["min_volume_ul"]
    robot.tips.min_volume_ul = 5
    record = translate(BODY.format(line="Add 4 µL of Reagent A to each well."), None, robot,
                       store=None, attempts=1)
    assert _errors(record, "limits.volume") and not record.passed


def test_a_wash_volume_below_the_minimum_is_refused() -> None:
    protocol = StructuredProtocol(instrument=[
        DispenseStep(reagent="buffer", volume_ul=50), WashStep(repeats=2, volume_ul=0.2)])
    findings = check_limits(protocol, None, load_platform("bioforge"))
    assert [(f.check, f.location.step) for f in findings] == [("limits.volume", 1)]
    assert "0.2 µL" in findings[0].message and "(wash)" in findings[0].message


@pytest.mark.parametrize("line, hours", [
    ("Incubate for 1000000000000 seconds at room temperature.", 1e12 / 3600),
    ("Incubate for 277777777 hours at room temperature.", 277777777),
    ("Leave the plate for 50 days at 37 °C.", 1200),
])
def test_a_time_beyond_any_plate_protocol_is_refused_naming_step_and_value(
        line: str, hours: float) -> None:
    text = ("Small test protocol written for these tests\n\nAdd 50 µL of Reagent A to each "
            f"well.\n{line}\nRead the absorbance at 450 nm.\n")
    record = translate(text, None, "bioforge", store=None, attempts=1)
    assert not record.passed
    errors = [f for f in record.final.findings if f.severity == "error"
              and f.location.step == 1 and "duration_s" in f.message]
    assert errors, [f.line() for f in record.final.findings]
    assert f"{hours * 3600:g}" in errors[0].message


def _sequence(*commands) -> CommandSequence:
    protocol = StructuredProtocol(instrument=[DispenseStep(reagent="buffer", volume_ul=50)])
    sequence = compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    sequence.commands = list(sequence.commands) + list(commands)
    return sequence


def test_the_commands_of_a_direct_mapping_are_checked_too() -> None:
    sequence = _sequence(Wait(seconds=1e12))
    dispense = next(c for c in sequence.commands if c.op == "DISPENSE")
    dispense.volume_ul = 0.05
    findings = check_limits(None, sequence, load_platform("bioforge"))
    by_check = {f.check: f for f in findings}
    assert set(by_check) == {"limits.volume", "limits.duration"}
    wait = by_check["limits.duration"]
    assert wait.location.command == len(sequence.commands) - 1
    assert "years" in wait.message and f"#{len(sequence.commands)}" in wait.message
    assert "0.05 µL" in by_check["limits.volume"].message


def test_a_long_but_possible_wait_passes() -> None:
    assert check_limits(None, _sequence(Wait(seconds=3 * 86400)), load_platform("bioforge")) == []
