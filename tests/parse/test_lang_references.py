"""A step that refers to another in German, French or Spanish ("Waschen wie in Schritt 3",
"Laver comme à l'étape 3", "Lavar como en el paso 3") is that step again: the language tables
give "step" and "as in" their words, so the English reference rules read them.  Before, the
step number's word became a wash liquid ("Wash ... with Schritt 3")."""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol

GERMAN = """ELISA (Testanleitung)

1. Die Platte 3-mal mit je 300 µl Waschpuffer waschen.
2. Je 100 µl Probe in die Vertiefungen geben und 1 h bei RT inkubieren.
3. 4-mal mit 250 µl Waschpuffer waschen.
4. 100 µl Konjugat in jede Vertiefung geben, 30 min bei RT inkubieren.
5. {reference}
6. 100 µl TMB-Substrat zugeben, 15 min im Dunkeln inkubieren.
7. Die Extinktion bei 450 nm messen.
"""

FRENCH = """ELISA (notice)

1. Laver la plaque 3 fois avec 300 µl de tampon de lavage.
2. Ajouter 100 µl d'échantillon dans chaque puits et incuber 1 h à température ambiante.
3. Laver 4 fois avec 250 µl de tampon de lavage.
4. Ajouter 100 µl de conjugué dans chaque puits, incuber 30 min à température ambiante.
5. {reference}
6. Ajouter 100 µl de substrat TMB, incuber 15 min à l'obscurité.
7. Lire l'absorbance à 450 nm.
"""

SPANISH = """ELISA (instrucciones)

1. Lavar la placa 3 veces con 300 µl de tampón de lavado.
2. Añadir 100 µl de muestra a cada pocillo e incubar 1 h a temperatura ambiente.
3. Lavar 4 veces con 250 µl de tampón de lavado.
4. Añadir 100 µl de conjugado a cada pocillo, incubar 30 min a temperatura ambiente.
5. {reference}
6. Añadir 100 µl de sustrato TMB, incubar 15 min en oscuridad.
7. Leer la absorbancia a 450 nm.
"""


def washes(text: str) -> list[tuple]:
    return [(s.reagent.lower(), s.repeats, s.volume_ul)
            for s in parse_protocol(text).instrument if s.op == "wash"]


@pytest.mark.parametrize("template, reference", [
    (GERMAN, "Waschen wie in Schritt 3."),
    (GERMAN, "Die Platte wie in Schritt 3 waschen."),
    (GERMAN, "Erneut waschen, wie in Schritt 3 beschrieben."),
    (FRENCH, "Laver comme à l'étape 3."),
    (FRENCH, "Laver la plaque comme à l'étape 3."),
    (FRENCH, "Répéter le lavage comme à l'étape 3."),
    (SPANISH, "Lavar como en el paso 3."),
    (SPANISH, "Lavar la placa como en el paso 3."),
    (SPANISH, "Repetir el lavado como en el paso 3."),
])
def test_a_wash_as_in_another_step_is_that_wash(template, reference):
    found = washes(template.format(reference=reference))
    assert len(found) == 3, found
    first, third, again = found
    assert again[1:] == third[1:] == (4, 250) and again[0] == third[0], found
    assert not any(word in again[0] for word in ("schritt", "étape", "paso", "step"))
