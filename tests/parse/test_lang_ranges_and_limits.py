"""Well ranges and read time limits in other languages: "B1 a G1", "B1 à G1", "B1 bis G1" are
ranges like "B1 to G1" (lexicon/wells.yaml range_words); "antes de 60 minutos", "avant 60
minutes", "spätestens nach 60 Minuten" are time limits like "within 60 minutes"."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.wells import explicit_wells


@pytest.mark.parametrize("text", [
    "Ensayo de Bradford\nAñadir 50 µL de PBS a los pocillos B1 a G1 y B2 a G2.",
    "Dosage de Bradford\nAjouter 50 µL de PBS dans les puits B1 à G1 et B2 à G2.",
    "Bradford-Test\nGeben Sie 50 µl PBS in die Vertiefungen B1 bis G1 und B2 bis G2.",
])
def test_a_range_word_of_another_language_spans_the_wells(text):
    (step,) = [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]
    assert sorted(step.target) == sorted(f"{r}{c}" for r in "BCDEFG" for c in (1, 2))


def test_range_words_in_english_and_a_lone_well_stay_as_they_were():
    assert explicit_wells("wells B1 to B3 and C1 through C2") == ["B1", "B2", "B3", "C1", "C2"]
    assert explicit_wells("well A1 at 450 nm") == ["A1"]


@pytest.mark.parametrize("text", [
    "Ensayo de Bradford\nAñadir 150 µL de reactivo a cada pocillo.\n"
    "Leer la absorbancia a 595 nm antes de 60 minutos.",
    "Dosage\nAjouter 150 µL de réactif dans chaque puits.\n"
    "Lire l'absorbance à 595 nm avant 60 minutes.",
    "Test\nGeben Sie 150 µl Reagenz in jede Vertiefung.\n"
    "Die Extinktion bei 595 nm spätestens nach 60 Minuten messen.",
])
def test_a_read_time_limit_in_another_language_is_kept(text):
    (read,) = [s for s in parse_protocol(text).instrument if isinstance(s, ReadStep)]
    assert read.within_s == 3600
