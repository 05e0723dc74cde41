"""Polish kit procedures through the same grammar: the word tables
``lexicon/languages_pl.yaml`` and ``languages_pl_nouns.yaml`` rewrite each sentence into the
reader's English - the infinitive ("Dodać"), the imperative ("Dodaj"), "Należy dodać", the
nouns in the forms their case gives them ("dołek", "do każdego dołka", "w dołkach"), the
instrumental that says "with" ("buforem płuczącym"), "po 100 µl" (100 µl each), decimal
commas, a clause that opens with its object ("Płytkę przemyć 3 razy"), Polish headings.
Polish must not take the other languages' texts, nor they a Polish one; Norwegian and Danish
are still refused (test_unread_language.py).  Our own sentences, several wordings per class.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.language import text_language, to_english
from plateflow.parse.sections import section_kind


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("text", [
    "1. Dodać 50 µl próbki do każdego dołka.\n2. Inkubować 1 godzinę w temperaturze "
    "pokojowej.\n",
    "Procedura\n- Płukać dołki 3 razy buforem płuczącym.\n- Odczytać absorbancję przy 450 nm.\n",
    "Należy dodać 100 µl koniugatu do każdej studzienki i inkubować płytkę 30 minut w "
    "ciemności.",
])
def test_polish_is_told(text: str) -> None:
    assert text_language(text) == "pl"


@pytest.mark.parametrize("text, lang", [
    ("1. Tillsätt 50 µl prov till varje brunn.\n2. Inkubera 1 h i rumstemperatur.\n", "sv"),
    ("1. Voeg 50 µl monster toe aan elk putje.\n2. Incubeer 1 uur bij kamertemperatuur.\n",
     "nl"),
    ("1. Adicionar 50 µL de amostra em cada poço.\n2. Incubar durante 1 hora à temperatura "
     "ambiente no escuro.\n", "pt"),
    ("1. Add 50 µL of sample to each well of the plate.\n2. Incubate for 1 hour at room "
     "temperature and wash the wells with 1 % (w/v) BSA.\n", "en"),
    # an English procedure that names a Polish kit's buffer stays English
    ("1. Wash the wells 3 times with 300 µL wash buffer (bufor płuczący).\n2. Add 50 µL of "
     "standard to each well.\n3. Incubate for 1 hour at room temperature.\n", "en"),
])
def test_other_languages_keep_theirs(text: str, lang: str) -> None:
    assert text_language(text) == lang


@pytest.mark.parametrize("polish, english", [
    # adding: the infinitive, the imperative, "po" before a volume (each)
    ("Dodać 100 µl koniugatu do każdego dołka.", "Add 100 µl conjugate to each well."),
    ("Dodaj 50 µl próbki do każdej studzienki.", "Add 50 µl sample to each well."),
    ("Dodać po 100 µl roztworu substratu do wszystkich dołków.",
     "Add 100 µl substrate solution to all wells."),
    ("Odpipetować 25 µl kalibratorów do dołków.", "Pipette 25 µl calibrators to the wells."),
    # incubating: room temperature, a stated temperature, the dark, "przez" before a time
    ("Inkubować 30 minut w temperaturze pokojowej.",
     "Incubate 30 minutes at room temperature."),
    ("Inkubuj płytkę przez 1 godzinę w temperaturze 37 °C.",
     "Incubate plate for 1 hour at 37 °C."),
    ("Inkubować 15 minut w ciemności.", "Incubate 15 minutes in the dark."),
    ("Inkubować 20 minut w ciemnym miejscu.", "Incubate 20 minutes in the dark."),
    # washing: a count and a volume, the instrumental ("buforem": with buffer), "-krotnie"
    ("Przepłukać 3 razy 300 µl buforu płuczącego.", "Wash 3 times 300 µl wash buffer."),
    ("Płukać dołki 4 razy buforem płuczącym.", "Wash wells 4 times with wash buffer."),
    ("Przemyć płytkę trzykrotnie 0,3 ml roztworu płuczącego.",
     "Wash plate three times 0.3 ml wash buffer."),
    # the object before its verb: the verb goes first
    ("Płytkę przemyć 5-krotnie buforem do płukania.", "Wash plate 5 times with wash buffer."),
    ("Płytkę inkubować 2 godziny w temperaturze pokojowej.",
     "Incubate plate 2 hours at room temperature."),
    ("Absorbancję odczytać przy 405 nm.", "Read absorbance at 405 nm."),
    ("Usunąć zawartość i płytkę przemyć 3 razy.",
     "Remove the contents and wash plate 3 times."),
    # reading, shaking, decimal commas
    ("Odczytać absorbancję przy 450 nm.", "Read absorbance at 450 nm."),
    ("Odczytaj fluorescencję przy wzbudzeniu 485 nm i emisji 535 nm.",
     "Read fluorescence at excitation 485 nm and emission 535 nm."),
    ("Wytrząsać płytkę 5 minut na wytrząsarce (500 obr/min).",
     "Shake plate 5 minutes on a shaker (500 rpm)."),
    ("Dodać 0,1 ml roztworu stopującego.", "Add 0.1 ml stop solution."),
    # "po" before a duration is "after"; before a volume it says nothing
    ("Po 10 minutach dodać po 50 µl roztworu zatrzymującego.",
     "After 10 minutes add 50 µl stop solution."),
])
def test_sentences_read_as_english(polish: str, english: str) -> None:
    assert to_english(polish, "pl") == english


KIT = """\
ELISA IL-6

Przygotowanie odczynników
- Rozcieńczyć koncentrat buforu płuczącego 1:20 wodą destylowaną.

