"""Before any script is written: compile for the robot, simulate, and refuse what cannot run.

The shared compiler (:func:`plateflow.compile.compile_protocol`) does the five rule
tiers against the robot's platform file; only three things are decided here, because
they depend on the real robot rather than on the plan:

* the pipette set, picked from the volumes: the first set in the platform file with
  which no pipette is given a volume below its minimum, nor one at its floor (below its
  ``accurate_from_ul``) that a smaller pipette of another set holds (the Flex's 1000 µL
  pipettes below 20 µL: a set with the 50 µL one is mounted).  Each head pipettes with its
  own pipette (its tip size sets the trips, its minimum sends smaller volumes from the
  multi-channel head to the single one), so a p300 multi beside a p20 single keeps the
  columns while the p20 takes the small volumes well by well;
* liquids an 8-channel pipette draws are moved to trough positions (a reservoir map
  entry, the compiler's own mechanism), since eight tips do not fit into one tube
  (:mod:`plateflow.export.plan_compile`, with the partial pickups and washes);
* standards and samples past the deck's own tubes get spare tube racks or source plates in
  the slots the run leaves free (:mod:`plateflow.export.deck_spare`);
* plateflow's simulator must accept the sequence, or the export stops with its reason.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from plateflow.compile.barrier import BARRIER_SOURCE
from plateflow.compile.home import plate_home
from plateflow.compile.wash_columns import washed_free_wells
from plateflow.errors import CompileError, PlatformError, SimulationError
from plateflow.export.deck_spare import plan_spares, with_spares
from plateflow.export.heads import (  # noqa: F401 - with_pipettes, head_channels: public here too
    head_channels,
    head_selections,
    partial_note,
    refused_note,
    whole_heads,
    with_pipettes,
)
from plateflow.export.plan_compile import compile_for_robot
from plateflow.export.plan_tubes import multichannel_liquids
from plateflow.model.backend import BackendSpec, PipetteSet
from plateflow.model.commands import (
    Aspirate,
    CommandSequence,
    Dispense,
    Mix,
)
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import Platform, bundled_platforms, load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate import SimulationResult, simulate
from plateflow.simulate.clock import timed_heads


@dataclass
class Plan:
    """A protocol compiled and simulated for one robot, ready to be lowered and written."""

    protocol: StructuredProtocol
    layout: PlateLayout
    platform: Platform
    backend: BackendSpec
    pipettes: PipetteSet
    sequence: CommandSequence
    simulation: SimulationResult
    warnings: list[str] = field(default_factory=list)
    outcome: str = ""
    """The verification outcome the script header states (VERIFIED, NEEDS REVIEW ...)."""


def export_platforms() -> list[str]:
    """Bundled platform ids that have a robot backend section."""
    found = []
    for name in bundled_platforms():
        try:
            platform = load_platform(name)
        except PlatformError:
            continue
        if platform.backend is not None:
            found.append(name)
    return found


def load_export_platform(spec: str | Path) -> Platform:
    """A bundled platform id or YAML path whose platform has a ``backend`` section."""
    platform = load_platform(spec)
    backend = platform.backend
    if backend is None:
        raise PlatformError(
            f"platform {platform.id} has no robot backend section, so there is no robot "
            f"script to export: use one of {', '.join(export_platforms())}")
    if len(backend.positions) != platform.reservoir.positions:
        raise PlatformError(
            f"platform {platform.id}: backend.positions lists {len(backend.positions)} "
            f"places but the reservoir has {platform.reservoir.positions} positions: list one "
            "'labware/WELL' per position")
    labels = [lw.label or key for key, lw in backend.labware.items()]
    if len(set(labels)) != len(labels):
        raise PlatformError(f"platform {platform.id}: backend labware labels must be unique")
    return platform


def _too_small(sequence: CommandSequence, pipettes: PipetteSet
               ) -> tuple[float, int | None] | None:
    """The first volume below the minimum of the pipette that would pipette it, if any."""
    for command, (channels, by_name) in zip(sequence.commands, head_selections(sequence),
                                            strict=True):
        if isinstance(command, Aspirate | Dispense | Mix):
            spec = pipettes.for_head(channels, by_name)
            if spec is not None and command.volume_ul < spec.min_ul - 1e-9:
                return command.volume_ul, command.step
    return None


def _at_floor(sequence: CommandSequence, pipettes: PipetteSet, backend: BackendSpec
              ) -> tuple[float, str] | None:
    """The first volume a pipette of ``pipettes`` takes at its floor (below its
    ``accurate_from_ul``) that a smaller pipette of the platform holds, if any, with the
    pipette's name: then a set with the smaller one is mounted where one runs."""
    smaller = [(p.min_ul, p.max_ul) for s in backend.pipette_sets for p in s.pipettes]
    for command, (channels, by_name) in zip(sequence.commands, head_selections(sequence),
                                            strict=True):
        if isinstance(command, Aspirate | Dispense | Mix):
            spec = pipettes.for_head(channels, by_name)
            volume = command.volume_ul
            if (spec is not None and spec.accurate_from_ul is not None
                    and volume < spec.accurate_from_ul - 1e-9
                    and any(low <= volume <= high < spec.max_ul for low, high in smaller)):
                return volume, spec.name
    return None


