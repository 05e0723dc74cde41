"""ELISA binding layers (checks assay.layer_order, assay.substrate_enzyme, assay.read_light):
a run that passes every volume and time check but would give a blank plate is not VERIFIED."""

from __future__ import annotations

import pytest
from verify_cases import GOOD, run

from plateflow.assays import recognise
from plateflow.model.outcome import Outcome
from plateflow.model.protocol import StructuredProtocol
from plateflow.validate.assay_layers import check_layer_order, check_substrate_enzyme, step_layer

SANDWICH = """Sandwich ELISA for a test cytokine on pre-coated capture antibody strips.
1. Add 100 µL of standard or sample to each well.
2. Incubate for 2 hours at room temperature.
3. Wash the wells 4 times with 300 µL of wash buffer.
4. Add 100 µL of biotinylated detection antibody to each well.
5. Incubate for 1 hour at room temperature.
6. Wash the wells 4 times with 300 µL of wash buffer.
7. Add 100 µL of streptavidin-HRP to each well.
8. Incubate for 30 minutes at room temperature.
9. Wash the wells 4 times with 300 µL of wash buffer.
10. Add 100 µL of TMB substrate to each well.
11. Incubate for 15 minutes at room temperature in the dark.
12. Add 50 µL of stop solution to each well.
13. Read the absorbance at 450 nm.
"""

SAMPLES = "1. Add 100 µL of standard or sample to each well."
DETECTION = "4. Add 100 µL of biotinylated detection antibody to each well."
ENZYME = "7. Add 100 µL of streptavidin-HRP to each well."


def test_the_full_sandwich_is_verified():
    outcome, checks, _ = run(SANDWICH)
    assert outcome is Outcome.VERIFIED, checks


@pytest.mark.parametrize(("first", "second"), [
    # the detection antibody bound before the analyte, three wordings
    ("1. Add 100 µL of biotinylated detection antibody to each well.",
     "4. Add 100 µL of standard or sample to each well."),
    ("1. Pipette 100 µL of the biotin-labelled detection antibody into every well.",
     "4. Pipette 100 µL of standards and samples into the wells."),
    ("1. Dispense 100 µL/well of Det Ab (biotinylated).",
     "4. Dispense 100 µL/well of Std/Sample."),
])
def test_detection_before_the_analyte_is_refused(first, second):
    text = SANDWICH.replace(SAMPLES, first).replace(DETECTION, second)
    outcome, checks, record = run(text)
    assert outcome is Outcome.REFUSED and "assay.layer_order" in checks
    finding = next(f for f in record.final.findings if f.check == "assay.layer_order")
    assert finding.location.step == 0 and finding.message.count("step [") == 2


def test_the_enzyme_before_the_detection_antibody_is_refused():
    text = SANDWICH.replace(DETECTION, "4. Add 100 µL of streptavidin-HRP to each well.") \
        .replace(ENZYME, "7. Add 100 µL of biotinylated detection antibody to each well.")
    outcome, checks, _ = run(text)
    assert outcome is Outcome.REFUSED and "assay.layer_order" in checks


def test_a_one_step_kit_adds_sample_and_conjugate_together():
    # no wash between the two additions: they incubate together, which is a real kit design
    text = ("One-step sandwich ELISA.\n1. Add 50 µL of HRP conjugate to each well.\n"
            "2. Add 50 µL of standard or sample to each well.\n3. Incubate for 1 hour at room "
            "temperature.\n4. Wash the wells 5 times with 300 µL of wash buffer.\n5. Add 100 µL "
            "of TMB substrate to each well.\n6. Incubate for 15 minutes in the dark.\n7. Add "
            "50 µL of stop solution to each well.\n8. Read the absorbance at 450 nm.\n")
    outcome, checks, _ = run(text)
    assert "assay.layer_order" not in checks, checks


