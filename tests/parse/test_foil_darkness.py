"""A plate covered or wrapped in foil is kept in the dark (review25: "cover the plate with
foil and leave it at 37 C" became an ordinary lid with no darkness); a sealing foil is a lid."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.parse import parse_protocol


def _incubation(sentence: str) -> IncubateStep:
    steps = parse_protocol(f"T\n\n1. Add 100 uL X to each well.\n2. {sentence}\n"
                           "3. Read at 450 nm.\n").instrument
    return next(s for s in steps if isinstance(s, IncubateStep))


@pytest.mark.parametrize("sentence", [
    "Cover the plate with foil and leave it at 37 C for 30 min.",
    "Wrap the plate in aluminium foil and incubate 20 min.",
    "Cover it with tin foil; 15 min at RT.",
])
def test_foil_over_the_plate_keeps_it_dark(sentence):
    assert _incubation(sentence).dark


def test_a_sealing_foil_is_a_lid_not_darkness():
    step = _incubation("Cover with sealing foil and incubate 30 min.")
    assert step.covered and not step.dark
