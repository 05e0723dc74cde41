"""The symbolic validator: the model-free checks that always run.

1. Coverage (completeness, parameter accuracy): every quantity the offline parser
   reads in the text appears in the structured steps, and every quantity in the
   structured steps is stated in the text (:mod:`plateflow.validate.coverage`).
2. Order (execution order): :mod:`plateflow.validate.order`.
3. Physics: the simulator must accept the sequence; its rejection becomes a
   finding that names the command and says how to fix it.
4. Source accounting over the raw text (:mod:`plateflow.validate.accounting`).
5. Limits: volumes below the pipette's minimum, times beyond any plate protocol
   (:mod:`plateflow.validate.limits`).
6. Layout coverage from the simulator's well ledgers (:mod:`plateflow.validate.layout_cover`).
7. Assay logic of the recognised (or given) family (:mod:`plateflow.validate.assay`).

The checks and their ids are listed in ``docs/verification.md``.

Platform defaults the compiler assumed (``sequence.assumptions``) become notes, never
findings: they are technique, shown for review, not errors.

An LLM validator, when configured, adds its findings to these; it never replaces them.
"""

from __future__ import annotations

from collections.abc import Callable

from plateflow.errors import InputError
from plateflow.gcpause import gc_paused
from plateflow.model.commands import CommandSequence
from plateflow.model.platform import Platform
from plateflow.model.protocol import StructuredProtocol
from plateflow.simulate.result import SimulationResult
from plateflow.validate.accounting import check_accounting
from plateflow.validate.amounts_made import check_amounts_made
from plateflow.validate.assay import AssayChecks
from plateflow.validate.cell_free_wells import check_cell_free_wells
from plateflow.validate.command_index import CommandIndex, command_index
from plateflow.validate.coverage import check_command_coverage, check_coverage
from plateflow.validate.development_times import check_development_times
from plateflow.validate.findings import Finding, Location, Verdict
from plateflow.validate.layout_cover import check_layout
from plateflow.validate.limits import check_limits
from plateflow.validate.order import check_command_order, check_step_order
from plateflow.validate.outside_wells import check_outside_wells
from plateflow.validate.plate_format import check_plate_format
from plateflow.validate.plate_transfer import check_plate_transfers
from plateflow.validate.reaction_start import check_reaction_start
from plateflow.validate.reader_conditions import check_reader_temperature
from plateflow.validate.stated_capacity import check_stated_capacity
from plateflow.validate.subject import Subject
from plateflow.validate.time_limits import check_development_pauses, check_time_limits
from plateflow.validate.wells_dry import check_wells_dry


def simulation_findings(simulation: SimulationResult) -> list[Finding]:
    """The simulator's verdict as findings (none when it accepted the sequence)."""
    if simulation.ok or simulation.rejection is None:
        return []
    rejection = simulation.rejection
    return [Finding(
        criterion="physical",
        location=Location(command=rejection.index, step=rejection.step),
        message=f"the simulator rejects command #{rejection.index + 1} ({rejection.op}): "
                f"{rejection.reason}",
        fix="change the step that made this command so the robot can do it (see the reason)",
        source="simulator",
    )]


def assumption_notes(sequence: CommandSequence) -> list[str]:
    """The platform defaults the compiler used, as notes for the reviewer.

    A default is the robot's usual technique for a value the text leaves out, not a
    mistake: it is shown so a person can check it, and never fails the attempt.
    """
    return [f"assumption ({a.source}): {a.message}" for a in sequence.assumptions]


def _default_reference(text: str) -> StructuredProtocol:
    from plateflow.parse import parse_protocol

    return parse_protocol(text)


