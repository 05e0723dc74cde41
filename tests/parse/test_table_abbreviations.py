"""Liquids cut short in a table's labels are the words the prose writes in full."""

from __future__ import annotations

from collections import Counter

import pytest

from plateflow.parse.abbreviations import expand_abbreviation
from plateflow.parse.bench import to_bench
from plateflow.parse.clean import vocabulary
from plateflow.parse.parser import parse_protocol


@pytest.mark.parametrize(("label", "prose", "full"), [
    ("Calib", "Dilute the calibrator. The calibrator is stable. Calibrator curve.", "Calibrator"),
    ("antig", "Coat with antigen; antigen at 2 µg/mL; the antigen stock.", "antigen"),
    ("Conjug", "Add the conjugate. Conjugate dilution 1:1000. conjugate again.", "Conjugate"),
])
def test_a_cut_label_is_the_prose_word(label: str, prose: str, full: str) -> None:
    words = vocabulary(f"{prose} {label}")
    assert expand_abbreviation(label, words) == full


@pytest.mark.parametrize(("label", "prose"), [
    ("Std", "standard standard standard"),  # too short to expand
    ("Buff", "buffer buffered buffers buffering"),  # no word dominates
    ("Diluent", "diluent diluents diluent"),  # a word of its own
])
def test_a_label_is_left_alone_when_the_text_does_not_say(label: str, prose: str) -> None:
    words = Counter(vocabulary(prose))
    words[label.lower()] += 1
    assert expand_abbreviation(label, words) == label


def test_a_pipetting_table_names_the_liquid_in_full() -> None:
    text = ("Tracer assay\n\n- Prepare the tracer curve from the tracer stock (tracer at 5 "
            "nM). Place in the wells the following:\n\n"
            "Conc|0|1|2\n-|-|-|-\nTrac (µl)|0|10|20\nBuffer (µl)|50|40|30\n\n"
            "- Incubate 10 min at 37°C.\n- Read at 405 nm.\n")
    reagents = [s["reagent"] for s in to_bench(parse_protocol(text))["instrument"]
                if s["op"] == "dispense"]
    assert "Tracer" in reagents
