"""The blocks of a text that a parenthetical aside spans: "(For treatment, seed ... )" over
several list items is an alternative or a remark, not the protocol's main line (moved out of
:mod:`.segment`, which marks their sentences)."""

from __future__ import annotations


def aside_blocks(text: str, blocks: list) -> set[int]:
    """Blocks inside a parenthetical aside: "(For treatment, seed ... )" over several items.

    An aside opens with "(" at the start of a block and runs until its ")" closes,
    possibly several list items later; what it says is an alternative or a remark,
    not the protocol's main line.
    """
    inside: set[int] = set()
    depth = 0
    for index, (kind, parts, _heading, _cells) in enumerate(blocks):
        if kind == "table":
            continue
        raw = text[parts[0][0]:parts[-1][1]]
        if depth == 0:
            if not raw.lstrip().startswith("("):
                continue
            depth = raw.count("(") - raw.count(")")
            closed_early = depth <= 0 and raw.rstrip().rstrip(".;,").endswith(")")
            if depth > 0 or (closed_early and len(raw) > 40):
                inside.add(index)
            depth = max(depth, 0)
            continue
        inside.add(index)
        depth += raw.count("(") - raw.count(")")
        depth = max(depth, 0)
    return inside


__all__ = ["aside_blocks"]
