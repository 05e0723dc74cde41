"""Parts of a kit's procedure section: the fill sentence of a wash, a notes list, a summary
that leaves out covers and blots, bench verbs before plural nouns, and a clause run only on a
condition (wordings of our own)."""

from __future__ import annotations

import pytest

from plateflow.parse.parser import parse_protocol
from plateflow.parse.verbs import clause_verb


def _steps(text: str) -> list:
    return parse_protocol("Assay\n" + text).instrument


@pytest.mark.parametrize("fill", [
    "Fill each well with 300 µL using a squirt bottle, manifold dispenser or automated washer.",
    "Fill the wells with 300 µL of wash buffer each time.",
    "Each cycle fills the wells with 300 µL from the plate washer.",
])
def test_a_fill_after_a_wash_is_the_wash_volume(fill: str) -> None:
    steps = _steps("1. Add 100 µL sample to each well.\n"
                   f"2. Aspirate each well and wash, for a total of four washes. {fill}\n"
                   "3. Add 100 µL conjugate to each well.\n")
    assert [s.op for s in steps] == ["dispense", "wash", "dispense"]
    assert steps[1].volume_ul == 300 and steps[1].repeats == 4


def test_a_fill_with_another_liquid_after_a_wash_stays_a_dispense() -> None:
    steps = _steps("1. Add 100 µL sample to each well.\n2. Wash 3 times with PBS. Then fill "
                   "the wells with 100 µL of blocking buffer.\n3. Incubate 1 h.\n")
    assert [s.op for s in steps] == ["dispense", "wash", "dispense", "incubate"]
    assert steps[2].reagent == "blocking buffer"


@pytest.mark.parametrize("heading", ["Notes", "Technical hints", "Tips"])
def test_a_notes_list_gives_no_steps_and_keeps_each_line(heading: str) -> None:
    protocol = parse_protocol(
        "Assay\n1. Add 100 µL sample to each well.\n2. Read at 450 nm.\n\n"
        f"{heading}\n- Pipette reagents without touching the sides of the wells.\n"
        "- Use a fresh tip for every sample.\n")
    assert [s.op for s in protocol.instrument] == ["dispense", "read"]
    listed = " ".join(m.text for m in protocol.manual)
    assert "without touching the sides" in listed and "fresh tip" in listed


@pytest.mark.parametrize("line", [
    "Prepare reagents, standards and samples (section 7)",
    "Reconstitute standards and controls",
    "Equilibrate reagents to room temperature",
])
def test_a_bench_verb_before_a_plural_noun_is_a_verb(line: str) -> None:
    hit = clause_verb(line)
    assert hit is not None and hit.form == "imperative"


_DETAILED = """9.2 Procedure
1. Add 100 µL of standard or sample to each well. Cover with a plate sealer and incubate for
   2 hours at room temperature.
2. Aspirate and wash 4 times with 300 µL wash buffer. Invert the plate and blot it.
3. Add 100 µL of conjugate to each well. Cover and incubate for 1 hour at room temperature.
4. Aspirate and wash 4 times with 300 µL wash buffer. Invert the plate and blot it.
5. Add 100 µL of TMB to each well. Incubate 15 minutes in the dark.
6. Add 50 µL of stop solution to each well. Read at 450 nm.

9.3 {title}
  100 µL standard / sample  ->  2 h, RT
  Aspirate, wash x4
  100 µL conjugate  ->  1 h, RT
  Aspirate, wash x4
  100 µL TMB  ->  15 min, RT, dark
  50 µL stop solution
  Read at 450 nm
"""


@pytest.mark.parametrize("title", ["Procedure summary", "Summary of the procedure",
                                   "Assay summary"])
def test_a_summary_without_the_covers_and_blots_runs_once(title: str) -> None:
    steps = _steps(_DETAILED.format(title=title))
    assert [s.op for s in steps].count("wash") == 2
    assert [s.op for s in steps].count("read") == 1


@pytest.mark.parametrize("sentence", [
    "Tap the plate. The colour turns yellow; if it looks green or uneven, tap again.",
    "Tap the plate gently; if bubbles remain, tap again.",
    "Tap the plate; should the colour stay uneven, tap again.",
])
def test_a_clause_run_only_on_a_condition_is_not_executed(sentence: str) -> None:
    protocol = parse_protocol("Assay\nAdd 50 µL of stop solution to each well. "
                              + sentence + " Read at 450 nm.")
    assert [s.op for s in protocol.instrument].count("shake") == 1
    assert any("conditional or optional remark not executed" in w for w in protocol.warnings)
