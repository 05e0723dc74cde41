"""Translation endpoints: options, start a translation as a background job, poll, cancel.

The attempt loop itself is :func:`plateflow.loop.translate`; this module only
validates the request, hands the work to the job manager and reports progress.
API keys stay on the server: the page learns which providers are configured,
never a key.  Parser and validator must be on the server's allow-list
(:mod:`plateflow.web.models`): a request never chooses an endpoint, a key or a file.
"""

from __future__ import annotations

from functools import partial

from fastapi import APIRouter, HTTPException, Query, Request
from pydantic import BaseModel, ConfigDict, Field

from plateflow.cli.common import MAX_INPUT_BYTES
from plateflow.errors import InputError
from plateflow.loop import MAX_ATTEMPTS
from plateflow.model.empty import empty_list
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import load_platform
from plateflow.web.identity import account, actor, authored_work
from plateflow.web.jobs import JobRefused
from plateflow.web.models import NotAllowed, check_allowed, describe

router = APIRouter(prefix="/api", tags=["translate"])


@router.get("/options")
def options(request: Request) -> dict:
    """What the page needs to draw its controls: platform, the allowed models, limits."""
    settings = request.app.state.settings
    platform = load_platform(settings.platform)
    # Whether a key exists is computed here; the key itself never leaves the server.
    providers = describe(settings.models, request.app.state.config)
    return {
        "platform": {"id": platform.id, "name": platform.name},
        "parsers": providers,
        "validators": providers,
        "defaults": {"parser": "rules", "validator": "rules", "attempts": 3},
        "limits": {"max_text_bytes": MAX_INPUT_BYTES, "max_body_bytes": settings.max_body_bytes},
    }


class TranslateRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    text: str = Field(max_length=MAX_INPUT_BYTES)
    layout: PlateLayout | None = Field(
        default=None, description="None: the whole plate as one sample (the CLI's default).")
    parser: str = Field(default="rules", max_length=500)
    validator: str = Field(default="rules", max_length=500)
    attempts: int = Field(default=3, ge=1, le=MAX_ATTEMPTS)
    name: str = Field(default="", max_length=200, description="e.g. the uploaded file's name.")
    values: list[str] = Field(default_factory=empty_list, max_length=100, description=(
        "Values the text leaves out, as `translate --set`: '3.volume=100 uL'."))
    edited_from: str = Field(default="", max_length=80, description="The run this one redoes.")


def _check_text(text: str) -> None:
    # The same refusals as the CLI's read_text_file, for text that arrives in a request.
    if not text.strip():
        raise InputError("the protocol is empty: paste the procedure of a kit manual")
    if "\x00" in text:  # anywhere: PostgreSQL text cannot hold NUL either
        raise InputError("the protocol contains NUL bytes: it is binary, not text")
    size = len(text.encode("utf-8"))
    if size > MAX_INPUT_BYTES:
        raise InputError(f"the protocol is {size / 1e6:.1f} MB; the limit is "
                         f"{MAX_INPUT_BYTES / 1e6:.1f} MB (paste the protocol section only)")


def translation_work(app, body: TranslateRequest, *, actor_name: str = "", client: str = ""):
    """The job's work for a translation request; raises :class:`NotAllowed` or
    :class:`InputError` for a request this server refuses."""
    _check_text(body.text)
    settings = app.state.settings
    parser = check_allowed(body.parser, settings.models, "parser")
    validator = check_allowed(body.validator, settings.models, "validator")
    from plateflow.loop.overrides import parse_setting

    user_values = [parse_setting(v) for v in body.values]  # a bad setting is refused now
    return partial(authored_work, work=app.state.translation_work, actor_name=actor_name,
                   client=client, store_path=settings.store_path, text=body.text,
                   layout=body.layout, parser=parser, validator=validator,
                   attempts=body.attempts, name=body.name, platform=settings.platform,
                   config=app.state.config, user_values=user_values,
                   edited_from=body.edited_from)


def rebuild_work(app, kind: str, payload: dict):
    """A stored request made into work again (a job another server process admitted);
    the payload carries the request and who made it (``_actor``, ``_client``)."""
    if kind != "translate":
        raise InputError(f"this server does not run {kind!r} jobs")
    request = dict(payload)
    actor_name, client = str(request.pop("_actor", "")), str(request.pop("_client", ""))
    try:
        return translation_work(app, TranslateRequest.model_validate(request),
                                actor_name=actor_name, client=client)
    except NotAllowed as exc:  # e.g. this process offers other models
        raise InputError(str(exc)) from None


@router.post("/translate", status_code=202)
def start_translation(body: TranslateRequest, request: Request) -> dict:
    """Start the attempt loop in the background; poll ``/api/jobs/{id}`` for progress."""
    client = request.client.host if request.client else ""
    actor_name = actor(request)
    try:  # a bad or unlisted spec is refused now, not in the background
        # The run's author is recorded by the worker as soon as the run has its id.
        work = translation_work(request.app, body, actor_name=actor_name, client=client)
    except NotAllowed as exc:
        raise HTTPException(400, str(exc)) from None
    # Per-client limits count accounts on a shared server (behind a proxy, one address).
    user = account(request)
    try:
        return request.app.state.jobs.submit(
            "translate", work, client=f"account:{user.name}" if user else client,
            payload={**body.model_dump(mode="json"), "_actor": actor_name, "_client": client})
    except JobRefused as exc:
        raise HTTPException(exc.status, str(exc),
                            headers={"retry-after": str(exc.retry_after_s)}) from None


@router.get("/jobs/{job_id}")
def job_status(job_id: str, request: Request, since: int = Query(0, ge=0)) -> dict:
    """A job's status, its progress events (after the first ``since``) and, once done, the run."""
    snapshot = request.app.state.jobs.get(job_id, since)
    if snapshot is None:
        raise HTTPException(404, f"no job {job_id} (jobs are kept while the server runs)")
    return snapshot


@router.post("/jobs/{job_id}/cancel")
def cancel_job(job_id: str, request: Request) -> dict:
    """Ask a job to stop at its next stage boundary; the partial run stays in the store."""
    snapshot = request.app.state.jobs.cancel(job_id)
    if snapshot is None:
        raise HTTPException(404, f"no job {job_id}")
    return snapshot
