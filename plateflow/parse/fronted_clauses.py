"""What stands before a clause's step: a fronted phrase ("After blocking, wash ...", "With
fresh tips for each column, the P300 dispenses ...", "After mixing column 10 throw away ...")
or a step's title over a verbless note ("Detect: 20 uL anti-IgG-HRP, 1 h RT").

A fronted phrase says when or how; the step is the clause after it.  :func:`split_fronted`
cuts the phrase off (the sentence reader keeps it as the step's prefix: a "when" it may
need).  :func:`titled_note` writes a titled note as the addition it is.
"""

from __future__ import annotations

import itertools
import re

from plateflow.parse.clauses import is_base_verb_start
from plateflow.parse.labware import is_labware
from plateflow.parse.lazy import lazy_re
from plateflow.parse.methods_prose import passive_main, when_prefix
from plateflow.parse.quantities import find_volumes
from plateflow.parse.read_patterns import _LEADING_SUB, _LEADING_SUB_BARE
from plateflow.parse.verbs import ACTIONS, clause_verb, lemma
from plateflow.parse.wells import line_wells

_WORD_START = lazy_re(r"(?<!\S)\S+")


def _object_then_verb(clause: str, at: int) -> int | None:
    """Where the step's verb starts after a fronted gerund's object of up to three words
    ("After mixing [column 10] throw away ..."), or None."""
    for word in itertools.islice(_WORD_START.finditer(clause, at), 1, 4):
        if is_base_verb_start(clause[word.start():]):
            return word.start()
    return None


def split_fronted(clause: str) -> tuple[str, str]:
    """(the fronted phrase, the clause of the step), or ("", ``clause``) when none fronts it."""
    # (a fronted phrase with its comma: the comma test first, the pattern needs one)
    sub = (_LEADING_SUB.match(clause) if "," in clause else None) or \
        _LEADING_SUB_BARE.match(clause)
    if sub is None:
        return "", clause
    rest = clause[sub.end():]
    if is_base_verb_start(rest):
        return sub.group("prefix"), rest
    if passive_main(sub.group("prefix"), rest):
        # "After blocking, plates were washed": the step is the passive main clause
        return when_prefix(sub.group("prefix")), rest
    said = clause_verb(rest)
    if said is not None and said.form == "subject":
        # "With fresh tips for each column, the P300 multi-channel dispenses ...": the robot
        # (or "you") says the step after the fronted phrase
        return sub.group("prefix"), rest
    if "," not in sub.group(0) and (verb_at := _object_then_verb(clause, sub.end())) is not None:
        # "After mixing column 10 throw away ...": the gerund's object, then the step
        return clause[:verb_at].strip(), clause[verb_at:]
    return "", clause


_TITLE_ONLY = frozenset({"read", "develop", "incubate", "wait", "shake", "mix"})
"""Kinds of a step's title verb that add no liquid themselves ("Detect:", "Develop:", "Mix:");
"Coat:", "Block:", "Stop:" keep their own kinds."""


def titled_note(clause: str, label: re.Match[str], sentence: str) -> str | None:
    """The addition a step's one-word title over a verbless note stands for, or None.

    "Detect: 20 uL anti-IgG-HRP, 1 h RT" -> "Add 20 uL anti-IgG-HRP, 1 h RT"; "Samples: 20 uL
    standards, blanks and samples" -> "Add 20 uL standards, blanks and samples" (read as the
    two clauses its comma made, the list lost its samples); a noun title names the liquid a
    note does not ("Conjugate: 100 uL, 1 h RT" -> "Add 100 uL Conjugate, 1 h RT").  Only the
    sentence's own title (not one a split made), never a labware's ("Washer:") or a wash's.
    """
    title = label.group("label").strip()
    low = title.lower()
    kind = ACTIONS.get(lemma(low) or "", "") if low.isalpha() else "-"
    if not (kind in _TITLE_ONLY or not kind and not is_labware(low) and "wash" not in low
            and "rins" not in low):
        return None
    rest = clause[label.end():]
    volumes = find_volumes(rest)
    if not volumes or rest[:volumes[0].start].strip() or not re.match(
            rf"[\W\d]*{re.escape(low)}\W*:", sentence.lower()):
        return None
    tail = rest[volumes[0].end:]
    if not kind and (not tail.strip() or tail.lstrip()[:1] in ",;(."):
        if line_wells(tail):
            return None  # "Calibrators: 15 µL, A1-B6": the reader's own name-volume-wells
        return f"Add {rest[:volumes[0].end]} {title}{tail}"  # the title is the liquid
    return f"Add {rest}"


__all__ = ["split_fronted", "titled_note"]
