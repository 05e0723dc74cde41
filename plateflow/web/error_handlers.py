"""Every failure the API reports has one JSON shape: ``{"error": {"kind", "message", ...}}``.

The page shows ``message`` in an error panel, so it must read like the CLI's
one-line errors (naming the step, well or field and how to fix it) and never
carry a traceback.
"""

from __future__ import annotations

import logging

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse
from starlette.exceptions import HTTPException as StarletteHTTPException

from plateflow.errors import CompileError, PlateflowError, SimulationError, problem_message

log = logging.getLogger("plateflow.web")


def error_payload(exc: BaseException) -> dict:
    """The JSON body describing a PlateflowError (also used for failed background jobs)."""
    body: dict = {"kind": type(exc).__name__, "message": str(exc)}
    if isinstance(exc, CompileError) and exc.step is not None:
        body["step"] = exc.step
    if isinstance(exc, SimulationError) and exc.index is not None:
        body["index"] = exc.index
    return {"error": body}


def _validation_message(exc: RequestValidationError) -> str:
    parts = []
    for problem in exc.errors()[:3]:
        where = ".".join(str(p) for p in problem.get("loc", ()) if p != "body") or "request"
        parts.append(f"{where}: {problem_message(problem)}")
    return "invalid request: " + "; ".join(parts)


def install(app: FastAPI) -> None:
    """Register the handlers on ``app``."""

    @app.exception_handler(PlateflowError)
    async def _plateflow(_: Request, exc: PlateflowError) -> JSONResponse:
        return JSONResponse(error_payload(exc), status_code=422)

    @app.exception_handler(RequestValidationError)
    async def _invalid(_: Request, exc: RequestValidationError) -> JSONResponse:
        body = {"error": {"kind": "InputError", "message": _validation_message(exc)}}
        return JSONResponse(body, status_code=422)

    @app.exception_handler(StarletteHTTPException)
    async def _http(_: Request, exc: StarletteHTTPException) -> JSONResponse:
        body = {"error": {"kind": "HTTPError", "message": str(exc.detail)}}
        return JSONResponse(body, status_code=exc.status_code, headers=exc.headers)

    @app.exception_handler(Exception)
    async def _unexpected(_: Request, exc: Exception) -> JSONResponse:
        # A bug, not a user error: log the traceback on the server, show a short line.
        log.exception("unhandled error")
        body = {"error": {"kind": "InternalError",
                          "message": f"internal error ({type(exc).__name__}); see the server log"}}
        return JSONResponse(body, status_code=500)
