"""Inline clean-up of one sentence: markup, quotes, odd spaces and glued words.

Real protocol text arrives as markdown, reStructuredText or PDF/HTML extractions in
which words are sometimes glued together ("theplate", "bindingELISA",
"substrateand").  :func:`clean_inline` removes markup and splits such glue so the
verb and noun rules see ordinary words; spans keep pointing at the original text.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Callable
from functools import cache

from plateflow.parse.alternation import trie_alternation
from plateflow.parse.dehyphen import dehyphenate
from plateflow.parse.gate import folded, gated
from plateflow.parse.lazy import LazyPattern, lazy_re
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon
from plateflow.parse.line_series import series_as_ranges

_MD_LINK = lazy_re(r"\[([^\]]{0,300})\]\([^)\s]{0,500}\)")
"""A markdown link, its text kept; both parts bounded so that unclosed ones stay linear."""
_RST_LINK = lazy_re(r"`([^`<]*?)\s*<[^>`]{0,300}>`_{1,2}")
_URL = lazy_re(r"https?://\S+|www\.\S+")
_EMPHASIS = lazy_re(r"(\*\*|__|\*|`{1,3})(?=\S)(.{1,120}?)(?<=\S)\1")
"""Markdown emphasis. Its span is bounded: unbounded, a line of '*' after spaces made every
star scan to the end of the line (quadratic)."""
_UNDERSCORE = lazy_re(r"(?<![\w_])_(?=\S)([^_]+?)(?<=\S)_(?![\w_])")
_STRAY_MARK = lazy_re(r"(?<![\w*])\*+|\*+(?![\w*])|`+")
_HTML = lazy_re(r"</?[a-zA-Z][^>]{0,40}>")
_INLINE_TAG = lazy_re(r"</?(?:sub|sup|i|b|em|strong|small|span)>", re.I)
"""Tags inside a word ("H<sub>2</sub>SO<sub>4</sub>"): removed without a space."""
_CAMEL_GLUE = lazy_re(r"(?<=[a-z]{3})(?=[A-Z](?:[a-z]{2}|[A-Z]{2}))")
_CAMEL_POINT = lazy_re(r"[A-Z](?<=[a-z]{3}[A-Z])(?:[a-z]{2}|[A-Z]{2})")
"""Whether a text has a camel point at all (a search of _CAMEL_GLUE finds one exactly when
this finds one): it starts with its capital, so the search skips the lower-case letters."""
_CAMEL_RUN = lazy_re(r"(?<![A-Za-z])[A-Za-z]*?[a-z]{3}[A-Z](?:[a-z]{2}|[A-Z]{2})[A-Za-z]*")
"""One maximal run of letters that holds a camel point (the replacement is called for these
runs only, not for every word).  Entered only where a run starts, and the lazy repeat looks
at each letter of the run once: linear (a pattern that looked for the camel point inside
``[A-Za-z]*`` from every letter took quadratic time)."""
_RST_MATH = lazy_re(r":math:`([^`]*)`(?:\\ )?")
_MATH_SYMBOLS = {"\\mu": "µ", "^{\\circ}": "°", "\\circ": "°", "^\\circ": "°", "\\times": "x",
                 "\\pm": "±", "\\le": "≤", "\\ge": "≥", "\\degree": "°"}
_LIGATURE_GAP = lazy_re(r"(?<![A-Za-z])(f[il]|ff[il]?)\s(?=[a-z]{2,})")
"""PDF text splits words at a lost fi/fl ligature: "fi nal volume", "fl uorometer"."""
_OCR_MICRO = lazy_re(r"(?<=\d)\s?[\^|](?=[lL]\b)")
_LOST_MICRO = lazy_re(r"(?<=\d)[ \t\u00a0]{2,}(?=[lL](?![A-Za-z]))")
_DIGIT_GLUE = gated(
    r"(?<=\d[xX])(?=[A-Z][a-z])|(?<=\d[xX×])(?=\d+(?:[.,]\d+)?\s*(?:µ|μ|u|m)?[lL]\b)", (),
    probes=(r"\d[x×]",))
"""Glue after a count: "3xPBS", and "4x200ul" (four times 200 µL: the count, then the volume)."""
_TOLERANCE = lazy_re(
    r"(?<![\d.,])(\d+(?:[.,]\d+)?)\s*(?:±|\+\s?/\s?-|\+-)\s*\d+(?:[.,]\d+)?(?![\d.,])"
    r"(?!\s*(?:seconds?|secs?|s|minutes?|mins?|min|hours?|hrs?|h|days?)\b)")
"""A value with its tolerance, "500 ± 50 rpm", "37 +/- 1 °C": the value is what is meant.
(Entered only at the start of a number, so a long run of digits is scanned once.)  A time's
tolerance stays ("25 ± 5 min"): the time is the range it allows (parse/durations.py)."""
_QUOTED_LINE = lazy_re(r"\n[ \t]*(?:>[ \t]*)+")
"""The quote marks that open each line of a quoted e-mail ("... A1 -> E1,\n>   B1 -> F1"):
no part of the sentence that goes on there."""
_SPACES = lazy_re(r"[ \t\u00a0\u2000-\u200a\u202f\u205f\u3000]+")
_LOW_CONTROL = lazy_re(r"[\x00-\x1f]")
"""A character below the space (what ``c < " "`` tests, in one scan)."""
_ODD_SPACE = lazy_re(r"[\t\u00a0\u2000-\u200a\u202f\u205f\u3000]")
"""A member of _SPACES other than the plain space."""
_ZERO_WIDTH = lazy_re(r"[\u200b-\u200f\u061c\ufeff\u202a-\u202e\u2066-\u2069]")
"""Zero-width characters and direction marks: invisible, so removed (the model refuses
direction marks in a name, plateflow/model/names.py)."""
_CONTROL = lazy_re(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\u2028\u2029\ud800-\udfff]")
"""Controls, line/paragraph separators and lone surrogates: no sentence needs them, and
the model refuses them in a name; each reads as a space."""

_QUOTES = str.maketrans({"‘": "'", "’": "'", "‚": "'", "“": '"', "”": '"', "„": '"', "´": "'",
                         "`": "'"})
_QUOTE_CHARS = lazy_re("[" + "".join(map(chr, _QUOTES)) + "]")

GLUE_WORDS = (
    "and", "the", "of", "to", "in", "for", "with", "per", "not", "should", "from", "well",
    "plate", "tube", "buffer", "into", "each", "all", "will", "can",
)
"""Short words that PDF extraction most often glues onto a neighbour."""

_REAL_COMPOUNDS = frozenset({
    "within", "without", "into", "onto", "upon", "cannot", "another", "inside", "outside",
    "become", "before", "beforehand", "afterwards", "therefore", "however", "together",
    "overnight", "microplate", "microwell", "microwells", "wellplate", "withdraw", "toward",
    "towards", "forward", "thereof", "therein", "undo", "often", "indoor", "inform", "infor",
    "instead", "intend", "invert", "intent", "income", "inwards", "atop", "alone", "along",
    "awell", "tothe", "notable", "nothing", "tobe", "anon", "attach", "attain",
    "forthe", "forego", "bottle", "format", "formula", "forming", "inset", "indicate",
    "anti", "antibody", "antibodies", "ona", "plateau", "platelet", "platelets", "canopy",
    "seal", "isotype", "isolate", "island", "area", "arena", "awash", "onset", "ongoing",
    "overall", "notice", "prepare", "compare", "protein", "install", "recall", "mountain",
    "american", "toucan", "pelican", "standby", "nearby", "hereto", "potato", "tomato",
    "photo", "insoluble", "incomplete", "inactive", "inactivated", "indirect", "invalid",
    "eachother", "allotment", "tubeless", "template", "withhold", "withstand", "notwithstanding",
})


@cache
def _spelling() -> tuple[re.Pattern[str], dict[str, str], LazyPattern]:
    table = lexicon("spelling.yaml")
    words = {k.lower(): v for k, v in table.items() if v}
    pattern = re_compile(r"(?<![\w-])(?:" + "|".join(map(re.escape, sorted(words, key=len,
                                                                            reverse=True)))
                         + r")(?![\w-])", re.I)
    # any of the words anywhere in the lower-cased text: one search in C (with its start set,
    # plateflow.parse.first_chars) instead of one substring test per word
    # (a trie: a place where no misspelling starts costs one test, not one per word)
    anywhere = lazy_re(trie_alternation(words, gap=None))
    return pattern, words, anywhere


def correct_spelling(text: str) -> str:
    """Known misspellings ("Adde", "standarts") replaced by their words (lexicon/spelling.yaml)."""
    pattern, words, anywhere = _spelling()
    low = folded(text)
    if low is not None and anywhere.search(low) is None:
        return text  # no misspelling occurs in the text at all (the common case)

    def fix(match: re.Match) -> str:
        word = words[match.group(0).lower()]
        return word[:1].upper() + word[1:] if match.group(0)[:1].isupper() else word

    return pattern.sub(fix, text)


class Vocabulary(Counter):
    """Lower-case word counts of one text, and the glue split of each long word asked so far
    (the same words come back sentence after sentence; most split into nothing)."""

    def __init__(self, words: list[str]) -> None:
        super().__init__(words)
        self.glue_splits: dict[str, str] = {}


def vocabulary(text: str) -> Vocabulary:
    """Lower-case word counts of a whole text, used to recognize glued words."""
    return Vocabulary(_LOWER_WORD.findall(text.lower()))


_LOWER_WORD = lazy_re(r"[a-z]+")
"""(A lazy pattern: it gets the start set re gives no repeat, plateflow.parse.first_chars.)"""


_GLUE_HEADS = tuple(glue for glue in GLUE_WORDS if len(glue) >= 3)
_LONG_WORD = lazy_re(r"[A-Za-z]{6,}")


def _split_glued(word: str, vocab: Counter[str]) -> str:
    low = word.lower()
    if len(low) < 6 or low in _REAL_COMPOUNDS or vocab.get(low, 0) > 1:
        return word
    if not low.endswith(GLUE_WORDS) and not low.startswith(_GLUE_HEADS):
        return word  # no glue word at either end: nothing to split
    for glue in GLUE_WORDS:
        if low.endswith(glue) and len(low) - len(glue) >= 3:
            head = low[: -len(glue)]
            if vocab.get(head, 0) >= 1:
                cut = len(word) - len(glue)
                return f"{word[:cut]} {word[cut:]}"
        if len(glue) >= 3 and low.startswith(glue) and len(low) - len(glue) >= 3:
            tail = low[len(glue):]
            if vocab.get(tail, 0) >= 1:
                cut = len(glue)
                return f"{word[:cut]} {word[cut:]}"
    return word


def _glue_splitter(vocab: Counter[str]) -> Callable[[re.Match], str]:
    """The replacement of each long word for ``vocab``'s text (remembered in a
    :class:`Vocabulary`)."""
    known: dict[str, str] = vocab.glue_splits if isinstance(vocab, Vocabulary) else {}

    def split(match: re.Match) -> str:
        word = match.group(0)
        done = known.get(word)
        if done is None:
            done = known[word] = _split_glued(word, vocab)
        return done
    return split


def _split_long_words(text: str, vocab: Counter[str]) -> str:
    """``text`` with its glued long words split (see :func:`_split_glued`).

    Most sentences have no glued word: their long words are looked up in a list (one C call),
    and only a sentence with a word that splits pays a substitution, whose callback per word
    cost more than the lookups."""
    words = _LONG_WORD.findall(text)
    if not words:
        return text
    known: dict[str, str] = vocab.glue_splits if isinstance(vocab, Vocabulary) else {}
    for word in words:
        done = known.get(word)
        if done is None:
            done = known[word] = _split_glued(word, vocab)
        if done != word:
            return _LONG_WORD.sub(_glue_splitter(vocab), text)  # (the same matches, in order)
    return text


def _math(match: re.Match) -> str:
    body = match.group(1)
    for source, symbol in _MATH_SYMBOLS.items():
        body = body.replace(source, symbol)
    return body.replace("{", "").replace("}", "").replace("\\", "")


def _micro(text: str) -> str:
    """The µ of a volume that extraction lost or mangled: ``100 ^L``, ``100 |L``, ``100  l``.

    PDF/OCR text often maps the micro sign to ``^`` or ``|`` or drops it and leaves
    its space ("200  l"); a per-well volume in litres is impossible, so these are µL.
    """
    if "^" in text or "|" in text:
        text = _OCR_MICRO.sub(" µ", text)
    if "  " in text or "\u00a0" in text:
        text = _LOST_MICRO.sub(" µ", text)
    return text


def _split_camel(text: str, vocab: Counter[str] | None) -> str:
    """Split glued "substrateAnd" but keep names written in camel case ("PicoGreen").

    A camel-case word the text uses more than once is a product or reagent name.
    """
    def split(match: re.Match) -> str:
        word = match.group(0)
        if len(word) < 6 or not _CAMEL_POINT.search(word):
            return word
        if vocab is not None and vocab.get(word.lower(), 0) > 1:
            return word
        return _CAMEL_GLUE.sub(" ", word)

    if not _CAMEL_POINT.search(text):
        return text
    return _CAMEL_RUN.sub(split, text)


_FIELD_LINE = lazy_re(r"(?<=[\w)\]%])(?=[ \t]*\n[ \t]*[A-Z][A-Za-z]{1,15}(?:[ -][A-Za-z]{1,15})?"
                      r"[ \t]*:[ \t]*[A-Za-z\d])")
"""The end of a line before a labelled field ("Kinetic: run 30 min" over "Read: Fluorescence"):
an instrument method's fields, one a line, are parts of one list item; joined with a comma
they stay apart, as the reader reads "..., Read: ..." but not "... Read: ..."."""


def clean_inline(text: str, vocab: Counter[str] | None = None) -> str:
    """Plain text of one sentence: markup removed, quotes and spaces normalized, glue split."""
    if not text.isascii() or _LOW_CONTROL.search(text):
        text = _CONTROL.sub(" ", _ZERO_WIDTH.sub("", text))
    if ":math:" in text:
        text = _RST_MATH.sub(_math, text)
    text = _micro(text)
    if " f" in text:
        text = _LIGATURE_GAP.sub(r"\1", text)
    if "`" in text:
        text = _RST_LINK.sub(r"\1", text)
    if "](" in text:
        text = _MD_LINK.sub(r"\1", text)
    if "http" in text or "www." in text:
        text = _URL.sub("", text)
    if "<" in text:
        text = _HTML.sub(" ", _INLINE_TAG.sub("", text))
    if "&" in text and ";" in text:
        import html  # here: its table of entities is ~5 ms of a start that never needs it

        text = html.unescape(text)  # "37&deg;C", "&micro;L" from web pages
    if "*" in text or "_" in text or "`" in text:
        for _ in range(2):
            text = _EMPHASIS.sub(r"\2", text)
        if "_" in text:
            text = _UNDERSCORE.sub(r"\1", text)
        text = _STRAY_MARK.sub("", text)
    if _QUOTE_CHARS.search(text):  # translate looks up every character: only where needed
        text = text.translate(_QUOTES)
    text = correct_spelling(text)
    if "±" in text or "+/" in text or "+-" in text:
        text = _TOLERANCE.sub(r"\1", text)
    text = _split_camel(text, vocab)
    text = _DIGIT_GLUE.sub(" ", text)
    if vocab is not None:
        text = _split_long_words(text, vocab)
    if "-" in text:
        text = dehyphenate(text, vocab)  # "incu-" + "bate": a PDF's line-end hyphen
    if "..." in text or "…" in text:
        text = series_as_ranges(text)  # "columns 2, 3, ... 11": one range, no commas
    if "\n" in text and ">" in text:
        text = _QUOTED_LINE.sub("\n", text)  # a quoted e-mail's sentence over two lines
    if "\n" in text and ":" in text:
        text = _FIELD_LINE.sub(",", text)  # "interval 1 min\n  Read: ...": a field of its own
    text = text.replace("\n", " ").replace("\r", " ")
    if "  " in text or _ODD_SPACE.search(text):  # else the collapse would change nothing
        text = _SPACES.sub(" ", text)
    return text.strip()
