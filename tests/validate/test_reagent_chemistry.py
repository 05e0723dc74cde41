"""What a reagent does comes from its name, not from what it is dissolved in; and the two
Griess reagents react in one order only."""

from __future__ import annotations

import pytest

from plateflow.assays import reagent_role
from plateflow.loop.outcome import Outcome
from plateflow.parse import parse_protocol

from .verify_cases import run


@pytest.mark.parametrize("name, role", [
    ("sulfanilamide solution (1 % in 5 % phosphoric acid)", "diazotizing"),
    ("NED solution in water", "coupling"),
    ("colour reagent dissolved in 0.1 M HCl", "substrate"),
    ("Stop Solution (2 N H2SO4)", "stop"),
    ("2 N H2SO4", "stop"),
    ("Reagent C (stop solution)", "stop"),
])
def test_the_role_comes_from_the_name_not_the_solvent(name: str, role: str) -> None:
    assert reagent_role(name) == role


@pytest.mark.parametrize("sentence", [
    "Add 50 µL of sulfanilamide solution (1 % in 5 % phosphoric acid) to all wells.",
    "Add 50 µL of the colour reagent in 2.5 % phosphoric acid to each well.",
    "Pipette 50 µL of Griess reagent A (prepared in 5 % H3PO4) into the wells.",
])
def test_a_reagent_in_acid_is_no_stop_solution(sentence: str) -> None:
    step = parse_protocol(sentence + " Incubate 10 min. Read at 540 nm.").instrument[0]
    assert "stop" not in step.reagent.lower()


GRIESS = """Nitrite by the Griess reaction.
1. Add 50 µL of standard or sample to each well.
2. Add 50 µL of {first} to each well and incubate 10 min at room temperature in the dark.
3. Add 50 µL of {second} to each well and incubate 10 min at room temperature in the dark.
4. Read the absorbance at 540 nm.
"""
SULF = "sulfanilamide solution (1 % in 5 % phosphoric acid)"
NED = "NED solution (0.1 % N-1-naphthylethylenediamine)"


def test_the_griess_reagents_in_their_order_verify() -> None:
    outcome, checks, _ = run(GRIESS.format(first=SULF, second=NED))
    assert outcome == Outcome.VERIFIED, checks


def test_ned_before_sulfanilamide_is_refused() -> None:
    outcome, checks, _ = run(GRIESS.format(first=NED, second=SULF))
    assert outcome != Outcome.VERIFIED
    assert "assay.role_order" in checks


@pytest.mark.parametrize("name, layer", [
    ("leptin detection conjugate", "enzyme"),  # the conjugate carries the enzyme
    ("detection antibody conjugate", "enzyme"),
    ("Biotin-Conjugate", "detection"),  # a biotin conjugate carries none
    ("biotinylated detection conjugate", "detection"),
    ("detection antibody", "detection"),
])
def test_a_conjugate_carries_the_enzyme_unless_it_is_biotin(name: str, layer: str) -> None:
    from plateflow.assays import reagent_layer

    assert reagent_layer(name) == layer
