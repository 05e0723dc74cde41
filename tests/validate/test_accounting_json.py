"""An ELN's JSON export is accounted as the entry its strings show: the steps' source lines
count lines of that entry, so a value a step uses is not reported unused because the raw
text is one line of braces and escapes (validate/accounting.py)."""

from __future__ import annotations

import json

from plateflow.parse import parse_protocol
from plateflow.validate.accounting import check_accounting

ENTRY = json.dumps({
    "entry_id": "ELN-2291", "author": "k.ito", "tags": ["bca", "protein"],
    "title": "BCA protein assay, plate 3",
    "sections": [
        {"heading": "Procedure", "body": (
            "<ol><li>Pipette 25 \u00b5L of each standard or sample into its wells.</li>"
            "<li>Add 200 \u00b5L working reagent to every well.</li>"
            "<li>Shake 30 s, then incubate 30 min at 37 \u00b0C.</li>"
            "<li>Read absorbance at 562 nm.</li></ol>")},
    ],
})


def test_a_json_entrys_used_values_are_not_reported_unused():
    protocol = parse_protocol(ENTRY)
    assert [s.op for s in protocol.instrument][:2] == ["dispense", "dispense"]
    findings, _notes = check_accounting(ENTRY, protocol)
    assert [f for f in findings if f.type.startswith("source.")] == []

