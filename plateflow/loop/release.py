"""The release hook: what happens to a *verified* result after it is written.

Robot backends (e.g. an Opentrons protocol export) register a hook for their platform
id; ``plateflow translate`` calls :func:`release` after the outputs were written.
Only a VERIFIED run, or a NEEDS REVIEW run whose every warning was acknowledged, is
released; a REFUSED run never is.  Hooks are
looked up by the run's platform id; ``plateflow.export`` is imported first so that it
can register its hooks without the loop knowing about it.
"""

from __future__ import annotations

import contextlib
import importlib
from collections.abc import Callable
from pathlib import Path

from plateflow.loop.record import RunRecord

ReleaseHook = Callable[[RunRecord, Path], list[Path]]
"""Takes the validated run record and the output folder, writes platform outputs
there, and returns the paths it wrote."""

_HOOKS: dict[str, ReleaseHook] = {}


def register_release_hook(platform_id: str, hook: ReleaseHook) -> None:
    """Make ``hook`` run for every verified run compiled for ``platform_id``."""
    _HOOKS[platform_id] = hook


def release_hook(platform_id: str) -> ReleaseHook | None:
    with contextlib.suppress(ImportError):  # the export extra is optional
        importlib.import_module("plateflow.export")
    return _HOOKS.get(platform_id)


def release(record: RunRecord, out_dir: Path) -> list[Path]:
    """Run the platform's hook for a VERIFIED run (or a NEEDS REVIEW run whose warnings
    were all acknowledged); nothing, and no hook, for any other run."""
    from plateflow.loop.outcome import releasable

    if not releasable(record):
        return []
    hook = release_hook(record.platform)
    return list(hook(record, Path(out_dir))) if hook is not None else []
