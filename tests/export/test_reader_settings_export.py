"""A read's reader settings (read from the bottom, the second emission filter of a ratio read,
the gain, flashes, integration time) reach every output a person sets the reader from: the
structured line, the compiled ANALYZER_START and the exported scripts' read prompt (a
reviewer's finding: the bottom read was dropped without a word, the others only warnings)."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.export import actions as act
from plateflow.export import build_export
from plateflow.model.commands import AnalyzerStart
from plateflow.model.layout import default_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import ReadStep, StructuredProtocol
from plateflow.model.render import step_text

ADD = {"op": "dispense", "reagent": "detection mix", "volume_ul": 50}
HTRF = {"op": "read", "mode": "fluorescence", "excitation_nm": 337, "emission_nm": 620,
        "extra_emission_nm": [665], "read_from": "bottom", "gain": 80, "flashes": 50}


def _protocol(read: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"kit_title": "ratio", "instrument": [ADD, read]})


def test_settings_are_dumped_only_when_set():
    """Stored protocols and plans stay byte for byte what they were without settings."""
    plain = ReadStep(mode="absorbance", wavelength_nm=450)
    assert not {"read_from", "extra_emission_nm", "gain", "flashes", "integration_s"} & set(
        plain.model_dump())
    assert not {"read_from", "gain"} & set(AnalyzerStart(mode="absorbance").model_dump())
    assert ReadStep.model_validate(_protocol(HTRF).instrument[1].model_dump()).gain == 80


def test_the_structured_line_says_every_setting():
    line = step_text(_protocol(HTRF).instrument[1])
    for words in ("excitation 337 nm", "emission 620 nm and 665 nm", "from the bottom",
                  "gain 80", "50 flashes per well"):
        assert words in line
    lum = ReadStep(mode="luminescence", integration_s=0.5, read_from="top")
    assert step_text(lum) == "Read luminescence (from the top, integration 500 ms)."


def test_the_compiled_read_carries_the_settings():
    sequence = compile_protocol(_protocol(HTRF), default_layout(), load_platform("bioforge"))
    start = next(c for c in sequence.commands if isinstance(c, AnalyzerStart))
    assert (start.read_from, start.extra_emission_nm, start.gain, start.flashes) == (
        "bottom", [665.0], 80.0, 50)


@pytest.mark.parametrize("platform_id", ["opentrons-ot2", "opentrons-flex",
                                         "pylabrobot-starlet"])
def test_the_read_pause_tells_the_person_the_full_settings(platform_id):
    result = build_export(_protocol(HTRF), default_layout(), platform_id)
    pauses = [a.message for a in result.lowered.actions if isinstance(a, act.Pause)
              and "plate reader" in a.message]
    assert len(pauses) == 1
    for words in ("emission filters 620 and 665 nm", "from the bottom", "gain 80",
                  "50 flashes per well"):
        assert words in pauses[0]
    assert "665" in result.script


def test_the_flex_reader_cannot_set_a_gain_so_the_person_reads():
    """The Flex absorbance reader has no flashes or gain: a read that states them is read at
    a pause on the person's reader, not on the deck without them."""
    read = {"op": "read", "wavelength_nm": 450, "flashes": 25}
    result = build_export(_protocol(read), default_layout(), "opentrons-flex")
    assert not [a for a in result.lowered.actions if isinstance(a, act.Read)]
    assert any("25 flashes per well" in a.message for a in result.lowered.actions
               if isinstance(a, act.Pause))
    plain = build_export(_protocol({"op": "read", "wavelength_nm": 450}), default_layout(),
                         "opentrons-flex")
    assert [a for a in plain.lowered.actions if isinstance(a, act.Read)]


def test_a_side_means_nothing_to_the_flex_absorbance_reader():
    """Absorbance goes through the plate: "read from the top" keeps the read on the deck."""
    read = {"op": "read", "wavelength_nm": 450, "read_from": "top"}
    result = build_export(_protocol(read), default_layout(), "opentrons-flex")
    assert [a for a in result.lowered.actions if isinstance(a, act.Read)]
