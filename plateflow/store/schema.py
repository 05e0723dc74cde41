"""The run store's tables (SQLite).  Bump SCHEMA_VERSION with a migration when they change.

* ``runs``: one row per translation: provenance columns for queries plus the full
  record (without attempts) as JSON.
* ``attempts``: one row per attempt, with its findings, latency split, tokens, cost
  and full record as JSON.
* ``artifacts``: generic JSON other parts attach to a run (analysis results,
  evaluation scores, exported files' manifests), named and optionally per attempt.
* ``approvals``: who approved (or rejected) a verified run for execution, and when.
"""

from __future__ import annotations

SCHEMA_VERSION = 1

ADDED_COLUMNS = (("runs", "verification", "TEXT"),)
"""Columns added after a table was first created (added on open when missing):
``runs.verification`` is the run's outcome, verified / needs_review / refused."""

DDL = """
CREATE TABLE IF NOT EXISTS meta (
    key   TEXT PRIMARY KEY,
    value TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS runs (
    id                 TEXT PRIMARY KEY,
    created_at         TEXT NOT NULL,
    finished_at        TEXT,
    protocol_name      TEXT NOT NULL DEFAULT '',
    protocol_sha256    TEXT NOT NULL,
    protocol_text      TEXT NOT NULL,
    layout_json        TEXT NOT NULL,
    platform           TEXT NOT NULL,
    parser             TEXT NOT NULL,
    validator          TEXT NOT NULL,
    mapping            TEXT NOT NULL,
    parser_provider    TEXT,
    parser_model       TEXT,
    parser_snapshot    TEXT,
    parser_endpoint    TEXT,
    parser_sdk_version TEXT,
    validator_model    TEXT,
    validator_snapshot TEXT,
    call_params_json   TEXT NOT NULL DEFAULT '{}',
    attempts_max       INTEGER NOT NULL,
    attempts_used      INTEGER NOT NULL DEFAULT 0,
    outcome            TEXT,
    passed             INTEGER NOT NULL DEFAULT 0,
    verification       TEXT,
    error              TEXT,
    input_tokens       INTEGER NOT NULL DEFAULT 0,
    output_tokens      INTEGER NOT NULL DEFAULT 0,
    cost_usd           REAL,
    record_json        TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS runs_created ON runs (created_at);
CREATE INDEX IF NOT EXISTS runs_protocol ON runs (protocol_sha256);
CREATE TABLE IF NOT EXISTS attempts (
    run_id        TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
    number        INTEGER NOT NULL,
    started_at    TEXT NOT NULL,
    passed        INTEGER NOT NULL,
    failed_stage  TEXT,
    error         TEXT,
    findings_json TEXT NOT NULL,
    parse_s       REAL NOT NULL,
    compile_s     REAL NOT NULL,
    simulate_s    REAL NOT NULL,
    validate_s    REAL NOT NULL,
    input_tokens  INTEGER NOT NULL DEFAULT 0,
    output_tokens INTEGER NOT NULL DEFAULT 0,
    cost_usd      REAL,
    record_json   TEXT NOT NULL,
    PRIMARY KEY (run_id, number)
);
CREATE TABLE IF NOT EXISTS artifacts (
    id         INTEGER PRIMARY KEY AUTOINCREMENT,
    run_id     TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
    attempt    INTEGER,
    name       TEXT NOT NULL,
    kind       TEXT NOT NULL DEFAULT 'json',
    created_by TEXT NOT NULL DEFAULT '',
    created_at TEXT NOT NULL,
    data_json  TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS artifacts_run ON artifacts (run_id, name);
CREATE TABLE IF NOT EXISTS approvals (
    id          INTEGER PRIMARY KEY AUTOINCREMENT,
    run_id      TEXT NOT NULL REFERENCES runs (id) ON DELETE CASCADE,
    approver    TEXT NOT NULL,
    decision    TEXT NOT NULL DEFAULT 'approved',
    note        TEXT NOT NULL DEFAULT '',
    approved_at TEXT NOT NULL
);
CREATE INDEX IF NOT EXISTS approvals_run ON approvals (run_id);
"""
