"""The pipettes the compiler sees: heads per pipette set, partial pickup, head selections.

:func:`with_pipettes` gives each head of the platform the tips and smallest volume of
the pipette a set mounts for it (a set of two singles drops the multi-channel head and
adds a second 1-channel head, selected with SELECT_HEAD); :func:`head_selections` says,
for every command of a sequence, which head (and so which pipette) does it.
"""

from __future__ import annotations

from plateflow.errors import PlatformError
from plateflow.model.backend import BackendSpec, PipetteSet
from plateflow.model.commands import CommandSequence, Select1Channel, Select4Channel, SelectChannels
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import Head, Platform, Tips


def with_pipettes(platform: Platform, pipettes: PipetteSet) -> Platform:
    """The platform as the compiler must see it with this pipette set's tips mounted."""
    handler = platform.handlers.liquid_handler
    heads = []
    named = [p for p in pipettes.pipettes if p.head]
    for head in handler.heads:
        spec = pipettes.for_head(head.channels)
        if spec is None or (named and spec.channels != head.channels):
            if named:
                continue  # a set of two singles mounts no multi-channel pipette
            raise PlatformError(
                f"platform {platform.id}: pipette set {pipettes.label!r} has no "
                f"{head.channels}-channel pipette for head {head.name!r}")
        # Each head pipettes with its own pipette: its tips, its smallest volume.
        update = {"tip_capacity_ul": min(spec.max_ul, pipettes.tip_capacity_ul),
                  "min_ul": pipettes.floor_ul(spec)}
        if spec.partial_refused and head.partial_min:  # this pipette's tips: whole columns
            update |= {"partial_min": None, "partial_refused": spec.partial_refused}
        heads.append(head.model_copy(update=update))
    for spec in named:  # the second pipette of a channel count: a head of its own
        heads.append(Head(name=spec.head, channels=spec.channels, select="SELECT_HEAD",
                          tip_capacity_ul=min(spec.max_ul, pipettes.tip_capacity_ul),
                          min_ul=pipettes.floor_ul(spec)))
    tips = Tips(capacity_ul=pipettes.tip_capacity_ul, racks=platform.tips.racks,
                rows=platform.tips.rows, columns=platform.tips.columns)
    handlers = platform.handlers.model_copy(update={
        "liquid_handler": handler.model_copy(update={"heads": heads})})
    return platform.model_copy(update={"tips": tips, "handlers": handlers})


def head_channels(sequence: CommandSequence) -> list[int]:
    """The active head's channel count before each command (0 before any selection)."""
    return [channels for channels, _ in head_selections(sequence)]


def head_selections(sequence: CommandSequence) -> list[tuple[int, bool]]:
    """(channel count, selected with SELECT_HEAD) of the active head before each command:
    with :meth:`PipetteSet.for_head`, the pipette that does the command."""
    active, by_name = 0, False
    found = []
    for command in sequence.commands:
        if isinstance(command, Select4Channel):
            active, by_name = 4, False
        elif isinstance(command, Select1Channel):
            active, by_name = 1, False
        elif isinstance(command, SelectChannels):
            active, by_name = command.channels, True
        found.append((active, by_name))
    return found


def whole_heads(platform: Platform) -> Platform:
    """The platform with every head picking up a full set of tips (no partial pickup)."""
    handler = platform.handlers.liquid_handler
    heads = [h.model_copy(update={"partial_min": None}) for h in handler.heads]
    handlers = platform.handlers.model_copy(update={
        "liquid_handler": handler.model_copy(update={"heads": heads})})
    return platform.model_copy(update={"handlers": handlers})


def refused_note(platform: Platform, layout: PlateLayout) -> list[str]:
    """Where the robot keeps a head whole (``partial_refused``) and the layout has short
    columns, the line that says why they go well by well."""
    head = platform.handlers.liquid_handler.widest_head()
    if not head.partial_refused or head.channels < 2:
        return []
    columns: dict[int, int] = {}
    for well in layout.used_wells():
        _, column = layout.plate.position(well)
        columns[column] = columns.get(column, 0) + 1
    if not any(1 < n < head.channels for n in columns.values()):
        return []
    return [f"columns with fewer than {head.channels} used wells are pipetted well by well "
            f"with the 1-channel pipette, not the {head.name} one: {head.partial_refused}"]


def partial_note(sequence: CommandSequence, platform: Platform, backend: BackendSpec
                  ) -> list[str]:
    """The line that says which columns the multi-channel pipette takes with fewer tips."""
    wide = platform.handlers.liquid_handler.widest_head()
    sizes = sorted({c.channels for c in sequence.commands
                    if isinstance(c, SelectChannels) and c.channels < wide.channels},
                   reverse=True)
    if not sizes:
        return []
    racks = backend.partial_tip_locations or backend.tip_locations
    return [f"partial tip pickup: the {wide.name} pipette takes columns of "
            f"{', '.join(map(str, sizes))} wells with as many tips, not well by well (tips "
            f"from a rack column's back rows forward, racks in {', '.join(racks)})"]
