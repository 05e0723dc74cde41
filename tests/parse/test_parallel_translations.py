"""A bilingual insert that says each step twice, once per language, is read once per step
(plateflow/parse/parallel_translations.py), and its heading keeps a bracketed equation
("Plate (columns 1-3 = triplicates)", plateflow/parse/lines.py)."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.parallel_translations import blank_parallel_translations


def ops(text: str) -> list[str]:
    return [s.op for s in parse_protocol(text).instrument]


GERMAN = """Assay plate (clear 96-well) / Testplatte
1. Add 50 µL of sample to wells A1-D6.
   50 µL Probe in die Vertiefungen A1-D6 pipettieren.
2. Add 100 µL of substrate to every well.
   100 µL Substrat in jede Vertiefung pipettieren.
3. Incubate 30 min at 37 °C.
   30 Minuten bei 37 °C inkubieren.
4. Read the absorbance at 405 nm.
   Die Extinktion bei 405 nm messen.
"""

FRENCH = """Protocole / Mode opératoire
1) Ajouter 100 µL de tampon dans chaque puits. Add 100 µL of buffer to each well.
2) Incuber 10 min à 25 °C. Incubate 10 min at 25 °C.
3) Lire l'absorbance à 450 nm. Read absorbance at 450 nm.
"""

SPANISH = """- Add 25 µL of standard to column 1 and 2.
  Añadir 25 µL de estándar a las columnas 1 y 2.
- Wash 3 times with 300 µL wash buffer.
  Lavar 3 veces con 300 µL de tampón de lavado.
- Read at 450 nm. / Leer a 450 nm.
"""


@pytest.mark.parametrize("text, expected", [
    (GERMAN, ["dispense", "dispense", "incubate", "read"]),
    (FRENCH, ["dispense", "incubate", "read"]),
    (SPANISH, ["dispense", "wash", "read"]),
])
def test_each_step_is_read_once(text, expected):
    assert ops(text) == expected


def test_the_translation_is_blanked_and_the_spans_kept():
    out = blank_parallel_translations(GERMAN)
    assert len(out) == len(GERMAN) and out.count("\n") == GERMAN.count("\n")
    assert "pipettieren" not in out and "Add 50 µL of sample to wells A1-D6." in out


@pytest.mark.parametrize("text", [
    # one language only
    "1. Add 50 µL of sample to each well.\n2. Add 50 µL of conjugate to each well.\n",
    # a second language that says other numbers: not a translation
    "1. Add 50 µL of sample to each well.\n   Danach 10 Minuten bei 37 °C inkubieren.\n",
])
def test_other_texts_are_unchanged(text):
    assert blank_parallel_translations(text) == text


@pytest.mark.parametrize("heading", [
    "Plate (columns 1-3 = triplicates)",
    "Plate / Platte (columns 1-6 = samples, 7-12 = controls, in duplicate)",
    "Reaction plate (row H = blanks)",
])
def test_a_heading_with_an_equation_in_its_remark_ends_the_preparation(heading):
    text = ("Preparation\n- Buffer: 50 mM Tris pH 8.0, keep cold.\n- Substrate 2 mM in buffer.\n\n"
            f"{heading}\n1. Add 100 µL of buffer to each well.\n2. Incubate 10 min at 25 °C.\n"
            "3. Read at 405 nm.\n")
    assert ops(text) == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("text", [
    "Medium exchange\nHeLa cells already grow in 100 µL DMEM in wells A1-B12 (plated "
    "yesterday).\nAspirate the medium from wells A1-B12, then add 100 µL of fresh medium to "
    "them.\n",
    "Wash\nThe cells sit in 200 µL medium in B2-G11.\nRemove the medium in B2-G11 and add "
    "200 µL of PBS.\n",
    "Feed\nOrganoids in 50 µL medium in row A.\nAdd 50 µL of medium in row A.\n",
])
def test_english_sentences_with_words_other_languages_share_are_not_translations(text):
    # "in", "of", "medium" are Dutch words too: they say nothing of a second language
    assert blank_parallel_translations(text) == text
