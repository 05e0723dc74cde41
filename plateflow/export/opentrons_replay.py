"""Running an exported Opentrons script on ``opentrons.simulate`` and reading its run log.

:func:`simulate_script` runs a script through ``opentrons.simulate`` in a fenced child
process (:mod:`plateflow.export.sandbox`; Opentrons' config folder is kept out of the
user's home unless ``OT_API_CONFIG_DIR`` is set) and returns its liquid events as plain
data; :func:`ledger_from_events` rebuilds the per-well ledger from them for the
cross-check.  The run log names the well of each command's primary nozzle; the wells of
the other nozzles follow from the labware geometry and the pipette's nozzle layout.
"""

from __future__ import annotations

import contextlib
import importlib.util
import io
import os
from functools import lru_cache
from typing import Any

from plateflow.errors import PlatformError, SimulationError
from plateflow.export import sandbox
from plateflow.export.actions import PLATE
from plateflow.export.ledger import LedgerFold, Place
from plateflow.export.plan import Plan
from plateflow.export.plate_colour import plate_labware
from plateflow.simulate import WellLedger

CHANNEL_SPACING_MM = 9.0
"""Distance between neighbouring nozzles of an Opentrons multi-channel pipette."""


@lru_cache(maxsize=1)
def simulate_module() -> Any:
    """Import ``opentrons.simulate`` once (about 3 s), its config kept out of ``~/.opentrons``.

    Called in the sandbox child (:mod:`plateflow.export.sandbox_child`), never in the
    plateflow process that wrote the script.
    """
    if "OT_API_CONFIG_DIR" not in os.environ:
        os.environ["OT_API_CONFIG_DIR"] = sandbox.config_dir()
    try:
        # Opentrons prints config notices while importing; they are no business of ours.
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(
                io.StringIO()):
            import opentrons.simulate as simulate_module
    except ImportError as exc:
        raise PlatformError(
            "the Opentrons simulator is not installed: pip install 'plateflow[robots]' "
            f"(opentrons==8.8.*) ({exc})") from None
    return simulate_module


def simulate_script(text: str) -> list[dict[str, Any]]:
    """Run a protocol through ``opentrons.simulate`` in the sandbox; its liquid events.

    Each event is ``{"kind": "aspirate"|"dispense", "mount", "labware", "wells",
    "volume"}`` (one well per nozzle) or ``{"kind": "drop", "mount", "channels"}``.
    Raises SimulationError with Opentrons' own message when it refuses the script.
    """
    if importlib.util.find_spec("opentrons") is None:
        raise PlatformError("the Opentrons simulator is not installed: pip install "
                            "'plateflow[robots]' (opentrons==8.8.*)")
    return sandbox.run_script("opentrons", text)["events"]


def run_and_collect(module: Any, text: str) -> list[dict[str, Any]]:
    """Simulate ``text`` with ``module`` (``opentrons.simulate``) here; its liquid events."""
    try:
        runlog, _ = module.simulate(io.StringIO(text), file_name="protocol.py")
    except Exception as exc:  # Opentrons raises many types; its message is the point
        detail = str(exc)
        marker = "detail='"
        if marker in detail:  # keep the human part of a ProtocolEngine error
            detail = detail.split(marker, 1)[1].split("', errorInfo", 1)[0]
        raise SimulationError(f"opentrons.simulate rejects the exported script: "
                              f"{type(exc).__name__}: {detail[:600]}") from None
    return _runlog_events(runlog)


def _well_boxes(labware: Any) -> list[tuple[str, float, float, float, float]]:
    """(name, centre x, centre y, half width, half depth) of every well, where it stands now."""
    boxes = []
    for candidate in labware.wells():
        centre = candidate.center().point
        boxes.append((candidate.well_name, centre.x, centre.y,
                      (candidate.length or candidate.diameter or 0) / 2,
                      (candidate.width or candidate.diameter or 0) / 2))
    return boxes


