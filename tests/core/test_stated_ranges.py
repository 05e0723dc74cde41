"""Stated ranges against module limits: the closest allowed value, an assumption, or a refusal."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.compile import compile_protocol, rule_table
from plateflow.compile.limits import Limits, choose
from plateflow.errors import CompileError
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import IncubateStep, LidStep, ShakeStep, StructuredProtocol
from plateflow.model.quantities import Range, resolve, room_temperature
from plateflow.simulate import simulate


def two_wells() -> PlateLayout:
    return PlateLayout(plate=PlateFormat(size=96), wells=[
        WellAssignment(well=w, role=WellRole.SAMPLE) for w in ("A1", "A2")])


def compiled(bioforge, *steps):
    # A lid step first, so the incubation is step 3 and messages show the step number.
    protocol = StructuredProtocol(instrument=[LidStep(action="off"), LidStep(action="off"),
                                              *steps])
    sequence = compile_protocol(protocol, two_wells(), bioforge)
    result = simulate(sequence, bioforge)
    assert result.ok, result.rejection
    return protocol, sequence


def limit_lines(sequence) -> list[str]:
    return [a.message for a in sequence.assumptions if a.source == "platform limit"]


def test_overnight_at_2_to_8_runs_at_the_heating_plates_lowest(bioforge):
    protocol, sequence = compiled(
        bioforge, IncubateStep(duration_s=Range(min=28800, max=57600),
                               temperature_c=Range(min=2, max=8)))
    assert [c.temperature_c for c in sequence.commands if c.op == "TEMPPLATE_ON"] == [4.0]
    assert limit_lines(sequence) == [
        "step 3 incubate: stated 2-8 °C; the heating plate's lowest is 4 °C, so 4 °C"]
    (assumed,) = [a for a in sequence.assumptions if a.source == "platform limit"]
    assert (assumed.step, assumed.parameter, assumed.value, assumed.unit) == (
        2, "temperature_c", 4.0, "°C")
    assert "temp=4 °C (assumed)" in rule_table(protocol, sequence)[2].parameters


def test_a_range_reaching_above_the_limit_takes_the_highest(bioforge):
    _, sequence = compiled(bioforge, IncubateStep(
        duration_s=60, temperature_c=Range(min=90, max=99, nominal=97)))
    assert [c.temperature_c for c in sequence.commands if c.op == "TEMPPLATE_ON"] == [95.0]
    assert limit_lines(sequence) == [
        "step 3 incubate: stated ~97 °C (90-99 °C); the heating plate's highest is 95 °C, so "
        "95 °C"]


def test_a_nominal_value_outside_the_limits_moves_to_the_nearest_allowed(bioforge):
    _, sequence = compiled(bioforge, IncubateStep(
        duration_s=60, temperature_c=Range(min=2, max=6, nominal=3)))
    assert [c.temperature_c for c in sequence.commands if c.op == "TEMPPLATE_ON"] == [4.0]
    assert limit_lines(sequence) == [
        "step 3 incubate: stated ~3 °C (2-6 °C); the heating plate's lowest is 4 °C, so 4 °C"]


@pytest.mark.parametrize("temperature", [Range(min=30, max=40), 37.0, room_temperature()])
def test_a_value_the_platform_can_do_is_resolved_as_always(temperature, bioforge):
    _, sequence = compiled(bioforge, IncubateStep(duration_s=60, temperature_c=temperature))
    assert [c.temperature_c for c in sequence.commands if c.op == "TEMPPLATE_ON"] == [
        resolve(temperature)]
    assert limit_lines(sequence) == []


@pytest.mark.parametrize(("step", "words"), [
    (IncubateStep(duration_s=60, temperature_c=Range(min=0, max=3)),
     "stated 0-3 °C, but the heating plate works from 4 to 95 °C, so no value the text allows"),
    (IncubateStep(duration_s=60, temperature_c=2.0), "2 °C is outside the heating plate's 4 to "
                                                     "95 °C"),
    (ShakeStep(duration_s=30, speed_rpm=Range(min=2500, max=3000)),
     "stated 2500-3000 rpm, but the shaker works from 100 to 2000 rpm"),
    (IncubateStep(duration_s=60, shake_rpm=Range(min=10, max=50)),
     "stated 10-50 rpm, but the shaker works from 100 to 2000 rpm"),
])
def test_ranges_that_miss_the_limits_are_refused_naming_the_step(step, words, bioforge):
    protocol = StructuredProtocol(instrument=[LidStep(action="off"), step])
    with pytest.raises(CompileError) as info:
        compile_protocol(protocol, two_wells(), bioforge)
    assert info.value.step == 1
    assert str(info.value).startswith(f"step 2 ({step.op}): {words}")


def test_shake_speed_ranges_are_narrowed_to_the_shaker(bioforge):
    protocol, sequence = compiled(
        bioforge, ShakeStep(duration_s=30, speed_rpm=Range(min=50, max=300)),
        IncubateStep(duration_s=600, shake_rpm=Range(min=1800, max=2400, nominal=2200)),
        ShakeStep(duration_s=30, speed_rpm=Range(min=700, max=900)))
    assert [c.speed_rpm for c in sequence.commands if c.op == "SHAKE_ON"] == [100, 2000, 700]
    assert limit_lines(sequence) == [
        "step 3 shake: stated 50-300 rpm; the shaker's lowest is 100 rpm, so 100 rpm",
        "step 4 incubate: stated ~2200 rpm (1800-2400 rpm); the shaker's highest is 2000 rpm, "
        "so 2000 rpm"]
    assert rule_table(protocol, sequence)[2].parameters.startswith("rpm=100 (assumed)")


_BOUND = st.floats(min_value=-50, max_value=200, allow_nan=False, allow_infinity=False)


@settings(max_examples=80, deadline=None)
@given(a=_BOUND, b=_BOUND, c=_BOUND, d=_BOUND, nominal=st.floats(0, 1))
def test_the_chosen_value_satisfies_the_text_and_the_module(a, b, c, d, nominal):
    low, high = min(a, b), max(a, b)
    # (clamped: in floating point low + 1.0 * (high - low) can land past high, e.g. -1 and a
    # subnormal below 0)
    stated = Range(min=low, max=high, nominal=min(high, low + nominal * (high - low)))
    limits = Limits(min(c, d), max(c, d), "the module", "°C")
    value = choose(stated, limits)
    overlap = stated.min <= limits.high and stated.max >= limits.low
    if not overlap:
        assert value is None
        return
    assert value is not None
    assert stated.min <= value <= stated.max and limits.low <= value <= limits.high
    target = resolve(stated)
    if limits.low <= target <= limits.high:
        assert value == target
    else:  # the nearest allowed value: nothing allowed lies closer to what resolve() says
        low, high = max(stated.min, limits.low), min(stated.max, limits.high)
        assert abs(value - target) == min(abs(low - target), abs(high - target))
