"""Fixtures for the robot-backend tests: bundled examples, robot simulators, platform variants.

Tests marked ``robots`` need opentrons (8.8.*) and PyLabRobot; they skip where those are
missing, except in CI (``CI=true``), where a missing simulator is a failure.  Opentrons
writes its config on first import, so ``OT_API_CONFIG_DIR`` points at a temporary folder
before anything imports it (once per session: the import takes seconds).  The folder's
helper module (``full_plate``) is put on sys.path (--import-mode=importlib).
"""

from __future__ import annotations

import importlib.util
import os
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

from plateflow.model.layout import PlateLayout
from plateflow.model.layout_io import read_layout
from plateflow.model.protocol import StructuredProtocol

REPO = Path(__file__).resolve().parents[2]
HERE = Path(__file__).resolve().parent
if str(HERE) not in sys.path:
    sys.path.insert(0, str(HERE))
EXAMPLES = REPO / "examples"
PLATFORMS = REPO / "plateflow" / "platforms"

if "OT_API_CONFIG_DIR" not in os.environ:
    os.environ["OT_API_CONFIG_DIR"] = tempfile.mkdtemp(prefix="plateflow-ot-config-")


def _have(module: str) -> bool:
    return importlib.util.find_spec(module) is not None


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    missing = [m for m in ("opentrons", "pylabrobot") if not _have(m)]
    if not missing or os.environ.get("CI") == "true":
        return  # in CI the tests run and fail loudly: CI must pip install '.[robots]'
    for item in items:
        if "robots" in item.keywords:
            item.add_marker(pytest.mark.skip(reason=f"{', '.join(missing)} not installed"))


@dataclass(frozen=True)
class Example:
    """One bundled example: a structured protocol and its layout."""

    name: str
    protocol: StructuredProtocol
    layout: PlateLayout


def _text_examples() -> list[str]:
    return sorted(p.stem for p in EXAMPLES.glob("*.txt") if (
        EXAMPLES / f"{p.stem}_layout.csv").exists())


EXAMPLE_NAMES = ["fig5_structured", *_text_examples()]
"""Every bundled example: the Fig. 5 structured protocol and each ``examples/*.txt``."""


def load_example(name: str) -> Example:
    if name == "fig5_structured":
        protocol = StructuredProtocol.model_validate_json(
            (EXAMPLES / "fig5_structured.json").read_text(encoding="utf-8"))
        return Example(name, protocol, read_layout(EXAMPLES / "fig5_layout.csv"))
    try:
        from plateflow.parse import parse_protocol
    except ImportError:
        pytest.skip("plateflow.parse.parse_protocol is not written yet")
    text = (EXAMPLES / f"{name}.txt").read_text(encoding="utf-8")
    return Example(name, parse_protocol(text), read_layout(EXAMPLES / f"{name}_layout.csv"))


@pytest.fixture(params=EXAMPLE_NAMES)
def example(request: pytest.FixtureRequest) -> Example:
    return load_example(request.param)


def platform_variant(tmp_path: Path, base: str, name: str, **changes: object) -> Path:
    """Write a copy of a bundled platform file with nested keys changed ("a.b.c": value)."""
    data = yaml.safe_load((PLATFORMS / f"{base}.yaml").read_text(encoding="utf-8"))
    data["id"] = name
    for dotted, value in changes.items():
        node = data
        *parents, last = dotted.split(".")
        for key in parents:
            node = node[int(key) if isinstance(node, list) or key.isdigit() else key]
        node[int(last) if last.isdigit() else last] = value
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


@pytest.fixture
def variant(tmp_path: Path):
    """``variant(base, name, **changes)``: a changed copy of a bundled platform file."""
    return lambda base, name, **changes: platform_variant(tmp_path, base, name, **changes)


@pytest.fixture
def deepwell_ot2(tmp_path: Path) -> Path:
    """The OT-2 with a 2 mL deep-well plate as the sample plate (room for 400 µL)."""
    return platform_variant(
        tmp_path, "opentrons-ot2", "ot2-deepwell",
        **{"plates.96.well_capacity_ul": 2000,
           "backend.plates.96": {"load_name": "nest_96_wellplate_2ml_deep", "location": "2",
                                 "label": "sample plate", "well_capacity_ul": 2000}})
