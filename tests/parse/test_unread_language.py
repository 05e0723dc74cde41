"""A procedure in a language the rules parser does not read is refused with one line."""

from __future__ import annotations

import pytest

from plateflow.errors import InputError
from plateflow.parse import parse_protocol

PORTUGUESE = """Procedimento do ensaio
1. Lavar os poços 3 vezes com 300 µL de tampão de lavagem.
2. Pipetar 50 µL de padrão ou amostra em cada poço.
3. Incubar por 1 hora à temperatura ambiente, depois lavar 5 vezes.
4. Adicionar 100 µL de solução de substrato em cada poço e incubar no escuro.
"""
DUTCH = """Werkwijze
1. Was de putjes 3 keer met 300 µL wasbuffer.
2. Voeg 50 µL standaard of monster toe aan elk putje van de plaat.
3. Incubeer 60 minuten bij kamertemperatuur, was daarna de putjes 5 keer.
4. Voeg 100 µL substraat oplossing toe aan de putjes en incubeer in het donker.
"""


@pytest.mark.parametrize(("text", "name"), [(PORTUGUESE, "Portuguese"), (DUTCH, "Dutch")])
def test_an_unread_language_is_named(text, name):
    with pytest.raises(InputError, match=f"reads as {name}.*English, German, French, Spanish "
                                         "and Italian"):
        parse_protocol(text)


@pytest.mark.parametrize("text", [
    "1. Lavar los pocillos 3 veces con 300 µL de tampón de lavado.\n2. Añadir 50 µL de estándar "
    "o muestra a cada pocillo.\n3. Incubar durante 1 hora a temperatura ambiente.\n",
    "1. Laver les puits 3 fois avec 300 µL de tampon de lavage.\n2. Ajouter 50 µL d'étalon ou "
    "d'échantillon dans chaque puits.\n3. Incuber pendant 1 heure à température ambiante.\n",
    "1. Wash the wells 3 times with 300 µL wash buffer (Tampão de lavagem, Lavaggio).\n2. Add "
    "50 µL of standard or sample to each well.\n3. Incubate for 1 hour at room temperature.\n",
])
def test_read_languages_and_a_stray_foreign_word_are_not_refused(text):
    assert parse_protocol(text).instrument


@pytest.mark.parametrize(("text", "name"), [
    ("1. Pipetteer 10 µL monster in de putjes.\n2. Incubeer 10 minuten bij kamertemperatuur.\n",
     "Dutch"),
    ("1. Pipetar 10 µL de amostra nos poços.\n2. Incubar 10 minutos em temperatura ambiente.\n",
     "Portuguese"),
])
def test_a_short_text_that_reads_as_nothing_names_its_language(text, name):
    with pytest.raises(InputError, match=f"reads as {name}"):
        parse_protocol(text)
