"""A preparation said of each layout sample ("Dilute each lysate 1:50 ..., then put 100 µL
per well") hands the next addition that names no liquid one liquid per sample: the wells
take their own liquid from the layout, not one reservoir's (parse/read_notes.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol


def first_step(line: str):
    return parse_protocol(f"Assay\n\n1. {line}\n2. Incubate 1 h at room temperature.\n"
                          ).instrument[0]


@pytest.mark.parametrize("line", [
    "Dilute each lysate 1:50 in 50 mM carbonate pH 9.6 (tubes), then put 100 µl per well.",
    "Thaw each extract on ice and add 100 µL per well.",
    "Dilute every supernatant 1:4 in assay diluent; then pipette 50 uL into each well.",
])
def test_each_samples_preparation_gives_the_next_addition_the_layouts_samples(line):
    step = first_step(line)
    assert step.op == "dispense" and step.from_layout
    assert step.target in ("samples", "sample_like")


def test_one_liquid_prepared_for_all_wells_stays_one_reservoir_liquid():
    step = first_step("Dilute the lysate 1:50 in PBS, then put 100 µl per well.")
    assert step.op == "dispense" and not step.from_layout and step.target == "all"


@pytest.mark.parametrize("line", [
    "Pipette 200 µL of each cooled tube into the plate, duplicate wells.",
    "Add 150 uL of each individual mixture to its wells.",
    "Load 100 µL from each reaction vial into the wells.",
])
def test_each_off_plate_reactions_container_is_the_layouts_liquid(line):
    # a reaction made in tubes off the plate: one container per standard or sample
    step = first_step(line)
    assert step.op == "dispense" and step.from_layout and step.target == "sample_like"


def test_one_reaction_mixture_for_every_well_is_a_reservoir_liquid():
    step = first_step("Add 100 µL of the reaction mixture to each well.")
    assert not step.from_layout and step.target == "all"


@pytest.mark.parametrize("line", [
    "Add 100 uL of the cooled reaction mixture from the strips (standards, blanks, samples) "
    "and pipette up and down twice.",
    "Pipette 80 µL of the heated tubes' contents (standards and samples) into the wells.",
    "Transfer 50 uL of the boiled mix from the deep-well block (blanks / calibrators / "
    "unknowns) into the plate.",
])
def test_a_bracket_listing_roles_after_the_liquid_makes_it_the_wells_own(line):
    step = first_step(line)
    assert step.op == "dispense" and step.from_layout and step.target == "sample_like"


@pytest.mark.parametrize("line", [
    "Add 100 µL of detection antibody (diluted in sample diluent) to each well.",
    "Add 100 µL of conjugate to the wells (standards and samples).",
])
def test_a_bracket_that_is_no_role_list_of_the_liquid_leaves_it_a_reservoirs(line):
    step = first_step(line)
    assert not step.from_layout
