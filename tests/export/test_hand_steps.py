"""A hand step in the middle of a run ("invert the plate and blot it", "tap the plate dry",
"spin the plate", "remove the seal") is a robot PAUSE that names the step and the instruction,
in its place: kept by the parser, compiled to a PAUSE, exported as the robot's pause (a
robot engineer's finding: such sentences were dropped, listed as preparation, or folded into
a wash without a word)."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.compile.hand import EMPTY_NOTE
from plateflow.compile.rules import HAND
from plateflow.export import build_export
from plateflow.loop.outputs import bom_text
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.platform import load_platform
from plateflow.model.protocol import HandStep, StructuredProtocol, WashStep
from plateflow.model.render import render_tagged
from plateflow.parse import parse_protocol
from plateflow.simulate import simulate
from plateflow.simulate.summary import dry_line, format_summary

_HEAD = """Simple ELISA

1. Add 100 µL of sample diluent to each well.
2. Incubate 1 hour at room temperature.
3. Wash the plate 3 times with 300 µL of wash buffer{after}
{hand}
5. Add 100 µL of HRP-conjugated detection antibody to each well.
6. Incubate 1 hour at room temperature.
7. Wash the plate 3 times with 300 µL of wash buffer.
8. Add 100 µL of TMB substrate to each well and incubate 15 minutes.
9. Add 50 µL of stop solution to each well.
10. Read the absorbance at 450 nm.
"""


def _text(hand: str, after: str = ".") -> str:
    return _HEAD.format(hand=hand, after=after)


def _ops(protocol: StructuredProtocol) -> list[str]:
    return [step.op for step in protocol.instrument]


WORDINGS = [
    ("4. Invert the plate and blot it on clean paper towels.", ".",
     "Invert the plate and blot it on clean paper towels"),
    ("4. After the last wash, tap the plate dry on absorbent paper.", ".",
     "Tap the plate dry on absorbent paper"),  # (in its place: after the wash)
    ("4. Centrifuge the plate briefly to collect the liquid.", ".",
     "Centrifuge the plate briefly to collect the liquid"),
    ("4. Remove the seal.", ".", "Remove the seal"),
    ("4. Spin the plate 1 min at 500 x g.", ".", "Spin the plate 1 min at 500 x g"),
    ("", ", then tap the plate dry on paper towels.", "Tap the plate dry on paper towels"),
    ("", "; after the last wash invert the plate and blot it on tissue.",
     "After the last wash invert the plate and blot it on tissue"),
]


@pytest.mark.parametrize(("hand", "after", "said"), WORDINGS)
def test_a_hand_step_is_kept_in_its_place_after_the_wash(hand, after, said):
    protocol = parse_protocol(_text(hand, after))
    ops = _ops(protocol)
    assert ops[:5] == ["dispense", "incubate", "wash", "hand", "dispense"], ops
    step = protocol.instrument[3]
    assert isinstance(step, HandStep) and step.instruction == said
    assert isinstance(protocol.instrument[2], WashStep) and protocol.instrument[2].repeats == 3
    assert not any(said.lower() in m.text.lower() for m in protocol.manual)
    # structured.txt shows it in its place and reads back to the same step
    listed = render_tagged(protocol)
    assert f"{said} (by hand: the robot pauses)." in listed
    again = parse_protocol(listed)
    assert [s.instruction for s in again.instrument if isinstance(s, HandStep)] == [said]


@pytest.mark.parametrize("sentence", [
    "Wash 5 times with 350 µL of wash solution; tap dry on absorbent tissue.",
    "Wash (3/3): fill with 300 µL wash buffer, aspirate, tap the inverted plate dry.",
])
def test_a_tap_that_empties_each_wash_cycle_stays_the_washs(sentence):
    text = _text("4. " + sentence)
    assert "hand" not in _ops(parse_protocol(text))


def test_a_remark_about_other_steps_and_preparation_before_the_run_are_no_hand_steps():
    text = _text("4. Between steps 4 and 5 spin the plate 1 min at 200 x g.")
    assert "hand" not in _ops(parse_protocol(text))
    before = "Assay\n\n1. Centrifuge the plate briefly.\n2. Add 100 µL of buffer to each well.\n"
    assert _ops(parse_protocol(before)) == ["dispense"]


def test_a_seal_an_earlier_step_put_on_comes_off_with_that_step():
    text = ("Assay\n\n1. Add 100 µL of sample to each well.\n2. Seal the plate and incubate "
            "1 hour at 37 °C.\n3. Remove the seal.\n4. Add 100 µL of TMB to each well.\n")
    assert "hand" not in _ops(parse_protocol(text))


def _layout() -> PlateLayout:
    return PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample="s")
                              for r in "AB" for c in range(1, 5)])


def test_the_compiler_pauses_at_the_hand_step_naming_it():
    protocol = parse_protocol(_text(*WORDINGS[0][:2]))
    bioforge = load_platform("bioforge")
    sequence = compile_protocol(protocol, _layout(), bioforge)
    assert simulate(sequence, bioforge).ok
    pauses = [c for c in sequence.commands if c.rule == HAND]
    assert len(pauses) == 1 and pauses[0].op == "PAUSE" and pauses[0].step == 3
    assert pauses[0].message.startswith("By hand (step 4): Invert the plate and blot it on "
                                        "clean paper towels.")
    assert pauses[0].message.endswith(", then continue")
    # between the wash's last emptying and the next addition
    index = sequence.commands.index(pauses[0])
    before = [c.step for c in sequence.commands[:index]]
    after = [c.step for c in sequence.commands[index + 1:]]
    assert max(before) == 2 and min(after) == 4


def test_the_exports_pause_for_it_opening_the_heater_shakers_latch():
    """On the OT-2 the plate lives on the Heater-Shaker in a shaken run: the person lifts it
    off, so the latch opens around the pause."""
    text = _text(*WORDINGS[2][:2]).replace("2. Incubate 1 hour at room temperature.",
                                           "2. Incubate 1 hour at room temperature, 500 rpm.")
    protocol = parse_protocol(text)
    ot2 = build_export(protocol, _layout(), "opentrons-ot2").script
    lines = ot2.splitlines()
    at = next(i for i, line in enumerate(lines) if "By hand (step 4): Centrifuge" in line)
    assert lines[at].strip().startswith("protocol.pause(")
    assert lines[at - 1].strip() == "shaker.open_labware_latch()"
    assert lines[at + 1].strip() == "shaker.close_labware_latch()"
    assert "step by hand at 1 of them" in ot2
    plr = build_export(protocol, _layout(), "pylabrobot-starlet").script
    assert "await pause('By hand (step 4): Centrifuge the plate briefly" in plr


@pytest.mark.parametrize(("hand", "after"), [w[:2] for w in WORDINGS[:2] + WORDINGS[5:]])
def test_a_hand_step_on_empty_wells_says_the_refill_follows_and_the_dry_time_names_it(
        hand, after):
    """A blot between the wash's emptying and the next addition: the wells stand dry as long
    as the person takes, which the plan's clock cannot count (review23 F13: 'Longest
    empty-well time: 1 min 46 s' with nine blots uncounted).  The pause says to continue at
    once; the figure says which pauses it leaves out, in the summary and the bill too."""
    bioforge = load_platform("bioforge")
    sequence = compile_protocol(parse_protocol(_text(hand, after)), _layout(), bioforge)
    pause = next(c for c in sequence.commands if c.rule == HAND)
    assert pause.message.endswith(f"{EMPTY_NOTE} Put the plate back where it was, then continue")
    result = simulate(sequence, bioforge)
    assert result.longest_empty_well
    named = "; not counted: the person's time at the hand step(s) 4, with the wells empty"
    line = dry_line(result, sequence)
    assert line.startswith("Longest empty-well time: ") and line.endswith(named)
    assert "not counted" not in dry_line(result)  # (no plan given: nothing to name)
    assert named in bom_text(result, sequence=sequence)
    assert named in format_summary(result, sequence)


def _steps(*steps: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"instrument": list(steps)})


_WASH = {"op": "wash", "repeats": 3, "volume_ul": 300}
_BLOT = {"op": "hand", "instruction": "Invert the plate and blot it"}
_FILL = {"op": "dispense", "reagent": "reagent", "volume_ul": 50}
_READ = {"op": "read", "wavelength_nm": 450}
_SAMPLE = {"op": "dispense", "reagent": "sample", "volume_ul": 100}


@pytest.mark.parametrize(("steps", "empty"), [
    # steps that change no liquid (a lid, a shake, another hand step) lie between
    ((_SAMPLE, _WASH, {"op": "lid", "action": "off"}, _BLOT, _FILL, _READ), True),
    ((_SAMPLE, _WASH, _BLOT, {"op": "hand", "instruction": "Remove the seal"}, _FILL, _READ),
     True),
    ((_SAMPLE, {"op": "remove"}, _BLOT, {"op": "shake", "duration_s": 5}, _FILL, _READ), True),
    # full wells: after an addition, after a partial removal; no refill after the pause
    ((_SAMPLE, _BLOT, _FILL, _READ), False),
    ((_SAMPLE, {"op": "remove", "volume_ul": 50}, _BLOT, _FILL, _READ), False),
    ((_SAMPLE, _WASH, _BLOT, _READ), False),
])
def test_the_empty_note_goes_where_the_wells_stand_empty_until_a_refill(steps, empty):
    sequence = compile_protocol(_steps(*steps), _layout(), load_platform("bioforge"))
    pauses = [c for c in sequence.commands if c.rule == HAND]
    assert pauses and all((EMPTY_NOTE in p.message) == empty for p in pauses)
