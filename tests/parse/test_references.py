"""Steps that refer to numbered steps (issue 13): "repeat steps 2-3", "repeat step 3 twice",
"for 2 more washes, steps 7 and 8 are repeated"; a repeat over columns is no repeat in time."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

HEAD = ("Assay\n\n1. Add 100 µL of sample to each well.\n2. Incubate 30 min at 37 °C.\n"
        "3. Add 50 µL of reagent to each well.\n")


def _ops(text: str) -> list[tuple]:
    steps = parse_protocol(HEAD + text + "\n9. Read at 450 nm.").instrument
    return [(s.op, getattr(s, "volume_ul", None) or getattr(s, "duration_s", None))
            for s in steps]


@pytest.mark.parametrize("reference, times", [
    ("4. Repeat steps 2-3.", 1),
    ("4. Repeat steps 2 and 3 twice.", 2),
    ("4. Steps 2 to 3 are repeated 3 times.", 3),
    ("4. For 2 more rounds, step 2 and step 3 are repeated.", 2),
])
def test_repeat_steps_runs_those_steps_again(reference, times):
    once = [("incubate", 1800), ("dispense", 50)]
    assert _ops(reference) == [("dispense", 100), *once, *(once * times), ("read", None)]


def test_a_repeat_over_columns_is_not_a_repeat_in_time():
    ops = _ops("4. Repeat step 3 for all columns of the plate.")
    assert ops.count(("dispense", 50)) == 1


def test_a_reference_to_an_unknown_step_copies_nothing():
    ops = _ops("4. Repeat steps 12-14.")
    assert ops.count(("incubate", 1800)) == 1


COUNTED_WASH = ("1. Add 100 µL of sample to each well and incubate 1 h.\n"
                "2. Aspirate each well and wash, repeating the process three more times for a "
                "total of four washes.\n"
                "3. Add 100 µL of conjugate and incubate 30 min.\n"
                "4. {again}\n5. Read at 450 nm.\n")


@pytest.mark.parametrize("again", [
    "Repeat the aspiration and wash described in step 2.",
    "Repeat the washing as in step 2.",
    "Repeat the wash of step 2.",
    "Repeat the aspiration/wash process from step 2 above.",
    "Repeat step 2.",
])
def test_a_repeat_that_names_the_work_and_its_step_is_that_step_with_its_count(again):
    """The named work is the step's: read apart, "... and wash described in step 2" made a
    wash of its own, and a copied wash lost the count the text gave it (4 washes, not 2)."""
    washes = [s for s in parse_protocol(COUNTED_WASH.format(again=again)).instrument
              if s.op == "wash"]
    assert [w.repeats for w in washes] == [4, 4]


SERA = ("1. Add 100 µL of diluted sera to the wells.\n2. Incubate for 1 h at 37 °C.\n"
        "3. Wash 3 times with 300 µL PBS-T.\n4. {again}\n5. Read at 450 nm.\n")


@pytest.mark.parametrize(("again", "liquid", "volume"), [
    ("Repeat steps 1-3, but add 100 µL of HRP conjugate to every well in place of the sera.",
     "HRP conjugate", 100),
    ("Repeat steps 1-3 with 100 µL of HRP conjugate instead of the sera.", "HRP conjugate", 100),
    ("Repeat steps 1-3 using 50 µL of detection antibody rather than the sera.",
     "detection antibody", 50),
])
def test_a_repeat_with_a_substitute_adds_the_new_liquid_in_place_of_the_old(again, liquid,
                                                                            volume):
    """The conjugate was lost and the sera added twice: the repeat copied the steps as they
    were and dropped the substitute."""
    steps = parse_protocol(SERA.format(again=again)).instrument
    additions = [(s.reagent.split(" (")[0], s.volume_ul) for s in steps if s.op == "dispense"]
    assert additions == [("diluted sera", 100), (liquid, volume)]
    assert [s.op for s in steps] == ["dispense", "incubate", "wash"] * 2 + ["read"]
