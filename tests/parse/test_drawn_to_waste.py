"""A liquid aspirated from a named well and discarded is a remove from that well
(plateflow/parse/read_emit.py, ``_DRAWN_FROM``), one step even when the discard is said in
the passive ("... is aspirated from G1 and discarded into the trash";
plateflow/parse/read_liquid_out.py), and a series' surplus taken from wells the sentence
names keeps those wells (plateflow/parse/reorder.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

RUN = ("Robot run\n\n1. Add 50 µL of diluent to wells B1-H2.\n"
       "2. Add 100 µL of top standard to wells A1-A2.\n3. {step}\n"
       "4. Read absorbance at 405 nm.\n")


def removes(step: str) -> list[tuple[object, float | None]]:
    steps = parse_protocol(RUN.format(step=step)).instrument
    return [(s.target, s.volume_ul) for s in steps if s.op == "remove"]


@pytest.mark.parametrize("step, wells", [
    ("50 µL is aspirated from G1 and discarded into the trash.", ["G1"]),
    ("The robot aspirates 30 µL from H2 and discards it in the trash.", ["H2"]),
    ("Aspirate 40 µL from B12 and discard it to waste.", ["B12"]),
    ("25 µL are removed from well C3 and discarded to waste.", ["C3"]),
])
def test_a_liquid_drawn_from_a_well_to_waste_is_a_remove_there(step, wells):
    got = removes(step)
    assert len(got) == 1 and got[0][0] == wells


@pytest.mark.parametrize("step, wells", [
    ("Transfer 50 µL from A1 to B1, mix, and so on down to G1. 50 µL is then aspirated from "
     "wells H5 and H6 and discarded to the trash.", ["H5", "H6"]),
    ("Transfer 50 µL from A1 to B1, mix, and so on down to G1. Then 50 µL is aspirated from "
     "G1 and discarded.", ["G1"]),
    ("Transfer 50 µL from A1 to B1, mix, and so on down to G1. Aspirate 50 µL from wells D9 "
     "and E9 and discard it.", ["D9", "E9"]),
])
def test_the_surplus_of_a_series_leaves_the_wells_named(step, wells):
    assert [w for w, _ in removes(step)] == [wells]
