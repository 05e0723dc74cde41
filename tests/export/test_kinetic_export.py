"""A kinetic read in the exports: reads with delays on the Flex reader, a pause that says
the program and the temperature where a person reads (reviewer F2, F5)."""

from __future__ import annotations

import pytest

from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.model.layout import default_layout
from plateflow.model.protocol import StructuredProtocol

ADD = {"op": "dispense", "reagent": "colour substrate", "volume_ul": 100}


def _protocol(**read: object) -> StructuredProtocol:
    step = {"op": "read", "wavelength_nm": 450, **read}
    return StructuredProtocol.model_validate({"kit_title": "rate", "instrument": [ADD, step]})


def test_the_flex_reader_reads_a_kinetic_program_one_read_at_a_time():
    result = build_export(_protocol(count=5, interval_s=60), default_layout(),
                          "opentrons-flex")
    reads = [a for a in result.lowered.actions if isinstance(a, act.Read)]
    delays = [a for a in result.lowered.actions if isinstance(a, act.Delay)
              and "kinetic read" in a.message]
    assert [r.number for r in reads] == [1, 2, 3, 4, 5]
    assert [d.seconds for d in delays] == [60] * 4
    # one CSV per read: none overwrites another
    names = [line for line in result.script.splitlines() if ".read(export_filename" in line]
    assert len(set(names)) == 5


@pytest.mark.parametrize("platform_id, read, words", [
    ("opentrons-ot2", {"count": 16, "interval_s": 120}, ["16 reads every 120 s"]),
    ("pylabrobot-starlet", {"count": 31, "interval_s": 60, "temperature_c": 37},
     ["31 reads every 60 s", "37 °C"]),
    # the on-deck reader holds no temperature: a heated read goes to the bench reader
    ("opentrons-flex", {"temperature_c": 37}, ["37 °C"]),
])
def test_where_a_person_reads_the_pause_says_the_program(platform_id, read, words):
    result = build_export(_protocol(**read), default_layout(), platform_id)
    pauses = [a.message for a in result.lowered.actions if isinstance(a, act.Pause)
              and "plate reader" in a.message]
    assert pauses and all(w in pauses[0] for w in words)
    assert not [a for a in result.lowered.actions if isinstance(a, act.Read)]
