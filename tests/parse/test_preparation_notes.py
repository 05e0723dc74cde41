"""A preparation said without a verb (a bench card's "Std: 7 pts, 600 -> 9.4 pg/ml", "Samples
1:2 in diluent") is MANUAL work, never dropped."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

STEPS = ("- Add 100 µL of standard or sample per well, 2 h at room temperature.\n"
         "- Wash 4 times with 300 µL wash buffer.\n- Read at 450 nm.\n")


@pytest.mark.parametrize("note", [
    "Std: 7 pts, 600 -> 9.4 pg/ml (1:2 in RD), RD alone = blank.",
    "Standards: 2-fold series, 1000 to 15.6 pg/mL in assay diluent.",
    "Samples 1:2 in RD.",
    "Serum samples 1 : 100 in dilution buffer, all in duplicate.",
])
def test_a_verbless_preparation_is_listed_as_manual(note):
    protocol = parse_protocol("Bench card\n" + note + "\n\n" + STEPS)
    texts = [m.text for m in protocol.manual]
    assert any(note.split()[0].rstrip(":") in t for t in texts), texts
    assert [s.op for s in protocol.instrument] == ["dispense", "incubate", "wash", "read"]


def test_a_time_of_day_is_no_ratio():
    protocol = parse_protocol("Bench card\nStarted 10:30, plate from the fridge.\n\n" + STEPS)
    assert not any("10:30" in m.text for m in protocol.manual)
