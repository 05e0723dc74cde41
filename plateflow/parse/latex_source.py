"""A methods section pasted as LaTeX source, read as the prose it typesets.

A manuscript's methods come as ``.tex``: "\\SI{140}{\\micro\\litre} of buffer~A" for 140 µL of
buffer A, "25\\,\\textdegree C" for 25 °C, "% NOTE to coauthors" comments, ``\\cite{..}`` and an
``equation`` environment.  The readers find no volume in "\\SI{140}{\\micro\\litre}" and no
temperature in "\\textdegree C", so such a source read as no plate step at all.  A text with
LaTeX's signs (:data:`_MIN_SIGNS` commands of the kinds below) is rewritten as what it prints:
siunitx quantities with their units (``lexicon/latex.yaml``), symbol commands as their
characters, sectioning commands as heading lines, formatting commands as their argument;
comments, citations, labels and formula environments are dropped.  Every line break is kept,
so every line number of the text stays valid.  A text without such signs is unchanged.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_MIN_SIGNS = 2
_SIGNS = lazy_re(r"\\(?:SI|si|num|SIrange|(?:sub)*section|begin|end|cite[pt]?|label|textdegree|"
                 r"micro|textbf|emph|textit)\b")
"""Commands only a LaTeX source holds."""
_COMMENT = lazy_re(r"(?<!\\)%[^\n]*")
_ARG = r"\{([^{}]*)\}"
_SI = lazy_re(rf"\\SI(?:range)?\s*(?:\[[^\]]*\])?\s*{_ARG}(?:\s*{_ARG})?\s*{_ARG}")
_SI_UNIT = lazy_re(rf"\\si\s*(?:\[[^\]]*\])?\s*{_ARG}")
_NUM = lazy_re(rf"\\num\s*(?:\[[^\]]*\])?\s*{_ARG}")
_MACRO = lazy_re(r"\\([A-Za-z]+\*?)")
_MATH = lazy_re(r"\$([^$\n]*)\$")
_SCRIPT = lazy_re(r"[_^]\{([^{}]*)\}|[_^](\S)")
_ENVIRONMENT = lazy_re(r"\\begin\{([^{}]+)\}(.*?)\\end\{\1\}", re.S)
_COMMAND_ARG = lazy_re(rf"\\([A-Za-z]+\*?)\s*(?:\[[^\]]*\])?\s*{_ARG}")
_DEGREE_GAP = lazy_re(r"°[ \t]+C\b")
_BARE_COMMAND = lazy_re(r"\\(?:begin|end)\{[^{}]*\}|\\item\b|\\[A-Za-z]+\*?")


@cache
def _lexicon() -> dict:
    return lexicon("latex.yaml")


def _units(code: str) -> str:
    """siunitx unit macros as the unit they print ("\\micro\\litre" -> "µL")."""
    units = _lexicon()["units"]
    return _MACRO.sub(lambda m: units.get(m.group(1), ""), code).replace(" ", "")


def _si(match: re.Match[str]) -> str:
    """"\\SI{20}{\\micro\\litre}" -> "20 µL"; "\\SIrange{1}{2}{\\hour}" -> "1-2 h"."""
    first, second, unit = match.groups()
    number = f"{first}-{second}" if second is not None else first
    return f"{number} {_units(unit)}"


def _blank(match: re.Match[str]) -> str:
    """The same number of line breaks as the text matched, and nothing else."""
    return "\n" * match.group().count("\n")


def _command(match: re.Match[str]) -> str:
    """A command with an argument: a heading's words on their line, a citation dropped, a
    formatting command's words kept."""
    name, argument = match.group(1).rstrip("*"), match.group(2)
    lexicon = _lexicon()
    if name in lexicon["dropped"]:
        return ""
    if name in lexicon["headings"]:
        return argument.strip()
    return argument


def latex_as_text(text: str) -> str:
    """``text`` read as the prose it typesets when it is LaTeX source (see module)."""
    if "\\" not in text or len(_SIGNS.findall(text)) < _MIN_SIGNS:
        return text
    lexicon = _lexicon()
    symbols = lexicon["symbols"]
    skipped = set(lexicon["skipped_environments"])
    text = _COMMENT.sub("", text)
    text = _ENVIRONMENT.sub(lambda m: _blank(m) if m.group(1) in skipped else m.group(0), text)
    text = _SI.sub(_si, text)
    text = _SI_UNIT.sub(lambda m: _units(m.group(1)), text)
    text = _NUM.sub(r"\1", text)
    text = _MATH.sub(lambda m: _SCRIPT.sub(lambda s: s.group(1) or s.group(2), m.group(1)), text)
    text = text.replace("\\,", " ").replace("\\ ", " ").replace("\\%", "%").replace("~", " ")
    text = _MACRO.sub(lambda m: symbols.get(m.group(1), m.group(0)), text)
    for _ in range(3):  # nested: "\textbf{\emph{X}}"
        text = _COMMAND_ARG.sub(_command, text)
    text = _BARE_COMMAND.sub("", text)
    text = _DEGREE_GAP.sub("°C", text)  # "25\,\textdegree C": one unit
    return text.replace("{", "").replace("}", "")
