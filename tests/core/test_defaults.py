"""Platform technique defaults: used where a text is silent, always recorded, never chemistry."""

from __future__ import annotations

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from plateflow.compile import compile_protocol
from plateflow.errors import CompileError, PlatformError
from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import PLATFORM_DIR, load_platform
from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    LidStep,
    ReadStep,
    ShakeStep,
    StructuredProtocol,
    TransferStep,
    WashStep,
)
from plateflow.model.quantities import room_temperature
from plateflow.simulate import simulate


def layout_of(*wells: str, size: int = 96) -> PlateLayout:
    return PlateLayout(plate=PlateFormat(size=size), wells=[  # type: ignore[arg-type]
        WellAssignment(well=w, role=WellRole.SAMPLE) for w in wells])


def run(steps, layout, platform) -> CommandSequence:
    sequence = compile_protocol(StructuredProtocol(instrument=steps), layout, platform)
    result = simulate(sequence, platform)
    assert result.ok, result.rejection
    return sequence


def reference_data() -> dict:
    return yaml.safe_load((PLATFORM_DIR / "bioforge.yaml").read_text(encoding="utf-8"))


def platform_file(tmp_path, data: dict, name: str = "robot.yaml"):
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return load_platform(path)


def with_defaults(tmp_path, **defaults):
    data = reference_data()
    data["id"] = "custom"
    data["defaults"] = {**data["defaults"], **defaults}
    return platform_file(tmp_path, data)


# --- defaults applied and recorded -----------------------------------------------------------

@pytest.mark.parametrize(("size", "wells", "expected"), [
    (96, ("A1", "A2"), 300.0), (384, ("A1", "A3"), 80.0), (1536, ("A1", "A5"), 10.0)])
def test_a_wash_without_volume_uses_the_plate_sizes_default(bioforge, size, wells, expected):
    steps = [DispenseStep(reagent="x", volume_ul=5), WashStep(repeats=2)]
    sequence = run(steps, layout_of(*wells, size=size), bioforge)
    fills = [c for c in sequence.commands if c.step == 1 and c.op == "DISPENSE"
             and c.dest.kind == "plate"]
    assert fills and all(c.volume_ul == expected for c in fills)
    # (a 10 µL fill stays on the tip from above: dispensed in contact, a note of its own)
    [assumption] = [a for a in sequence.assumptions if a.parameter != "small_drop"]
    assert (assumption.step, assumption.parameter, assumption.value, assumption.unit,
            assumption.source) == (1, "volume_ul", expected, "µL", "platform default")
    assert assumption.message == (
        f"step 2 wash: volume not stated, used the platform default {expected:g} µL")


def test_a_shake_without_speed_or_time_uses_the_defaults(bioforge):
    sequence = run([ShakeStep()], layout_of("A1"), bioforge)
    [on] = [c for c in sequence.commands if c.op == "SHAKE_ON"]
    [wait] = [c for c in sequence.commands if c.op == "WAIT"]
    assert on.speed_rpm == bioforge.defaults.shake_rpm == 500
    assert wait.seconds == bioforge.defaults.shake_duration_s == 30
    assert [(a.parameter, a.value, a.unit) for a in sequence.assumptions] == [
        ("speed_rpm", 500, "rpm"), ("duration_s", 30, "s")]
    assert "step 1 shake: speed not stated" in sequence.assumptions[0].message


