"""The full 96-well layout the export tests plan on: seven calibrant levels and a blank in
duplicate down columns 1-2, forty samples in duplicate across columns 3-12."""

from __future__ import annotations

from plateflow.model.layout import PlateLayout, WellAssignment, WellRole

ROWS = "ABCDEFGH"


def full_plate_layout() -> PlateLayout:
    wells = [WellAssignment(well=f"{r}{c}", role=WellRole.CALIBRANT, level=i + 1)
             for i, r in enumerate(ROWS) for c in (1, 2)]
    wells += [WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE,
                             sample=f"S{(c - 3) * 4 + i // 2 + 1}")
              for c in range(3, 13) for i, r in enumerate(ROWS)]
    return PlateLayout(wells=wells, name="full plate")
