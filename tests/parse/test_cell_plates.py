"""A plate of cells whose supernatant moves into an assay plate (LDH release, cytokine
release, secreted reporters): the cell plate's work is the user's, the move is the assay
plate's dispense of every well's own liquid, and a plate renamed in brackets stays one plate.
"""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.plates import names_no_wells, plate_aliases

LDH_NOTEBOOK = """\
Cells sit in a 96-well tissue culture plate (the "cell plate") since yesterday.
Add 10 µL of 10X lysis solution to the high-control wells of the cell plate and wait 45 min.
Centrifuge the cell plate for 5 min at 300 x g.
Move 50 µL of supernatant from every well of the cell plate into the matching wells of a
clear assay plate.
Add 50 µL of reaction mix to each well of the assay plate and leave 30 min in the dark.
Add 50 µL of stop solution and read the absorbance at 490 nm.
"""

CYTOKINE_SOP = """\
1. Stimulate the cells in the culture plate with 20 µL of LPS per well for 24 h.
2. Transfer 100 µL of the culture supernatants from the culture plate to the corresponding
   wells of the coated ELISA plate.
3. Incubate the ELISA plate for 2 h at room temperature.
4. Wash the ELISA plate 4 times with 300 µL wash buffer.
5. Add 100 µL TMB to each well, develop 15 min, add 50 µL stop solution, read at 450 nm.
"""

REPORTER_METHODS = """\
Treated cells were kept in a treatment plate (plate T). Twenty microlitres of medium were
removed from each well of the treatment plate and pipetted into the same wells of a white
assay plate. 20 µL of detection reagent was then added to each well of the assay plate,
and after 10 min at room temperature the luminescence was read.
"""


@pytest.mark.parametrize("text, moved, user_words", [
    (LDH_NOTEBOOK, 50.0, ("lysis solution", "Centrifuge")),
    (CYTOKINE_SOP, 100.0, ("LPS",)),
    (REPORTER_METHODS, 20.0, ()),
])
def test_the_cell_plates_work_is_the_users_and_its_move_goes_to_every_well(
        text: str, moved: float, user_words: tuple[str, ...]) -> None:
    protocol = parse_protocol(text)
    first = protocol.instrument[0]
    assert isinstance(first, DispenseStep)
    assert first.from_layout and first.target == "all"  # each well its own supernatant
    assert first.volume_ul == pytest.approx(moved)
    manual = " ".join(step.text for step in protocol.manual)
    for word in user_words:
        assert word in manual
        assert not any(word.lower() in getattr(s, "reagent", "").lower()
                       for s in protocol.instrument)


@pytest.mark.parametrize("sentence, aliases", [
    ('Cells grow in a 96-well culture plate (the "cell plate").',
     {"role:culture": "role:cell"}),
    ("Keep the dilutions in a polypropylene plate [dilution plate] on ice.",
     {"role:polypropylene": "role:dilution"}),
    ("Spin a clear plate (the assay plate) and put it aside.", {"at:13": "role:assay"}),
])
def test_a_plate_renamed_in_brackets_is_one_plate(sentence: str, aliases: dict) -> None:
    assert plate_aliases(sentence) == aliases


@pytest.mark.parametrize("destination, generic", [
    ("into the matching wells of a fresh flat-bottom assay plate", True),
    ("to the corresponding wells of the coated ELISA plate, do not touch the cells", True),
    ("into the same wells of a new plate", True),
    ("into the standard wells of the assay plate", False),
    ("into columns 1-2 of the assay plate", False),
])
def test_a_destination_of_only_plate_words_names_no_wells(destination: str,
                                                          generic: bool) -> None:
    assert names_no_wells(destination) is generic
