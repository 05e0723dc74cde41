"""Swedish kit procedures through the same grammar (issue 13): the word table
``lexicon/languages_sv.yaml`` rewrites each sentence into the reader's English - the
imperative ("Tillsätt", "Inkubera"), the -s passive of a recipe ("tvättas", "späds"), the
article as the noun's ending ("brunnarna", "plattan"), units, decimal commas, incubation,
plate and well words, remark labels.  Swedish must not take the other languages' texts, nor
they a Swedish one; Norwegian and Danish are still refused (test_unread_language.py).  Our
own sentences, several wordings per class.  A day's label ("Dag 1", "Day 2") heads its steps.
"""

from __future__ import annotations

import pytest

from plateflow.errors import InputError
from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.language import text_language, to_english


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("text", [
    "1. Tillsätt 50 µl prov till varje brunn.\n2. Inkubera 1 h i rumstemperatur.\n",
    "Metod\n- Tvätta brunnarna tre gånger med 300 µl tvättbuffert.\n- Läs av vid 450 nm.\n",
    "Plattan inkuberas 30 minuter vid 37 °C och tvättas sedan med PBS.",
])
def test_swedish_is_told(text: str) -> None:
    assert text_language(text) == "sv"


@pytest.mark.parametrize("text, lang", [
    ("1. Voeg 50 µl monster toe aan elk putje.\n2. Incubeer 1 uur bij kamertemperatuur.\n",
     "nl"),
    ("1. Geben Sie 50 µl Probe in jede Vertiefung.\n2. Die Platte 1 Stunde bei "
     "Raumtemperatur inkubieren.\n", "de"),
    ("1. Add 50 µL of sample to each well of the plate.\n2. Incubate for 1 hour at room "
     "temperature and wash the wells.\n", "en"),
])
def test_other_languages_keep_theirs(text: str, lang: str) -> None:
    assert text_language(text) == lang


@pytest.mark.parametrize("swedish, english", [
    # the imperative
    ("Tillsätt 100 µl konjugat till varje brunn.", "Add 100 µl conjugate to each well."),
    ("Pipettera 20 µl standard i brunnarna.", "Pipette 20 µl standard to the wells."),
    ("Sug bort vätskan från alla brunnar.", "Aspirate the liquid from all wells."),
    ("Skaka plattan i 2 minuter.", "Shake the plate for 2 minutes."),
    # the -s passive of a recipe: the participle of a lab note
    ("Plattan tvättas fyra gånger med tvättlösning.",
     "The plate washed four times with wash solution."),
    ("Antikroppen späds 1:500 i buffert.", "The antibody diluted 1:500 in buffer."),
    # decimal commas, the dark, a remark's label
    ("Stoppa reaktionen med 50 µl 0,5 M svavelsyra.",
     "Stop the reaction with 50 µl 0.5 M sulfuric acid."),
    ("Inkubera 15 min i mörker.", "Incubate 15 min in the dark."),
    ("Obs: skaka inte plattan.", "Note: shake not the plate."),
])
def test_sentences_read_as_english(swedish: str, english: str) -> None:
    assert to_english(swedish, "sv") == english


KIT = """\
ELISA för IL-8

Förberedelser
- Späd tvättbuffert 1:20 i destillerat vatten.
- Låt alla reagens nå rumstemperatur.

Utförande
1. Tillsätt 100 µl standard eller prov till varje brunn.
2. Täck plattan och inkubera 2 timmar vid rumstemperatur.
3. Tvätta brunnarna 4 gånger med 300 µl tvättbuffert.
4. Tillsätt 100 µl konjugat per brunn och inkubera 1 h vid 37 °C.
5. Tvätta 4 gånger som i steg 3.
6. Tillsätt 100 µl substratlösning och inkubera 15 minuter i mörker.
7. Stoppa reaktionen med 50 µl stopplösning.
8. Läs av absorbansen vid 450 nm inom 30 minuter.
"""


def test_a_swedish_kit_reads_as_its_steps() -> None:
    ops = _ops(KIT)
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                      "wash", "dispense", "incubate", "dispense", "read"]
    assert ops[1]["duration_s"] == 7200 and 18 <= ops[1]["temperature_c"] <= 25
    assert ops[2]["repeats"] == 4 and ops[2]["volume_ul"] == 300
    assert ops[4]["duration_s"] == 3600 and ops[4]["temperature_c"] == 37
    assert ops[6]["volume_ul"] == 100 and "substrate" in ops[6]["reagent"]
    assert ops[8]["volume_ul"] == 50 and "stop" in ops[8]["reagent"]
    assert ops[9]["wavelength_nm"] == 450


METHODS = """\
Cellviabilitet (resazurin)

Dag 1
1. Så 10 000 celler per brunn i 100 µl odlingsmedium i en svart 96-brunnsplatta.
2. Inkubera över natten vid 37 °C, 5 % CO2.

Dag 2
3. Avlägsna mediet och tillsätt 100 µl medium med substans till brunnarna.
4. Inkubera 48 timmar vid 37 °C.
5. Tillsätt 10 µl resazurinlösning till varje brunn, inkubera 2 h vid 37 °C i mörker.
6. Läs av fluorescensen: excitation 560 nm, emission 590 nm.
"""


def test_a_swedish_cell_assay_over_two_days_is_read() -> None:
    ops = _ops(METHODS)
    kinds = [s["op"] for s in ops]
    assert kinds[-5:] == ["dispense", "incubate", "dispense", "incubate", "read"]
    assert ops[-5]["volume_ul"] == 100 and ops[-4]["duration_s"] == 172800
    assert ops[-3]["volume_ul"] == 10 and ops[-2]["duration_s"] == 7200
    assert ops[-1]["excitation_nm"] == 560 and ops[-1]["emission_nm"] == 590


@pytest.mark.parametrize("label", ["Day 1", "Dag 2", "Tag 1", "Day 3 (after 24 h)"])
def test_a_days_label_heads_its_steps(label: str) -> None:
    text = (f"Assay\n\nPreparation\n- Thaw the substrate on ice.\n\n{label}\n"
            "1. Add 25 ul gel to each well.\n2. Incubate 2 h at 37 C.\n")
    assert [s["op"] for s in _ops(text)] == ["dispense", "incubate"]


@pytest.mark.parametrize("text, name", [
    ("1. Tilsett 50 µl prøve i hver brønn.\n2. Inkuber platen i 30 minutter ved "
     "romtemperatur.\n3. Vask brønnene 3 ganger.\n", "Norwegian"),
    ("1. Tilsæt 50 µl prøve til hver brønd.\n2. Inkuber pladen i 30 minutter ved "
     "stuetemperatur.\n3. Vask brøndene 3 gange.\n", "Danish"),
])
def test_norwegian_and_danish_are_still_refused(text: str, name: str) -> None:
    with pytest.raises(InputError, match=f"reads as {name}"):
        parse_protocol(text)
