"""The robot platform files: consistent with themselves and with the vendors' own definitions."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from plateflow.errors import PlatformError
from plateflow.export import EXPORT_PLATFORMS, export_platforms
from plateflow.export.plan import load_export_platform, with_pipettes
from plateflow.model.platform import load_platform

OPENTRONS = ["opentrons-ot2", "opentrons-flex"]


@pytest.mark.parametrize("platform_id", EXPORT_PLATFORMS)
def test_bundled_robot_platforms_load_with_a_position_for_every_reservoir_slot(platform_id):
    platform = load_export_platform(platform_id)
    backend = platform.backend
    assert backend is not None
    assert len(backend.positions) == platform.reservoir.positions
    assert len(set(backend.positions)) == len(backend.positions), "two positions share a well"
    wash_labware, _ = backend.position(platform.reservoir.wash_position)
    assert backend.labware[wash_labware].multichannel
    for size in platform.plates:
        assert size in backend.plates
        assert backend.plates[size].well_capacity_ul == platform.plates[size].well_capacity_ul
    for set_ in backend.pipette_sets:
        if any(p.head for p in set_.pipettes):
            # two pipettes of one channel count (two singles): each has a head of its own
            heads = with_pipettes(platform, set_).handlers.liquid_handler.heads
            assert sorted(h.name for h in heads) == sorted(
                {p.head or next(h.name for h in platform.handlers.liquid_handler.heads
                                if h.channels == p.channels) for p in set_.pipettes})
            continue
        for head in platform.handlers.liquid_handler.heads:
            assert set_.for_channels(head.channels) is not None


def test_export_platforms_lists_exactly_the_bundled_files_with_a_backend():
    assert sorted(export_platforms()) == sorted(EXPORT_PLATFORMS)


def test_a_platform_without_backend_section_is_refused_with_the_choices():
    with pytest.raises(PlatformError, match="no robot backend section.*opentrons-ot2"):
        load_export_platform("bioforge")


def test_position_count_mismatch_is_a_clear_platform_error(variant):
    path = variant("opentrons-ot2", "short", **{"reservoir.columns": 61})
    with pytest.raises(PlatformError, match="60 places but the reservoir has 61"):
        load_export_platform(path)


def test_a_backend_position_naming_unknown_labware_is_refused(variant):
    path = variant("opentrons-ot2", "typo", **{"backend.waste": "bin/A1"})
    with pytest.raises(PlatformError, match="labware/WELL"):
        load_export_platform(path)


def _opentrons_definition(load_name: str) -> dict:
    import opentrons_shared_data

    root = Path(opentrons_shared_data.__file__).parent / "data" / "labware" / "definitions" / "2"
    versions = sorted((root / load_name).glob("*.json"), key=lambda p: int(p.stem))
    assert versions, f"Opentrons has no labware definition {load_name}"
    return json.loads(versions[-1].read_text())


@pytest.mark.robots
@pytest.mark.parametrize("platform_id", OPENTRONS)
def test_opentrons_labware_exists_and_capacities_match_opentrons_definitions(platform_id):
    backend = load_platform(platform_id).backend
    placements = [*backend.plates.values(), *backend.labware.values()]
    for placement in placements:
        definition = _opentrons_definition(placement.load_name)
        if placement.well_capacity_ul is not None:
            first = next(iter(definition["wells"].values()))
            assert first["totalLiquidVolume"] == pytest.approx(placement.well_capacity_ul), (
                placement.load_name)
        quirks = definition["parameters"].get("quirks") or []
        # A position marked for 8 tips must be a labware Opentrons centres 8 nozzles in.
        assert placement.multichannel == ("centerMultichannelOnWells" in quirks), (
            placement.load_name)
    for module in backend.modules.values():
        if module.adapter:
            _opentrons_definition(module.adapter)
    for set_ in backend.pipette_sets:
        for pipette in set_.pipettes:
            _opentrons_definition(pipette.tip_rack)


@pytest.mark.robots
def test_pylabrobot_resources_exist_and_capacities_match_pylabrobot():
    import pylabrobot.resources as resources

    backend = load_platform("pylabrobot-starlet").backend
    for key, placement in [*backend.labware.items(), *(("plate", p) for p in
                                                        backend.plates.values())]:
        factory = getattr(resources, placement.load_name, None)
        assert factory is not None, f"PyLabRobot has no resource {placement.load_name}"
        if placement.well_capacity_ul is None:
            continue
        resource = factory(name=key)
        container = resource.get_well("A1") if hasattr(resource, "get_well") else resource
        # PyLabRobot computes a volume from the well geometry; it may exceed the label.
        assert container.max_volume >= placement.well_capacity_ul * 0.99, placement.load_name
