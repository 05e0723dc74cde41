"""The user's trips to the robot: requests that follow one another are one stop.

Without a gripper every lid and plate move is a request to the user, and a read on a
bench reader is a chain of them (lid on, plate off the robot, lid off, read, lid on,
plate back).  The robot does nothing in between, so the user does them in one trip;
a script that stopped for each would make the user walk up six times.  A chain that
ends with the plate where it started becomes one pause naming every request in order
(nothing is dropped: each is still in the message, and counted as one intervention).
A chain that leaves the plate somewhere else keeps its moves, since the robot's own
software must move the plate in its deck map; its pauses merge into the move next to them
(the script's stop for the move by hand names them: "Put the lid on the plate. Then: Move
the plate to: ..."), so that a lid put on for a heated incubation, or taken off after it,
costs no stop of its own where the plate goes onto the module by hand anyway.  A module
switched off or pre-heated between two requests (no plate on it, nothing the user waits
for) does not split the chain: it follows the stop.  The run's last chain
(no robot work after it) ends with its last real request, the read: lids put back on and a
plate carried back to a robot that has nothing left to do are no part of the assay.
"""

from __future__ import annotations

from dataclasses import replace

from plateflow.export import actions as act

JOIN = act.THEN
_LIDS = frozenset({act.LID_ON, act.LID_OFF})


def _by_hand(action: act.Action | act.StepHeader) -> bool:
    return isinstance(action, act.Pause) or (isinstance(action, act.MovePlate)
                                             and not action.gripper)


def _passive(action: act.Action | act.StepHeader) -> bool:
    """A module switched off or pre-heated: nothing the user or the plate waits for."""
    return isinstance(action, act.StopTemperature) or (
        isinstance(action, act.SetTemperature) and action.preheat)


def _trip(users: list[act.Action], at: str) -> list[act.Action]:
    """One pause for a chain of requests that ends with the plate back at ``at``."""
    messages = [a.message for a in users if a.message]  # type: ignore[attr-defined]
    unlatch = at if at.startswith("module:") else ""  # lifted off the module and back
    return [act.Pause(step=users[0].step, rule=users[0].rule, message=JOIN.join(messages),
                      unlatch=unlatch)]


def _last_trip(users: list[act.Action]) -> act.Pause | None:
    """The run's last chain as one pause that ends with its last request that is neither a
    lid nor a plate move (the read), or None when it has no such request."""
    requests: list[str] = []
    last_real = -1
    for action in users:
        parts = act.requests_of(action.message) if action.message else []  # type: ignore
        for part in parts:
            if isinstance(action, act.Pause) and part not in _LIDS:
                last_real = len(requests)
            requests.append(part)
    if last_real < 0:
        return None
    message = JOIN.join(requests[:last_real + 1])
    return act.Pause(step=users[0].step, rule=users[0].rule, message=message)


def _leading_moves(users: list[act.Action]) -> list[act.MovePlate]:
    """The moves by hand onto deck slots that open the run's last chain (the plate back from
    a module), before it goes off the robot or the user is asked anything else."""
    lead: list[act.MovePlate] = []
    for action in users:
        if not isinstance(action, act.MovePlate) or action.target == "offdeck":
            break
        lead.append(action)
    return lead


def _pauses_only(users: list[act.Action]) -> list[act.Action]:
    """The chain's moves kept, each run of pauses merged into the move next to it (the move
    before it, else the one after), or into one pause where the chain has no move."""
    out: list[act.Action] = []
    for action in users:
        last = out[-1] if out else None
        if isinstance(action, act.Pause) and not action.unlatch and isinstance(
                last, act.Pause | act.MovePlate) and not getattr(last, "unlatch", ""):
            out[-1] = replace(last, message=act.join_requests(last.message, action.message))
        elif isinstance(action, act.MovePlate) and isinstance(last, act.Pause) \
                and not last.unlatch:
            out[-1] = replace(action, message=act.join_requests(last.message, action.message))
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
        while end < len(actions) and (_by_hand(actions[end]) or _passive(actions[end])
                                      or isinstance(actions[end], act.StepHeader)):
            end += 1
        while not _by_hand(actions[end - 1]):
            end -= 1  # a header after the chain starts the next step's actions
        chain = actions[index:end]
        users = [a for a in chain if not isinstance(a, act.StepHeader)]
        moves = [a for a in users if isinstance(a, act.MovePlate)]
        there = moves[-1].target if moves else at
        merged += [a for a in chain if isinstance(a, act.StepHeader)]
        after = [a for a in chain if _passive(a)]  # they follow the stop
        users = [a for a in users if not _passive(a)]
        last = _last_trip(users) if any(m.target == "offdeck" for m in moves) and all(
            isinstance(a, act.StepHeader) or _passive(a)
            for a in actions[end:]) else None  # type: ignore
        lead = _leading_moves(users) if last is not None else []
        if lead:  # back onto a deck slot first: the script's deck map keeps that move (the
            # plate stands where it was pipetted), and the last requests ride on its stop
            rest = _last_trip(users[len(lead):])
            merged += lead[:-1]
            merged.append(replace(lead[-1], message=act.join_requests(
                lead[-1].message, rest.message) if rest is not None else lead[-1].message))
            there = lead[-1].target
        elif last is not None:
            unlatch = at if at.startswith("module:") else ""
            merged.append(act.Pause(step=last.step, rule=last.rule, message=last.message,
                                    unlatch=unlatch))
            there = at  # the script's deck map: nothing moves after the run's end
        elif moves and there == at:
            merged += _trip(users, at)  # type: ignore[arg-type]
        else:
            merged += _pauses_only(users)  # type: ignore[arg-type]
        merged += after
        at, index = there, end
    lowered.actions = merged
    lowered.pauses = [a.message for a in merged if isinstance(a, act.Pause)]
    lowered.hand_moves = [a.message for a in merged
                          if isinstance(a, act.MovePlate) and not a.gripper]
