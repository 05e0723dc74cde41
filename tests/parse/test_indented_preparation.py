"""A preparation heading whose lines are indented under it ends where a line comes back to
the heading's margin (issue 13): the numbered procedure below it is plate work, its waits
and its read included, though no "Procedure" heading stands above it."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol

_PROCEDURE = ("1. Add 40 ul sample to each well.\n"
              "2. Incubate 10 min at 37 C.\n"
              "3. Add 60 ul stop solution to each well.\n"
              "4. Read at 410 nm.\n")


@pytest.mark.parametrize("preparation", [
    "Buffers (make fresh, keep cold):\n  Assay buffer   50 mM Tris pH 8.0\n"
    "  Stop           1 M Na2CO3\n\n",
    "Solutions:\n    Substrate  5 mM pNP-phosphate in assay buffer, keep dark\n"
    "    Stop       0.2 M NaOH\nSamples: thaw on ice and mix.\n\n",
    "Working buffers:\n\tWash  PBS + 0.05 % Tween\n\tStop  1 M H2SO4\n"
    "Plate: clear, flat-bottom 96 wells.\n\n",
])
def test_the_procedure_below_an_indented_preparation_is_read(preparation):
    text = "Phosphatase activity in lysates\n\n" + preparation + _PROCEDURE
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, DispenseStep, ReadStep]
    assert steps[1].duration_s == 600
    assert steps[3].wavelength_nm == 410


def test_a_preparation_without_indentation_keeps_its_lines():
    text = ("Phosphatase activity in lysates\n\nBuffers:\n"
            "1. Dissolve 0.6 g Tris in 100 ml water.\n"
            "2. Keep the buffer 30 min at 4 C.\n")
    protocol = parse_protocol(text)
    assert protocol.instrument == []
    assert any("Keep the buffer" in step.text for step in protocol.manual)


@pytest.mark.parametrize("preparation", [
    # a before-the-run heading over an indented list
    "Before you start, make these up on the bench:\n - Assay buffer: 50 mM Tris pH 8.0,\n"
    "   kept on ice\n - Stop: 1 M Na2CO3\n\n",
    # a preparation heading over a list at its own margin, then a blank line
    "Reagent preparation:\n- Dilute the substrate to 5 mM in assay buffer.\n"
    "- Keep the stop solution at room temperature.\n\n",
    "Before you begin:\n* thaw the lysates on ice\n* warm the buffer to 37 C for 20 min\n\n",
    "Solutions to make first:\n1) Substrate 5 mM in water\n2) Stop 0.2 M NaOH, 10 mL\n\n",
])
def test_the_paragraphs_after_a_preparation_list_are_read(preparation):
    procedure = ("Take the medium off and add 40 ul sample to each well. Then leave the plate "
                 "10 min at 37 C.\n\nAfter that add 60 ul stop solution to each well and read "
                 "at 410 nm.\n")
    steps = parse_protocol("Phosphatase activity in lysates\n\n" + preparation
                           + procedure).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, DispenseStep, ReadStep]
    assert steps[1].duration_s == 600


def test_a_preparation_list_that_goes_on_after_a_blank_line_stays_preparation():
    text = ("Phosphatase activity in lysates\n\nBefore you begin:\n"
            "- Warm the buffer 20 min at 37 C.\n\n- Keep the substrate 30 min at 4 C.\n")
    protocol = parse_protocol(text)
    assert protocol.instrument == []
    assert any("Keep the substrate" in step.text for step in protocol.manual)
