"""A French practical (issue 13): a liquid's name the tables do not know stays whole
("réactif de coloration", not "reagent of coloration"), and a kept standard or sample name
still says its role; planning a volume ("Comptez 150 µL par puits") is no step; a legend of
rows after a column target ("columns 3 and 4 (row A: liver, row B: muscle)") narrows it to
those rows; "Préparations ..." heads bench work and "Compte rendu" the report."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol
from plateflow.parse.bench import _explicit_wells
from plateflow.parse.language import to_english
from plateflow.parse.wells import line_wells


def _dispenses(text: str) -> list[tuple]:
    return [(s.reagent, s.volume_ul, tuple(_explicit_wells(s)))
            for s in parse_protocol(text).instrument if s.op == "dispense"]


@pytest.mark.parametrize("sentence, name", [
    ("Ajoutez 150 µL de réactif de coloration dans chaque puits.", "réactif de coloration"),
    ("Ajoutez 100 µL de solution de révélation dans chaque puits.", "solution de révélation"),
    ("Déposez 40 µL de tampon de neutralisation dans chaque puits.", "tampon de neutralisation"),
])
def test_an_unknown_name_stays_whole(sentence, name):
    english = to_english(sentence, "fr")
    assert name in english
    assert " of " in english.split(name)[0]  # the "de" before the quantity's liquid: "of"


@pytest.mark.parametrize("sentence, kept", [
    ("Préparez la gamme dans des tubes de 1,5 mL.", "in of the tubes of 1.5 mL"),
    ("Ajoutez 200 µL de réactif A dans chaque puits.", "of reagent A"),
    ("Lavez 3 fois avec 300 µL de tampon.", "of tampon"),
])
def test_a_connective_between_other_words_is_translated(sentence, kept):
    assert kept in to_english(sentence, "fr")


@pytest.mark.parametrize("line", [
    "Déposez 20 µL de chaque point de gamme dans les colonnes 1 et 2.",
    "Déposez 20 µL de chaque étalon dans les colonnes 1 et 2.",
    "Déposez 20 µL de chaque point de la gamme dans les colonnes 1 et 2.",
])
def test_a_kept_standard_name_says_its_role(line):
    text = f"TP\n\n1. {line}\n2. Lisez l'absorbance à 562 nm.\n"
    (reagent, volume, wells), = _dispenses(text)
    assert volume == 20.0 and "standard" in reagent.lower() and len(wells) == 16


@pytest.mark.parametrize("line", [
    "Comptez 150 µL par puits, plus 5 % de marge.",
    "Prévoyez 100 µL par puits et 10 % de marge.",
    "Comptez 200 µL de réactif par puits.",
])
def test_planning_a_volume_is_no_step(line):
    text = (f"TP\n\n1. Déposez 25 µL d'échantillon dans chaque puits.\n2. {line}\n"
            "3. Lisez l'absorbance à 562 nm.\n")
    assert len(_dispenses(text)) == 1


@pytest.mark.parametrize("where, wells", [
    ("to columns 3 and 4 (row A: liver, row B: muscle, row C: yeast)",
     {"A3", "B3", "C3", "A4", "B4", "C4"}),
    ("to columns 1-2 (row A = 1000 ng/mL ... row H = blank)",
     {f"{r}{c}" for r in "ABCDEFGH" for c in (1, 2)}),
    ("to columns 5 and 6 (row D: serum 1, row F: serum 2)", {"D5", "F5", "D6", "F6"}),
    ("in the columns 7 and 8 (row B : plasma, row C : urine)", {"B7", "C7", "B8", "C8"}),
])
def test_a_legend_of_rows_narrows_the_columns(where, wells):
    assert set(line_wells(where)) == wells


def test_columns_without_a_legend_are_whole():
    assert len(line_wells("to columns 3 and 4 (in duplicate)")) == 16


def test_preparations_and_report_sections_give_no_plate_steps():
    text = ("TP 3\n\nA. Préparations à la paillasse\n- Comptez 100 µL par puits.\n"
            "- Diluez chaque extrait au 1/5 dans l'eau.\n\nB. Plaque\n"
            "1. Déposez 10 µL de chaque extrait dilué dans les colonnes 3 et 4.\n"
            "2. Lisez l'absorbance à 595 nm.\n\nC. Compte rendu\n"
            "- Soustrayez le blanc et tracez A595 en fonction de la concentration.\n")
    steps = parse_protocol(text).instrument
    assert [s.op for s in steps] == ["dispense", "read"]
    assert steps[0].reagent.startswith("extrait") and len(_explicit_wells(steps[0])) == 16


@pytest.mark.parametrize("sentence, english", [
    ("Couvrez la plaque et incubez-la 30 min à 37 °C.",
     "Cover the plate and incubate 30 min at 37 °C."),
    ("Videz les puits et lavez-les 4 fois.", "Empty the wells and wash 4 times."),
    ("Agitez-la 1 min sur l'agitateur.", "Shake 1 min on the shaker."),
])
def test_a_verbs_hyphenated_pronoun_goes(sentence, english):
    assert to_english(sentence, "fr") == english


def test_a_compound_with_a_hyphen_is_no_pronoun():
    assert to_english("Prenez rendez-vous.", "fr").endswith("rendez-vous.")


def test_a_french_practical_in_other_verbs():
    text = ("TP\n\nManipulation\n"
            "1. Répartissez 100 µL de chaque standard dans les colonnes 1 et 2.\n"
            "2. Introduisez 100 µL de chaque échantillon dilué dans les puits restants.\n"
            "3. Recouvrez la plaque et laissez incuber 2 h à température ambiante.\n"
            "4. Videz les puits et lavez-les 4 fois avec 300 µL de tampon de lavage.\n"
            "5. Lisez la densité optique à 450 nm.\n")
    steps = parse_protocol(text).instrument
    assert [s.op for s in steps] == ["dispense", "dispense", "incubate", "wash", "read"]
    assert steps[0].reagent == "standard" and len(_explicit_wells(steps[0])) == 16
    assert steps[1].reagent.startswith("sample") and steps[3].repeats == 4
