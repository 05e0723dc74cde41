"""Dutch kit procedures through the same grammar (issue 13): the word table
``lexicon/languages_nl.yaml`` rewrites each sentence into the reader's English - the imperative
with its separable particle ("Voeg ... toe aan"), the infinitive that closes a recipe's clause
("Twee keer wassen met ..."), units, decimal commas, "t/m" ranges, incubation, plate and well
words, remark labels.  Dutch must not take German, English or Romance texts, nor they a Dutch
one; Norwegian, Danish and Slovak are still refused (test_unread_language.py).  Our own sentences,
several wordings per class."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.language import text_language, to_english


@pytest.mark.parametrize("text", [
    "1. Voeg 50 µl monster toe aan elk putje.\n2. Incubeer 1 uur bij kamertemperatuur.\n",
    "Werkwijze\n- 100 µl buffer toevoegen aan de wells van de plaat.\n- Drie keer wassen.\n",
    "Pipetteer 20 µl standaard in de putjes en laat het 10 minuten staan in het donker.",
])
def test_dutch_is_told(text: str) -> None:
    assert text_language(text) == "nl"


@pytest.mark.parametrize("text, lang", [
    ("1. Geben Sie 50 µl Probe in jede Vertiefung.\n2. Die Platte 1 Stunde bei "
     "Raumtemperatur inkubieren.\n", "de"),
    ("1. Add 50 µL of sample to each well of the plate.\n2. Incubate for 1 hour at room "
     "temperature and wash the wells.\n", "en"),
    ("1. Adicionar 50 µL de amostra em cada poço.\n2. Incubar durante 1 hora à temperatura "
     "ambiente no escuro.\n", "pt"),
    ("1. Ajouter 50 µL d'échantillon dans chaque puits de la plaque.\n2. Incuber 1 heure à "
     "température ambiante.\n", "fr"),
])
def test_other_languages_keep_theirs(text: str, lang: str) -> None:
    assert text_language(text) == lang


@pytest.mark.parametrize("dutch, english", [
    # the imperative and its particle at the clause's end
    ("Voeg 75 µl conjugaat toe aan elk putje.", "Add 75 µl conjugate to each well."),
    ("Zuig de vloeistof af uit alle putjes.", "Aspirate the liquid from all wells."),
    # the infinitive of a recipe closes its clause, with a phrase put after it or not
    ("40 µl substraat toevoegen.", "Add 40 µl substrate."),
    ("Vijf keer wassen met 250 µl wasbuffer.", "Wash five times with 250 µl wash buffer."),
    ("60 µl reagens toevoegen aan kolom 3 t/m 8.", "Add 60 µl reagent to column 3 to 8."),
    ("De plaat afdekken met folie.", "Cover the plate with sealing film."),
    ("De plaat afdekken met folie en 10 min wachten.",
     "Cover the plate with sealing film and wait 10 min."),
    ("30 µl monster pipetteren naar rij C.", "Pipette 30 µl sample to row C."),
    # decimal commas and ranges between rows
    ("Stop de reactie met 50 µl 0,5 M zwavelzuur.",
     "Stop the reaction with 50 µl 0.5 M sulfuric acid."),
    ("Pipetteer 15 µl monster in de putjes van rij B t/m F.",
     "Pipette 15 µl sample to the wells of row B to F."),
    # a prohibition is no instruction; an infinitive after "te" is none either
    ("Niet op de cellaag pipetteren.", "Do not pipette on the cell layer."),
    ("De standaarden hoeven niet mee te schudden.", "The standards need not along to shake."),
])
def test_sentences_are_rewritten(dutch: str, english: str) -> None:
    assert to_english(dutch, "nl") == english


def test_a_remark_label_keeps_its_clause_after_it() -> None:
    # the closing verb moves to its clause's front, after the label, not before it
    assert to_english("Let op: de standaarden pas na het lyseren toevoegen.", "nl").startswith(
        "Note: add the standards")


KIT = """Werkwijze
1. Pipetteer 25 µl standaard of monster in de putjes.
2. Voeg 100 µl conjugaat toe aan elk putje.
3. Dek de plaat af en incubeer 1 uur bij kamertemperatuur op een schudder (500 rpm).
4. Was de putjes vier keer met 300 µl wasbuffer.
5. Voeg 100 µl substraatoplossing toe aan alle putjes en incubeer 15 minuten in het donker.
6. Stop de reactie met 50 µl stopoplossing.
7. Meet de extinctie bij 450 nm.
"""

RECIPE = """Uitvoering
- Twee keer wassen met 150 µl PBS per well.
- 80 µl reagens toevoegen aan kolom 1 t/m 6.
- 45 minuten incuberen bij 37 °C.
- Niet schudden.
- Fluorescentie meten (excitatie 485 nm, emissie 520 nm).
"""

FLEMISH = """Procedure
1) Breng 10 µl van elk staal in de putjes van rij A t/m D.
2) Incubeer 2 uur bij 4 °C.
   Opmerking: de plaat mag niet uitdrogen, niet schudden.
