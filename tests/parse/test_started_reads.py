"""An instruction that starts a read is that read; its lead time is a limit, never a wait.

"Start the read within 2 min of adding the substrate" was no step at all (the plate was never
read), and "Begin reading no more than 1 min after adding the substrate" became a 0-60 s
incubation before nothing: the read's lead time is how soon it must start (``within_s``).
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.started_steps import started_read

_BEFORE = "Plate assay\n\nAdd 100 uL of sample to each well.\nAdd 50 uL substrate to each well.\n"


def _after(line: str) -> list:
    return parse_protocol(f"{_BEFORE}{line}\n").instrument[2:]


@pytest.mark.parametrize(("line", "within"), [
    ("Start the read within 2 min of adding the substrate.", 120.0),
    ("Begin reading no more than 1 min after adding the substrate.", 60.0),
    ("Start reading within 5 minutes after stopping.", 300.0),
    ("Then begin the fluorescence reading within 1 min of adding the substrate.", 60.0),
    ("Initiate the measurement at 405 nm no later than 3 min after the substrate.", 180.0),
])
def test_a_started_read_with_a_lead_time_is_one_read(line: str, within: float) -> None:
    steps = _after(line)
    assert [s.op for s in steps] == ["read"]  # no wait before it, and the read is there
    assert steps[0].within_s == within


def test_a_started_kinetic_read_is_one_read_of_its_cycles() -> None:
    steps = _after("Start the read: 450 nm, every 5 min for 30 min, 37 C.")
    assert [s.op for s in steps] == ["read"]
    assert (steps[0].wavelength_nm, steps[0].count, steps[0].interval_s) == (450.0, 7, 300.0)


@pytest.mark.parametrize(("clause", "said"), [
    ("Start the read within 2 min of adding X.", "Read within 2 min of adding X."),
    ("Begin the kinetic measurement at once", "Read kinetic at once"),
    ("then start reading", "Read"),
    ("Start the timer.", None),  # no read's noun
    ("Start the reactions by adding 50 uL of substrate", None),
    ("Read at 450 nm", None),
])
def test_started_read(clause: str, said: str | None) -> None:
    assert started_read(clause) == said


def test_after_a_read_the_start_is_a_note_that_limits_it() -> None:
    steps = _after("Read at 450 nm.\nStart the read within 2 min of adding the substrate.")
    assert [s.op for s in steps] == ["read"]
    assert steps[0].wavelength_nm == 450.0 and steps[0].within_s == 120.0
