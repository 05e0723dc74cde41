"""Fixtures for the core tests: the reference robot, the Fig. 5 example, small builders."""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.model.commands import CommandSequence
from plateflow.model.layout_io import read_layout
from plateflow.model.platform import Platform, load_platform
from plateflow.model.protocol import StructuredProtocol

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.fixture
def bioforge() -> Platform:
    return load_platform("bioforge")


@pytest.fixture
def fig5_protocol() -> StructuredProtocol:
    return StructuredProtocol.model_validate_json(
        (EXAMPLES / "fig5_structured.json").read_text(encoding="utf-8"))


@pytest.fixture
def fig5_layout():
    return read_layout(EXAMPLES / "fig5_layout.csv")


@pytest.fixture
def examples_dir() -> Path:
    return EXAMPLES


@pytest.fixture
def sequence_of():
    """Build a CommandSequence from command models (for hand-written, broken programs)."""

    def build(*commands, reservoirs=None, plate_size=96, preloaded=None,
              wash_policy="hygienic") -> CommandSequence:
        return CommandSequence(platform="bioforge", plate_size=plate_size,
                               commands=list(commands), reservoirs=reservoirs or {},
                               preloaded=preloaded or {}, wash_policy=wash_policy)

    return build
