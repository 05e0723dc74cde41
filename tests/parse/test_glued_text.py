"""Text pasted with its spaces stripped, counts glued to volumes, and a coated plate.

Sentences are the project's own; each rule is tried on several wordings.
"""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.parse.bench import to_bench
from plateflow.parse.parser import parse_protocol
from plateflow.parse.unglue import ascii_letter_count, is_glued, split_run, unglue


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize(("run", "words"), [
    ("incubatefortwohoursatroomtemperature", "incubate for two hours at room temperature"),
    ("washthewellsthreetimes", "wash the wells three times"),
    ("addthedetectionantibodytoeachwell", "add the detection antibody to each well"),
    ("readtheabsorbance", "read the absorbance"),
])
def test_a_run_of_letters_is_cut_into_words(run: str, words: str) -> None:
    assert " ".join(split_run(run)) == words


def test_an_unknown_name_between_known_words_stays_whole() -> None:
    assert split_run("coatthexyzqplatesovernight") == ["coat", "the", "xyzq", "plates",
                                                       "overnight"]


@pytest.mark.parametrize("text", [
    "Add 100 µL of the conjugate to each well and incubate for 30 min at 37 °C.",
    "Wash the plate 3 times with 300 µL PBS-T (3,3',5,5'-tetramethylbenzidine follows).",
    "Immunofluorescence of the microplate: read the chemiluminescence at 425 nm.",
])
def test_ordinary_text_is_left_as_it_is(text: str) -> None:
    assert not is_glued(text)
    assert unglue(text) == text


def test_a_glued_procedure_reads_as_the_spaced_one() -> None:
    glued = ("1.Coatthestripsovernightat4°C. 2.Washtheplatewith3x300ul/wellPBST. "
             "3.Add100ul/wellofconjugateandincubatefor1hr. 4.Wash3xwith300ulPBST. "
             "5.Add100ulsubstrate(TMB)andincubatefor15min. 6.ReadOD@450nm.")
    spaced = ("1. Coat the strips overnight at 4°C. 2. Wash the plate with 3x 300 ul/well PBST. "
              "3. Add 100 ul/well of conjugate and incubate for 1 hr. 4. Wash 3x with 300 ul "
              "PBST. 5. Add 100 ul substrate (TMB) and incubate for 15 min. 6. Read OD at "
              "450 nm.")
    assert is_glued(glued)
    assert _steps(glued) == _steps(spaced)
    ops = [s["op"] for s in _steps(glued)]
    assert ops == ["dispense", "incubate", "wash", "dispense", "incubate", "wash", "dispense",
                   "incubate", "read"]


def test_glued_numbers_keep_their_units() -> None:
    text = unglue("Pipette50ul/wellofsampleandincubatefor2hrsat37°Cthenread at 405nm.")
    assert "50ul/well of sample" in text and "for 2hrs at 37" in text


@settings(max_examples=60, deadline=None)
@given(st.text(alphabet="abcdefghijklmnopqrstuvwxyz0123456789./ ", max_size=300))
def test_unglue_never_loses_a_character(text: str) -> None:
    assert unglue(text).replace(" ", "") == text.replace(" ", "")


@pytest.mark.parametrize(("sentence", "repeats", "volume"), [
    ("Wash the plate with 4x200ul/well PBS/Tween.", 4, 200.0),
    ("Wash 3 x 300 µL with PBST.", 3, 300.0),
    ("Rinse the wells with 5x 250 µl wash buffer.", 5, 250.0),
    ("Wash 2×350 µL/well.", 2, 350.0),
])
def test_a_count_times_a_volume_is_repeats_of_that_volume(sentence: str, repeats: int,
                                                          volume: float) -> None:
    text = f"Add 50 µL of sample to each well.\n{sentence}\nRead at 450 nm.\n"
    wash = next(s for s in _steps(text) if s["op"] == "wash")
    assert (wash["repeats"], wash.get("volume_ul")) == (repeats, volume)


@pytest.mark.parametrize("sentence", [
    "Coat the plates overnight.",
    "Coat a high-binding plate overnight at 4 °C.",
    "Coat the microwell strips overnight, in the usual manner.",
])
def test_coating_a_plate_names_no_liquid(sentence: str) -> None:
    steps = _steps(f"{sentence}\nAdd 50 µL of sample to each well.\nRead at 450 nm.\n")
    assert steps[0] == {"op": "dispense", "reagent": "coating solution"}
    assert steps[1]["op"] == "incubate"


@settings(max_examples=300, deadline=None, derandomize=True)
@given(st.text(alphabet=st.sampled_from("aZq1 .-é\u00b5\u212a\u017f\u0130\U0001f600\ud800"),
               max_size=40))
def test_the_letter_count_is_that_of_the_letter_runs(text: str) -> None:
    """Counted on the UTF-8 bytes, the ASCII letters are those [A-Za-z] finds (a Kelvin sign,
    a long s, a dotted I, an emoji or a lone surrogate is none)."""
    assert ascii_letter_count(text) == sum(map(len, re.findall(r"[A-Za-z]+", text)))
