"""Italian kit procedures through the same grammar (issue 13, blind set 17): the word table
``lexicon/languages_it.yaml`` rewrites each sentence into the reader's English - verbs,
units, decimal commas, "temperatura ambiente", section words, step references.  Italian
must not take Spanish or Portuguese texts.  Our own sentences, three wordings per class."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep, _Step
from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.language import text_language, to_english
from plateflow.parse.sections import section_kind

OPENING = "1. Aggiungere 100 µl di campione in ogni pozzetto e incubare per 1 ora.\n2. "


def _steps(sentence: str) -> list[_Step]:
    text = f"Procedura\n\n{OPENING}{sentence}\n"
    assert text_language(text) == "it"
    return parse_protocol(text).instrument[2:]  # after the opening's dispense and wait


@pytest.mark.parametrize("text", [
    "1. Pipettare 50 µl di ciascun campione nei pozzetti.\n2. Lavare la piastra tre volte.\n",
    "Dispensare 100 µl del coniugato in tutti i pozzetti della micropiastra e incubare al buio.",
    "Aggiungete 20 µl di standard a ogni pozzetto; incubate 30 minuti e leggete a 405 nm.",
])
def test_italian_is_told(text: str) -> None:
    assert text_language(text) == "it"


@pytest.mark.parametrize("text, lang", [
    ("1. Lavar los pocillos 3 veces con 300 µl de tampón de lavado.\n2. Añadir 50 µl de la "
     "muestra a cada pocillo e incubar durante 1 hora a temperatura ambiente.\n", "es"),
    ("1. Ajouter 50 µl d'échantillon dans chaque puits.\n2. Incuber 1 heure à température "
     "ambiante, puis laver les puits trois fois.\n", "fr"),
    ("1. Add 50 µl of sample (campione) to each well.\n2. Incubate 1 hour at room "
     "temperature and wash the plate.\n", "en"),
])
def test_italian_takes_no_other_text(text: str, lang: str) -> None:
    assert text_language(text) == lang


def test_a_portuguese_text_is_portuguese_not_italian() -> None:
    text = ("1. Lavar os poços 3 vezes com 300 µL de tampão de lavagem.\n2. Pipetar 50 µL de "
            "padrão ou amostra em cada poço.\n3. Incubar por 1 hora à temperatura ambiente, "
            "depois lavar 5 vezes.\n4. Adicionar 100 µL de solução de substrato em cada poço "
            "e incubar no escuro.\n")
    assert text_language(text) == "pt"


@pytest.mark.parametrize("sentence, english", [
    ("Aggiungere 50 µl di coniugato in ogni pozzetto.", "add 50 µl of conjugate to each well."),
    ("Incubare per 2 ore a temperatura ambiente.", "incubate for 2 hours at room temperature."),
    ("Leggere l'assorbanza a 450 nm entro 10 minuti.",
     "read the absorbance at 450 nm within 10 minutes."),
    ("Portare i reattivi a temperatura ambiente prima dell'uso.",
     "bring the reagents at room temperature before use."),
    ("Diluire 1:10 in 2,5 ml di tampone.", "dilute 1:10 in 2.5 ml of buffer."),
])
def test_sentences_are_rewritten_word_by_word(sentence: str, english: str) -> None:
    assert to_english(sentence, "it").lower() == english


@pytest.mark.parametrize("sentence, volume", [
    ("Dispensare 100 µl di soluzione substrato in ogni pozzetto.", 100.0),
    ("Pipettare 25 µl di ciascun calibratore nei pozzetti appropriati, in doppio.", 25.0),
    ("Aggiungete 150 µl dell'anticorpo di rilevazione a ciascun pozzetto.", 150.0),
    ("Distribuire 0,05 ml di coniugato enzimatico per pozzetto.", 50.0),
])
def test_additions(sentence: str, volume: float) -> None:
    (step,) = _steps(sentence)
    assert isinstance(step, DispenseStep) and step.volume_ul == volume


@pytest.mark.parametrize("sentence, repeats, volume", [
    ("Lavare i pozzetti quattro volte con 300 µl di soluzione di lavaggio.", 4, 300),
    ("Lavare la piastra 3 volte con 250 µl di tampone di lavaggio per pozzetto.", 3, 250),
    ("Eliminare il contenuto dei pozzetti e lavare 5 volte con 350 µl di soluzione di "
     "lavaggio diluita.", 5, 350),
])
def test_washes(sentence: str, repeats: int, volume: float) -> None:
    washes = [s for s in _steps(sentence) if isinstance(s, WashStep)]
    assert len(washes) == 1 and washes[0].repeats == repeats and washes[0].volume_ul == volume


@pytest.mark.parametrize("sentence, seconds, temperature, rpm, dark", [
    ("Incubare per 45 minuti a temperatura ambiente su agitatore orbitale a 600 rpm.", 2700,
     "rt", 600, False),
    ("Coprire la piastra e incubare 2 ore a 37 °C.", 7200, 37.0, None, False),
    ("Incubare 15 minuti al buio a temperatura ambiente.", 900, "rt", None, True),
    ("Incubare per 1,5 ore a 4 °C, protetto dalla luce.", 5400, 4.0, None, True),
])
def test_waits(sentence: str, seconds: float, temperature, rpm, dark: bool) -> None:
    waits = [s for s in _steps(sentence) if isinstance(s, IncubateStep)]
    assert len(waits) == 1
    wait = waits[0]
    assert getattr(wait.duration_s, "nominal", wait.duration_s) == seconds
    temp = getattr(wait.temperature_c, "nominal", wait.temperature_c)
    assert (18 <= temp <= 25) if temperature == "rt" else temp == temperature
    assert (wait.shake_rpm == rpm) if rpm else not wait.shake_rpm
    assert bool(wait.dark) is dark


@pytest.mark.parametrize("sentence, wavelength, reference", [
    ("Leggere l'assorbanza a 450 nm (lunghezza d'onda di riferimento 630 nm).", 450, 630),
    ("Misurare la densità ottica a 405 nm entro 30 minuti.", 405, None),
    ("Leggete l'assorbanza a 492 nm con riferimento a 620 nm.", 492, 620),
])
def test_reads(sentence: str, wavelength: float, reference) -> None:
    reads = [s for s in _steps(sentence) if isinstance(s, ReadStep)]
    assert len(reads) == 1 and reads[0].wavelength_nm == wavelength
    assert reads[0].reference_nm == ([reference] if reference else [])


@pytest.mark.parametrize("heading, kind", [
    ("Materiale fornito", "none"),
    ("Risultati", "none"),
    ("Preparazione dei reattivi", "manual"),
    ("Procedura del test", "normal"),
])
def test_section_words(heading: str, kind: str) -> None:
    assert section_kind(heading) == kind


KIT = """\
TEST ELISA PER LA FERRITINA

