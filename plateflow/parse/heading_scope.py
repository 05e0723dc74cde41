"""Where a preparation heading with an indented body ends: at the first line back at the
heading's own margin.

    Buffers (make the day before, store 4 C):
      Citrate buffer  0.1 M Na-citrate pH 4.8
      Stop            0.5 M NaOH
    Serum: thaw on ice ...

    1. Load 50 µL per well ...

The indentation shows what the heading covers: the buffers' lines, not the numbered
procedure below them.  Without a later heading the preparation heading stayed in force to
the end of the text, and the waits and the read of the procedure were read as bench work.
Only a preparation heading (``section_kind`` "manual") is ended so; a heading whose body is
not indented ends where it always did (at the next heading).
"""

from __future__ import annotations

from plateflow.parse.sections import section_kind
from plateflow.parse.sentences import Segmented


def _margin(line: str) -> int:
    return len(line) - len(line.lstrip(" \t"))


def end_indented_preparation(segmented: Segmented, text: str) -> None:
    """Give the sentences after an indented preparation body no heading (in place)."""
    lines = text.split("\n")
    for number, heading in list(segmented.headings):
        if not heading or section_kind(heading) != "manual" or number > len(lines):
            continue
        own = lines[number - 1]
        if not own.rstrip().endswith(":"):
            continue  # a heading line of its own ("Buffers:"), not "Wash buffer: 1x PBS"
        body = [n for n in range(number, len(lines)) if lines[n].strip()]
        if not body or _margin(lines[body[0]]) <= _margin(own):
            continue  # the heading's lines are not indented: nothing shows where it ends
        end = next((n + 1 for n in body if _margin(lines[n]) <= _margin(own)), None)
        if end is None:
            continue
        later = [n for n, _ in segmented.headings if n > number]
        if later and later[0] <= end:
            continue  # the next heading ends it first
        stop = later[0] if later else len(lines) + 1
        for sentence in segmented.sentences:
            if end <= sentence.line < stop and sentence.heading == heading:
                sentence.heading = ""
        segmented.headings.append((end, ""))
        segmented.headings.sort(key=lambda pair: pair[0])


__all__ = ["end_indented_preparation"]
