"""A wash written as its cycle (empty, fill with wash liquid, soak) and then counted is one wash
of that many cycles, with the cycle's liquid, volume and soak (plateflow/parse/wash_rounds.py)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import WashStep
from plateflow.parse import parse_protocol

BEFORE = "Add 100 µL of diluted serum to each well.\nIncubate for 1 hour at 37 °C.\n"
AFTER = "\nAdd 100 µL of HRP conjugate to each well.\n"


def ops(text: str) -> list[str]:
    return [s.op for s in parse_protocol(text).instrument]


def only_wash(text: str) -> WashStep:
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["dispense", "incubate", "wash", "dispense"], \
        [s.op for s in protocol.instrument]
    wash = protocol.instrument[2]
    assert isinstance(wash, WashStep)
    return wash


@pytest.mark.parametrize("cycle, repeat, rounds, volume, liquid, soak", [
    ("3. Wash the plate:\n3.1 Flick out the liquid into a sink.\n3.2 Add 250 µL PBS-T to each "
     "well.\n3.3 Soak for 1 min.\n", "3.4 Repeat steps 3.1-3.3 twice.", 3, 250, "PBS-T", 60),
    ("Step 3: Discard the contents of the wells.\nStep 4: Dispense 300 µl of wash buffer into "
     "every well.\nStep 5: Leave for 30 seconds.\n", "Step 6: Repeat steps 3-5 two more times.",
     3, 300, "wash buffer", 30),
    ("Aspirate the wells. Fill each well with 200 µL TBST and let stand for 2 minutes.",
     " Do this 4 times in total.", 4, 200, "TBST", 120),
    ("b) Decant the plate.\nc) Fill the wells with 300 µL PBS.\nd) Soak 1 minute.\n",
     "e) Repeat b-d 2 more times.", 3, 300, "PBS", 60),
    ("5. Empty the wells by inverting the plate.\n6. Pipette 350 µL of TBS into each well.\n",
     "7. Repeat steps 5 and 6 for a total of 5 washes.", 5, 350, "TBS", None),
    ("Remove the solution. Add 200 µl distilled water per well and wait 3 min.",
     " Perform this three times.", 3, 200, "distilled water", 180),
])
def test_a_counted_cycle_is_one_wash(cycle, repeat, rounds, volume, liquid, soak):
    wash = only_wash(BEFORE + cycle + repeat + AFTER)
    assert (wash.repeats, wash.volume_ul, wash.reagent, wash.soak_s) == (
        rounds, volume, liquid, soak)


@pytest.mark.parametrize("cycle", [
    "Flick out the plate. Add 250 µL PBS-T per well. Soak 1 min. ",
    "Aspirate all wells. Dispense 250 µL of PBS-T into each well and leave it for 1 minute. ",
    "Decant. Add 250 µl PBS-T to every well; let sit 1 min. ",
])
def test_cycles_written_out_in_full_are_one_wash(cycle):
    wash = only_wash(BEFORE + cycle * 3 + "Flick out the plate." + AFTER)
    assert (wash.repeats, wash.volume_ul, wash.reagent, wash.soak_s) == (3, 250, "PBS-T", 60)


@pytest.mark.parametrize("text", [
    # a reagent added after an emptying and left to act stays an addition and an incubation
    "Remove the medium. Add 100 µL of blocking buffer to each well. Incubate 10 min at RT.",
    "Aspirate the wells. Add 100 µL of TMB substrate. Incubate 15 min in the dark.",
    # a wait heated or long is no soak, even with a wash liquid
    "Aspirate the wells. Add 100 µL PBS to each well. Incubate 1 h at 37 °C.",
])
def test_an_addition_after_an_emptying_is_no_wash_uncounted(text):
    assert "wash" not in ops(BEFORE + text + AFTER)


def test_a_counted_addition_with_a_long_wait_is_no_wash():
    found = ops(BEFORE + "Remove the medium. Add 100 µL PBS to each well. Incubate 1 h at "
                "37 °C. Repeat twice." + AFTER)
    assert "wash" not in found


def test_repeating_steps_that_are_no_wash_still_copies_them():
    text = ("1. Add 50 µL of sample to each well.\n2. Add 50 µL of conjugate to each well.\n"
            "3. Incubate 1 h.\n4. Repeat steps 2-3 once more.\n5. Read at 450 nm.\n")
    assert ops(text) == ["dispense", "dispense", "incubate", "dispense", "incubate", "read"]


def test_a_counted_wash_named_in_the_heading_is_not_counted_twice():
    text = BEFORE + ("4. Washing\n4.1 Dump the plate.\n4.2 Add 300 µL PBS to each well.\n"
                     "4.3 Repeat steps 4.1-4.2 twice.") + AFTER
    wash = only_wash(text)
    assert wash.repeats == 3


@pytest.mark.parametrize("heading, cycle, rounds, volume, liquid, soak", [
    ("2. Wash 3 times:\n", "2.1 Flick out the liquid.\n2.2 Add 250 µL PBS-T to each well.\n"
     "2.3 Soak for 1 min.\n", 3, 250, "PBS-T", 60),
    ("2. Wash the plate four times, each time as follows:\n", "- Aspirate the wells.\n"
     "- Dispense 300 µL of TBS into each well.\n- Let stand for 30 s.\n", 4, 300, "TBS", 30),
    ("3. Rinse the wells twice in the following way:\n", "a) Decant the plate.\n"
     "b) Fill the wells with 200 µL of wash buffer.\n", 2, 200, "wash buffer", None),
])
def test_a_counted_wash_above_its_spelled_out_cycle_takes_the_cycle(heading, cycle, rounds,
                                                                    volume, liquid, soak):
    wash = only_wash(BEFORE + heading + cycle + AFTER)
    assert (wash.repeats, wash.volume_ul, wash.reagent, wash.soak_s) == (
        rounds, volume, liquid, soak)


def test_a_wash_and_a_later_addition_stay_apart_without_an_introduction():
    found = ops(BEFORE + "Wash 3 times. Aspirate the wells. Add 100 µL of PBS to each well. "
                "Incubate 5 min." + AFTER)
    assert found == ["dispense", "incubate", "wash", "dispense", "incubate", "dispense"]
