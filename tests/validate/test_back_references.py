"""A sentence whose time is one named before ("read straight away after the 30 min") refers
to an earlier step's value: it needs no step of its own, so the accounting does not report
it dropped (validate/accounting.py); a time of its own is no such reference."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.validate.accounting import check_accounting

FAQ = ("Resorufin assay\n\nQ: What goes in first?\nA: 50 µL of sample per well.\n"
       "Q: How long do I incubate?\nA: 30 min at 37 degrees.\n"
       "Q: And then read fluorescence?\nA: Yes. Excitation 540, emission 590.\n"
       "Q: Should I stop the reaction?\nA: {line}\n")


def _dropped(text: str) -> list[str]:
    findings, _ = check_accounting(text, parse_protocol(text))
    return [f.message for f in findings if f.check == "source.sentence_dropped"]


@pytest.mark.parametrize("line", [
    "No stop, just read straight away after the 30 min.",
    "No, read the plate right after the 30 min.",
    "No need - read it at once after the 30 min.",
])
def test_a_time_named_before_needs_no_step_of_its_own(line):
    assert _dropped(FAQ.format(line=line)) == []



def test_a_time_of_its_own_is_no_back_reference():
    from plateflow.validate.accounting import _found, _named_before

    for text in ("read it 45 min later", "then wait 45 min", "for 45 min at RT"):
        assert not any(_named_before(text, h) for h in _found(text)), text
