"""Cases the bench scripts share: a full-plate 96-well ELISA written as a structured protocol."""

from __future__ import annotations

from plateflow.model.layout import PlateLayout, WellAssignment, WellRole
from plateflow.model.protocol import StructuredProtocol


def full_plate_elisa() -> tuple[StructuredProtocol, PlateLayout]:
    """Calibrants in columns 1-2 (8 levels), 40 duplicate samples: 8-channel and single."""
    wells = []
    for i, row in enumerate("ABCDEFGH"):
        wells += [WellAssignment(well=f"{row}{c}", role=WellRole.CALIBRANT, level=i + 1)
                  for c in (1, 2)]
    for column in range(3, 13):
        wells += [WellAssignment(well=f"{row}{column}", role=WellRole.SAMPLE,
                                 sample=f"S{(column - 3) * 4 + i // 2 + 1}")
                  for i, row in enumerate("ABCDEFGH")]
    wash = {"op": "wash", "repeats": 4, "volume_ul": 300}
    protocol = StructuredProtocol.model_validate({"kit_title": "full-plate ELISA", "instrument": [
        {"op": "dispense", "reagent": "sample", "from_layout": True, "volume_ul": 100},
        {"op": "incubate", "duration_s": 7200, "temperature_c": 37, "shake_rpm": 500}, wash,
        {"op": "dispense", "reagent": "detection antibody", "volume_ul": 100},
        {"op": "incubate", "duration_s": 3600}, wash,
        {"op": "dispense", "reagent": "TMB substrate", "volume_ul": 100},
        {"op": "incubate", "duration_s": 1800},
        {"op": "dispense", "reagent": "stop solution", "volume_ul": 50},
        {"op": "read", "wavelength_nm": 450}]})
    return protocol, PlateLayout(wells=wells, name="full plate")


def full_plate_cells() -> tuple[StructuredProtocol, PlateLayout]:
    """An MTT run on cells seeded in all 96 wells: medium out, MTT in; medium out, DMSO in."""
    wells = [WellAssignment(well=f"{row}{column}", role=WellRole.SAMPLE, sample="cells")
             for row in "ABCDEFGH" for column in range(1, 13)]
    protocol = StructuredProtocol.model_validate({
        "kit_title": "full-plate MTT",
        "plate_start": [{"liquid": "medium", "volume_ul": 100, "on": "cells", "how": "seeded",
                         "target": "all"}],
        "instrument": [
            {"op": "remove"},
            {"op": "dispense", "reagent": "MTT solution", "volume_ul": 100},
            {"op": "incubate", "duration_s": 10800, "temperature_c": 37},
            {"op": "remove"},
            {"op": "dispense", "reagent": "DMSO", "volume_ul": 100},
            {"op": "shake", "duration_s": 600, "speed_rpm": 300},
            {"op": "read", "wavelength_nm": 570}]})
    return protocol, PlateLayout(wells=wells, name="full plate of cells")
