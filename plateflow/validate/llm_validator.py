"""The LLM Validation Agent: a (different) model reviews text, protocol and commands.

It sees the original text, the structured protocol and the command sequence, checks
completeness, parameter accuracy and execution order, and answers with a
:class:`ReviewReply`.  Its findings are added to the symbolic validator's.  A reply
that cannot be read (after the configured repairs) fails the attempt with a finding
whose source is ``validator-error``, which the loop does not send to the parser as
feedback (the parser did nothing wrong).
"""

from __future__ import annotations

from pydantic import ValidationError

from plateflow.agents.base import CallRecord, Message, Provider
from plateflow.agents.config import AgentConfig
from plateflow.agents.parser_agent import schema_problem
from plateflow.agents.prompting import compact_json, protocol_block, validator_system_prompt
from plateflow.errors import ProviderError
from plateflow.model.command_labels import command_labels
from plateflow.model.commands import CommandSequence
from plateflow.validate.findings import VALIDATOR_ERROR, Finding, ReviewReply, Verdict
from plateflow.validate.subject import Subject

MAX_LISTED_COMMANDS = 400
"""Longer sequences are shown per step as their first and last commands (the
symbolic validator and the simulator still check every command)."""


def command_listing(sequence: CommandSequence, limit: int = MAX_LISTED_COMMANDS) -> str:
    """Numbered commands (0-based, as findings cite them) with their step and rule."""
    rows = [f"{i} [step {c.step}] {label}" for i, (c, label) in enumerate(
        zip(sequence.commands, command_labels(sequence.commands), strict=True))]
    if len(rows) <= limit:
        return "\n".join(rows)
    by_step: dict[int | None, list[int]] = {}
    for i, command in enumerate(sequence.commands):
        by_step.setdefault(command.step, []).append(i)
    keep = max(4, limit // max(1, len(by_step)))
    lines = []
    for indices in by_step.values():
        head, tail = indices[: keep - 2], indices[keep - 2:]
        shown = head + (tail[-2:] if len(tail) > 2 else tail)
        for n, i in enumerate(shown):
            lines.append(rows[i])
            if n == len(head) - 1 and len(tail) > 2:
                lines.append(f"... ({len(tail) - 2} more commands of this step)")
    return "\n".join(lines)


def _tagged(subject: Subject) -> str:
    if subject.protocol is None:
        return ""
    try:
        from plateflow.model.render import render_tagged
    except ImportError:
        return ""
    try:
        return render_tagged(subject.protocol)
    except Exception:  # a rendering bug must not hide the JSON, which is also sent
        return ""


def review_message(subject: Subject) -> str:
    """The validator's input: text, structured protocol (tagged and JSON), commands."""
    parts = [protocol_block(subject.text), ""]
    if subject.protocol is not None:
        tagged = _tagged(subject)
        if tagged:
            parts += ["Structured protocol:", tagged, ""]
        parts += ["Structured protocol as JSON (instrument steps are indexed from 0):",
                  compact_json(subject.protocol.model_dump(mode="json", exclude_none=True)), ""]
    else:
        parts += ["(No structured protocol: the commands were written directly from the text.)",
                  ""]
    parts += [f"Command sequence ({len(subject.sequence.commands)} commands, index [step] "
              "command):", command_listing(subject.sequence)]
    sim = subject.simulation
    verdict = "accepted every command." if sim.ok else \
        f"rejected: {sim.rejection.message() if sim.rejection else 'no reason given'}"
    parts += ["", "Digital twin: " + verdict]
    return "\n".join(parts)


class LLMValidator:
    """A model as the Validation Agent; ``last_calls`` holds the calls of the last review."""

    def __init__(self, provider: Provider, config: AgentConfig | None = None) -> None:
        self.provider = provider
        self.config = config or AgentConfig()
        self.name = f"llm:{provider.spec}"
        self.last_calls: list[CallRecord] = []

    def info(self) -> dict:
        return self.provider.info()

    def validate(self, subject: Subject) -> Verdict:
        system = validator_system_prompt()
        message, purpose = review_message(subject), "validate"
        schema = ReviewReply.model_json_schema()
        history: list[Message] = []
        self.last_calls = []
        problem = ""
        spec = str(self.provider.spec)
        for _ in range(self.config.client.schema_repairs + 1):
            try:
                reply = self.provider.complete_json(system, message, schema, name="review",
                                                    history=history)
            except ProviderError as exc:
                self.last_calls.append(CallRecord(purpose=purpose, spec=spec, system=system,
                                                  user=message, error=str(exc)))
                raise
            problem = reply.problem() or ""
            review: ReviewReply | None = None
            if not problem:
                try:
                    review = ReviewReply.model_validate(reply.parsed)
                except ValidationError as exc:
                    problem = schema_problem(exc)
            self.last_calls.append(CallRecord.of(purpose, spec, system, message, reply,
                                                 problem or None))
            if review is not None:
                return self._verdict(review)
            history += [Message(role="user", content=message),
                        Message(role="assistant", content=reply.text or "(empty reply)")]
            message, purpose = (f"Your reply could not be used: {problem}. Answer again with "
                                "the review as one JSON object only."), "validate-repair"
        return Verdict(passed=False, validators=[self.name], findings=[Finding(
            criterion="completeness", source=VALIDATOR_ERROR,
            message=f"the validator's reply could not be read: {problem}",
            fix="retry, or choose a validator model that follows the JSON schema",
        )])

    def _verdict(self, review: ReviewReply) -> Verdict:
        severity = "warning" if review.passed else "error"
        findings = [Finding(criterion=f.criterion, location=f.location, message=f.message,
                            fix=f.fix, severity=severity, source=self.name)
                    for f in review.findings]
        if not review.passed and not findings:
            findings.append(Finding(criterion="completeness", source=self.name,
                                    message="the validator failed the attempt without naming "
                                    "a problem", fix="check the whole translation again"))
        return Verdict.from_findings(findings, self.name)
