"""A reader set up once, apart from the steps, gives the run's reads and waits their settings
(issue 13: blind set m): "ex 485 / em 535" in the set-up makes a bare "read" a fluorescence
read at that pair, and the chamber's temperature is that of the waits in the reader."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep, ReadStep
from plateflow.parse import parse_protocol

_SETUPS = [
    "reader (Spark), before loading:\n  chamber 30 °C, wait until stable\n"
    "  ex 485-20 / em 535-25, top, gain 80\n",
    "Plate reader settings\n\tincubation chamber: 30 C\n\texcitation 485 nm, emission 535 nm\n",
    "Set the reader chamber to 30 °C. Filters: Ex 485 nm / Em 535 nm.\n",
]


@pytest.mark.parametrize("setup", _SETUPS)
def test_the_set_up_reader_gives_the_read_and_its_waits(setup):
    text = (f"Kinetic run\n\n{setup}\nsteps\n- 90 uL substrate mix -> wells\n"
            "- 10 uL enzyme, pipette gently\n- put the plate into the reader, wait 5 min\n"
            "- read the plate every 2 min for 30 min\n")
    steps = parse_protocol(text).instrument
    waits = [s for s in steps if isinstance(s, IncubateStep)]
    reads = [s for s in steps if isinstance(s, ReadStep)]
    assert waits and all(w.temperature_c == 30.0 for w in waits)
    assert reads and all((r.mode, r.excitation_nm, r.emission_nm) == ("fluorescence", 485, 535)
                         for r in reads)


def test_a_read_that_names_absorbance_keeps_it():
    text = ("Reader: ex 485 / em 535 for the second plate only\n\nsteps\n"
            "1. Add 100 µL substrate to each well.\n2. Read the absorbance.\n")
    read = parse_protocol(text).instrument[-1]
    assert read.mode == "absorbance" and read.excitation_nm is None


def test_a_wait_before_the_plate_goes_into_the_reader_keeps_no_temperature():
    text = ("reader, set up first:\n  chamber 37 °C\n  ex 440 / em 480\n\nsteps\n"
            "- 100 uL mix -> wells\n- wait 10 min on the bench\n"
            "- into the reader, equilibrate 5 min\n- read\n")
    waits = [s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]
    assert [w.temperature_c for w in waits] == [None, 37.0]
