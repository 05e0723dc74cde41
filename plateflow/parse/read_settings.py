"""Reader settings beside a read ("bottom read", "gain 60", "25 flashes", "focal height 7 mm").

A :class:`~plateflow.model.protocol.ReadStep` holds the mode and the wavelengths only; the
other settings of the reader (``lexicon/read_settings.yaml``) become one warning on the read
so that the person sets them on the instrument; they are never dropped without a word.
"""

from __future__ import annotations

import re
from functools import cache
from importlib import resources

from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.yamlio import safe_load  # cached: a JSON copy read back, not YAML

_GAP = r"[\s-]+"  # words of a phrase stand apart by spaces or hyphens


@cache
def _settings_re() -> re.Pattern[str]:
    data = safe_load(resources.files("plateflow.parse").joinpath(
        "lexicon/read_settings.yaml").read_text("utf-8"))
    plain, numbered = (phrase_alternation(data[key], gap=_GAP) for key in ("phrases", "numbered"))
    number = r"\d+(?:[.,]\d+)?\s*(?:%|ms|µs|us|mm|nm)?"
    return re_compile(
        rf"(?<!\w)(?:(?:{plain})|(?:{numbered})\s*[:=]?\s*(?:of\s+|at\s+)?{number}|"
        rf"{number}\s*(?:{numbered}))(?!\w)", re.I)


def read_settings(text: str) -> list[str]:
    """The reader settings ``text`` states, in order, as written."""
    found: list[str] = []
    for match in _settings_re().finditer(text):
        setting = re.sub(r"\s+", " ", match.group(0).strip())
        if setting.lower() not in (f.lower() for f in found):
            found.append(setting)
    return found


def settings_warning(text: str) -> str | None:
    """One warning naming the reader settings of ``text``, or None when it states none."""
    found = read_settings(text)
    if not found:
        return None
    return (f"reader settings kept as a note, set them on the reader: {', '.join(found)}")


@cache
def _label_re() -> re.Pattern[str]:
    data = safe_load(resources.files("plateflow.parse").joinpath(
        "lexicon/read_settings.yaml").read_text("utf-8"))
    labels = phrase_alternation(data["labels"], gap=_GAP)
    return re_compile(rf"^\s*(?:{labels})\b[^:.;]{{0,30}}:", re.I)


def is_settings_label(text: str) -> bool:
    """``text`` opens with a label of the reader's settings ("Reader settings requested: ..."):
    the settings of a read stated elsewhere, no read of its own."""
    return "settings" in text[:60].lower() and bool(_label_re().match(text))
