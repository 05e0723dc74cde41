"""What the plate holds before the run: seeded cells, a pre-coated plate, a by-hand fill.

Own sentences in several wordings (and German, French, Spanish) for each way a text says
that a person already put something on the plate; the reader records a PlateStart and
then reads "remove the medium" as plate work.
"""

from __future__ import annotations

import pytest

from plateflow.model.plate_start import PlateStart
from plateflow.model.protocol import DispenseStep, RemoveStep, StructuredProtocol
from plateflow.model.render import render_tagged
from plateflow.parse import parse_protocol
from plateflow.parse.plate_start import read_start

TAIL = ("1. Aspirate the medium from the wells.\n2. Add 100 µL of test medium to each well.\n"
        "3. Incubate 24 h at 37 °C.\n4. Read absorbance at 570 nm.\n")


@pytest.mark.parametrize(("sentence", "liquid", "on", "volume"), [
    ("Cells were seeded at 10,000/well the day before in 100 uL medium.", "medium", "cells",
     100),
    ("The previous day, HeLa cells had been plated in 150 µL of complete medium per well.",
     "complete medium", "HeLa cells", 150),
    ("A549 cells have been seeded in a 96-well plate (5,000 cells/well in 80 µL DMEM).",
     "DMEM", "A549 cells", 80),
    ("Seed the cells in 120 µL growth medium per well the evening before.", "growth medium",
     "cells", 120),
    ("The plate already contains cells in 90 µL of culture medium per well.",
     "culture medium", "cells", 90),
    ("Cells grown overnight in the wells (100 µL RPMI each) were used.", "RPMI", "cells",
     100),
    ("At the start each well of the plate contains Jurkat cells in 100 µL medium.",
     "medium", "Jurkat cells", 100),
    # the cells said to stand in their volume, no verb of seeding
    ("This starts 48 h after transfection (cells are in 100 ul medium per well).", "medium",
     "cells", 100),
    ("The HeLa cells sit in 90 uL of DMEM per well.", "DMEM", "HeLa cells", 90),
    ("Cells are growing in 100 uL per well.", "medium", "cells", 100),
    ("Each well holds 100 uL of culture medium with cells.", "culture medium", "cells", 100),
])
def test_seeded_cells_are_the_plate_start(sentence, liquid, on, volume):
    protocol = parse_protocol("Viability assay\n\n" + sentence + "\n" + TAIL)
    assert len(protocol.plate_start) == 1, protocol.plate_start
    start = protocol.plate_start[0]
    assert (start.liquid, start.on, start.volume_ul) == (liquid, on, volume)
    assert start.line == 3 and start.how == "seeded"
    # the medium on the cells is plate work now, not preparation
    assert isinstance(protocol.instrument[0], RemoveStep)
    assert not any("Aspirate" in m.text for m in protocol.manual)
    assert not any(isinstance(s, DispenseStep) and "cell" in s.reagent.lower()
                   for s in protocol.instrument)


@pytest.mark.parametrize(("text", "on", "volume"), [
    ("Zellviabilität mit Resazurin\n\nDie Zellen wurden am Vortag mit 10.000 Zellen pro "
     "Vertiefung in 100 µL Medium ausgesät.\n1. Entfernen Sie das Medium aus den "
     "Vertiefungen B2-G11.\n2. Geben Sie 100 µL Verdünnungen in jede Vertiefung.\n"
     "3. Inkubieren Sie die Platte 24 Stunden bei 37 °C.\n4. Messen Sie die Extinktion bei "
     "570 nm.\n", "cells", 100),
    ("Viabilité cellulaire\n\nLes cellules ont été ensemencées la veille à 10 000 cellules "
     "par puits dans 100 µL de milieu.\n1. Aspirez le milieu des puits.\n2. Ajoutez 100 µL "
     "de dilutions dans chaque puits.\n3. Incubez la plaque pendant 24 heures à 37 °C.\n"
     "4. Mesurez l'absorbance à 570 nm.\n", "cells", 100),
    ("Viabilidad celular\n\nLas células se sembraron el día anterior a 10.000 células por "
     "pocillo en 100 µL de medio.\n1. Aspire el medio de los pocillos.\n2. Añada 100 µL de "
     "diluciones a cada pocillo.\n3. Incube la placa durante 24 horas a 37 °C.\n4. Mida la "
     "absorbancia a 570 nm.\n", "cells", 100),
])
def test_seeded_cells_in_german_french_and_spanish(text, on, volume):
    protocol = parse_protocol(text)
    assert [(s.on, s.volume_ul, s.liquid) for s in protocol.plate_start] == [
        (on, volume, "medium")]
    assert isinstance(protocol.instrument[0], RemoveStep)


def test_the_wells_a_start_names_are_its_target():
    start = read_start("Cells were seeded in wells B2-G11 the day before in 100 µL medium.")
    assert start is not None and len(start.target) == 60 and start.target[0] == "B2"
    assert read_start("Cells were plated yesterday in 100 µL medium in the sample wells."
                      ).target == "samples"


