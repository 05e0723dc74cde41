"""A buffer added to the wells of layout roles is a reservoir addition, not their liquid.

Bead and competitive kits match matrices: "10 µL matrix to the standard and control wells,
10 µL assay buffer to the blank and sample wells" before the standards and samples go in.
Those buffers keep their names (no "(sample)" tag that would make them a sample dispense)
and go to exactly the named roles; a buffer into the blank wells alone stays the blank.
Also: resuspending beads on a shaker is a mix (a shake), whatever its minutes.
"""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ShakeStep
from plateflow.model.selection import WellSelection
from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.additions import addition_target


@pytest.mark.parametrize("sentence, roles", [
    ("Add 10 µL of serum matrix to the background, standard and control wells.",
     ["blanks", "standards", "controls"]),
    ("Pipette 25 µL assay buffer into the blank (zero) and sample wells.", ["blanks", "samples"]),
    ("Dispense 20 µL of diluent into each of the standard wells.", ["standards"]),
])
def test_a_buffer_to_role_wells_is_an_addition_to_those_roles(sentence, roles):
    text = f"1. {sentence}\n2. Add 20 µL of each standard, control or sample to its wells.\n" \
           "3. Incubate 1 h at room temperature.\n4. Read at 450 nm.\n"
    first = parse_protocol(text).instrument[0]
    assert isinstance(first, DispenseStep) and not first.from_layout
    assert "(" not in first.reagent  # named as written: no role tag
    target = first.target
    assert (target.include if isinstance(target, WellSelection) else [target]) == roles
    # the buffer and the samples stay two dispenses in the benchmark form
    bench = to_bench(parse_protocol(text))["instrument"]
    assert [s["op"] for s in bench][:2] == ["dispense", "dispense"]


@pytest.mark.parametrize("reagent, destination", [
    ("assay buffer", "to the blank wells"),  # the blanks' own liquid
    ("diluted serum", "to the sample wells"),  # a sample by another name
    ("detection antibody", "to the standard and sample wells"),  # not buffer-like
    ("standard diluent", "to the standard wells"),  # names a sample-like word
])
def test_what_is_no_buffer_addition(reagent, destination):
    assert addition_target(reagent, destination) is None


@pytest.mark.parametrize("sentence, kind, seconds", [
    ("Add 150 µL of reading buffer to all wells and resuspend the beads on a plate shaker "
     "for 5 minutes.", ShakeStep, 300),
    ("Resuspend the microspheres on the plate shaker for 2 min at 800 rpm.", ShakeStep, 120),
    ("Resuspend the beads on an orbital shaker for 10 minutes.", ShakeStep, 600),
    ("Resuspend the beads on the shaker for 10 minutes at 37 °C.", IncubateStep, 600),
])
def test_resuspending_on_a_shaker_is_a_mix(sentence, kind, seconds):
    text = f"1. Add 50 µL of beads to all wells.\n2. Wash 3 times.\n3. {sentence}\n" \
           "4. Read the plate.\n"
    steps = [s for s in parse_protocol(text).instrument if isinstance(s, ShakeStep | IncubateStep)]
    assert len(steps) == 1 and isinstance(steps[0], kind) and steps[0].duration_s == seconds
