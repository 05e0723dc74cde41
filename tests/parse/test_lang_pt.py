"""Portuguese (Brazil and Portugal) kit procedures through the same grammar (issue 13): the word
table ``lexicon/languages_pt.yaml`` rewrites each sentence into the reader's English - verbs in
the infinitive and the imperative, units, decimal commas, "temperatura ambiente", section words,
step references.  Portuguese must not take Spanish, Italian or French texts, nor they a
Portuguese one.  Our own sentences, three wordings or more per class."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    ReadStep,
    ShakeStep,
    WashStep,
    _Step,
)
from plateflow.parse import parse_protocol
from plateflow.parse.language import text_language, to_english
from plateflow.parse.sections import section_kind

OPENING = "1. Adicione 100 µL de amostra em cada poço e incube por 1 hora.\n2. "


def _steps(sentence: str) -> list[_Step]:
    text = f"Procedimento\n\n{OPENING}{sentence}\n"
    assert text_language(text) == "pt"
    return parse_protocol(text).instrument[2:]  # after the opening's dispense and wait


@pytest.mark.parametrize("text", [
    "1. Pipetar 50 µL de cada amostra nos poços.\n2. Lavar a placa três vezes.\n",
    "Adicione 100 µL do conjugado em todos os poços da microplaca e incube no escuro.",
    "Distribua 20 µL de padrão por cavidade; aguarde 30 minutos e leia a 405 nm.",
    "Agite a placa durante 5 minutos e deixe repousar no escuro.",
    "Retire o conteúdo, descarte a solução e leia a placa a 450 nm com uma referência.",
])
def test_portuguese_is_told(text: str) -> None:
    assert text_language(text) == "pt"


# the same sentence in Spanish and in Portuguese: close words, each keeps its language
@pytest.mark.parametrize("spanish, portuguese", [
    ("1. Lavar los pocillos 3 veces con 300 µL de tampón de lavado.\n2. Añadir 50 µL de la "
     "muestra a cada pocillo e incubar durante 1 hora a temperatura ambiente.\n",
     "1. Lavar os poços 3 vezes com 300 µL de tampão de lavagem.\n2. Adicionar 50 µL da "
     "amostra a cada poço e incubar durante 1 hora à temperatura ambiente.\n"),
    ("Incube la placa y lave los pocillos con el tampón en cada pocillo.",
     "Incube a placa e lave os poços com o tampão em cada poço."),
    ("Lavar dos veces los pocillos con la solución de lavado y no agitar la placa durante la "
     "incubación.",
     "Lavar duas vezes os poços com a solução de lavagem e não agitar a placa durante a "
     "incubação."),
    ("Deje la placa en la oscuridad durante 15 minutos y lea la absorbancia con una longitud "
     "de onda de 450 nm.",
     "Deixe a placa no escuro durante 15 minutos e leia a absorbância com um comprimento de "
     "onda de 450 nm."),
])
def test_spanish_and_portuguese_pairs_keep_their_language(spanish: str, portuguese: str) -> None:
    assert text_language(spanish) == "es"
    assert text_language(portuguese) == "pt"


@pytest.mark.parametrize("text, lang", [
    ("1. Aggiungere 50 µl di campione in ogni pozzetto.\n2. Incubare 1 ora a temperatura "
     "ambiente, poi lavare i pozzetti tre volte.\n", "it"),
    ("Aggiungere 100 µl da ogni provetta nei pozzetti; non agitare. Incubare 30 minuti al buio.",
     "it"),
    ("1. Ajouter 50 µl d'échantillon dans chaque puits.\n2. Incuber 1 heure à température "
     "ambiante, puis laver les puits trois fois.\n", "fr"),
    ("1. Add 50 µl of sample (amostra) to each well.\n2. Incubate 1 hour at room "
     "temperature and wash the plate.\n", "en"),
    ("Do not shake the plate. Add 100 µl of sample and incubate for 1 h; no washing is needed.",
     "en"),
    ("Wash the wells with wash buffer (tampão de lavagem, solução de lavagem) in each well.",
     "en"),
])
def test_portuguese_takes_no_other_text(text: str, lang: str) -> None:
    assert text_language(text) == lang


@pytest.mark.parametrize("sentence, english", [
    ("Adicione 50 µL de conjugado em cada poço.", "add 50 µl of conjugate to each well."),
    ("Incubar por 2 horas à temperatura ambiente.", "incubate for 2 hours at room temperature."),
    ("Leia a absorbância a 450 nm dentro de 10 minutos.",
     "read the absorbance at 450 nm within 10 minutes."),
    ("Leve os reagentes à temperatura ambiente antes do uso.",
     "bring the reagents at room temperature before use."),
    ("Diluir 1:10 em 2,5 mL de tampão.", "dilute 1:10 in 2.5 ml of buffer."),
    ("Cubra a placa e incube-a a 37 °C.", "cover the plate and incubate at 37 °c."),
    ("Transfira 100 µL para a placa de diluição.", "transfer 100 µl to the dilution plate."),
])
def test_sentences_are_rewritten_word_by_word(sentence: str, english: str) -> None:
    assert to_english(sentence, "pt").lower() == english


def test_the_article_a_is_at_only_before_a_number() -> None:
    assert to_english("Agite a placa a 500 rpm.", "pt") == "Shake the plate at 500 rpm."
    assert to_english("A solução a 4 °C.", "pt") == "The solution at 4 °C."


@pytest.mark.parametrize("sentence, volume, reagent", [
    ("Pipete 50 µL de cada padrão nos poços correspondentes, em duplicata.", 50.0, "standard"),
    ("Adicionem 150 µL do anticorpo de detecção a cada poço.", 150.0, "detection antibody"),
    ("Distribua 0,1 mL de conjugado enzimático por poço.", 100.0, "enzyme conjugate"),
    ("Acrescente 25 µL de diluente em todos os poços.", 25.0, "diluent"),
    ("Pare a reação adicionando 50 µL de solução de paragem em cada poço.", 50.0,
     "stop solution"),
])
def test_additions(sentence: str, volume: float, reagent: str) -> None:
    (step,) = _steps(sentence)
    assert isinstance(step, DispenseStep) and step.volume_ul == volume
    assert step.reagent == reagent


@pytest.mark.parametrize("sentence, repeats, volume", [
    ("Lave os poços quatro vezes com 300 µL de solução de lavagem.", 4, 300),
    ("Lavar a placa 3 vezes com 250 µL de tampão de lavagem por poço.", 3, 250),
    ("Descarte o conteúdo dos poços e lave 5 vezes com 350 µL de solução de lavagem diluída.",
     5, 350),
    ("Lavar 4x c/ 300 µL de tampão de lavagem.", 4, 300),
])
def test_washes(sentence: str, repeats: int, volume: float) -> None:
    washes = [s for s in _steps(sentence) if isinstance(s, WashStep)]
    assert len(washes) == 1 and washes[0].repeats == repeats and washes[0].volume_ul == volume


@pytest.mark.parametrize("sentence, seconds, temperature, rpm, dark", [
    ("Incubar por 45 minutos à temperatura ambiente em agitador orbital a 600 rpm.", 2700,
     "rt", 600, False),
    ("Cubra a placa e incube 2 horas a 37 °C.", 7200, 37.0, None, False),
    ("Incube 15 minutos no escuro em temperatura ambiente.", 900, "rt", None, True),
    ("Incubar por 1,5 horas a 4 °C, protegido da luz.", 5400, 4.0, None, True),
    ("Aguarde 10 minutos à T.A., ao abrigo da luz.", 600, "rt", None, True),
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


def test_overnight_and_shaking() -> None:
    (night,) = _steps("Deixe a placa durante a noite a 4 °C.")
    assert isinstance(night, IncubateStep) and night.temperature_c == 4.0
    assert night.duration_s.label == "overnight"
    (shake,) = _steps("Homogeneíze a placa suavemente por 1 minuto.")
    assert isinstance(shake, ShakeStep) and shake.duration_s == 60


@pytest.mark.parametrize("sentence, wavelength, reference, within", [
    ("Leia a absorbância a 450 nm (comprimento de onda de referência 630 nm).", 450, 630, None),
    ("Meça a densidade óptica a 405 nm dentro de 30 minutos.", 405, None, 1800),
    ("Ler a absorbância em 492 nm com referência em 620 nm.", 492, 620, None),
    ("Faça a leitura a 450 nm em até 15 minutos.", 450, None, 900),
])
def test_reads(sentence: str, wavelength: float, reference, within) -> None:
    reads = [s for s in _steps(sentence) if isinstance(s, ReadStep)]
    assert len(reads) == 1 and reads[0].wavelength_nm == wavelength
    assert reads[0].reference_nm == ([reference] if reference else [])
    assert reads[0].within_s == within


@pytest.mark.parametrize("heading, kind", [
    ("Materiais fornecidos", "none"),
    ("Resultados", "none"),
    ("Cálculos", "none"),
    ("Armazenamento e estabilidade", "none"),
    ("Preparo dos reagentes", "manual"),
    ("Preparação das amostras", "manual"),
    ("Procedimento do ensaio", "normal"),
])
def test_section_words(heading: str, kind: str) -> None:
    assert section_kind(heading) == kind


@pytest.mark.parametrize("sentence, wells", [
    ("Adicione 50 µL de diluente nos poços A1-A12.", [f"A{i}" for i in range(1, 13)]),
    ("Pipete 100 µL de tampão na coluna 1.", [f"{r}1" for r in "ABCDEFGH"]),
    ("Adicione 100 µL de amostra ou padrão em triplicata nos poços B2 a G11.",
     [f"{r}{c}" for r in "BCDEFG" for c in range(2, 12)]),
])
def test_explicit_wells(sentence: str, wells: list[str]) -> None:
    (step,) = _steps(sentence)
    assert isinstance(step, DispenseStep) and step.target == wells


@pytest.mark.parametrize("sentence", [
    "Adicione 100 µL de substrato em todos os poços, exceto nos poços do branco.",
    "Pipetar 100 µL de substrato em todos os poços exceto os poços dos brancos.",
    "Distribua 100 µL de substrato em cada poço, com exceção dos poços de branco.",
])
def test_all_wells_but_the_blanks(sentence: str) -> None:
    (step,) = _steps(sentence)
    assert isinstance(step, DispenseStep) and step.target.exclude == ["blanks"]


@pytest.mark.parametrize("sentence, low, high", [
    ("Incubar de 2 a 3 horas à temperatura ambiente.", 7200, 10800),
    ("Incube 30 até 45 minutos a 37 °C.", 1800, 2700),
    ("Incubar 1 a 2 h no escuro.", 3600, 7200),
])
def test_ranges_between_two_numbers(sentence: str, low: float, high: float) -> None:
    (wait,) = _steps(sentence)
    assert isinstance(wait, IncubateStep)
    assert (wait.duration_s.min, wait.duration_s.max) == (low, high)


def test_a_range_word_is_no_range_after_a_word() -> None:
    assert to_english("Conservar a 2 a 8 °C.", "pt") == "Store at 2 to 8 °C."
    assert to_english("Incube a placa.", "pt") == "Incubate the plate."


@pytest.mark.parametrize("reference", [
    "Lavar conforme descrito no item 2.", "Lave como no passo 2.", "Repita a lavagem da etapa 2.",
])
def test_a_wash_by_its_step_number(reference: str) -> None:
    text = ("Protocolo\n1. Pipetar 50 µL de amostra em cada poço e incubar 1 h à T.A.\n"
            "2. Lavar 3 vezes com 300 µL de tampão de lavagem.\n"
            "3. Adicionar 100 µL de conjugado e incubar 30 min.\n"
            f"4. {reference}\n"
            "5. Adicionar 100 µL de TMB; incubar 10 minutos no escuro; ler a 650 nm.\n")
    washes = [s for s in parse_protocol(text).instrument if isinstance(s, WashStep)]
    assert [(w.repeats, w.volume_ul) for w in washes] == [(3, 300), (3, 300)]


@pytest.mark.parametrize("sentence", [
    "Não lave a placa após esta etapa.",
    "Obs.: não agite a placa.",
])
def test_what_not_to_do_is_no_step(sentence: str) -> None:
    assert _steps(sentence) == []


def test_the_two_portuguese_files_say_each_phrase_once() -> None:
    """The table is split over two files joined by the loader; a phrase in both (or twice in
    one: YAML keeps the last) would be read one way and silently not the other."""
    import re
    from importlib import resources

    seen: list[str] = []
    for name in ("languages_pt.yaml", "languages_pt_phrases.yaml"):
        text = resources.files("plateflow.parse").joinpath("lexicon", name).read_text("utf-8")
        seen += [m.group(2) for m in re.finditer(r'(?m)^    ("?)(.+?)\1: ', text)]
    assert len(seen) > 300 and len(seen) == len(set(seen))


@pytest.mark.parametrize("sentence, kind, amount", [
    ("Em seguida, foram adicionados 100 µL de conjugado a cada poço.", DispenseStep, 100.0),
    ("Adicionou-se 50 µL de substrato em cada poço.", DispenseStep, 50.0),
    ("As placas foram incubadas por 1 h a 37 °C.", IncubateStep, 3600.0),
    ("A placa foi incubada durante 30 minutos à temperatura ambiente.", IncubateStep, 1800.0),
    ("As placas foram lavadas três vezes com PBS-T.", WashStep, 3),
    ("Lavou-se a placa 4 vezes com 300 µL de tampão de lavagem.", WashStep, 4),
])
def test_a_methods_section_in_the_past(sentence: str, kind: type, amount: float) -> None:
    (step,) = _steps(sentence)
    assert isinstance(step, kind)
    got = {DispenseStep: "volume_ul", IncubateStep: "duration_s", WashStep: "repeats"}[kind]
    assert getattr(step, got) == amount


@pytest.mark.parametrize("sentence, kinds", [
    ("Adiciona 100 µL de substrato a cada poço e incuba 15 minutos no escuro.",
     [DispenseStep, IncubateStep]),
    ("Lava a placa 3 vezes e lê a absorbância a 405 nm.", [WashStep, ReadStep]),
    ("Com uma pipeta multicanal, adicione 100 µL de conjugado em cada poço.", [DispenseStep]),
])
def test_the_familiar_imperative_and_tools(sentence: str, kinds: list[type]) -> None:
    assert [type(s) for s in _steps(sentence)] == kinds


@pytest.mark.parametrize("sentence, seconds", [
    ("Incubar por 1h30min a 37 °C.", 5400),
    ("Incube 1h30 à temperatura ambiente.", 5400),
    ("Incubar 2 h 15 no escuro.", 8100),
    ("Incubar por 1 h a 37 °C.", 3600),
])
def test_hours_and_minutes_run_together(sentence: str, seconds: float) -> None:
    (wait,) = _steps(sentence)
    assert isinstance(wait, IncubateStep) and wait.duration_s == seconds


def test_hours_and_minutes_leave_names_alone() -> None:
    assert to_english("IL-6 h12", "pt") == "IL-6 h12"


@pytest.mark.parametrize("sentence, kinds", [
    ("Bloquear a placa com 200 µL de BSA 1 % por 2 horas.", [DispenseStep, IncubateStep]),
    ("Sensibilize a placa com 100 µL de antígeno em tampão carbonato e incube durante a noite.",
     [DispenseStep, IncubateStep]),
    ("Adicionar 0,5 mL de solução de lavagem por poço e deixar de molho por 30 segundos.",
     [DispenseStep, IncubateStep]),
])
def test_coating_blocking_and_soaking(sentence: str, kinds: list[type]) -> None:
    steps = _steps(sentence)
    assert [type(s) for s in steps] == kinds
    assert steps[0].reagent in {"BSA 1 %", "antigen", "wash solution"}


def test_a_fluorescence_read_keeps_its_wavelengths() -> None:
    (read,) = _steps("Leia a fluorescência (excitação 485 nm, emissão 535 nm).")
    assert isinstance(read, ReadStep) and read.mode == "fluorescence"
    assert (read.excitation_nm, read.emission_nm) == (485, 535)


@pytest.mark.parametrize("sentence", [
    "Pipete 100 µL de amostra em um tubo e adicione 900 µL de diluente.",
    "Em tubos de ensaio, prepare diluições seriadas do padrão (1:2) em 500 µL de diluente.",
    "Agite os tubos em vórtex por 10 segundos.",
])
def test_tube_work_is_no_plate_step(sentence: str) -> None:
    assert _steps(sentence) == []
