"""A FAQ whose answers are the steps: an answer with quantities only takes its question's verb
("How do I wash?" / "3 times with 300 µl"), a count answers "how many", "same as question N"
is step N (plateflow/parse/faq_answers.py).  Our own FAQs in three layouts."""

from __future__ import annotations

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.faq_answers import faq_answers_with_verbs

NUMBERED = """Cytokine ELISA - questions from new lab members
1. How do I coat?
   100 ul capture antibody per well, overnight at 4 C.
2. How do I wash the plate?
   4 times with 350 ul wash buffer.
3. How do I block?
   250 ul 1 % casein, 2 h at room temperature.
4. Should I wash again after blocking?
   Yes, same as question 2.
5. Which volume of sample?
   50 ul per well, 2 h at room temperature.
6. How many rinses after the samples?
   Six, 350 ul each.
7. What is measured, and when?
   At 405 nm, 30 min after the substrate.
"""

LABELLED = """Q: What goes into the wells first?
A: 100 uL MTT medium per well, 3 h at 37 C.
Q: What do we read?
A: 560 nm, reference 650 nm.
Q: How often do we rinse?
A: 3, with 200 uL PBS.
"""

REFUSED = """1. Add 100 uL sample to each well.
2. Do I shake the plate after adding the sample?
   No - leave it still for 30 min at 37 C.
3. How do I read?
   Read luminescence with 1 s integration.
"""


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


def test_answers_take_the_verb_of_their_question() -> None:
    text = faq_answers_with_verbs(NUMBERED)
    assert "   Wash 4 times with 350 ul wash buffer." in text
    assert "   Wash as in step 2." in text
    assert "   Wash Six times, 350 ul each." in text
    assert "   Read At 405 nm" in text
    assert "   100 ul capture antibody per well" in text  # no action word of the table


def test_a_numbered_faq_reads_its_washes_reference_and_read() -> None:
    steps = _ops(NUMBERED)
    washes = [s for s in steps if s["op"] == "wash"]
    assert [w.get("repeats") for w in washes] == [4, 4, 6]
    assert all(w.get("volume_ul") == 350 for w in washes)
    assert steps[-1]["op"] == "read" and steps[-1]["wavelength_nm"] == 405


def test_labelled_answers_keep_their_label() -> None:
    text = faq_answers_with_verbs(LABELLED)
    assert "A: Read 560 nm, reference 650 nm." in text
    assert "A: Rinse 3 times, with 200 uL PBS." in text or "A: Wash 3 times" in text
    steps = _ops(LABELLED)
    assert [s["op"] for s in steps] == ["dispense", "incubate", "read", "wash"]
    assert steps[2]["reference_nm"] == 650 and steps[3]["repeats"] == 3


def test_a_refusal_or_an_answer_with_its_own_verb_is_left_as_written() -> None:
    assert faq_answers_with_verbs(REFUSED) == REFUSED
    assert "shake" not in [s["op"] for s in _ops(REFUSED)]


def test_an_action_word_ending_a_liquid_name_lends_no_verb() -> None:
    # "mix" in "the luciferase mix" names a liquid: the answer is an addition, no shake
    for question in ("And the detection reagent - the luciferase mix?",
                     "What about a master mix?", "Q: Then the reaction mix?"):
        text = f"Q: {question.removeprefix('Q: ')}\nA: 50 ul per well, with the multichannel.\n"
        assert "Shake" not in faq_answers_with_verbs(text), question
    # a modifier before the action word keeps it the question's action
    for question, verb in (("How do I do the final wash?", "Wash"),
                           ("And the second read?", "Read"), ("What about the 2nd wash?", "Wash")):
        text = f"Q: {question}\nA: 3 times with 300 ul.\n"
        assert f"A: {verb} 3 times" in faq_answers_with_verbs(text), question
