"""A verb's -s form followed by "at", "of", "stored" ... is a plural noun ("aliquots at
-80 °C", "washes of the plate"), no step; a robot description's "Adds 50 µL ..." stays a
step (issue 13: sentence splitting in real prose)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

HEAD = "Neutralization assay\n\n- 50 µl diluted serum to each well\n"


@pytest.mark.parametrize("line", [
    "- titrated virus: ~1x10^5 RLU/well target, aliquots at -80, thaw once only",
    "- aliquots of the conjugate stored at -20 °C",
    "- spare dilutions kept on ice; aliquots frozen for the repeat",
])
def test_a_plural_noun_is_no_addition(line):
    steps = parse_protocol(HEAD + line + "\n- read luminescence\n").instrument
    assert [s.reagent for s in steps if isinstance(s, DispenseStep)] == ["diluted serum"]


@pytest.mark.parametrize("line, reagent", [
    ("- Adds 50 µL of TMB to each well.", "TMB"),
    ("- Dispenses 20 µL of buffer into every well.", "buffer"),
    ("- Aliquots 30 µL of dye into each well.", "dye"),
])
def test_a_robot_descriptions_verb_stays(line, reagent):
    steps = parse_protocol(HEAD + line + "\n- read luminescence\n").instrument
    assert [s.reagent for s in steps if isinstance(s, DispenseStep)] == ["diluted serum",
                                                                         reagent]
