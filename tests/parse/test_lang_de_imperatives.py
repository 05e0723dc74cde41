"""German instructions in all three imperatives (issue 13): the polite "Geben Sie ...",
"Füllen Sie ...", the familiar "Gib ...", "Inkubiere ...", "Lies ... ab" and the plural
"Gebt ..." are the same verbs as the infinitive; a prohibition ("Nicht schütteln!", "Die
Platte nicht schütteln.", "Nicht länger als 1 h warten!") is no step; the pipette named
between the verb and its quantity ("mit der Mehrkanalpipette") is no part of the liquid."""

from __future__ import annotations

import pytest

from plateflow.model.quantities import resolve
from plateflow.parse import parse_protocol
from plateflow.parse.language import to_english


def _steps(*lines: str) -> list[tuple]:
    body = "\n".join(f"{n}. {line}" for n, line in enumerate(lines, start=1))
    out = []
    for step in parse_protocol(f"Protokoll\n\n{body}\n").instrument:
        if step.op == "dispense":
            out.append(("dispense", step.reagent.lower(), step.volume_ul))
        elif step.op == "incubate":
            out.append(("incubate", resolve(step.duration_s), resolve(step.temperature_c)))
        elif step.op == "wash":
            out.append(("wash", step.repeats, step.volume_ul))
        elif step.op == "read":
            out.append(("read", step.wavelength_nm))
        else:
            out.append((step.op, resolve(getattr(step, "duration_s", None))))
    return out


_FIRST = "Geben Sie 50 µl Probe in jede Vertiefung."
_LAST = "Messen Sie die Extinktion bei 450 nm."


@pytest.mark.parametrize("line, step", [
    ("Gib 100 µl Stopplösung in jede Vertiefung.", ("dispense", "stop solution", 100.0)),
    ("Gebt 100 µl Konjugat in alle Vertiefungen.", ("dispense", "conjugate", 100.0)),
    ("Füge 75 µl Substrat hinzu.", ("dispense", "substrate", 75.0)),
    ("Inkubiere die Platte 1 h bei 37 °C.", ("incubate", 3600, 37.0)),
    ("Wasche die Platte dreimal mit 300 µl Waschpuffer.", ("wash", 3, 300.0)),
    ("Schüttle die Platte 20 s.", ("shake", 20)),
])
def test_the_familiar_imperative_is_the_verb(line, step):
    assert _steps(_FIRST, line, _LAST)[1] == step


@pytest.mark.parametrize("line, wavelength", [
    ("Lies die Platte bei 492 nm ab.", 492.0), ("Miss die Extinktion bei 620 nm.", 620.0),
    ("Lesen Sie die Platte bei 405 nm ab.", 405.0)])
def test_a_read_in_any_imperative(line, wavelength):
    assert _steps(_FIRST, line)[-1] == ("read", wavelength)


@pytest.mark.parametrize("sentence, english", [
    ("Füllen Sie jede Vertiefung mit 300 µl Waschpuffer.",
     "Fill each well with 300 µl wash buffer."),
    ("Schütteln Sie die Platte kurz.", "Shake the plate briefly."),
    ("Decken Sie die Platte ab.", "Cover the plate ."),
])
def test_the_polite_imperative_drops_its_sie(sentence, english):
    assert to_english(sentence, "de") == english


@pytest.mark.parametrize("line", ["Nicht schütteln!", "Die Platte nicht schütteln.",
                                  "Nicht länger als 1 h warten!"])
def test_a_prohibition_is_no_step(line):
    assert _steps(_FIRST, "Inkubieren Sie die Platte 10 min bei Raumtemperatur.", line,
                  _LAST) == [("dispense", "sample", 50.0), ("incubate", 600, 20.0),
                             ("read", 450.0)]


@pytest.mark.parametrize("line", [
    "Geben Sie mit der Mehrkanalpipette 150 µl verdünnten Farbstoff in jede Vertiefung.",
    "Pipettiere mit einer Mehrkanalpipette 150 µl verdünnte Farbstofflösung in alle "
    "Vertiefungen.",
    "Mit der Mehrkanalpipette 150 µl verdünnten Farbstoff in jede Vertiefung geben.",
])
def test_the_pipette_is_no_part_of_the_liquid(line):
    step = _steps(_FIRST, line, _LAST)[1]
    assert step[0] == "dispense" and step[2] == 150.0
    assert step[1].startswith("diluted dye")


@pytest.mark.parametrize("text", [
    "Add using a multichannel pipette 120 µL diluted dye to each well.",
    "Dispense with the P300 multichannel, 120 µL diluted dye into all wells.",
    "Add with an 8-channel pipette 120 µL diluted dye to the wells.",
])
def test_an_english_tool_between_verb_and_quantity(text):
    steps = parse_protocol(f"Protocol\n\n1. {text}\n2. Read at 595 nm.\n").instrument
    assert steps[0].reagent == "diluted dye" and steps[0].volume_ul == 120.0


@pytest.mark.parametrize("line, seconds, temperature", [
    ("Lass die Platte 1 h bei 37 °C stehen.", 3600, 37.0),
    ("Die Platte 1 h bei 37 °C stehen lassen.", 3600, 37.0),
    ("Lassen Sie die Platte 10 min bei Raumtemperatur stehen.", 600, 20.0),
])
def test_letting_the_plate_stand_is_a_wait(line, seconds, temperature):
    assert _steps(_FIRST, line, _LAST)[1] == ("incubate", seconds, temperature)


@pytest.mark.parametrize("line", ["Bestimme die Extinktion bei 450 nm.",
                                  "Bestimmen Sie die Extinktion bei 450 nm.",
                                  "Die Extinktion bei 450 nm bestimmen."])
def test_determining_the_absorbance_is_a_read(line):
    assert _steps(_FIRST, line)[-1] == ("read", 450.0)
