"""Czech kit procedures through the same grammar: the word tables ``lexicon/languages_cs.yaml``
and ``languages_cs_nouns.yaml`` rewrite each sentence into the reader's English - the
imperative ("Napipetujte", "Přidejte"), the infinitive ("Přidat"), the nouns in the forms
their case gives them ("jamka", "do každé jamky", "v jamkách", "z jamek"), the instrumental
that says "with" ("promývacím roztokem"), "po 100 µl" (100 µl each), "3×" and "3krát",
decimal commas, a clause that opens with its object ("Jamky promyjte 3×"), the wells first
("Do všech jamek kromě blanku napipetujte ..."), headings in capitals ("8. PRACOVNÍ POSTUP").
Czech must not take the other languages' texts (Polish above all: they share words), nor
they a Czech one; Slovak is refused by name (test_unread_language.py).  Our own sentences,
several wordings per class.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.language import text_language, to_english
from plateflow.parse.sections import section_kind


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("text", [
    "1. Napipetujte 50 µl vzorku do každé jamky.\n2. Inkubujte 1 hodinu při pokojové "
    "teplotě.\n",
    "Postup\n- Jamky promyjte 3× promývacím roztokem.\n- Změřte absorbanci při 450 nm.\n",
    "Přidat 100 µl konjugátu do každé jamky a inkubovat destičku 30 minut ve tmě.",
])
def test_czech_is_told(text: str) -> None:
    assert text_language(text) == "cs"


@pytest.mark.parametrize("text, lang", [
    # Polish shares "do", "na", "po", "minut" and the kit nouns' stems: it stays Polish
    ("1. Dodać 50 µl próbki do każdego dołka.\n2. Inkubować 1 godzinę w temperaturze "
     "pokojowej.\n3. Przemyć płytkę 3 razy buforem płuczącym.\n", "pl"),
    ("Należy dodać po 100 µl koniugatu do każdej studzienki i inkubować płytkę 30 minut "
     "w ciemności na wytrząsarce.", "pl"),
    ("1. Tillsätt 50 µl prov till varje brunn.\n2. Inkubera 1 h i rumstemperatur.\n", "sv"),
    ("1. Geben Sie 50 µl Probe in jede Vertiefung.\n2. 1 Stunde bei Raumtemperatur "
     "inkubieren.\n", "de"),
    # an English procedure that names a Czech kit's buffer stays English
    ("1. Wash the wells 3 times with 300 µL wash buffer (promývací roztok).\n2. Add 50 µL of "
     "standard to each well.\n3. Incubate for 1 hour at room temperature.\n", "en"),
])
def test_other_languages_keep_theirs(text: str, lang: str) -> None:
    assert text_language(text) == lang


@pytest.mark.parametrize("czech, english", [
    # adding: the imperative, the infinitive, "po" before a volume (each), the wells' cases
    ("Napipetujte 100 µl konjugátu do každé jamky.", "Pipette 100 µl conjugate to each well."),
    ("Pipetujte 50 µl vzorku do každé jamky.", "Pipette 50 µl sample to each well."),
    ("Přidejte po 100 µl substrátového roztoku do všech jamek.",
     "Add 100 µl substrate solution to all wells."),
    ("Přidat 0,5 ml promývacího roztoku do jamek.", "Add 0.5 ml wash buffer to the wells."),
    ("Odpipetujte 25 µl kalibrátorů do jamky B2.", "Pipette 25 µl calibrators to the well B2."),
    # incubating: room temperature (two words for it), a stated temperature, the dark
    ("Inkubujte 30 minut při pokojové teplotě.", "Incubate 30 minutes at room temperature."),
    ("Inkubovat 2 hodiny při laboratorní teplotě.", "Incubate 2 hours at room temperature."),
    ("Destičku inkubujte po dobu 1 hodiny při 37 °C ve tmě.",
     "Incubate plate for 1 hour at 37 °C in the dark."),
    ("Inkubujte 15 minut na třepačce.", "Incubate 15 minutes on a shaker."),
    # washing: "3×", "3krát", "třikrát", the instrumental ("roztokem": with ...)
    ("Promyjte 3× 300 µl promývacího roztoku.", "Wash 3× 300 µl wash buffer."),
    ("Jamky promyjte 4krát promývacím roztokem.", "Wash wells 4 times with wash buffer."),
    ("Promýt destičku třikrát 0,3 ml promývacího pufru.",
     "Wash plate three times 0.3 ml wash buffer."),
    ("Obsah jamek odsajte a jamky promyjte 5× 250 µl promývacího roztoku.",
     "Aspirate the contents of the wells and wash wells 5× 250 µl wash buffer."),
    # reading: the object before or after its verb, a recommended reference
    ("Změřte absorbanci při 450 nm.", "Read absorbance at 450 nm."),
    ("Absorbanci změřte při 405 nm.", "Read absorbance at 405 nm."),
    ("Změřit fluorescenci při excitaci 485 nm a emisi 535 nm.",
     "Read fluorescence at excitation 485 nm and emission 535 nm."),
    ("Do 20 minut změřte absorbanci při 450 nm; doporučená referenční vlnová délka 630 nm.",
     "Within 20 minutes read absorbance at 450 nm; reference wavelength 630 nm."),
    # stopping and shaking
    ("Reakci zastavte přidáním 50 µl stop roztoku do každé jamky.",
     "Stop reaction by adding 50 µl stop solution to each well."),
    ("Přidejte 0,1 ml zastavovacího roztoku.", "Add 0.1 ml stop solution."),
    ("Destičku protřepejte 5 minut na orbitální třepačce.",
     "Shake plate 5 minutes on an orbital shaker."),
    # "po" before a duration is "after"; a step named again
    ("Po 10 minutách přidejte po 50 µl stop roztoku.",
     "After 10 minutes add 50 µl stop solution."),
    ("Promyjte stejně jako v bodě 3.", "Wash as in step 3."),
    # the well's other cases: "z jamek", "v jamkách", "v každé jamce", "z každé jamky"
    ("Odsajte tekutinu z jamek.", "Aspirate liquid from the wells."),
    ("Odsajte obsah z každé jamky.", "Aspirate the contents from each well."),
    ("Ponechte roztok v jamkách 30 s.", "Let stand solution in the wells 30 s."),
    ("V každé jamce ponechte 100 µl média.", "In each well let stand 100 µl medium."),
    # row A is no "a" (and); the one-word negative; the instrumental of a reference
    ("Přidejte 50 µl do jamek řady A.", "Add 50 µl to the wells row A."),
    ("Do jamky A1 nepipetujte vzorek.", "To the well A1 do not pipette sample."),
    ("Změřte absorbanci při 450 nm s referenční vlnovou délkou 620 nm.",
     "Read absorbance at 450 nm with reference wavelength 620 nm."),
    # the reflexive passive of a recipe
    ("Přidá se 100 µl substrátu do každé jamky.", "Add 100 µl substrate to each well."),
    ("Inkubuje se 10 minut při pokojové teplotě.", "Incubate 10 minutes at room temperature."),
])
def test_sentences_read_as_english(czech: str, english: str) -> None:
    assert to_english(czech, "cs") == english


KIT = """\
Souprava ELISA IL-8

