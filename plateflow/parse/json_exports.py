"""A protocol inside a JSON document (an electronic lab notebook's export), read as its text.

An ELN exports an entry as JSON: the record (entry id, author, export time, tags, attached
files) and the protocol as strings, often HTML ("<ol start=\\"4\\">\\n<li>Pipette 200
\\u00b5L ...<\\/li>"), under section headings.  Read as text, the whole document is one
paragraph of braces, escapes and tags: its steps were lost in one unreadable "sentence".
:func:`json_export_as_text` takes a text that is one JSON object or array and writes the
protocol it holds: each heading string as a heading line, each other string as its lines,
HTML turned into lines (a numbered list's items numbered from its ``start``, a bulleted
list's items as "- " lines), the record's values left out (``lexicon/json_exports.yaml``).
The rewritten text is the document read as a person reads the entry on screen; a text that
is not one JSON value, or whose steps are parameter records (``config_steps`` reads those),
is returned unchanged.
"""

from __future__ import annotations

import json
import re
from functools import cache
from typing import Any

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon

_TAG = lazy_re(r"<(/?)([A-Za-z][A-Za-z0-9]*)([^<>]*)>")
_START = lazy_re(r"""\bstart\s*=\s*["']?(\d+)""", re.I)
_PROSE = lazy_re(r"[A-Za-z]{2,}[^\n]*\s")
"""A string with a word and a space: prose, not a code, a number or a file name."""


@cache
def _keys() -> tuple[frozenset[str], frozenset[str], frozenset[str]]:
    data = lexicon("json_exports.yaml")
    return (frozenset(str(k) for k in data["heading_keys"]),
            frozenset(str(k) for k in data["record_keys"]),
            frozenset(str(k) for k in data["block_tags"]))


def _key(name: str) -> str:
    return " ".join(re.sub(r"[_\-]+", " ", name).lower().split())


def html_as_lines(html: str) -> list[str]:
    """The lines a browser shows for ``html``: block elements end lines, list items become
    "N. " lines in a numbered list (from its ``start``) and "- " lines in a bulleted one;
    inline tags and entities are left for the sentence cleaner."""
    block = _keys()[2]
    lists: list[list[int]] = []  # per open list: [numbered (1/0), next number]
    out: list[str] = []
    line: list[str] = []

    def end_line() -> None:
        text = " ".join("".join(line).split())
        if text:
            out.append(text)
        line.clear()

    pos = 0
    for match in _TAG.finditer(html):
        line.append(html[pos:match.start()])
        pos = match.end()
        closing, name = match.group(1), match.group(2).lower()
        if name not in block:
            line.append(match.group(0))  # "<sub>2</sub>": inline, the cleaner's to remove
            continue
        end_line()
        if name in ("ol", "ul"):
            if closing:
                if lists:
                    lists.pop()
            else:
                start = _START.search(match.group(3)) if name == "ol" else None
                lists.append([int(name == "ol"), int(start.group(1)) if start else 1])
        elif name == "li" and not closing:
            if lists and lists[-1][0]:
                line.append(f"{lists[-1][1]}. ")
                lists[-1][1] += 1
            else:
                line.append("- ")
    line.append(html[pos:])
    end_line()
    return out


def _lines(value: Any, key: str, out: list[str]) -> None:
    heading, record, _ = _keys()
    if key in record:
        return
    if isinstance(value, dict):
        for name, item in value.items():
            _lines(item, _key(str(name)), out)
    elif isinstance(value, list):
        for item in value:
            _lines(item, key, out)
    elif isinstance(value, str) and _PROSE.search(value + " "):
        lines = html_as_lines(value) if _TAG.search(value) else [
            " ".join(part.split()) for part in value.splitlines() if part.strip()]
        if key in heading and len(lines) == 1 and out:
            out.extend(["", lines[0].rstrip(":") + ":"])  # a heading line over its section
        else:
            out.extend(lines)


def json_export_as_text(text: str) -> str:
    """``text`` rewritten as the protocol its JSON holds, or unchanged when it is not one JSON
    object or array (see the module's docstring)."""
    body = text.strip()
    if not body or body[0] not in "{[" or body[-1] not in "}]":
        return text
    try:
        data = json.loads(body)
    except ValueError:
        return text
    if not isinstance(data, (dict, list)):
        return text
    from plateflow.parse.config_steps import config_steps_as_sentences

    if config_steps_as_sentences(text) != text:
        return text  # '{"action": "dispense", "volume": 20}' steps: a config, read as one
    out: list[str] = []
    _lines(data, "", out)
    if not any(line.strip() for line in out):
        return text
    while out and not out[0]:
        out.pop(0)
    return "\n".join(out) + "\n"
