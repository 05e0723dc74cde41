"""Assumptions shown wherever commands are: translate's commands.txt and the web review."""

from __future__ import annotations

import pytest

from plateflow.compile import format_assumptions
from plateflow.loop import translate
from plateflow.loop.outputs import rule_trace, write_outputs
from plateflow.model.protocol import DispenseStep, StructuredProtocol, WashStep

SHAKEN = ("Shaken incubation check\n"
          "1. Add 100 µL of colour developer to each well.\n"
          "2. Incubate for 30 minutes at 37 °C with shaking at 500 rpm.\n"
          "3. Read the absorbance at 450 nm.\n")

DROPPED = ("step 2 incubate: stated shaking at 500 rpm at 37 °C; the shaker of platform "
           "bioforge is not heated")


@pytest.fixture(scope="module")
def record():
    return translate(SHAKEN, None, "bioforge", attempts=1)


def test_translate_commands_txt_starts_with_the_assumptions(record, tmp_path):
    assert record.passed
    sequence = record.final.sequence
    written = write_outputs(record, tmp_path)
    text = (written.folder / "commands.txt").read_text(encoding="utf-8")
    block = format_assumptions(sequence)
    assert block and DROPPED in block
    head, _, rest = text.partition("Rule assignment")
    assert block in head and "Commands (" in rest
    assert [line.strip() for line in head.splitlines() if line.startswith("  step ")] == [
        a.message for a in sequence.assumptions]


def test_a_trace_without_assumptions_has_no_block(bioforge):
    from plateflow.compile import compile_protocol
    from plateflow.model.layout import default_layout

    protocol = StructuredProtocol(instrument=[WashStep(repeats=1, volume_ul=200),
                                              DispenseStep(reagent="blue dye", volume_ul=50)])
    sequence = compile_protocol(protocol, default_layout(), bioforge)
    assert sequence.assumptions == []
    assert rule_trace(protocol, sequence).startswith("Rule assignment")


def test_the_web_review_lists_the_sequences_assumptions(record):
    from plateflow.web.pipeline import run_view
    from plateflow.web.review import assumptions_view

    view = run_view(record, [])
    sequence = record.final.sequence
    assert view["assumptions"] == assumptions_view(sequence)
    assert [(a["step"], a["parameter"], a["source"], a["message"]) for a in view["assumptions"]] \
        == [(a.step, a.parameter, a.source, a.message) for a in sequence.assumptions]
    assert view["assumptions"][0]["message"].startswith(DROPPED)
    assert assumptions_view(None) == []


def test_the_simulate_summary_titles_mixed_assumptions_as_such(record, bioforge):
    from plateflow.simulate import simulate
    from plateflow.simulate.summary import format_summary

    sequence = record.final.sequence
    text = format_summary(simulate(sequence, bioforge), sequence)
    assert "Assumptions (2: platform defaults and limits" in text
    assert "Assumed platform defaults" not in text and DROPPED in text
