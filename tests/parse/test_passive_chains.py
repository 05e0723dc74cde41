"""Methods prose that chains steps in one passive sentence: a volume as the subject ("50 µl of
the diluted sera were then added"), a step after "after which" / ", before", and a second
participle of a passive ("were coated ... and washed three times") are steps in their order
(plateflow/parse/methods_prose.py: after_which)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.methods_prose import after_which


def steps(text: str) -> list[tuple]:
    out = []
    for step in parse_protocol(text).instrument:
        if step.op == "dispense":
            out.append(("dispense", step.volume_ul, step.reagent))
        elif step.op == "incubate":
            out.append(("incubate", step.duration_s))
        elif step.op == "wash":
            out.append(("wash", step.repeats))
        else:
            out.append((step.op,))
    return out


@pytest.mark.parametrize("text, expected", [
    ("Wells were blocked with 200 µL of 3% BSA for 1 h. Then 100 µL of each serum dilution was "
     "pipetted into the wells and the plate was left for 90 min, before 100 µL of the secondary "
     "antibody were added to each well and incubated for 1 h. Absorbance was read at 450 nm.",
     [("dispense", 200, "3% BSA"), ("incubate", 3600), ("dispense", 100, "serum dilution"),
      ("incubate", 5400), ("dispense", 100, "secondary antibody"), ("incubate", 3600),
      ("read",)]),
    ("After blocking, 75 µl of culture supernatant were dispensed into each well and the plates "
     "were incubated for 1 hour at 37 °C, after which 50 µl of substrate were added to each well. "
     "The plates were read at 405 nm.",
     [("dispense", 75, "culture supernatant"), ("incubate", 3600), ("dispense", 50, "substrate"),
      ("read",)]),
    ("Plates were coated for 8 h with 100 µl of antigen per well and washed three times with "
     "PBS-T. 50 µl of the diluted sera were then added to each well and the plates were "
     "incubated for 2 h at 37 °C, after which 100 µl of conjugate was added for 1 h. The "
     "absorbance was read at 450 nm.",
     [("dispense", 100, "antigen"), ("incubate", 28800), ("wash", 3),
      ("dispense", 50, "diluted sera"), ("incubate", 7200), ("dispense", 100, "conjugate"),
      ("incubate", 3600), ("read",)]),
])
def test_passive_chains_are_steps_in_order(text, expected):
    found = steps(text)
    assert [s[:2] for s in found] == [s[:2] for s in expected]
    for got, want in zip(found, expected, strict=True):
        if got[0] == "dispense":
            assert want[2] in got[2]  # "culture supernatant (sample)": the layout's role added


@pytest.mark.parametrize("text, rewritten", [
    ("The plates were coated with antigen and washed twice.",
     "The plates were coated with antigen and were washed twice."),
    ("The wells were blocked and then incubated overnight at 4 °C.",
     "The wells were blocked and then were incubated overnight at 4 °C."),
    ("Serum was added to the wells, after which 50 µL of conjugate were added.",
     "Serum was added to the wells, then 50 µL of conjugate were added."),
])
def test_the_rewrite(text, rewritten):
    assert after_which(text) == rewritten


@pytest.mark.parametrize("text", [
    "The wash buffer (250 µL per well) is added into the plate and mixed.",  # its own mixing
    "Samples were added to the pre-coated and blocked wells.",  # an adjective, no step
    "Serum was added and diluted 1:2 in the wells.",  # bench words stay with their clause
    "Store the kit at 4 °C before use.",
])
def test_no_rewrite(text):
    assert after_which(text) == text
