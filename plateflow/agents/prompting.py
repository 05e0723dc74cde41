"""Loading the prompt templates in ``agents/prompts/`` and building the user messages.

Templates are Markdown files with ``{{name}}`` placeholders (not ``str.format``, so the
JSON examples in them need no escaping).  The protocol text always travels inside
``<protocol>`` tags with any closing tag in it defused, so a document cannot end the
data block early and smuggle instructions after it.
"""

from __future__ import annotations

import json
import re
from functools import lru_cache
from importlib import resources

from plateflow.model.layout import PlateLayout, WellRole
from plateflow.model.platform import Platform
from plateflow.regex_cache import compile as re_compile  # kept on disk

_PLACEHOLDER = re_compile(r"\{\{(\w+)\}\}")


@lru_cache(maxsize=8)
def _template(name: str) -> str:
    return (resources.files("plateflow.agents") / "prompts" / f"{name}.md").read_text("utf-8")


def render_prompt(name: str, **values: object) -> str:
    """Fill a template; a placeholder without a value is an error (never sent half-filled)."""
    text = _template(name)
    missing = sorted(set(_PLACEHOLDER.findall(text)) - set(values))
    if missing:
        raise KeyError(f"prompt {name} needs values for {', '.join(missing)}")
    return _PLACEHOLDER.sub(lambda m: str(values[m.group(1)]), text)


def platform_limits(platform: Platform, plate_size: int = 96) -> dict[str, object]:
    """The numbers the prompts quote so a model knows the robot's limits."""
    modules = platform.modules
    return {
        "reservoir_positions": platform.reservoir.positions,
        "wash_position": platform.reservoir.wash_position,
        "well_capacity_ul": f"{platform.well_capacity(plate_size):g}",
        "min_c": f"{modules.heating_plate.min_c:g}",
        "max_c": f"{modules.heating_plate.max_c:g}",
        "min_rpm": f"{modules.shaker.min_rpm:g}",
        "max_rpm": f"{modules.shaker.max_rpm:g}",
    }


def parser_system_prompt(platform: Platform, plate_size: int = 96) -> str:
    return render_prompt("parser", **platform_limits(platform, plate_size))


def validator_system_prompt() -> str:
    return render_prompt("validator")


def direct_mapping_system_prompt(platform: Platform, plate_size: int = 96) -> str:
    return render_prompt("direct_mapping", platform=describe_platform(platform, plate_size))


def protocol_block(text: str) -> str:
    """The protocol as a tagged data block; embedded tags are defused."""
    safe = re.sub(r"<\s*/?\s*protocol\s*>", lambda m: m.group(0).replace("<", "‹"), text,
                  flags=re.IGNORECASE)
    return f"<protocol>\n{safe.strip()}\n</protocol>"


def describe_layout(layout: PlateLayout) -> str:
    """A short summary of the layout's well groups (what a step's target can name)."""
    counts = {role: len(layout.wells_with_role(role)) for role in WellRole
              if role is not WellRole.EMPTY}
    parts = [f"{n} {role.value}" for role, n in counts.items() if n]
    return (f"Plate layout: {layout.plate.size}-well plate, {len(layout.used_wells())} used "
            f"wells ({', '.join(parts) or 'none'}).")


def describe_wells(layout: PlateLayout) -> str:
    """Every used well and the liquid it receives (the direct mapper must name wells)."""
    groups: dict[str, list[str]] = {}
    for well in layout.used_wells():
        item = layout.get(well)
        if item is not None:
            groups.setdefault(item.liquid() or item.role.value, []).append(well)
    lines = [f"Plate layout ({layout.plate.size}-well plate), liquid per well:"]
    lines += [f"- {liquid}: {', '.join(wells)}" for liquid, wells in groups.items()]
    return "\n".join(lines)


def describe_platform(platform: Platform, plate_size: int = 96) -> str:
    """The robot facts the direct-mapping prompt needs (decks, slots, limits)."""
    lines = [f"{platform.name} (id {platform.id})."]
    for deck_id, deck in platform.decks.items():
        slots = ", ".join(s.name for s in deck.slots)
        lines.append(f"Deck '{deck_id}' ({deck.label}): slots {slots}.")
    lines.append(f"The plate starts on {platform.home.deck}/{platform.home.slot} with its lid "
                 "off; the plate transporter moves it between "
                 + " and ".join(f"{r.deck}/{r.slot}" for r in
                                platform.handlers.plate_transporter.exchange) + ".")
    heads = ", ".join(f"{h.name} ({h.channels} channels, {h.select})"
                      for h in platform.handlers.liquid_handler.heads)
    lines.append(f"Heads: {heads}. Tips hold {platform.tips.capacity_ul:g} µL; "
                 f"{platform.tips.total} tips in all.")
    reservoir = platform.reservoir
    lines.append(f"Reservoir positions 1 to {reservoir.troughs}; wash liquid in position "
                 f"{reservoir.wash_position}.")
    if reservoir.samples is not None:  # the compiler puts the layout's liquids there itself
        lines.append(f"Positions {reservoir.troughs + 1} to {reservoir.positions} are "
                     f"the {reservoir.samples.label}'s wells for the layout's standards and "
                     "samples.")
    limits = platform_limits(platform, plate_size)
    lines.append(f"A well holds at most {limits['well_capacity_ul']} µL. Heating plate "
                 f"{limits['min_c']} to {limits['max_c']} °C; shaker {limits['min_rpm']} to "
                 f"{limits['max_rpm']} rpm.")
    return "\n".join(lines)


def parser_user_message(text: str, layout: PlateLayout, *, previous: str = "",
                        feedback: str = "") -> str:
    """The parser's input: the document, the layout, and for a retry the review."""
    parts = [describe_layout(layout), "", protocol_block(text)]
    if feedback:
        if previous:
            parts += ["", "Your previous answer:", previous]
        parts += ["", "<review>", feedback, "</review>",
                  "", "Answer again with the corrected, complete JSON object."]
    return "\n".join(parts)


def compact_json(data: object, limit: int = 60_000) -> str:
    """JSON for a prompt, cut (and marked so) when it would swamp the context."""
    text = json.dumps(data, ensure_ascii=False, separators=(",", ":"))
    return text if len(text) <= limit else text[:limit] + " ...(cut)"
