"""Bounded retries with exponential backoff, and a per-endpoint rate limit.

Only transient failures are retried: timeouts, connection errors, HTTP 408/409/429
and 5xx (including Anthropic's 529 "overloaded").  A 400/401/403/404 will not get
better by asking again, so it fails at once.  When the retries are spent the call
fails with :class:`ProviderCallFailed`, which the loop records as such.  The SDKs'
own retry loops are switched off (``max_retries=0``) so that this policy, the one in
the config file, is the only one and every try is counted.

Every call has a time budget (``[client] budget_s``, 55 s by default): each try is
given at most the time left (:meth:`CallBudget.try_timeout`), and no retry starts
that could not finish inside it, so a server that never answers costs under a
minute, not ``timeout x tries``.  Failure messages pass through
:func:`plateflow.agents.redact.redact` when they are made: nothing downstream (store,
files, console, web) ever sees a key a server echoed back.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, TypeVar

from plateflow.agents.config import ClientPolicy
from plateflow.agents.redact import redact
from plateflow.errors import ProviderError

T = TypeVar("T")

FailureKind = Literal["timeout", "connection", "rate_limit", "server", "fatal"]


@dataclass(frozen=True)
class Failure:
    """A provider exception, classified."""

    kind: FailureKind
    message: str
    retry_after_s: float | None = None

    @property
    def retryable(self) -> bool:
        return self.kind != "fatal"


class ProviderCallFailed(ProviderError):
    """A model call failed for good; ``kind`` and ``tries`` say how."""

    def __init__(self, message: str, kind: FailureKind, tries: int) -> None:
        super().__init__(redact(message))  # the provider boundary: no key gets past here
        self.kind = kind
        self.tries = tries


class CallBudget:
    """The time one model call may still spend, retries included."""

    MIN_TRY_S = 1.0
    """A retry needs at least this long left to be worth starting."""

    def __init__(self, policy: ClientPolicy, clock: Callable[[], float] = time.monotonic
                 ) -> None:
        self.policy = policy
        self._clock = clock
        self.deadline = clock() + policy.call_budget_s

    def left(self) -> float:
        return max(0.0, self.deadline - self._clock())

    def try_timeout(self) -> tuple[float, float]:
        """(connect, read) seconds for the next try: the policy's, cut to the time left."""
        left = max(self.MIN_TRY_S, self.left())
        return min(self.policy.connect_timeout_s, left), min(self.policy.timeout_s, left)


_ADVICE: dict[str, str] = {
    "timeout": "the server did not answer in time; raise [client] timeout_s or check the server",
    "connection": "check that the server is running and the URL is right",
    "rate_limit": "the provider is rate-limiting; raise [client] min_interval_s or retry later",
    "server": "the provider had a server error; retry later",
    "fatal": "fix the request (model name, API key, parameters) and run again",
}


def classify_status(status: int, message: str, retry_after: str | None = None) -> Failure:
    """Classify an HTTP error status the same way for every provider."""
    wait: float | None = None
    if retry_after:
        try:
            wait = max(0.0, float(retry_after))
        except ValueError:
            wait = None
    text = f"HTTP {status}: {message}".strip()
    if status == 429:
        return Failure("rate_limit", text, wait)
    if status in (408, 409) or status >= 500:
        return Failure("server", text, wait)
    if status == 401:
        return Failure("fatal", f"{text} (the API key was refused: check the environment "
                                "variable or the [keys] table of the config file)")
    if status == 404:
        return Failure("fatal", f"{text} (unknown model or URL: check the model spec)")
    return Failure("fatal", text)


class RateLimiter:
    """Keeps at least ``min_interval_s`` between the starts of calls to one endpoint."""

    _lock = threading.Lock()
    _last: dict[str, float] = {}

    @classmethod
    def wait(cls, endpoint: str, min_interval_s: float,
             sleep: Callable[[float], None] = time.sleep) -> None:
        if min_interval_s <= 0:
            return
        with cls._lock:
            now = time.monotonic()
            earliest = cls._last.get(endpoint, float("-inf")) + min_interval_s
            start = max(now, earliest)
            cls._last[endpoint] = start
        if start > now:
            sleep(start - now)


def backoff_delay(policy: ClientPolicy, retry: int, failure: Failure) -> float:
    """Seconds to wait before retry number ``retry`` (1-based)."""
    delay = min(policy.backoff_s * (2 ** (retry - 1)), policy.backoff_max_s)
    if failure.retry_after_s is not None:
        delay = max(delay, min(failure.retry_after_s, policy.backoff_max_s))
    return delay


def call_with_retries(
    call: Callable[[], T],
    policy: ClientPolicy,
    classify: Callable[[BaseException], Failure | None],
    *,
    what: str,
    endpoint: str = "",
    sleep: Callable[[float], None] = time.sleep,
    budget: CallBudget | None = None,
) -> tuple[T, int]:
    """Run ``call`` with the policy's retries; returns (result, tries).

    ``classify`` maps a provider exception to a :class:`Failure` (None: not a provider
    error, re-raised unchanged).  Raises :class:`ProviderCallFailed` when a fatal
    failure occurs, the retries are spent or the next retry would overrun ``budget``
    (made from the policy when not given; the provider uses the same one to size each
    try's timeout).
    """
    budget = budget or CallBudget(policy)
    tries = 0
    while True:
        tries += 1
        RateLimiter.wait(endpoint or what, policy.min_interval_s, sleep)
        try:
            return call(), tries
        except Exception as exc:
            failure = classify(exc)
            if failure is None:
                raise
        retries_done = tries - 1
        delay = backoff_delay(policy, tries, failure)
        out_of_time = budget.left() < delay + CallBudget.MIN_TRY_S
        if not failure.retryable or retries_done >= policy.retries or out_of_time:
            spent = "" if not failure.retryable else f" after {tries} tries"
            if failure.retryable and out_of_time and retries_done < policy.retries:
                spent += f" (the call's budget of {policy.call_budget_s:g} s is spent)"
            raise ProviderCallFailed(
                f"{what}: {failure.kind.replace('_', ' ')}{spent}: {failure.message}; "
                f"{_ADVICE[failure.kind]}",
                kind=failure.kind,
                tries=tries,
            ) from None
        sleep(delay)
