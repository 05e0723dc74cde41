"""German, French and Spanish kit procedures through the same grammar (issue 13): word
tables rewrite each sentence into the reader's English; the source spans stay as written."""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.language import text_language, to_english

DATA = Path(__file__).parent / "data"

EXPECTED = [
    ("dispense", 100.0), ("incubate", 7200.0), ("wash", 300.0), ("dispense", 100.0),
    ("incubate", 3600.0), ("dispense", 100.0), ("incubate", 900.0), ("dispense", 50.0),
    ("read", None),
]


@pytest.mark.parametrize("lang", ["de", "fr", "es"])
def test_a_kit_procedure_reads_the_same_in_each_language(lang):
    text = (DATA / f"procedure_{lang}.txt").read_text(encoding="utf-8")
    assert text_language(text) == lang
    protocol = parse_protocol(text)
    steps = to_bench(protocol)["instrument"]
    got = [(s["op"], s.get("volume_ul", s.get("duration_s"))) for s in steps]
    assert got == EXPECTED
    assert steps[2]["repeats"] == 4 and "wash" in steps[2]["reagent"].lower()
    assert steps[1]["temperature_c"] == 20 and steps[4]["temperature_c"] == 37
    assert steps[-1]["wavelength_nm"] == 450
    reagents = " ".join(s.get("reagent", "") for s in steps).lower()
    for word in ("standard", "sample", "conjugate", "substrate", "stop"):
        assert word in reagents
    for step in protocol.instrument:  # spans point at the source as written
        assert step.span.text in text


@pytest.mark.parametrize("sentence, lang, english", [
    ("Geben Sie 0,5 ml Puffer in jede Vertiefung.", "de", "Add 0.5 ml Puffer to each well."),
    ("Ajoutez 2,5 µl de substrat dans chaque puits.", "fr",
     "Add 2.5 µl of substrate to each well."),
    ("Lave la placa 3 veces.", "es", "Wash the plate 3 times."),
    ("Waschen Sie die Platte 4-mal.", "de", "Wash the plate 4 times."),
])
def test_sentences_are_rewritten_word_by_word(sentence, lang, english):
    assert to_english(sentence, lang) == english


@pytest.mark.parametrize("text, lang", [
    ("Add 100 µL of standard to each well and incubate for 2 h at room temperature.", "en"),
    ("Incubate the plate with the German Waschpuffer und Konjugat for 1 h.", "en"),
    ("Inkubieren Sie die Platte und waschen Sie die Vertiefungen mit Puffer.", "de"),
    ("Incubez la plaque et lavez les puits avec le tampon dans chaque puits.", "fr"),
    ("Incube la placa y lave los pocillos con el tampón en cada pocillo.", "es"),
])
def test_the_language_of_a_text(text, lang):
    assert text_language(text) == lang


def test_an_english_text_builds_no_language_table(monkeypatch):
    """Deciding the language needs the marker words only: the phrase patterns of a table
    (most of the tables' start-up cost) are built for the language a text is in, once."""
    from plateflow.parse import language

    built: list[int] = []
    real = language._by_first_token
    monkeypatch.setattr(language, "_by_first_token",
                        lambda phrases: built.append(len(phrases)) or real(phrases))
    language._table.cache_clear()
    english = (Path(__file__).resolve().parents[2] / "examples" / "bca.txt").read_text("utf-8")
    assert text_language(english) == "en"
    parse_protocol(english)
    assert built == []
    german = (DATA / "procedure_de.txt").read_text(encoding="utf-8")
    parse_protocol(german)
    parse_protocol(german)
    assert len(built) == 1 and built[0] > 100
    assert language._table("de")["markers"] == language.read_markers()["de"]
