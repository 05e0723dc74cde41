"""What the parser warned about a step (a wash volume taken from the wash before, a shaking
speed not stated) reaches structured.txt's review and the console, not only the web review."""

from __future__ import annotations

import subprocess
import sys

from plateflow.loop import translate
from plateflow.loop.outputs import review_text
from plateflow.model.layout import default_layout

TEXT = """1. Add 100 µL of standard or sample to each well and incubate 1 h at room temperature.
2. Wash 3 times with 300 µL of wash buffer.
3. Add 100 µL of HRP conjugate to each well and incubate 30 min at room temperature.
4. Wash 3 times with wash buffer.
5. Add 100 µL of TMB substrate, incubate 15 min in the dark, add 50 µL of stop solution.
6. Read the absorbance at 450 nm.
"""


def test_a_steps_warning_is_in_the_review_text() -> None:
    record = translate(TEXT, default_layout(), attempts=1)
    text = review_text(record)
    assert "Parse warnings:" in text
    assert "step " in text and "volume not stated: using the previous wash's volume" in text


def test_a_steps_warning_is_on_the_console(tmp_path) -> None:
    source = tmp_path / "protocol.txt"
    source.write_text(TEXT, encoding="utf-8")
    out = subprocess.run(
        [sys.executable, "-m", "plateflow", "translate", str(source), "-o", str(tmp_path / "out"),
         "--no-store"], capture_output=True, text=True, timeout=300)
    assert "parse warning: step 6 (wash) (line 4): volume not stated" in out.stdout + out.stderr
