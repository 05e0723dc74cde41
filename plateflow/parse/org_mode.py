"""An Org-mode file: the state words, tags and planning lines of its headings are no steps.

An Org-mode protocol keeps each step as a heading with a state ("** TODO 1) 40 ul enzyme
into every well"), tags at the heading's end ("* TODO Plate run   :assay:"), planning lines
under it ("SCHEDULED: <2026-12-17 Thu 10:00>") and logged clocks ("CLOCK: [...]--[...] =>
0:35").  Left in, the state word was read as the liquid's name ("TODO 1)") and a clock's
"0:35" as a time.  :func:`org_as_text` blanks the state word (and a priority cookie
"[#A]"), the tags, the planning and clock lines and the "#+KEY:" of the file's settings,
and writes a deeper heading's stars ("** ", "*** ") as one star, the list item it reads as
(same length: spans and line numbers stay valid); the title of "#+TITLE:" stays as the
text's title.  A text is an Org file when at least two headings open with a state word, or
one does and a "#+KEY:" line or a property drawer is there.  The state words are Org's
(``lexicon/org_mode.yaml``) and those the file names in its "#+TODO:" line.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_SETTING = lazy_re(r"(?m)^#\+(?P<key>[A-Z_]+):[ \t]*(?P<value>.*)$", re.I)
_TODO_SETTING = lazy_re(r"(?m)^#\+(?:TODO|SEQ_TODO|TYP_TODO):(?P<words>.*)$", re.I)
_TAGS = lazy_re(r"(?m)^(?P<heading>\*+[ \t].*?)(?P<tags>[ \t]+:(?:[\w@#%]+:)+)[ \t]*$")
_STARS = lazy_re(r"(?m)^\*{2,}(?=[ \t])")
_DRAWER = lazy_re(r"(?m)^[ \t]*:PROPERTIES:[ \t]*$")


@cache
def _table() -> dict[str, list[str]]:
    return lexicon("org_mode.yaml")


def _keywords(text: str) -> list[str]:
    words = list(_table()["keywords"])
    for setting in _TODO_SETTING.finditer(text):
        words += [w.split("(")[0] for w in setting.group("words").split() if w != "|"]
    return sorted(set(words), key=len, reverse=True)


def _blank(text: str) -> str:
    return "".join(c if c == "\n" else " " for c in text)


def org_as_text(text: str) -> str:
    """``text`` without the Org-mode marks of its headings (module doc); ``text`` itself when
    it is no Org file."""
    if "* " not in text:
        return text
    keywords = "|".join(map(re.escape, _keywords(text)))
    state = re.compile(rf"(?m)^(?P<stars>\*+[ \t]+)(?P<state>(?:{keywords})[ \t]+"
                       r"(?:\[#[A-Za-z0-9]\][ \t]+)?)(?=\S)")
    states = list(state.finditer(text))
    if len(states) < 2 and not (states and (_SETTING.search(text) or _DRAWER.search(text))):
        return text
    chars = list(text)

    def blank(start: int, end: int) -> None:
        chars[start:end] = list(_blank(text[start:end]))

    for match in states:
        blank(*match.span("state"))
    for match in _STARS.finditer(text):
        # "** 1) 40 ul ...": a heading of any depth as the list item it reads as; Markdown
        # has no "**" item, and such lines ran together into one paragraph
        blank(match.start(), match.end() - 1)
    for match in _TAGS.finditer(text):
        blank(*match.span("tags"))
    planning = "|".join(map(re.escape, _table()["planning"]))
    for match in re.finditer(rf"(?m)^[ \t]*(?:[-+][ \t]+)?(?:{planning}):.*$", text):
        blank(*match.span())
    for match in _SETTING.finditer(text):
        if match.group("key").upper() == "TITLE":
            blank(match.start(), match.start("value"))  # the title stays the text's title
        else:
            blank(*match.span())
    return "".join(chars)
