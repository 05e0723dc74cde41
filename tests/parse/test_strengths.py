"""The strength a text gives a reservoir liquid where it adds it reaches the reservoir map
(and from it the bill of materials): the user makes the liquid so before loading it."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.strengths import stated_strength


@pytest.mark.parametrize("name, text, strength", [
    ("capture antibody", "Add 100 µL of capture antibody (2 µg/mL in PBS) to each well.",
     "2 µg/mL in PBS"),
    ("streptavidin-HRP", "100 µL of streptavidin-HRP (1:200) was added.", "1:200"),
    ("detection antibody", "Add 50 µL detection antibody diluted 1:1000 in blocking buffer to "
     "each well.", "1:1000 in blocking buffer"),
    ("detection antibody", "Pipette 100 µL of 0.5 µg/mL detection antibody into the wells.",
     "0.5 µg/mL"),
    ("substrate", "Add 100 µL substrate (Promega) to each well.", ""),
    ("conjugate", "Add 100 µL conjugate (reservoir 3) to each well.", ""),
    ("conjugate", "Add 100 µL conjugate to each well.", ""),
])
def test_the_strength_next_to_the_name(name: str, text: str, strength: str) -> None:
    assert stated_strength(name, text) == strength


def test_the_reservoir_map_and_its_text_carry_the_strength() -> None:
    protocol = parse_protocol(
        "ELISA\n\n1. Add 100 µL of capture antibody (2 µg/mL in PBS) to each well.\n"
        "2. Incubate overnight at 4 °C.\n3. Add 100 µL of streptavidin-HRP (1:200) to each well."
        "\n4. Add 100 µL TMB substrate to each well.")
    strengths = {r.reagent: r.strength for r in protocol.reservoirs}
    assert strengths == {"capture antibody": "2 µg/mL in PBS", "streptavidin-HRP": "1:200",
                         "TMB substrate": ""}
