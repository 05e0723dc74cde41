"""Work functions for the web security tests, importable by the job worker processes.

A job's work function is pickled into a worker process, so it must live in a module
the worker can import (the fork server inherits pytest's ``sys.path``); closures in a
test cannot be sent there.
"""

from __future__ import annotations

import time
from typing import Any

from plateflow.web.pipeline import run_translation


def hold_the_interpreter(context: Any, *, terms: int = 30_000_000, **_: Any) -> dict:
    """One long C-level loop that never releases the GIL (like a runaway regex)."""
    started = time.monotonic()
    total = sum(range(terms))
    return {"total": total, "seconds": time.monotonic() - started}


def slow_translation(context: Any, **kwargs: Any) -> dict:
    """The real web translation with the offline parser behind a 1 s delay per parse
    (a test double for a slow model), patched inside the worker process only."""
    import plateflow.loop as loop
    from plateflow.agents.factory import build_parser
    from plateflow.agents.spec import parse_spec
    from plateflow.model.platform import load_platform

    real_translate = loop.translate

    class SlowRulesParser:
        name = "rules (delayed by the test)"
        deterministic = True

        def __init__(self) -> None:
            self.inner = build_parser(parse_spec("rules"), load_platform("bioforge"), None)

        def parse(self, *args: Any, **kw: Any) -> Any:
            context.progress({"type": "test", "message": "parsing"})
            time.sleep(1.0)
            return self.inner.parse(*args, **kw)

    def delayed(*args: Any, **kw: Any) -> Any:
        kw["parser"] = SlowRulesParser()
        return real_translate(*args, **kw)

    loop.translate = delayed
    return run_translation(context, **kwargs)


def sleeper(context: Any, *, seconds: float = 30.0, **_: Any) -> dict:
    """Ignores cancel requests: only the forced stop ends it."""
    time.sleep(seconds)
    return {"slept": seconds}
