"""A sample matrix listed with layout roles ("cells/std", "standards or plasma", "blank,
standards and serum") is the samples' side of the list: every listed group gets its own
liquid, none is dropped."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.reagents import sample_like_target

TEXT = """\
{line}
Add 10 µL of acceptor mix to each well.
Incubate 1 h at room temperature and read at 665 nm.
"""


@pytest.mark.parametrize("line", [
    "Dispense 10 µL of cells/std per well.",
    "Add 25 µL of standards or plasma to the wells.",
    "Pipette 50 µL of blank, standards and serum into the wells.",
])
def test_the_listed_matrix_is_the_samples(line: str) -> None:
    first = parse_protocol(TEXT.format(line=line)).instrument[0]
    assert first.from_layout and first.target == "sample_like"


@pytest.mark.parametrize("reagent", ["cells", "serum", "culture medium"])
def test_a_matrix_alone_is_no_layout_liquid(reagent: str) -> None:
    assert sample_like_target(reagent) is None