Procedura
1. Dodać 100 µl standardu lub próbki do każdego dołka.
2. Płytkę inkubować 2 godziny w temperaturze pokojowej.
3. Przepłukać 3 razy 300 µl buforu płuczącego.
4. Dodaj 100 µl koniugatu do każdej studzienki i inkubuj 1 godzinę w temperaturze 37 °C.
5. Płukać dołki 4 razy buforem płuczącym.
6. Należy dodać 100 µl roztworu substratu TMB. Inkubować 15 minut w ciemności.
7. Dodać po 50 µl roztworu zatrzymującego (0,5 M H2SO4).
8. Odczytać absorbancję przy 450 nm w ciągu 30 minut.

Wyniki
Próbki o stężeniu powyżej 500 pg/ml rozcieńczyć i powtórzyć oznaczenie.
"""


def test_a_polish_kit_reads_as_its_steps() -> None:
    protocol = parse_protocol(KIT)
    ops = to_bench(protocol)["instrument"]
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                      "wash", "dispense", "incubate", "dispense", "read"]
    assert ops[0]["volume_ul"] == 100 and "sample" in ops[0]["reagent"]
    assert ops[1]["duration_s"] == 7200 and 18 <= ops[1]["temperature_c"] <= 25
    assert ops[2]["repeats"] == 3 and ops[2]["volume_ul"] == 300
    assert ops[4]["duration_s"] == 3600 and ops[4]["temperature_c"] == 37
    assert ops[5]["repeats"] == 4
    assert "substrate" in ops[6]["reagent"] and ops[7]["duration_s"] == 900
    assert ops[8]["volume_ul"] == 50 and "stop" in ops[8]["reagent"]
    assert ops[9]["wavelength_nm"] == 450
    # the buffer's dilution is bench work; the results section holds no step
    assert [m.span.line for m in protocol.manual] == [4]
    assert [m.section for m in protocol.manual] == ["reagent preparation"]
    assert not protocol.warnings


METHODS = """\
Oznaczenie fluorescencyjne

Wykonanie oznaczenia
1. Do każdego dołka dodać 50 µl próbki.
2. Inkubuj płytkę przez 1 godzinę w temperaturze 37 °C.
3. Płytkę przemyć 5-krotnie buforem do płukania.
4. Odpipetować po 100 µl koniugatu do wszystkich studzienek.
5. Płytkę przepłukać trzy razy 250 µl roztworu płuczącego.
6. Nanieść 100 µl substratu do każdej studzienki i inkubować 20 minut w ciemnym miejscu.
7. Fluorescencję odczytać przy 485/535 nm.
"""


def test_fronted_places_and_objects_are_read() -> None:
    ops = _ops(METHODS)
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "wash",
                                      "dispense", "incubate", "read"]
    assert ops[0]["volume_ul"] == 50 and ops[1]["duration_s"] == 3600
    assert ops[2]["repeats"] == 5
    assert ops[4]["repeats"] == 3 and ops[4]["volume_ul"] == 250
    assert ops[7]["excitation_nm"] == 485 and ops[7]["emission_nm"] == 535


CELLS = """\
Test żywotności komórek
Komórki wysiano dzień wcześniej, 10 000 komórek na dołek w 100 µl pożywki.
1. Usunąć pożywkę z dołków i dodać 100 µl świeżej pożywki z badanym związkiem.
2. Inkubować 48 godzin w temperaturze 37 °C, 5% CO2.
3. Dodać po 10 µl odczynnika do każdego dołka.
4. Po 2 godzinach inkubacji w 37 °C zmierzyć absorbancję przy 570 nm.
"""


def test_a_polish_cell_assay_starts_from_its_seeded_plate() -> None:
    protocol = parse_protocol(CELLS)
    ops = to_bench(protocol)["instrument"]
    assert [s["op"] for s in ops] == ["remove", "dispense", "incubate", "dispense",
                                      "incubate", "read"]
    assert ops[1]["volume_ul"] == 100 and ops[2]["duration_s"] == 172800
    assert ops[3]["volume_ul"] == 10
    assert ops[4]["duration_s"] == 7200 and ops[4]["temperature_c"] == 37
    assert ops[5]["wavelength_nm"] == 570
    assert [s.how for s in protocol.plate_start] == ["seeded"]


@pytest.mark.parametrize("heading, kind", [
    ("Wyniki", "none"),
    ("Obliczenia i interpretacja", "none"),
    ("Przechowywanie zestawu", "none"),
    ("Przygotowanie odczynników", "manual"),
    ("PRZYGOTOWANIE PRÓBEK", "manual"),
    ("Przygotowanie roztworów roboczych", "manual"),
])
def test_polish_headings_say_what_their_section_holds(heading: str, kind: str) -> None:
    assert section_kind(heading) == kind


BILINGUAL = """\
Procedure / Procedura
1. Add 100 µL of sample to each well.
   Dodać 100 µl próbki do każdego dołka.
2. Incubate for 1 hour at room temperature.
   Inkubować 1 godzinę w temperaturze pokojowej.
3. Wash the wells 3 times with 300 µL wash buffer.
   Przepłukać dołki 3 razy 300 µl buforu płuczącego.
4. Read the absorbance at 450 nm.
   Odczytać absorbancję przy 450 nm.
"""


def test_an_english_insert_with_its_polish_translation_reads_each_step_once() -> None:
    assert text_language(BILINGUAL) == "en"
    ops = _ops(BILINGUAL)
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "read"]
    assert ops[2]["repeats"] == 3 and ops[2]["volume_ul"] == 300
