"""A line label that is a plural noun is no verb (issue 13: blind set m): "seeds: fibrils
sonicated 30 s, 1:100 in buffer" names a material as "Samples:" does; "Seed 100 µL of cells"
is still the seeding, "Washes: 3 x 300 µL" still the wash section."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.verbs import clause_verb


@pytest.mark.parametrize("line", [
    "seeds: fibrils sonicated 00:00:30 (1 s pulses), 1:100 in buffer",
    "Coats: streptavidin lot 4411, 1 h before use",
    "Stops: 1 M HCl from the kit, 10 min at RT before use",
])
def test_a_plural_label_opens_no_step(line):
    assert clause_verb(line) is None
    text = (f"Run sheet, plate 2\n----------\nbuffer: 50 mM HEPES pH 7.5\n{line}\n\n"
            "run\n- 80 µL assay mix into the wells\n- 20 µL inhibitor\n- read at 340 nm\n")
    assert [s.op for s in parse_protocol(text).instrument] == ["dispense", "dispense", "read"]


@pytest.mark.parametrize("line, verb", [
    ("Seed 100 µL of cells per well.", "seed"), ("Washes: 3 x 300 µL PBST", "wash"),
    ("Coat the wells: 50 µL antigen", "coat")])
def test_a_verb_or_a_section_noun_stays(line, verb):
    hit = clause_verb(line)
    assert hit is not None and hit.lemma == verb
