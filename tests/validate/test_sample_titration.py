"""A serum titration in the plate: each serum from its own source at 1:100 into column 1,
2-fold across its row.  The layout gives every well its sample and dilution; the verifier
takes the chain's wells as those samples, checks the dilutions, and refuses one trough of
"serum" for wells the layout gives different sera."""

from __future__ import annotations

import pytest
from verify_cases import run

from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.outcome import Outcome

ROWS = "ABCDEFGH"


def _layout() -> PlateLayout:
    wells = []
    for index, row in enumerate(ROWS):
        wells += [WellAssignment(well=f"{row}{col}", role=WellRole.SAMPLE,
                                 sample=f"rabbit{index + 1}", dilution=100 * 2 ** (col - 1))
                  for col in range(1, 7)]
        wells.append(WellAssignment(well=f"{row}7", role=WellRole.CONTROL, sample="no serum"))
        wells.append(WellAssignment(well=f"{row}8", role=WellRole.BLANK))
    return PlateLayout(wells=wells)


def _text(serum: str = "Add 200 µL of each 1:100 serum to column 1 of its row.",
          transfer: str = "100 µL") -> str:
    return f"""Anti-antigen IgG titration (indirect ELISA), antigen-coated plate.
1. Add 100 µL of dilution buffer to columns 2 to 8 of rows A-H.
2. {serum}
3. Take {transfer} from column 1 into column 2, mix 5 times, then 2 into 3 and so on up to
   column 6. After mixing column 6 throw away the {transfer} left in the tips.
4. Incubate 1 h at 37 °C.
5. Wash 4 times with 300 µL of PBS-T.
6. Add 100 µL of HRP anti-rabbit IgG to columns 1 to 7 of rows A-H.
7. Incubate 1 h at 37 °C.
8. Wash 4 times with 300 µL of PBS-T.
9. Add 100 µL of TMB substrate to columns 1 to 8 of rows A-H.
10. Incubate 15 min at room temperature in the dark.
11. Add 50 µL of stop solution to columns 1 to 8 of rows A-H.
12. Read the absorbance at 450 nm.
"""


def test_a_titration_of_each_serum_across_its_row_verifies():
    outcome, checks, record = run(_text(), _layout())
    assert outcome is Outcome.VERIFIED, checks
    serum = record.final.protocol.instrument[1]
    assert serum.from_layout  # each row's own serum, not one trough


@pytest.mark.parametrize("serum", [
    "Add 200 µL of each serum (1:100) into the wells of column 1.",
    "Pipette 200 uL of every 1:100 serum into column 1, one serum per row.",
])
def test_each_serum_said_in_other_words_is_still_the_layouts(serum):
    outcome, checks, record = run(_text(serum=serum), _layout())
    assert record.final.protocol.instrument[1].from_layout
    assert outcome is Outcome.VERIFIED, checks


def test_one_trough_of_serum_for_rows_of_different_sera_is_refused():
    outcome, checks, _ = run(_text(serum="Add 200 µL of diluted serum to column 1."), _layout())
    assert outcome is Outcome.REFUSED
    assert "layout.one_for_many" in checks


def test_a_titration_at_another_factor_than_the_layout_is_refused():
    # 50 µL into 100 µL is a 3-fold series; the layout's dilutions double
    outcome, checks, _ = run(_text(transfer="50 µL"), _layout())
    assert outcome is Outcome.REFUSED
    assert "layout.dilution_level" in checks