3) Spoel de putjes drie keer met 200 µl wasbuffer.
4) Lees de absorptie af bij 405 nm.
"""


def _ops(text: str) -> list:
    assert text_language(text) == "nl"
    return parse_protocol(text).instrument


def test_a_kit_insert_in_the_imperative() -> None:
    steps = _ops(KIT)
    assert [s.op for s in steps] == ["dispense", "dispense", "incubate", "wash", "dispense",
                                     "incubate", "dispense", "read"]
    assert [s.volume_ul for s in steps if isinstance(s, DispenseStep)] == [25, 100, 100, 50]
    shaken = steps[2]
    assert isinstance(shaken, IncubateStep)
    assert (shaken.duration_s, shaken.shake_rpm) == (3600, 500)
    wash = steps[3]
    assert isinstance(wash, WashStep) and (wash.repeats, wash.volume_ul) == (4, 300)
    dark = steps[5]
    assert isinstance(dark, IncubateStep) and dark.duration_s == 900
    read = steps[-1]
    assert isinstance(read, ReadStep) and read.wavelength_nm == 450


def test_a_recipe_of_infinitives() -> None:
    steps = _ops(RECIPE)
    assert [s.op for s in steps] == ["wash", "dispense", "incubate", "read"]
    assert (steps[0].repeats, steps[0].volume_ul) == (2, 150)
    addition = steps[1]
    assert isinstance(addition, DispenseStep) and addition.volume_ul == 80
    assert addition.target == [f"{r}{c}" for c in range(1, 7) for r in "ABCDEFGH"]
    assert (steps[2].duration_s, steps[2].temperature_c) == (2700, 37)
    assert steps[3].mode == "fluorescence"


def test_flemish_words_and_a_remark() -> None:
    steps = _ops(FLEMISH)
    assert [s.op for s in steps] == ["dispense", "incubate", "wash", "read"]
    assert steps[0].target == [f"{r}{c}" for r in "ABCD" for c in range(1, 13)]
    assert (steps[1].duration_s, steps[1].temperature_c) == (7200, 4)
    assert steps[2].repeats == 3
    assert steps[3].wavelength_nm == 405


REMARKS = """Benodigdheden
- Wasbuffer: 0,05% Tween-20 in PBS
- Substraat: vlak voor gebruik oplossen, donker houden

Uitvoering
1. Voeg 50 µl monster toe aan elk putje.
   Let op: de monsters eerst 1:10 verdunnen en goed mengen.
2. Incubeer 30 minuten bij 37 °C.
   Belangrijk: niet langer dan 40 minuten incuberen.
3. Meet de absorptie bij 620 nm.
"""


def test_remark_labels_and_material_lists_hold_no_steps() -> None:
    steps = _ops(REMARKS)
    assert [s.op for s in steps] == ["dispense", "incubate", "read"]
    assert steps[1].duration_s == 1800


METHODS = """Methode
Aan elk putje werd 30 µl serum toegevoegd. De plaat werd 90 minuten bij 37 °C geïncubeerd
en daarna vier keer gewassen met 250 µl wasbuffer. Vervolgens werd 100 µl substraat
toegevoegd. Na 15 minuten werd de reactie gestopt met 50 µl stopoplossing en de absorptie
werd gemeten bij 492 nm.
"""


@pytest.mark.parametrize("dutch, english", [
    # a passive's closing participle goes after its auxiliary
    ("De plaat werd 2 uur bij 4 °C geïncubeerd.", "The plate was incubated 2 h at 4 °C."),
    ("Aan elk putje werd 20 µl monster toegevoegd.", "To each well was added 20 µl sample."),
    ("De putjes worden drie keer gewassen.", "The wells are washed three times."),
])
def test_a_passive_participle_follows_its_auxiliary(dutch: str, english: str) -> None:
    assert to_english(dutch, "nl") == english


def test_a_methods_section_in_the_passive() -> None:
    steps = _ops(METHODS)
    assert [s.op for s in steps] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                     "dispense", "read"]
    assert [(s.reagent, s.volume_ul) for s in steps if isinstance(s, DispenseStep)][:2] == [
        ("serum", 30), ("substrate", 100)]
    assert steps[2].repeats == 4
    assert steps[-1].wavelength_nm == 492


PRACTICAL = """Werkwijze
1. Pipetteer 20 µl van elke standaard en elk monster in duplo in de microtiterplaat.
2. Voeg aan ieder putje 180 µl werkreagens toe.
3. Dek de plaat af met folie en zet hem 45 min in de incubator (37 °C).
4. Lees de absorbantie af bij 562 nm.
"""


def test_a_practical_with_a_working_reagent_and_the_incubator() -> None:
    steps = _ops(PRACTICAL)
    assert [s.op for s in steps] == ["dispense", "dispense", "incubate", "read"]
    assert (steps[1].reagent, steps[1].volume_ul) == ("working reagent", 180)
    assert (steps[2].duration_s, steps[2].temperature_c) == (2700, 37)
    assert steps[3].wavelength_nm == 562
