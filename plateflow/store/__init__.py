"""The run store (SQLite or PostgreSQL): runs, attempts, artifacts, approvals, web jobs."""

from plateflow.store.runs import (
    Approval,
    Artifact,
    RunStore,
    RunSummary,
    StoreError,
    default_store_path,
    default_store_url,
)

__all__ = ["Approval", "Artifact", "RunStore", "RunSummary", "StoreError", "default_store_path",
           "default_store_url"]
