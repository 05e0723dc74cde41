"""What a compiled pattern answers to every call the parser makes of it: the tests that give
a pattern a rewritten program (a start set, branch heads) compare these with ``re``'s."""

from __future__ import annotations

import re


def answers(compiled: re.Pattern[str], text: str) -> list:
    """finditer spans and groups, findall, sub, split, search from three places, match."""
    found: list = [(m.span(), m.groups(), m.groupdict()) for m in compiled.finditer(text)]
    found.append(compiled.findall(text))
    found.append(compiled.sub("#", text))
    found.append(compiled.split(text))
    for start in (0, 1, len(text) // 2):
        hit = compiled.search(text, start)
        found.append(hit and (hit.span(), hit.groups()))
    match = compiled.match(text)
    found.append(match and (match.span(), match.groups()))
    return found
