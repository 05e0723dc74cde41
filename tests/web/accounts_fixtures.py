"""Helpers of the accounts tests: a shared server's app, its accounts, a run to sign.

Importable by name (tests/web is on sys.path, see conftest.py).  The run is made from
real parts (the Fig. 5 structured protocol, the real compiler and simulator) and its
translate event names its author, as the web job records it.
"""

from __future__ import annotations

from pathlib import Path

from plateflow.compile import compile_protocol
from plateflow.loop.record import AttemptRecord, RunRecord, outcome_name, sha256_text
from plateflow.model.layout_io import read_layout
from plateflow.model.platform import load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.store import RunStore, accounts, audit

REPO = Path(__file__).resolve().parents[2]
PASSWORDS = {"ada": "ada-admin-secret", "ann": "ann-author-secret",
             "rex": "rex-reviewer-secret", "rae": "rae-reviewer-secret"}
ROLES = {"ada": "admin", "ann": "author", "rex": "reviewer", "rae": "reviewer"}
FAST_HASH = {"time_cost": 1, "memory_cost": 1024, "parallelism": 1}
"""Cheap argon2 parameters for tests (the machine's two cores are shared)."""
TEXT = "Wash 3 times with 250 µL. Add 50 µL of the conjugate to every well.\n"


def add_accounts(store: RunStore) -> None:
    for name, role in ROLES.items():
        accounts.add_user(store, name, role, PASSWORDS[name], by="test")


def make_run(store: RunStore, run_id: str, author: str, *, passed: bool = True) -> RunRecord:
    protocol = StructuredProtocol.model_validate_json(
        (REPO / "examples" / "fig5_structured.json").read_text(encoding="utf-8"))
    layout = read_layout(REPO / "examples" / "fig5_layout.csv")
    platform = load_platform("bioforge")
    sequence = compile_protocol(protocol, layout, platform)
    from plateflow.simulate import simulate

    attempt = AttemptRecord(number=1, passed=passed, protocol=protocol, sequence=sequence,
                            simulation=simulate(sequence, platform),
                            failed_stage=None if passed else "validate")
    record = RunRecord(id=run_id, protocol_text=TEXT, protocol_sha256=sha256_text(TEXT),
                       layout=layout, platform="bioforge", parser="rules", validator="rules",
                       attempts=[attempt], passed=passed,
                       outcome=outcome_name(1 if passed else None), protocol_name="test run")
    store.save_run(record)
    store.save_attempt(record.id, attempt)
    audit.record(store, "translate", author, record.id, "made by the test")
    return record


def login(client, name: str, password: str | None = None):
    """Sign in as the page does: the login page's CSRF cookie echoed in the header."""
    client.cookies.clear()
    assert client.get("/login").status_code == 200
    response = client.post("/api/login", json={"name": name,
                                               "password": password or PASSWORDS[name]},
                           headers={"x-csrf-token": client.cookies.get("pf_csrf") or ""})
    return response


def csrf(client) -> dict:
    return {"x-csrf-token": client.cookies.get("pf_csrf") or ""}


def approve(client, run_id: str, **changes):
    view = client.get(f"/api/runs/{run_id}").json()
    body = {"run_id": view["run_id"], "digest": view["digest"],
            "acknowledged": view["verification"]["to_acknowledge"], **changes}
    return client.post(f"/api/runs/{run_id}/approve", json=body, headers=csrf(client))
