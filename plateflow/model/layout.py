"""Plate layouts: which well holds what (blank, calibrant, sample, control, empty).

A layout is the second input of the compiler besides the structured protocol:
it decides which wells a step touches and, for sample-like dispenses, which
liquid each well receives.  Reading and writing CSV/JSON lives in
:mod:`plateflow.model.layout_io`.
"""

from __future__ import annotations

from enum import StrEnum
from functools import cached_property
from typing import Annotated, Literal

from pydantic import AfterValidator, BaseModel, ConfigDict, Field, model_validator

from plateflow.errors import LayoutError
from plateflow.model.concentration import ConcentrationUnit, convert
from plateflow.model.empty import empty_list
from plateflow.model.names import check_one_line
from plateflow.regex_cache import compile as re_compile  # kept on disk

PlateSize = Literal[96, 384, 1536]

_DIMENSIONS: dict[int, tuple[int, int]] = {96: (8, 12), 384: (16, 24), 1536: (32, 48)}


def row_name(index: int) -> str:
    """Row letters for a 0-based row index: A..Z, then AA, AB... (1536-well plates)."""
    if index < 26:
        return chr(ord("A") + index)
    return "A" + chr(ord("A") + index - 26)


_WELL_RE = re_compile(r"^([A-Za-z]{1,2})0*(\d{1,2})$")
_POSITIONS: dict[tuple[int, str], tuple[int, int]] = {}
_NAMES: dict[tuple[int, str], str] = {}
"""(plate size, well name as written) -> canonical name."""
_WELLS: dict[int, tuple[str, ...]] = {}
"""Plate size -> all well names in plate order (the compiler and simulator ask often)."""
_ORDER: dict[int, dict[str, int]] = {}
"""Plate size -> well name -> its index in plate order."""


class PlateFormat(BaseModel):
    """The geometry of a standard SBS plate: rows x columns."""

    model_config = ConfigDict(frozen=True)

    size: PlateSize = 96

    @property
    def rows(self) -> int:
        return _DIMENSIONS[self.size][0]

    @property
    def columns(self) -> int:
        return _DIMENSIONS[self.size][1]

    def row_names(self) -> list[str]:
        return [row_name(i) for i in range(self.rows)]

    def wells(self) -> list[str]:
        """All well names, row by row (A1, A2, ..., B1, ...)."""
        names = _WELLS.get(self.size)
        if names is None:
            names = _WELLS[self.size] = tuple(
                f"{r}{c}" for r in self.row_names() for c in range(1, self.columns + 1))
        return list(names)

    def order(self) -> dict[str, int]:
        """Canonical well name -> its 0-based index in plate order (row by row); shared,
        do not modify."""
        order = _ORDER.get(self.size)
        if order is None:
            order = _ORDER[self.size] = {name: i for i, name in enumerate(self.wells())}
        return order

    def position(self, well: str) -> tuple[int, int]:
        """0-based (row, column) of a well name; raises LayoutError for a well not on the plate."""
        # Compilers and simulators ask for the same few hundred names over and over.
        cached = _POSITIONS.get((self.size, well))
        if cached is not None:
            return cached
        match = _WELL_RE.match(well.strip())
        if not match:
            raise LayoutError(f"'{well}' is not a well name (expected e.g. A1 or H12)")
        letters, number = match.group(1).upper(), int(match.group(2))
        if len(letters) == 2 and letters[0] != "A":
            raise LayoutError(f"'{well}' is not a well name (rows after Z are AA, AB, ...)")
        row = ord(letters[0]) - ord("A") if len(letters) == 1 else 26 + ord(letters[1]) - ord("A")
        if not (0 <= row < self.rows and 1 <= number <= self.columns):
            last = f"{row_name(self.rows - 1)}{self.columns}"
            raise LayoutError(
                f"unknown well {letters}{number} on a {self.size}-well plate (A1 to {last})"
            )
        if len(_POSITIONS) < 100_000:
            _POSITIONS[(self.size, well)] = (row, number - 1)
        return row, number - 1

    def normalize(self, well: str) -> str:
        """Canonical spelling of a well name ("a01" -> "A1")."""
        cached = _NAMES.get((self.size, well))
        if cached is not None:
            return cached
        row, column = self.position(well)
        name = f"{row_name(row)}{column + 1}"
        if len(_NAMES) < 100_000:  # bounded, like _POSITIONS
            _NAMES[(self.size, well)] = name
        return name


