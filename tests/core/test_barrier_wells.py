"""Evaporation-barrier wells (a reviewer's finding): the outer ring a text fills with PBS or
water is no assay well.  Without a layout every later plate-wide addition and wash went to
it (the wash sucked the PBS out and refilled it with wash buffer); now they skip it, and the
assumptions say so.  A layout that leaves the ring empty kept it out already; it is said too."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.compile.barrier import BARRIER_SOURCE, barrier_steps
from plateflow.model.commands import Aspirate, Dispense
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole, default_layout
from plateflow.model.platform import load_platform
from plateflow.parse import parse_protocol

STEPS = """2. Add 100 µL of sample to every well.
3. Incubate for 1 hour at room temperature.
4. Wash the plate 3 times with 300 µL wash buffer.
5. Add 100 µL of TMB substrate to all wells and incubate 15 minutes.
6. Read the absorbance at 450 nm.
"""

FILLS = [
    "1. Fill the outer wells with 200 µL PBS to limit evaporation.",
    "1. Pipette 200 µL of sterile water into all edge wells to reduce edge effects.",
    "1. Add 150 µL of PBS to the perimeter wells.",
]


def _wells(sequence, kind, step: int) -> set[str]:
    out: set[str] = set()
    for command in sequence.commands:
        if isinstance(command, kind) and command.step == step:
            place = command.source if kind is Aspirate else command.dest
            out.update(getattr(place, "wells", []))
    return out


def _ring() -> set[str]:
    return {f"{r}{c}" for r in "ABCDEFGH" for c in range(1, 13)
            if r in "AH" or c in (1, 12)}


@pytest.mark.parametrize("fill", FILLS)
def test_without_a_layout_the_ring_gets_nothing_after_its_fill(fill):
    protocol = parse_protocol("Assay\n\n" + fill + "\n" + STEPS)
    sequence = compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    ring = _ring()
    assert _wells(sequence, Dispense, 0) == ring
    for step in range(1, len(protocol.instrument)):
        assert not (_wells(sequence, Dispense, step) | _wells(sequence, Aspirate, step)) & ring
    assert "B2" in _wells(sequence, Dispense, 1)  # the assay wells still get everything
    notes = [a for a in sequence.assumptions if a.source == BARRIER_SOURCE]
    assert len(notes) == 1 and notes[0].step == 0
    assert "evaporation barrier" in notes[0].message and "no later reagent, wash" in \
        notes[0].message


def test_a_layout_that_leaves_the_ring_empty_says_so():
    inner = PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE)
                               for r in "BCDEFG" for c in range(2, 12)])
    protocol = parse_protocol("Assay\n\n" + FILLS[0] + "\n" + STEPS)
    sequence = compile_protocol(protocol, inner, load_platform("bioforge"))
    notes = [a.message for a in sequence.assumptions if a.source == BARRIER_SOURCE]
    assert len(notes) == 1 and "which the layout leaves empty" in notes[0]
    assert not _wells(sequence, Aspirate, 3) & _ring()


@pytest.mark.parametrize("text", [
    # blanks of PBS in two corner wells: assay wells, they take the substrate
    "Assay\n\n1. Add 100 µL of PBS to wells A1 and A12.\n" + STEPS,
    # the ring gets a reagent, not a plain liquid
    "Assay\n\n1. Add 200 µL of capture antibody to the outer wells.\n" + STEPS,
    # a later step names ring wells: they are in use
    "Assay\n\n" + FILLS[0] + "\n" + STEPS + "7. Transfer 50 µL from A1 to B2.\n",
])
def test_what_is_no_barrier(text):
    protocol = parse_protocol(text)
    assert barrier_steps(protocol, default_layout()) == {}


def test_a_layout_that_makes_the_ring_assay_wells_wins():
    protocol = parse_protocol("Assay\n\n" + FILLS[0] + "\n" + STEPS)
    full = PlateLayout(wells=[WellAssignment(well=w, role=WellRole.SAMPLE)
                              for w in default_layout().plate.wells()])
    assert barrier_steps(protocol, full) == {}


def test_the_exported_script_says_the_barrier():
    from plateflow.export import build_export

    protocol = parse_protocol("Assay\n\n" + FILLS[0] + "\n" + STEPS)
    result = build_export(protocol, default_layout(), "opentrons-ot2")
    header = result.script.split('"""')[1]
    assert "evaporation barrier" in header and "A1-A12" in header
