"""A protocol told as questions and answers (issue 13): "Q: Then the standards?" / "A: Right,
20 µL each". A labelled question is a question whatever its first word; what a verbless
question asks about is the liquid of an answer that names none; the answer's label and its
reply ("Yes,", "Right,") are not the instruction.  A tap on the plate's sides, or one "so it
mixes", is a mix, not an emptying.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.questions import (
    answer_body,
    has_labelled_questions,
    is_question,
    question_topic,
)


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("question", [
    "Q: Then the calibrators?",
    "Q: And the detection antibody - the biotinylated one?",
    "Question 3: So the blanks?",
])
def test_a_labelled_question_is_a_question(question: str) -> None:
    assert is_question(question)


@pytest.mark.parametrize("question, topic", [
    ("Q: Then the calibrators?", "calibrators"),
    ("Q: And the detection antibody - the biotinylated one?", "detection antibody"),
    ("Q: What about the blanks?", "blanks"),
])
def test_a_verbless_question_names_its_topic(question: str, topic: str) -> None:
    assert question_topic(question) == topic


@pytest.mark.parametrize("question", [
    "Q: How long do I shake?",
    "Q: And then wash the plate?",
    "Q: The lysates are the frozen ones?",
    "Then the calibrators?",  # no label: no topic
])
def test_a_question_about_a_step_names_no_topic(question: str) -> None:
    assert question_topic(question) == ""


@pytest.mark.parametrize("answer, body", [
    ("A: Right, 20 ul each.", "20 ul each."),
    ("A: Yes, dilute them 1:5 first.", "dilute them 1:5 first."),
    ("Answer: 50 ul of TMB.", "50 ul of TMB."),
    ("A: No stop solution, read at once.", "No stop solution, read at once."),
])
def test_an_answer_is_its_instruction(answer: str, body: str) -> None:
    assert answer_body(answer) == body


def test_only_a_text_with_labelled_questions_has_answers() -> None:
    assert has_labelled_questions("Q: Which plate?\nA: A white one.\n")
    assert not has_labelled_questions("A: 100 uL standards\nB: 100 uL samples\n")


INTERVIEW = """\
ATP assay - notes from my chat with the postdoc

Q: Which plate?
A: White opaque 96-well, tissue-culture treated.

Q: How much medium goes in first?
A: 40 ul assay medium in every well.

Q: Then the calibrators?
A: Right, 10 ul each, in duplicate. Then knock the plate on its sides so it mixes.

Q: And the detection reagent - the luciferase mix?
A: The ready-to-use one. 50 ul per well, with the multichannel.

Q: How long do I wait?
A: 10 min at room temperature, in the dark.

Q: And then?
A: Read luminescence, 1 s per well.
"""


def test_an_interview_protocol_reads_as_its_steps() -> None:
    ops = _ops(INTERVIEW)
    assert [s["op"] for s in ops] == ["dispense", "dispense", "shake", "dispense", "incubate",
                                      "read"]
    assert ops[1]["reagent"] == "calibrators" and ops[1]["volume_ul"] == 10
    assert ops[3]["reagent"] == "detection reagent" and ops[3]["volume_ul"] == 50
    assert ops[4]["duration_s"] == 600


@pytest.mark.parametrize("sentence", [
    "Tap the plate on both sides to mix the contents.",
    "Tap the frame gently so that it mixes.",
    "Tap the plate against the sides for mixing.",
])
def test_a_tap_that_mixes_is_a_shake(sentence: str) -> None:
    ops = _ops(f"Add 50 uL buffer to each well. {sentence} Read at 450 nm.")
    assert [s["op"] for s in ops] == ["dispense", "shake", "read"]


def test_a_tap_onto_a_towel_still_empties() -> None:
    ops = _ops("Add 50 uL buffer to each well. Discard and tap the plate onto a paper towel. "
               "Read at 450 nm.")
    assert "shake" not in [s["op"] for s in ops]
