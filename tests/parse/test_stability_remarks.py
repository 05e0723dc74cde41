"""How long a colour or a signal lasts is a remark about the read, not an incubation:
"the colour is stable for 60 minutes", in English, German, French and Spanish."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.parse import parse_protocol

KITS = {
"de": """Durchführung:
1. Je 10 µl Standard oder Probe in die Vertiefungen der Platte pipettieren.
2. 200 µl Färbereagenz in jede Vertiefung geben und mit dem Schüttler mischen.
3. 5 Minuten bei Raumtemperatur inkubieren. Das Signal bleibt danach etwa 30 Minuten stabil.
4. Die Extinktion bei 595 nm messen.
""",
"fr": """Mode opératoire :
1. Déposez 10 µl de standard ou d'échantillon dans les puits de la plaque.
2. Ajoutez 200 µl de réactif de coloration dans chaque puits et agitez.
3. Incubez 5 minutes à température ambiante. La coloration reste stable environ 30 minutes.
4. Lisez l'absorbance à 595 nm.
""",
"es": """Procedimiento:
1. Pipetee 10 µl de estándar o muestra en los pocillos de la placa.
2. Añada 200 µl de reactivo de color a cada pocillo y agite.
3. Incube 5 minutos a temperatura ambiente. El color es estable durante unos 30 minutos.
4. Lea la absorbancia a 595 nm.
""",
}


ENGLISH = "Add 250 µL of dye reagent to each well. Incubate 10 min at room temperature. {} " \
          "Read the absorbance at 595 nm."


def _waits(text: str) -> list[float]:
    return [s.duration_s for s in parse_protocol(text).instrument if isinstance(s, IncubateStep)]


@pytest.mark.parametrize("language", sorted(KITS))
def test_a_kits_stability_remark_is_no_incubation(language: str) -> None:
    assert _waits(KITS[language]) == [300.0]


@pytest.mark.parametrize("remark", [
    "The colour is stable for about 60 minutes.",
    "The signal remains constant for 1 h.",
    "The blue colour stays stable for up to 30 min.",
    "Colour development is complete after 5 min and lasts 1 h.",
])
def test_an_english_stability_remark_is_no_incubation(remark: str) -> None:
    assert _waits(ENGLISH.format(remark)) == [600.0]


def test_a_wait_in_the_same_words_is_still_a_wait() -> None:
    assert _waits(ENGLISH.format("Then leave the plate for 30 min.")) == [600.0, 1800.0]
