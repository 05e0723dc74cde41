"""The self-correction loop: parse -> compile -> simulate -> validate, at most N attempts.

Each attempt's failure becomes structured feedback (the findings, as text) attached to
the next attempt's parser input.  The outcome is "1st pass", "2nd pass", "3rd pass" or
"final fail".  Every attempt is recorded with its inputs, outputs, findings, latency
split, tokens and cost, and (when a store is given) saved as it finishes, so a crash
or a kill still leaves the attempts made so far on record.

The symbolic validator always runs; an LLM validator adds its findings.  A failure of
the model transport (retries spent) stops the run: asking again at once would meet
the same outage, and the record says what happened.  A server that answers none of
the first attempt's calls is a setup problem, not a translation: the loop raises
:class:`~plateflow.errors.ModelServerError` and keeps no run.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, Literal

from plateflow.agents.config import AgentConfig
from plateflow.errors import InputError, ModelServerError, PlateflowError, ProviderError
from plateflow.loop.compile_fixes import compile_fix
from plateflow.loop.members import build_members
from plateflow.loop.outcome import record_outcome
from plateflow.loop.overrides import UserValue
from plateflow.loop.overrides import apply as apply_user_values
from plateflow.loop.record import (
    FINAL_FAIL,
    AttemptRecord,
    RunRecord,
    now_iso,
    outcome_name,
    sha256_text,
)
from plateflow.loop.support import (
    Progress,
    cost_of,
    never_answered,
    new_run_id,
    own_values,
    plateflow_version,
    usage_of,
)
from plateflow.model.commands import CommandSequence
from plateflow.model.layout import PlateLayout, default_layout
from plateflow.model.outcome import Outcome
from plateflow.model.platform import Platform, load_platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.validate.findings import (
    VALIDATOR_ERROR,
    Finding,
    Location,
    Verdict,
    render_feedback,
)
from plateflow.validate.subject import Subject, Validator
from plateflow.validate.symbolic import SymbolicValidator

if TYPE_CHECKING:  # the model-backed agents load only when a run asks for a model
    from plateflow.agents.direct_mapping import DirectMapper
    from plateflow.agents.parser_agent import ParserAgent

Mapping = Literal["rules", "direct"]
MAX_ATTEMPTS = 10


class _Loop:
    """One run's state; :func:`translate` is the public entry point."""

    def __init__(self, text: str, layout: PlateLayout, platform: Platform, parser: Any,
                 llm_validator: Validator | None, symbolic: SymbolicValidator,
                 mapping: Mapping, tip_policy: str, config: AgentConfig, record: RunRecord,
                 store: Any, progress: Callable[[Progress], None] | None,
                 samples: str = "auto", user_values: list[UserValue] | None = None) -> None:
        self.text, self.layout, self.platform = text, layout, platform
        self.mounted: Platform | None = None  # a robot's platform with the plan's pipettes
        self.user_values = list(user_values or [])
        self.parser, self.llm_validator, self.symbolic = parser, llm_validator, symbolic
        self.mapping, self.tip_policy, self.config = mapping, tip_policy, config
        self.samples = samples
        self.record, self.store, self.progress = record, store, progress

    def say(self, attempt: int, stage: str, message: str) -> None:
        if self.progress is not None:
            self.progress(Progress(attempt, stage, message))

    def run(self) -> RunRecord:
        record = self.record
        feedback = ""
        previous_protocol: StructuredProtocol | None = None
        previous_sequence: CommandSequence | None = None
        for number in range(1, record.attempts_max + 1):
            attempt = AttemptRecord(number=number, feedback=feedback)
            stop = self.attempt(attempt, feedback, previous_protocol, previous_sequence)
            record.attempts.append(attempt)
            self._note_snapshots(attempt)
            if self.store is not None:
                self.store.save_attempt(record.id, attempt)
            if attempt.passed:
                record.outcome, record.passed = outcome_name(number), True
                break
            if stop:
                break
            previous_protocol = attempt.protocol or previous_protocol
            previous_sequence = attempt.sequence or previous_sequence
            feedback = render_feedback(
                [f for f in attempt.findings
                 if f.severity == "error" and f.source != VALIDATOR_ERROR], number)
            if getattr(self.parser, "deterministic", False):
                record.notes.append("the parser is deterministic (offline rules): another "
                                    "attempt would give the same result, so the loop stopped")
                break
        if not record.passed:
            record.outcome = FINAL_FAIL
        record.verification = record_outcome(record)
        record.finished_at = now_iso()
        return record

    def _server_message(self, role: str, error: str | None) -> str:
        endpoint = self.record.providers.get(role, {}).get("endpoint") or "(SDK default)"
        return (f"the {role} model server at {endpoint} answered no call, so nothing was "
                f"translated and no run is kept: {error}")

    def _note_snapshots(self, attempt: AttemptRecord) -> None:
        """The model snapshot that answered (the server's name for it), once per role."""
        for role, is_role in (("parser", lambda c: not c.purpose.startswith("validate")),
                              ("validator", lambda c: c.purpose.startswith("validate"))):
            info = self.record.providers.get(role)
            if info is None or info.get("snapshot"):
                continue
            models = [c.model for c in attempt.calls if is_role(c) and c.model]
            if models:
                info["snapshot"] = models[0]

    def attempt(self, attempt: AttemptRecord, feedback: str,
                previous_protocol: StructuredProtocol | None,
                previous_sequence: CommandSequence | None) -> bool:
        """Run one attempt into ``attempt``; returns True when the run must stop."""
        n = attempt.number
        # 1. parse (or map directly)
        self.say(n, "parse", f"attempt {n}/{self.record.attempts_max}: {self.record.parser}")
        started = time.perf_counter()
        try:
            if self.mapping == "direct":
                direct = self.parser.map(self.text, self.layout, feedback=feedback,
                                         previous=previous_sequence)
                outcome_error, fatal = direct.error, direct.fatal
                attempt.calls += direct.calls
                attempt.schema_failures = direct.schema_failures
                attempt.sequence = direct.sequence
                produced = direct.sequence is not None
            else:
                parsed = self.parser.parse(self.text, self.layout, feedback=feedback,
                                           previous=previous_protocol)
                outcome_error, fatal = parsed.error, parsed.fatal
                attempt.calls += parsed.calls
                attempt.schema_failures = parsed.schema_failures
                attempt.protocol = parsed.protocol
                produced = parsed.protocol is not None
                from plateflow.agents.parser_agent import RulesParser

                if parsed.protocol is not None and isinstance(self.parser, RulesParser):
                    # The validator's reference is this same offline parse: no second parse.
                    self.symbolic.prime(self.text, parsed.protocol.model_copy(deep=True))
        except PlateflowError as exc:
            # The offline parser reads no protocol (InputError): nothing to retry.
            outcome_error, fatal, produced = str(exc), True, False
        attempt.latency.parse_s = time.perf_counter() - started
        attempt.parser_usage = usage_of(attempt.calls)
        if not produced:
            if fatal and n == 1 and never_answered(attempt.calls):
                raise ModelServerError(self._server_message("parser", outcome_error))
            what = "command list" if self.mapping == "direct" else "structured protocol"
            attempt.failed_stage, attempt.error = "parse", outcome_error
            attempt.findings.append(Finding(
                criterion="completeness", source="parser",
                message=f"no usable {what}: {outcome_error}",
                fix="check that the text is a plate protocol (see the message)"
                if getattr(self.parser, "deterministic", False)
                else "fix what the message names (server, model, key), then run again"
                if fatal else "answer with one JSON object that fits the schema"))
            self.say(n, "parse", f"failed: {outcome_error}")
            if fatal:
                self.record.error = outcome_error
            self._price(attempt)
            return fatal
        # 2. compile
        if self.mapping == "rules" and self.user_values:
            assert attempt.protocol is not None
            try:
                self.record.user_values = apply_user_values(attempt.protocol, self.user_values)
            except InputError as exc:
                attempt.failed_stage, attempt.error = "parse", str(exc)
                attempt.findings.append(Finding(
                    criterion="completeness", source="user", message=str(exc),
                    fix="correct the --set/--params value (steps as structured.txt numbers "
                        "them)"))
                self.record.error = str(exc)
                return True
        if self.mapping == "rules":
            assert attempt.protocol is not None
            self.say(n, "compile", f"{len(attempt.protocol.instrument)} instrument steps")
            started = time.perf_counter()
            try:
                from plateflow.compile import compile_protocol

                if self.platform.backend is not None:
                    # A robot: plan as its export does (pipette set, troughs and tubes), so
                    # that the reviewed sequence is the one its script lowers.
                    from plateflow.export.lowering import check_stops
                    from plateflow.export.plan import prepare_on

                    plan = prepare_on(attempt.protocol, self.layout, self.platform,
                                      tip_policy=self.tip_policy, samples=self.samples,
                                      check=False)
                    check_stops(plan)  # a refill inside an addition: not exportable
                    attempt.sequence, self.mounted = plan.sequence, plan.platform
                else:
                    attempt.sequence = compile_protocol(attempt.protocol, self.layout,
                                                        self.platform,
                                                        tip_policy=self.tip_policy,  # type: ignore[arg-type]
                                                        samples=self.samples)  # type: ignore[arg-type]
            except PlateflowError as exc:
                step = getattr(exc, "step", None)
                attempt.failed_stage, attempt.error = "compile", str(exc)
                attempt.findings.append(Finding(
                    criterion="physical", source="compiler", location=Location(step=step),
                    message=f"the compiler rejects the structured protocol: {exc}",
                    fix=compile_fix(str(exc), step)))
                attempt.latency.compile_s = time.perf_counter() - started
                self.say(n, "compile", f"rejected: {exc}")
                self._price(attempt)
                return False
            except Exception as exc:  # a compiler bug: record it, do not retry blindly
                return self._internal(attempt, "compile", exc, started)
            attempt.latency.compile_s = time.perf_counter() - started
        assert attempt.sequence is not None
        # 3. simulate
        self.say(n, "simulate", f"{len(attempt.sequence.commands)} commands")
        started = time.perf_counter()
        try:
            from plateflow.simulate import simulate

            attempt.simulation = simulate(attempt.sequence, self.mounted or self.platform)
            if self.mounted is not None and attempt.simulation.ok:  # a robot: its tip racks
                from plateflow.export.tips import tip_rack_lines

                attempt.simulation.bill_of_materials.tip_racks = tip_rack_lines(
                    attempt.sequence, self.mounted)
        except Exception as exc:  # the simulator never raises for a bad sequence
            return self._internal(attempt, "simulate", exc, started)
        attempt.latency.simulate_s = time.perf_counter() - started
        # 4. validate
        started = time.perf_counter()
        subject = Subject(text=self.text, layout=self.layout, protocol=attempt.protocol,
                          sequence=attempt.sequence, simulation=attempt.simulation,
                          platform=self.mounted)  # checked on the plan the export lowers
        verdict = self.symbolic.validate(subject)
        stop = False
        if self.llm_validator is not None:
            self.say(n, "validate", f"symbolic: {'pass' if verdict.passed else 'fail'}; "
                     f"asking {self.record.validator}")
            try:
                verdict = Verdict.combine(verdict, self.llm_validator.validate(subject))
            except ProviderError as exc:
                verdict = Verdict.combine(verdict, Verdict(passed=False, validators=[
                    self.record.validator], findings=[Finding(
                        criterion="completeness", source=VALIDATOR_ERROR,
                        message=f"the validator could not be reached: {exc}")]))
                self.record.error = str(exc)
                stop = True
            attempt.calls += getattr(self.llm_validator, "last_calls", [])
        if self.user_values and attempt.protocol is not None:
            verdict = own_values(verdict, self.user_values, attempt.protocol)
        attempt.latency.validate_s = time.perf_counter() - started
        attempt.validator_usage = usage_of([c for c in attempt.calls
                                          if c.purpose.startswith("validate")])
        attempt.verdict = verdict
        attempt.findings += verdict.findings
        attempt.passed = verdict.passed and not stop
        if not attempt.passed:
            attempt.failed_stage = "validate"
        errors = len(verdict.errors)
        self.say(n, "validate", "pass" if attempt.passed else f"fail: {errors} error(s)"
                 + (f", first: {verdict.errors[0].line()}" if errors else ""))
        self._price(attempt)
        return stop

    def _internal(self, attempt: AttemptRecord, stage: Literal["compile", "simulate"],
                  exc: Exception, started: float) -> bool:
        message = f"internal error in the {stage} stage: {type(exc).__name__}: {exc}"
        attempt.failed_stage, attempt.error = stage, message
        if stage == "compile":
            attempt.latency.compile_s = time.perf_counter() - started
        else:
            attempt.latency.simulate_s = time.perf_counter() - started
        self.record.error = message + " (please report it)"
        self.say(attempt.number, stage, message)
        self._price(attempt)
        return True

    def _price(self, attempt: AttemptRecord) -> None:
        parts = [cost_of(self.config, self.record.parser, attempt.parser_usage),
                 cost_of(self.config, self.record.validator, attempt.validator_usage)]
        known = [p for p in parts if p is not None]
        attempt.cost_usd = sum(known) if known else None