class SymbolicValidator:
    """Coverage against the offline parse, order rules and the simulator's verdict."""

    name = "symbolic"

    def __init__(self, platform: Platform,
                 reference: Callable[[str], StructuredProtocol] | None = None,
                 assay: str | None = None) -> None:
        """``assay`` names the assay family (``--assay``); None recognises it from the text."""
        self.platform = platform
        self.assay = assay
        if assay is not None:
            from plateflow.assays import family

            family(assay)  # an unknown name fails here, before any run
        self._reference = reference or _default_reference
        self._cache: dict[str, StructuredProtocol | None] = {}

    def prime(self, text: str, parsed: StructuredProtocol) -> None:
        """Take ``parsed`` as the offline parse of ``text`` (the loop's own rules parse).

        The reference is the offline parser's reading of the text; when the loop's parser
        is that same parser, parsing the text again would give the same protocol at the
        cost of a second parse.  Only the default reference is primed (a caller's own
        reference function is always asked), and the caller hands over a copy it will not
        change (user values are set on the loop's protocol, never on the reference).
        """
        if self._reference is _default_reference:
            self._cache.setdefault(text, parsed)

    def reference(self, text: str) -> StructuredProtocol | None:
        """The offline parse of ``text`` (None when the offline parser finds no protocol)."""
        if text not in self._cache:
            try:
                self._cache[text] = self._reference(text)
            except InputError:
                self._cache[text] = None
        return self._cache[text]

    def family(self, text: str):  # noqa: ANN201 - plateflow.assays.Family
        """The assay family: the one given, else the one recognised in ``text`` (a text in
        another language read with its English words too: the family tables are English,
        and a Polish indirect ELISA tied four ways on "ELISA" alone)."""
        from plateflow.assays import family, recognise
        from plateflow.parse.language import text_language, to_english

        if self.assay:
            return family(self.assay)
        lang = text_language(text)
        return recognise(text if lang == "en" else f"{text}\n{to_english(text, lang)}")[0]

    def validate(self, subject: Subject) -> Verdict:
        # The checks walk every command and well of the plan, allocating no cycles: the
        # cyclic collector's passes over the plan's objects were ~20 % of them at 1536
        # wells (issue 15); see plateflow.gcpause.
        with gc_paused():
            return self._validate(subject)

    def _validate(self, subject: Subject) -> Verdict:
        findings: list[Finding] = []
        notes: list[str] = []
        reference = self.reference(subject.text)
        if reference is None:
            notes.append("the offline parser reads no protocol in this text, so the coverage "
                         "check had no reference")
        protocol = subject.protocol
        # One pass over the commands answers where each step's commands are for every
        # check below (each walked the whole list for its own answer before).
        index = command_index(subject.sequence)
        if protocol is not None:
            if reference is not None:
                findings += check_coverage(subject.text, reference, protocol)
            findings += check_step_order(protocol)
            findings += _uncompiled_steps(protocol, index)
        elif reference is not None:
            findings += check_command_coverage(subject.text, reference, subject.sequence)
        # The plan's own platform where the subject names it (a robot's plan: its pipettes,
        # the plate's home), so the clock and the moves checked are the exported ones.
        platform = subject.platform or self.platform
        findings += check_command_order(subject.sequence, platform, protocol, index)
        findings += check_limits(protocol, subject.sequence, platform)
        findings += check_time_limits(protocol, subject.sequence, platform, index)
        findings += check_development_pauses(protocol, subject.sequence, index)
        findings += check_development_times(protocol, subject.sequence, platform)
        findings += check_reaction_start(protocol, subject.sequence, platform, index)
        findings += check_reader_temperature(subject.sequence, platform, index)
        findings += simulation_findings(subject.simulation)
        findings += check_amounts_made(protocol, subject.simulation)
        family = self.family(subject.text)
        notes.append(f"assay family: {family.name}"
                     + (" (given)" if self.assay else " (recognised from the text)"))
        if protocol is not None:
            accounted, unused = check_accounting(subject.text, protocol)
            findings += accounted
            notes += unused
            findings += AssayChecks(family, subject.text).run(protocol)
        findings += check_plate_format(subject.text, subject.layout)
        findings += check_stated_capacity(subject.text, subject.layout, platform,
                                          subject.simulation)
        findings += check_wells_dry(subject.text, subject.simulation)
        findings += check_cell_free_wells(subject.text, subject.layout, subject.simulation)
        findings += check_outside_wells(subject.layout, protocol, subject.simulation)
        findings += check_plate_transfers(protocol, subject.layout, subject.sequence, platform)
        findings += check_layout(subject.layout, protocol, subject.simulation,
                                 samples_added=family.samples_added,
                                 text_names_samples=_names_samples(subject.text))
        notes += assumption_notes(subject.sequence)
        return Verdict.from_findings(findings, self.name, notes)


def _uncompiled_steps(protocol: StructuredProtocol, index: CommandIndex) -> list[Finding]:
    """A step that produced no command would silently not happen."""
    used = index.steps()
    return [
        Finding(criterion="completeness", severity="warning", location=Location(step=i),
                message=f"step [{i + 1}] ({step.op}) produced no robot command",
                fix="check that the step is meant for the robot", source="compiler")
        for i, step in enumerate(protocol.instrument) if i not in used
    ]


def _names_samples(text: str) -> bool:
    """Whether the text speaks of standards, samples, calibrators or controls at all."""
    from plateflow.assays import mentions

    return any(mentions(text, w) for w in ("standard", "sample", "calibra", "control",
                                           "specimen", "serum", "plasma", "lysate"))
