"""The plate the text works in against the run's plate: a text that names only 384-well
plates is not run in a 96-well plate (the export would load the wrong labware, and every
volume would be judged against the wrong wells).

A text may name several formats (a 96-well dilution plate, a 384-well assay plate); the run
is refused only when its plate is none of them.
"""

from __future__ import annotations

from plateflow.model.layout import PlateLayout
from plateflow.parse.wells import PLATE_SIZE
from plateflow.validate.findings import Finding, Location

CHECK = "plate.format"


def check_plate_format(text: str, layout: PlateLayout) -> list[Finding]:
    """An error when the text names plate formats and the run's plate is none of them."""
    named = [(int(m.group(1)), m) for m in PLATE_SIZE.finditer(text)]
    if not named or layout.plate.size in {size for size, _ in named}:
        return []
    size, first = named[0]
    line = text.count("\n", 0, first.start()) + 1
    return [Finding(
        criterion="parameter_accuracy", severity="error", check=CHECK,
        location=Location(line=line),
        message=f"the text works in a {size}-well plate ('{first.group(0)}'), and the run's "
                f"plate is a {layout.plate.size}-well plate",
        fix=f"run it on the text's plate (--plate {size}, with a layout of that plate), or "
            "correct the plate the text names")]
