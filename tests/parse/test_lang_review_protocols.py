"""The reviewer's kit procedures in French and German and a methods-section paragraph, end
to end (issue 13, findings F3 F6 F7 F8): the structured steps carry the repeats, shaking
speed, darkness, read time limit and targets the text states, and the run compiles with every
listed liquid reaching the union of its layout wells.  The protocols were written by the
project's own reviewer (tests/parse/data/review2)."""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.layout_io import read_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ReadStep,
    StructuredProtocol,
    WashStep,
)
from plateflow.parse import parse_protocol
from plateflow.parse.language import text_language

DATA = Path(__file__).parent / "data" / "review2"


def _parse(name: str) -> StructuredProtocol:
    return parse_protocol((DATA / f"{name}.txt").read_text(encoding="utf-8"))


def _ops(protocol: StructuredProtocol) -> list[str]:
    return [step.op for step in protocol.instrument]


def _nominal(value) -> float | None:
    return getattr(value, "nominal", value)


def _dispensed_wells(protocol: StructuredProtocol, layout_name: str, step: int) -> set[str]:
    """The wells step ``step`` fills: by the robot, or by the user at its pause."""
    layout = read_layout(DATA / layout_name)
    sequence = compile_protocol(protocol, layout, load_platform("bioforge"))
    wells: set[str] = set()
    for command in sequence.commands:
        if command.step != step:
            continue
        if type(command).__name__ == "Dispense":
            wells.update(command.dest.wells)
        wells.update(add.well for add in getattr(command, "adds", None) or ())  # a PAUSE
    return wells


def _layout_wells(layout_name: str, roles: set[str]) -> set[str]:
    return {w.well for w in read_layout(DATA / layout_name).wells if w.role.value in roles}


KIT_OPS = ["wash", "dispense", "dispense", "incubate", "wash", "dispense", "incubate", "wash",
           "dispense", "incubate", "dispense", "read"]


@pytest.mark.parametrize("name, lang", [("c2_kit_fr", "fr"), ("c3_kit_fr", "fr"),
                                        ("c_kit_de", "de")])
def test_a_kit_procedure_keeps_counts_shaking_and_darkness(name, lang):
    protocol = _parse(name)
    assert text_language((DATA / f"{name}.txt").read_text(encoding="utf-8")) == lang
    assert _ops(protocol) == KIT_OPS
    steps = protocol.instrument
    washes = [s for s in steps if isinstance(s, WashStep)]
    assert [w.repeats for w in washes] == [2, 3, 3]  # deux fois / trois fois, zweimal / dreimal
    assert all(w.volume_ul == 300 and "wash" in w.reagent.lower() for w in washes)
    shaken, plain, dark = (s for s in steps if isinstance(s, IncubateStep))
    assert shaken.shake_rpm == 400 and shaken.covered and _nominal(shaken.duration_s) == 7200
    assert plain.shake_rpm is None and not plain.dark
    assert dark.dark and _nominal(dark.duration_s) == 750  # 12,5 minutes: a decimal comma
    stop = steps[10]
    assert isinstance(stop, DispenseStep) and stop.volume_ul == 100
    assert "stop" in stop.reagent.lower()
    read = steps[-1]
    assert isinstance(read, ReadStep) and read.wavelength_nm == 450


@pytest.mark.parametrize("name, within", [("c2_kit_fr", 1800), ("c3_kit_fr", 1800),
                                          ("c4_kit_de", 1800), ("c_kit_de", None)])
def test_the_read_time_limit_is_kept(name, within):
    read = _parse(name).instrument[-1]
    assert isinstance(read, ReadStep)
    assert read.within_s == within


def test_german_infinitive_final_steps_read_as_steps():
    protocol = _parse("c4_kit_de")
    assert _ops(protocol) == ["dispense", "dispense", "incubate", "wash", "dispense", "incubate",
                              "wash", "dispense", "incubate", "dispense", "read"]
    names = [s.reagent for s in protocol.instrument if isinstance(s, DispenseStep | WashStep)]
    assert not any(word in name.lower() for name in names
                   for word in ("dreimal", " with", " add", "zugeben"))
    assert names[5] == "TMB-Substratlösung"  # the name stays as written, without its verb
    assert [s.repeats for s in protocol.instrument if isinstance(s, WashStep)] == [3, 3]
    assert protocol.instrument[2].shake_rpm == 400


@pytest.mark.parametrize("name", ["c2_kit_fr", "c3_kit_fr", "c_kit_de", "c4_kit_de"])
def test_a_listed_liquid_reaches_every_listed_role(name):
    protocol = _parse(name)
    index = next(i for i, s in enumerate(protocol.instrument)
                 if isinstance(s, DispenseStep) and s.from_layout)
    assert protocol.instrument[index].target == "sample_like"
    wells = _dispensed_wells(protocol, "c_layout.csv", index)
    assert wells == _layout_wells("c_layout.csv", {"calibrant", "blank", "sample"})


def test_a_methods_paragraph_keeps_every_step():
    protocol = _parse("a_elisa_methods")
    assert _ops(protocol) == [
        "dispense", "incubate", "wash", "dispense", "incubate", "wash", "dispense", "incubate",
        "wash", "dispense", "incubate", "wash", "dispense", "incubate", "wash", "dispense",
        "incubate", "dispense", "read"]
    steps = protocol.instrument
    block = steps[3]
    assert isinstance(block, DispenseStep) and block.reagent == "1% BSA"
    assert block.volume_ul == 200
    washes = [s for s in steps if isinstance(s, WashStep)]
    assert [w.repeats for w in washes] == [3, 3, 3, 3, 5]
    assert all(w.reagent == "PBST" for w in washes)  # no blocking clause, no "again"
    names = [s.reagent for s in steps if isinstance(s, DispenseStep)]
    assert names[3:] == ["biotinylated detection antibody", "streptavidin-HRP", "TMB substrate",
                         names[-1]]
    assert "H2SO4" in names[-1] and steps[-2].volume_ul == 50
    assert steps[-3].dark and _nominal(steps[-3].duration_s) == 1200
    wells = _dispensed_wells(protocol, "a_layout.csv", 6)
    assert wells == _layout_wells("a_layout.csv", {"calibrant", "blank", "sample"})
