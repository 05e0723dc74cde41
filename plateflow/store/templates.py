"""Named templates: a protocol text with its plate layout and options, kept in the run store.

A template is what a scientist starts the next run from ("Leptin ELISA, 7 levels in
duplicate"): the text, the layout (the JSON of :class:`~plateflow.model.layout.PlateLayout`)
and the translate options.  Saving under a name that exists replaces that template
(the page asks first).  Portable SQL only: ``?`` placeholders, ``ON CONFLICT``, ids and
ISO times made here, so it runs on SQLite and PostgreSQL alike.
"""

from __future__ import annotations

import json
import secrets
from typing import Any

from plateflow.errors import InputError
from plateflow.loop.record import now_iso

MAX_NAME = 80
MAX_TEMPLATES = 500  # per owner: a runaway script cannot fill the store

DDL = """
CREATE TABLE IF NOT EXISTS templates (
    id          TEXT PRIMARY KEY,
    owner       TEXT NOT NULL DEFAULT '',
    name        TEXT NOT NULL,
    text        TEXT NOT NULL DEFAULT '',
    layout_json TEXT,
    options_json TEXT NOT NULL DEFAULT '{}',
    created_at  TEXT NOT NULL,
    updated_at  TEXT NOT NULL,
    UNIQUE (owner, name)
)
"""


def create_tables(db: Any) -> None:
    """Make the templates table (the store's migration 5)."""
    db.script(DDL)


def _name(name: str) -> str:
    clean = " ".join(str(name).split())
    if not clean:
        raise InputError("a template needs a name: type one beside 'Save as template'")
    if len(clean) > MAX_NAME:
        raise InputError(f"the template name is {len(clean)} characters; keep it to {MAX_NAME}")
    return clean


def _row(row: Any, full: bool) -> dict:
    item = {"id": row[0], "name": row[1], "created_at": row[2], "updated_at": row[3],
            "size": len(row[4] or "")}
    if full:
        item["text"] = row[4] or ""
        item["layout"] = json.loads(row[5]) if row[5] else None
        item["options"] = json.loads(row[6] or "{}")
    return item


_COLUMNS = "id, name, created_at, updated_at, text, layout_json, options_json"


def save_template(store: Any, name: str, text: str, layout: dict | None,
                  options: dict | None = None, *, owner: str = "") -> dict:
    """Save (or replace, by name) the owner's template; its summary."""
    clean = _name(name)
    now = now_iso()
    layout_json = json.dumps(layout) if layout else None
    options_json = json.dumps(options or {})
    with store.write() as db:
        found = list(db.execute("SELECT id FROM templates WHERE owner = ? AND name = ?",
                                (owner, clean)))
        if found:
            template_id = found[0][0]
            db.execute("UPDATE templates SET text = ?, layout_json = ?, options_json = ?, "
                       "updated_at = ? WHERE id = ?",
                       (text, layout_json, options_json, now, template_id))
        else:
            count = list(db.execute("SELECT COUNT(*) FROM templates WHERE owner = ?",
                                    (owner,)))[0][0]
            if count >= MAX_TEMPLATES:
                raise InputError(f"there are {count} templates already: delete some first")
            template_id = "t" + secrets.token_hex(6)
            db.execute("INSERT INTO templates (id, owner, name, text, layout_json, "
                       "options_json, created_at, updated_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                       (template_id, owner, clean, text, layout_json, options_json, now, now))
    return get_template(store, template_id, owner=owner, full=False)


def list_templates(store: Any, *, owner: str = "") -> list[dict]:
    """The owner's templates by name (summaries: no text or layout)."""
    with store.connect() as db:
        rows = db.execute(f"SELECT {_COLUMNS} FROM templates WHERE owner = ? ORDER BY name",
                          (owner,))
        return [_row(r, full=False) for r in rows]


def get_template(store: Any, template_id: str, *, owner: str = "", full: bool = True) -> dict:
    """One template of the owner, with its text, layout and options."""
    with store.connect() as db:
        rows = list(db.execute(f"SELECT {_COLUMNS} FROM templates WHERE id = ? AND owner = ?",
                               (template_id, owner)))
    if not rows:
        raise InputError(f"no template {template_id!r}: it may have been deleted "
                         "(reload the template list)")
    return _row(rows[0], full=full)


def delete_template(store: Any, template_id: str, *, owner: str = "") -> None:
    """Delete one of the owner's templates (an unknown id is an error, not a no-op)."""
    get_template(store, template_id, owner=owner, full=False)
    with store.write() as db:
        db.execute("DELETE FROM templates WHERE id = ? AND owner = ?", (template_id, owner))
