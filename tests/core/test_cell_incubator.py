"""A CO2 / cell-culture incubation runs in the lab's incubator at a pause, never on the deck."""

from __future__ import annotations

import pytest

from plateflow.compile import compile_protocol
from plateflow.model.commands import Pause, TempPlateOn, Wait
from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.atmosphere import incubator_named
from plateflow.simulate import simulate

HEAD = "Viability test\n1. Add 100 uL of fresh medium to each well.\n"
TAIL = "3. Add 20 uL of dye reagent to each well.\n4. Read absorbance at 570 nm.\n"


def _layout() -> PlateLayout:
    return PlateLayout(wells=[WellAssignment(well=f"{r}{c}", role=WellRole.SAMPLE, sample="s")
                              for r in "BC" for c in range(2, 6)])


@pytest.mark.parametrize(("sentence", "hours"), [
    ("2. Incubate the plate at 37 °C under 5% CO2 for 24 hours.", 24),
    ("2. Place the plate in a humidified tissue-culture incubator (37 C) for 48 h.", 48),
    ("2. Leave the cells for 16 h at 37 °C in the CO2 incubator.", 16),
    ("2. Incubate overnight (18 h) at 37°C, 5 % CO₂, humidified atmosphere.", 18),
])
def test_a_cell_culture_incubation_becomes_a_pause_for_the_incubator(bioforge, sentence,
                                                                     hours):
    protocol = parse_protocol(HEAD + sentence + "\n" + TAIL)
    incubation = next(s for s in protocol.instrument if isinstance(s, IncubateStep))
    assert incubation.atmosphere
    sequence = compile_protocol(protocol, _layout(), bioforge)
    step = protocol.instrument.index(incubation)
    own = [c for c in sequence.commands if c.step == step]
    assert [type(c) for c in own] == [Pause]
    assert "incubator" in own[0].message and f"for {hours} h" in own[0].message
    assert not any(isinstance(c, Wait) and c.seconds >= 3600 for c in sequence.commands)
    assert any(a.parameter == "atmosphere" and a.step == step for a in sequence.assumptions)
    assert simulate(sequence, bioforge).ok


@pytest.mark.parametrize("sentence", [
    "2. Incubate for 1 h at 37 °C.",
    "2. Incubate 30 min at 37 °C on the heat block, covered.",
    "2. Incubate 2 h at 37 °C (co-incubation with the detection antibody).",
])
def test_a_plain_warm_incubation_stays_on_the_heating_plate(bioforge, sentence):
    protocol = parse_protocol(HEAD + sentence + "\n" + TAIL)
    incubation = next(s for s in protocol.instrument if isinstance(s, IncubateStep))
    assert incubation.atmosphere is None
    sequence = compile_protocol(protocol, _layout(), bioforge)
    assert any(isinstance(c, TempPlateOn) for c in sequence.commands)
    assert not any(isinstance(c, Pause) and "incubator" in c.message
                   for c in sequence.commands)


@pytest.mark.parametrize(("text", "named"), [
    ("37 °C, 5% CO2, 24 h", "5% CO2"),
    ("in a cell culture incubator", "cell culture incubator"),
    ("Humidified incubator with 5% CO2", "Humidified incubator, 5% CO2"),
    ("cobalt CO2-free buffer", None),
    ("the cocoa incubation", None),
])
def test_the_incubator_words(text, named):
    assert incubator_named(text) == named


@pytest.mark.parametrize(("said", "shown"), [
    ("incubate overnight at 37 °C in 5% CO2", "8 h to 24 h (overnight)"),
    ("incubate for 3-4 h at 37 °C in 5% CO2", "3 h to 4 h"),
    ("incubate for 16-20 h at 37 °C in 5% CO2", "16 h to 20 h"),
])
def test_the_incubator_pause_gives_the_texts_range(said: str, shown: str) -> None:
    """The person keeps an incubator's time, so its pause says the text's range, not the
    range's shortest end (an 8 h pause for "overnight")."""
    from plateflow.compile import compile_protocol
    from plateflow.model.layout import default_layout
    from plateflow.model.platform import load_platform
    from plateflow.parse import parse_protocol

    protocol = parse_protocol(f"Cell assay\nAdd 100 µL of cells to each well and {said}. "
                              "Read at 570 nm.")
    sequence = compile_protocol(protocol, default_layout(), load_platform("bioforge"))
    messages = [c.message for c in sequence.commands if getattr(c, "plate_away", False)]
    assert any(shown in m for m in messages)
