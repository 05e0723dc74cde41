"""An Org-mode protocol: the state words, tags, planning and clock lines of its headings are
no words of the steps.  Files written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep
from plateflow.parse import parse_protocol
from plateflow.parse.org_mode import org_as_text

STEPS_AS_HEADINGS = """#+TITLE: LDH release
#+STARTUP: showall

* TODO Assay plate                                              :assay:
  SCHEDULED: <2027-02-03 Wed 09:30>
** TODO 1) 50 ul supernatant into each well
** DONE 2) 50 ul LDH reaction mix to each well
** TODO [#A] 3) 30 min at room temperature in the dark
** TODO 4) 50 ul stop solution to each well
   CLOCK: [2027-02-03 Wed 10:05]--[2027-02-03 Wed 10:40] =>  0:35
"""

OWN_KEYWORDS = """#+TODO: PLAN RUNNING | FINISHED
* RUNNING Plate
** FINISHED add 100 ul coating antibody to each well
** PLAN incubate 2 h at 37 C
** PLAN add 200 ul blocking buffer to each well
"""

NO_SETTINGS = """* DONE coat
  - 100 ul antigen to each well, overnight 4 C
* NEXT block
  - 150 ul casein block to each well
"""


def _names(text: str) -> list[str]:
    return [s.reagent for s in parse_protocol(text).instrument if isinstance(s, DispenseStep)]


def test_state_words_are_no_liquid_names() -> None:
    names = _names(STEPS_AS_HEADINGS)
    # ("supernatant (sample)": the reader's name for a sample-like liquid)
    assert [n.split(" (")[0] for n in names] == ["supernatant", "LDH reaction mix",
                                                 "stop solution"]


def test_a_file_s_own_state_words_are_read() -> None:
    names = _names(OWN_KEYWORDS)
    assert len(names) == 2 and not any("FINISHED" in n or "PLAN" in n for n in names)
    waits = [s for s in parse_protocol(OWN_KEYWORDS).instrument if isinstance(s, IncubateStep)]
    assert [w.duration_s for w in waits] == [7200]


def test_headings_without_settings_are_org_too() -> None:
    assert not any("DONE" in n or "NEXT" in n for n in _names(NO_SETTINGS))


def test_the_clock_line_is_no_wait() -> None:
    waits = [s for s in parse_protocol(STEPS_AS_HEADINGS).instrument
             if isinstance(s, IncubateStep)]
    assert [w.duration_s for w in waits] == [1800]


@pytest.mark.parametrize("text", [STEPS_AS_HEADINGS, OWN_KEYWORDS, NO_SETTINGS])
def test_blanking_keeps_every_offset(text: str) -> None:
    out = org_as_text(text)
    assert out != text and len(out) == len(text) and out.count("\n") == text.count("\n")


@pytest.mark.parametrize("text", [
    "* Wash\nWash 3 times.\n* Read\nTODO check the reader\n",  # Markdown-ish, one TODO in prose
    "** TODO 1) add 50 ul TMB\n",  # a single state word: no Org file shown
])
def test_what_is_no_org_file_stays(text: str) -> None:
    assert org_as_text(text) == text
