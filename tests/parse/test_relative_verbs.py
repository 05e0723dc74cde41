"""Relative clauses in stretches of a sentence (plateflow.parse.relative_verbs): the answer of
a search of the whole stretch, read from the first place a match can start."""

from __future__ import annotations

import contextlib
import time

from hypothesis import given, settings
from hypothesis import strategies as st

from plateflow.errors import InputError
from plateflow.parse import parse_protocol
from plateflow.parse.relative_verbs import RELATIVE_VERB, RelativeVerbs

_PIECES = st.sampled_from(["that", "THAT", "which", "Who", "thathat", "xthat", "_who",
                           " lyses", " blocks", " gently mixes", " wells", " and ", "; ",
                           ", ", "İ", "whİch", "\u212a", " ", "s", "é", "1"])


@settings(max_examples=800, deadline=None, derandomize=True)
@given(pieces=st.lists(_PIECES, max_size=14), data=st.data())
def test_between_is_the_search_of_the_stretch(pieces: list[str], data: st.DataObject) -> None:
    text = "".join(pieces)
    begin = data.draw(st.integers(0, len(text)), label="begin")
    end = data.draw(st.integers(begin, len(text)), label="end")
    relatives = RelativeVerbs(text)
    assert relatives.between(begin, end) == bool(RELATIVE_VERB.search(text[begin:end]))
    assert relatives.between(0, len(text)) == bool(RELATIVE_VERB.search(text))


def test_examples() -> None:
    text = "Add a reagent that lyses the cells and blocks X; wells"
    relatives = RelativeVerbs(text)
    assert relatives.between(0, text.index(" and"))
    assert not relatives.between(text.index("the cells"), len(text))
    assert not RelativeVerbs("athat lyses").between(0, 11)  # no word start: no "\b"
    assert RelativeVerbs("athat lyses").between(1, 11)  # the stretch starts at the word


def _cpu(text: str) -> float:
    start = time.process_time()
    with contextlib.suppress(InputError):  # (no step in it: refused, after the reading)
        parse_protocol(text)
    return time.process_time() - start


def test_a_long_uncut_sentence_of_separators_is_linear() -> None:
    """';wells' lines join into one sentence never cut: each separator searched the clause
    from its start again (50 kB took seconds, 10 x the text 55 x the time)."""
    unit = ";wells \n"
    small, large = (unit * 625)[:5000], (unit * 6250)[:50000]
    _cpu(small)
    t_small = min(_cpu(small) for _ in range(3))
    t_large = min(_cpu(large) for _ in range(2))
    assert t_large <= max(20 * t_small, 0.05), (t_small, t_large)
