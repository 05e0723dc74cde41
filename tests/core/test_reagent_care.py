"""Reagents kept cold or dark are loaded at a pause just before their step; a dark
incubation covers the plate (or asks the user to, where the robot handles no lid)."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.compile.care import reagent_care
from plateflow.model.commands import CapClose, Pause
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import simulate
from plateflow.simulate.summary import format_summary

WELLS = ["A1", "B1", "C1", "D1"]


def layout() -> PlateLayout:
    return PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE, sample="pool")
                              for w in WELLS])


def protocol(substrate: str = "TMB substrate", manual: list[str] | None = None,
             dark: bool = False, covered: bool | None = None) -> StructuredProtocol:
    return StructuredProtocol.model_validate({
        "manual": [{"text": t, "section": "reagent preparation"} for t in manual or []],
        "instrument": [
            {"op": "dispense", "reagent": "detection antibody", "volume_ul": 100},
            {"op": "incubate", "duration_s": 1800},
            {"op": "wash", "repeats": 2, "volume_ul": 250},
            {"op": "dispense", "reagent": substrate, "volume_ul": 100},
            {"op": "incubate", "duration_s": 900, "dark": dark, "covered": covered},
            {"op": "read", "wavelength_nm": 450}]})


def pauses(sequence) -> list[tuple[int, str]]:
    return [(c.step, c.message) for c in sequence.commands if isinstance(c, Pause)]


@pytest.mark.parametrize("substrate", ["TMB substrate", "pNPP solution", "luminol reagent",
                                       "Amplex Red mix"])
def test_a_light_sensitive_substrate_is_loaded_at_a_pause_before_its_step(substrate):
    robot = load_platform("opentrons-ot2")
    sequence = compile_protocol(protocol(substrate), layout(), robot)
    position = sequence.reservoirs and next(p for p, liquid in sequence.reservoirs.items()
                                            if liquid == substrate)
    found = pauses(sequence)
    assert [step for step, _ in found] == [1]  # at the incubation before the wash (see below)
    assert f"Load {substrate} into reservoir position {position} now" in found[0][1]
    first_draw = next(i for i, c in enumerate(sequence.commands) if c.op == "ASPIRATE"
                      and getattr(c.source, "position", None) == position)
    pause_at = next(i for i, c in enumerate(sequence.commands) if isinstance(c, Pause))
    assert pause_at < first_draw  # on the deck only from the pause on
    assert "light-sensitive" in sequence.late_loads[position]
    assert any(a.parameter == "late_load" and "light-sensitive" in a.message
               for a in sequence.assumptions)
    result = simulate(sequence, robot)
    assert result.ok
    load = result.bill_of_materials.load_for(position)
    assert load is not None and "light-sensitive" in load.loaded_at_pause
    assert "at the pause before its step (light-sensitive" in format_summary(result, sequence)


@pytest.mark.parametrize("sentence", [
    "Dilute the detection antibody 1:500 and keep it on ice until use.",
    "Store the diluted detection antibody at 4 °C until use.",
    "Prepare the detection antibody fresh and keep chilled.",
])
def test_a_reagent_the_preparation_keeps_cold_is_loaded_at_its_step(sentence):
    care = reagent_care(protocol("stop-free developer", [sentence]))
    assert "kept cold" in care["detection antibody"]
    sequence = compile_protocol(protocol("stop-free developer", [sentence]), layout(),
                                load_platform("bioforge"))
    assert [step for step, _ in pauses(sequence)] == [0]
    assert "kept cold" in pauses(sequence)[0][1]


def test_a_protected_from_light_note_holds_back_that_reagent():
    care = reagent_care(protocol("color developer", ["Protect the color developer from light."]))
    assert care == {"color developer": "light-sensitive, kept in the dark until this step"}


def test_plain_reagents_stay_loaded_before_the_run():
    sequence = compile_protocol(protocol("stop-free developer",
                                         ["Dilute the detection antibody 1:500 in buffer."]),
                                layout(), load_platform("bioforge"))
    assert pauses(sequence) == [] and sequence.late_loads == {}


@pytest.mark.parametrize("platform", ["bioforge", "opentrons-ot2", "opentrons-flex"])
def test_a_dark_incubation_covers_the_plate(platform):
    robot = load_platform(platform)
    # a dye that stains, no substrate: its dark incubation is no timed development, which a
    # robot without a gripper leaves uncovered (compile/care.py); kits' "developer" is one
    plain = compile_protocol(protocol("staining dye"), layout(), robot)
    dark = compile_protocol(protocol("staining dye", dark=True), layout(), robot)
    def closes(sequence):
        return [c.step for c in sequence.commands if isinstance(c, CapClose)]
    assert 4 not in closes(plain)
    assert 4 in closes(dark)
    assert any("in the dark" in a.message for a in dark.assumptions)
    assert simulate(dark, robot).ok


def test_uncovered_in_the_dark_is_left_uncovered():
    robot = load_platform("bioforge")
    sequence = compile_protocol(protocol("developer", dark=True, covered=False), layout(), robot)
    assert 4 not in [c.step for c in sequence.commands if isinstance(c, CapClose)]


@pytest.mark.parametrize("name, light", [("ECL reagent", True), ("eclipse buffer", False),
                                         ("dabco mountant", False), ("AlamarBlue", True),
                                         ("HRP conjugate", False)])
def test_light_sensitive_names_are_whole_words(name, light):
    care = reagent_care(protocol(name))
    assert (" ".join(name.lower().split()) in care) is light


def _care_protocol(steps: list[dict]) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"instrument": steps})


ANTIBODY = {"op": "dispense", "reagent": "detection antibody", "volume_ul": 100}
TMB = {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100}
WASH = {"op": "wash", "repeats": 3, "volume_ul": 300}
EMPTY = {"op": "remove", "volume_ul": 100}
WAIT = {"op": "incubate", "duration_s": 1200}
READ = {"op": "read", "wavelength_nm": 450}


@pytest.mark.parametrize("steps, at", [
    ([ANTIBODY, WAIT, WASH, TMB, READ], 1),          # the incubation before the washes
    ([ANTIBODY, WAIT, WASH, WASH, TMB, READ], 1),    # over two wash steps
    ([ANTIBODY, EMPTY, TMB, READ], 1),               # no incubation: before the emptying
    ([ANTIBODY, WAIT, TMB, READ], 2),                # no wash: just before the addition
])
def test_no_pause_for_a_person_stands_between_a_wash_and_the_refill(steps, at):
    robot = load_platform("opentrons-ot2")
    sequence = compile_protocol(_care_protocol(steps), layout(), robot)
    assert [step for step, _ in pauses(sequence)] == [at]
    commands = sequence.commands
    pause = next(i for i, c in enumerate(commands) if isinstance(c, Pause))
    first_tmb = next(i for i, c in enumerate(commands)
                     if c.step == steps.index(TMB) and c.op == "DISPENSE")
    emptied = [i for i, c in enumerate(commands) if c.step < steps.index(TMB)
               and steps[c.step]["op"] in ("wash", "remove") and not isinstance(c, Pause)]
    assert all(pause < i for i in emptied) and pause < first_tmb
    assert simulate(sequence, robot).ok


@pytest.mark.parametrize("hours", [8, 16, 24])
def test_a_reagent_first_used_after_an_overnight_wait_is_loaded_when_it_ends(hours):
    """An overnight coating: the blocking buffer and the conjugate of the next day are not
    loaded the day before (they would stand open on the deck all night); each pause comes
    after the long incubation, before the washes that follow it (the wells still full)."""
    robot = load_platform("opentrons-ot2")
    coated = StructuredProtocol.model_validate({"instrument": [
        {"op": "dispense", "reagent": "capture antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": hours * 3600, "temperature_c": 4},
        {"op": "wash", "repeats": 2, "volume_ul": 250},
        {"op": "dispense", "reagent": "blocking buffer", "volume_ul": 200},
        {"op": "incubate", "duration_s": 3600},
        {"op": "wash", "repeats": 2, "volume_ul": 250},
        {"op": "dispense", "reagent": "HRP conjugate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 1800},
        {"op": "read", "wavelength_nm": 450}]})
    care = reagent_care(coated)
    assert "capture antibody" not in care
    assert all(f"{hours:g} h incubation of step 2" in care[k]
               for k in ("blocking buffer", "hrp conjugate"))
    sequence = compile_protocol(coated, layout(), robot)
    found = pauses(sequence)
    assert [step for step, message in found if "Load" in message] == [2, 4]
    long_wait = max(i for i, c in enumerate(sequence.commands) if c.op == "WAIT")
    first_load = next(i for i, c in enumerate(sequence.commands)
                      if isinstance(c, Pause) and "Load blocking buffer" in c.message)
    assert first_load > next(i for i, c in enumerate(sequence.commands) if c.op == "WAIT"
                             and getattr(c, "seconds", 0) >= hours * 3600)
    assert long_wait > first_load  # the day's own waits come after the load
    assert simulate(sequence, robot).ok
