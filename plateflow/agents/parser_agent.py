"""The Parser Agent: protocol text -> :class:`StructuredProtocol`, by a model or by rules.

:class:`LLMParser` asks a provider for JSON under the structured protocol's schema and
validates the reply straight into the pydantic model.  A reply that is empty, refused,
truncated, not JSON or off-schema is sent back to the model with the reason (a
"repair" turn) up to ``[client] schema_repairs`` times, and every such failure is
counted.  Feedback from a failed validation arrives as ``feedback`` (with the previous
answer) and is attached to the input, as the paper does.

:class:`RulesParser` wraps the offline parser so it takes part in the same loop.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from plateflow.agents.base import CallRecord, Reply
from plateflow.agents.prompting import compact_json, parser_system_prompt, parser_user_message
from plateflow.agents.repair import ModelAgent, ask_with_repairs
from plateflow.errors import problem_message
from plateflow.model.empty import empty_list
from plateflow.model.layout import PlateLayout
from plateflow.model.protocol import StructuredProtocol, protocol_json_schema


class ParseOutcome(BaseModel):
    """What one parse produced: a protocol, or the reason there is none."""

    model_config = ConfigDict(extra="forbid", arbitrary_types_allowed=True)

    protocol: StructuredProtocol | None = None
    error: str | None = Field(default=None, description="Why no protocol came out.")
    fatal: bool = Field(default=False, description="True for a transport failure: stop the run.")
    schema_failures: int = 0
    calls: list[CallRecord] = Field(default_factory=empty_list)


@runtime_checkable
class ParserAgent(Protocol):
    """Anything that turns text into a structured protocol inside the loop."""

    name: str
    deterministic: bool

    def parse(self, text: str, layout: PlateLayout, *, feedback: str = "",
              previous: StructuredProtocol | None = None) -> ParseOutcome: ...

    def info(self) -> dict[str, Any]: ...


def schema_problem(exc: ValidationError, limit: int = 8) -> str:
    """A pydantic error, as a short list a model can act on."""
    errors = exc.errors()
    parts = []
    for err in errors[:limit]:
        where = ".".join(str(p) for p in err["loc"]) or "(top level)"
        parts.append(f"{where}: {problem_message(err)}")
    more = f" (and {len(errors) - limit} more)" if len(errors) > limit else ""
    return f"{len(errors)} schema error(s): " + "; ".join(parts) + more


class RulesParser:
    """The offline rule parser as a loop member (deterministic: ignores feedback)."""

    name = "rules"
    deterministic = True

    def parse(self, text: str, layout: PlateLayout, *, feedback: str = "",
              previous: StructuredProtocol | None = None) -> ParseOutcome:
        from plateflow.parse import parse_protocol

        return ParseOutcome(protocol=parse_protocol(text))

    def info(self) -> dict[str, Any]:
        return {"provider": "rules", "model": "plateflow offline parser", "endpoint": "in-process"}


class LLMParser(ModelAgent):
    """A model as the Parser Agent."""

    deterministic = False

    def parse(self, text: str, layout: PlateLayout, *, feedback: str = "",
              previous: StructuredProtocol | None = None) -> ParseOutcome:
        system = parser_system_prompt(self.platform, layout.plate.size)
        earlier = compact_json(previous.model_dump(mode="json", exclude_none=True)) \
            if previous is not None else ""
        user = parser_user_message(text, layout, previous=earlier, feedback=feedback)
        result = ask_with_repairs(
            self.provider, system=system, message=user, schema=protocol_json_schema(),
            name="structured_protocol", read=self._read,
            repairs=self.config.client.schema_repairs, purpose="parse",
            again="Answer again with the complete structured protocol as one JSON object that "
                  "fits the schema, and nothing else.",
        )
        outcome = ParseOutcome(protocol=result.value, error=result.error, fatal=result.fatal,
                               schema_failures=result.schema_failures, calls=result.calls)
        if result.value is None and not result.fatal:
            outcome.error = (f"no usable structured protocol after {len(result.calls)} "
                             f"replies: {result.error}")
        return outcome

    @staticmethod
    def _read(reply: Reply) -> tuple[StructuredProtocol | None, str | None]:
        problem = reply.problem()
        if problem is not None:
            return None, problem
        if not isinstance(reply.parsed, dict):
            return None, f"the reply is JSON but not an object (got {type(reply.parsed).__name__})"
        try:
            return StructuredProtocol.model_validate(reply.parsed), None
        except ValidationError as exc:
            return None, schema_problem(exc)