5. PŘÍPRAVA ČINIDEL
5.1 Koncentrát promývacího roztoku nařeďte 1:20 destilovanou vodou.

6. PRACOVNÍ POSTUP
Před zahájením vytemperujte všechna činidla na pokojovou teplotu.
1. Napipetujte 100 µl standardů nebo vzorků do každé jamky.
2. Destičku přikryjte fólií a inkubujte 2 hodiny při pokojové teplotě.
3. Jamky promyjte 3× 300 µl promývacího roztoku.
4. Do všech jamek kromě blanku přidejte 100 µl konjugátu a inkubujte 1 hodinu při 37 °C.
5. Promyjte 4krát promývacím roztokem.
6. Přidat 100 µl roztoku substrátu TMB. Inkubovat 15 minut ve tmě.
7. Přidejte po 50 µl stop roztoku (0,5 M H2SO4).
8. Do 30 minut změřte absorbanci při 450 nm.

7. VYHODNOCENÍ
Vzorky s koncentrací nad 500 pg/ml nařeďte a stanovení opakujte.
"""


def test_a_czech_kit_reads_as_its_steps() -> None:
    protocol = parse_protocol(KIT)
    ops = to_bench(protocol)["instrument"]
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                      "wash", "dispense", "incubate", "dispense", "read"]
    assert ops[0]["volume_ul"] == 100 and "sample" in ops[0]["reagent"]
    assert ops[1]["duration_s"] == 7200 and 18 <= ops[1]["temperature_c"] <= 25
    assert ops[2]["repeats"] == 3 and ops[2]["volume_ul"] == 300
    assert "conjugate" in ops[3]["reagent"]
    assert ops[4]["duration_s"] == 3600 and ops[4]["temperature_c"] == 37
    assert ops[5]["repeats"] == 4
    assert "substrate" in ops[6]["reagent"] and ops[7]["duration_s"] == 900
    assert ops[8]["volume_ul"] == 50 and "stop" in ops[8]["reagent"]
    assert ops[9]["wavelength_nm"] == 450
    # the buffer's dilution is bench work; the evaluation section holds no step
    assert [m.span.line for m in protocol.manual][:1] == [4]
    assert "reagent preparation" in {m.section for m in protocol.manual}


WORKSHEET = """\
Stanovení fluorescence

