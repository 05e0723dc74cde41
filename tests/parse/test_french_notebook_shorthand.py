"""A French bench notebook's shorthand ("50 ul/pt ds tous les pts", "incub. 15 min TA",
"lire DO 405 nm, réf 620"), read through lexicon/languages_fr_notebook.yaml; abbreviations
written with their full stop end no sentence (plateflow/parse/sentences.py); "3 à 6" between
two numbers is a range.  Our own notebook pages."""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, ShakeStep
from plateflow.parse import parse_protocol
from plateflow.parse.sentences import _split_sentences

PNPP_PAGE = """Phosphatase alcaline - cahier p.12
Prép. : pNPP 1 mg/ml ds tp DEA, à l'abri de la lumière

Plaque fd plat :
1) éch. ds col 1 à 4, 20 ul/pt
2) + 180 ul pNPP ds tous les pts
3) incub. 15 min TA
4) lire DO 405 nm, réf 620 nm
"""

BRADFORD_PAGE = """Dosage Bradford (cahier 3)
- 10 ul éch. ou std par pt, en triplicats
- ajouter 200 ul réactif ds chaque pt, agiter 20 s
- incub. 5 min TA
- lire DO 595 nm
"""

LUCIFERASE_PAGE = """Luciférase - plaque blanche
1. 50 ul lysat ds les pts B2 à B7
2. + 50 ul substrat ds tt les pts utilisés
3. incub. 10 min TA, obscurité
4. lire luminescence
"""


def test_an_abbreviation_with_its_full_stop_ends_no_sentence() -> None:
    for text in ("incub. 20 min TA, à l'abri", "centrif. 5 min 1000 g", "éch. 30 ul/pt"):
        assert len(_split_sentences(text)) == 1, text
    assert len(_split_sentences("Add 50 ul. Then read.")) == 2  # a real end still ends


def test_a_notebook_page_reads_its_wells_waits_and_read() -> None:
    steps = parse_protocol(PNPP_PAGE).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, ReadStep]
    assert steps[0].volume_ul == 20 and "sample" in steps[0].reagent
    assert steps[2].duration_s == 900 and steps[2].temperature_c.nominal == 20
    assert steps[3].wavelength_nm == 405 and steps[3].reference_nm == [620]


def test_per_well_shorthand_and_room_temperature() -> None:
    steps = parse_protocol(BRADFORD_PAGE).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, ShakeStep, IncubateStep,
                                        ReadStep]
    assert steps[0].volume_ul == 10 and steps[1].volume_ul == 200
    assert steps[3].duration_s == 300 and steps[3].temperature_c.label == "room temperature"
    assert steps[4].wavelength_nm == 595


def test_a_range_of_wells_written_with_a() -> None:
    steps = parse_protocol(LUCIFERASE_PAGE).instrument
    assert [type(s) for s in steps][:3] == [DispenseStep, DispenseStep, IncubateStep]
    assert steps[0].volume_ul == 50
    assert steps[2].dark and steps[2].duration_s == 600
    assert steps[-1].mode == "luminescence"