def _minutes(seconds: float) -> str:
    return f"{seconds / 60:.0f} min"


def prepare(protocol: StructuredProtocol, layout: PlateLayout, platform_spec: str | Path,
            *, tip_policy: str = "per-liquid", samples: str = "auto") -> Plan:
    """Compile and simulate for the robot; raise a PlateflowError naming what cannot run.

    Nothing is written: a rejected protocol never gets as far as a script.
    """
    return prepare_on(protocol, layout, load_export_platform(platform_spec),
                      tip_policy=tip_policy, samples=samples)


def prepare_on(protocol: StructuredProtocol, layout: PlateLayout, base: Platform, *,
               tip_policy: str = "per-liquid", samples: str = "auto",
               check: bool = True) -> Plan:
    """:func:`prepare` for a loaded platform (with a backend section), e.g. the one
    ``plateflow translate`` runs on, so that the reviewed plan is the exported one.

    With ``check=False`` a plan plateflow's simulator rejects is returned (its
    ``simulation`` says why) instead of raising: the translate loop reports it."""
    backend = base.backend
    assert backend is not None
    if layout.plate.size not in backend.plates:
        raise PlatformError(
            f"platform {base.id} has no {layout.plate.size}-well plate labware (it knows "
            f"{', '.join(str(s) for s in sorted(backend.plates))}-well plates)")
    base = plate_home(protocol, base)  # on the heater-shaker for the whole run, where it pays
    # More standards and samples than tubes: spare sources in the slots the run leaves free.
    spares = plan_spares(protocol, layout, base, tip_policy, samples)
    base = with_spares(base, spares)
    backend = base.backend
    assert backend is not None
    too_small: tuple[float, int | None, PipetteSet] | None = None
    floor: tuple[float, str] | None = None  # a volume the first set takes at its floor
    candidates: list[tuple[PipetteSet, Platform, StructuredProtocol, CommandSequence,
                           list[str], SimulationResult]] = []
    accurate: set[str] = set()  # labels of the sets that take no volume at a floor
    for pipettes in backend.pipette_sets:
        platform = timed_heads(with_pipettes(base, pipettes), pipettes)
        used, sequence, notes = compile_for_robot(protocol, layout, platform, backend,
                                                 tip_policy, samples)
        smallest = _too_small(sequence, pipettes)
        if smallest is not None:
            if too_small is None:
                too_small = (smallest[0], smallest[1], pipettes)
            continue
        candidates.append((pipettes, platform, used, sequence, notes,
                           simulate(sequence, platform)))
        at_floor = _at_floor(sequence, pipettes, backend)
        if at_floor is None:
            accurate.add(pipettes.label)
        elif floor is None and too_small is None:
            floor = at_floor
        if too_small is None and floor is None:
            break  # the first set takes every volume well: it is the one to mount
    if not candidates:
        assert too_small is not None
        volume, step, _ = too_small
        where = f"step {step + 1}: " if step is not None else ""
        sets = "; ".join(f"{s.label} from {s.min_ul:g} µL" for s in backend.pipette_sets)
        raise CompileError(
            f"{where}{volume:g} µL is below the smallest volume any pipette set of platform "
            f"{base.id} handles ({sets}): raise the volume or use a platform with a smaller "
            "pipette", step=step)
    # Of the sets that take the small volumes, the one whose run is quickest (a p20
    # single beside a p300 multi, unless whole columns need the small volume).
    # A set that takes every volume well comes before one that works at its floor.
    runnable = [c for c in candidates if c[5].ok] or candidates
    runnable = [c for c in runnable if c[0].label in accurate] or runnable
    pipettes, platform, used, sequence, notes, result = min(
        runnable, key=lambda c: c[5].estimated_time_s)
    sequence.pipettes = pipettes.label  # part of the digest: the set the plan was made for
    sequence.spare_labware = spares  # and the deck it was made for
    if not result.ok and check:
        assert result.rejection is not None
        raise SimulationError(
            f"plateflow's simulator rejects the run on {base.id}, so no script is written: "
            f"{result.rejection.message()}", index=result.rejection.index)
    warnings = list(notes) + refused_note(platform, layout)
    # A heated incubation left open (walk_away heated_cover: note): the script's reader
    # decides whether to cover it by hand, so the header says it, not only the review.
    warnings += [a.message for a in sequence.assumptions
                 if a.parameter == "covered" and a.value == "off"]
    # Wells no step uses that washes fill and empty with their columns: the user must
    # not keep them for a later run, so the header says it.
    warnings += washed_free_wells(sequence.assumptions)
    # Barrier wells (compile/barrier.py): whoever runs or edits the script keeps them so.
    warnings += [a.message for a in sequence.assumptions if a.source == BARRIER_SOURCE]
    if floor is not None and pipettes is not candidates[0][0]:
        first = candidates[0][0]
        spec = next(p for p in first.pipettes if p.name == floor[1])
        warnings.append(
            f"{floor[0]:g} µL is at the floor of the {floor[1]} (accurate from "
            f"{spec.accurate_from_ul:g} µL), so {pipettes.label} is mounted: each transfer "
            "goes to the smallest mounted pipette that holds it")
    if too_small is not None:
        others = "; ".join(f"{c[0].label}: {_minutes(c[5].estimated_time_s)}"
                           for c in runnable if c[0] is not pipettes)
        warnings.append(
            f"{too_small[0]:g} µL is below the {too_small[2].min_ul:g} µL minimum of "
            f"{too_small[2].label}, so {pipettes.label} is mounted, the quickest set that "
            f"takes every volume ({_minutes(result.estimated_time_s)}"
            + (f"; {others}" if others else "") + ")")
    return Plan(protocol=used, layout=layout, platform=platform, backend=backend,
                pipettes=pipettes, sequence=sequence, simulation=result, warnings=warnings)


