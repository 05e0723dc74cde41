"""Keeping an analysis with its run in the run store (artifact ``analysis``).

The result is stored as its JSON (``AnalysisResult.model_dump(mode="json")``), so a
reader gets back exactly what ``analyze`` returned and can redraw the plots with
:func:`plateflow.analysis.plots.write_plots`.
"""

from __future__ import annotations

from pathlib import Path

from plateflow.model.analysis import AnalysisResult, RatesResult

ARTIFACT_NAME = "analysis"
ARTIFACT_KIND = "analysis-result"
RATES_NAME = "rates"
RATES_KIND = "kinetic-rates"
"""A kinetic read without a standard curve is kept apart, so analyses stay one type."""


def store_with_run(
    run_id: str, result: AnalysisResult | RatesResult, store_path: str | Path | None = None
) -> int:
    """Attach ``result`` to run ``run_id`` (an id or unique prefix); returns the artifact id.

    Raises InputError when the store has no such run, StoreError when it cannot be written.
    """
    from plateflow.store import RunStore

    name, kind = (RATES_NAME, RATES_KIND) if isinstance(result, RatesResult) else \
        (ARTIFACT_NAME, ARTIFACT_KIND)
    store = RunStore(store_path)
    return store.attach(run_id, name, result.model_dump(mode="json"),
                        kind=kind, created_by="plateflow analyze")


def load_analyses(run_id: str, store_path: str | Path | None = None) -> list[AnalysisResult]:
    """Every analysis stored with a run, oldest first (the last is the newest)."""
    from plateflow.store import RunStore

    artifacts = RunStore(store_path).artifacts(run_id, ARTIFACT_NAME)
    return [AnalysisResult.model_validate(a.data) for a in artifacts]
