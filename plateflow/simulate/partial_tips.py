"""The partial tip pickup rule: which tips a head's partial nozzle layout may take.

Split from :mod:`plateflow.simulate.pipetting` (its INSTALL asks) with :class:`Rejected`,
which every handler raises.
"""

from __future__ import annotations

from plateflow.simulate.state import RobotState


class Rejected(Exception):
    """A command's precondition failed; the message says why and how to fix it."""


def check_partial_tips(state: RobotState, tips: list[int]) -> None:
    """A partial pickup takes neighbouring tips of one rack column from the back row forward.

    Tip ``i`` sits in column ``i // rows``, row ``i % rows`` (A first).  The nozzles not
    used hang over the rows above (the back of the rack, behind the H1 nozzle that leads),
    so the rows above must be empty already: tips are taken from row A forward, and a
    later full-column pickup of a started column is refused (its tips are used).
    """
    rows = state.platform.tips.rows
    ordered = sorted(tips)
    column = ordered[0] // rows
    if ordered[-1] // rows != column or ordered != list(range(ordered[0], ordered[-1] + 1)):
        raise Rejected(f"a partial tip pickup of tips {', '.join(map(str, tips))} must take "
                       "neighbouring tips of one rack column")
    above = range(column * rows, ordered[0])
    left = [t for t in above if t not in state.used_tips]
    if left:
        raise Rejected(f"a partial tip pickup of tips {', '.join(map(str, tips))} leaves "
                       f"unused tips {', '.join(map(str, left))} under the idle nozzles: take "
                       "the tips of a column from the back row (A) forward")