@pytest.mark.parametrize(("sentence", "on"), [
    ("Use the pre-coated 96-well plate supplied with the kit.", "coating"),
    ("Plate: pre-coated anti-IL-8 strips.", "anti-IL-8"),
    ("The plates were coated with 2 µg/mL capture antibody overnight and blocked the day "
     "before.", "capture antibody"),
    ("Our strips come precoated with streptavidin.", "streptavidin"),
])
def test_a_pre_coated_plate_is_a_coating_start_without_liquid(sentence, on):
    start = read_start(sentence)
    assert start is not None and start.how == "coated" and start.on == on
    assert not start.holds_liquid() and start.volume_ul is None


@pytest.mark.parametrize("sentence", [
    "Pipette 50 µL of each sample into its wells by hand before starting the run.",
    "Before the robot starts, manually add 50 µL of standards and samples to the plate.",
    "Manually load 50 µL of samples into the wells before placing the plate on the deck.",
])
def test_a_by_hand_fill_before_the_run_is_the_plate_start(sentence):
    start = read_start(sentence)
    assert start is not None and start.how == "by hand" and start.from_layout
    assert start.volume_ul == 50


@pytest.mark.parametrize("sentence", [
    "Cells were grown to 80% confluence in T75 flasks.",  # a flask, not the plate
    "Seed 10,000 cells per well in 100 µL medium.",  # this run seeds them: a dispense
    "Add 100 µL of cell suspension to each well.",
    "Samples were diluted 1:10 the day before.",  # no cells, no plate held
    "Each well now contains 200 µL.",  # what a step left, not the start
    "Add 50 µL of reagent to the wells containing standards and THP-1 cells.",
])
def test_sentences_that_are_no_plate_start(sentence):
    assert read_start(sentence) is None


def test_seeding_in_this_run_stays_a_dispense():
    protocol = parse_protocol("Seeding\n\n1. Seed 10,000 cells per well in 100 µL medium "
                              "into the plate.\n2. Incubate 24 h at 37 °C.\n"
                              "3. Read absorbance at 600 nm.\n")
    assert protocol.plate_start == []
    assert isinstance(protocol.instrument[0], DispenseStep)


def test_the_start_sentence_gives_no_dangling_volume_warning():
    protocol = parse_protocol("Assay\n\nThe plate already contains cells in 100 µL of medium "
                              "per well.\n" + TAIL)
    assert protocol.plate_start and not any("was not read as a step" in w
                                            for w in protocol.warnings)


@pytest.mark.parametrize("start", [
    PlateStart(liquid="medium", volume_ul=100, on="cells", target=["B2", "B3"], line=2),
    PlateStart(liquid="DMEM", volume_ul=75.5, on="HeLa cells", target="samples"),
    PlateStart(on="anti-IL-6", how="coated"),
    PlateStart(volume_ul=50, from_layout=True, how="by hand", target="sample_like"),
])
def test_structured_txt_reads_back_as_the_same_start(start):
    """The plate-setup line of structured.txt is one the parser reads as this start."""
    back = read_start(start.describe())
    assert back is not None
    fields = ("liquid", "volume_ul", "on", "target", "from_layout", "how")
    assert {f: getattr(back, f) for f in fields} == {f: getattr(start, f) for f in fields}
    protocol = StructuredProtocol(plate_start=[start], instrument=[RemoveStep()])
    assert f"- {start.describe()}" in render_tagged(protocol)


@pytest.mark.parametrize("sentence", [
    "Plates were coated overnight at 4 °C with 100 µL per well of capture antibody.",
    "The microplate was coated with 50 µL of 2 µg/mL streptavidin for 2 h at 37 °C.",
    "Wells were coated with antigen (1 µg/mL in carbonate buffer, 100 µL) for 1 h.",
])
def test_a_methods_section_coating_in_the_past_tense_is_a_step(sentence):
    # a methods section tells its own steps in the past tense: no prior word, no start
    assert read_start(sentence) is None
    steps = parse_protocol("Methods\n\n" + sentence).instrument
    assert any(isinstance(s, DispenseStep) for s in steps)


@pytest.mark.parametrize(("line", "liquid", "volume"), [
    ("The assay plate already contains 50 uL of assay buffer per well.", "assay buffer", 50.0),
    ("The plate already holds 25ul kinase buffer per well.", "kinase buffer", 25.0),
    ("The plate already contains 40 μL of substrate mix in every well.", "substrate mix", 40.0),
])
def test_a_start_names_its_liquid_whatever_the_micro_sign(line, liquid, volume):
    # "uL", "ul" and the Greek mu are the micro sign too: the liquid was '' for "50 uL of"
    protocol = parse_protocol(f"Assay\n\n1. {line}\n2. Add 10 µL compound to each well.\n"
                              "3. Read at 450 nm.\n")
    assert [(s.liquid, s.volume_ul) for s in protocol.plate_start] == [(liquid, volume)]
