"""The word-table machinery for other languages (issue 13): German clause-final verbs moved
to their clause's front, phrases that stand only before a number, phrases that open with a
comma (the French and Spanish "de X, de Y ou de Z" list)."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.parse.language import to_english
from plateflow.parse.verb_final import verb_first

VERBS = frozenset({"waschen", "zugeben", "inkubieren", "messen", "abdecken", "pipettieren"})
OPENERS = frozenset({"anschließend", "danach"})


@pytest.mark.parametrize("sentence, moved", [
    ("Dreimal mit 300 µl Waschpuffer waschen.", "Waschen Dreimal mit 300 µl Waschpuffer."),
    ("100 µl Substrat zugeben, 15 Minuten inkubieren.",
     "Zugeben 100 µl Substrat, Inkubieren 15 Minuten."),
    ("Abdecken und 2 Stunden inkubieren.", "Abdecken und Inkubieren 2 Stunden."),
    ("Extinktion bei 450 nm messen (Referenz 620 nm).",
     "Messen Extinktion bei 450 nm (Referenz 620 nm)."),
    ("Anschließend 50 µl Konjugat zugeben.", "Anschließend Zugeben 50 µl Konjugat."),
    ("100 µl Standards, Leerwerte und Proben pipettieren.",
     "Pipettieren 100 µl Standards, Leerwerte und Proben."),
])
def test_a_clause_final_verb_moves_to_its_clause_front(sentence, moved):
    assert verb_first(sentence, VERBS, OPENERS) == moved


@pytest.mark.parametrize("sentence, english", [
    ("Nach dem Waschen 100 µl Substrat zugeben.", "After the wash, add 100 µl substrate."),
    ("Nach der Inkubation die Platte dreimal waschen.",
     "After the incubation, wash the plate three times."),
    ("Nach jedem Waschschritt die Platte ausklopfen.",
     "After each wash step, tap out the plate."),
])
def test_a_fronted_phrase_of_time_stays_before_the_moved_verb(sentence, english):
    assert to_english(sentence, "de") == english


@pytest.mark.parametrize("sentence", [
    "Puffer zum Waschen.",  # a verb's form after an article or "zum" is a noun
    "Nach dem Pipettieren.",
    "Waschen Sie die Platte dreimal.",            # the verb opens the clause already
    "Die Platte mit dem Waschpuffer waschen lassen.",  # no verb of the table at the end
    "Messen Sie bei 450 nm.",
    "Waschpuffer verdünnen.",                       # not in this table
])
def test_a_clause_that_opens_with_its_verb_or_ends_without_one_stays(sentence):
    assert verb_first(sentence, VERBS, OPENERS) == sentence


_GERMAN_WORDS = st.sampled_from(
    ["100 µl", "Waschpuffer", "Platte", "dreimal", "mit", "bei", "37 °C", "Minuten", "und",
     ",", "waschen", "zugeben", "inkubieren", "Anschließend", "(Referenz 620 nm)", "oder"])


@settings(max_examples=200, deadline=None)
@given(st.lists(_GERMAN_WORDS, min_size=1, max_size=14))
def test_moving_verbs_never_loses_or_invents_a_word(words):
    sentence = " ".join(words) + "."
    moved = verb_first(sentence, VERBS, OPENERS)

    def bag(text: str) -> list[str]:
        return sorted(w.lower() for w in re.findall(r"[\w°µ()]+", text))

    assert bag(moved) == bag(sentence)


@pytest.mark.parametrize("sentence, lang, english", [
    ("Lire à 450 nm dans les 30 minutes.", "fr", "Read at 450 nm within 30 minutes."),
    ("Ajouter 50 µl dans les puits.", "fr", "Add 50 µl to the wells."),
    ("Innerhalb von 10 Minuten messen.", "de", "Read within 10 minutes."),
    ("Innerhalb von der Platte.", "de", "Innerhalb of the plate."),  # no number: no limit
    ("Ajouter 50 µl dans les 96 puits.", "fr", "Add 50 µl in the 96 wells."),  # no duration
    ("Lire dans les 15-20 min.", "fr", "Read within 15-20 min."),
    ("Leer dentro de los 15 minutos.", "es", "Read within 15 minutes."),
])
def test_a_number_phrase_stands_only_before_a_number(sentence, lang, english):
    assert to_english(sentence, lang) == english


@pytest.mark.parametrize("sentence, lang, english", [
    ("Déposer 100 µl de standard, de blanc ou d'échantillon.", "fr",
     "Add 100 µl of standard, blank or sample."),
    ("Ajouter 50 µl d'étalon et de contrôle.", "fr", "Add 50 µl of standard and control."),
    ("Añadir 50 µl de estándar, de control o de muestra.", "es",
     "Add 50 µl of standard, control or sample."),
])
def test_a_repeated_of_in_a_list_is_dropped(sentence, lang, english):
    assert to_english(sentence, lang) == english


@pytest.mark.parametrize("sentence, lang, english", [
    ("Laver deux fois.", "fr", "Wash two times."),
    ("Zweimal waschen.", "de", "Wash twice."),
    ("Lavar tres veces.", "es", "Wash three times."),
    ("Sous agitation (400 tr/min).", "fr", "With shaking (400 rpm)."),
    ("Auf einem Schüttler (400 U/min).", "de", "On a shaker (400 rpm)."),
])
def test_counts_and_units_are_words_of_the_table(sentence, lang, english):
    assert to_english(sentence, lang) == english
