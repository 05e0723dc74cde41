"""A step that cites a table whose rows were read is that table's step, read once; "take N µL
from X and transfer it to Y" is one transfer of N µL; a clause that only sets the read's
correction wavelength adds no second read (issue 13: duplicated procedures, steps that refer
to others)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep, TransferStep
from plateflow.parse import parse_protocol

TABLE = """Cytokine ELISA

1. Add 200 uL of top standard to wells A1 and A2.

Table 1 - what the sample wells get

  Rows    Columns   Add
  A-H     3-12      100 uL diluted sample

{step}
3. Incubate 2 h at room temperature.
4. Read at 450 nm.
"""


@pytest.mark.parametrize("step", [
    "2. Add 100 uL of each diluted sample to columns 3 to 12 as in Table 1.",
    "2. Fill the sample wells as shown in Table 1.",
    "2. Pipette the samples according to table 1.",
])
def test_a_step_citing_a_table_is_the_tables_row_read_once(step):
    protocol = parse_protocol(TABLE.format(step=step))
    added = [s for s in protocol.instrument if isinstance(s, DispenseStep)]
    assert [s.volume_ul for s in added] == [200, 100]
    assert any("Table 1" in w for w in protocol.warnings)


def test_a_step_citing_another_table_or_none_stays():
    text = TABLE.format(step="2. Add 50 uL of assay diluent to every well (see Table 3).")
    added = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert sorted(s.volume_ul for s in added) == [50, 100, 200]


@pytest.mark.parametrize("sentence, volume", [
    ("Take 100 uL from row A and transfer it to row B, mix, and so on down to row G.", 100),
    ("Withdraw 25 µL from column 1 and add it to column 2, mix, and continue to column 11.", 25),
    ("Aspirate 50 µl out of A1 and then dispense it into B1.", 50),
])
def test_a_volume_taken_and_moved_by_a_pronoun_is_one_transfer(sentence, volume):
    steps = parse_protocol("Dilution series\n\n1. Add 100 µL of standard to each well.\n"
                           f"2. {sentence}\n3. Read at 450 nm.\n").instrument
    moved = [s for s in steps if isinstance(s, TransferStep)]
    assert len(moved) == 1 and moved[0].volume_ul == volume


@pytest.mark.parametrize("sentence", [
    "Read at 450 nm; set the wavelength correction to 540 nm.",
    "Read OD at 450 nm; set wavelength correction to 540 nm (or subtract 540 nm by hand).",
    "Read at 450 nm, then set the reference to 540 nm.",
])
def test_setting_the_correction_adds_no_second_read(sentence):
    steps = parse_protocol("Plate assay\n\n1. Add 100 µL of TMB to each well.\n"
                           f"2. {sentence}\n").instrument
    reads = [s for s in steps if isinstance(s, ReadStep)]
    assert len(reads) == 1
    assert reads[0].wavelength_nm == 450 and reads[0].reference_nm == [540]
