"""Translation endpoints: options, start a translation as a background job, poll, cancel.

The attempt loop itself is :func:`plateflow.loop.translate`; this module only
validates the request, hands the work to the job manager and reports progress.
API keys stay on the server: the page learns which providers are configured,
never a key.
"""

from __future__ import annotations

from functools import partial

from fastapi import APIRouter, HTTPException, Query, Request
from pydantic import BaseModel, ConfigDict, Field

from plateflow.agents.spec import parse_spec
from plateflow.cli.common import MAX_INPUT_BYTES
from plateflow.errors import InputError
from plateflow.loop import MAX_ATTEMPTS
from plateflow.model.layout import PlateLayout
from plateflow.model.platform import load_platform
from plateflow.web.pipeline import run_translation

router = APIRouter(prefix="/api", tags=["translate"])

SUGGESTED_LLMS = (("openai", "openai:gpt-4.1"), ("anthropic", "anthropic:claude-sonnet-4-6"))


def _key_configured(kind: str) -> bool:
    # Only whether a key exists is ever computed here; the key itself never leaves the server.
    try:
        from plateflow.agents.config import load_config

        return bool(load_config().api_key(kind))
    except Exception:  # no or a broken config file: treat the provider as not configured
        return False


def provider_options() -> list[dict]:
    """The choices offered for parser and validator: offline rules first, LLMs if keyed."""
    options = [{"id": "rules", "label": "rules (offline)", "available": True}]
    for kind, spec in SUGGESTED_LLMS:
        options.append({"id": spec, "label": spec, "available": _key_configured(kind)})
    return options


@router.get("/options")
def options(request: Request) -> dict:
    """What the page needs to draw its controls: platform, providers, defaults, limits."""
    settings = request.app.state.settings
    platform = load_platform(settings.platform)
    providers = provider_options()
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
    values: list[str] = Field(default_factory=list, max_length=100, description=(
        "Values the text leaves out, as `translate --set`: '3.volume=100 uL'."))
    edited_from: str = Field(default="", max_length=80, description="The run this one redoes.")


def _check_text(text: str) -> None:
    # The same refusals as the CLI's read_text_file, for text that arrives in a request.
    if not text.strip():
        raise InputError("the protocol is empty: paste the procedure of a kit manual")
    if "\x00" in text[:8192]:
        raise InputError("the protocol contains NUL bytes: it is binary, not text")
    size = len(text.encode("utf-8"))
    if size > MAX_INPUT_BYTES:
        raise InputError(f"the protocol is {size / 1e6:.1f} MB; the limit is "
                         f"{MAX_INPUT_BYTES / 1e6:.1f} MB (paste the protocol section only)")


@router.post("/translate", status_code=202)
def start_translation(body: TranslateRequest, request: Request) -> dict:
    """Start the attempt loop in the background; poll ``/api/jobs/{id}`` for progress."""
    _check_text(body.text)
    parse_spec(body.parser)  # a bad spec is refused now, not in the background
    parse_spec(body.validator)
    from plateflow.loop.overrides import parse_setting

    user_values = [parse_setting(v) for v in body.values]  # a bad setting is refused now
    settings = request.app.state.settings
    work = partial(run_translation, text=body.text, layout=body.layout, parser=body.parser,
                   validator=body.validator, attempts=body.attempts, name=body.name,
                   store_path=settings.store_path, platform=settings.platform,
                   user_values=user_values, edited_from=body.edited_from)
    return request.app.state.jobs.submit("translate", work)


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
