"""Tip hygiene and dry wells: what the simulator tracks beyond volumes.

Tip hygiene: every tip remembers the first thing it touched besides a clean source
liquid: the contents of plate wells (aspirating from them, mixing in them, or
dispensing into liquid from below its surface) or the solution waste.  Such a tip
may not aspirate from a reservoir position again, a shared source every later well
draws from.  A sequence planned with the ``seed`` wash policy (the paper's Fig. 5)
does this on purpose; there each return is counted and reported as a warning
instead of a rejection.

A well that held another liquid earlier and was emptied (washed wells) still carries
a film of it: a tip that dispenses into it from the bottom touches that residue and is
as dirty as one that went into liquid (:func:`touch_residue`).

Dry wells: a well that held liquid and was emptied stands dry until the next
addition; the longest such time (on the run clock, command durations included) is
part of the result, because wells of an ELISA must not dry between steps.  Only the
layout's used wells count: a free well a wash fills and empties with its column holds
no assay (:mod:`plateflow.compile.wash_columns`).
"""

from __future__ import annotations

from plateflow.simulate.state import RobotState, Vessel


class HygieneError(Exception):
    """A tip that touched wells or the waste would go back into a shared source."""


def touch(state: RobotState, tips: list[int], what: str, index: int, *values: str) -> None:
    """The ``tips`` touched ``what`` (well contents, the waste) at command ``index``.

    With ``values``, ``what`` is a ``str.format`` template of them, filled in only for a
    tip that was clean: most tips of a run touch something again and again, and only
    the first thing each touched is kept.
    """
    dirt = state.tip_dirt
    for tip in tips:
        if tip not in dirt:
            if values:
                what, values = what.format(*values), ()
            dirt[tip] = (what, index)


def touch_residue(state: RobotState, tips: list[int], contents: list[Vessel],
                  wells: list[str], vessels: list[Vessel], index: int) -> None:
    """Tips dispensing from the bottom into emptied wells touch what those wells held.

    A well is residue-laden when its ledger shows a liquid the tip does not carry (what
    was washed or emptied out of it); the tip that met it may not enter a source again.
    """
    carried = {liquid for tip in contents for liquid in tip.parts}
    for well, vessel in zip(wells, vessels, strict=True):
        held = {e.liquid for e in vessel.entries if e.kind == "add"} - carried
        if held:
            touch(state, tips, "the residue of {} in emptied well {} (dispensed from the "
                  "bottom)", index, sorted(held)[0], well)
            return


def check_source(state: RobotState, tips: list[int], position: int, liquid: str,
                 index: int) -> None:
    """Refuse (or, under the seed wash policy, count) a dirty tip entering a reservoir."""
    dirt = state.tip_dirt
    for dirty in tips:  # a loop, not next() of a generator: every fill draw asks
        if dirty in dirt:
            break
    else:
        return
    what, where = dirt[dirty]
    if state.wash_policy == "seed":
        seen = state.source_returns.setdefault((position, liquid), [0, index])
        seen[0] += 1
        return
    raise HygieneError(
        f"tip hygiene: tip {dirty} touched {what} (command {where + 1}, counted from 1) and "
        f"would go back into reservoir {position} ({liquid}), a shared source: take fresh "
        "tips, dispense into "
        "liquid from above (DISPENSE above=true), and empty wells with tips that never "
        "return to a source")


def hygiene_warnings(state: RobotState) -> list[str]:
    """One line per reservoir position that dirty tips went back into (seed policy)."""
    return [f"tip hygiene (seed wash policy): {count} aspiration(s) from reservoir "
            f"{position} ({liquid}) with tips that had touched the waste or well contents, "
            f"first at command {first + 1}: compile with the hygienic wash policy, whose fill "
            "tips stay clean and whose emptying tips never return to a source"
            for (position, liquid), (count, first) in sorted(state.source_returns.items())]


def emptied(state: RobotState, well: str, at: float) -> None:
    """``well`` holds nothing any more at run time ``at`` (s); only the assay's wells
    (``RobotState.dry_wells``) are timed."""
    if state.dry_wells is None or well in state.dry_wells:
        state.empty_since[well] = at


def refilled(state: RobotState, well: str, at: float, step: int | None) -> None:
    """Liquid goes into ``well`` at ``at``: close its dry interval, keep the longest."""
    since = state.empty_since.pop(well, None)
    if since is not None and at - since > state.longest_dry[0]:
        state.longest_dry = (at - since, well, step)
