"""What the plate went through before the run, said after its start ("... seeded the day
before. Incubated overnight at 37 °C, 5% CO2."), is no step of the run."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

RUN = ("2. Remove the medium from the wells.\n3. Add 100 µL of compound per plate map to each "
       "well.\n4. Incubate 48 h at 37 °C, 5% CO2.\n5. Add 20 µL resazurin to each well.\n"
       "6. Read fluorescence (Ex 560 nm, Em 590 nm).\n")


@pytest.mark.parametrize("history", [
    "Incubated overnight at 37 C, 5% CO2.",
    "Then grown for 24 h at 37 °C in the CO2 incubator.",
    "Kept overnight in the incubator (37 °C, 5% CO2).",
])
def test_the_plates_history_is_no_incubation_of_the_run(history):
    text = ("SOP\n1. Cells (5000 per well in 100 µL medium) were seeded the day before in "
            f"columns 1-5. {history}\n" + RUN)
    protocol = parse_protocol(text)
    incubations = [s for s in protocol.instrument if s.op == "incubate"]
    assert len(incubations) == 1 and incubations[0].duration_s == 48 * 3600
    assert protocol.plate_start
    assert any(history.split()[0] in m.text for m in protocol.manual)


def test_an_incubation_in_another_item_is_a_step():
    text = ("SOP\n1. Cells were seeded the day before in 100 µL medium.\n"
            "2. Incubated 1 h at 37 °C.\n" + RUN)
    assert len([s for s in parse_protocol(text).instrument if s.op == "incubate"]) == 2
