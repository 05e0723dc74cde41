"""A letter that quotes its methods reads only the quoted passage; a methods sentence whose
subject is a measured volume, with its place fronted ("In each well, 50 µL of X was added")
or other liquids "mixed with" it in the plate, adds each liquid."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.quoted_methods import quoted_methods_only
from plateflow.parse.volume_subjects import volume_subject_first


def _ops(text: str) -> list[tuple]:
    return [(s["op"], s.get("volume_ul") or s.get("duration_s") or s.get("wavelength_nm"))
            for s in to_bench(parse_protocol(text))["instrument"]]


REVIEW = '''\
Referee 1, point 3: please state the volumes used for the luciferase read-out.

Reply: We thank the referee. The revised Methods section now reads:

  "Cells were lysed in 20 µl of passive lysis buffer for 15 min. Of each lysate,
  10 µl was transferred to a white 96-well plate and 50 µl of luciferase substrate
  was added to each well. Luminescence was measured on a GloMax reader."

In addition, the transfection efficiency was added to Table S2, and 5 µl of the
plasmid was added to the mix 10 min before transfection, as now stated.
'''

MAIL = '''\
Hi Sam,

thanks for asking - here is the bit from our paper, copied as is:

"Plates were coated overnight at 4 °C with 100 µL of capture antibody. After three
washes, 100 µL of sample was added to each well and the plates were incubated
for 2 h at room temperature. Absorbance was read at 450 nm."

We added 2 figures about it to the revised manuscript too.
Best regards, Kim
'''

EDITOR = '''\
Dear Editor,

Response to comment 2 of reviewer 3. The paragraph of the manuscript in question:
    “The reaction mix (90 µl per well) was dispensed into a clear 96-well plate,
    10 µl of sample was added to each well, and the absorbance was read at
    340 nm once.”
We also added 200 µl of a new control to the revised figure.
'''


@pytest.mark.parametrize("text, ops", [
    (REVIEW, ["dispense", "dispense", "read"]),
    (MAIL, ["dispense", "incubate", "dispense", "incubate", "read"]),
    (EDITOR, ["dispense", "dispense", "read"]),
])
def test_a_letter_reads_only_its_quoted_methods(text: str, ops: list[str]) -> None:
    steps = to_bench(parse_protocol(text))["instrument"]
    assert [s["op"] for s in steps if s["op"] != "wash"] == ops


def test_the_blanking_keeps_every_offset_and_line() -> None:
    for text in (REVIEW, MAIL, EDITOR):
        out = quoted_methods_only(text)
        assert out != text and len(out) == len(text) and out.count("\n") == text.count("\n")
        assert "added to Table S2" not in out and "revised" not in out


def test_a_protocol_with_a_quote_is_no_letter() -> None:
    protocol = ('1. Add 100 µL of sample to each well.\n'
                '2. Label the plate "assay plate A,\n   second run,\n   50 µL per well".\n'
                '3. Read at 450 nm.\n')
    assert quoted_methods_only(protocol) == protocol
    short = 'Reply to the reviewer: we wrote "100 µL of X was added" in the manuscript.\n'
    assert quoted_methods_only(short) == short


@pytest.mark.parametrize("sentence, liquids", [
    ("In a black 96-well plate, 80 µl of supernatant was mixed with 10 µl of cofactor and "
     "10 µl of reductase.", [80, 10, 10]),
    ("In each well, 50 µL of sample was added.", [50]),
    ("25 µL of lysate were combined with 25 µL of substrate in the wells of the plate.",
     [25, 25]),
])
def test_a_volume_as_the_subject_adds_each_liquid(sentence: str, liquids: list[int]) -> None:
    text = "Lysates were cleared by centrifugation.\n" + sentence + "\nRead at 405 nm.\n"
    assert _ops(text) == [("dispense", v) for v in liquids] + [("read", 405)]


def test_mixing_in_a_tube_and_the_readers_own_order_are_left_alone() -> None:
    tube = "50 µL of stock was mixed with 950 µL of buffer in a tube."
    assert volume_subject_first(tube) == tube
    own = "50 µL of sample was added to each well."
    assert volume_subject_first(own) == own
    gentle = "In each well, 50 µL of X was mixed gently by pipetting."
    assert volume_subject_first(gentle) == gentle
