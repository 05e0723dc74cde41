"""Tier 1 of the compiler: plate coordinates and well grouping (rule 1.1).

Wells of a step that take the same liquid are grouped so that the widest head
works first: runs of ``head_width`` wells side by side along the head's axis (a
row for the reference robot's 4-channel head, a column for an 8-channel head),
the channels ``stride`` wells apart (a 9 mm head on a 4.5 mm-pitch 384 plate
reaches every second well).  Wells left over go one by one to the 1-channel head.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Literal

from plateflow.errors import PlatformError
from plateflow.model.layout import PlateFormat
from plateflow.model.platform import Head, Platform

Axis = Literal["row", "column"]


def head_axis(head: Head) -> Axis:
    """The direction the head's channels line up on the plate.

    An explicit ``axis`` in the platform file wins; otherwise a head of 8 or more
    channels spans a column (the SBS multichannel layout) and a narrower one a row,
    as the paper's 4-channel head does.
    """
    return head.line_axis()


def head_stride(head: Head, platform: Platform, plate_size: int) -> int | None:
    """How many wells apart the head's neighbouring channels land; None if it cannot fit.

    A head whose channel spacing is not a whole multiple of the plate's well pitch
    cannot put every channel into a well, so it is not used on that plate.
    """
    if head.channels == 1:
        return 1
    pitch = platform.plates[plate_size].pitch_mm if plate_size in platform.plates else None
    if pitch is None:
        raise PlatformError(f"platform {platform.id} has no {plate_size}-well plate geometry")
    ratio = head.spacing_mm / pitch
    stride = round(ratio)
    if stride < 1 or abs(ratio - stride) > 1e-6:
        return None
    return stride


def group_wells(
    wells: Iterable[str],
    head_width: int,
    *,
    plate: PlateFormat | None = None,
    axis: Axis = "row",
    stride: int = 1,
) -> list[list[str]]:
    """Split wells that take one liquid into head-sized groups, full groups first.

    Returns a list of groups in channel order: first every run of ``head_width``
    wells on one line of the plate (``axis``), ``stride`` wells apart, found left
    to right (top to bottom for columns) in plate order; then each remaining well
    on its own, in plate order.  Duplicate well names count once.

    >>> group_wells(["A1", "A2", "A3", "A4", "A5", "B1"], 4)
    [['A1', 'A2', 'A3', 'A4'], ['A5'], ['B1']]
    """
    plate = plate or PlateFormat()
    positions: dict[tuple[int, int], str] = {}
    for well in wells:
        row, column = plate.position(well)
        positions.setdefault((row, column), plate.normalize(well))
    ordered = sorted(positions)
    if head_width <= 1:
        return [[positions[p]] for p in ordered]

    taken: set[tuple[int, int]] = set()
    groups: list[list[str]] = []
    # Channel k sits k * stride wells from the first along the axis.
    offsets = [(0, k * stride) if axis == "row" else (k * stride, 0) for k in range(head_width)]
    # Scan lines along the axis so that groups come out in plate order (rows: as sorted).
    starts = ordered if axis == "row" else sorted(ordered, key=lambda p: (p[1], p[0]))
    for row, column in starts:
        if (row, column) in taken:
            continue
        run = [(row + dr, column + dc) for dr, dc in offsets]
        if all(p in positions for p in run) and taken.isdisjoint(run):
            taken.update(run)
            groups.append([positions[p] for p in run])
    groups.extend([positions[p]] for p in ordered if p not in taken)
    return groups


def is_head_group(wells: list[str], plate: PlateFormat, axis: Axis, stride: int) -> bool:
    """True when ``wells`` (channel order) sit on one line, ``stride`` wells apart."""
    points = [plate.position(w) for w in wells]
    first = points[0]
    for k, (row, column) in enumerate(points):
        expected = (first[0], first[1] + k * stride) if axis == "row" else (
            first[0] + k * stride, first[1])
        if (row, column) != expected:
            return False
    return True


def too_small_for(head: Head, volume: float | None) -> bool:
    """Whether ``volume`` is below what ``head`` pipettes accurately (its ``min_ul``)."""
    return volume is not None and head.min_ul is not None and volume < head.min_ul - 1e-9


def single_for(platform: Platform, volume: float | None) -> Head | None:
    """The 1-channel head for single wells of ``volume``: of two (a p300 and a p20 single),
    the one with the larger tips that takes the volume (fewer trips), else the first."""
    singles = [h for h in platform.handlers.liquid_handler.heads if h.channels == 1]
    fits = [h for h in singles if not too_small_for(h, volume)]
    if not fits:
        return singles[0] if singles else None
    return max(fits, key=lambda h: h.tip_capacity_ul or platform.tips.capacity_ul)


def plan_blocks(
    wells: Iterable[str], platform: Platform, plate: PlateFormat,
    volume: float | None = None, *, partial: bool = True,
) -> list[tuple[Head, list[list[str]]]]:
    """Head blocks for wells that take one liquid: widest-head groups first, then singles.

    Each block is ``(head, groups)``; the block of single wells uses the platform's
    1-channel head.  A ``volume`` below the wide head's ``min_ul`` goes to the 1-channel
    head well by well (when that head takes it).  With ``partial`` a head that picks up
    fewer tips (``partial_min``) takes short columns where that pays.  Raises
    :class:`PlatformError` when single wells remain but the platform has no 1-channel head.
    """
    handler = platform.handlers.liquid_handler
    wide, single = handler.widest_head(), single_for(platform, volume)
    ordered = list(wells)
    stride = head_stride(wide, platform, plate.size) if wide.channels > 1 else None
    if (stride is not None and single is not None and too_small_for(wide, volume)
            and not too_small_for(single, volume)):
        stride = None  # the wide pipette cannot take this volume: one well at a time
    if stride is None:
        groups = group_wells(ordered, 1, plate=plate)
        multi: list[list[str]] = []
    else:
        groups = group_wells(ordered, wide.channels, plate=plate, axis=head_axis(wide),
                             stride=stride)
        multi = [g for g in groups if len(g) == wide.channels]
        groups = [g for g in groups if len(g) == 1]
    blocks: list[tuple[Head, list[list[str]]]] = []
    if multi:
        blocks.append((wide, multi))
    if (partial and groups and stride is not None and wide.partial_min is not None
            and single is not None):
        partial, groups = partial_groups(groups, wide, platform, plate, stride)
        blocks.extend(partial)
    if groups:
        head = single if wide.channels == 1 and single is not None else (
            wide if wide.channels == 1 else single)
        if head is None:
            raise PlatformError(
                f"platform {platform.id} has no 1-channel head, so wells "
                f"{', '.join(g[0] for g in groups[:6])} cannot be reached by a full "
                f"{wide.channels}-channel group: change the layout to whole groups")
        blocks.append((head, groups))
    return blocks


def _runs(wells: list[str], plate: PlateFormat, axis: Axis, stride: int) -> list[list[str]]:
    """Maximal runs of wells ``stride`` apart along ``axis``, in plate order."""
    at = {plate.position(w): w for w in wells}
    step = (0, stride) if axis == "row" else (stride, 0)
    runs: list[list[str]] = []
    for point in sorted(at, key=lambda p: (p[1], p[0]) if axis == "column" else p):
        before = (point[0] - step[0], point[1] - step[1])
        if before in at:
            continue  # not the start of a run
        run, here = [], point
        while here in at:
            run.append(at[here])
            here = (here[0] + step[0], here[1] + step[1])
        runs.append(run)
    return runs


def partial_groups(
    singles: list[list[str]], wide: Head, platform: Platform, plate: PlateFormat, stride: int
) -> tuple[list[tuple[Head, list[list[str]]]], list[list[str]]]:
    """Partial tip pickup for wells a full head group missed (a column of 2-7 wells).

    Runs of at least ``wide.partial_min`` neighbouring wells go to the wide head with as
    many nozzles as the run has wells, one block per nozzle count, where that pays: the
    run's pipetting with one nozzle per well (one aspirate and dispense instead of one
    per well) must save more time than the block's own tip pickup and drop.  Returns the
    partial blocks and the single wells left.
    """
    assert wide.partial_min is not None
    durations = platform.durations_s
    per_well = durations.get("ASPIRATE", 0.0) + durations.get("DISPENSE", 0.0)
    tip_cost = durations.get("INSTALL", 0.0) + durations.get("EJECT", 0.0)
    wells = [g[0] for g in singles]
    by_size: dict[int, list[list[str]]] = {}
    for run in _runs(wells, plate, wide.line_axis(), stride):
        while len(run) >= wide.partial_min:
            size = min(len(run), wide.channels - 1)
            by_size.setdefault(size, []).append(run[:size])
            run = run[size:]
    blocks: list[tuple[Head, list[list[str]]]] = []
    taken: set[str] = set()
    for size in sorted(by_size, reverse=True):
        runs = by_size[size]
        saved = len(runs) * (size - 1) * per_well  # commands one nozzle per well would take
        if saved <= tip_cost:
            continue
        blocks.append((wide.partial(size), runs))
        taken.update(w for run in runs for w in run)
    return blocks, [g for g in singles if g[0] not in taken]