def plan_from_sequence(protocol: StructuredProtocol, layout: PlateLayout,
                       platform_spec: str | Path, sequence: CommandSequence) -> Plan:
    """A plan for a sequence compiled before (a stored, reviewed run): not re-planned.

    The pipette set is the first of the platform file under which plateflow's simulator
    accepts the commands as they are, every volume is within its pipettes' range and
    every liquid an 8-channel pipette draws sits in a trough; the digest stays the
    stored one.  Raises a PlateflowError naming why no set fits.
    """
    loaded = with_spares(load_export_platform(platform_spec), sequence.spare_labware)
    base = plate_home(protocol, loaded)
    backend = base.backend
    assert backend is not None
    if sequence.platform != base.id:
        raise PlatformError(f"the stored plan was made for platform {sequence.platform}, not "
                            f"{base.id}: export it for {sequence.platform}")
    if layout.plate.size not in backend.plates:
        raise PlatformError(f"platform {base.id} has no {layout.plate.size}-well plate labware")
    reasons: list[str] = []
    sets = [p for p in backend.pipette_sets if p.label == sequence.pipettes] or \
        backend.pipette_sets  # the set the plan was made for, when it says
    # The plate's home as the export plans it first; a sequence compiled on the platform
    # file as it is (``plateflow compile``) starts the plate at the file's own home.
    homes = [base] if base is loaded else [base, loaded]
    for home, pipettes in ((h, p) for h in homes for p in sets):
        platform = timed_heads(with_pipettes(home, pipettes), pipettes)
        small = _too_small(sequence, pipettes)
        if small is not None:
            reasons.append(f"{pipettes.label}: {small[0]:g} µL is below its minimum")
            continue
        misplaced, _ = multichannel_liquids(sequence, backend)
        if misplaced:
            reasons.append(f"{pipettes.label}: the 8-channel pipette draws "
                           f"{misplaced[0][0]!r} from a tube")
            continue
        result = simulate(sequence, platform)
        if not result.ok:
            assert result.rejection is not None
            reasons.append(f"{pipettes.label}: {result.rejection.message()}")
            continue
        return Plan(protocol=protocol, layout=layout, platform=platform, backend=backend,
                    pipettes=pipettes, sequence=sequence, simulation=result)
    raise CompileError(f"the stored plan (digest {sequence.digest()}) cannot be lowered onto "
                       f"{base.id} as it is ({'; '.join(reasons)}): translate the protocol "
                       f"again for {base.id}")
