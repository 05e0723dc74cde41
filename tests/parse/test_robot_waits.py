"""A robot script's wait word after a clause about the plate ("Plate stays on slot 1, delay
15 min at RT"; plateflow/parse/robot_waits.py) opens a clause of its own: the incubation."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.clauses import split_clauses
from plateflow.parse.robot_waits import opens_timed_wait


def ops(step_line: str) -> list[tuple[str, float | None]]:
    text = ("Robot run\n\n1. Add 50 µL of conjugate to all wells.\n"
            f"2. {step_line}\n3. Read absorbance at 450 nm.\n")
    return [(s.op, getattr(s, "duration_s", None)) for s in parse_protocol(text).instrument]


@pytest.mark.parametrize("line, seconds", [
    ("No shaker needed, the plate stays on slot 2 — just delay 15 min at room temperature.", 900),
    ("Plate remains where it is, delay 10 min at RT.", 600),
    ("The lid stays off – simply wait for 20 min at 25 °C.", 1200),
    ("Leave the tips on; pause 2 h at room temperature.", 7200),
])
def test_a_wait_after_a_clause_about_the_plate_is_an_incubation(line, seconds):
    assert ops(line) == [("dispense", None), ("incubate", seconds), ("read", None)]


def test_an_em_dash_joins_two_clauses():
    assert split_clauses("The plate stays on the deck — wait 15 min at room temperature.") == [
        "The plate stays on the deck", "wait 15 min at room temperature."]


@pytest.mark.parametrize("rest, opens", [
    ("just delay 15 min at room temperature", True),
    ("hold for 1 h at 4 °C", True),
    ("delay 50 µs, integration 400 µs", False),  # a read's setting
    ("delay of the read", False),
])
def test_only_a_wait_word_with_minutes_or_hours_opens_a_wait(rest, opens):
    assert opens_timed_wait(rest) is opens
