"""A chat thread pasted as the protocol: the senders and clocks that open its messages are no
words of the steps, and a question message is no step.  Threads written for these tests."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, ReadStep, WashStep
from plateflow.parse import parse_protocol
from plateflow.parse.message_threads import blank_message_heads

NAME_THEN_CLOCK = """Chat with Priya                       Wed 3 Mar

Priya 14:02   hey, can you finish the IL-6 plate? I have to leave
Tom 14:03     sure, where are you at
Priya 14:05   capture done + blocked. next: 100ul sample per well,
              2h at room temp on the shaker
Priya 14:06   then wash 3x 300ul
Tom 14:07     and 100ul detection antibody after that?
Priya 14:08   yes, 100ul biotin detection antibody, 1h RT
Priya 14:09   read at 450 nm when it's blue
"""

CLOCK_THEN_NAME = """[09:14] Lena: plate is in the washer now
[09:15] Marc: wash 4x 250 ul PBST
[09:16] Lena: then 50 ul TMB per well, 20 min dark
[09:18] Marc: 50 ul stop solution to every well
[09:19] Lena: read 450 please
"""

DATED = """12/04/2027, 10:01 - Ana: add 40 ul enzyme mix to each well
12/04/2027, 10:02 - Ben: 40 or 50 ul?
12/04/2027, 10:03 - Ana: 40. then 10 ul substrate to each well
12/04/2027, 10:05 - Ben: read fluorescence ex 485 em 520
"""


def _doses(text: str) -> list[tuple[str, float]]:
    return [(s.reagent.lower(), s.volume_ul) for s in parse_protocol(text).instrument
            if isinstance(s, DispenseStep)]


def test_sender_then_clock_heads_leave_the_steps() -> None:
    steps = parse_protocol(NAME_THEN_CLOCK).instrument
    doses = [(s.reagent.lower(), s.volume_ul) for s in steps if isinstance(s, DispenseStep)]
    assert doses[0] == ("sample", 100)
    assert all("priya" not in r and "tom" not in r and "14:" not in r for r, _ in doses)
    assert [(w.repeats, w.volume_ul) for w in steps if isinstance(w, WashStep)] == [(3, 300)]
    assert any(isinstance(s, ReadStep) and s.wavelength_nm == 450 for s in steps)


def test_clock_then_sender_heads_leave_the_steps() -> None:
    doses = _doses(CLOCK_THEN_NAME)
    assert [v for _, v in doses] == [50, 50]
    assert "tmb" in doses[0][0] and "stop" in doses[1][0]
    assert all("lena" not in r and "marc" not in r for r, _ in doses)


def test_a_question_message_is_no_step() -> None:
    # "40 or 50 ul?" asks; the answer "40." and the message after it say the step
    assert [v for _, v in _doses(DATED)] == [40, 10]


@pytest.mark.parametrize("text", [NAME_THEN_CLOCK, CLOCK_THEN_NAME, DATED])
def test_blanking_keeps_every_offset(text: str) -> None:
    out = blank_message_heads(text)
    assert out != text
    assert len(out) == len(text) and out.count("\n") == text.count("\n")


@pytest.mark.parametrize("text", [
    # a notebook's day and clock: no sender
    "Mon 09:00   seeded cells\nMon 14:00   medium change\nTue 09:00   add 10 ul drug\n",
    # each name once: a rota, no conversation
    "Ana 08:00  plate 1\nBen 09:00  plate 2\nCai 10:00  plate 3\n",
    # the clocks go back: no thread in time order
    "Ana 10:00   add 50 ul\nBen 09:00   wash\nAna 08:00   read\n",
])
def test_what_is_no_thread_stays_as_written(text: str) -> None:
    assert blank_message_heads(text) == text
