"""A letter and its primes name a kit's reagent ("Reagent A'", "Solution B''"): the name keeps
them, and "Reagent A" and "Reagent A'" are two liquids, each in its own reservoir."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.reagent_keys import reagent_key
from plateflow.parse.reagents import clean_phrase


@pytest.mark.parametrize("phrase, name", [
    ("25 µL of Reagent A' to each well", "Reagent A'"),
    ("Solution B''", "Solution B''"),
    ("'TMB'", "TMB"),  # quotes around a name are no primes
])
def test_a_prime_ends_the_name(phrase: str, name: str) -> None:
    assert clean_phrase(phrase) == name


@pytest.mark.parametrize("first, second", [
    ("Reagent A", "Reagent A'"), ("Reagent A", "Reagent B"), ("Buffer A", "Buffer A''")])
def test_designators_make_different_liquids(first: str, second: str) -> None:
    assert reagent_key(first) != reagent_key(second)


def test_two_designated_reagents_get_two_reservoirs() -> None:
    protocol = parse_protocol(
        "1. Pipette 5 µL of standards and samples into the wells.\n"
        "2. Add 25 µL of Reagent A' to each well.\n"
        "3. Add 200 µL of Reagent B to each well and incubate 15 min at room temperature.\n"
        "4. Add 20 µL of Reagent A to each well.\n"
        "5. Read the absorbance at 750 nm.\n")
    names = {r.reagent: r.reservoir for r in protocol.reservoirs}
    assert {"Reagent A'", "Reagent A", "Reagent B"} <= set(names)
    assert len(set(names.values())) == len(names)