class WellRole(StrEnum):
    BLANK = "blank"
    CALIBRANT = "calibrant"
    SAMPLE = "sample"
    CONTROL = "control"
    EMPTY = "empty"


SAMPLE_LIKE_ROLES = (WellRole.BLANK, WellRole.CALIBRANT, WellRole.SAMPLE, WellRole.CONTROL)

BUILTIN_TARGETS = ("all", "sample_like", "standards", "samples", "blanks", "controls")
"""The well groups every layout has (from the roles); a named group may not take these names."""

MAX_GROUP_NAME = 40


def check_group_name(name: str) -> str:
    """A well group's name (NSB, B0, QC1, "high control" ...) stripped, or ValueError saying
    why it cannot be one: empty, too long, not one line, or a built-in target's name."""
    name = check_one_line(name).strip()
    if not name:
        raise ValueError("a well group needs a name, e.g. NSB, B0 or QC1")
    if len(name) > MAX_GROUP_NAME:
        raise ValueError(f"the group name '{name[:20]}...' is longer than {MAX_GROUP_NAME} "
                         "characters: use a short name such as NSB, B0 or QC1")
    if name.lower() in BUILTIN_TARGETS:
        raise ValueError(f"'{name}' already names the wells of a role in every layout "
                         f"({', '.join(BUILTIN_TARGETS)}): choose another group name")
    return name


GroupName = Annotated[str, AfterValidator(check_group_name)]



def _unset(value: object) -> bool:
    """The fields added with units and dilutions dump only when set: a layout without them
    dumps as it did before they existed."""
    return value is None


