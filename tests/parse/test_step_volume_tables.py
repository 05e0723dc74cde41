"""A table of volumes keyed by the procedure's step labels gives those steps their volumes,
wherever it stands, and its rows are no additions of their own (issue 13: blind set m)."""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, WashStep
from plateflow.parse import parse_protocol


def _summary(text: str) -> list[tuple[str, float | None]]:
    return [(type(s).__name__, getattr(s, "volume_ul", None))
            for s in parse_protocol(text).instrument
            if isinstance(s, (DispenseStep, WashStep))]


def test_letter_labels_with_a_table_after_the_steps():
    text = ("Assay steps (volumes: see the table below)\n"
            "a) Coat with capture antibody overnight at 4 °C.\n"
            "b) Wash twice with PBST.\n"
            "c) Add the samples; incubate 2 h at RT.\n"
            "d) Wash twice with PBST.\n"
            "e) Add substrate, 20 min in the dark.\n"
            "f) Read at 405 nm.\n"
            "\n"
            "Volumes\n"
            "Step   Liquid              Volume\n"
            "a      capture antibody    50 µl\n"
            "b, d   PBST                250 µl\n"
            "c      sample              50 µl\n"
            "e      pNPP substrate      75 µl\n")
    assert _summary(text) == [("DispenseStep", 50.0), ("WashStep", 250.0),
                              ("DispenseStep", 50.0), ("WashStep", 250.0),
                              ("DispenseStep", 75.0)]
    assert not any("no volume stated" in w for w in parse_protocol(text).warnings)


def test_numbered_steps_with_a_pipe_table_and_a_range_of_labels():
    text = ("Table 2 - volume per well for each step\n"
            "step | reagent | volume\n"
            "1 | blocking solution | 300 uL\n"
            "2-3 | wash buffer | 400 uL\n"
            "4 | diluted serum | 100 uL\n"
            "\n"
            "Procedure\n"
            "1. Block the plate with blocking solution for 1 h.\n"
            "2. Wash the wells with wash buffer.\n"
            "3. Wash again with wash buffer.\n"
            "4. Pipette the diluted serum into the wells and incubate 30 min at 37 °C.\n"
            "5. Measure the absorbance at 450 nm.\n")
    summary = _summary(text)
    assert summary[0] == ("DispenseStep", 300.0)
    assert summary[-1] == ("DispenseStep", 100.0)
    assert {v for kind, v in summary if kind == "WashStep"} == {400.0}


def test_a_volume_the_step_states_is_kept():
    text = ("Protocol\n"
            "1. Add 80 µL of conjugate to each well; incubate 1 h at RT.\n"
            "2. Wash 4 times with wash solution.\n"
            "3. Add TMB and incubate 15 min.\n"
            "4. Read at 450 nm.\n"
            "\n"
            "Table 1. Volumes per well\n"
            "1    conjugate        100 µL\n"
            "2    wash solution    300 µL\n"
            "3    TMB              100 µL\n")
    assert _summary(text) == [("DispenseStep", 80.0), ("WashStep", 300.0),
                              ("DispenseStep", 100.0)]


def test_rows_whose_labels_no_step_carries_are_read_as_written():
    text = ("Procedure\n"
            "1. Add 100 µL of standard to each well.\n"
            "2. Incubate 1 h at room temperature.\n"
            "3. Read at 450 nm.\n"
            "\n"
            "Table 1. Volumes per well\n"
            "7    conjugate        100 µL\n"
            "8    substrate        100 µL\n")
    before = _summary(text.split("\n\n")[0] + "\n")
    assert len(_summary(text)) > len(before)  # no step 7 or 8: the rows are not this table


def test_a_markdown_table_of_the_steps_volumes():
    text = ("Procedure\n1. Wash the plate twice with wash buffer.\n"
            "2. Add the samples and incubate 1 h at RT.\n3. Wash twice with wash buffer.\n"
            "4. Add conjugate, 30 min at RT.\n5. Read at 450 nm.\n\n"
            "| Step | Reagent | Volume |\n|------|---------|--------|\n"
            "| 1, 3 | wash buffer | 300 µL |\n| 2 | sample | 100 µL |\n"
            "| 4 | conjugate | 100 µL |\n")
    assert _summary(text) == [("WashStep", 300.0), ("DispenseStep", 100.0),
                              ("WashStep", 300.0), ("DispenseStep", 100.0)]
