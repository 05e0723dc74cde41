"""A dose series laid out down whole columns is refused on the Opentrons robots with the real
answer (review finding F9).

Sixteen concentrations of a compound, each filling a column of a 384-well plate, are sixteen
liquids the 8-channel pipette draws, one trough each; the OT-2 and the Flex have fewer
troughs.  The refusal said "use fewer reagents", which a dose response cannot do; it now
counts the liquids and the troughs and says that such liquids come from a source plate drawn
by column (which the export does not load), so they go into the plate by hand.
"""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from plateflow.loop import translate
from plateflow.model.layout_io import read_layout
from plateflow.model.outcome import Outcome

_TEXT = ("Add 10 uL of compound dilution to each well as in the layout.\n"
         "Add 20 uL of enzyme to all wells.\n"
         "Read fluorescence at excitation 358 nm, emission 455 nm.\n")


def _layout(tmp_path: Path, doses: int) -> Path:
    """``doses`` concentrations of one compound, one per column from column 3, 16 rows each."""
    rows = ["# plate: 384", "well,role,level,concentration,sample,replicate"]
    rows += [f"{r}{3 + d},sample,,{100 / 3 ** d:.4g},cpd_{d},{i + 1}"
             for d in range(doses) for i, r in enumerate("ABCDEFGHIJKLMNOP")]
    path = tmp_path / "layout.csv"
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("platform", ["opentrons-ot2", "opentrons-flex"])
def test_a_dose_series_in_columns_is_refused_offering_a_source_plate(tmp_path, platform):
    record = translate(_TEXT, read_layout(_layout(tmp_path, 16)), platform=platform)
    assert record.verification is Outcome.REFUSED
    message = record.attempts[-1].error or " ".join(
        f.message for f in record.attempts[-1].findings)
    assert "8-channel pipette" in message
    assert "drawn column by column from a source plate" in message
    counted = re.search(r"\((\d+) such liquids for (\d+) troughs\)", message)
    assert counted and int(counted[1]) > int(counted[2])  # more liquids than troughs
