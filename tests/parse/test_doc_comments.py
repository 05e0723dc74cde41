"""An online document pasted with its comment thread: the comments ("[a]Ana Silva: ...") and
their markers in the text are no steps; "reseal" closes the plate as "seal" does."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.struck import blank_doc_comments

_BODY = ("IL-8 ELISA\n\n1. Add 100 µL of standard or sample per well.[a]\n"
         "2. Incubate 2 h at room temperature.[b]\n"
         "3. Wash 4 times with 300 µL of wash buffer.\n"
         "4. Read at 450 nm.\n\n")


@pytest.mark.parametrize("thread", [
    "[a]Ana Silva: we used 50 last time\n[b]Jo Park: add 5 washes after this? - Resolved\n",
    "[a] Ana Silva: pipette 200 µL into A1 instead?\n[b] Jo: incubate 1 h at 37 °C next time\n",
    "[a]Ana: read at 570 nm too\n[b]Jo Park-Lee: wash 3 times only\n",
])
def test_a_pasted_comment_thread_adds_no_steps(thread):
    ops = [s.op for s in parse_protocol(_BODY + thread).instrument]
    assert ops == ["dispense", "incubate", "wash", "read"]


def test_blanking_keeps_the_offsets():
    text = _BODY + "[a]Ana Silva: we used 50 last time\n"
    blanked = blank_doc_comments(text)
    assert len(blanked) == len(text) and "Ana Silva" not in blanked and "[a]" not in blanked


def test_a_list_lettered_a_b_is_no_comment_thread():
    """No marker of the text cites "[a]": it is a list item, kept."""
    text = "Assay\n\n[a] Add 100 µL of sample to each well.\n[b] Read at 450 nm.\n"
    assert blank_doc_comments(text) == text


@pytest.mark.parametrize("sentence", [
    "Add 100 uL of conjugate to each well, reseal, 1 hr room temp, shaker 500 rpm.",
    "Add 100 µL of conjugate to each well, reseal and incubate 1 h at RT on the shaker at 500 rpm.",
])
def test_reseal_between_an_addition_and_its_wait_closes_the_plate(sentence):
    steps = parse_protocol("Assay\n\n" + sentence + "\n").instrument
    assert [s.op for s in steps][:2] == ["dispense", "incubate"]
    assert steps[1].shake_rpm == 500


def test_resealing_strips_in_their_pouch_is_bench_work():
    text = "Assay\n\nAdd 100 µL of sample to each well.\nReseal the unused strips in the pouch.\n"
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense"]
