"""Time limits between steps ("read within 10 min of adding the stop solution"): kept by
the parser and checked on the plan's clock (plateflow/validate/time_limits.py)."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import ReadStep, StructuredProtocol
from plateflow.parse import parse_protocol
from plateflow.parse.time_limit import find_time_limit
from plateflow.validate.time_limits import check_time_limits


@pytest.mark.parametrize(("sentence", "seconds", "what"), [
    ("Read the absorbance at 450 nm within 10 minutes of adding the stop reagent.", 600,
     "stop reagent"),
    ("Measure OD 405 nm no later than 30 min after the addition of the stopping buffer.",
     1800, "stopping buffer"),
    ("Read absorbance at 490 nm (within 15 min).", 900, None),
])
def test_the_parser_keeps_the_limit_on_the_read(sentence, seconds, what):
    text = ("Colour test\n1. Add 100 uL of substrate to each well.\n"
            "2. Incubate 20 min at room temperature.\n3. Add 50 uL of stop reagent to each "
            f"well.\n4. {sentence}\n")
    read = next(s for s in parse_protocol(text).instrument if isinstance(s, ReadStep))
    assert read.within_s == seconds
    assert (read.within_of or None) == what


@pytest.mark.parametrize("text", ["read at 450 nm", "read within the hour window",
                                  "read 10 min after the stop"])
def test_no_limit_without_within_and_a_time(text):
    assert find_time_limit(text) is None


def _plan(*steps: dict, rows: str = "ABCDEFGH"):
    platform = load_platform("bioforge")
    layout = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                                               sample="s") for r in rows for c in range(1, 13)])
    protocol = StructuredProtocol.model_validate({"kit_title": "t", "instrument": list(steps)})
    return protocol, compile_protocol(protocol, layout, platform), platform


STOP = {"op": "dispense", "reagent": "stop solution", "volume_ul": 50}


@pytest.mark.parametrize(("limit", "errors"), [(30, 1), (3600, 0)])
def test_a_plan_over_the_limit_is_an_error_naming_the_steps(limit, errors):
    protocol, sequence, platform = _plan(
        {"op": "dispense", "reagent": "substrate", "volume_ul": 100}, STOP,
        {"op": "read", "wavelength_nm": 450, "within_s": limit, "within_of": "stopping"})
    findings = check_time_limits(protocol, sequence, platform)
    assert len([f for f in findings if f.severity == "error"]) == errors
    if errors:
        assert findings[0].check == "plan.time_limit"
        assert "step [2]" in findings[0].message and "step [3]" in findings[0].message
        assert "0.5 min" in findings[0].message


def test_a_pause_for_a_person_in_between_is_a_warning():
    protocol, sequence, platform = _plan(
        {"op": "dispense", "reagent": "developer", "volume_ul": 50},
        {"op": "dispense", "reagent": "luminol substrate", "volume_ul": 50},  # loaded at a pause
        {"op": "read", "mode": "luminescence", "within_s": 7200, "within_of": "the developer"},
        rows="AB")
    assert any(c.op == "PAUSE" for c in sequence.commands)
    findings = check_time_limits(protocol, sequence, platform)
    assert [f.severity for f in findings] == ["warning"]
    assert "pause for a person" in findings[0].message and "step [1]" in findings[0].message


def test_a_limit_with_no_addition_before_it_is_a_warning():
    protocol, sequence, platform = _plan(
        {"op": "incubate", "duration_s": 60}, {"op": "read", "wavelength_nm": 450,
                                               "within_s": 600}, rows="A")
    findings = check_time_limits(protocol, sequence, platform)
    assert [f.severity for f in findings] == ["warning"]
