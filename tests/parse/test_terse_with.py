"""Lab shorthand "w/" is "with" ("wash w/ PBS", "block w/BSA"), but "w/v" and "w/w" are a
strength's basis and stay as written (parse/terse.py)."""

from __future__ import annotations

import pytest

from plateflow.parse.terse import terse_to_prose


@pytest.mark.parametrize(("text", "want"), [
    ("wash w/ PBS", "wash with PBS"),
    ("block w/BSA 1 h", "block with BSA 1 h"),
    ("incubate w/ shaking", "incubate with shaking"),
])
def test_w_slash_is_with(text, want):
    assert terse_to_prose(text) == want


@pytest.mark.parametrize("text", [
    "DNS reagent (1 % w/v DNS, 30 % w/v tartrate in 0.4 M NaOH)",
    "starch 1% (w/v) in buffer",
    "5 % w/w glycerol",
])
def test_a_strengths_basis_stays(text):
    assert terse_to_prose(text) == text
