"""An Opentrons script's header names the pipettes it loads, not the platform's whole set
(review25: "p300 GEN2 pair" over a script that loads the multi alone)."""

from __future__ import annotations

from plateflow.export import build_export
from plateflow.model.layout import default_layout
from plateflow.parse import parse_protocol

_TEXT = ("Plate assay\n\n1. Add 100 uL of buffer to each well.\n2. Incubate 10 min.\n"
         "3. Read absorbance at 450 nm.\n")


def _header(platform: str) -> str:
    script = build_export(parse_protocol(_TEXT), default_layout(), platform, verify=False).script
    return next(line for line in script.splitlines() if line.startswith("Pipettes:"))


def test_the_header_names_the_loaded_pipette_and_the_idle_one():
    line = _header("opentrons-ot2")
    assert "p300_multi_gen2 on the left mount (20-300 uL)" in line
    assert "p300_single_gen2 is not needed by this run" in line
    assert "pair" not in line


def test_every_pipette_the_script_loads_is_named():
    script = build_export(parse_protocol(_TEXT), default_layout(), "opentrons-flex",
                          verify=False).script
    header = next(line for line in script.splitlines() if line.startswith("Pipettes:"))
    loaded = [line.split("load_instrument(")[1].split(",")[0].strip("'\"")
              for line in script.splitlines() if "load_instrument(" in line]
    assert loaded and all(name in header.split(";")[0] for name in loaded)
