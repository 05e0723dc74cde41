"""LLM direct mapping, the paper's Test 3 baseline: text -> device commands, no rules.

The same model that would parse is asked for the command list itself.  Its reply is
validated straight into :mod:`plateflow.model.commands` types, then goes through the
simulator and the validators exactly like a compiled sequence, so the evaluation can
compare rule-based mapping against it on equal terms.
"""

from __future__ import annotations

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from plateflow.agents.base import CallRecord, Reply
from plateflow.agents.parser_agent import schema_problem
from plateflow.agents.prompting import (
    compact_json,
    describe_wells,
    direct_mapping_system_prompt,
    protocol_block,
)
from plateflow.agents.repair import ModelAgent, ask_with_repairs
from plateflow.model.commands import Command, CommandSequence
from plateflow.model.empty import empty_dict, empty_list
from plateflow.model.layout import PlateLayout


class DirectReply(BaseModel):
    """The JSON object a direct-mapping model must answer with."""

    model_config = ConfigDict(extra="forbid")

    commands: list[Command] = Field(min_length=1)
    reservoirs: dict[int, str] = Field(default_factory=empty_dict)
    preloaded: dict[str, float] = Field(
        default_factory=empty_dict, description="µL each well holds before the run, if any.")

    @field_validator("reservoirs")
    @classmethod
    def _positive(cls, value: dict[int, str]) -> dict[int, str]:
        bad = [p for p in value if p < 1]
        if bad:
            raise ValueError(f"reservoir positions start at 1 (got {bad})")
        return value


class DirectOutcome(BaseModel):
    """What one direct-mapping call produced."""

    model_config = ConfigDict(extra="forbid")

    sequence: CommandSequence | None = None
    error: str | None = None
    fatal: bool = False
    schema_failures: int = 0
    calls: list[CallRecord] = Field(default_factory=empty_list)


class DirectMapper(ModelAgent):
    """A model that emits the command sequence itself."""

    def map(self, text: str, layout: PlateLayout, *, feedback: str = "",
            previous: CommandSequence | None = None) -> DirectOutcome:
        system = direct_mapping_system_prompt(self.platform, layout.plate.size)
        parts = [describe_wells(layout), "", protocol_block(text)]
        if feedback:
            if previous is not None:
                parts += ["", "Your previous answer:",
                          compact_json({"commands": [c.model_dump(mode="json")
                                                     for c in previous.commands],
                                        "reservoirs": previous.reservoirs,
                                        "preloaded": previous.preloaded})]
            parts += ["", "<review>", feedback, "</review>", "",
                      "Answer again with the corrected, complete JSON object."]

        def read(reply: Reply) -> tuple[DirectReply | None, str | None]:
            problem = reply.problem()
            if problem is not None:
                return None, problem
            try:
                return DirectReply.model_validate(reply.parsed), None
            except ValidationError as exc:
                return None, schema_problem(exc)

        result = ask_with_repairs(
            self.provider, system=system, message="\n".join(parts),
            schema=DirectReply.model_json_schema(), name="command_sequence", read=read,
            repairs=self.config.client.schema_repairs, purpose="direct",
            again="Answer again with the complete JSON object only.",
        )
        outcome = DirectOutcome(error=result.error, fatal=result.fatal,
                                schema_failures=result.schema_failures, calls=result.calls)
        parsed = result.value
        if parsed is not None:
            outcome.sequence = CommandSequence(
                platform=self.platform.id, plate_size=layout.plate.size,
                commands=parsed.commands, reservoirs=parsed.reservoirs,
                wells=layout.used_wells(), preloaded=parsed.preloaded,
            )
        elif not result.fatal:
            outcome.error = (f"no usable command list after {len(result.calls)} replies: "
                             f"{result.error}")
        return outcome