@pytest.mark.parametrize("removed", [
    "7. Add 100 µL of streptavidin-HRP to each well.\n8. Incubate for 30 minutes at room "
    "temperature.\n9. Wash the wells 4 times with 300 µL of wash buffer.\n",
    "7. Add 100 µL of streptavidin-HRP to each well.\n8. Incubate for 30 minutes at room "
    "temperature.\n",
])
def test_a_biotin_antibody_without_its_enzyme_layer_is_refused(removed):
    assert removed in SANDWICH
    outcome, checks, record = run(SANDWICH.replace(removed, ""))
    assert outcome is not Outcome.VERIFIED
    if "assay.substrate_enzyme" in checks:
        finding = next(f for f in record.final.findings if f.check == "assay.substrate_enzyme")
        assert finding.severity == "error" and "biotin" in finding.message


def test_biotin_named_only_in_the_line_still_counts():
    text = SANDWICH.replace(DETECTION, "4. Add 100 µL of detection antibody (biotin-labelled, "
                            "1:100) to each well.")
    for line in ENZYME, "8. Incubate for 30 minutes at room temperature.", \
            "9. Wash the wells 4 times with 300 µL of wash buffer.":
        text = text.replace(line + "\n", "")
    outcome, checks, _ = run(text)
    assert outcome is Outcome.REFUSED and "assay.substrate_enzyme" in checks


def _protocol(*steps: dict) -> StructuredProtocol:
    return StructuredProtocol.model_validate({"instrument": list(steps)})


def _add(name: str, line: str = "") -> dict:
    step = {"op": "dispense", "reagent": name, "volume_ul": 100}
    if line:
        step["span"] = {"line": 1, "start": 0, "end": len(line), "text": line}
    return step


@pytest.mark.parametrize(("name", "line", "layer"), [
    ("HRP conjugate", "", "enzyme"),
    ("Conjugate", "", "enzyme"),
    ("Biotin-Conjugate", "", "detection"),
    ("detection antibody", "Add 100 µL detection antibody (HRP-labelled)", "enzyme"),
    ("detection antibody", "Add 100 µL detection antibody", "detection"),
    ("Streptavidin solution", "", "avidin"),
    ("poly-HRP streptavidin", "", "enzyme"),
    ("Std/Sample", "", "analyte"),
    ("TMB substrate", "", ""),
])
def test_layer_words(name, line, layer):
    assert step_layer(_protocol(_add(name, line)).instrument[0]) == layer


def test_without_any_enzyme_word_it_is_a_warning_only():
    steps = _protocol(_add("samples"), {"op": "incubate", "duration_s": 3600},
                      {"op": "wash", "repeats": 3, "volume_ul": 300},
                      _add("Detection Reagent"), {"op": "incubate", "duration_s": 3600},
                      {"op": "wash", "repeats": 3, "volume_ul": 300},
                      _add("TMB substrate")).instrument
    found = check_substrate_enzyme(steps)
    assert [f.severity for f in found] == ["warning"]
    assert check_layer_order(steps) == []


@pytest.mark.parametrize(("read", "severity"), [
    ("Read the fluorescence at excitation 520 nm and emission 480 nm.", "error"),
    ("Measure fluorescence (Ex 530 nm / Em 530 nm).", "error"),
    ("Read fluorescence with excitation at 485 nm and emission at 495 nm.", "warning"),
])
def test_fluorescence_light_that_no_reader_measures(read, severity):
    text = ("Fluorometric DNA assay in a black plate.\n1. Add 100 µL of standard or sample to "
            "each well.\n2. Add 100 µL of dye working solution to each well.\n3. Incubate for 5 "
            f"minutes at room temperature in the dark.\n4. {read}\n")
    outcome, checks, record = run(text)
    found = [f for f in record.final.findings if f.check == "assay.read_light"]
    assert outcome is not Outcome.VERIFIED
    assert found and found[0].severity == severity


ALPHA = """IL-8 AlphaLISA, a no-wash immunoassay in a 384-well plate (no washes).
1. Add 5 µL of standard or sample to each well.
2. Add 10 µL of acceptor bead mix to each well.
3. Add 10 µL of biotinylated anti-IL-8 antibody to each well.
4. Incubate for 60 minutes at room temperature.
5. Add 25 µL of streptavidin donor beads to each well.
6. Incubate for 30 minutes at room temperature in the dark.
7. READ
"""


