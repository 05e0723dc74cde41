"""A protocol kept in a Python script's docstring: the docstring is read, the code is not.
Scripts written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.script_docstrings import docstrings_only

BRADFORD = '''#!/usr/bin/env python3
"""bradford_fit.py - protein by Bradford, 595 nm

Plate:
    1. 5 uL standard or sample per well.
    2. 250 uL dye reagent to each well.
    3. read absorbance at 595 nm after 10 min.
"""
import numpy as np

VOL_UL = 255   # 250 uL dye + 5 uL sample in each well
def fit(x, y):
    return np.polyfit(x, y, 2)
'''

LUCIFERASE = """'''Luciferase readout helper.

Procedure
    - add 50 ul lysate to each well of the white plate
    - add 50 ul luciferase reagent to each well
    - read luminescence
'''
from pathlib import Path
import csv

DEAD_VOLUME = "100 ul per well extra"
if __name__ == "__main__":
    print(Path("export.csv").read_text())
"""

IN_A_FUNCTION = '''import pandas as pd


def run(plate):
    """Kinetic nitrite assay.

    1. 100 uL sample to each well.
    2. 100 uL Griess reagent to each well.
    3. read at 540 nm.
    """
    blank = 12.5  # uL of water added to H12
    return plate
'''


@pytest.mark.parametrize("text, doses", [
    (BRADFORD, [5, 250]), (LUCIFERASE, [50, 50]), (IN_A_FUNCTION, [100, 100]),
])
def test_the_code_below_the_docstring_is_no_step(text: str, doses: list[int]) -> None:
    steps = parse_protocol(text).instrument
    assert [s.volume_ul for s in steps if isinstance(s, DispenseStep)] == doses
    assert sum(isinstance(s, ReadStep) for s in steps) == 1


@pytest.mark.parametrize("text", [BRADFORD, LUCIFERASE, IN_A_FUNCTION])
def test_blanking_keeps_every_offset(text: str) -> None:
    out = docstrings_only(text)
    assert out != text and len(out) == len(text) and out.count("\n") == text.count("\n")
    assert "import" not in out and '"""' not in out and "'''" not in out


@pytest.mark.parametrize("text", [
    # a one-line docstring of a robot script: its comments and calls are the protocol
    '"""OT-2 Bradford run."""\nimport opentrons\n# add 5 uL sample\ndef run(p):\n    pass\n',
    # a docstring-like quote in prose, no code around it
    'Notes\n"""\nAdd 50 uL TMB.\nWait 10 min.\nRead at 450 nm.\n"""\n',
])
def test_what_is_no_script_docstring_stays(text: str) -> None:
    assert docstrings_only(text) == text
