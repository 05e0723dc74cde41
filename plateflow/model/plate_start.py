"""What the plate holds before the run starts: :class:`PlateStart`.

Cell-based assays, and many others, begin with a plate that already holds something
this run did not put there: cells seeded the day before in 100 µL medium, a capture
antibody coated onto the wells, a plate blocked overnight, samples a person pipetted.
A :class:`PlateStart` says so, as the text (or the layout's ``start`` column) states it:
the liquid in those wells, its volume per well, what stays bound under it (cells, a
coating), and which wells.  The compiler starts its wells from it (``preloaded`` in the
command sequence), so the simulator, the bill of materials and every robot export start
from the same plate.

This module imports nothing from :mod:`plateflow.model.protocol`, which holds a list of
these (``StructuredProtocol.plate_start``).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from plateflow.model.names import OneLine
from plateflow.model.selection import WellSelection

StartGroup = Literal["all", "standards", "samples", "blanks", "controls", "sample_like"]
"""The named layout groups of :data:`plateflow.model.protocol.TargetName` (the same names;
repeated here so that protocol.py can import this module)."""

StartHow = Literal["seeded", "coated", "by hand", "layout"]


class PlateStart(BaseModel):
    """Wells that hold something at the start of the run, put there before it.

    ``liquid`` is what a tip meets in the wells (``medium``) at ``volume_ul`` µL per
    well; ``on`` is what stays in the well when that liquid is taken out (``cells``,
    ``capture antibody (coated)``).  A coating alone has no liquid and no volume.
    ``from_layout``: each well holds its own layout liquid (standards and samples a
    person pipetted before the run).
    """

    model_config = ConfigDict(extra="forbid")

    liquid: OneLine = Field(default="", description="The liquid in the wells at the start "
                            "(\"medium\"); empty for a coating with no liquid over it.")
    volume_ul: float | None = Field(
        default=None, ge=0, description="µL of that liquid per well; None: the text does "
        "not say (the compiler then refuses a liquid start and says how to give it).")
    on: OneLine = Field(default="", description="What stays in the wells when the liquid "
                        "is removed: \"cells\", \"HeLa cells\", \"capture antibody "
                        "(coated)\".")
    target: StartGroup | list[str] | WellSelection = Field(
        default="all", description="Which wells: a role group, layout groups or well names.")
    from_layout: bool = Field(default=False, description="Each well holds its own layout "
                              "liquid (standards and samples pipetted by hand).")
    how: StartHow = Field(default="seeded", description="How it got there: seeded (cells "
                          "plated before the run), coated (a pre-coated or pre-blocked "
                          "plate), by hand (a person pipetted it), layout (the layout's "
                          "start column).")
    line: int | None = Field(default=None, ge=1, description="Source line that says so.")
    text: str = Field(default="", description="The source sentence, as written.")

    def label(self) -> str:
        """The name the wells' liquid has in ledgers and robot scripts: ``medium (on
        cells)``, or the coating's name for a coating alone."""
        if self.liquid and self.on:
            return f"{self.liquid} (on {self.on})"
        return self.liquid or self.on or "previous solution"

    def coat_text(self) -> str:
        """``pre-coated with anti-IL-8 (coated)`` or ``pre-coated`` for a coating alone."""
        return f"pre-coated with {self.on}" if self.on and self.on != "coating" else \
            "pre-coated"

    def holds_liquid(self) -> bool:
        """True unless this is a coating with no liquid over it."""
        return bool(self.liquid) or self.from_layout

    def describe(self) -> str:
        """One line for structured.txt that the rule parser reads back as this start."""
        where = _where(self.target)
        source = f" (line {self.line})" if self.line else ""
        if not self.holds_liquid():
            return f"The plate is already {self.coat_text()} in {where} at the start{source}."
        volume = f"{_number(self.volume_ul)} µL/well of " if self.volume_ul is not None else ""
        liquid = "each well's own layout liquid" if self.from_layout else self.liquid
        over = f" over the seeded {self.on}" if self.on and self.how == "seeded" else (
            f" over the {self.on}" if self.on else "")
        hand = " (by hand)" if self.how == "by hand" else ""
        return (f"The plate already holds {volume}{liquid}{over} in {where} at the start"
                f"{hand}{source}.")


_GROUP_WORDS = {"all": "all wells", "standards": "the standard wells",
                "samples": "the sample wells", "blanks": "the blank wells",
                "controls": "the control wells", "sample_like": "the standard and sample wells"}


def _where(target: StartGroup | list[str] | WellSelection) -> str:
    if isinstance(target, WellSelection):
        return target.describe()
    if isinstance(target, list):
        return "wells " + ", ".join(target)
    return _GROUP_WORDS[target]


def _number(value: float | None) -> str:
    value = float(value or 0)
    return str(int(value)) if value.is_integer() else repr(value)


__all__ = ["PlateStart", "StartGroup", "StartHow"]
