"""A protocol inside a JSON document (an ELN export): its strings, their HTML as lines, the
record's values left out (plateflow/parse/json_exports.py).  Our own exports in three shapes."""

from __future__ import annotations

import json

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.json_exports import html_as_lines, json_export_as_text

SECTIONS_HTML = json.dumps({"entry": {
    "id": "NB-2291", "author": "k.lind", "created": "2024-09-30T08:12:00Z",
    "title": "Nitrite by Griess reagent",
    "blocks": [
        {"heading": "In tubes, before the plate",
         "html": "<ol><li>Mix 1 mL sample with 1 mL sulfanilamide, 5 min</li></ol>"},
        {"heading": "Plate",
         "html": "<ol start=\"2\"><li>Pipette 100&nbsp;&micro;L of each mixture per well</li>"
                 "<li>Incubate 10 min at room temperature</li><li>Read at 540 nm</li></ol>"}],
    "tags": ["griess", "nitrite"], "attachments": [{"name": "map.xlsx", "size": 900}]}},
    indent=2)

STEP_LIST = json.dumps({
    "protocol_name": "Resazurin viability",
    "steps": ["Add 20 uL resazurin to every well",
              "Incubate 2 h at 37 C",
              "Measure fluorescence, excitation 560 nm, emission 590 nm"],
    "version": "3", "exported": "2023-01-02"})

ARRAY_OF_NOTES = json.dumps([
    {"type": "paragraph", "text": "Wash the plate 3 times with 300 uL PBS-T."},
    {"type": "paragraph", "text": "Add 100 uL TMB per well and read at 650 nm."},
    {"type": "signature", "user": "r.mehta", "timestamp": "2022-05-05"}])


def test_html_list_items_become_numbered_lines_from_the_lists_start() -> None:
    lines = html_as_lines('<p>Plate:</p><ol start="7"><li>Add A</li><li>Add <b>B</b></li>'
                          '</ol><ul><li>note</li></ul>')
    assert lines == ["Plate:", "7. Add A", "8. Add <b>B</b>", "- note"]


def test_record_values_are_left_out_and_headings_head_their_lines() -> None:
    text = json_export_as_text(SECTIONS_HTML)
    assert "NB-2291" not in text and "k.lind" not in text and "map.xlsx" not in text
    assert "griess" not in text
    assert "\nPlate:\n2. Pipette 100" in text


def test_an_eln_export_reads_its_plate_steps_and_leaves_the_tube_work_manual() -> None:
    protocol = parse_protocol(SECTIONS_HTML)
    steps = protocol.instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]
    assert steps[0].volume_ul == 100
    assert steps[2].wavelength_nm == 540
    assert any("sulfanilamide" in m.text for m in protocol.manual)


def test_a_list_of_step_strings_is_read_step_by_step() -> None:
    steps = parse_protocol(STEP_LIST).instrument
    assert [type(s) for s in steps] == [DispenseStep, IncubateStep, ReadStep]
    assert steps[1].duration_s == 7200


def test_an_array_of_text_blocks_is_read_in_order() -> None:
    steps = parse_protocol(ARRAY_OF_NOTES).instrument
    assert [type(s) for s in steps] == [WashStep, DispenseStep, ReadStep]
    assert steps[0].repeats == 3


def test_text_that_is_not_one_json_value_is_unchanged() -> None:
    for text in ("Add {50 uL} buffer.\n", "{not json: at all}\n", "[1, 2, 3] then\n", "42\n"):
        assert json_export_as_text(text) == text
