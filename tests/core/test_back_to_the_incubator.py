"""'Return the plate to the incubator' in a cell assay: the cell-culture incubator at 37 °C.

The parser records a bare incubator as ``IncubateStep.atmosphere == "incubator"`` (see
the proposal in the cells helper's report); these tests build the structured steps.
"""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.commands import Pause, TempPlateOn
from plateflow.model.layout import default_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol

CELLS = [{"liquid": "medium", "volume_ul": 100, "on": "cells", "how": "seeded",
          "target": "all"}]


def _compile(steps, starts=(), platform="bioforge"):
    protocol = StructuredProtocol.model_validate({"plate_start": list(starts),
                                                  "instrument": steps})
    return compile_protocol(protocol, default_layout(), load_platform(platform))


def _incubation(named: str, temperature=None, hours=24):
    step = {"op": "incubate", "duration_s": hours * 3600, "atmosphere": named}
    if temperature is not None:
        step["temperature_c"] = temperature
    return step


ADD = {"op": "dispense", "reagent": "compound", "volume_ul": 20}


@pytest.mark.parametrize("platform", ["bioforge", "opentrons-ot2"])
@pytest.mark.parametrize("named", ["incubator", "CO2 incubator", "5% CO2"])
def test_cells_go_back_at_37_when_no_temperature_is_stated(platform, named):
    sequence = _compile([ADD, _incubation(named)], CELLS, platform)
    pauses = [c for c in sequence.commands if isinstance(c, Pause) and c.step == 1]
    assert len(pauses) == 1 and "at 37 °C for 24 h" in pauses[0].message
    lines = [a for a in sequence.assumptions if a.parameter == "temperature_c" and a.step == 1]
    assert len(lines) == 1 and "37 °C" in lines[0].message
    assert not any(isinstance(c, TempPlateOn) for c in sequence.commands)


def test_a_stated_temperature_is_kept():
    sequence = _compile([ADD, _incubation("incubator", temperature=33)], CELLS)
    pause = next(c for c in sequence.commands if isinstance(c, Pause) and c.step == 1)
    assert "at 33 °C" in pause.message
    assert not any(a.parameter == "temperature_c" and a.step == 1
                   for a in sequence.assumptions)


def test_an_earlier_co2_step_makes_it_a_cell_assay():
    steps = [ADD, _incubation("5% CO2", temperature=37), ADD,
             _incubation("incubator", hours=2)]
    sequence = _compile(steps)
    pause = [c for c in sequence.commands if isinstance(c, Pause) and c.step == 3]
    assert len(pause) == 1 and "at 37 °C for 2 h" in pause[0].message


def test_a_bare_incubator_without_cells_stays_on_the_deck():
    sequence = _compile([ADD, _incubation("incubator", temperature=37, hours=1)])
    assert not any(isinstance(c, Pause) and "incubator" in c.message
                   for c in sequence.commands)
    assert any(isinstance(c, TempPlateOn) and c.temperature_c == 37
               for c in sequence.commands)


@pytest.mark.parametrize("sentence", [
    "Return the plate to the incubator for 24 h.",
    "Put the plate back into the incubator for 24 hours.",
    "Place the plate in an incubator for 24 h.",
])
def test_the_bare_word_is_read_from_the_text(sentence):
    from plateflow.parse import parse_protocol

    text = ("Cells were seeded the day before in 100 µL medium per well.\n"
            "1. Add 10 µL of compound to each well.\n"
            f"2. {sentence}\n3. Add 10 µL of resazurin to each well.\n"
            "4. Incubate 2 h at 37 °C.\n5. Read fluorescence (ex 560 nm, em 590 nm).\n")
    steps = parse_protocol(text).instrument
    back = next(s for s in steps if s.op == "incubate" and s.atmosphere)
    assert "incubator" in back.atmosphere.lower() and back.duration_s == 86400
