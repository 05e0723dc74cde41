"""Resolve a :class:`WellSelection` ("the NSB wells", "every well except the B0 wells")
against the layout: a layout group of that name first, then the role the text's word
falls back to ("NSB" -> the blank wells), then the role targets themselves.

A name the layout does not have is an error that names the phrase and the fix, never a
fall back to every well (which made "assay buffer into the NSB wells" fill the plate).
"""

from __future__ import annotations

from plateflow.errors import LayoutError
from plateflow.model.layout import PlateLayout
from plateflow.model.selection import ROLE_TARGETS, WellSelection, is_well_like


def is_well_name(name: str, layout: PlateLayout) -> bool:
    """``name`` is a well of the layout's plate ("A1"; "B0", the zero standard, is none) and
    no group of the layout is called so."""
    return is_well_like(name) and name.upper() in layout.plate.order() \
        and not layout.group(name)


def _name_wells(layout: PlateLayout, selection: WellSelection, name: str) -> list[str]:
    if name in ROLE_TARGETS:
        return layout.select(name)
    if is_well_name(name, layout):
        return [name.upper()]
    named = layout.group(name)
    if named:
        return named
    key = name.casefold()  # the older way to name a subgroup: the sample column ("NSB")
    named = [w.well for w in layout.wells if w.sample and w.sample.casefold() == key]
    if named:
        return named
    for role in selection.fallback.get(name, []):
        if role in ROLE_TARGETS and (wells := layout.select(role)):
            if _split_into_groups(layout, wells):
                return []  # the role's wells are groups of their own: which one is meant?
            return wells
    return []


def _split_into_groups(layout: PlateLayout, wells: list[str]) -> bool:
    """True when the layout splits ``wells`` into named groups ("spontaneous" and
    "maximum-release" controls): a name none of them has picks no group, so it must not
    fall back to all of them (lysis buffer for every control well)."""
    grouped = {w.well: w.group for w in layout.wells if w.group is not None}
    return len({grouped[w] for w in wells if w in grouped}) >= 2


def _missing(layout: PlateLayout, selection: WellSelection, name: str) -> LayoutError:
    fallback = selection.fallback.get(name, [])
    also = f" nor {' nor '.join(fallback)} wells" if fallback else ""
    phrase = f" ('{selection.phrase}')" if selection.phrase else ""
    if name in ROLE_TARGETS:
        fix = f"mark the {name} in the layout (column role)"
    else:
        fix = (f"add a group column with {name} to the layout for those wells (CSV column "
               f"'group')" + (f", or give them the role {fallback[0].rstrip('s')}"
                              if fallback else ""))
    known = ", ".join(layout.groups()) or "none"
    return LayoutError(f"the destination{phrase} names the {name} wells, and layout "
                       f"{layout.name!r} has no group {name}{also} (its groups: {known}): "
                       f"{fix}, or name the wells (e.g. 'wells H1-H2')")


def resolve_selection(layout: PlateLayout, selection: WellSelection) -> list[str]:
    """The wells of ``include`` (every used well when empty) less those of ``exclude``.

    Raises LayoutError for an included name with no well, and for an excluded layout
    group the layout lacks (an excluded role with no well excludes nothing, truly).
    """
    if selection.include:
        wells: list[str] = []
        for name in selection.include:
            found = _name_wells(layout, selection, name)
            if not found:
                raise _missing(layout, selection, name)
            wells += found
    else:
        wells = layout.used_wells()
    left_out: set[str] = set()
    for name in selection.exclude:
        found = _name_wells(layout, selection, name)
        if not found and name not in ROLE_TARGETS:
            raise _missing(layout, selection, name)
        left_out.update(found)
    return [w for w in dict.fromkeys(wells) if w not in left_out]


__all__ = ["resolve_selection"]
