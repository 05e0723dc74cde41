"""A procedure in a language the rules parser does not read is refused with one line."""

from __future__ import annotations

import pytest

from plateflow.errors import InputError
from plateflow.parse import parse_protocol

POLISH = """Procedura
1. Dodać 50 µL standardu lub próbki do każdego dołka płytki.
2. Inkubować 60 minut w temperaturze pokojowej, w ciemności.
3. Płukać dołki 5 razy roztworem płuczącym.
"""
"""Polish was refused until its word tables (lexicon/languages_pl*.yaml); now it is read."""


NORWEGIAN = """Fremgangsmåte
1. Tilsett 50 µl standard eller prøve i hver brønn.
2. Inkuber platen i 60 minutter ved romtemperatur, i mørket.
3. Vask brønnene 5 ganger med vaskeløsning.
"""
DANISH = """Fremgangsmåde
1. Tilsæt 50 µl standard eller prøve til hver brønd.
2. Inkuber pladen i 60 minutter ved stuetemperatur, i mørke.
3. Vask brøndene 5 gange med vaskeopløsning.
"""


SLOVAK = """Postup
1. Pridajte 50 µl štandardu alebo vzorky do každej jamky.
2. Inkubujte 60 minút pri izbovej teplote v tme.
3. Jamky premyte 5-krát premývacím roztokom.
"""
SLOVAK_KIT = """Pracovný postup
1. Do jamiek napipetujte po 100 µl vzoriek a kalibrátorov podľa schémy.
2. Doštičku zakryte fóliou a inkubujte 30 minút pri izbovej teplote.
3. Obsah jamiek odsajte a jamky premyte 3-krát premývacím roztokom.
4. Zmerajte absorbanciu pri 450 nm.
"""
CZECH = """Postup
1. Přidejte 50 µl standardu nebo vzorku do každé jamky.
2. Inkubujte 60 minut při pokojové teplotě ve tmě.
3. Jamky promyjte 5krát promývacím roztokem.
"""


@pytest.mark.parametrize(("text", "name"), [(NORWEGIAN, "Norwegian"), (DANISH, "Danish"),
                                            (SLOVAK, "Slovak"), (SLOVAK_KIT, "Slovak")])
def test_an_unread_language_is_named(text, name):
    with pytest.raises(InputError, match=f"reads as {name}.*English, German, French, Spanish, "
                                         "Italian, Portuguese, Dutch, Swedish, Polish and "
                                         "Czech"):
        parse_protocol(text)


def test_polish_is_read_now():
    assert [s.op for s in parse_protocol(POLISH).instrument] == ["dispense", "incubate", "wash"]


def test_czech_is_read_not_refused_as_slovak():
    """Czech and Slovak share "jamky", "inkubujte", "roztoku": a Czech text is read."""
    assert [s.op for s in parse_protocol(CZECH).instrument] == ["dispense", "incubate", "wash"]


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
    ("1. Tilsett 10 µl prøve i brønnene.\n2. Inkuber 10 minutter ved romtemperatur.\n",
     "Norwegian"),
])
def test_a_short_text_that_reads_as_nothing_names_its_language(text, name):
    with pytest.raises(InputError, match=f"reads as {name}"):
        parse_protocol(text)


def test_the_words_named_are_the_same_in_every_process():
    """The words named as evidence: the most frequent first, ties in alphabetical order (the
    markers are a set, whose order changes with the process's hash seed)."""
    import os
    import re
    import subprocess
    import sys

    code = ("from plateflow.parse.unread_language import unread_language\n"
            f"print(unread_language({NORWEGIAN!r}, {{}}, min_hits=1))")
    answers = {subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                              check=True, env={**os.environ, "PYTHONHASHSEED": str(seed)}
                              ).stdout for seed in range(4)}
    assert len(answers) == 1, answers
    name, words = eval(answers.pop())  # noqa: S307 - our own child's repr of a tuple
    assert name == "Norwegian"
    said = re.findall(r"[^\W\d_]+", NORWEGIAN.lower())
    ranked = [(-said.count(w), w) for w in words]
    assert ranked == sorted(ranked)
