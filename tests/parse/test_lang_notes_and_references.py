"""Kit procedures in German, French and Spanish (the language tables, not parsers of their
own): a short procedure is recognised by its kit words, a remark's label marks a note, a
step refers to another by its number; a reference wavelength given as a range is one
reference (its first end), and a role word that goes on to a number is that number's."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol


def ops(text: str) -> list[str]:
    return [step.op for step in parse_protocol(text).instrument]


@pytest.mark.parametrize("text", [
    "1. 100 µl Probe in jede Kavität pipettieren.\n2. 60 Minuten inkubieren.\n"
    "3. Bei 450 nm messen.\n",
    "1. Pipeter 100 µl d’échantillon par puits.\n2. Incuber 60 minutes.\n3. Lire à 450 nm.\n",
    "1. Pipetear 100 µl de muestra en cada pocillo.\n2. Incubar 60 minutos a temperatura "
    "ambiente.\n3. Leer a 450 nm.\n",
])
def test_a_three_line_procedure_is_read_in_its_language(text):
    assert ops(text) == ["dispense", "incubate", "read"]


@pytest.mark.parametrize("note", [
    "Hinweise: Die Pipettierzeit sollte 10 Minuten nicht überschreiten.",
    "Remarques : le temps de pipetage ne doit pas dépasser 10 minutes.",
    "Notas: el tiempo de pipeteo no debe superar 10 minutos.",
])
def test_a_remark_label_marks_a_note_not_a_wait(note):
    procedure = {
        "H": "1. 100 µl Probe in jede Kavität pipettieren.\n2. 60 Minuten bei Raumtemperatur "
             "inkubieren.\n3. Bei 450 nm messen.\n",
        "R": "1. Pipeter 100 µl d’échantillon dans chaque puits.\n2. Incuber 60 minutes à "
             "température ambiante.\n3. Lire à 450 nm.\n",
        "N": "1. Pipetear 100 µl de muestra en cada pocillo.\n2. Incubar 60 minutos a "
             "temperatura ambiente.\n3. Leer a 450 nm.\n",
    }[note[0]]
    assert ops(f"{procedure}\n{note}\n") == ["dispense", "incubate", "read"]


GERMAN = ("1. 100 µl Probe in jede Kavität pipettieren.\n"
          "2. 60 Minuten bei Raumtemperatur inkubieren.\n"
          "3. Inhalt absaugen und 3-mal mit je 300 µl Waschpuffer waschen.\n"
          "4. 100 µl Konjugat in jede Kavität pipettieren.\n"
          "5. {again}\n6. Bei 450 nm messen.\n")


@pytest.mark.parametrize("again", ["Waschen wie unter 3. beschrieben.",
                                   "Wie unter 3 beschrieben waschen.",
                                   "Waschen wie unter Punkt 3 beschrieben."])
def test_a_german_wash_as_under_step_three_is_that_wash(again):
    washes = [s for s in parse_protocol(GERMAN.format(again=again)).instrument
              if s.op == "wash"]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300), (3, 300)]


@pytest.mark.parametrize("again", ["Wash as under 3.", "Wash as in item 3 above.",
                                   "Wash the plate as in point 3."])
def test_an_english_wash_as_in_item_three_is_that_wash(again):
    text = ("1. Add 100 µL of sample to each well and incubate 1 h.\n"
            "2. Add 50 µL of buffer and incubate 10 min.\n"
            "3. Wash 4 times with 350 µL of wash buffer.\n"
            f"4. Add 100 µL of conjugate and incubate 30 min.\n5. {again}\n"
            "6. Read at 450 nm.\n")
    washes = [s for s in parse_protocol(text).instrument if s.op == "wash"]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(4, 350), (4, 350)]


@pytest.mark.parametrize(("line", "wavelength", "reference"), [
    ("Measure the absorbance within 15 minutes at 450 nm (reference wavelength 620-650 nm).",
     450, [620]),
    ("Read at 450 nm (reference 620–650 nm).", 450, [620]),
    ("Die Extinktion bei 450 nm messen (Referenzwellenlänge 620-650 nm).", 450, [620]),
    ("Read at 450 nm and 620 nm (reference).", 450, [620]),
    ("Read at 405 nm (reference at 490 nm).", 405, [490]),
])
def test_a_reference_range_is_one_reference_and_the_read_keeps_its_wavelength(
        line, wavelength, reference):
    steps = parse_protocol(f"1. Add 100 µL of stop solution to each well.\n2. {line}\n")
    read = steps.instrument[-1]
    assert (read.wavelength_nm, read.reference_nm) == (wavelength, reference)


@pytest.mark.parametrize("text", [
    "1. Pipeter 100 µl d’échantillon dans chaque puits.\n2. Laver 4 fois avec 350 µl de "
    "solution de lavage.\n3. Ajouter 100 µl de conjugué.\n4. Laver comme indiqué à l'étape 2.\n"
    "5. Lire à 450 nm.\n",
    "1. Pipetear 100 µl de muestra en cada pocillo.\n2. Lavar 4 veces con 350 µl de tampón "
    "de lavado.\n3. Añadir 100 µl de conjugado.\n4. Lavar como se indica en el paso 2.\n"
    "5. Leer a 450 nm.\n",
    "1. 100 µl Probe in jede Kavität pipettieren.\n2. 4-mal mit je 350 µl Waschpuffer "
    "waschen.\n3. 100 µl Konjugat pipettieren.\n4. Wie angegeben waschen.\n"
    "5. Bei 450 nm messen.\n",
])
def test_a_wash_as_indicated_in_step_two_is_that_wash(text):
    washes = [s for s in parse_protocol(text).instrument if s.op == "wash"]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(4, 350), (4, 350)]
