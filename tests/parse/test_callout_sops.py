"""An SOP in the Nature Protocols manner (issue 13): steps numbered "1|", "CRITICAL" and
"PAUSE POINT" call-outs under them, a "Reagent setup" list before the procedure with the
cells' plate named there ("Cells: HeLa in a black 96-well plate").

The call-outs are remarks, not steps; the numbered list after the reagent list is the
procedure; the plate the reagent list names holds the cells, so emptying and washing them
is plate work from the first step on.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.lines import _LIST_MARK, _note_label
from plateflow.parse.plate_start import read_start
from plateflow.parse.reagents import clean_phrase


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("line, mark", [
    ("1| Add 40 µL of lysis buffer to every well.", "1|"),
    ("12| Read the plate at 560 nm.", "12|"),
    ("  3| Remove the medium by aspiration.", "3|"),
])
def test_a_number_closed_by_a_bar_marks_a_step(line: str, mark: str) -> None:
    match = _LIST_MARK.match(line)
    assert match is not None and match.group("mark").strip() == mark


@pytest.mark.parametrize("line", [
    "CRITICAL  The monolayer lifts off if the buffer hits it directly.",
    "CRITICAL STEP Work quickly so that the wells never dry.",
    "PAUSE POINT  Frozen lysates keep for a month at -80 C.",
    "TROUBLESHOOTING  Low signal: check the substrate lot.",
])
def test_call_outs_in_capitals_are_notes(line: str) -> None:
    assert _note_label(line)


def test_critical_in_a_sentence_is_no_label() -> None:
    assert not _note_label("Critical reagents must be thawed on ice.")


BAR_SOP = """\
Glucose uptake, HepG2 (luminescence)

Reagent setup
Uptake buffer: 10 mM HEPES, 140 mM NaCl, 0.2 % BSA. Prepare on the day.
Cells: HepG2 at 80 % confluence, grown in a white 96-well plate.

1| Aspirate the growth medium and rinse the cells three times with 150 uL uptake buffer.
   CRITICAL  Add the buffer along the wall; the monolayer peels off easily.
2| Add 90 uL uptake buffer and starve the cells for 45 min at 37 C.
3| Add 10 uL of 10 mM tracer and incubate 20 min at 37 C.
   PAUSE POINT  The plate can wait sealed at 4 C overnight.
4| Add 50 uL detection mix to each well and read luminescence.
"""


def test_a_bar_numbered_sop_after_its_reagent_setup_is_read() -> None:
    ops = _ops(BAR_SOP)
    assert [s["op"] for s in ops] == [
        "wash", "dispense", "incubate", "dispense", "incubate", "dispense", "read"]
    assert ops[0]["repeats"] == 3 and ops[0]["volume_ul"] == 150
    assert ops[2]["duration_s"] == 2700 and ops[2]["temperature_c"] == 37
    assert ops[-1]["mode"] == "luminescence"


PAUSED = """\
Reagents
Lysis mix: 0.5 % Triton X-100 in PBS.
Cell line: A549 seeded in a clear 96-well plate.

1| Remove the medium from the wells.
2| Add 60 uL lysis mix and shake the plate for 2 min.
   PAUSE POINT Lysates may be frozen at -20 C for one week.
3| Read the absorbance at 340 nm.
"""


def test_a_pause_point_is_no_step() -> None:
    ops = _ops(PAUSED)
    assert [s["op"] for s in ops] == ["remove", "dispense", "shake", "read"]
    assert all(s.get("duration_s") != 0 for s in ops)


@pytest.mark.parametrize("text", [
    "Cells: 3T3 fibroblasts, day 5, in a black clear-bottom 96-well plate.",
    "Cell line: CHO-K1 in a 384-well plate.",
    "Cultures: primary hepatocytes on a collagen-coated 96-well plate",
])
def test_a_cells_label_naming_the_plate_is_its_start(text: str) -> None:
    start = read_start(text)
    assert start is not None and start.how == "seeded"


@pytest.mark.parametrize("text", [
    "Cells: 3T3 fibroblasts, passage 12.",  # no plate named: not the plate's content
    "Cells were counted in a haemocytometer.",
])
def test_a_cells_label_without_the_plate_is_no_start(text: str) -> None:
    assert read_start(text) is None


@pytest.mark.parametrize("phrase, name", [
    ("100 uL warm, fresh medium", "warm, fresh medium"),
    ("200 µL serum-free, phenol red-free DMEM", "serum-free, phenol red-free DMEM"),
    ("50 uL cold, sterile PBS", "cold, sterile PBS"),
])
def test_adjectives_before_the_liquid_stay_in_its_name(phrase: str, name: str) -> None:
    assert clean_phrase(phrase) == name


def test_a_coating_onto_the_strips_names_no_coat() -> None:
    start = read_start("An anti-IL-8 antibody has been pre-coated onto the strips of the plate.")
    assert start is not None and start.on == "coating"
