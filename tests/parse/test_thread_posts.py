"""A protocol posted as a thread: each post starts with its number ("1/", "2/", "3/8"), and a
post is a paragraph of prose (plateflow/parse/thread_posts.py).  The numbers are no words of
the posts' sentences.  Our own threads in several wordings."""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep
from plateflow.parse import parse_protocol
from plateflow.parse.thread_posts import blank_post_numbers

SLASH = """1/ How our lab runs a quick BCA protein assay in a 96-well plate. Thread.

2/ Mix the working reagent 50:1 in a tube first, enough for the whole plate.

3/ Then 25 µl of each standard or lysate into the wells, in duplicate.

4/ Add 200 µl working reagent on top, cover, 30 min at 37 °C.

5/ Read at 562 nm. Done!
"""

OF_N = """1/6 Griess nitrite assay, the short version.
2/6 Then 50 uL of each sample per well.
3/6 Next 50 uL sulfanilamide solution to every well, 10 min in the dark.
4/6 After that 50 uL NED solution, another 10 min.
5/6 Read absorbance at 540 nm.
6/6 That's all folks.
"""

N_MARK = """1/n thread on the DPPH assay we use
2/n first 20 µL sample into each well
3/n then 180 µL DPPH solution, 30 min dark at RT
4/n read 517 nm
"""


def _dispenses(text: str) -> list[DispenseStep]:
    return [s for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]


def test_post_numbers_are_no_part_of_the_reagent() -> None:
    for text in (SLASH, OF_N, N_MARK):
        reagents = [d.reagent for d in _dispenses(text)]
        assert reagents, text
        assert not any("/" in r and r.split("/")[0].strip().isdigit() for r in reagents), reagents
    assert [d.volume_ul for d in _dispenses(SLASH)] == [25, 200]
    assert "standard" in _dispenses(SLASH)[0].reagent
    assert "sample" in _dispenses(OF_N)[0].reagent
    assert "sample" in _dispenses(N_MARK)[0].reagent


def test_blanking_keeps_offsets() -> None:
    out = blank_post_numbers(OF_N)
    assert len(out) == len(OF_N) and out.count("\n") == OF_N.count("\n")
    assert out.startswith("    Griess nitrite assay")


def test_fractions_and_uncounted_numbers_are_left() -> None:
    for text in ("1/2 plate of standards\nAdd 50 µL\n", "3/ Add X\n1/ Add Y\n2/ Add Z\n",
                 "1/ Add 50 µL sample\n2/ Add 50 µL buffer\n"):
        assert blank_post_numbers(text) == text
