"""What a validator is shown: the original text and everything made from it."""

from __future__ import annotations

from typing import Protocol, runtime_checkable

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import Platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate.result import SimulationResult
from plateflow.validate.findings import Verdict


class Subject(BaseModel):
    """One attempt's outputs plus the text they came from.

    ``protocol`` is None for LLM direct mapping, which produces commands only.
    """

    model_config = ConfigDict(extra="forbid")

    text: str
    layout: PlateLayout
    protocol: StructuredProtocol | None = None
    sequence: CommandSequence
    simulation: SimulationResult
    platform: Platform | None = Field(default=None, exclude=True)
    """The platform the plan was made and simulated for (a robot's, with the pipettes it
    mounts and the plate's home for the run), so that the checks on its clock and its
    moves judge the plan the export lowers; None: the validator's own platform."""


@runtime_checkable
class Validator(Protocol):
    """Anything that judges a :class:`Subject`."""

    name: str

    def validate(self, subject: Subject) -> Verdict: ...
