"""A protocol written as a script's docstring: the docstring is the text, the code is not.

A plate-reader or analysis script carries its bench protocol in its docstring ("Protocol
(keep this in sync with the bench sheet)" over "1. 10 uL supernatant per well ...") and
below it the code that works up the data.  Read as prose, the code became steps: a constant
with its comment ("PATH_CM = 0.55  # 210 uL in a flat 96 well") was a 210 µL addition of
"PATH_CM = 0.55 #".  :func:`docstrings_only` blanks everything outside the docstrings of a
Python source (same length, newlines kept: spans and line numbers stay valid), quote marks
included.  A text is such a source when at least two lines outside its strings are Python
statements (an import, a def, a class, the main guard, a python shebang) and a docstring of
at least three lines stands as a statement of its own; a one-line docstring of a robot script
("OT-2: Bradford, half plate") holds no protocol, and the code's comments and calls are then
the text (:mod:`.api_calls`).
"""

from __future__ import annotations

import re

from plateflow.parse.lazy import lazy_re

_DOCSTRING = lazy_re(r"(?m)^[ \t]*(?P<q>[rRuU]?(?:\"\"\"|'''))(?P<body>.*?)(?P=q)", re.S)
"""A triple-quoted string that opens its line: a docstring (or a string standing alone)."""
_STATEMENT = lazy_re(
    r"(?m)^(?:#!.*\bpython|[ \t]*(?:import[ \t]+[A-Za-z_]|from[ \t]+[\w.]+[ \t]+import\b|"
    r"(?:async[ \t]+)?def[ \t]+\w+[ \t]*\(|class[ \t]+\w+[ \t]*[(:]|if[ \t]+__name__[ \t]*==))")
"""A line that only Python source has: an import, a def or class, the main guard, a shebang."""
_MIN_STATEMENTS = 2
_MIN_DOC_LINES = 3


def _blank(text: str) -> str:
    return "".join(c if c == "\n" else " " for c in text)


def docstrings_only(text: str) -> str:
    """``text`` with all but its docstrings blanked when it is a Python source whose
    docstring holds the protocol (module doc); ``text`` itself otherwise."""
    if '"""' not in text and "'''" not in text:
        return text
    docs = [m for m in _DOCSTRING.finditer(text)
            if sum(1 for line in m.group("body").splitlines() if line.strip()) >= _MIN_DOC_LINES]
    if not docs:
        return text
    outside, last = [], 0
    for doc in docs:
        outside.append(text[last:doc.start()])
        last = doc.end()
    outside.append(text[last:])
    if len(_STATEMENT.findall("".join(outside))) < _MIN_STATEMENTS:
        return text
    pieces, last = [], 0
    for doc in docs:
        pieces.append(_blank(text[last:doc.start("body")]))
        pieces.append(doc.group("body"))
        last = doc.end("body")
    pieces.append(_blank(text[last:]))
    return "".join(pieces)
