"""Protocols and layouts written for the verification tests (shared by its test files)."""

from __future__ import annotations

from plateflow.loop import translate
from plateflow.loop.outcome import record_outcome
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole

GOOD = """Sandwich ELISA for a test cytokine with capture antibody pre-coated strips.
1. Add 100 µL of standard or sample to each well.
2. Incubate for 2 hours at room temperature.
3. Wash the wells 4 times with 300 µL of wash buffer.
4. Add 100 µL of HRP-conjugated detection antibody to each well.
5. Incubate for 1 hour at room temperature.
6. Wash the wells 4 times with 300 µL of wash buffer.
7. Add 100 µL of TMB substrate to each well.
8. Incubate for 15 minutes at room temperature in the dark.
9. Add 50 µL of stop solution to each well.
10. Read the absorbance at 450 nm.
"""


def sample_layout() -> PlateLayout:
    """Three calibrant levels (A1-A3), three samples (B1-B3) and a blank (C1)."""
    wells = [WellAssignment(well=f"A{i}", role=WellRole.CALIBRANT, level=i) for i in (1, 2, 3)]
    wells += [WellAssignment(well=f"B{i}", role=WellRole.SAMPLE, sample=f"S{i}")
              for i in (1, 2, 3)]
    wells.append(WellAssignment(well="C1", role=WellRole.BLANK))
    return PlateLayout(wells=wells)


def run(text: str, plate: PlateLayout | None = None, **kw):  # noqa: ANN201, ANN003
    """Translate offline in one attempt: (outcome, check ids, record)."""
    record = translate(text, plate or sample_layout(), attempts=1, **kw)
    final = record.final
    checks = {f.check for f in final.findings} if final else set()
    return record_outcome(record), checks, record

