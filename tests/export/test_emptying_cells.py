"""Wells that hold cells from the plate start are emptied gently: above the monolayer, slowly
(a plain emptying goes close to the bottom, which would scrape adherent cells off)."""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.compile import compile_protocol
from plateflow.export import build_export
from plateflow.export.handling import EMPTYING, EMPTYING_CELLS, handling_table
from plateflow.model.layout import default_layout
from plateflow.model.layout_io import read_layout
from plateflow.model.platform import load_platform
from plateflow.parse import parse_protocol

DATA = Path(__file__).resolve().parents[1] / "core" / "data" / "cell"

SEEDED = [  # a title line first: a start sentence on the first line is read as the title
    "Viability assay\n"
    "Cells were seeded the day before at 10,000 per well in 100 µL medium in wells A1-B12.\n"
    "Remove the medium from wells A1-B12. Add 100 µL of drug dilution to wells A1-B12.",
    "Medium exchange\nHeLa cells already grow in 100 µL DMEM in wells A1-B12 (plated yesterday).\n"
    "Aspirate the medium from wells A1-B12, then add 100 µL of fresh medium to them.",
    "PBS rinse\n"
    "The plate already contains adherent cells in 100 µL culture medium per well (A1-B12), "
    "seeded the previous day.\nRemove the medium from A1-B12 and add 100 µL of PBS to A1-B12.",
]


def _removal_kinds(result) -> set[str]:
    from plateflow.export import actions as act

    return {a.kind for a in result.lowered.actions
            if isinstance(a, act.Aspirate) and a.labware == act.PLATE}


def test_emptying_over_cells_sits_higher_and_draws_slower_than_a_plain_emptying():
    table = handling_table()
    gentle, plain = table.of(EMPTYING_CELLS), table.of(EMPTYING)
    assert gentle.aspirate_height_mm > plain.aspirate_height_mm
    assert gentle.aspirate_rate < plain.aspirate_rate


@pytest.mark.parametrize("text", SEEDED)
def test_a_seeded_start_marks_its_wells_as_over_cells(text):
    protocol = parse_protocol(text)
    sequence = compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    assert set(sequence.over_cells) >= {"A1", "B12"}


def test_a_plate_without_cells_dumps_and_digests_as_before():
    protocol = parse_protocol("Add 100 µL of dye to each well. Read absorbance at 450 nm.")
    sequence = compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    assert sequence.over_cells == [] and "over_cells" not in sequence.model_dump()


def test_the_resazurin_export_empties_the_seeded_wells_gently():
    protocol = parse_protocol((DATA / "resazurin.txt").read_text(encoding="utf-8"))
    layout = read_layout(DATA / "resazurin_layout.csv")
    result = build_export(protocol, layout, "opentrons-ot2")
    assert _removal_kinds(result) == {EMPTYING_CELLS}
    gentle = handling_table().of(EMPTYING_CELLS)
    # rows B-G of column 2 emptied by six nozzles, addressed by the front well G2, off the
    # centre toward the wall (not over the middle of the monolayer)
    assert (f"off_centre_bottom(plate['G2'], {gentle.aspirate_height_mm:g}, "
            f"{gentle.aspirate_wall_offset:g}))") in result.script
    assert "def off_centre_bottom(well, height, fraction):" in result.script
    assert "# emptying_cells" in result.script


def test_the_pylabrobot_export_empties_the_seeded_wells_off_centre():
    protocol = parse_protocol((DATA / "resazurin.txt").read_text(encoding="utf-8"))
    layout = read_layout(DATA / "resazurin_layout.csv")
    script = build_export(protocol, layout, "pylabrobot-starlet").script
    fraction = handling_table().of(EMPTYING_CELLS).aspirate_wall_offset
    assert "offsets=off_centre(" in script and f", {fraction:g}), liquid_height=" in script


def test_plain_emptying_stays_at_the_centre():
    assert handling_table().of(EMPTYING).aspirate_wall_offset is None


SEEDED_BY_THE_RUN = [
    "Viability assay\nAdd 100 µL of HepG2 cells to wells A1-B12 and incubate overnight at "
    "37 °C.\nRemove the medium from wells A1-B12. Add 100 µL of drug dilution to wells A1-B12.",
    "MTT\nHeLa cells were seeded into wells A1-B12 at 5,000 per well in 100 µL of medium and "
    "left to attach overnight at 37 °C.\nThe medium was removed from wells A1-B12.",
    "Reporter assay\nDispense 100 µL of cell suspension into wells A1-B12. Incubate 24 h at "
    "37 °C.\nAspirate the medium from wells A1-B12.",
]


@pytest.mark.parametrize("text", SEEDED_BY_THE_RUN)
def test_wells_the_run_seeds_with_cells_are_over_cells(text):
    """Cells the run itself dispenses settle on the bottom as a seeded start's do: the
    emptying after them is a gentle one."""
    protocol = parse_protocol(text)
    sequence = compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    assert set(sequence.over_cells) >= {"A1", "B12"}


def test_a_cell_lysate_marks_no_well_over_cells():
    protocol = parse_protocol("Caspase assay\nAdd 50 µL of cell lysate to wells A1-B12. "
                              "Incubate 10 min at 37 °C. Read at 460 nm.")
    sequence = compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    assert not sequence.over_cells


def test_medium_without_cells_marks_no_well_over_cells():
    protocol = parse_protocol("Background\nPipette 90 µL of complete medium without cells "
                              "into wells A1-B12. Incubate 1 h at 37 °C. Read at 570 nm.")
    sequence = compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    assert not sequence.over_cells
