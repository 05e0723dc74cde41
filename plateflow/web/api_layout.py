"""Layout editor endpoints: assign a selection, presets, CSV import/export, 4-channel groups.

Import and export go through :mod:`plateflow.model.layout_io`, so a CSV saved in
the browser is byte-for-byte what ``plateflow`` reads on the command line.
"""

from __future__ import annotations

from fastapi import APIRouter, Request
from fastapi.responses import Response
from pydantic import BaseModel, ConfigDict, Field

from plateflow.compile.grouping import group_wells, head_axis, head_stride
from plateflow.errors import LayoutError
from plateflow.model.layout import MAX_GROUP_NAME, PlateFormat, PlateLayout, PlateSize, WellRole
from plateflow.model.layout_io import layout_to_csv, parse_layout_csv
from plateflow.model.platform import Platform, load_platform
from plateflow.web.layout_edit import Assignment, Preset, assign, name_group, preset_layout

router = APIRouter(prefix="/api/layout", tags=["layout"])

MAX_WELLS = 1536


class AssignRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    layout: PlateLayout
    wells: list[str] = Field(max_length=MAX_WELLS)
    assignment: Assignment


class GroupRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    layout: PlateLayout
    wells: list[str] = Field(max_length=MAX_WELLS)
    name: str = Field(default="", max_length=MAX_GROUP_NAME + 20)  # "" takes wells out


class ImportRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    csv: str = Field(max_length=500_000)
    size: PlateSize | None = None
    name: str = Field(default="", max_length=200)


class LayoutRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    layout: PlateLayout


class EmptyRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    size: PlateSize = 96


def _label(role: WellRole, level: int | None, sample: str | None) -> str:
    if role is WellRole.BLANK:
        return "B"
    if role is WellRole.CALIBRANT:
        return f"L{level}" if level is not None else "Cal"
    if role in (WellRole.SAMPLE, WellRole.CONTROL):
        return sample or ("S" if role is WellRole.SAMPLE else "QC")
    return ""


def head_groups(wells: list[str], plate: PlateFormat, platform: Platform) -> list[list[str]]:
    """The compiler's tier-1 head groups for wells that take one liquid.

    Uses the platform's widest head with its axis and channel stride on this plate
    (a 9 mm head reaches every second well of a 384 plate); a head that cannot fit
    the plate leaves every well to the 1-channel head.
    """
    if not wells:
        return []
    head = platform.handlers.liquid_handler.widest_head()
    stride = head_stride(head, platform, plate.size)
    if stride is None:
        return [[w] for w in wells]
    return group_wells(wells, head.channels, plate=plate, axis=head_axis(head), stride=stride)


def liquid_groups(layout: PlateLayout, platform: Platform) -> list[list[str]]:
    """Head groups of a dispense from the layout: each liquid (level, sample) on its own."""
    by_liquid: dict[str, list[str]] = {}
    for item in layout.wells:
        if item.role is not WellRole.EMPTY:
            by_liquid.setdefault(item.liquid(), []).append(item.well)
    groups: list[list[str]] = []
    for wells in by_liquid.values():
        groups.extend(head_groups(wells, layout.plate, platform))
    return groups


def layout_view(layout: PlateLayout, platform: Platform) -> dict:
    """What the editor draws: the layout, a short label per well, counts and head groups."""
    counts = {role.value: 0 for role in WellRole if role is not WellRole.EMPTY}
    cells = {}
    for item in layout.wells:
        if item.role is WellRole.EMPTY:
            continue
        counts[item.role.value] += 1
        cells[item.well] = {
            "role": item.role.value,
            "label": _label(item.role, item.level, item.sample),
            "liquid": item.liquid(),
            "replicate": item.replicate,
            "concentration": item.concentration,
            "concentration_text": item.concentration_text(),  # with its unit: '1000 pg/mL'
            "dilution": item.dilution,
            "group": item.group,
        }
    plate = layout.plate
    head = platform.handlers.liquid_handler.widest_head()
    return {
        "layout": layout.model_dump(mode="json"),
        "size": plate.size,
        "rows": plate.row_names(),
        "columns": plate.columns,
        "cells": cells,
        "counts": counts,
        "liquids": len({c["liquid"] for c in cells.values()}),
        "reservoir_positions": platform.reservoir.positions - 1,  # the wash position aside
        "head_width": head.channels,
        "stride": head_stride(head, platform, plate.size) or 1,
        "groups": head_groups(layout.used_wells(), plate, platform),
        "liquid_groups": liquid_groups(layout, platform),
        "named_groups": layout.groups(),
    }


def _platform(request: Request) -> Platform:
    return load_platform(request.app.state.settings.platform)


@router.post("/empty")
def empty(body: EmptyRequest, request: Request) -> dict:
    """An empty plate of the given size."""
    layout = PlateLayout(plate=PlateFormat(size=body.size))
    return layout_view(layout, _platform(request))


@router.post("/assign")
def assign_wells(body: AssignRequest, request: Request) -> dict:
    """Set the selected wells to a role, numbering levels, ids and replicates."""
    layout = assign(body.layout, body.wells, body.assignment)
    return layout_view(layout, _platform(request))


@router.post("/group")
def group(body: GroupRequest, request: Request) -> dict:
    """Put the selected wells in a named group (NSB, B0, QC1 ...); an empty name ungroups."""
    layout = name_group(body.layout, body.wells, body.name)
    return layout_view(layout, _platform(request))


@router.post("/preset")
def preset(body: Preset, request: Request) -> dict:
    """Standards in the first columns in replicate, a blank, samples in the rest."""
    return layout_view(preset_layout(body), _platform(request))


@router.post("/view")
def view(body: LayoutRequest, request: Request) -> dict:
    """Labels, counts and head groups of a layout (after an import or an undo)."""
    return layout_view(body.layout, _platform(request))


@router.post("/import")
def import_csv(body: ImportRequest, request: Request) -> dict:
    """Read the CSV layout format (the one ``plateflow translate --layout`` reads)."""
    if not body.csv.strip():
        raise LayoutError("the CSV file is empty: expected a header 'well,role,...'")
    layout = parse_layout_csv(body.csv, size=body.size, name=body.name)
    return layout_view(layout, _platform(request))


@router.post("/export")
def export_csv(body: LayoutRequest) -> Response:
    """The layout as CSV, offered as a download named after the layout."""
    name = "".join(ch for ch in (body.layout.name or "layout") if ch.isalnum() or ch in "-_")
    return Response(
        layout_to_csv(body.layout), media_type="text/csv; charset=utf-8",
        headers={"content-disposition": f'attachment; filename="{name or "layout"}.csv"'},
    )