class WellAssignment(BaseModel):
    """What one well holds in the experiment."""

    model_config = ConfigDict(extra="forbid")

    well: str
    role: WellRole
    level: int | None = Field(default=None, ge=0, description="Calibrant level (1 = highest).")
    concentration: float | None = Field(default=None, ge=0)
    sample: str | None = Field(default=None, description="Sample (or control) identifier.")
    replicate: int | None = Field(default=None, ge=1)
    group: GroupName | None = Field(
        default=None, description="A named well group the protocol text can aim at "
        "('NSB', 'B0', 'QC1'); one group a well.  The liquid still comes from the role.")
    start: str | None = Field(
        default=None, max_length=80, description="What the well holds before the run, put "
        "there by a person (\"medium (on cells)\", \"PBS\"): the run starts from it.")
    start_volume_ul: float | None = Field(
        default=None, ge=0, description="µL of ``start`` in the well before the run (0: a "
        "coating or cells with no liquid over them).")
    unit: ConcentrationUnit | None = Field(
        default=None, exclude_if=_unset, max_length=40, description="The unit of "
        "``concentration`` as the layout writes it (pg/mL, uM, ug, U/mL); none: bare numbers.")
    analyte: str | None = Field(
        default=None, exclude_if=_unset, max_length=80, description="What the concentration "
        "is of, as written after its unit ('100 ng/mL EGF': EGF).")
    dilution: float | None = Field(
        default=None, exclude_if=_unset, ge=1, description="The well holds its sample diluted "
        "this many times ('1:100' -> 100): each dilution of a sample is its own liquid.")
    label: str | None = Field(
        default=None, exclude_if=_unset, max_length=40, description="A name the layout gives "
        "in the level column of a well that is no calibrant ('NC', 'LPC'), beside its id.")

    @model_validator(mode="after")
    def _group_needs_a_role(self) -> WellAssignment:
        if self.group is not None and self.role is WellRole.EMPTY:
            raise ValueError(f"well {self.well} is empty but named in group '{self.group}': "
                             "an empty well receives nothing, give it a role or no group")
        if self.start is not None:
            self.start = check_one_line(self.start).strip() or None
        if self.start_volume_ul is not None and self.start is None:
            self.start = "starting liquid"  # a volume alone: the layout names no liquid
        for name in ("analyte", "label"):
            value = getattr(self, name)
            if value is not None:
                setattr(self, name, check_one_line(value).strip() or None)
        return self

    def concentration_text(self) -> str | None:
        """The concentration as a person reads it: '1000 pg/mL', '100 ng/mL EGF', '1000'."""
        if self.concentration is None:
            return None
        return " ".join(part for part in (f"{self.concentration:g}", self.unit, self.analyte)
                        if part)

    def concentration_as(self, unit: str | None) -> float | None:
        """The concentration in ``unit`` (a ConcentrationError when it is of another kind);
        a bare number is taken as it is (an old layout's calibrants have no unit)."""
        if self.concentration is None or unit is None or self.unit is None:
            return self.concentration
        return convert(self.concentration, self.unit, unit)

    def liquid(self) -> str:
        """The name of the liquid that goes in this well for a sample-like dispense.

        Replicates of the same blank, calibrant level, sample or control share a liquid; a
        sample at its own dilution is its own liquid ("sample mouse1 1:100"), since each
        dilution is a tube a person prepares.
        """
        name = self._liquid()
        if self.dilution is not None and name:
            return f"{name} 1:{self.dilution:g}"
        if self.concentration is not None and self.role in _BY_CONCENTRATION and name:
            # "staurosporine" at 2 µM and at 0.67 µM: two tubes a person prepares, never one
            return f"{name} {self.concentration_text()}"
        return name

    def _liquid(self) -> str:
        if self.role is WellRole.BLANK:
            return "blank"
        if self.role is WellRole.CALIBRANT:
            if self.level is not None:
                return f"calibrant {self.level}"
            if self.concentration is not None:
                return f"calibrant {self.concentration_text()}"
            return "calibrant"
        if self.role is WellRole.SAMPLE:
            return f"sample {self.sample}" if self.sample else "sample"
        if self.role is WellRole.CONTROL:
            return f"control {self.sample}" if self.sample else "control"
        return ""


_BY_CONCENTRATION = frozenset({WellRole.SAMPLE, WellRole.CONTROL})
"""Roles whose wells of one name at another concentration hold another liquid (calibrants
are named by their level or concentration already)."""