def translate(
    text: str,
    layout: PlateLayout | None = None,
    platform: Platform | str = "bioforge",
    *,
    parser: str | ParserAgent | DirectMapper = "rules",
    validator: str | Validator | None = "rules",
    attempts: int = 3,
    store: Any = None,
    mapping: Mapping = "rules",
    tip_policy: str = "per-liquid",
    samples: str = "auto",
    config: AgentConfig | None = None,
    allow_self_validation: bool = False,
    protocol_name: str = "",
    progress: Callable[[Progress], None] | None = None,
    symbolic: SymbolicValidator | None = None,
    assay: str | None = None,
    user_values: list[UserValue] | None = None,
) -> RunRecord:
    """Translate ``text`` through the dual-agent loop and return the run record.

    ``parser`` and ``validator`` are spec strings (``rules``, ``openai:MODEL`` ...) or
    ready members (a :class:`ParserAgent`, a :class:`DirectMapper` for
    ``mapping="direct"``, a :class:`Validator`).  ``validator="rules"`` (or None) runs
    the symbolic validator alone; it runs in every case.  ``store`` is a
    :class:`plateflow.store.RunStore` (or None to keep nothing).  ``assay`` names the
    assay family whose checks apply (None: recognised from the text).  ``user_values``
    (:mod:`plateflow.loop.overrides`) are values the text leaves out, set on the parsed
    steps before compiling and kept in the record.  ``tip_policy`` and
    ``samples`` (``"auto"``, ``"robot"`` or ``"manual"``: who dispenses the layout's
    standards and samples) go to :func:`plateflow.compile.compile_protocol`.  Raises
    :class:`InputError` for bad arguments (attempts out of range, self-validation
    without ``allow_self_validation``); everything else is recorded in the result.
    """
    if not text.strip():
        raise InputError("the protocol text is empty")
    if not 1 <= attempts <= MAX_ATTEMPTS:
        raise InputError(f"--attempts must be between 1 and {MAX_ATTEMPTS} (got {attempts})")
    if mapping not in ("rules", "direct"):
        raise InputError(f"unknown mapping '{mapping}': use rules or direct")
    from plateflow.compile import SAMPLE_MODES

    if samples not in SAMPLE_MODES:
        raise InputError(f"unknown samples mode '{samples}': use {', '.join(SAMPLE_MODES)}")
    config = config or AgentConfig()
    robot = load_platform(platform) if isinstance(platform, str) else platform
    plate = layout or default_layout()

    member, parser_spec, llm_validator, validator_spec, note = build_members(
        parser, validator, mapping, robot, config, allow_self_validation)

    parser_name = getattr(member, "name", str(parser_spec))
    validator_name = str(validator_spec) if validator_spec is not None else \
        getattr(llm_validator, "name", "rules")
    providers: dict[str, dict[str, Any]] = {}
    info = getattr(member, "info", None)
    providers["parser"] = dict(info()) if callable(info) else {"provider": "rules"}
    if llm_validator is not None and callable(getattr(llm_validator, "info", None)):
        providers["validator"] = dict(llm_validator.info())  # type: ignore[attr-defined]
    else:
        providers["validator"] = {"provider": "rules", "model": "symbolic validator"}

    record = RunRecord(
        id=new_run_id(), protocol_name=protocol_name, protocol_text=text,
        protocol_sha256=sha256_text(text), layout=plate, platform=robot.id,
        parser=parser_name, validator=validator_name, mapping=mapping,
        tip_policy=tip_policy, samples=samples, attempts_max=attempts, providers=providers,
        call_params=config.public(), plateflow_version=plateflow_version(),
        notes=[note] if note else [],
    )
    if store is not None:
        store.save_run(record)
    loop = _Loop(text, plate, robot, member, llm_validator,
                 symbolic or SymbolicValidator(robot, assay=assay), mapping, tip_policy,
                 config, record,
                 store, progress, samples=samples, user_values=user_values)
    try:
        loop.run()
    except ModelServerError:
        if store is not None:  # a setup problem is no translation outcome: keep nothing
            store.delete_run(record.id)
            store = None
        raise
    finally:
        if record.finished_at is None:  # interrupted: keep what was done, marked as such
            record.finished_at = now_iso()
            record.outcome = record.outcome or FINAL_FAIL
            record.error = record.error or "interrupted before the loop finished"
            record.verification = Outcome.REFUSED
        if store is not None:
            store.save_run(record)
    return record
