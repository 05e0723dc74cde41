"""Two kinds of heading a blind set showed the parser missing: a numbered summary above the
detailed procedure ("8.1 Overview (for experienced users ...)" with a table of the steps),
which is the same plate run told twice, and a heading that only names the solutions to make
("Solutions (make fresh, keep on ice)"), whose bullets are bench work, not plate steps."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

DETAILED = ("{n}.2 Detailed procedure\n"
            "Bring all reagents to room temperature before use.\n"
            "1. Pipette 50 µL of standards and samples into the wells.\n"
            "2. Incubate for 45 minutes at room temperature.\n"
            "3. Wash 4 times with 350 µL of wash buffer.\n"
            "4. Add 50 µL of TMB substrate and incubate 10 minutes.\n"
            "5. Read at 450 nm.\n")
TABLE = ("  Step | Liquid              | Volume | Time\n"
         "  -----+---------------------+--------+---------\n"
         "   1   | Standards, samples  | 50 µL  | 45 min, RT\n"
         "   2   | Wash                | 4 x 350 µL | --\n"
         "   3   | TMB substrate       | 50 µL  | 10 min\n"
         "   4   | Read                | 450 nm | --\n\n")


@pytest.mark.parametrize("heading", [
    "6.1 Overview (for experienced users; run the plate once, by 6.2)",
    "6.1 Summary: the steps at a glance",
    "6.1 At a glance (see 6.2 for the details)",
])
def test_a_numbered_summary_above_the_procedure_is_no_second_run(heading):
    text = f"Kit X -- 6. Assay procedure\n\n{heading}\n\n{TABLE}{DETAILED.format(n=6)}"
    assert [s.op for s in parse_protocol(text).instrument] == [
        "dispense", "incubate", "wash", "dispense", "incubate", "read"]


@pytest.mark.parametrize("heading", [
    "Solutions (make fresh, keep on ice)",
    "Buffers (prepare the day before)",
    "Working solutions:",
])
def test_the_bullets_under_a_solutions_heading_are_bench_work(heading):
    text = (f"Caspase assay\n\n{heading}\n"
            "- Assay buffer: 20 mM HEPES, 100 mM NaCl; add DTT to 10 mM just before use.\n"
            "- Substrate: 50 µM in assay buffer, 100 µL per well.\n\n"
            "Procedure\n1. Add 50 µL of lysate to each well.\n"
            "2. Add 50 µL of substrate to each well.\n3. Read fluorescence at ex 380 / em 460.\n")
    protocol = parse_protocol(text)
    assert [s.op for s in protocol.instrument] == ["dispense", "dispense", "read"]
    assert any("DTT" in m.text for m in protocol.manual)