Materiali forniti
- Micropiastra con 12 strip da 8 pozzetti
- Standard 0; 12,5; 50; 200 ng/ml

Preparazione dei reattivi
Diluire la soluzione di lavaggio concentrata 1:25 con acqua distillata.

Procedura
1. Pipettare 20 µl di ciascuno standard e dei campioni nei pozzetti corrispondenti.
2. Aggiungere 100 µl di coniugato in ogni pozzetto.
3. Incubare per 30 minuti a temperatura ambiente.
4. Lavare i pozzetti tre volte con 300 µl di soluzione di lavaggio.
5. Lavare come al punto 4.
6. Dispensare 100 µl di substrato TMB in ogni pozzetto e incubare 10 minuti al buio.
7. Aggiungere 100 µl di soluzione bloccante e leggere l'assorbanza a 450 nm.

Risultati
Calcolare la media delle letture di ciascuno standard.
"""


SECOND_WORDING = """\
Procedimento
1. Aggiungere in ogni pozzetto 100 µl di tampone di diluizione.
2. Pipettare 50 µl di Standard, Controlli e Campioni nei rispettivi pozzetti.
3. Coprire con pellicola adesiva e incubare per tutta la notte a 4°C.
4. Eseguire 5 lavaggi con 300 µl di tampone di lavaggio per pozzetto.
5. Dispensare 100 µl/pozzetto di substrato TMB e lasciare incubare per 20 minuti al buio.
6. Agitare delicatamente la piastra per 10 secondi.
7. Leggere la densità ottica (DO) a 450 nm entro 30 minuti dall'aggiunta della soluzione.
"""


def test_a_second_wording() -> None:
    ops = to_bench(parse_protocol(SECOND_WORDING))["instrument"]
    assert [s["op"] for s in ops] == ["dispense", "dispense", "incubate", "wash", "dispense",
                                      "incubate", "shake", "read"]
    assert ops[0]["reagent"] == "dilution buffer" and ops[0]["volume_ul"] == 100.0
    assert ops[2]["temperature_c"] == 4.0 and ops[2]["duration_s"] >= 8 * 3600
    assert ops[3]["repeats"] == 5 and ops[3]["volume_ul"] == 300.0
    assert ops[5]["duration_s"] == 1200.0 and ops[6]["duration_s"] == 10.0


def test_an_italian_kit_procedure() -> None:
    ops = to_bench(parse_protocol(KIT))["instrument"]
    # "Lavare come al punto 4": the wash of step 4 again, one wash of 3 + 3 rounds
    assert [s["op"] for s in ops] == ["dispense", "dispense", "incubate", "wash", "dispense",
                                      "incubate", "dispense", "read"]
    assert ops[1]["reagent"] == "conjugate"
    assert ops[3]["repeats"] == 6 and ops[3]["volume_ul"] == 300.0
    assert ops[5]["duration_s"] == 600.0
    assert "stop" in ops[6]["reagent"] and ops[7]["wavelength_nm"] == 450.0


THIRD_WORDING = """\
Protocollo
1. Aggiungere 100 µl di campione a tutti i pozzetti.
2. Incubare a T.A. per 45 minuti su agitatore per micropiastre.
3. Dopo l'incubazione lavare la piastra 3 volte con 350 µl/pozzetto di soluzione di lavaggio.
4. Aggiungere 100 µl di TMB e incubare 15 min a TA al buio.
5. Leggere l'assorbanza a 450 nm con filtro di riferimento a 620 nm.
"""


def test_a_third_wording() -> None:
    ops = to_bench(parse_protocol(THIRD_WORDING))["instrument"]
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                      "read"]
    assert 18 <= ops[1]["temperature_c"] <= 25 and ops[1]["duration_s"] == 2700.0
    assert ops[2]["repeats"] == 3 and ops[2]["volume_ul"] == 350.0
    assert ops[5]["reference_nm"] == 620.0


KIT_WITH_NOTES = """\
ELISA IgG anti-virus - istruzioni per l'uso