class PlateLayout(BaseModel):
    """All used wells of one plate with their roles. Wells not listed are empty."""

    model_config = ConfigDict(extra="forbid")

    plate: PlateFormat = Field(default_factory=PlateFormat)
    wells: list[WellAssignment] = Field(default_factory=empty_list)
    name: str = ""
    is_default: bool = Field(
        default=False,
        description="True only for the layout plateflow uses when the user gives none "
        "(default_layout()): the whole plate as one pooled sample.  The compiler then applies "
        "a step aimed at standards, blanks or controls to every well (an assumption) instead "
        "of refusing it, since the user never said where those wells are.",
    )

    @model_validator(mode="after")
    def _check_wells(self) -> PlateLayout:
        seen: dict[str, int] = {}
        for index, item in enumerate(self.wells):
            try:
                canonical = self.plate.normalize(item.well)
            except LayoutError as exc:
                raise LayoutError(f"layout entry {index + 1}: {exc}") from None
            if canonical in seen:
                raise LayoutError(
                    f"duplicate well {canonical} (entries {seen[canonical] + 1} and {index + 1})"
                )
            seen[canonical] = index
            item.well = canonical
        return self

    @cached_property
    def _by_well(self) -> dict[str, WellAssignment]:
        return {item.well: item for item in self.wells}

    def get(self, well: str) -> WellAssignment | None:
        # The keys are canonical names, so a hit needs no parsing (the compiler's case).
        item = self._by_well.get(well)
        return item if item is not None else self._by_well.get(self.plate.normalize(well))

    def _calibrant(self, liquid: str) -> WellAssignment | None:
        """The first calibrant well of ``liquid`` that gives a concentration."""
        for item in self.wells:
            if (item.role is WellRole.CALIBRANT and item.concentration is not None
                    and item.liquid() == liquid):
                return item
        return None

    def concentration_of(self, liquid: str) -> float | None:
        """The layout's concentration of a calibrant liquid ('calibrant 1'), if it gives one."""
        item = self._calibrant(liquid)
        return None if item is None else item.concentration

    def concentration_text_of(self, liquid: str) -> str | None:
        """That concentration as a person reads it, with its unit: '1000 pg/mL'."""
        item = self._calibrant(liquid)
        return None if item is None else item.concentration_text()

    def described(self, liquid: str) -> str:
        """A liquid's name as a person prepares it: 'calibrant 1 (1000 pg/mL)', or
        'calibrant 1 (concentration 1000)' when the layout gives no unit."""
        item = self._calibrant(liquid)
        if item is None or item.concentration is None:
            return liquid
        if item.level is None:  # 'calibrant 1000' (no level) is named by its value already
            return liquid
        if item.unit is None:
            # (named by its level, the name never holds the value: "calibrant 5" at 5 is
            # "calibrant 5 (concentration 5)", as "calibrant 1" at 1000 is)
            return f"{liquid} (concentration {item.concentration:g})"
        return f"{liquid} ({item.concentration_text()})"

    def used_wells(self) -> list[str]:
        """Non-empty wells in plate order (row by row)."""
        order = self.plate.order()
        used = [w.well for w in self.wells if w.role is not WellRole.EMPTY]
        return sorted(used, key=order.__getitem__)

    def wells_with_role(self, *roles: WellRole) -> list[str]:
        order = self.plate.order()
        chosen = [w.well for w in self.wells if w.role in roles]
        return sorted(chosen, key=order.__getitem__)

    def groups(self) -> dict[str, list[str]]:
        """The layout's named well groups: name -> wells in plate order, the groups in the
        plate order of their first well."""
        order = self.plate.order()
        named: dict[str, list[str]] = {}
        for item in sorted(self.wells, key=lambda w: order[w.well]):
            if item.group is not None:
                named.setdefault(item.group, []).append(item.well)
        return named

    def group(self, name: str) -> list[str] | None:
        """Wells of the named group ``name`` (any letter case: a text writes "nsb wells"),
        or None when the layout has no such group."""
        key = name.strip().casefold()
        for group, wells in self.groups().items():
            if group.casefold() == key:
                return wells
        return None

    def select(self, target: str | list[str]) -> list[str]:
        """Resolve a step's target (a built-in or named group, or a list of wells) to well
        names."""
        if isinstance(target, list):
            return [self.plate.normalize(w) for w in target]
        groups = {
            "all": lambda: self.used_wells(),
            "sample_like": lambda: self.wells_with_role(*SAMPLE_LIKE_ROLES),
            "standards": lambda: self.wells_with_role(WellRole.CALIBRANT),
            "samples": lambda: self.wells_with_role(WellRole.SAMPLE),
            "blanks": lambda: self.wells_with_role(WellRole.BLANK),
            "controls": lambda: self.wells_with_role(WellRole.CONTROL),
        }
        if target not in groups:
            named = self.group(target)
            if named is not None:
                return named
            names = [*groups, *self.groups()]
            raise LayoutError(f"unknown well group '{target}' (use one of {', '.join(names)})")
        return groups[target]()


def default_layout(size: PlateSize = 96) -> PlateLayout:
    """The layout used when none is given: every well of the plate is one pooled sample.

    Documented in the README: without ``--layout`` every step applies to the whole
    plate and a sample-like dispense draws one liquid called "sample".
    """
    plate = PlateFormat(size=size)
    return PlateLayout(
        plate=plate,
        wells=[WellAssignment(well=w, role=WellRole.SAMPLE) for w in plate.wells()],
        name=f"default: whole {size}-well plate as samples",
        is_default=True,
    )
