"""Templates and examples: where a run starts from.

``/api/templates`` keeps named protocol + layout + options templates in the run store
(:mod:`plateflow.store.templates`), one list per account (a single-user server has one
list).  ``/api/examples`` serves the bundled examples (``plateflow/web/examples``, package
data, so an installed plateflow has them without the repository): each a protocol text
with its CSV layout, read into the layout model here so the page gets the JSON it edits.
"""

from __future__ import annotations

from functools import lru_cache
from importlib import resources
from typing import Any

from fastapi import APIRouter, Request
from pydantic import BaseModel, ConfigDict, Field

from plateflow.errors import InputError
from plateflow.model.empty import empty_dict
from plateflow.model.layout import PlateLayout
from plateflow.model.layout_io import parse_layout_csv
from plateflow.regex_cache import compile as re_compile  # kept on disk
from plateflow.store import templates
from plateflow.web.identity import account, get_store

router = APIRouter(prefix="/api", tags=["templates"])

MAX_TEXT = 1_000_000


class TemplateRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")
    name: str = Field(max_length=templates.MAX_NAME + 40)
    text: str = Field(default="", max_length=MAX_TEXT)
    layout: PlateLayout | None = None  # validated here: a template must open again
    options: dict[str, str] = Field(default_factory=empty_dict, max_length=10)


def _owner(request: Request) -> str:
    user = account(request)
    return user.name if user is not None else ""


@router.get("/templates")
def list_templates(request: Request) -> dict:
    """The account's templates by name (no text: the list stays small)."""
    return {"templates": templates.list_templates(get_store(request), owner=_owner(request))}


@router.post("/templates")
def save_template(body: TemplateRequest, request: Request) -> dict:
    """Save the page's text, layout and options under a name (the same name replaces)."""
    layout = body.layout.model_dump(mode="json") if body.layout is not None else None
    # Not in the audit trail: its kinds are records of runs and accounts, and a
    # template is a working draft.
    return templates.save_template(get_store(request), body.name, body.text, layout,
                                   body.options, owner=_owner(request))


@router.get("/templates/{template_id}")
def open_template(template_id: str, request: Request) -> dict:
    """One template with its text, layout and options."""
    return templates.get_template(get_store(request), template_id, owner=_owner(request))


@router.delete("/templates/{template_id}")
def delete_template(template_id: str, request: Request) -> dict:
    """Delete one of the account's templates."""
    templates.delete_template(get_store(request), template_id, owner=_owner(request))
    return {"deleted": template_id}


_EXAMPLE = re_compile(r"^[a-z0-9_]{1,60}$")


def _folder() -> Any:
    return resources.files("plateflow.web").joinpath("examples")


def _title(text: str, fallback: str) -> str:
    for line in text.splitlines():
        clean = line.strip().strip("=#-* ").strip()
        if clean:
            return clean[:90]
    return fallback


@lru_cache(maxsize=1)
def example_index() -> tuple[dict, ...]:
    """The bundled examples that have a layout beside their text, by name."""
    found = []
    for item in sorted(_folder().iterdir(), key=lambda p: p.name):
        name = item.name.removesuffix(".txt")
        if not item.name.endswith(".txt") or not _folder().joinpath(f"{name}_layout.csv").is_file():
            continue
        found.append({"name": name, "title": _title(item.read_text(encoding="utf-8"), name)})
    return tuple(found)


@router.get("/examples")
def list_examples() -> dict:
    """Name and title of each bundled example."""
    return {"examples": list(example_index())}


@router.get("/examples/{name}")
def open_example(name: str) -> dict:
    """An example's protocol text and its layout (layout JSON, as the editor holds it)."""
    if not _EXAMPLE.match(name) or name not in {e["name"] for e in example_index()}:
        known = ", ".join(e["name"] for e in example_index())
        raise InputError(f"no bundled example {name!r}; there are: {known}")
    text = _folder().joinpath(f"{name}.txt").read_text(encoding="utf-8")
    csv = _folder().joinpath(f"{name}_layout.csv").read_text(encoding="utf-8")
    layout = parse_layout_csv(csv, name=f"{name}_layout")
    return {"name": name, "text": text, "layout": layout.model_dump(mode="json")}
