"""A lettered list that runs past "h" ("(i) ...", "(j) ...") keeps its later items as steps
(plateflow/parse/lines.py, ``late_letter_mark``), and a "read" made by looking at the plate
("by tilting the plate", "by eye") is no reader step (plateflow/parse/visual_reads.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.lines import late_letter_mark

LETTERS = "abcdefghijkl"


def lettered(form: str, count: int, last: str) -> str:
    lines = [form.format(LETTERS[i]) + f" add {10 + i} µL of buffer to each well"
             for i in range(count - 1)]
    return "\n".join(lines + [form.format(LETTERS[count - 1]) + " " + last]) + "\n"


@pytest.mark.parametrize("form", ["({})", "{})", "{}."])
def test_items_after_h_are_steps(form):
    text = lettered(form, 11, "incubate 45 min at 37 °C")
    found = parse_protocol(text).instrument
    assert [s.op for s in found] == ["dispense"] * 10 + ["incubate"]
    assert found[-1].duration_s == 2700


def test_a_letter_out_of_sequence_is_no_mark():
    assert late_letter_mark("(k) a remark", "(i)") is None
    assert late_letter_mark("J. Smith wrote this", "") is None
    assert late_letter_mark("j) next", "(i)") is None
    assert late_letter_mark("(j) next", "(i)") is not None


@pytest.mark.parametrize("read", [
    "Read the agglutination by tilting the plate at 45°.",
    "Read the titre by eye against a white background.",
    "Score the wells visually and read the end point under a microscope.",
])
def test_a_read_by_looking_is_no_reader_step(read):
    text = "Add 50 µL of red cells to each well.\nIncubate 30 min at RT.\n" + read + "\n"
    found = parse_protocol(text)
    assert [s.op for s in found.instrument] == ["dispense", "incubate"]


def test_a_read_with_a_wavelength_is_the_readers():
    text = ("Add 50 µL of substrate to each well.\nIncubate 30 min at RT.\n"
            "Check the colour by eye, then read at 405 nm.\n")
    assert [s.op for s in parse_protocol(text).instrument][-1] == "read"
