"""The FastAPI application factory behind ``plateflow serve``.

One page (``static/index.html`` with plain JS and CSS, no CDN, no build step)
talks to JSON endpoints split by concern: ``api_translate`` (attempt loop as a
background job), ``api_layout`` (plate-layout editor), ``api_runs`` (run
history, review, approval, downloads).  The interactive API docs (Swagger) are
off: they load from a CDN, which the page's own policy forbids; the schema stays
at ``/api/openapi.json``.  docs/security.md describes the defences.
"""

from __future__ import annotations

from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from dataclasses import dataclass
from pathlib import Path

from fastapi import FastAPI
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles
from starlette.middleware.trustedhost import TrustedHostMiddleware

from plateflow import __version__
from plateflow.agents.config import AgentConfig, load_config
from plateflow.model.platform import load_platform
from plateflow.web import (
    api_admin,
    api_auth,
    api_layout,
    api_review,
    api_runs,
    api_templates,
    api_translate,
    error_handlers,
)
from plateflow.web.access import AccessControl
from plateflow.web.jobs import JobManager
from plateflow.web.limits import (
    MAX_BODY_BYTES,
    BodySizeLimit,
    CatchErrors,
    SameOrigin,
    SecurityHeaders,
)
from plateflow.web.models import allowed_models
from plateflow.web.pipeline import run_translation

STATIC_DIR = Path(__file__).resolve().parent / "static"


@dataclass(frozen=True)
class Settings:
    """Server-side configuration; nothing here is ever sent to the page."""

    store_path: str | Path | None
    platform: str
    max_body_bytes: int
    max_jobs: int
    models: tuple[str, ...] = ("rules",)
    accounts: bool = False
    cookie_secure: bool | None = None


def create_app(store_path: str | Path | None = None, *, platform: str = "bioforge",
               max_body_bytes: int = MAX_BODY_BYTES, max_jobs: int = 2,
               allowed_hosts: list[str] | None = None, models: list[str] | None = None,
               max_queue: int | None = None, per_client: int | None = None,
               config: AgentConfig | None = None, accounts: bool = False,
               cookie_secure: bool | None = None) -> FastAPI:
    """Build the web app.

    ``store_path`` is the run store: a SQLite path or a ``postgresql://`` URL (default:
    the store's own, see :func:`plateflow.store.default_store_url`).
    ``max_jobs`` translations run at once, each in its own worker process; at most
    ``max_queue`` more wait (default 8), and one client may have ``per_client``
    (default 2) unfinished; beyond that requests get 503 or 429.
    ``models`` is the allow-list of parser/validator specs (see
    :mod:`plateflow.web.models`; default: ``$PLATEFLOW_SERVE_MODELS``, then the
    config file's ``[server] models``).  ``config`` defaults to :func:`load_config`.
    ``allowed_hosts`` restricts the Host header (``plateflow serve`` passes the
    loopback names, which blocks DNS-rebinding pages from reaching the API).
    ``accounts`` turns on login, roles and CSRF (:mod:`plateflow.web.access`; a shared
    server); ``cookie_secure`` forces the cookies' Secure flag on or off (default: on
    when the request came over https).

    Example::

        uvicorn --factory plateflow.web.app:create_app
    """
    load_platform(platform)  # fail at start-up, not on the first request

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        yield
        app.state.jobs.shutdown()  # running jobs stop at their next cancellation check

    config = config or load_config()
    server = config.server
    app = FastAPI(title="plateflow", version=__version__, docs_url=None,
                  redoc_url=None, openapi_url="/api/openapi.json", lifespan=lifespan)
    app.state.settings = Settings(
        store_path=store_path,
        platform=platform, max_body_bytes=max_body_bytes, max_jobs=max_jobs,
        models=allowed_models(models, config), accounts=accounts, cookie_secure=cookie_secure,
    )
    app.state.config = config
    app.state.translation_work = run_translation  # what a job runs (a seam for tests)
    app.state.jobs = JobManager(
        max_workers=max_jobs, isolation="process", store_path=store_path,
        max_queue=max_queue if max_queue is not None else (server.max_queue or 8),
        per_client=per_client if per_client is not None else (server.per_client or 2),
        rebuild=lambda kind, payload: api_translate.rebuild_work(app, kind, payload))
    error_handlers.install(app)
    app.include_router(api_layout.router)
    app.include_router(api_translate.router)
    app.include_router(api_review.router)  # long polling of jobs
    app.include_router(api_runs.router)
    app.include_router(api_templates.router)
    app.include_router(api_auth.router)
    app.include_router(api_admin.router)

    @app.api_route("/", methods=["GET", "HEAD"], include_in_schema=False)
    def index() -> FileResponse:
        return FileResponse(STATIC_DIR / "index.html", headers={"cache-control": "no-cache"})

    app.mount("/static", StaticFiles(directory=STATIC_DIR), name="static")

    # The last added runs first: security headers wrap every response (refusals included),
    # the size limit runs before anything reads the body, the origin check before any
    # state changes, and CatchErrors answers a bug with a 500 that keeps the connection;
    # AccessControl (login, role, CSRF) sits inside all of them, just before the routes.
    app.add_middleware(AccessControl)
    app.add_middleware(CatchErrors)
    app.add_middleware(SameOrigin)
    if allowed_hosts:
        app.add_middleware(TrustedHostMiddleware, allowed_hosts=allowed_hosts)
    app.add_middleware(BodySizeLimit, max_bytes=max_body_bytes)
    app.add_middleware(SecurityHeaders)
    return app
