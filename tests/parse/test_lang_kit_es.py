"""A Spanish kit procedure end to end (issue 13): the classes the French and German reviewer
texts test, in a Spanish text written for this test (tests/parse/data/kit_es_classes.txt)."""

from __future__ import annotations

from pathlib import Path

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.language import text_language

TEXT = (Path(__file__).parent / "data" / "kit_es_classes.txt").read_text(encoding="utf-8")


def test_a_spanish_kit_procedure_keeps_every_stated_detail():
    assert text_language(TEXT) == "es"
    protocol = parse_protocol(TEXT)
    steps = protocol.instrument
    assert [s.op for s in steps] == [
        "wash", "dispense", "dispense", "incubate", "wash", "dispense", "incubate", "wash",
        "dispense", "incubate", "dispense", "read"]
    washes = [s for s in steps if isinstance(s, WashStep)]
    assert [w.repeats for w in washes] == [2, 4, 4]  # dos veces, cuatro veces
    assert {w.volume_ul for w in washes} == {350}
    listed = steps[1]
    assert isinstance(listed, DispenseStep) and listed.from_layout
    assert listed.reagent == "standard, blank or sample" and listed.target == "sample_like"
    shaken, _, dark = (s for s in steps if isinstance(s, IncubateStep))
    assert shaken.shake_rpm == 450 and shaken.covered
    assert dark.dark and getattr(dark.duration_s, "nominal", dark.duration_s) == 450  # 7,5 min
    assert steps[10].reagent == "stop solution" and steps[10].volume_ul == 100
    read = steps[-1]
    assert isinstance(read, ReadStep) and read.within_s == 1200
    manual = " ".join(m.text for m in protocol.manual).lower()
    assert "dilute" in manual and "room temperature" in manual  # diluir, atemperar
