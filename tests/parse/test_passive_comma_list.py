"""A passive whose participles are listed with commas ("the plate was shaken (20 s, 500 rpm),
incubated (15 min, 30 °C), and ..."): each listed participle of plate work is a step of its
own with the same subject, as "... and incubated" already was (methods_prose.after_which).  The
settings in parentheses belong to their own participle: the shake keeps its length, the wait
its own.  Our own sentences in several wordings."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.methods_prose import after_which

OPENING = "Sera (20 µL) were added to the wells of a 96-well plate. "


def _steps(text: str) -> list[tuple]:
    out: list[tuple] = []
    for step in parse_protocol(OPENING + text).instrument[1:]:
        if step.op == "shake":
            out.append(("shake", step.duration_s, step.speed_rpm))
        elif step.op == "incubate":
            out.append(("incubate", step.duration_s, step.temperature_c, step.shake_rpm))
        elif step.op == "wash":
            out.append(("wash", step.repeats))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("text, expected", [
    ("The plate was shaken (20 s, 500 rpm), incubated (15 min, 30 °C), and the optical "
     "density was recorded at 450 nm.",
     [("shake", 20, 500), ("incubate", 900, 30, None), ("read",)]),
    ("The microplate was agitated for 45 s at 700 rpm, incubated for 20 min at 25 °C and the "
     "absorbance was then measured at 560 nm.",
     [("shake", 45, 700), ("incubate", 1200, 25, None), ("read",)]),
    ("Plates were shaken (1 min, 400 rpm), incubated (2 h, 37 °C), washed three times with "
     "PBS and read at 405 nm.",
     [("shake", 60, 400), ("incubate", 7200, 37, None), ("wash", 3), ("read",)]),
])
def test_listed_participles_are_steps_of_their_own(text: str, expected: list[tuple]) -> None:
    assert _steps(text) == expected


@pytest.mark.parametrize("text, expected", [
    ("The plate was shaken (20 s), incubated (15 min), and read.",
     "The plate was shaken (20 s), was incubated (15 min), and read."),
    ("The wells were emptied, washed twice with PBS and dried.",
     "The wells were emptied, were washed twice with PBS and dried."),
    ("Wells were coated with antigen, blocked with BSA, and washed.",
     "Wells were coated with antigen, were blocked with BSA, and were washed."),
])
def test_the_passive_is_said_again_before_each_listed_step(text: str, expected: str) -> None:
    assert after_which(text) == expected


@pytest.mark.parametrize("text", [
    # no passive before the comma: the participle is a reduced relative of its subject
    "The plate, coated overnight, was washed twice.",
    "Add the conjugate, diluted 1:500, to each well.",
    # a participle of bench work (a dilution, a mix) is no step of its own
    "The sera were thawed, diluted 1:100 and mixed.",
    # a measurement after a comma names how a quantity before it was taken, no read step
    "The culture was diluted in medium to an OD of 0.4 at 600 nm, read in a cuvette.",
])
def test_a_comma_before_other_participles_changes_nothing(text: str) -> None:
    assert after_which(text) == text
