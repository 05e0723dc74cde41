"""A stated run order of numbered steps ("Run order = 1, 2, 4, 3, 5"): the plate steps run in
that order, each item's steps in theirs (plateflow/parse/run_order.py).  Our own texts."""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.run_order import run_order

EQUALS = """Note: run order = 1, 3, 2, 4 (step 3 was added late and kept its number).

1. Add 50 µL sample to each well.
2. Add 50 µL conjugate to each well and incubate 30 min at RT.
3. Add 10 µL blocking peptide to each well.
4. Read absorbance at 450 nm.
"""

CORRECT_ORDER = """Procedure (the correct order is 2-1-3-4; the sheet numbers them as below)
1) Pipette 100 µL substrate into every well.
2) Pipette 20 µL lysate into every well, incubate 10 min at 37 °C.
3) Incubate 20 min at 37 °C.
4) Read at 405 nm.
"""

ARROWS = """Steps
1. Add 25 µL enzyme per well.
2. Add 25 µL inhibitor per well.
3. Incubate 15 min at room temperature.
4. Add 50 µL substrate per well.
5. Read fluorescence at ex 485 / em 535 nm.

Execution order: 2 -> 1 -> 3 -> 4 -> 5.
"""


def _shape(text: str) -> list[tuple]:
    out: list[tuple] = []
    for step in parse_protocol(text).instrument:
        if isinstance(step, DispenseStep):
            out.append(("dispense", step.reagent.split()[0], step.volume_ul))
        elif isinstance(step, IncubateStep):
            out.append(("incubate", step.duration_s))
        elif isinstance(step, ReadStep):
            out.append(("read",))
    return out


def test_run_order_with_equals() -> None:
    assert _shape(EQUALS) == [("dispense", "sample", 50), ("dispense", "blocking", 10),
                              ("dispense", "conjugate", 50), ("incubate", 1800), ("read",)]


def test_correct_order_with_dashes() -> None:
    assert _shape(CORRECT_ORDER) == [("dispense", "lysate", 20), ("incubate", 600),
                                     ("dispense", "substrate", 100), ("incubate", 1200),
                                     ("read",)]


def test_execution_order_with_arrows_after_the_steps() -> None:
    assert _shape(ARROWS)[:2] == [("dispense", "inhibitor", 25), ("dispense", "enzyme", 25)]
    assert parse_protocol(ARROWS).warnings  # the reordering is said


def test_no_order_stated_or_the_written_one() -> None:
    assert run_order("Run order = 1, 2, 3, 4.") is None
    assert run_order("Order 3 kits, 2 plates and 1 box.") is None
    assert run_order("The run order is 1, 3, 2.") == ([1, 3, 2], 4)
    plain = EQUALS.replace("run order = 1, 3, 2, 4", "order the kit early")
    assert _shape(plain)[1] == ("dispense", "conjugate", 50)
