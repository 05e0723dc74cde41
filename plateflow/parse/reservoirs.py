"""The reservoir map: which liquid the user loads into which reservoir position.

The wash liquid always takes :data:`WASH_POSITION` (the reference robot feeds it
from a bottle); every other reagent drawn from a reservoir takes the next free
position in order of first use.  Positions the text names ("from reservoir 3",
"Reservoir 2: Detection Antibody") are kept.  Liquids that come from the plate
layout (standards, samples ...) get no position here: the compiler places them
after the reagents.  One liquid written several ways ("1X Wash Buffer", "wash
buffer") is one reservoir, spelled as the text first spelled it.
"""

from __future__ import annotations

from plateflow.model.protocol import DispenseStep, InstrumentStep, ReservoirAssignment, WashStep
from plateflow.parse.reagents import reagent_key
from plateflow.parse.strengths import stated_strength

WASH_POSITION = 1
"""The platform's wash position (``reservoir.wash_position`` of bioforge)."""


def assign_reservoirs(steps: list[InstrumentStep],
                      explicit: dict[int, str] | None = None) -> list[ReservoirAssignment]:
    """Set ``reservoir`` on every wash and reservoir dispense; return the map."""
    explicit = explicit or {}
    spelling: dict[str, str] = {}
    position: dict[str, int] = {}
    roles: dict[str, str] = {}
    taken: set[int] = set()

    def claim(key: str, name: str, where: int, role: str) -> None:
        spelling.setdefault(key, name)
        position[key] = where
        roles[key] = role
        taken.add(where)

    washes = [s for s in steps if isinstance(s, WashStep)]
    if washes:
        claim(reagent_key(washes[0].reagent), washes[0].reagent, WASH_POSITION, "wash")
    for where, name in sorted(explicit.items()):
        key = reagent_key(name)
        if key not in position and where not in taken:
            claim(key, name, where, "reagent")
    for step in steps:
        if isinstance(step, DispenseStep) and not step.from_layout and step.reservoir:
            key = reagent_key(step.reagent)
            if key not in position and step.reservoir not in taken:
                claim(key, step.reagent, step.reservoir, "reagent")
    next_free = WASH_POSITION + 1
    for step in steps:
        if isinstance(step, WashStep) or (isinstance(step, DispenseStep)
                                          and not step.from_layout):
            key = reagent_key(step.reagent)
            if key not in position:
                while next_free in taken:
                    next_free += 1
                claim(key, step.reagent, next_free, "wash" if isinstance(step, WashStep)
                      else "reagent")
            step.reservoir = position[key]
            step.reagent = spelling[key]
        elif isinstance(step, DispenseStep):
            step.reservoir = None
    return [ReservoirAssignment(reservoir=position[key], reagent=spelling[key],
                                role=roles[key] if roles[key] == "wash" else "reagent",
                                strength=_strength(steps, key, spelling[key]))
            for key in sorted(position, key=position.__getitem__)]


def _strength(steps: list[InstrumentStep], key: str, name: str) -> str:
    """The strength the first sentence that adds the liquid gives it ("2 µg/mL in PBS")."""
    for step in steps:
        if isinstance(step, DispenseStep | WashStep) and step.span is not None and \
                reagent_key(step.reagent) == key:
            found = stated_strength(name, step.span.text)
            if found:
                return found
    return ""


def moved_reservoirs(explicit: dict[int, str],
                     assigned: list[ReservoirAssignment]) -> list[str]:
    """A warning for each reservoir of the text's own deck map that the map above does not
    keep ("trough 1 = Sample Diluent", where position 1 holds the wash liquid): the user
    loads the deck from plateflow's map, and must be told that it differs from theirs."""
    placed = {reagent_key(a.reagent): a.reservoir for a in assigned}
    out = []
    for where, name in sorted(explicit.items()):
        now = placed.get(reagent_key(name))
        if now is not None and now != where:
            why = " (position 1 holds the wash liquid)" if where == WASH_POSITION else ""
            out.append(f"the text's reservoir {where} ({name}) is reservoir {now} here{why}: "
                       "load the deck from this map")
    return out