@pytest.mark.parametrize("read", [
    "Read in Alpha mode (excitation 680 nm, emission 615 nm).",
    "Read the AlphaLISA signal on the EnVision (Ex 680 nm / Em 615 nm).",
    "Measure the AlphaScreen signal, 680 nm excitation and 520-620 nm emission.",
])
def test_an_alpha_read_may_emit_shorter_than_it_excites_and_needs_no_wash(read):
    outcome, checks, record = run(ALPHA.replace("READ", read))
    assert "assay.read_light" not in checks and "assay.wash_between_layers" not in checks
    assert recognise(ALPHA)[0].id == "homogeneous_immunoassay"


def test_the_good_sandwich_has_no_layer_finding():
    _, checks, _ = run(GOOD)
    assert not checks & {"assay.layer_order", "assay.substrate_enzyme", "assay.read_light"}


@pytest.mark.parametrize("line", [
    "Add 50 µL of Antibody Cocktail (capture antibody + HRP-conjugated detector antibody).",
    "Add 50 µL of Mix B (contains the peroxidase label) to each well.",
    "Add 50 µL of the detection mix, which carries horseradish peroxidase, to each well.",
])
def test_an_enzyme_named_in_the_line_is_an_enzyme_layer(line):
    step = _add("Antibody Cocktail", line)
    steps = _protocol(_add("samples"), step, {"op": "incubate", "duration_s": 3600},
                      {"op": "wash", "repeats": 3, "volume_ul": 300},
                      _add("TMB substrate")).instrument
    assert check_substrate_enzyme(steps) == []


def test_a_pause_inside_a_timed_development_is_named():
    from verify_cases import sample_layout

    from plateflow.compile import compile_protocol
    from plateflow.model.commands import Pause
    from plateflow.model.platform import load_platform
    from plateflow.validate.time_limits import check_development_pauses

    protocol = _protocol(_add("HRP conjugate"), {"op": "incubate", "duration_s": 1800},
                         {"op": "wash", "repeats": 3, "volume_ul": 300}, _add("TMB substrate"),
                         {"op": "incubate", "duration_s": 900},
                         _add("stop solution"), {"op": "read", "wavelength_nm": 450})
    sequence = compile_protocol(protocol, sample_layout(), load_platform("bioforge"))
    assert check_development_pauses(protocol, sequence) == []
    at = next(i for i, c in enumerate(sequence.commands) if c.step == 4)
    pause = Pause(step=4, rule="3.1 tip install", message="Replace the tip racks.")
    commands = [*sequence.commands[:at], pause, *sequence.commands[at:]]
    found = check_development_pauses(protocol, sequence.model_copy(update={"commands": commands}))
    assert [f.severity for f in found] == ["warning"]
    assert "TMB substrate develops" in found[0].message


def test_an_incubation_the_user_carries_out_is_no_stray_pause():
    """The development itself in the CO2 incubator: the user times it, nothing stretches."""
    from verify_cases import sample_layout

    from plateflow.compile import compile_protocol, rules
    from plateflow.model.commands import Pause
    from plateflow.model.platform import load_platform
    from plateflow.validate.time_limits import check_development_pauses

    protocol = _protocol(_add("samples"), _add("resazurin substrate"),
                         {"op": "incubate", "duration_s": 7200}, {"op": "read",
                                                                   "wavelength_nm": 570})
    sequence = compile_protocol(protocol, sample_layout(), load_platform("bioforge"))
    at = next(i for i, c in enumerate(sequence.commands) if c.step == 2)
    pause = Pause(step=2, rule=rules.INCUBATE, message="Move the plate into the incubator.")
    commands = [*sequence.commands[:at], pause, *sequence.commands[at:]]
    assert check_development_pauses(protocol, sequence.model_copy(
        update={"commands": commands})) == []