def test_the_defaults_come_from_the_platform_file(tmp_path):
    robot = with_defaults(tmp_path, wash_volume_ul={96: 250}, shake_rpm=800,
                          shake_duration_s=12, incubation_temperature=25,
                          incubation_lid="cover-all")
    steps = [DispenseStep(reagent="x", volume_ul=50), WashStep(), ShakeStep(),
             IncubateStep(duration_s=60)]
    sequence = run(steps, layout_of("A1"), robot)
    by_op = {c.op: c for c in sequence.commands}
    assert by_op["SHAKE_ON"].speed_rpm == 800
    assert by_op["TEMPPLATE_ON"].temperature_c == 25  # a number: as if the step stated it
    assert [c.seconds for c in sequence.commands if c.op == "WAIT"] == [12, 60]
    assert any(c.op == "DISPENSE" and c.volume_ul == 250 for c in sequence.commands)
    assert [(a.step, a.parameter) for a in sequence.assumptions] == [
        (1, "volume_ul"), (2, "speed_rpm"), (2, "duration_s"), (3, "temperature_c"),
        (3, "covered")]
    lid = sequence.commands.index(next(c for c in sequence.commands if c.op == "CAP_CLOSE"))
    assert sequence.commands[lid].step == 3 and sequence.commands[lid + 1].op == "TRANS"


def test_a_platform_file_without_the_section_gets_the_model_defaults(tmp_path):
    data = reference_data()
    del data["defaults"]
    robot = platform_file(tmp_path, data)
    assert robot.defaults.wash_volume(96) == 300 and robot.defaults.incubation_lid == "as-stated"
    sequence = run([IncubateStep(duration_s=60, temperature_c=37)], layout_of("A1"), robot)
    assert not any(c.op == "CAP_CLOSE" for c in sequence.commands)


def test_incubation_temperature_and_lid_policy(bioforge):
    # No temperature: room temperature where the plate stands, recorded.
    bench = run([IncubateStep(duration_s=60)], layout_of("A1"), bioforge)
    assert [c.op for c in bench.commands] == ["WAIT"]
    assert [(a.parameter, a.value) for a in bench.assumptions] == [
        ("temperature_c", "room temperature")]
    # Heated, lid not mentioned: covered (cover-heated), recorded.
    warm = run([IncubateStep(duration_s=60, temperature_c=37)], layout_of("A1"), bioforge)
    assert warm.commands[0].op == "CAP_CLOSE"
    assert [(a.parameter, a.value) for a in warm.assumptions] == [("covered", "on")]
    # The text said "uncovered", room temperature stated, or the lid already on: nothing assumed.
    for step, lid_before in ((IncubateStep(duration_s=60, temperature_c=37, covered=False), False),
                             (IncubateStep(duration_s=60, temperature_c=room_temperature()),
                              False),
                             (IncubateStep(duration_s=60, temperature_c=37), True)):
        steps = [LidStep(action="on"), step] if lid_before else [step]
        sequence = run(steps, layout_of("A1"), bioforge)
        assert sequence.assumptions == []
        assert sum(c.op == "CAP_CLOSE" for c in sequence.commands) == int(lid_before)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(volume=st.floats(1, 300), rpm=st.floats(100, 2000), seconds=st.floats(0, 3600),
       celsius=st.floats(4, 95), repeats=st.integers(1, 4))
def test_stated_values_are_never_replaced_by_defaults(volume, rpm, seconds, celsius, repeats):
    bioforge = load_platform("bioforge")
    steps = [WashStep(repeats=repeats, volume_ul=volume), ShakeStep(speed_rpm=rpm,
             duration_s=seconds), IncubateStep(duration_s=seconds, temperature_c=celsius,
                                               covered=True)]
    sequence = run(steps, layout_of("A1", "A2", "A3", "A4"), bioforge)
    # (a fill of a few µL is dispensed in contact: a note on how, no value replaced)
    assert [a for a in sequence.assumptions if a.parameter != "small_drop"] == []
    fills = {c.volume_ul for c in sequence.commands if c.op == "DISPENSE" and c.dest.kind ==
             "plate"}
    assert fills == {volume}
    assert [c.speed_rpm for c in sequence.commands if c.op == "SHAKE_ON"] == [rpm]
    assert [c.temperature_c for c in sequence.commands if c.op == "TEMPPLATE_ON"] == [celsius]


