"""A destination that lists role wells in several phrases names every role in them.

"to the standard wells and to the sample wells" is "to the standard and sample wells"; a
liquid the text gives to two role groups ("LPS to the standard and control wells") names
both groups (it crashed the reader once: a selection where one role was expected), and
"as well as" joins lists as "and" does.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.model.protocol import DispenseStep
from plateflow.model.selection import WellSelection
from plateflow.parse.parser import parse_protocol


def _dispense(sentence: str) -> DispenseStep:
    protocol = parse_protocol(f"Test assay\n\n1. {sentence}\n2. Read the plate at 450 nm.\n")
    steps = [s for s in protocol.instrument if isinstance(s, DispenseStep)]
    assert len(steps) == 1, steps
    return steps[0]


@pytest.mark.parametrize("sentence", [
    "Add 50 µL of LPS to the standard wells and to the sample wells.",
    "Add 50 µL of LPS to standard wells and sample wells.",
    "Pipette 50 µl LPS into the standard wells, and into the sample wells.",
    "Add 50 µL of LPS to the standard and sample wells.",
])
def test_two_lists_of_standards_and_samples_are_both_roles(sentence: str):
    step = _dispense(sentence)
    assert step.target == "sample_like"
    assert step.reagent == "LPS (standards and samples)"


@pytest.mark.parametrize("sentence", [
    "Add 50 µL of LPS to the standard and control wells.",
    "Add 50 µL of LPS to the standard wells as well as to the control wells.",
    "Dispense 50 uL LPS into control wells and into standard wells.",
])
def test_a_liquid_given_to_two_role_groups_names_both(sentence: str):
    step = _dispense(sentence)
    assert isinstance(step.target, WellSelection)
    assert sorted(step.target.include) == ["controls", "standards"]
    assert step.reagent == "LPS (controls and standards)"


@pytest.mark.parametrize("sentence", [
    "Add 50 µL conjugate to the blank wells as well as the control wells.",
    "Add 50 µL of detection reagent to the standard wells as well as to the sample wells.",
    "Add 100 µL of substrate to the sample wells as well as to the blank wells.",
])
def test_as_well_as_joins_role_lists_of_a_reservoir_reagent(sentence: str):
    step = _dispense(sentence)
    assert isinstance(step.target, WellSelection) and len(step.target.include) == 2
    assert not step.from_layout


_ROLES = ["standard", "sample", "blank", "control", "calibrator", "QC", "unknown"]
_LIQUIDS = ["LPS", "lysate", "conjugate", "assay buffer", "diluent", "stop solution",
            "substrate", "serum", "each standard", "matrix"]
_JOINS = [" and ", " and to the ", ", and to the ", " as well as ", " as well as to the ", None]


@given(liquid=st.sampled_from(_LIQUIDS), first=st.sampled_from(_ROLES),
       second=st.sampled_from(_ROLES), join=st.sampled_from(_JOINS),
       plural=st.booleans())
@settings(max_examples=60, deadline=None)
def test_any_two_role_destination_reads_to_a_dispense(liquid, first, second, join, plural):
    # Whatever the liquid and the roles, the reader gives one dispense (it raised a
    # TypeError for a liquid of its own to two roles), aimed at role wells or a layout liquid.
    wells = "wells" if plural else "well"
    sentence = f"Add 50 µL of {liquid} to the {first} and {second} {wells}." if join is None \
        else f"Add 50 µL of {liquid} to the {first} {wells}{join}{second} {wells}."
    step = _dispense(sentence)
    assert step.volume_ul == 50.0
    assert step.target != [] and step.reagent
