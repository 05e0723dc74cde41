"""How a command reads in a listing (``commands.txt``, the web review, the model validator's
prompt): ``DISPENSE(plate A1,B1, 100 µL, from above)``."""

from __future__ import annotations

from collections.abc import Iterable

from pydantic import BaseModel

from plateflow.model.commands import (
    Aspirate,
    Dispense,
    PlateWells,
    ReservoirPosition,
    SlotRef,
    SolutionWaste,
)

_FLAGS = {"above": "from above", "park": "park", "touch_off": "touch off on the wall"}
"""Boolean fields a listing shows as words where they are set."""

_LABEL_FIELDS: dict[type, tuple[str, ...]] = {}
"""Per command type, the fields a listing shows, in declaration order."""


def _where(value: object) -> str | None:
    """The listing text of a liquid location of an exact location type, else None."""
    kind = type(value)
    if kind is PlateWells:
        return "plate " + ",".join(value.wells)  # type: ignore[attr-defined]
    if kind is ReservoirPosition:
        return f"reservoir {value.position}"  # type: ignore[attr-defined]
    if kind is SolutionWaste:
        return "waste"
    return None


def _transfer_label(kind: type, fields: dict) -> str | None:
    """:func:`command_label` of an ASPIRATE or DISPENSE, the same text without the field
    loop; None where a value is unusual (the general way handles it)."""
    if kind is Aspirate:
        where, tail = _where(fields["source"]), fields["liquid"]
        if where is None or type(tail) is not str:
            return None
        tail = f", liquid={tail}" if tail else ""
        return f"ASPIRATE({where}, {fields['volume_ul']:g} µL{tail})"
    where, above = _where(fields["dest"]), fields["above"]
    if where is None or type(above) is not bool or fields["touch_off"] is not False:
        return None
    return f"DISPENSE({where}, {fields['volume_ul']:g} µL{', from above' if above else ''})"


def command_label(command: BaseModel) -> str:
    """Short text for listings, e.g. ``ASPIRATE(reservoir 2, 100 µL)``.

    Reads the fields directly instead of dumping the whole command: a 1536-well plan
    lists ~24,000 commands, and a dump per command was most of writing commands.txt.
    """
    fields = command.__dict__
    kind = type(command)
    if kind is Aspirate or kind is Dispense:  # nearly every command of a plan
        fast = _transfer_label(kind, fields)
        if fast is not None:
            return fast
    op = command.op  # type: ignore[attr-defined]
    parts = []
    names = _LABEL_FIELDS.get(type(command))
    if names is None:
        names = _LABEL_FIELDS[type(command)] = tuple(
            n for n in type(command).model_fields if n not in ("module", "op", "step", "rule"))
    for key in names:
        value = fields[key]
        kind = type(value)
        # The locations most commands hold, read as they are (by exact type: a subclass
        # takes the general way below); anything else as model_dump gives it.
        if kind is PlateWells:
            parts.append("plate " + ",".join(value.wells))
            continue
        if kind is ReservoirPosition:
            parts.append(f"reservoir {value.position}")
            continue
        if kind is SolutionWaste:
            parts.append("waste")
            continue
        if kind is SlotRef:
            parts.append(f"{key}={value.deck}/{value.slot}")
            continue
        if isinstance(value, BaseModel):
            value = value.model_dump()
        if isinstance(value, dict):
            if value.get("kind") == "plate":
                parts.append("plate " + ",".join(value["wells"]))
                continue
            if value.get("kind") == "reservoir":
                parts.append(f"reservoir {value['position']}")
                continue
            if value.get("kind") == "waste":
                parts.append("waste")
                continue
            if "deck" in value:
                parts.append(f"{key}={value['deck']}/{value['slot']}")
                continue
        if key == "volume_ul":
            parts.append(f"{value:g} µL")
        elif value is True and key in _FLAGS:
            parts.append(_FLAGS[key])
        elif value is False or (key == "reads" and value == 1):
            continue
        elif key == "adds" and value:
            parts.append(f"by hand into {len(value)} well{'s' if len(value) > 1 else ''}")
        elif value in (None, [], ""):
            continue
        else:
            parts.append(f"{key}={value}")
    return f"{op}({', '.join(parts)})" if parts else op


def command_labels(commands: Iterable[BaseModel]) -> list[str]:
    """:func:`command_label` of each command, in order.

    A plan repeats each ASPIRATE and DISPENSE many times over (every wash cycle of a group
    names the same location, volume and liquid), so each distinct one is formatted once:
    by its type, its location object (the compiler shares one per well group; the
    commands hold them alive meanwhile) and the values its label shows.
    """
    seen: dict[tuple, str] = {}
    # The compiler emits a repeated transfer as one command object (compile/context.py):
    # such a command is labelled once, by its identity (the list holds it alive).
    known: dict[int, str] = {}
    labels = []
    for command in commands:
        label = known.get(id(command))
        if label is not None:
            labels.append(label)
            continue
        kind = type(command)
        if kind is Aspirate or kind is Dispense:
            fields = command.__dict__
            where, tail = ((fields["source"], fields["liquid"]) if kind is Aspirate
                           else (fields["dest"], (fields["above"], type(fields["above"]),
                                              fields["touch_off"])))
            volume = fields["volume_ul"]
            key = (kind, id(where), volume, type(volume), tail, type(tail))
            label = seen.get(key)
            if label is None:
                label = seen[key] = command_label(command)
            known[id(command)] = label
            labels.append(label)
        else:
            labels.append(command_label(command))
    return labels
