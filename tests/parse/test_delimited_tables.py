"""A step table pasted as ';', tab or ',' separated text is read as a step table: each row a
step, a row's own incubation verb takes the row's time, one cell's 'liquid -> wells' pairs
are one addition each (issue 13: line structure, tables)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, ShakeStep
from plateflow.parse import parse_protocol
from plateflow.parse.delimited_tables import delimited_tables_as_pipes

TABLES = {
    "semicolon": "step;action;volume;time;temp\n1;substrate -> all wells;90 uL;-;-\n"
                 "2;incubate, covered;-;20 min;37C\n3;read A405;-;-;-\n",
    "tab": "No\tProcedure\tVolume\tDuration\n1\tadd the substrate to all wells\t90 µl\t\n"
           "2\tincubate in the dark\t\t20 min\n3\tread absorbance at 405 nm\t\t\n",
    "comma": "Step,Action,Vol,Time\n1,substrate to every well,90 uL,\n"
             "2,incubate,,20 minutes\n3,read at 405 nm,,\n",
}


@pytest.mark.parametrize("kind", sorted(TABLES))
def test_a_delimited_step_table_is_read_row_by_row(kind):
    steps = parse_protocol("Phosphatase assay\n\n" + TABLES[kind]).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]
    assert steps[0].volume_ul == 90 and "substrate" in steps[0].reagent.lower()
    assert steps[1].duration_s == 1200
    assert steps[2].wavelength_nm == 405


def test_the_marks_become_pipes_one_for_one():
    text = "step;action;volume\n1;add X;10 uL\n2;add Y;20 uL\n"
    assert delimited_tables_as_pipes(text) == text.replace(";", "|")


@pytest.mark.parametrize("text", [
    "Add 50 µL; incubate 1 h; wash 3 times.\nAdd TMB; wait; stop; read.\nRead; done; ok.\n",
    "Action;volume;time\nadd X;10 uL;1 h\n",  # a header and one row: too little for a table
    "Reagents: PBS, Tween, BSA\nTimes: 1 h, 2 h, 30 min\nVolumes: 50, 100, 200 µL\n",
])
def test_prose_with_the_same_marks_is_left_alone(text):
    assert delimited_tables_as_pipes(text) == text


def test_a_rows_shaker_verb_takes_its_time_and_pairs_are_one_addition_each():
    text = ("Kinase assay\n\nstep;action;volume;time\n"
            "1;lysate -> sample wells, buffer alone -> blank wells;20 uL;-\n"
            "2;mix on the plate shaker;-;30 s\n3;read at 405 nm;-;-\n")
    steps = parse_protocol(text).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, ShakeStep, ReadStep]
    assert [s.volume_ul for s in steps[:2]] == [20, 20]
    assert "lysate" in steps[0].reagent and "buffer" in steps[1].reagent
    assert steps[2].duration_s == 30