Avvertenze
Non utilizzare reattivi scaduti.

Esecuzione del test
1. Portare i campioni a temperatura ambiente.
2. Diluire i sieri 1:101 in tampone di diluizione (10 µl di siero + 1 ml di tampone).
3. Dispensare 100 µl dei sieri diluiti e dei controlli nei pozzetti secondo lo schema di carico.
4. Coprire la micropiastra e incubare 60 minuti a 37°C.
5. Aspirare il liquido e lavare ciascun pozzetto 5 volte con 0,3 ml di soluzione di lavaggio.
Nota: dopo l'ultimo lavaggio eliminare i residui di liquido battendo la piastra su carta assorbente.
6. Aggiungere 100 µl di coniugato in tutti i pozzetti, eccetto il bianco.
7. Incubare 30 minuti a 37°C.
8. Ripetere il lavaggio come al punto 5.
9. Pipettare 100 µl di substrato in ciascun pozzetto e incubare per 15 minuti al buio a
   temperatura ambiente.
10. Arrestare la reazione aggiungendo 100 µl di soluzione di arresto.
11. Leggere entro 30 minuti a 450/620 nm.
"""


def test_a_kit_with_a_note_a_repeated_wash_and_an_exception() -> None:
    protocol = parse_protocol(KIT_WITH_NOTES)
    ops = to_bench(protocol)["instrument"]
    assert [s["op"] for s in ops] == ["dispense", "incubate", "wash", "dispense", "incubate",
                                      "wash", "dispense", "incubate", "dispense", "read"]
    assert ops[0]["reagent"] == "diluted sera and controls"
    assert ops[2]["repeats"] == 5 and ops[2]["volume_ul"] == 300.0  # "0,3 ml"
    assert ops[5] == ops[2]  # "Ripetere il lavaggio come al punto 5"
    assert ops[9]["wavelength_nm"] == 450.0 and ops[9]["reference_nm"] == 620.0
    conjugate = protocol.instrument[3]
    assert conjugate.target.exclude == ["blanks"]  # "eccetto il bianco"