Postup
1. Do každé jamky přidejte 50 µl vzorku.
2. Inkubujte destičku po dobu 1 hodiny při 37 °C.
3. Destičku promyjte 5× promývacím pufrem.
4. Do jamek napipetujte po 100 µl konjugátu.
5. Jamky promyjte třikrát 250 µl promývacího roztoku.
6. Naneste 100 µl substrátu do každé jamky a inkubujte 20 minut ve tmě na třepačce.
7. Fluorescenci změřte při 485/535 nm.
"""


def test_fronted_places_and_objects_are_read() -> None:
    ops = _ops(WORKSHEET)
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "wash",
                                      "dispense", "incubate", "read"]
    assert ops[0]["volume_ul"] == 50 and ops[1]["duration_s"] == 3600
    assert ops[2]["repeats"] == 5
    assert ops[3]["volume_ul"] == 100 and "conjugate" in ops[3]["reagent"]
    assert ops[4]["repeats"] == 3 and ops[4]["volume_ul"] == 250
    assert ops[7]["excitation_nm"] == 485 and ops[7]["emission_nm"] == 535


@pytest.mark.parametrize("text", [
    "1. Přidejte 50 µl vzorku do každé jamky.\n2. Do všech jamek kromě blanku napipetujte "
    "100 µl konjugátu.\n3. Inkubujte 30 minut při pokojové teplotě.\n",
    "1. Přidejte 50 µl vzorku do každé jamky.\n2. Do všech jamek včetně blanku přidejte "
    "100 µl konjugátu.\n3. Inkubujte 30 minut při pokojové teplotě.\n",
    "1. Přidejte 50 µl vzorku do každé jamky.\n2. Do všech jamek kromě A1 a B1 nadávkujte "
    "100 µl konjugátu.\n3. Inkubujte 30 minut při pokojové teplotě.\n",
])
def test_the_wells_said_first_and_narrowed_are_read(text: str) -> None:
    ops = _ops(text)
    assert [s["op"] for s in ops] == ["dispense", "dispense", "incubate"]
    assert ops[1]["volume_ul"] == 100 and "conjugate" in ops[1]["reagent"]


@pytest.mark.parametrize("heading, kind", [
    ("Vyhodnocení", "none"),
    ("Výpočet a interpretace výsledků", "none"),
    ("Poznámky a upozornění", "none"),
    ("Příprava činidel", "manual"),
    ("PŘÍPRAVA VZORKŮ", "manual"),
    ("Příprava pracovních roztoků", "manual"),
])
def test_czech_headings_say_what_their_section_holds(heading: str, kind: str) -> None:
    assert section_kind(heading) == kind


@pytest.mark.parametrize("heading", ["PRACOVNÍ POSTUP", "PROVEDENÍ TESTU", "POSTUP STANOVENÍ"])
def test_a_numbered_heading_in_capitals_heads_the_steps_below_it(heading: str) -> None:
    """A numbered line in capitals of any alphabet is a heading ("8. PRACOVNÍ POSTUP"), so
    that the preparation above it ends there and its steps are plate work."""
    text = (f"1. PŘÍPRAVA ČINIDEL\n1.1 Promývací roztok nařeďte 1:20 destilovanou vodou.\n\n"
            f"2. {heading}\nVšechna činidla vytemperujte na pokojovou teplotu.\n"
            "1. Přidejte 50 µl vzorku do každé jamky.\n"
            "2. Inkubujte 30 minut při pokojové teplotě.\n")
    assert [s["op"] for s in _ops(text)] == ["dispense", "incubate"]
