"""Error types that carry a message fit to show a user (no traceback needed).

Every failure a user can cause (bad text, a bad layout, an impossible value, a
malformed model reply) is raised as a :class:`PlateflowError` subclass whose
message names the line, step, well or command and says how to fix it. The CLI
prints the message and exits non-zero.
"""

from __future__ import annotations


class PlateflowError(Exception):
    """Base class for user-facing errors."""

    exit_code = 2


class InputError(PlateflowError):
    """The input file or text cannot be used (empty, binary, too large, not a protocol)."""


class LayoutError(PlateflowError):
    """A plate layout is malformed; the message names the row or well."""


class PlatformError(PlateflowError):
    """A platform description is malformed or lacks something the compiler needs."""


class CompileError(PlateflowError):
    """A structured protocol cannot be compiled; the message names the step."""

    def __init__(self, message: str, step: int | None = None) -> None:
        super().__init__(message)
        self.step = step


class SimulationError(PlateflowError):
    """A command sequence is physically impossible; names the first bad command."""

    def __init__(self, message: str, index: int | None = None) -> None:
        super().__init__(message)
        self.index = index


class ParserDefect(PlateflowError):
    """The rules parser itself failed on a sentence: a plateflow bug, not a fault of the
    text.  The message names the line and the failure, so that the user can reword the
    line (or use a model parser) today and report it; the original exception is chained."""

    exit_code = 70  # EX_SOFTWARE: an internal error

    @classmethod
    def at(cls, line: int, text: str, exc: Exception) -> ParserDefect:
        """The error for ``exc`` raised while reading source line ``line`` (``text``)."""
        shown = " ".join(text.split())
        shown = shown if len(shown) <= 80 else shown[:77] + "..."
        return cls(f"the rules parser failed on line {line} ('{shown}'): "
                   f"{type(exc).__name__}: {exc}. This is a plateflow defect, not a fault "
                   "of your text: please report it with that line; meanwhile reword the "
                   "line, or parse with a model ('--parser openai:MODEL' or another provider)")


class ProviderError(PlateflowError):
    """A model provider failed (timeout, HTTP error, refused or malformed reply)."""


_PYDANTIC_PREFIXES = ("Value error, ", "Assertion failed, ")
"""What pydantic puts before the message of a ValueError/AssertionError raised in a
validator: noise to a user, whose message already says what is wrong."""


def problem_message(problem: dict) -> str:  # pydantic's ErrorDetails is a TypedDict
    """The text of one pydantic error (an item of ``ValidationError.errors()``), without
    pydantic's "Value error, " prefix; every place that shows such an error uses this."""
    message = str(problem.get("msg", "invalid value"))
    for prefix in _PYDANTIC_PREFIXES:
        if message.startswith(prefix):
            return message[len(prefix):]
    return message


class ModelServerError(ProviderError):
    """The model server gave no answer at all to a run's first call (wrong URL or model,
    refused key, no server behind the port): a setup problem, not a translation outcome.

    The loop raises it instead of recording a failed attempt; the run is not kept in the
    store, and the CLI exits with the usage/environment code (2).
    """

    exit_code = 2
