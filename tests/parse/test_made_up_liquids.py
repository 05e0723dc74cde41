"""A verbless line that makes a liquid up at a strength in a buffer is bench work, and the
liquid of the next addition that names none.  Cards written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol


@pytest.mark.parametrize("card, liquid", [
    ("1) capture antibody 4 ug/mL in PBS -- 10 mL\n2) 100 uL/well, whole plate\n"
     "3) seal, 4 C overnight\n", "capture antibody"),
    ("- streptavidin-HRP 0.5 ug/ml in 1% BSA\n- 50 ul per well, 30 min RT\n", "streptavidin-HRP"),
    ("a. Lectin (biotinylated), 2 ug/mL in TBS, 6 mL\nb. 50 uL to each well\nc. 1 h at RT\n",
     "Lectin (biotinylated)"),
])
def test_the_made_up_liquid_is_the_next_addition_s(card: str, liquid: str) -> None:
    protocol = parse_protocol(card)
    doses = [s for s in protocol.instrument if isinstance(s, DispenseStep)]
    assert len(doses) == 1 and doses[0].reagent == liquid
    assert any(liquid.split()[0] in m.text for m in protocol.manual)  # listed, not dropped


def test_a_named_addition_keeps_its_own_liquid() -> None:
    card = "1) detection antigen 2 ug/mL in carbonate buffer\n2) 100 uL blocking buffer per well\n"
    doses = [s for s in parse_protocol(card).instrument if isinstance(s, DispenseStep)]
    assert [d.reagent for d in doses] == ["blocking buffer"]
