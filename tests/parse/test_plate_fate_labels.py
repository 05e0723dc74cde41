"""Discarding or keeping a plate is no plate step, also when the plate is a label.

"cell plate: discard, or keep for CTG if needed (do not add anything to it)" after the read
became "Aspirate the liquid from all wells" (the label was read as context, the bare
"discard" as an emptying of the deck plate); "discard the source plate" emptied the wells too.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.clauses import split_clauses
from plateflow.parse.label_objects import plate_label_as_object

_BEFORE = ("Plate assay\n\nAdd 100 uL of substrate to each well.\nIncubate for 30 min.\n"
           "Read absorbance at 405 nm.\n")


@pytest.mark.parametrize("note", [
    "cell plate: discard, or keep for CTG if needed (do not add anything to it)",
    "Assay plate: discard after reading.",
    "source plate: discard",
    "Compound plate: keep at 4 C for re-testing",
    "Discard the source plate in the biohazard bin.",
    "Discard the used 96-well plates.",
    "Reading plate: discard when finished.",
])
def test_the_fate_of_a_plate_is_no_step(note: str) -> None:
    steps = parse_protocol(f"{_BEFORE}{note}\n").instrument
    assert [s.op for s in steps] == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("sentence", [
    "Discard the supernatant from the plate.",
    "Discard the plate contents.",
    "Remove the medium from all wells.",
])
def test_emptying_the_wells_is_still_a_removal(sentence: str) -> None:
    steps = parse_protocol(f"Plate assay\n\nAdd 100 uL of cells to each well.\n"
                           f"Incubate for 1 h at 37 C.\n{sentence}\n").instrument
    assert steps[-1].op == "remove"


@pytest.mark.parametrize(("clause", "moved"), [
    ("cell plate: discard, or keep it", "discard the cell plate, or keep it"),
    ("Assay plate: seal and incubate", "seal the Assay plate and incubate"),
    ("Detection: add 50 uL of X", None),  # the label names no plate
    ("Plate: add 50 uL of X to each well", None),  # the verb has its own object
    ("Sample wells: discard", None),  # the label names wells, not a plate
])
def test_plate_label_as_object(clause: str, moved: str | None) -> None:
    assert plate_label_as_object(clause) == moved


@pytest.mark.parametrize(("sentence", "last"), [
    ("spin the plate 300 x g 5 min - centrifuge by hand", "centrifuge by hand"),
    ("Cover the plate and let it stand", "let it stand"),
    ("Seal, then mix by hand", "mix by hand"),
])
def test_a_word_ending_in_and_keeps_its_letters(sentence: str, last: str) -> None:
    assert split_clauses(sentence)[-1] == last  # ("by hand" was cut to "by h")
