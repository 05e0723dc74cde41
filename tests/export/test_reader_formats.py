"""The Flex's on-deck Absorbance Plate Reader takes 96-well plates only: a plate of another
format is read on a bench reader at a pause, whatever the wavelength (opentrons 8.8 refuses
to move a 384-well plate into the reader, so such a script was refused at export)."""

from __future__ import annotations

import pytest

from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.model.layout import default_layout
from plateflow.model.protocol import StructuredProtocol


def _protocol(volume: float, wavelength: float) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "read formats", "instrument": [
        {"op": "dispense", "reagent": "colour reagent", "volume_ul": volume},
        {"op": "read", "wavelength_nm": wavelength}]})


@pytest.mark.parametrize("size, volume, wavelength", [(384, 25, 450), (384, 40, 562),
                                                      (384, 20, 600)])
def test_a_384_well_plate_is_read_at_the_bench(size: int, volume: float,
                                               wavelength: float) -> None:
    result = build_export(_protocol(volume, wavelength), default_layout(size), "opentrons-flex")
    assert not [a for a in result.lowered.actions if isinstance(a, act.Read)]
    pauses = [a.message for a in result.lowered.actions if isinstance(a, act.Pause)
              and "plate reader" in a.message]
    assert pauses and f"{wavelength:g} nm" in pauses[0]
    assert any("takes 96-well plates only, not this 384-well plate" in w
               for w in result.warnings)


def test_a_96_well_plate_is_read_on_the_deck() -> None:
    result = build_export(_protocol(100, 450), default_layout(96), "opentrons-flex")
    assert [a for a in result.lowered.actions if isinstance(a, act.Read)]
