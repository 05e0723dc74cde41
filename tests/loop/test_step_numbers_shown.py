"""structured.txt numbers the instrument steps with the numbers warnings, findings and
``--set N.field=...`` name them by ("step 6 (wash)"); a reviewer could not tell which line
"step 6" was.  The numbered text still parses back to the same steps."""

from __future__ import annotations

import re

from plateflow.loop import translate
from plateflow.loop.outputs import write_outputs
from plateflow.model.layout import default_layout
from plateflow.model.render import render_tagged
from plateflow.parse import parse_protocol

TEXT = """1. Add 100 µL of standard or sample to each well and incubate 1 h at room temperature.
2. Wash 3 times with 300 µL of wash buffer.
3. Add 100 µL of HRP conjugate to each well and incubate 30 min at room temperature.
4. Wash 3 times with wash buffer.
5. Add 100 µL of TMB substrate, incubate 15 min in the dark, add 50 µL of stop solution.
6. Read the absorbance at 450 nm within 30 min.
"""


def _numbered_steps(text: str) -> dict[int, str]:
    return {int(m.group(1)): m.group(2) for m in re.finditer(r"^- (\d+)\. (.*)$", text, re.M)}


def test_structured_txt_numbers_the_steps_as_the_warnings_do(tmp_path) -> None:
    record = translate(TEXT, default_layout(), attempts=1)
    write_outputs(record, tmp_path)
    text = (tmp_path / "structured.txt").read_text(encoding="utf-8")
    protocol = record.final.protocol
    steps = _numbered_steps(text)
    assert sorted(steps) == list(range(1, len(protocol.instrument) + 1))
    warned = re.search(r"step (\d+) \((\w+)\)[^:]*: volume not stated", text)
    assert warned is not None
    number, op = int(warned.group(1)), warned.group(2)
    assert op == "wash" and steps[number].startswith("Wash")
    assert steps[len(protocol.instrument)].startswith("Read absorbance")  # in [6] Readout


def test_the_numbered_text_parses_back_to_the_same_steps() -> None:
    protocol = parse_protocol(TEXT)
    plain, numbered = (parse_protocol(render_tagged(protocol, numbered=flag))
                       for flag in (False, True))
    assert [s.model_dump(exclude={"span", "warnings"}) for s in numbered.instrument] == [
        s.model_dump(exclude={"span", "warnings"}) for s in plain.instrument]
    assert "- 1. " not in render_tagged(protocol)  # what a validator reads stays unnumbered


def test_the_web_reviews_tagged_text_has_the_reviews_numbers() -> None:
    """The review page numbers its steps ``#index + 1`` (review.js); its tagged text says the
    same numbers for the same steps."""
    from plateflow.web.pipeline import tagged_text
    from plateflow.web.review import steps_view

    record = translate(TEXT, default_layout(), attempts=1)
    steps = _numbered_steps(tagged_text(record.final))
    view = steps_view(TEXT, record.final.protocol, record.final.sequence)
    assert [row["index"] + 1 for row in view] == sorted(steps)
    words = {"wash": "Wash", "read": "Read", "incubate": "Incubate", "dispense": "Add"}
    assert all(steps[row["index"] + 1].startswith(words[row["op"]]) for row in view)
