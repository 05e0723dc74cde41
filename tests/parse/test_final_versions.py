"""A thread that works a procedure out and ends in the agreed list: only that list is read
(issue 13, duplicated procedures)."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep
from plateflow.parse import parse_protocol
from plateflow.parse.final_versions import drafts_before_final_list

_FINAL = ("1. Add 30 ul of sample to each well.\n"
          "2. Add 150 ul of the substrate to each well.\n"
          "3. Incubate 20 min at 37 C.\n"
          "4. Read at 405 nm.\n")

_THREADS = [
    ("Re: phosphatase plate assay\n\nMaya wrote:\n> how do I run it in a plate?\n\n"
     "Tom: roughly\n1. Add 50 ul of sample to each well.\n2. Add 200 ul of substrate.\n"
     "3. Read at 405 nm every minute.\n\nMaya: our wells hold 200 ul at most, and 50 ul is "
     "too much sample.\n\nTom: fine, then 30 ul sample and 150 ul substrate, and an endpoint "
     "after 20 min.\nRevised procedure (use this one):\n"),
    ("Forum: pNPP in 96 wells?\n\nAnswer: Try this:\n- 60 ul sample per well\n"
     "- 100 ul substrate per well\n- 1 h at 37 C, then read at 405 nm\n\nEdit after comments "
     "- updated protocol below\n"),
    ("chat export\nuser: steps for the pNPP assay?\nbot: Sure:\n a) Add 20 ul sample per well.\n"
     " b) Add 250 ul substrate per well.\n c) Incubate 45 min at 25 C.\nuser: less volume please"
     "\nbot: OK, the settled version of the steps:\n"),
]


@pytest.mark.parametrize("thread", _THREADS)
def test_only_the_agreed_list_is_read(thread):
    steps = parse_protocol(thread + _FINAL).instrument
    assert [type(s) for s in steps] == [DispenseStep, DispenseStep, IncubateStep, ReadStep]
    assert [s.volume_ul for s in steps if isinstance(s, DispenseStep)] == [30, 150]
    assert steps[2].duration_s == 1200


@pytest.mark.parametrize("text", [
    # "Final steps:" closes one procedure; nothing is a draft
    "ELISA\n1. Add 100 ul sample to each well.\n2. Incubate 1 h.\n"
    "Final steps:\n3. Add 100 ul TMB to each well.\n4. Read at 450 nm.\n",
    # an announced list with no list above it: the one version there is
    "Notes from the meeting\nWe talked it over.\nHere are the agreed steps:\n" + _FINAL,
    # an announcement with no list after it
    "1. Add 30 ul sample.\n2. Add 150 ul substrate.\nThe revised protocol will follow next week.\n",
])
def test_a_text_with_one_version_is_unchanged(text):
    assert drafts_before_final_list(text) == text
