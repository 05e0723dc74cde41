"""Three Portuguese procedures of our own, in three styles (a kit insert in European
Portuguese, a Brazilian university practical, a terse lab notebook), and the plate steps each
must give: the same grammar as English through ``lexicon/languages_pt.yaml`` (issue 13)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import IncubateStep
from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.language import text_language

KIT_INSERT = """\
ENSAIO IMUNOENZIMÁTICO PARA A DETERMINAÇÃO DE FERRITINA

Princípio do teste
O antigénio da amostra liga-se ao anticorpo fixado na superfície dos poços.

Materiais fornecidos
- Microplaca com 12 tiras de 8 poços
- Calibradores 0; 12,5; 50; 200 ng/mL

Preparação dos reagentes
Diluir a solução de lavagem concentrada 1:25 com água destilada. Conservar a 2-8 °C.

Procedimento
1. Levar todos os reagentes à temperatura ambiente (18-25 °C) antes de usar.
2. Pipetar 25 µL de cada calibrador, controlo e amostra nos poços respetivos.
3. Adicionar 100 µL de conjugado enzimático a cada poço.
4. Agitar suavemente a placa durante 10 segundos e incubar 60 minutos à temperatura ambiente.
5. Aspirar o conteúdo dos poços e lavar 3 vezes com 350 µL de solução de lavagem diluída.
Obs. Após a última lavagem, bater a placa invertida sobre papel absorvente.
6. Adicionar 100 µL de solução de substrato a todos os poços e incubar 15 minutos ao abrigo
da luz.
7. Adicionar 50 µL de solução de paragem a cada poço, pela mesma ordem.
8. Ler a absorvância a 450 nm, com filtro de referência de 620 nm, no prazo de 20 minutos.

Cálculos
Construir a curva de calibração com os valores médios dos calibradores.
"""

PRACTICAL = """\
Aula prática 3 – ELISA indireto para detecção de anticorpos

Materiais
- Microplaca de 96 poços sensibilizada com antígeno
- Pipetas multicanal e ponteiras

Preparo dos reagentes
Dilua o tampão de lavagem concentrado 1:20 em água destilada.

Procedimento
1. Retire a placa da geladeira e deixe-a 15 minutos em temperatura ambiente.
2. Pipete 100 µL das amostras diluídas nos poços indicados no esquema, em duplicata.
3. Cubra a placa e incube a 37 °C por 45 minutos.
4. Descarte o líquido e lave os poços 3 vezes com 200 µL de tampão de lavagem.
5. Adicione 100 µL do conjugado anti-IgG em todos os poços e incube por 30 minutos a 37 °C.
6. Repita a lavagem do passo 4.
7. Adicione 100 µL de substrato TMB e deixe a placa 10 minutos no escuro.
8. Pare a reação com 50 µL de ácido sulfúrico 1 M por poço.
9. Faça a leitura no leitor de microplacas a 450 nm.

Resultados
Calcule a média das duplicatas e construa o gráfico.
"""

NOTEBOOK = """\
Caderno de laboratório - 12/03
Ensaio de IL-8 em sobrenadante de cultura, placa 2

