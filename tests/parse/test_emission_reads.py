"""Reads through emission filters and step tables with a wells column (issue 13): a
luminescence read's wavelength is its emission filter ("donor luminescence, 450 nm
emission"), never a reference; two reads written as two steps stay two; the mode comes
from the assay's words (BRET is luminescence, TR-FRET fluorescence); a step table's
"Wells" column aims its row; a cell harvest's wash is tube work."""

from __future__ import annotations

import pytest

from plateflow.model.render import step_text
from plateflow.parse import parse_protocol
from plateflow.parse.read_steps import build_read, read_mode

HEAD = "Add 90 µL of cell suspension to each well.\nIncubate 1 h at 37 °C.\n"


def _reads(text: str) -> list[tuple]:
    return [(s.mode, s.wavelength_nm, s.emission_nm, tuple(s.reference_nm))
            for s in parse_protocol(text).instrument if s.op == "read"]


@pytest.mark.parametrize("clause, emission", [
    ("Read donor luminescence, 450 nm emission (450/80 BP).", 450.0),
    ("Measure the luminescence through the 610 nm (emission) filter.", 610.0),
    ("Record BRET luminescence, em 535 nm.", 535.0),
])
def test_an_emission_filter_of_a_luminescence_read(clause, emission):
    step, named = build_read(clause)
    assert named and step.mode == "luminescence" and step.emission_nm == emission


@pytest.mark.parametrize("text, mode", [
    ("read BRET at 450 nm and 610 nm emission", "luminescence"),
    ("NanoBRET donor signal, emission 460 nm", "luminescence"),
    ("read TR-FRET, emission 620 nm", "fluorescence"),
    ("read fluorescence, excitation 485 nm emission 535 nm", "fluorescence"),
    ("luminescence through a 560 nm emission filter", "luminescence"),
])
def test_the_mode_comes_from_the_assay_words(text, mode):
    assert read_mode(text) == mode


@pytest.mark.parametrize("reads", [
    "Read the donor luminescence at 450 nm emission.\nRead the acceptor luminescence at "
    "610 nm emission.\n",
    "- read donor luminescence, emission 460 nm\n- read acceptor luminescence, emission 618 nm\n",
    "Measure luminescence (emission 450 nm). Then measure luminescence (emission 610 nm).\n",
])
def test_two_reads_written_as_two_steps_stay_two(reads):
    found = _reads(HEAD + reads)
    assert [r[0] for r in found] == ["luminescence", "luminescence"]
    assert len({r[2] for r in found}) == 2


def test_a_luminescence_read_has_no_reference():
    found = _reads(HEAD + "Measure luminescence at 460 nm (donor) and 618 nm (acceptor).\n")
    assert found == [("luminescence", 460.0, 460.0, ())]


TABLE = """| Step | What | Volume | {wells} | Conditions |
|------|------|--------|-------|------------|
| 1 | Cell suspension | 80 µL | all wells | - |
| 2 | Test compound | 10 µL | {a} | - |
| 3 | Vehicle | 10 µL | {b} | - |
| 4 | Incubate | - | - | 1 h, 37 °C |
| 5 | Equilibrate to room temperature | - | - | 10 min |
| 6 | Read luminescence | - | - | 1 s per well |
"""


@pytest.mark.parametrize("wells, a, b, counts", [
    ("Wells", "columns 1-10", "columns 11-12", (80, 16)),
    ("Target", "rows A-F", "rows G-H", (72, 24)),
    ("Well(s)", "A1-D12", "E1-H12", (48, 48)),
    ("Destination wells", "row A", "rows B-C", (12, 24)),
])
def test_a_wells_column_aims_its_row(wells, a, b, counts):
    steps = parse_protocol(TABLE.format(wells=wells, a=a, b=b)).instrument
    dispenses = [s for s in steps if s.op == "dispense"]
    assert [len(s.target) for s in dispenses[1:]] == list(counts)
    incubations = [s for s in steps if s.op == "incubate"]
    assert [i.duration_s for i in incubations] == [3600.0, 600.0]


@pytest.mark.parametrize("sentence", [
    "Harvest the cells by trypsinisation, wash once and resuspend in medium.",
    "Spin the cells down, wash twice with PBS and count them.",
    "Collect the pellet after centrifugation, wash it with PBS and resuspend.",
])
def test_the_wash_of_a_cell_harvest_is_tube_work(sentence):
    steps = parse_protocol(sentence + "\n" + HEAD + "Read luminescence.\n").instrument
    assert [s.op for s in steps] == ["dispense", "incubate", "read"]


def test_a_harvest_from_the_plate_keeps_its_wash():
    steps = parse_protocol(HEAD + "Harvest the supernatant from the plate, then wash the wells "
                           "twice with 100 µL PBS.\nRead luminescence.\n").instrument
    assert [s.op for s in steps].count("wash") == 1


@pytest.mark.parametrize("head, read, mode", [
    ("NanoBRET target engagement assay", "Measure the donor emission at 460 nm.", "luminescence"),
    ("Luciferase BRET assay", "Record emission at 535 nm and at 475 nm.", "luminescence"),
    ("Calcein uptake assay", "Measure emission at 520 nm.", "fluorescence"),
    ("NanoBRET assay", "Read fluorescence, emission 520 nm.", "fluorescence"),
])
def test_an_emission_filter_alone_takes_the_mode_of_the_assay(head, read, mode):
    text = f"{head}\nAdd 90 µL of cells to each well.\nAdd 10 µL of substrate.\n{read}\n"
    assert [r[0] for r in _reads(text)] == [mode]


def test_a_wells_column_naming_groups():
    text = ("| Step | Reagent | Volume | Wells |\n|---|---|---|---|\n"
            "| 1 | Standard | 50 µL | standards |\n| 2 | Assay buffer | 50 µL | blanks |\n"
            "| 3 | Conjugate | 50 µL | all |\n| 4 | Substrate | 100 µL | whole plate |\n")
    targets = [s.target for s in parse_protocol(text).instrument if s.op == "dispense"]
    assert targets == ["standards", "blanks", "all", "all"]


@pytest.mark.parametrize("sentence, first, others", [
    ("Read the plate on an HTRF reader (excitation 337 nm, emission 620 and 665 nm).", 620,
     [665]),
    ("Read fluorescence (ex 320 nm, em 615 nm and 665 nm).", 615, [665]),
    ("Measure time-resolved fluorescence, excitation 340 nm, emission 495 nm and 520 nm.",
     495, [520]),
    ("Measure luminescence at 460 nm (donor) and 618 nm (acceptor).", 460, [618]),
    ("Record BRET luminescence, em 450 nm and 610 nm.", 450, [610]),
])
def test_a_two_channel_read_holds_its_second_filter(sentence, first, others):
    """A TR-FRET/HTRF or BRET read through two emission filters kept the first and said the
    second only as a warning: the 665/620 ratio cannot be computed from one channel, so the
    read holds every filter (``extra_emission_nm``) and structured.txt names them all."""
    read = parse_protocol(f"Assay\n\nAdd 5 µL of sample to each well.\n{sentence}\n"
                          ).instrument[-1]
    assert read.emission_nm == first
    assert read.extra_emission_nm == others
    assert not any("emission filter" in w for w in read.warnings)
    assert f"{others[0]} nm" in step_text(read)
