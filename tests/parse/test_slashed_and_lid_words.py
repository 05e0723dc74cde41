"""Ways of saying a step that were read wrong: two verbs joined by a slash ("Aspirate/wash
4 times"), a lid called an adhesive or sealing strip, and darkness said as "no light"."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.slashed_verbs import join_slashed_verbs

HEAD = ("ELISA\n\n1. Add 100 µL of sample to each well and incubate 1 h at room temperature.\n"
        "2. Aspirate and wash 3 times with 300 µL wash buffer.\n"
        "3. Add 100 µL of conjugate to each well and incubate 30 min at room temperature.\n")
TAIL = "\n5. Add 100 µL TMB substrate and incubate 15 min.\n6. Read at 450 nm.\n"


def ops(text: str) -> list[tuple]:
    return [(s.op, getattr(s, "repeats", None)) for s in parse_protocol(text).instrument]


@pytest.mark.parametrize("line", [
    "4. Aspirate/wash 3 times as in step 2.",
    "4. Aspirate / wash the wells 3 times with 300 µL wash buffer.",
    "4. Decant/wash 3x with 300 µL wash buffer.",
    "4. Wash/aspirate 3 times with 300 µL wash buffer.",
])
def test_two_verbs_with_a_slash_are_both_steps(line):
    found = ops(HEAD + line + TAIL)
    assert found.count(("wash", 3)) == 2, found
    assert found.index(("wash", 3), 3) < [op for op, _ in found].index("read")


@pytest.mark.parametrize("text, joined", [
    ("Aspirate/wash 4 times", "Aspirate and wash 4 times"),
    ("Cover/seal the plate", "Cover the plate"),  # one action: its first word
    ("Flick/blot the plate dry", "Flick the plate dry"),
    ("Add 100 µL/well", "Add 100 µL/well"),  # a unit, no verbs
    ("standards/samples in duplicate", "standards/samples in duplicate"),
    ("dilute 1:2/1:4", "dilute 1:2/1:4"),
])
def test_only_a_pair_of_step_verbs_is_joined(text, joined):
    assert join_slashed_verbs(text) == joined


@pytest.mark.parametrize("sentence", [
    "Seal with an adhesive strip and incubate 2 h at room temperature.",
    "Cover the plate with a sealing strip and incubate 2 h at room temperature.",
    "Apply a new adhesive plate strip, then incubate 2 h at room temperature.",
    "Apply a plate sealer and incubate 2 h at room temperature.",
])
def test_an_adhesive_or_sealing_strip_is_a_lid(sentence):
    text = ("Assay\n\n1. Add 100 µL of sample to each well.\n2. " + sentence
            + "\n3. Read at 450 nm.\n")
    (incubate,) = [s for s in parse_protocol(text).instrument if s.op == "incubate"]
    assert incubate.covered is True and incubate.duration_s == 7200


def test_unused_strips_are_still_no_lid():
    text = ("Assay\n\n1. Return unused strips to the pouch and seal it.\n"
            "2. Add 100 µL of sample to each well and incubate 2 h.\n3. Read at 450 nm.\n")
    protocol = parse_protocol(text)
    (incubate,) = [s for s in protocol.instrument if s.op == "incubate"]
    assert incubate.covered is None
    assert any("strips" in step.text for step in protocol.manual)


@pytest.mark.parametrize("words", ["no light", "with no light", "light excluded",
                                   "avoiding light", "out of the light"])
def test_darkness_said_as_no_light(words):
    text = (f"Assay\n\n1. Add 100 µL of TMB substrate to each well.\n"
            f"2. Develop 10 min at room temperature, {words}.\n3. Read at 450 nm.\n")
    (incubate,) = [s for s in parse_protocol(text).instrument if s.op == "incubate"]
    assert incubate.dark is True


def test_light_that_is_not_excluded_is_no_darkness():
    text = ("Assay\n\n1. Add 100 µL of TMB substrate to each well.\n"
            "2. Incubate 10 min at room temperature; no need to protect from light.\n"
            "3. Read at 450 nm.\n")
    (incubate,) = [s for s in parse_protocol(text).instrument if s.op == "incubate"]
    assert incubate.dark is False


@pytest.mark.parametrize("fragment", ["new adhesive strip", "fresh plate sealer", "lid on"])
def test_a_lid_said_without_a_verb_covers_the_next_incubation(fragment):
    text = ("Assay\n\n1. Add 100 µL of sample to each well.\n"
            f"2. Add 100 µL of conjugate to each well; {fragment}; 2 h at room temperature.\n"
            "3. Read at 450 nm.\n")
    (incubate,) = [s for s in parse_protocol(text).instrument if s.op == "incubate"]
    assert incubate.covered is True and incubate.duration_s == 7200


@pytest.mark.parametrize("line", ["New adhesive strip.", "Fresh plate sealer.", "Lid on."])
def test_a_lid_line_without_a_verb_covers_the_next_incubation(line):
    text = ("Assay\n\n1. Add 100 µL of sample to each well.\n2. Add 100 µL of conjugate to each "
            f"well.\n3. {line}\n4. 2 h at room temperature.\n5. Read at 450 nm.\n")
    steps = parse_protocol(text).instrument
    (incubate,) = [s for s in steps if s.op == "incubate"]
    assert incubate.covered is True and [s.op for s in steps].count("lid") == 0