- adicionar 50 µL de diluente em todos os poços
- pipetar 50 µL de padrão ou amostra (duplicata)
- incubar 2 h à T.A. sob agitação a 500 rpm
- lavar 4x c/ 300 µL de tampão de lavagem
- adicionar 100 µL de anticorpo de detecção
- incubar 1 h à T.A., protegido da luz
- lavar 4x como acima
- adicionar 100 µL de substrato, aguardar 20 min no escuro
- adicionar 100 µL de solução de paragem
- ler a 450 nm (ref. 570 nm) em até 30 min
"""

CASES = {
    "kit insert": (KIT_INSERT, [
        ("dispense", 25.0, "calibrator, control and sample"),
        ("dispense", 100.0, "enzyme conjugate"), ("shake", 10.0, None),
        ("incubate", 3600.0, None), ("wash", 350.0, "diluted wash solution"),
        ("dispense", 100.0, "substrate solution"), ("incubate", 900.0, None),
        ("dispense", 50.0, "stop solution"), ("read", None, None)]),
    "university practical": (PRACTICAL, [
        ("dispense", 100.0, "diluted samples"), ("incubate", 2700.0, None),
        ("wash", 200.0, "wash buffer"), ("dispense", 100.0, "conjugate anti-IgG"),
        ("incubate", 1800.0, None), ("wash", 200.0, "wash buffer"),
        ("dispense", 100.0, "substrate TMB"), ("incubate", 600.0, None),
        ("dispense", 50.0, "sulfuric acid 1 M (stop solution)"), ("read", None, None)]),
    "lab notebook": (NOTEBOOK, [
        ("dispense", 50.0, "diluent"), ("dispense", 50.0, None), ("incubate", 7200.0, None),
        ("wash", 300.0, "wash buffer"), ("dispense", 100.0, "detection antibody"),
        ("incubate", 3600.0, None), ("wash", 300.0, "wash buffer"),
        ("dispense", 100.0, "substrate"), ("incubate", 1200.0, None),
        ("dispense", 100.0, "stop solution"), ("read", None, None)]),
}


@pytest.mark.parametrize("name", list(CASES))
def test_each_procedure_gives_its_plate_steps(name: str) -> None:
    text, expected = CASES[name]
    assert text_language(text) == "pt"
    steps = to_bench(parse_protocol(text))["instrument"]
    got = [(s["op"], s.get("volume_ul", s.get("duration_s")), s.get("reagent")) for s in steps]
    assert [(op, amount) for op, amount, _ in got] == [(op, a) for op, a, _ in expected]
    for (_, _, reagent), (_, _, want) in zip(got, expected, strict=True):
        if want is not None:
            assert reagent == want
    reads = [s for s in steps if s["op"] == "read"]
    assert reads[0]["wavelength_nm"] == 450


def test_the_kit_insert_details() -> None:
    protocol = parse_protocol(KIT_INSERT)
    steps = to_bench(protocol)["instrument"]
    assert [s["repeats"] for s in steps if s["op"] == "wash"] == [3]
    assert steps[-1]["reference_nm"] == 620
    waits = [s for s in protocol.instrument if isinstance(s, IncubateStep)]
    assert [bool(w.dark) for w in waits] == [False, True]  # "ao abrigo da luz"
    for step in protocol.instrument:  # spans point at the source as written
        assert step.span.text in KIT_INSERT


def test_the_practical_repeats_its_wash_by_step_number() -> None:
    steps = to_bench(parse_protocol(PRACTICAL))["instrument"]
    washes = [s for s in steps if s["op"] == "wash"]
    assert [(w["repeats"], w["volume_ul"]) for w in washes] == [(3, 200.0), (3, 200.0)]
    assert [s.get("temperature_c") for s in steps if s["op"] == "incubate"] == [37.0, 37.0, None]


def test_the_notebook_keeps_shaking_darkness_and_the_read_limit() -> None:
    protocol = parse_protocol(NOTEBOOK)
    waits = [s for s in protocol.instrument if isinstance(s, IncubateStep)]
    assert waits[0].shake_rpm == 500
    assert [bool(w.dark) for w in waits] == [False, True, True]
    steps = to_bench(protocol)["instrument"]
    assert [s["repeats"] for s in steps if s["op"] == "wash"] == [4, 4]
    assert steps[-1]["reference_nm"] == 570
    assert protocol.instrument[-1].within_s == 1800
    assert "standard" in steps[1]["reagent"] and "sample" in steps[1]["reagent"]


CARD = """\
PROTOCOLO DE ELISA SANDUÍCHE

Passo 1: Adicionar 100 µL de padrão ou amostra por poço. Incubar 2 horas à temperatura
ambiente.
Passo 2: Aspirar e lavar 4 vezes com 400 µL de tampão de lavagem.
Passo 3: Adicionar 100 µL de anticorpo biotinilado. Incubar 1 hora à temperatura ambiente.
Passo 4: Repetir a lavagem do passo 2.
Passo 5: Adicionar 100 µL de estreptavidina-HRP e incubar 20 minutos ao abrigo da luz.
Passo 6: Repetir a lavagem do passo 2.
Passo 7: Adicionar 100 µL de TMB. Incubar 20 min no escuro.
Passo 8: Adicionar 50 µL de solução de parada e ler imediatamente a 450 nm.
"""


def test_a_card_of_labelled_steps_with_a_wrapped_line() -> None:
    """'Passo N:' labels, a time wrapped onto the next line ('à temperatura / ambiente'), two
    washes repeated by their step's number."""
    steps = to_bench(parse_protocol(CARD))["instrument"]
    assert [s["op"] for s in steps] == [
        "dispense", "incubate", "wash", "dispense", "incubate", "wash", "dispense", "incubate",
        "wash", "dispense", "incubate", "dispense", "read"]
    assert steps[1]["temperature_c"] == 20 and steps[1]["duration_s"] == 7200
    assert [(s["repeats"], s["volume_ul"]) for s in steps if s["op"] == "wash"] == [(4, 400.0)] * 3
    assert steps[3]["reagent"] == "biotinylated antibody"
    assert steps[6]["reagent"] == "streptavidin-HRP"