def _channel_wells(location: Any, channels: int,
                   cache: dict[tuple[int, str], list[tuple[str, float, float, float, float]]],
                   front: bool = False) -> list[str]:
    """The well under each nozzle (back to front), from where Opentrons put the pipette.

    The run log gives the point the pipette went to.  Opentrons puts the primary nozzle
    there: the first (back) one, or with a partial column from H1 (``front``) the front
    one; on labware with the ``centerMultichannelOnWells`` quirk (reservoirs) it centres
    the nozzles on the point.
    """
    well = location.labware.as_well()
    if channels == 1:
        return [well.well_name]
    labware = well.parent
    key = (id(labware), str(labware.parent))  # a moved plate has new coordinates
    if key not in cache:
        cache[key] = _well_boxes(labware)
    boxes = cache[key]
    point = location.point
    span = (channels - 1) * CHANNEL_SPACING_MM
    if "centerMultichannelOnWells" in labware.quirks:
        back_y = point.y + span / 2
    else:
        back_y = point.y + (span if front else 0.0)
    found = []
    for k in range(channels):
        y = back_y - k * CHANNEL_SPACING_MM
        name = next((n for n, x0, y0, hx, hy in boxes
                     if abs(x0 - point.x) <= hx + 1e-6 and abs(y0 - y) <= hy + 1e-6), None)
        if name is None:
            raise SimulationError(f"nozzle {k + 1} of the {channels}-channel pipette at "
                                  f"{well.well_name} of {labware.name} is over no well")
        found.append(name)
    return found


def _layout(payload: dict[str, Any], channels: int) -> tuple[int, bool]:
    """(active nozzles, primary at the front) of a run log's nozzle layout entry."""
    style = str(payload.get("style", ""))
    start, end = payload.get("start") or "A1", payload.get("end") or ""
    if style.endswith("PARTIAL_COLUMN") and end:
        return abs(ord(end[0]) - ord(start[0])) + 1, start.startswith("H")
    if style.endswith("SINGLE"):
        return 1, start.startswith("H")
    return channels, False


def _runlog_events(runlog: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The liquid events of an ``opentrons.simulate`` run log, as plain data.

    The run log names, for every aspirate and dispense, the pipette, the volume per
    nozzle and the well of the first nozzle; the other nozzles' wells follow from the
    labware geometry.  Entries nested under a ``mix`` are skipped: a mix moves no
    liquid in or out of a well.
    """
    events: list[dict[str, Any]] = []
    nozzles: dict[str, tuple[int, bool]] = {}
    """Mount -> (active nozzles, primary nozzle at the front) of a partial layout."""
    mixing_below: int | None = None
    geometry: dict[tuple[int, str], list[tuple[str, float, float, float, float]]] = {}
    for entry in runlog:
        level, payload = entry["level"], entry["payload"]
        text = payload.get("text", "")
        if mixing_below is not None and level > mixing_below:
            continue
        mixing_below = None
        if text.startswith("Mixing"):
            mixing_below = level
            continue
        instrument = payload.get("instrument")
        if text.startswith("Configure pipette"):
            nozzles[instrument.mount] = _layout(payload, instrument.channels)
            continue
        active, front = nozzles.get(instrument.mount, (instrument.channels, False)) \
            if instrument is not None else (1, False)
        if text.startswith("Dropping tip"):
            events.append({"kind": "drop", "mount": instrument.mount, "channels": active})
            continue
        if not text.startswith(("Aspirating", "Dispensing")):
            continue
        location = payload["location"]
        events.append({"kind": "aspirate" if text.startswith("Aspirating") else "dispense",
                       "mount": instrument.mount,
                       "labware": location.labware.as_well().parent.name,
                       "wells": _channel_wells(location, active, geometry, front),
                       "volume": float(payload["volume"])})
    return events


def ledger_from_events(events: list[dict[str, Any]], plan: Plan) -> dict[str, WellLedger]:
    """Per-well ledger of the sample plate from the liquid events of a simulation."""
    backend = plan.backend
    plate_label = plate_labware(backend, plan.protocol, plan.layout).label or "sample plate"
    by_label = {(placement.label or key): key for key, placement in backend.labware.items()}
    sources: dict[Place, str] = {}
    for position, liquid in plan.sequence.reservoirs.items():
        sources[backend.position(position)] = liquid
    fold = LedgerFold(sources=sources, preloaded=dict(plan.sequence.preloaded),
                      preloaded_liquids=dict(plan.sequence.preloaded_liquids))
    for event in events:
        if event["kind"] == "drop":
            for k in range(event["channels"]):
                fold.drop((event["mount"], k))
            continue
        labware = event["labware"]
        key = PLATE if labware == plate_label else by_label.get(labware)
        if key is None:
            raise SimulationError(f"the run log names labware {labware!r}, which the deck map "
                                  "does not have")
        for k, well in enumerate(event["wells"]):
            tip = (event["mount"], k)
            if event["kind"] == "aspirate":
                fold.aspirate(tip, (key, well), event["volume"])
            else:
                fold.dispense(tip, (key, well), event["volume"])
    return fold.result()
