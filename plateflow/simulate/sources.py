"""Where the run's liquids stand, as the bill of materials tells a person: each reservoir
position's dead volume and capacity, where it is on the deck and whether it is a tube or
source-plate well, from the robot's backend labware where it has one, else from the
platform's reservoir grid and sample rack."""

from __future__ import annotations

from plateflow.model.platform import Platform

__all__ = ["is_sample_well", "place_of", "source_well"]


def source_well(platform: Platform, position: int) -> tuple[float, float]:
    """(dead volume, capacity) of a reservoir position: on a robot, of the labware its
    backend maps it to (a tube loses less than a trough), so that the bill of materials
    is what the robot script's header asks for."""
    grid = platform.reservoir
    backend = platform.backend
    if backend is not None and 0 < position <= len(backend.positions):
        placement = backend.labware.get(backend.position(position)[0])
        if placement is not None:
            return (placement.dead_volume_ul,
                    placement.well_capacity_ul or grid.capacity(position))
    return grid.dead_volume(position), grid.capacity(position)


def place_of(platform: Platform, position: int) -> str:
    """Where a person finds a position: the backend's labware and well, else the grid's."""
    backend = platform.backend
    if backend is not None and 0 < position <= len(backend.positions):
        labware, well = backend.position(position)
        placement = backend.labware.get(labware)
        return f"{placement.label or labware if placement else labware} {well}"
    return platform.reservoir.place(position)


def is_sample_well(platform: Platform, position: int) -> bool:
    """A tube or source-plate well (one tip reaches it), not a trough."""
    backend = platform.backend
    if backend is not None and 0 < position <= len(backend.positions):
        placement = backend.labware.get(backend.position(position)[0])
        return placement is not None and not placement.multichannel
    return platform.reservoir.is_sample_well(position)
