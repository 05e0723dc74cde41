"""Kit procedures in German, French or Spanish, read by the same grammar as English.

:func:`text_language` decides a text's language from its marker words; :func:`to_english`
rewrites one sentence word by word with the table of ``lexicon/languages.yaml`` (verbs,
prepositions, units, plate words, common reagents) and turns decimal commas into points.
The source text and its spans are untouched: only the reader's copy is rewritten.
"""

from __future__ import annotations

import re
from collections import Counter
from functools import cache
from importlib import resources

from plateflow.yamlio import safe_load

_WORD = re.compile(r"[^\W\d_]+(?:'[^\W\d_]*)?")
_DECIMAL_COMMA = re.compile(r"(?<![\d,])(\d+),(\d{1,3})(?![\d,])")
_ELISION = re.compile(r"(?<![\w'])([dlDL])['’](?=[^\W\d_])")
"""French "d'étalon", "l'absorbance": the article or preposition as a word of its own."""
_NUMBER_SUFFIX = re.compile(r"(\d)\s*-\s*(?=[a-zäöüßéèàç])")
"""German "4-mal", "2-stündig": the number and its word apart."""


@cache
def _tables() -> dict[str, dict]:
    data = safe_load(
        resources.files("plateflow.parse").joinpath("lexicon/languages.yaml").read_text("utf-8"))
    tables = {}
    for lang, table in data.items():
        words = {" ".join(_ELISION.sub(r"\1' ", k.lower()).split()): ("" if v is None else str(v))
                 for k, v in table["words"].items()}
        phrases = sorted(words, key=len, reverse=True)
        alternation = "|".join(r"\s+".join(map(re.escape, p.split())) for p in phrases)
        tables[lang] = {
            "markers": frozenset(table["markers"]),
            "decimal_comma": bool(table.get("decimal_comma")),
            "words": words,
            "pattern": re.compile(rf"(?<![\w'-])(?:{alternation})(?![\w])", re.I),
        }
    return tables


_ENGLISH = frozenset({"the", "and", "to", "of", "each", "well", "wells", "with", "for", "add",
                      "at", "plate", "minutes", "incubate", "wash"})


def text_language(text: str) -> str:
    """``"de"``, ``"fr"``, ``"es"`` when the text is mostly in that language, else ``"en"``."""
    head = text[:6000]
    # lower-case first (one call, not one per word); "İ" lower-cases to two characters
    counts = Counter(_WORD.findall(head.lower()) if "İ" not in head else
                     (w.lower() for w in _WORD.findall(head)))
    english = sum(counts[w] for w in _ENGLISH)
    best, score = "en", english
    for lang, table in _tables().items():
        hits = sum(counts[w] for w in table["markers"])
        if hits > score and hits >= 3:
            best, score = lang, hits
    return best


def to_english(sentence: str, lang: str) -> str:
    """``sentence`` rewritten into the reader's English (unchanged for ``"en"``)."""
    table = _tables().get(lang)
    if table is None:
        return sentence
    if table["decimal_comma"]:
        sentence = _DECIMAL_COMMA.sub(r"\1.\2", sentence)
    sentence = _NUMBER_SUFFIX.sub(r"\1 ", _ELISION.sub(r"\1' ", sentence))
    words = table["words"]

    def swap(match: re.Match) -> str:
        word = words[" ".join(match.group(0).lower().split())]
        first = match.start() == 0 and match.group(0)[:1].isupper()  # German nouns: no
        return word[:1].upper() + word[1:] if first and word else word

    return " ".join(table["pattern"].sub(swap, sentence).split())
