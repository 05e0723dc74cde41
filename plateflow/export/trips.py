"""The user's trips to the robot: requests that follow one another are one stop.

Without a gripper every lid and plate move is a request to the user, and a read on a
bench reader is a chain of them (lid on, plate off the robot, lid off, read, lid on,
plate back).  The robot does nothing in between, so the user does them in one trip;
a script that stopped for each would make the user walk up six times.  A chain that
ends with the plate where it started becomes one pause naming every request in order
(nothing is dropped: each is still in the message, and counted as one intervention).
A chain that leaves the plate somewhere else keeps its moves, since the robot's own
software must move the plate in its deck map; only its pauses merge.
"""

from __future__ import annotations

from plateflow.export import actions as act

JOIN = " Then: "


def _by_hand(action: act.Action | act.StepHeader) -> bool:
    return isinstance(action, act.Pause) or (isinstance(action, act.MovePlate)
                                             and not action.gripper)


def _trip(users: list[act.Action], at: str) -> list[act.Action]:
    """One pause for a chain of requests that ends with the plate back at ``at``."""
    messages = [a.message for a in users if a.message]  # type: ignore[attr-defined]
    unlatch = at if at.startswith("module:") else ""  # lifted off the module and back
    return [act.Pause(step=users[0].step, rule=users[0].rule, message=JOIN.join(messages),
                      unlatch=unlatch)]


def _pauses_only(users: list[act.Action]) -> list[act.Action]:
    """The chain's moves kept, each run of pauses between them merged into one."""
    out: list[act.Action] = []
    for action in users:
        last = out[-1] if out else None
        if isinstance(action, act.Pause) and isinstance(last, act.Pause) and not last.unlatch:
            out[-1] = act.Pause(step=last.step, rule=last.rule,
                                message=f"{last.message}{JOIN}{action.message}")
        else:
            out.append(action)
    return out


def merge_trips(lowered: act.Lowered, start: str) -> None:
    """Merge each chain of by-hand requests in ``lowered`` into as few stops as honest.

    ``start`` is where the plate stands when the run begins (a lowering target: a deck
    slot, ``module:<name>`` or ``offdeck``).  Step headers inside a chain stay in front
    of it; ``pauses`` and ``hand_moves`` are recounted from the merged actions.
    """
    actions = lowered.actions
    merged: list[act.Action | act.StepHeader] = []
    at, index = start, 0
    while index < len(actions):
        action = actions[index]
        if not _by_hand(action):
            merged.append(action)
            if isinstance(action, act.MovePlate):
                at = action.target
            index += 1
            continue
        end = index
        while end < len(actions) and (_by_hand(actions[end])
                                      or isinstance(actions[end], act.StepHeader)):
            end += 1
        while isinstance(actions[end - 1], act.StepHeader):
            end -= 1  # a header after the chain starts the next step's actions
        chain = actions[index:end]
        users = [a for a in chain if not isinstance(a, act.StepHeader)]
        moves = [a for a in users if isinstance(a, act.MovePlate)]
        there = moves[-1].target if moves else at
        merged += [a for a in chain if isinstance(a, act.StepHeader)]
        if moves and there == at:
            merged += _trip(users, at)  # type: ignore[arg-type]
        else:
            merged += _pauses_only(users)  # type: ignore[arg-type]
        at, index = there, end
    lowered.actions = merged
    lowered.pauses = [a.message for a in merged if isinstance(a, act.Pause)]
    lowered.hand_moves = [a.message for a in merged
                          if isinstance(a, act.MovePlate) and not a.gripper]
