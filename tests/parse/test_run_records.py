"""A run record written afterwards: square brackets its legend declares remarks are blank
(plateflow/parse/bracket_remarks.py); how long an action "took" is no wait
(plateflow/parse/durations.py); an arrow between two numbers is a range of lines
(plateflow/parse/terse.py).  Our own records."""

from __future__ import annotations

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.bracket_remarks import blank_declared_remarks

RECORD = """Run notes, plate 7 (written after the run)
Square brackets = what the SOP planned, and why I changed it.

1. 25 ul diluent into columns 1-4 [SOP: 50 ul; not enough
   serum left]
2. 100 ul substrate into columns 1 -> 4 [SOP: dispense with the
   robot; it was booked]
3. 20 min at room temperature [planned 30 min]
4. read at 405 nm
"""

LEGEND_VALUES = """Assay log. Values in brackets are the original protocol's, changed on the day.
- Add 40 ul buffer to every well [the protocol said 60 ul; short of
  buffer, so the blanks got 60 ul from the spare bottle]
- Incubate 15 min at 37 C [instead of 10 min; shake it then]
- Read absorbance at 570 nm
"""

NO_LEGEND = """1. Add 50 ul standard to wells [A1-A8]
2. Read at 450 nm
"""


def _bench(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


def test_declared_remarks_are_blanked_with_their_lines_kept() -> None:
    text = blank_declared_remarks(RECORD)
    assert "SOP: 50 ul" not in text and "booked" not in text and "planned 30" not in text
    assert text.count("\n") == RECORD.count("\n") and len(text) == len(RECORD)
    assert "Square brackets = what the SOP planned" in text  # the legend stays


def test_a_run_record_reads_what_was_done() -> None:
    steps = _bench(RECORD)
    assert [s["op"] for s in steps] == ["dispense", "dispense", "incubate", "read"]
    assert steps[0]["volume_ul"] == 25 and len(steps[0]["wells"]) == 32
    assert steps[1]["reagent"] == "substrate" and len(steps[1]["wells"]) == 32
    assert steps[2]["duration_s"] == 1200


def test_a_legend_for_bracketed_values() -> None:
    steps = _bench(LEGEND_VALUES)
    assert [s["op"] for s in steps] == ["dispense", "incubate", "read"]
    assert steps[0]["volume_ul"] == 40 and steps[1]["duration_s"] == 900


def test_brackets_without_a_legend_are_read() -> None:
    assert blank_declared_remarks(NO_LEGEND) == NO_LEGEND
    assert len(_bench(NO_LEGEND)[0]["wells"]) == 8


def test_how_long_an_addition_took_is_no_wait() -> None:
    for text in ("1. Add 100 ul TMB to each well, took ~40 s with the multichannel\n"
                 "2. Read at 650 nm\n",
                 "1. Added 50 ul stop solution to all wells (took about 1 min)\n"
                 "2. Read at 450 nm\n"):
        assert [s["op"] for s in _bench(text)] == ["dispense", "read"], text


def test_an_arrow_between_column_numbers_is_a_range() -> None:
    steps = _bench("1. 50 ul buffer -> columns 2 -> 5\n2. Read at 450 nm\n")
    assert steps[0]["wells"][0] == "A2" and len(steps[0]["wells"]) == 32
    steps = _bench("1. Add 50 ul buffer to rows B → D\n2. Read at 450 nm\n")
    assert sorted(steps[0]["wells"]) == sorted(f"{r}{c}" for r in "BCD" for c in range(1, 13))
