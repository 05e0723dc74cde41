"""How a methods text opens its sentences: numbers written out with a capital, and a first
line that is prose running on into the next line (no title)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.quantities import find_durations, find_volumes
from plateflow.parse.segment import segment


@pytest.mark.parametrize("text, volume", [
    ("Fifty microlitres of conjugate were added to each well.", 50.0),
    ("Twenty µL of medium was removed.", 20.0),
    ("Seventy-five microliters of substrate went into every well.", 75.0),
])
def test_a_volume_written_out_at_the_start_of_a_sentence(text: str, volume: float) -> None:
    assert [v.value for v in find_volumes(text)][:1] == [volume]


@pytest.mark.parametrize("text, seconds", [
    ("Thirty minutes later the plate was read.", 1800.0),
    ("Ten minutes at room temperature followed.", 600.0),
    ("Two hours of incubation at 37 °C came next.", 7200.0),
])
def test_a_time_written_out_at_the_start_of_a_sentence(text: str, seconds: float) -> None:
    assert [d.value for d in find_durations(text)][:1] == [seconds]


def test_a_capital_article_is_no_number() -> None:
    assert [v.value for v in find_volumes("A 100 µL aliquot of each sample")] == [100.0]


@pytest.mark.parametrize("text", [
    "The plate was coated overnight. Fifty microlitres of serum were\n"
    "added to each well and the plate was incubated for 1 h at 37 °C.\n",
    "Cells were seeded the day before in plate T and 20 µL of medium were\n"
    "taken from each well.\n",
    "Samples were thawed on ice and 100 µL of each was\npipetted into the wells.\n",
])
def test_a_first_line_that_runs_on_is_prose_not_a_title(text: str) -> None:
    found = segment(text)
    assert found.title == ""
    assert found.sentences and found.sentences[0].raw.startswith(text.split()[0])


def test_a_methods_paragraph_with_written_numbers_reads_its_steps() -> None:
    protocol = parse_protocol(
        "Fifty microlitres of diluted serum were added to each well of the coated plate and\n"
        "the plate was incubated for one hour at 37 °C. Thirty minutes of development with\n"
        "100 µL of TMB followed, and the absorbance was read at 450 nm.\n")
    dispenses = [s for s in protocol.instrument if isinstance(s, DispenseStep)]
    assert dispenses and dispenses[0].volume_ul == pytest.approx(50.0)
    assert any(isinstance(s, IncubateStep) and s.duration_s == pytest.approx(3600.0)
               for s in protocol.instrument)


def test_a_title_line_stays_a_title() -> None:
    found = segment("Human IL-8 ELISA Kit\n\n1. Add 100 µL of standard to each well.\n")
    assert found.title == "Human IL-8 ELISA Kit"
