"""Synthetic plates for the analysis tests: known curves, fixed-seed noise."""

from __future__ import annotations

import os
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import pytest
import typer

from plateflow.model.analysis import PlateReads
from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole

try:
    import numpy as np
except ModuleNotFoundError:  # the 'analysis' extra; every test here is skipped without it
    np = None  # type: ignore[assignment]

HERE = Path(__file__).resolve().parent


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if np is not None or os.environ.get("CI") == "true":
        return  # in CI a missing extra fails loudly instead
    skip = pytest.mark.skip(reason="numpy not installed: pip install -e '.[analysis]'")
    for item in items:
        if HERE in item.path.parents:
            item.add_marker(skip)

ELISA_STANDARDS = [1000, 500, 250, 125, 62.5, 31.25, 15.625, 0]
TRUE_4PL = (0.04, 1.2, 200.0, 2.6)  # a, b, c, d: rises from 0.04 to 2.6
TRUE_LINEAR = (0.05, 0.03)  # intercept, slope


@dataclass
class SyntheticPlate:
    """Reads and layout of a made-up plate plus the truth they were made from."""

    reads: PlateReads
    layout: PlateLayout
    true_concentrations: dict[str, float] = field(default_factory=dict)
    blank: float = 0.0


def make_plate(
    curve: Callable[..., float],
    params: tuple[float, ...],
    standards: list[float],
    samples: dict[str, float],
    *,
    replicates: int = 3,
    noise_cv: float = 0.02,
    blank: float = 0.05,
    seed: int = 0,
    sample_errors: dict[str, float] | None = None,
    size: int = 96,
) -> SyntheticPlate:
    """Calibrants, samples and blanks in replicate, signal = curve(conc) * (1 + noise) + blank.

    ``sample_errors`` multiplies the last replicate of a sample (a pipetting error that makes
    its CV high on purpose).
    """
    rng = np.random.default_rng(seed)
    plate = PlateFormat(size=size)
    wells_iter = iter(plate.wells())
    assignments: list[WellAssignment] = []
    values: dict[str, float] = {}

    def signal(conc: float) -> float:
        return float(curve(conc, *params)) * (1 + rng.normal(0, noise_cv)) + blank

    for level, conc in enumerate(sorted(standards, reverse=True), start=1):
        for rep in range(1, replicates + 1):
            well = next(wells_iter)
            assignments.append(WellAssignment(well=well, role=WellRole.CALIBRANT, level=level,
                                              concentration=conc, replicate=rep))
            values[well] = signal(conc)
    for rep in range(1, replicates + 1):
        well = next(wells_iter)
        assignments.append(WellAssignment(well=well, role=WellRole.BLANK, replicate=rep))
        values[well] = blank + rng.normal(0, 0.001)
    for name, conc in samples.items():
        for rep in range(1, replicates + 1):
            well = next(wells_iter)
            assignments.append(WellAssignment(well=well, role=WellRole.SAMPLE, sample=name,
                                              replicate=rep))
            factor = (sample_errors or {}).get(name, 1.0) if rep == replicates else 1.0
            values[well] = (signal(conc) - blank) * factor + blank
    return SyntheticPlate(
        reads=PlateReads(plate=plate, values=values, source="synthetic"),
        layout=PlateLayout(plate=plate, wells=assignments),
        true_concentrations=dict(samples),
        blank=blank,
    )


def cli_args(*args: str) -> list[str]:
    """Arguments for the real plateflow app, whichever shape typer gives it.

    Typer runs a lone command directly and a group by name; while other developers' commands
    are still unregistered the app may be either.
    """
    from plateflow.cli.main import app

    command = typer.main.get_command(app)
    # Typer vendors its own click, so test for a group by what it has, not by class.
    return ["analyze", *args] if hasattr(command, "commands") else list(args)


@pytest.fixture
def elisa_plate() -> SyntheticPlate:
    from plateflow.analysis.models import four_pl

    return make_plate(four_pl, TRUE_4PL, ELISA_STANDARDS,
                      {"S1": 30.0, "S2": 120.0, "S3": 450.0}, seed=1)
