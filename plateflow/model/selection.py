"""A step target that names layout groups and roles, and may leave some out.

"into the NSB wells", "to the standard, zero standard and sample wells", "to every well
except the NSB wells": a :class:`WellSelection` keeps the names the text uses (roles such
as ``standards``, or layout group names such as ``NSB``, ``B0``), and the compiler
resolves them against the layout (compile/group_targets.py), refusing a name the layout
does not have instead of falling back to every well.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, field_validator

from plateflow.model.empty import empty_dict, empty_list
from plateflow.regex_cache import compile as re_compile  # kept on disk

ROLE_TARGETS = ("all", "sample_like", "standards", "samples", "blanks", "controls")
"""Names every layout resolves from its roles (the built-in targets)."""


def _clean(names: list[str]) -> list[str]:
    out: list[str] = []
    for name in names:
        name = " ".join(str(name).split())
        if not name:
            raise ValueError("a well-selection name is empty: name a role (standards, "
                             "samples, blanks, controls) or a layout group (NSB, B0 ...)")
        if name not in out:
            out.append(name)
    return out


class WellSelection(BaseModel):
    """Wells named by roles and layout groups: ``include`` minus ``exclude``.

    ``include`` empty means every used well ("every well except the NSB wells").
    ``fallback`` maps a group name to the roles tried when the layout has no such group
    ("zero standard" is group ``B0``, else the control wells, else the blanks).
    """

    model_config = ConfigDict(extra="forbid")

    include: list[str] = Field(default_factory=empty_list)
    exclude: list[str] = Field(default_factory=empty_list)
    fallback: dict[str, list[str]] = Field(
        default_factory=empty_dict,
        description="Group name -> role targets tried in turn when the layout has no group "
                    "of that name (e.g. {'B0': ['controls', 'blanks']}: a sandwich kit's "
                    "zero standard is its blank).")
    phrase: str = Field(default="", description="The destination as the text words it.")

    @field_validator("include", "exclude")
    @classmethod
    def _names(cls, value: list[str]) -> list[str]:
        return _clean(value)

    def describe(self) -> str:
        """The selection in words: "the NSB wells", "all wells except the NSB wells"."""
        text = f"the {_words(self.include)} wells" if self.include else "all wells"
        if self.exclude and all(is_well_like(n) for n in self.exclude):
            text += f" except wells {_words(self.exclude)}"  # "except wells A1 and A2"
        elif self.exclude:
            text += f" except the {_words(self.exclude)} wells"
        return text


_WELL = re_compile(r"[A-Za-z]{1,2}\d{1,2}")


def is_well_like(name: str) -> bool:
    """``name`` is written as a well ("A1", "AF48"), not as a role or a group word (whether
    the plate has that well is the layout's to say)."""
    return bool(_WELL.fullmatch(name))

_NOUN = {"standards": "standard", "samples": "sample", "blanks": "blank",
         "controls": "control", "sample_like": "standard and sample", "all": "used"}


def _words(names: list[str]) -> str:
    words = [_NOUN.get(n, n) for n in names]
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def names_wells(target: object) -> bool:
    """A dispense target that names the wells it reaches: explicit wells, groups or the
    blank or control role ("into the NSB wells", "to wells B1-C2", "to the blank wells");
    not the whole plate, the standards and samples, nor "every well except ..."."""
    if isinstance(target, list):
        return bool(target)
    if isinstance(target, WellSelection):
        return bool(target.include)
    return target in ("blanks", "controls")


__all__ = ["ROLE_TARGETS", "WellSelection", "is_well_like", "names_wells"]
