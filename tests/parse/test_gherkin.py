"""A Gherkin feature file is read as the protocol it describes: "When" steps (and "Then"
steps with a doer) are instructions, whoever does them ("I", "we", "the washer"); the
Background is bench preparation; "Then" lines with no doer are expected results, no steps;
comment and tag lines are no text."""

from __future__ import annotations

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.gherkin import gherkin_as_text


def _steps(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


ELISA = """\
@elisa @il6
Feature: IL-6 sandwich ELISA, detection half
  So that the lab runs every plate the same way
  As the assay owner I keep the steps here

  Background:
    Given the 96-well plate was coated with capture antibody and blocked the day before
    And the TMB substrate is brought to room temperature in the dark

  Scenario: Samples
    When we wash the plate 3 times with 300 uL of PBS-T
    And we add 100 uL of standards and samples to the wells
    And we incubate the plate for 2 h at room temperature
    Then no well should be empty

  # the detection antibody comes from the kit, lot on the box
  Scenario: Detection and read
    When the washer washes the plate 4 times with 300 uL of PBS-T
    And I pipette 100 uL of TMB substrate into each well
    And I leave the plate in the dark for 15 min
    Then the top standard should turn deep blue
    When I add 50 uL of stop solution to each well
    Then I read absorbance at 450 nm
"""


def test_actions_of_each_doer_are_steps_and_results_are_not() -> None:
    steps = _steps(ELISA)
    assert [s["op"] for s in steps] == ["wash", "dispense", "incubate", "wash", "dispense",
                                        "incubate", "dispense", "read"]
    assert (steps[0]["repeats"], steps[0]["volume_ul"]) == (3, 300)
    assert steps[1]["volume_ul"] == 100
    assert steps[2]["duration_s"] == 7200
    assert steps[3]["repeats"] == 4  # "the washer washes": the washer's step
    assert "TMB" in steps[4]["reagent"] and steps[4]["volume_ul"] == 100
    assert steps[5]["duration_s"] == 900
    assert steps[6]["volume_ul"] == 50
    assert steps[7]["wavelength_nm"] == 450  # "Then I read": a doer's step, no result


RESAZURIN = """\
# viability.feature
Feature: Resazurin viability after compound treatment

  Background:
    Given resazurin is diluted to 0.15 mg/mL in PBS and filtered
    * the cells were seeded at 5000 per well in 100 uL the day before

  Example: Read the plate after 48 h of treatment
    Here the robot does the pipetting and the reader does the rest.
    * the robot dispenses 20 uL of resazurin solution into all wells
    * the reader then shakes the plate for 10 s
    * the plate sits for 3 h at 37 C in the incubator
    * the reader measures fluorescence at excitation 560 nm and emission 590 nm
    Then the untreated wells should be at least 5 times the blank
"""


def test_a_third_person_doer_and_star_steps() -> None:
    steps = _steps(RESAZURIN)
    assert [s["op"] for s in steps] == ["dispense", "shake", "incubate", "read"]
    assert steps[0]["volume_ul"] == 20 and "resazurin" in steps[0]["reagent"]
    assert steps[1]["duration_s"] == 10
    assert (steps[2]["duration_s"], steps[2]["temperature_c"]) == (3 * 3600, 37)
    assert (steps[3]["excitation_nm"], steps[3]["emission_nm"]) == (560, 590)
    manual = " ".join(item.text for item in parse_protocol(RESAZURIN).manual)
    assert "0.15 mg/mL" in manual  # the Background: bench preparation


BRADFORD = """\
Feature: Bradford protein assay in a 96-well plate
  Background:
    Given the Coomassie reagent is mixed gently and warmed to room temperature

  Scenario: Standards and samples
    When I pipette 5 uL of each BSA standard or sample into its wells
      as in the plate map, in duplicate
    And I add 250 uL of Coomassie reagent to every well
    But I shake the plate for 30 s to mix
    Then the standards should go from brown to blue
      | standard | colour |
      | 0        | brown  |
      | 2000     | blue   |

  Scenario: Read
    Given the colour is stable for 10 min
    When I wait 10 min at room temperature
    And I measure the absorbance at 595 nm
    Then wells above 1.5 should be diluted and read again at 595 nm
"""


def test_continuation_lines_and_a_result_with_its_table() -> None:
    steps = _steps(BRADFORD)
    assert [s["op"] for s in steps] == ["dispense", "dispense", "shake", "incubate", "read"]
    assert [s["volume_ul"] for s in steps[:2]] == [5, 250]
    assert steps[2]["duration_s"] == 30
    assert steps[3]["duration_s"] == 600
    assert steps[4]["wavelength_nm"] == 595  # one read: the result's "read again" is none


def test_line_breaks_kept_and_results_blank() -> None:
    for text in (ELISA, RESAZURIN, BRADFORD):
        written = gherkin_as_text(text)
        assert written.count("\n") == text.count("\n")
        assert "Then" not in written and "should" not in written
    lines = gherkin_as_text(BRADFORD).splitlines()
    assert lines[5].strip() == "Pipette 5 uL of each BSA standard or sample into its wells"
    assert lines[6].strip() == "as in the plate map, in duplicate."  # the step ends here


def test_texts_that_are_no_feature_file_are_unchanged() -> None:
    prose = ("Background: IL-6 is a cytokine.\n\nProcedure\nWhen the plate is dry, add 100 uL "
             "of TMB.\nThen read at 450 nm.\nThen add 50 uL stop solution.\n")
    scenario_words = "Scenario: the plate is short of wells\nAdd 50 uL to the rest.\n"
    for text in (prose, scenario_words):
        assert gherkin_as_text(text) == text


OUTLINE = """\
Feature: Serum and plasma on one plate

  Scenario: Coat
    When I add 100 uL of capture antibody to every well of the plate
    And I incubate the plate overnight at 4 C

  Scenario Outline: Samples
    When I add <volume> uL of <sample> to column <column>
    And I shake the plate for <shake> s
    Then column <column> should look clear

    Examples:
      | volume | sample | column | shake |
      | 50     | serum  | 1      | 10    |
      | 25     | plasma | 2      | 20    |

  Scenario: Read
    When I read absorbance at 450 nm
"""

TEMPLATE = """\
Feature: Substrate titration
  Scenario Template: one substrate per row
    * the robot dispenses <vol> uL of <substrate>
      into row <row> of the plate
    * the reader reads absorbance at <nm> nm

    Scenarios: chromogenic
      | substrate | vol | row | nm  |
      | pNPP      | 100 | A   | 405 |
    Scenarios: the other one
      | substrate | vol | row | nm  |
      | TMB       | 80  | B   | 450 |
"""


def test_an_outline_runs_once_for_each_row_of_its_examples() -> None:
    steps = _steps(OUTLINE)
    assert [s["op"] for s in steps] == ["dispense", "incubate", "dispense", "shake",
                                        "dispense", "shake", "read"]
    assert (steps[2]["reagent"], steps[2]["volume_ul"]) == ("serum", 50)
    assert sorted(steps[2]["wells"]) == sorted(f"{r}1" for r in "ABCDEFGH")
    assert (steps[4]["reagent"], steps[4]["volume_ul"]) == ("plasma", 25)
    assert [steps[3]["duration_s"], steps[5]["duration_s"]] == [10, 20]
    written = gherkin_as_text(OUTLINE)
    assert "<" not in written and "| serum" not in written
    assert written.count("\n") == OUTLINE.count("\n")


def test_a_template_with_two_tables_and_a_step_over_two_lines() -> None:
    steps = _steps(TEMPLATE)
    assert [s["op"] for s in steps] == ["dispense", "read", "dispense", "read"]
    assert (steps[0]["reagent"], steps[0]["volume_ul"]) == ("pNPP", 100)
    assert "A1" in steps[0]["wells"] and "B1" in steps[2]["wells"]
    assert [steps[1]["wavelength_nm"], steps[3]["wavelength_nm"]] == [405, 450]


def test_an_outline_with_no_table_keeps_its_words() -> None:
    text = OUTLINE[:OUTLINE.index("    Examples:")]
    assert "<volume> uL of <sample>" in gherkin_as_text(text)


def test_examples_of_no_outline_are_a_part_of_their_own() -> None:
    text = ("Feature: wash check\n  Examples:\n    | a |\n    | 1 |\n  Scenario: wash\n"
            "    When the washer washes the plate 3 times with 300 uL of PBS\n")
    assert [s["op"] for s in _steps(text)] == ["wash"]
