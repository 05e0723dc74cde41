"""Where the liquid handler works: plate wells, reservoir positions, the waste, deck slots.

The locations the commands of :mod:`plateflow.model.commands` name (a liquid location is
the sample plate, a list of wells one per active channel, a reservoir position, or the
solution waste; a slot is one place on a deck).  Commands never mutate them, so one
instance may serve many commands.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, SerializeAsAny


class PlateWells(BaseModel):
    """Wells of the sample plate, one per active channel, in channel order."""

    model_config = ConfigDict(extra="forbid")
    kind: Literal["plate"] = "plate"
    wells: list[str]


class ReservoirPosition(BaseModel):
    """One position of the reagent reservoir grid (1-based)."""

    model_config = ConfigDict(extra="forbid")
    kind: Literal["reservoir"] = "reservoir"
    position: int = Field(ge=1)


class SolutionWaste(BaseModel):
    model_config = ConfigDict(extra="forbid")
    kind: Literal["waste"] = "waste"


# SerializeAsAny (here and on Command): a dump serializes each location and command with
# its own class's serializer instead of matching it against the union's members first,
# which cost about as much again (a 1536-well plan's JSON: 0.12 s -> 0.07 s).  Every
# instance is one of the members (validation and the compiler's trusted build make no
# other), so the JSON is the same.
LiquidLocation = Annotated[PlateWells | ReservoirPosition | SolutionWaste,
                           Field(discriminator="kind"), SerializeAsAny()]


class SlotRef(BaseModel):
    """A slot on a deck, by the names in the platform file (e.g. main / heating_plate)."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    deck: str
    slot: str
