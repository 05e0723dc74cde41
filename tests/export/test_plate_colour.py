"""The sample plate's colour: a black plate for fluorescence, a white one for luminescence,
or what the protocol says; the scripts load its labware and label it so."""

from __future__ import annotations

import re

import pytest

from plateflow.export import build_export
from plateflow.export.plan import load_export_platform
from plateflow.export.plate_colour import plate_colour, plate_labware
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol

LAYOUT = PlateLayout(name="dye plate", wells=[
    WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample=f"S{c}")
    for c in range(1, 3) for r in "ABCDEFGH"])


def _run(read: dict, title: str = "dye run") -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": title, "instrument": [
        {"op": "dispense", "reagent": "dye", "volume_ul": 100}, {"op": "read", **read}]})


FLUORESCENCE = {"mode": "fluorescence", "excitation_nm": 485, "emission_nm": 520}
LUMINESCENCE = {"mode": "luminescence"}
ABSORBANCE = {"mode": "absorbance", "wavelength_nm": 450}


@pytest.mark.parametrize(("read", "colour"), [(FLUORESCENCE, "black"), (LUMINESCENCE, "white"),
                                               (ABSORBANCE, "clear")])
def test_the_read_decides_where_the_text_names_no_colour(read, colour):
    found = plate_colour(_run(read), LAYOUT)
    assert found.colour == colour
    assert (read["mode"] in found.reason) == (colour != "clear")


@pytest.mark.parametrize(("title", "colour"), [
    ("Seed the cells in a black 96-well clear-bottom plate", "black"),
    ("Use black-walled, clear bottom plates for the assay", "black"),
    ("Transfer to white opaque microplates before reading", "white"),
    ("Add the reagent to a white 384-well plate", "white"),
    ("Read in a clear flat-bottom plate", "clear"),
])
def test_the_protocol_text_decides_over_the_read(title, colour):
    # a luminescence read, but the text says which plate
    found = plate_colour(_run(LUMINESCENCE, title), LAYOUT)
    assert found.colour == colour and "the protocol says" in found.reason


@pytest.mark.parametrize("title", ["A white precipitate forms in the tube",
                                   "Keep the black tips for the stop solution",
                                   "Clear the bench before you start"])
def test_a_colour_word_that_is_not_the_plates_is_ignored(title):
    assert plate_colour(_run(ABSORBANCE, title), LAYOUT).colour == "clear"


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
def test_each_robot_has_labware_for_black_and_white_plates(platform_id):
    backend = load_export_platform(platform_id).backend
    assert backend is not None
    for read, colour in ((FLUORESCENCE, "black"), (LUMINESCENCE, "white")):
        plate = plate_labware(backend, _run(read), LAYOUT)
        assert plate.label == f"sample plate ({colour})"
        assert plate.load_name == backend.plate_colours[colour][96].load_name
    assert plate_labware(backend, _run(ABSORBANCE), LAYOUT) == backend.plates[96]


def test_the_opentrons_definition_is_corning_s_black_and_white_plate_too():
    # why the load name stays: Opentrons defines Corning's solid black and white flat
    # plates with the clear plate's definition (its brand ids and catalogue link)
    from opentrons_shared_data.labware import load_definition
    definition = load_definition("corning_96_wellplate_360ul_flat", 2)
    assert "Black-and-White" in definition["brand"]["links"][0]
    assert {"3915", "3917"} <= set(definition["brand"]["brandId"])


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "pylabrobot-starlet"])
def test_a_fluorescence_script_loads_the_black_plate_and_still_simulates(platform_id):
    result = build_export(_run(FLUORESCENCE), LAYOUT, platform_id, verify=True)
    assert re.search(r"label='sample plate \(black\)'|name='sample plate \(black\)'",
                     result.script)
    assert "a fluorescence read is done in a black plate" in result.script  # deck map
    assert result.replay is not None and result.replay.differences == []
