"""A time limit between two additions is kept and checked, as a read's limit is.

"The conjugate must go in within 10 minutes of the samples": on a robot that gives the
standards and samples one well at a time, the conjugate may reach its last well later than
that.  The limit is kept on the addition (``DispenseStep.within_s``, ``within_of``), and the
plan's clock is checked against it (``plan.time_limit``); before, the sentence vanished.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.loop import translate
from plateflow.model.layout_io import read_layout
from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol

_START = "1. Add 50 µL of each standard or sample to its wells.\n"


@pytest.mark.parametrize("sentences, seconds, origin", [
    ("2. Add 50 µL of conjugate to each well. The conjugate must go in within 10 minutes of "
     "the samples.", 600, "samples"),
    ("2. Add 50 µL conjugate within 5 min of adding the samples.", 300, "samples"),
    ("2. Add 50 µL of biotinylated antibody to each well. The antibody should be added no "
     "later than 3 min after the standards.", 180, "standards"),
])
def test_an_addition_keeps_its_stated_limit(sentences, seconds, origin):
    steps = parse_protocol(f"{_START}{sentences}\n3. Read at 450 nm.\n").instrument
    assert [s.op for s in steps] == ["dispense", "dispense", "read"]  # no wait of N min
    second = steps[1]
    assert isinstance(second, DispenseStep)
    assert (second.within_s, second.within_of) == (seconds, origin)


def test_an_addition_without_a_limit_dumps_as_before():
    steps = parse_protocol(f"{_START}2. Add 50 µL of conjugate.\n3. Read at 450 nm.\n").instrument
    assert "within_s" not in steps[1].model_dump()


def _layout(tmp_path: Path, samples: int) -> Path:
    rows = ["well,role,level,concentration,sample,replicate"]
    wells = [f"{r}{c}" for c in range(1, 13) for r in "ABCDEFGH"][:samples]
    rows += [f"{w},sample,,,S{i},1" for i, w in enumerate(wells)]
    path = tmp_path / "layout.csv"
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def _limit_findings(tmp_path: Path, samples: int, minutes: int) -> list:
    text = (f"{_START}2. Add 50 µL of conjugate to each well. The conjugate must go in "
            f"within {minutes} minutes of the samples.\n3. Incubate 1 h at 37 °C.\n"
            "4. Read at 450 nm.\n")
    record = translate(text, read_layout(_layout(tmp_path, samples)))
    return [f for a in record.attempts for f in a.verdict.findings
            if f.check == "plan.time_limit"]


def test_a_plan_over_the_limit_is_refused_naming_both_steps(tmp_path: Path):
    found = _limit_findings(tmp_path, 96, 1)  # 96 samples one by one: far over a minute
    assert found and found[0].severity == "error"
    assert "within 1.0 min of samples" in found[0].message and "step [1]" in found[0].message


def test_a_plan_within_the_limit_passes(tmp_path: Path):
    assert _limit_findings(tmp_path, 2, 30) == []
