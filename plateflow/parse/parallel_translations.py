"""A bilingual insert says each step twice: "Pipette 100 µL buffer into B1-G3." and, under it,
"100 µL Puffer in B1-G3 pipettieren."  The second sentence is the first one's translation, not
a second step, so it is blanked (spaces: the spans stay) and the text is read in its language.

A sentence is a translation when, in the same list item or paragraph, it follows (or stands
before) a sentence of the text's language with the same numbers (volumes, times, wells, the
same count of each) and its words are mostly the other language's (the words of
``lexicon/languages_*.yaml``) while the other sentence's are not.  A sentence right after a
blanked one with no word of the text's language goes with it ("... dann B nach C usw. / bis
Reihe G.").  A text in one language, or two languages that do not say the same numbers, is
unchanged; so is "English / Deutsch" said on one line (a heading, a material: no step twice).
"""

from __future__ import annotations

from collections import Counter
from functools import cache

from plateflow.parse.language import _ENGLISH, _data, head_counts, text_language
from plateflow.parse.lazy import lazy_re

_WORD = lazy_re(r"[^\W\d_]+")
_NUMBER = lazy_re(r"\d+(?:[.,]\d+)?")
_UNIT = lazy_re(
    r"(?P<item>\n[ \t]*\n\s*|\n(?=[ \t]*(?:\d{1,2}[.)]|[-*•]|\(\d)))|(?<=[.!?])\s+(?=\S)")
"""Where a sentence ends: at a blank line or before the next list item (both end an item),
or after its full stop (which does not)."""
_MARK = lazy_re(r"^\s*(?:\d{1,2}[.)]|\(\d{1,2}\)|[-*•])\s+")
"""A list item's mark: its number is no number the sentence says."""
_MIN_WORDS = 4
"""A second language's words the text must hold at all before its sentences are compared."""


@cache
def _english_words() -> frozenset[str]:
    """Every word of the tables' English sides: a word spelled the same in English ("in",
    "of", "medium", "is") says nothing of which language a sentence is in."""
    words: set[str] = set()
    for table in _data().values():
        entries = table["words"]
        for value in entries.values() if isinstance(entries, dict) else ():
            words.update(str(value).lower().split())
    return frozenset(words)


@cache
def _vocabulary(lang: str) -> frozenset[str]:
    """The one-word entries and marker words of ``lang``'s table ("pipettieren", "reihe"),
    less the words English spells the same way."""
    if lang == "en":
        return _ENGLISH
    table = _data()[lang]
    words = {str(k).lower() for k in table["words"] if " " not in str(k)}
    return frozenset((words | {str(m).lower() for m in table["markers"]}) - _english_words())


def _numbers(text: str) -> Counter[str]:
    return Counter(n.replace(",", ".") for n in _NUMBER.findall(_MARK.sub("", text, count=1)))


def _counts(text: str, main: frozenset[str], other: frozenset[str]) -> tuple[int, int]:
    words = [w.lower() for w in _WORD.findall(text)]
    return sum(w in main for w in words), sum(w in other for w in words)


def _second_language(text: str, main: str, counts: Counter[str]) -> str | None:
    """The language besides ``main`` with the most words in ``text``, if it has enough."""
    langs = ["en"] if main != "en" else list(_data())
    best, hits = None, _MIN_WORDS - 1
    for lang in langs:
        found = sum(n for w, n in counts.items() if w in _vocabulary(lang))
        if found > hits:
            best, hits = lang, found
    return best


def _units(text: str) -> list[tuple[int, int, bool]]:
    """Each sentence's (start, end, opens an item) over ``text``."""
    units = []
    start, opens = 0, True
    for cut in _UNIT.finditer(text):
        if cut.start() > start:
            units.append((start, cut.start(), opens))
            opens = False
        start = cut.end()
        opens = opens or cut.group("item") is not None
    if start < len(text):
        units.append((start, len(text), opens))
    return units


def blank_parallel_translations(text: str) -> str:
    """``text`` with each sentence that repeats the one beside it in a second language
    blanked (spaces, newlines kept); other text unchanged."""
    counts = head_counts(text)
    main = text_language(text, counts)
    other = _second_language(text, main, counts)
    if other is None:
        return text
    main_words, other_words = _vocabulary(main), _vocabulary(other)
    units = _units(text)
    said = [_counts(text[a:b], main_words, other_words) for a, b, _ in units]
    blank: set[int] = set()
    for index in range(1, len(units)):
        a, b, opens = units[index]
        if opens:
            continue
        pa, pb, _ = units[index - 1]
        (m_now, o_now), (m_before, o_before) = said[index], said[index - 1]
        if index - 1 in blank:
            if m_now == 0 and o_now > 0:
                blank.add(index)  # the translation goes on ("bis Reihe G.")
            continue
        numbers = _numbers(text[a:b])
        if not numbers or numbers != _numbers(text[pa:pb]):
            continue
        if o_now > m_now and m_before >= o_before:
            blank.add(index)  # the translation follows
        elif o_before > m_before and m_now >= o_now:
            blank.add(index - 1)  # the translation stands first
    if not blank:
        return text
    chars = list(text)
    for index in blank:
        a, b, _ = units[index]
        for at in range(a, b):
            if chars[at] not in "\n":
                chars[at] = " "
    return "".join(chars)