def test_assumptions_survive_the_json_round_trip_and_old_files_still_load(bioforge):
    sequence = run([ShakeStep()], layout_of("A1"), bioforge)
    again = CommandSequence.model_validate_json(sequence.model_dump_json())
    assert again.assumptions == sequence.assumptions
    old = sequence.model_dump(mode="json")
    del old["assumptions"]
    assert CommandSequence.model_validate(old).assumptions == []


# --- chemistry is never defaulted ------------------------------------------------------------

CHEMISTRY = [
    (DispenseStep(reagent="TMB"), "no dispense volume", "Add 100 µL of TMB to each well"),
    (TransferStep(sources=["A1"], targets=["A2"]), "no transfer volume", "Transfer 50 µL"),
    (IncubateStep(temperature_c=37), "no incubation duration", "Incubate for 1 hour"),
    (ReadStep(), "no absorbance wavelength", "Read the absorbance at 450 nm"),
    (ReadStep(mode="fluorescence"), "excitation and emission", "Ex 485 nm"),
]


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.too_slow,
          HealthCheck.function_scoped_fixture])
@given(case=st.sampled_from(CHEMISTRY), before=st.integers(0, 3),
       lid=st.sampled_from(["as-stated", "cover-heated", "cover-all"]),
       temperature=st.sampled_from(["room temperature", 30.0]))
def test_chemistry_is_never_defaulted_whatever_the_technique_defaults(
        tmp_path_factory, case, before, lid, temperature):
    robot = with_defaults(tmp_path_factory.mktemp("robot"), incubation_lid=lid,
                          incubation_temperature=temperature)
    step, words, example = case
    # Steps before it that do rely on defaults: they must not make the chemistry pass.
    steps = [DispenseStep(reagent="x", volume_ul=100), *[WashStep()] * before, step]
    with pytest.raises(CompileError) as info:
        compile_protocol(StructuredProtocol(instrument=steps), layout_of("A1", "A2"), robot)
    assert info.value.step == len(steps) - 1
    message = str(info.value)
    assert message.startswith(f"step {len(steps)} ({step.op}): ")
    assert words in message and example in message and "in the text" in message


def test_a_platform_file_cannot_default_chemistry(tmp_path):
    data = reference_data()
    data["defaults"]["dispense_volume_ul"] = 100
    with pytest.raises(PlatformError, match="defaults.dispense_volume_ul"):
        platform_file(tmp_path, data)


def test_no_default_for_this_plate_size_is_an_error_that_says_how_to_fix_it(tmp_path):
    robot = with_defaults(tmp_path, wash_volume_ul={96: 300})
    with pytest.raises(CompileError) as info:
        compile_protocol(StructuredProtocol(instrument=[WashStep()]),
                         layout_of("A1", size=384), robot)
    assert info.value.step == 0
    assert "no wash volume is given" in str(info.value)
    assert "defaults.wash_volume_ul.384" in str(info.value)


@pytest.mark.parametrize(("defaults", "words"), [
    ({"wash_volume_ul": {96: 400}}, "defaults.wash_volume_ul.96 is 400 µL, more than the 360"),
    ({"wash_volume_ul": {96: 0}}, "more than 0"),
    ({"shake_rpm": 5000}, "defaults.shake_rpm is 5000 rpm, outside the shaker's 100 to 2000"),
    ({"shake_duration_s": 0}, "defaults.shake_duration_s"),
    ({"incubation_temperature": 120}, "outside the heating plate's 4 to 95"),
    ({"incubation_temperature": "warm"}, "defaults.incubation_temperature"),
    ({"incubation_lid": "sometimes"}, "defaults.incubation_lid"),
])
def test_impossible_defaults_are_refused_when_the_platform_loads(tmp_path, defaults, words):
    data = reference_data()
    data["defaults"].update(defaults)
    with pytest.raises(PlatformError, match="robot.yaml") as info:
        platform_file(tmp_path, data)
    assert words in str(info.value)
