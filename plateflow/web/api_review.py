"""Long polling of a translation job (the page waits for news instead of polling on a
timer), and one well of a run for the review's inspector.

``GET /api/jobs/{id}/wait?since=N`` answers as soon as the job has more than ``N``
events or has finished, and at the latest after ``timeout`` seconds with what it has.
The wait is an ``async`` sleep loop, so a waiting page holds no worker thread.
"""

from __future__ import annotations

import asyncio
import time

from fastapi import APIRouter, HTTPException, Query, Request

from plateflow.web.jobs import FINISHED
from plateflow.web.review import well_history
from plateflow.web.timeline import plate_timeline

router = APIRouter(prefix="/api", tags=["translate"])

TICK_S = 0.03
"""How often a waiting request looks at its job: the latency it adds at most."""
REMOTE_TICK_S = 0.25
"""The same for a job another server process runs (each look is a read of the store)."""


@router.get("/jobs/{job_id}/wait")
async def wait_job(job_id: str, request: Request, since: int = Query(0, ge=0),
                   timeout: float = Query(20.0, ge=0, le=60)) -> dict:
    """The job's snapshot once it has news after ``since`` events (or finished, or timed out)."""
    jobs = request.app.state.jobs
    deadline = time.monotonic() + timeout
    while True:
        snapshot = jobs.get(job_id, since)
        if snapshot is None:
            raise HTTPException(404, f"no job {job_id} (jobs are kept while the server runs)")
        if (snapshot["events"] or snapshot["status"] in FINISHED
                or time.monotonic() >= deadline or await request.is_disconnected()):
            return snapshot
        await asyncio.sleep(TICK_S if jobs.is_local(job_id) else REMOTE_TICK_S)


@router.get("/runs/{run_id}/wells/{well}")
def run_well(run_id: str, well: str, request: Request) -> dict:
    """What the layout puts in ``well`` and the liquids it receives over the run."""
    from plateflow.web.api_runs import get_store  # the app's one store (no import circle)

    return well_history(get_store(request).get_run(run_id), well)


@router.get("/runs/{run_id}/timeline")
def run_timeline(run_id: str, request: Request) -> dict:
    """The µL each well holds after each instrument step (the review's step timeline)."""
    from plateflow.web.api_runs import get_store

    return plate_timeline(get_store(request).get_run(run_id))
