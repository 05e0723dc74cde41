"""Kit procedures in French, German and Spanish, one class of wording at a time (issue 13):
repeat counts in words, shaking and its units, darkness, read time limits, stop verbs,
liquid lists, wash nouns.  Each class is tested on three sentences of different wording per
language, each inside a short procedure of that language, through the whole parser."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ReadStep,
    WashStep,
    _Step,
)
from plateflow.parse import parse_protocol
from plateflow.parse.language import text_language

OPENING = {  # a first step in the language, so that each text is long enough to be told
    "fr": "1. Ajouter 100 µl d'échantillon dans chaque puits et incuber 1 heure.\n2. ",
    "de": "1. 100 µl Probe in jede Vertiefung geben und 1 Stunde inkubieren.\n2. ",
    "es": "1. Añadir 100 µl de muestra en cada pocillo e incubar 1 hora.\n2. ",
}


def _steps(lang: str, sentence: str) -> list[_Step]:
    text = f"Mode opératoire / Testdurchführung / Procedimiento\n\n{OPENING[lang]}{sentence}\n"
    assert text_language(text) == lang
    return parse_protocol(text).instrument[2:]  # after the opening's dispense and wait


def _nominal(value) -> float | None:
    return getattr(value, "nominal", value)


@pytest.mark.parametrize("lang, sentence, repeats, volume", [
    ("fr", "Laver la plaque trois fois avec 250 µl de tampon de lavage.", 3, 250),
    ("fr", "Laver quatre fois les puits avec 300 µl de solution de lavage.", 4, 300),
    ("fr", "Effectuer deux lavages avec 350 µl de tampon de lavage par puits.", 2, 350),
    ("de", "Die Platte viermal mit 250 µl Waschpuffer waschen.", 4, 250),
    ("de", "Zweimal mit je 350 µl Waschlösung pro Vertiefung waschen.", 2, 350),
    ("de", "Drei Waschschritte mit 300 µl Waschpuffer durchführen.", 3, 300),
    ("de", "Waschen Sie die Vertiefungen fünfmal mit 300 µl Waschpuffer.", 5, 300),
    ("es", "Lavar los pocillos tres veces con 300 µl de tampón de lavado.", 3, 300),
    ("es", "Lave la placa dos veces con 250 µl de solución de lavado.", 2, 250),
    ("es", "Realizar cuatro lavados con 350 µl de solución de lavado.", 4, 350),
])
def test_repeat_counts_in_words(lang, sentence, repeats, volume):
    (wash,) = _steps(lang, sentence)
    assert isinstance(wash, WashStep)
    assert wash.repeats == repeats and wash.volume_ul == volume
    assert "wash" in wash.reagent.lower()


@pytest.mark.parametrize("lang, sentence, rpm, seconds", [
    ("fr", "Incuber 1 heure à 37 °C sous agitation (500 tr/min).", 500, 3600),
    ("fr", "Incuber 30 minutes à température ambiante sur un agitateur à 600 rpm.", 600, 1800),
    ("fr", "Couvrir la plaque et incuber 2 heures avec agitation douce (300 tours/min).", 300,
     7200),
    ("de", "1 Stunde bei 37 °C unter Schütteln (500 U/min) inkubieren.", 500, 3600),
    ("de", "Die Platte 30 Minuten auf einem Plattenschüttler bei 600 rpm inkubieren.", 600,
     1800),
    ("de", "Inkubieren Sie 2 Stunden auf dem Schüttler (300 U/min).", 300, 7200),
    ("es", "Incubar 1 hora a 37 °C en agitación (500 rpm).", 500, 3600),
    ("es", "Incubar 30 minutos a temperatura ambiente en un agitador a 600 rpm.", 600, 1800),
    ("es", "Cubrir la placa e incubar 2 horas con agitación suave (300 r.p.m.).", 300, 7200),
])
def test_shaking_and_its_speed(lang, sentence, rpm, seconds):
    (wait,) = _steps(lang, sentence)
    assert isinstance(wait, IncubateStep)
    assert wait.shake_rpm == rpm and _nominal(wait.duration_s) == seconds


@pytest.mark.parametrize("lang, sentence", [
    ("fr", "Incuber 15 minutes à l'abri de la lumière."),
    ("fr", "Incuber 20 minutes dans le noir à température ambiante."),
    ("fr", "Incuber la plaque 15 minutes, protégée de la lumière."),
    ("de", "15 Minuten lichtgeschützt inkubieren."),
    ("de", "20 Minuten im Dunkeln bei Raumtemperatur inkubieren."),
    ("de", "Die Platte 15 Minuten vor Licht geschützt inkubieren."),
    ("es", "Incubar 15 minutos en oscuridad."),
    ("es", "Incubar 20 minutos protegido de la luz a temperatura ambiente."),
    ("es", "Incubar la placa 15 minutos en la oscuridad."),
])
def test_darkness(lang, sentence):
    (wait,) = _steps(lang, sentence)
    assert isinstance(wait, IncubateStep) and wait.dark


@pytest.mark.parametrize("lang, sentence, within", [
    ("fr", "Lire la densité optique à 450 nm dans les 15 minutes.", 900),
    ("fr", "Mesurer l'absorbance à 450 nm dans un délai de 10 minutes.", 600),
    ("fr", "Dans les 20 minutes, lire l'absorbance à 450 nm.", 1200),
    ("de", "Die Extinktion innerhalb von 15 Minuten bei 450 nm messen.", 900),
    ("de", "Innerhalb von 10 Minuten die Extinktion bei 450 nm messen.", 600),
    ("de", "Messen Sie die Extinktion bei 450 nm binnen 20 Minuten.", 1200),
    ("es", "Leer la absorbancia a 450 nm dentro de los 15 minutos.", 900),
    ("es", "Medir la absorbancia a 450 nm dentro de 10 minutos.", 600),
    ("es", "Leer la densidad óptica a 450 nm en los siguientes 20 minutos.", 1200),
])
def test_read_time_limits(lang, sentence, within):
    (read,) = _steps(lang, sentence)
    assert isinstance(read, ReadStep)
    assert read.wavelength_nm == 450 and read.within_s == within


@pytest.mark.parametrize("lang, sentence, volume", [
    ("fr", "Arrêter la réaction en ajoutant 50 µl de solution d'arrêt dans chaque puits.", 50),
    ("fr", "Stopper la réaction avec 100 µl de solution d'arrêt.", 100),
    ("fr", "Arrêtez la réaction par l'ajout de 100 µl de solution d'arrêt.", 100),
    ("de", "Die Reaktion mit 50 µl Stopplösung pro Vertiefung stoppen.", 50),
    ("de", "Stoppen Sie die Reaktion durch Zugabe von 100 µl Stopplösung.", 100),
    ("de", "Reaktion mit 100 µl Stopplösung abstoppen.", 100),
    ("es", "Detener la reacción con 50 µl de solución de parada.", 50),
    ("es", "Detenga la reacción añadiendo 100 µl de solución de frenado a cada pocillo.", 100),
    ("es", "Parar la reacción con 100 µl de solución de parada.", 100),
])
def test_stop_verbs(lang, sentence, volume):
    (stop,) = _steps(lang, sentence)
    assert isinstance(stop, DispenseStep)
    assert stop.volume_ul == volume and stop.reagent == "stop solution"


@pytest.mark.parametrize("lang, sentence, names", [
    ("fr", "Déposer 50 µl de standard, de contrôle ou d'échantillon dans les puits.",
     "standard, control or sample"),
    ("fr", "Distribuer 100 µl d'étalons et d'échantillons dans les puits correspondants.",
     "standards and samples"),
    ("fr", "Pipeter 100 µl de blanc, d'étalon ou d'échantillon dans les puits appropriés.",
     "blank, standard or sample"),
    ("de", "50 µl Standard, Kontrolle oder Probe in die entsprechenden Vertiefungen pipettieren.",
     "standard, control or sample"),
    ("de", "Je 100 µl Standards und Proben in die vorgesehenen Vertiefungen geben.",
     "standards and samples"),
    ("de", "Pipettieren Sie 100 µl Leerwert, Standard oder Probe in die Vertiefungen.",
     "blank, standard or sample"),
    ("es", "Dispensar 50 µl de estándar, de control o de muestra en los pocillos.",
     "standard, control or sample"),
    ("es", "Añadir 100 µl de estándares y muestras en los pocillos correspondientes.",
     "standards and samples"),
    ("es", "Pipetear 100 µl de blanco, estándar o muestra en los pocillos asignados.",
     "blank, standard or sample"),
])
def test_liquid_lists_take_the_layout_liquids(lang, sentence, names):
    (dispense,) = _steps(lang, sentence)
    assert isinstance(dispense, DispenseStep)
    assert dispense.reagent == names
    assert dispense.from_layout and dispense.target == "sample_like"


@pytest.mark.parametrize("lang, sentence, reagent", [
    ("de", "100 µl TMB-Substratlösung in jede Vertiefung zugeben.", "TMB-Substratlösung"),
    ("de", "Anschließend 50 µl Biotin-Konjugat zugeben.", "Biotin-Konjugat"),
    ("de", "Danach 0,5 ml Substratlösung in alle Vertiefungen pipettieren.",
     "substrate solution"),
])
def test_german_verb_final_additions_keep_the_name_without_the_verb(lang, sentence, reagent):
    (dispense,) = _steps(lang, sentence)
    assert isinstance(dispense, DispenseStep) and dispense.reagent == reagent
