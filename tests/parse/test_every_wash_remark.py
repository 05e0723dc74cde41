"""How every wash is done, said once in passing - a heading's aside, a note, a remark - gives
each wash of the text that does not say it its volume and liquid."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

_STEPS = ("Add 100 µL of sample to each well.\nIncubate 1 h at RT.\nWash 3 times.\n"
          "Add 100 µL of conjugate to each well.\nIncubate 1 h at RT.\nWash 4 times.\n")


@pytest.mark.parametrize("remark, volume, liquid", [
    ("DETAILED PROCEDURE  (all washes: 100 uL Wash Buffer per well, aspirate completely)",
     100.0, "Wash Buffer"),
    ("Note: every wash = 250 ul PBST.", 250.0, "PBST"),
    ("Procedure (each wash: 300 µL of PBS-T, aspirate to dryness)", 300.0, "PBS-T"),
])
def test_every_wash_said_once_gives_the_washes_their_volume(remark, volume, liquid):
    washes = [s for s in parse_protocol(f"ELISA\n\n{remark}\n{_STEPS}").instrument
              if s.op == "wash"]
    assert [(w.repeats, w.volume_ul, w.reagent) for w in washes] == [
        (3, volume, liquid), (4, volume, liquid)]


def test_a_wash_that_says_its_own_volume_keeps_it():
    text = "ELISA\n\nProcedure (all washes: 300 µL PBS-T)\n" + _STEPS.replace(
        "Wash 4 times.", "Wash 4 times with 400 µL of PBS-T.")
    washes = [s for s in parse_protocol(text).instrument if s.op == "wash"]
    assert [w.volume_ul for w in washes] == [300.0, 400.0]
