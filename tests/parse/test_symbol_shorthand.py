"""Symbol shorthand (issue 13): '5"' for seconds (as "5'" is minutes), an arrow to where the
liquid goes ("20 ul lysate -> wells"), wiki headings with a remark on their line
("== plate == clear 96, triplicates") and a "calc" section that holds no steps.
"""

from __future__ import annotations

import pytest

from plateflow.parse import parse_protocol, to_bench
from plateflow.parse.quantities import find_durations
from plateflow.parse.sections import section_kind
from plateflow.parse.segment import segment
from plateflow.parse.shorthand_units import seconds_marks
from plateflow.parse.terse import terse_to_prose


def _ops(text: str) -> list[dict]:
    return to_bench(parse_protocol(text))["instrument"]


@pytest.mark.parametrize("text, seconds", [
    ('shake 10" orbital', 10),
    ('mix 3″ on the shaker', 3),
    ('wait 45" at RT', 45),
])
def test_a_double_prime_after_a_number_is_seconds(text: str, seconds: float) -> None:
    durations = find_durations(seconds_marks(text))
    assert durations and durations[0].value == seconds


@pytest.mark.parametrize("text", [
    'label the "Tube 5" rack',
    'add "buffer 2" to the trough',
    'press "Start 2" on the reader',
])
def test_quotes_are_no_seconds(text: str) -> None:
    assert seconds_marks(text) == text


def test_an_interval_in_seconds_is_written_out() -> None:
    assert seconds_marks('read every 30" for 20\'') == "read every 30 s for 20'"


@pytest.mark.parametrize("text, expected", [
    ("25 ul serum -> wells", "25 ul serum to wells"),
    ("100 ul buffer B -> all", "100 ul buffer B to all"),
    ("50 ul TMB → cols 2-11", "50 ul TMB to cols 2-11"),
    ("30 ul mix => the plate", "30 ul mix to the plate"),
])
def test_an_arrow_before_the_destination_is_to(text: str, expected: str) -> None:
    assert terse_to_prose(text) == expected


@pytest.mark.parametrize("text", ["move 10 ul A1 -> B1", "plate P1 -> P2, 5 ul each"])
def test_an_arrow_from_a_well_or_plate_stays_a_move(text: str) -> None:
    assert " to " not in terse_to_prose(text)


def test_a_wiki_heading_keeps_the_remark_on_its_line() -> None:
    found = segment("== run == black 384-well plate, duplicates\n1) 10 ul cells -> wells\n")
    assert [s.heading for s in found.sentences] == ["run", "run"]
    assert found.sentences[0].raw == "black 384-well plate, duplicates"


@pytest.mark.parametrize("heading", ["calc", "Calcs", "== calc =="])
def test_a_calc_section_holds_no_steps(heading: str) -> None:
    assert section_kind(heading.strip("= ")) == "none"


SHORTHAND = """\
esterase kinetic -- my shorthand
== prep (bench) ==
buf T = 20 mM HEPES pH 7.5 --> warm @ 30C
substrate 10 mM in DMSO -> 1:20 in buf T just before use
== plate == black 96, duplicates
1) 10ul lysate / blank -> wells
2) 80ul buf T -> all
3) plate @ 30 deg 10' (in reader)
4) + 10 ul substrate, 8-ch, fast
5) shake 3" (reader)
6) read Ex 360 / Em 450 every 60" for 15' @ 30C
== calc ==
slope RFU/min over 2'-10', 100 ul final
"""


def test_a_shorthand_protocol_reads_as_its_steps() -> None:
    ops = _ops(SHORTHAND)
    assert [s["op"] for s in ops] == ["dispense", "dispense", "incubate", "dispense", "shake",
                                      "read"]
    assert ops[0]["volume_ul"] == 10 and "lysate" in ops[0]["reagent"]
    assert ops[1]["volume_ul"] == 80
    assert ops[2]["duration_s"] == 600 and ops[2]["temperature_c"] == 30
    assert ops[3]["volume_ul"] == 10 and "substrate" in ops[3]["reagent"]
    assert ops[4]["duration_s"] == 3
