"""An instrument's audit trail or event log exported as text ("Timestamp | User | Event |
Details"): each event is written as one sentence, its continuation lines joined, record-keeping
events left out (plateflow/parse/event_logs.py).  Our own logs in several layouts."""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.event_logs import event_logs_as_text

HANDLER_LOG = """Event log, run 2025-118

Time stamp          | Operator | Action         | Details
2025-03-02 10:00:01 | mk       | LOGIN          | role=admin
2025-03-02 10:01:12 | mk       | COMMENT        | "add 50 uL assay buffer to all wells,
                    |          |                | then 25 uL sample per well"
2025-03-02 10:05:40 | mk       | INCUBATE       | 30 min at 37 C
2025-03-02 10:36:02 | system   | READ           | absorbance 405 nm
2025-03-02 10:37:00 | mk       | SIGN           | "ok"
"""

MARKDOWN_LOG = """# Reader history

| Date/Time | Event | Description |
|---|---|---|
| 14:02:10 | NOTE | pipette 100 µL substrate into each well |
| 14:02:55 | TEMP_STABLE | 25.0 C reached |
| 14:03:00 | SHAKE | 10 s orbital at 300 rpm |
| 14:03:20 | MEASURE | luminescence, integration 1 s |
| 14:05:00 | RUN_COMPLETED | ok |
"""

DASHED_LOG = """AUDIT TRAIL
Timestamp            | User  | Event        | Message
---------------------+-------+--------------+-------------------------------
2024-11-20 09:12:00  | anna  | COMMENT      | "added 80 uL working reagent to
                     |       |              | every well"
   ... 12 events omitted by the export filter ...
2024-11-20 09:40:00  | anna  | COMMENT      | "incubated 20 min at room temp"
2024-11-20 09:41:00  | sys   | RUN_START    | Absorbance 562 nm
2024-11-20 09:41:30  | sys   | CYCLE_DONE   | 1/1
---------------------+-------+--------------+-------------------------------
End of export.
"""


def _kinds(text: str) -> list[type]:
    return [type(s) for s in parse_protocol(text).instrument]


def test_a_liquid_handler_log_reads_its_events() -> None:
    steps = parse_protocol(HANDLER_LOG).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, ReadStep]
    assert [steps[0].volume_ul, steps[1].volume_ul] == [50, 25]
    assert steps[2].duration_s == 1800  # the time stamps are no durations
    assert steps[3].wavelength_nm == 405


def test_a_markdown_log_and_its_record_keeping_events() -> None:
    out = event_logs_as_text(MARKDOWN_LOG)
    assert "pipette 100 µL substrate into each well." in out
    assert "Shake: 10 s orbital at 300 rpm." in out
    assert "reached" not in out and "Run completed" not in out
    assert out.count("\n") == MARKDOWN_LOG.count("\n")
    steps = parse_protocol(MARKDOWN_LOG).instrument
    assert isinstance(steps[0], DispenseStep) and steps[0].volume_ul == 100
    assert isinstance(steps[-1], ReadStep) and steps[-1].mode == "luminescence"


def test_a_ruled_log_with_an_omitted_stretch() -> None:
    out = event_logs_as_text(DASHED_LOG)
    assert "added 80 uL working reagent to every well." in out
    assert "omitted" not in out and "1/1" not in out and "End of export." in out
    kinds = _kinds(DASHED_LOG)
    assert kinds[0] is DispenseStep and ReadStep in kinds


def test_a_table_that_is_no_log_is_unchanged() -> None:
    table = """| Step | Action | Volume | Time |
|---|---|---|---|
| 1 | Add sample | 50 µL | - |
| 2 | Incubate | - | 1 h |
"""
    assert event_logs_as_text(table) == table


def test_a_run_sheet_with_clock_times_and_volumes_is_no_log() -> None:
    sheet = """| Time | Action | Volume | Comment |
|---|---|---|---|
| 09:00 | Add cells | 100 µL | all wells |
| 09:30 | Add drug | 10 µL | columns 2-11 |
"""
    assert event_logs_as_text(sheet) == sheet
