"""The deck view: where each plate, fixture and reservoir liquid sits, read from the platform."""

from __future__ import annotations

from plateflow.model.platform import Platform


def deck_view(platform: Platform, reservoirs: dict[int, str] | None = None,
              loads: dict[int, float] | None = None) -> dict:
    """Decks with their slots laid out by coordinates, and the reservoir grid's contents.

    ``reservoirs`` maps a reservoir position to the liquid loaded there and
    ``loads`` to the volume (µL) to load, both from a compiled/simulated run.
    """
    reservoirs = reservoirs or {}
    loads = loads or {}
    decks = []
    for deck_id, deck in platform.decks.items():
        decks.append({
            "id": deck_id,
            "label": deck.label,
            "slots": [
                {"name": s.name, "number": s.number, "fixture": s.fixture, "x": s.x, "y": s.y,
                 "home": deck_id == platform.home.deck and s.name == platform.home.slot}
                for s in sorted(deck.slots, key=lambda s: s.number)
            ],
        })
    grid = platform.reservoir

    def spot(position: int, row: int, column: int) -> dict:
        return {"position": position, "row": row, "column": column,
                "liquid": reservoirs.get(position, ""), "load_ul": loads.get(position),
                "wash": position == grid.wash_position, "place": grid.place(position)}

    positions = [spot(p, *divmod(p - 1, grid.columns)) for p in range(1, grid.troughs + 1)]
    rack = None
    if grid.samples is not None:  # the layout's standards and samples
        rack = {"label": grid.samples.label, "rows": grid.samples.rows,
                 "columns": grid.samples.columns,
                 "slot": platform.slot_number(grid.samples.slot),
                 "positions": [spot(p, *grid.sample_well(p))
                               for p in range(grid.troughs + 1, grid.positions + 1)]}
    return {
        "platform": {"id": platform.id, "name": platform.name},
        "decks": decks,
        "reservoir": {"rows": grid.rows, "columns": grid.columns, "positions": positions,
                      "slot": platform.slot_number(grid.slot)},
        "samples": rack,
        "heads": [
            {"name": h.name, "channels": h.channels}
            for h in platform.handlers.liquid_handler.heads
        ],
    }
