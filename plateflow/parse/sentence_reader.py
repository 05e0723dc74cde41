"""Manual or instrument: what one sentence asks for, clause by clause.

A sentence is split into clauses where a new verb starts ("Add X to each well,
cover the plate, and shake ..."); each clause's verb (see :mod:`plateflow.parse.verbs`)
and its context decide whether it is plate work (an instrument step), preparation
(a manual step) or neither (a note, a description, a reagent list):

* liquid goes to the robot only when it goes into wells: a destination in tubes,
  vials or bottles, "per ml of", or a preparation section makes it manual;
* waiting, shaking, emptying and reading need something on the plate: before the
  first liquid reaches the plate they are tube work (manual);
* coating and blocking on the plate are instrument steps; "develop in X" and
  "incubate in X" add X and then wait;
* notes, warnings, conditional or optional remarks and alternatives are not steps.
"""

from __future__ import annotations

import re

from plateflow.model.protocol import (
    DispenseStep,
    IncubateStep,
    LidStep,
    ManualStep,
    ReadStep,
    RemoveStep,
    Span,
    StatedQuantity,
    TransferStep,
    WashStep,
)
from plateflow.model.quantities import resolve
from plateflow.parse.abbreviations import expand_abbreviation
from plateflow.parse.calculations import is_calculation
from plateflow.parse.clauses import (
    _colon_list,
    _fold_wash_details,
    _mask_parens,
    _share_wash_object,
    is_base_verb_start,
    split_clauses,
)
from plateflow.parse.context import Draft, ParseContext
from plateflow.parse.fragments import (
    FROM_SOURCE,
    OFF_PLATE_SOURCE,
    one_action,
    without_tool,
)
from plateflow.parse.incubation import shaking_of_the_sentence
from plateflow.parse.labware import is_labware, names_only_labware, strip_fronted_instrument
from plateflow.parse.light_verbs import plain_step
from plateflow.parse.mixing import mix_after_dispense
from plateflow.parse.quantities import (
    find_durations,
    find_repeats,
    find_temperatures,
    find_volumes,
    find_wavelengths,
    may_hold_quantity,
)
from plateflow.parse.reagents import (
    SAMPLE_WORDS,
    clean_phrase,
    is_generic,
    is_reagent_phrase,
    reagent_key,
    resolve_generic,
    sample_like_target,
)
from plateflow.parse.references import note_step_number, repeated_drafts
from plateflow.parse.roles import name_role
from plateflow.parse.sections import _SECTION_MATERIALS, section_kind
from plateflow.parse.segment import Sentence
from plateflow.parse.steps import (
    SHAKING,
    build_dispense,
    build_incubate,
    build_read,
    build_remove,
    build_shake,
    build_transfer,
    build_wash,
    extend_serial,
)
from plateflow.parse.tables import _column_roles, _row_sentence, key_value_sentences
from plateflow.parse.terse import terse_to_prose
from plateflow.parse.verbs import ACTIONS, MANUAL_VERBS, clause_verb
from plateflow.parse.wells import line_wells, well_reference
from plateflow.parse.word_order import (
    by_adding,
    for_each_well,
    incubated_liquid,
    robot_prompt,
    verb_then_destination,
    wait_before,
)

_IN_THE_PLATE = re.compile(
    r"^\s*(?:in|on|into)\s+(?:a|an|the|each|your)\s+[^,;.]{0,40}?\b(?:(?:micro)?plates?|wells?)"
    r"\s*,", re.I)
"""A sentence that opens by naming the plate as the place of its work."""
_IN_A_VESSEL = re.compile(
    r"^\s*(?:in|into)\s+(?:a|an|the|each|your|one)\s+[^,;.]{0,40}?\b(?:tubes?|falcons?|vials?|"
    r"flasks?|bottles?|beakers?|cylinders?|eppendorfs?|cuvettes?)\s*,", re.I)
"""A sentence that opens by naming a tube, flask or cuvette as the place of its work."""
PLATE_RE = re.compile(r"\b(?:wells?|plates?|microplates?|strips?|microtit(?:er|re)|titer\s+plate|"
                      r"microwells?|stripwells?|columns?\s+\d{1,2}|rows?\s+[A-P])\b", re.I)
_TUBE_RE = re.compile(r"(?:tubes?|vials?|bottles?|flasks?|beakers?|containers?|cylinders?|"
                      r"falcons?|eppendorfs?|cuvettes?|\bjars?|troughs?|reservoirs?|pellets?|\btrays?|"
                      r"\bbeads\b|\bcolumn\s+of\s+resin)\b", re.I)
_PLATE_INSTRUMENT = re.compile(
    r"\b(?:micro)?plate[\s-]+(?:shakers?|readers?|washers?|sealers?|rotators?|mixers?|"
    r"centrifuges?|incubators?|hotel)\b", re.I)
_TUBE_CUES = re.compile(r"vortex|by\s+inversion|invert(?:ing)?\s+(?:the\s+)?tubes?|centrifug|"
                        r"\d\s*[x×]\s*g\b|\bx\s?g\b|"
                        r"microfuge|pellet|\bspin\b", re.I)
_PER_WELL = re.compile(r"/\s*well\b|\bper\s+well\b|\beach\s+well\b|\ball\s+wells\b", re.I)
_NOT_WELL_VOLUME = re.compile(
    r"\bper\s+\d*\s*m[lL]\b|\b\d*\.?\d+\s+volumes?\s+of\b|"
    r"\bto\s+make\s+(?:up\b|\d|a\s+\d|an?\s+(?:final|total|working|stock|fresh)|the\s+(?:final|total|"
    r"working|stock)|enough|[\w-]+\s+(?:solution|buffer|stock|reagent|dilution))|"
    r"\bfinal\s+(?:volume|concentration)\b|\btotal\s+volume\b", re.I)
"""Volumes of preparation: "per ml", "to make 10 mL of buffer", "final volume" (not "to
make the enzyme detectable", which is the purpose of a plate step)."""
_CONDITIONAL = re.compile(
    r"^\s*(?:if\b|in\s+case\b|alternatively\b|optional(?:ly)?\b|\(optional\)|\[optional\]|"
    r"should\s+you\b|unless\b|when\s+using\b|for\s+(?:best|optimal)\b|otherwise\b|"
    r"it\s+is\s+(?:also\s+)?possible\b|you\s+(?:may|can|could)\b|one\s+(?:may|can)\b|"
    r"instead\b|or\b(?=\s)|for\s+(?:example|instance)\b|e\.\s?g\.|"
    r"for\s+(?:the\s+)?(?:analysis|measurement|determination|detection|quantification)\s+of\b|"
    r"it\s+(?:would|will|is|may|might)\s+be\s+(?:\w+\s+)?(?:better|best|good|advisable|"
    r"preferable|helpful|useful|wise)\b|it\s+is\s+(?:\w+\s+)?(?:important|recommended|"
    r"advisable|essential|critical)\b|we\s+(?:recommend|suggest|advise)\b)",
    re.I,
)
_WASH_DETAIL = re.compile(
    r"^\s*(?:after\s+(?:each|every|the\s+(?:final|last)|final|last)\s+(?:wash|rinse)|"
    r"between\s+(?:washes|each\s+wash|rinses|each\s+rinse)|during\s+(?:the\s+)?wash|"
    r"at\s+the\s+end\s+of\s+(?:the\s+|each\s+)?wash|"
    r"(?:allow|let|leave)\s+(?:the\s+)?(?:wash(?:ing)?|rinse|rinsing)\s*(?:buffer|solution|liquid)?"
    r"\w*\s+(?:to\s+)?(?:sit|soak|stand|remain)|soak\s+(?:the\s+)?(?:wells|plate|strips))",
    re.I,
)
_LEADING_SUB = re.compile(
    r"^\s*(?P<prefix>(?:after|once|when|to|for|before|while|during|following|upon|prior\s+to|"
    r"immediately\s+after|at\s+the\s+end\s+of|in\s+order\s+to|within|next|then|finally|"
    r"subsequently)\b[^,]{0,100}),\s*",
    re.I,
)
_LABEL = re.compile(r"^\s*(?P<label>[A-Za-z][\w/+ -]{0,30}?)\s*:\s+(?=\S)")
_RESERVOIR = re.compile(
    r"(?:(?i:\breservoir\s*(?:#|no\.?|position|pos\.?)?\s*)|(?<![\w-])R(?=\d))(\d{1,2})\b")
_LIQUID_WORDS = re.compile(
    r"residual|liquid|solution|buffer|contents|fluid|supernatant|antibod|antigen|reagent|"
    r"samples?|standards?|substrate|medium|media|wash|coating|blocking|serum|sera|conjugate|"
    r"mixture|\bwells?\b|\bplate\b",
    re.I,
)
_NOT_LIQUID = re.compile(
    r"\b(?:strips?|pouch|holder|frame|plates?\s+from|plates?\s+out\s+of|from\s+(?:the\s+)?"
    r"(?:refrigerator|fridge|freezer|incubator|kit|box|bag|foil|shaker|reader|package)|tips?|"
    r"bubbles?|stripwells?|extra\s+wells|unused)\b",
    re.I,
)
_LID_WORDS = re.compile(
    r"\b(?:seal(?:er|s|ing)?|lid|cover|film|foil|tape|adhesive|plate\s+sealer)\b",
                        re.I)
_INCUBATE_PLACE = re.compile(
    r"^\s*(?:an?\s+|the\s+)?(?:\d+\s*[°º']?\s*C?\s*)?(?:humidified\s+|humid\s+|moist\s+|dark\s+)?"
    r"(?:incubator|dark|fridge|refrigerator|oven|water\s*bath|chamber|shaker|room|cold\s+room|"
    r"box|foil|\d+\s*[°º]|rt\b|a\s+humidified)",
    re.I,
)
_REAGENT_HEAD = re.compile(
    r"antibod|conjugate|serum|sera|solution|buffer|substrate|sample|standard|reagent|avidin|"
    r"\bhrp\b|antigen|antiserum|milk|\bbsa\b|blocking|detection|primary|secondary|\btmb\b|pnpp|"
    r"abts|peptide|protein|lysate|supernatant|medium|\bx\b|nfdm|casein|\big[gmae]\b|immunoglobulin|"
    r"biotin|streptavidin|avidin|substrate|dye|stain",
    re.I,
)
_READ_CUES = re.compile(r"absorb|abosorb|\bOD\b|optical\s+density|fluoresc|lumin|\bnm\b|"
                        r"reader|signal|\bRLU\b|light\s+units|(?<![A-Za-z])A\d{3}\b", re.I)
_DISPENSE_KINDS = {"dispense", "coat", "block", "develop", "stop"}


_RESERVOIR_ITEM = re.compile(
    r"(?<![\w-])R(\d{1,2})\s+(?!-|–|to\b)([A-Za-z][^,;()]{1,60}?)(?=\s*(?:\(|,|;|\.|$))")
_FOR_EVERY = re.compile(r"^\s*for\s+(?:every|each|all(?:\s+the)?)\s+(?P<who>[^:]{1,80}?)\s*wells?"
                        r"\s*[:,]\s*", re.I)
_WASH_LABEL = re.compile(
    r"^\s*(?:\(\d+\)\s*)?wash(?:ing|es)?\s*(?:\(\s*\d+\s*/\s*\d+\s*\)|\d+|#\d+)?\s*:", re.I)
_NEGATION = re.compile(r"^\s*(?:do\s+not|don't|dont|never|avoid|no\s+need)\b", re.I)
_MODAL = re.compile(r"\b(?:can|may|should|must|will|would|could|might|is|are|was|were|be|been|"
                    r"stable|storage|store|stored|expire\w*|valid|shelf|days|weeks|months|"
                    r"before|prior|ago|earlier|usually|typically|recommended)\b", re.I)
_STOP_REAGENT = re.compile(
    r"\b(?:H2SO4|HCl|H3PO4|NaOH|sulfuric|sulphuric|hydrochloric|phosphoric)\b", re.I)
_PICKUP = re.compile(
    r"\bfrom\s+(?:the\s+|that\s+|its\s+|each\s+|a\s+)?(?:\w+'s\s+)?(?:own\s+)?"
    r"(?:[\w-]+\s+){0,2}?(?:reservoir|trough|R\d{1,2}\b|position|source)", re.I)
_SUBORDINATE = re.compile(
    r"^\s*(?:for|to|if|when|once|as|since|because|although|though|while|during|with|without|"
    r"unless|in\s+order|depending|where|which|that|whereas|so|but|or)\b", re.I)
_DESCRIPTIVE = re.compile(
    r"^\s*(?:this|that|here|there|it)\s+(?:is|was|are|were)\s+(?:the|a|an|where|what|how|why)\b|"
    r"^\s*(?:usually|typically|normally|generally|in\s+general),?\s+(?:we|i|one|people)\s",
    re.I)
"""A description of a step or of a habit ("Usually we add 50 µL + 50 µL"), not an instruction."""
_INTO_RESERVOIR = re.compile(
    r"\b(?:into|in|to)\s+(?:a|the|an)?\s*(?:new\s+|clean\s+|fresh\s+|sterile\s+)?(?:reagent\s+)?"
    r"(?:reservoir|trough|boat|tray)\w*", re.I)
_DEVICE_OBJECT = re.compile(
    r"^\s*(?:up\s+)?(?:the\s+|a\s+|an\s+|your\s+)?(?:multi-?channel\s+|electronic\s+|repeating\s+)?"
    r"(?:pipett\w*|tips?\b|tip\s*racks?|reservoirs?|trays?\b|troughs?|syringes?|tubes?|bottles?|"
    r"funnels?|(?:micro)?plates?\s*(?:$|[.,;]|into\b|in\b|on\b|onto\b|to\b))", re.I)
_PERSONAL_PROSE = re.compile(r"\b(?:we|i|you|they)\s+(?:[a-z]+\s+)?[a-z]{3,}", re.I)
_RESERVOIR_NAME = re.compile(r"\b\d+\s*[- ]?\s*wells?\s+(?=(?:reagent\s+)?(?:reservoir|trough))",
                             re.I)
_LIQUID_DESTINATION = re.compile(
    r"^\s*(?:the\s+|a\s+|an\s+|some\s+)?(?:[\w()-]+\s+){0,3}?(?:buffer|solution|diluent|medium|"
    r"media|reagent|water|pbs|mixture|mix|substrate|stock)\b", re.I)
_INTO_VOLUME_OF = re.compile(
    r"^\s*(?P<v>\d+(?:\.\d+)?\s*(?:µl|μl|ul|uL|µL|μL|microlit(?:er|re)s?))\s+(?:of\s+)?"
    r"(?P<liquid>[^,;.()]+?)\s*(?=$|[,;.])", re.I)
"""A destination that is a stated volume of a liquid already in the well."""
_INSTRUMENT_TIME = re.compile(
    r"\bto\s+(?:read|run|measure|scan|start(?:\s+up)?|warm\s+up|boot|load|finish|complete|"
    r"process|analy[sz]e|initiali[sz]e)\b", re.I)
""""it takes less than a minute to read": how long the instrument works, not a wait."""
_RECIPE_TABLE = re.compile(r"\b(?:table\s+below|following\s+table|as\s+follows)\b", re.I)
_FRONTED_DESTINATION = re.compile(
    r"^\s*(?:to|into)\s+(?P<dest>(?:each|all|every|the)\b[^.;:]{0,80}?\bwells?)\s*,?\s+"
    r"(?P<verb>add|dispense|pipette|pipet|load)\s+(?P<rest>[^;]+)$", re.I)
"""A destination written before the verb."""
_CHANGE_MEDIUM = re.compile(
    r"^\s*(?:change|replace|refresh|exchange)\s+(?:the\s+)?(?P<m>(?:culture\s+)?medi(?:a|um))"
    r"(?P<where>\s+(?:in|of|from|on)\s+(?:the\s+)?[^,;]{0,30}?\bcells)?\s*,?\s*"
    r"(?:by\s+)?adding\s+", re.I)
"""A medium change written as one verb: the old medium goes out, the stated volume goes in."""
_LIQUID_INTO_PLATE = re.compile(
    r"^\s*(?:the\s+|all\s+|your\s+)?(?:[\w-]+\s+){0,3}?(?:samples?|standards?|controls?|"
    r"antibod(?:y|ies)|conjugates?|substrates?|reagents?|solutions?|buffers?|calibrators?)\s+"
    r"(?:in|into|onto)\s+(?:the\s+|each\s+|an?\s+)?(?:[\w-]+\s+){0,3}?(?:micro)?plates?\b",
    re.I)
"""Placing a liquid (not the plate) into a plate: a dispense."""
_MEDIUM_FROM_CELLS = re.compile(
    r"\b(?:(?:culture\s+|growth\s+|old\s+|spent\s+)?medi(?:a|um)|supernatants?)\s+from\s+"
    r"(?:the\s+|all\s+)?(?:plated\s+|adherent\s+|seeded\s+|treated\s+)?cells\b", re.I)
"""Emptying the cells' medium: plate work where the cells sit in the assay wells."""
_MIX_RATIO = re.compile(r"\b\d+\s*:\s*\d+\s*(?:v/v|w/v|vol)\b|\b(?:v/v|w/v)\b|\bratio\b", re.I)
_LIQUIDS_TOGETHER = re.compile(
    r"^\s*(?:the\s+)?(?:diluted\s+)?(?:samples?|standards?|antibod\w+|sera|serum|reagents?|"
    r"solutions?|cells|lysates?|supernatants?)\b[\w\s,-]{0,40}?\bwith\b", re.I)
_VOLUME_HINT = re.compile(
    r"(?P<name>\w[\w .µμ-]{2,60}?)\s*\(\s*(?P<v>\d+(?:\.\d+)?)\s*(?:µ|μ|u)[lL]\s*(?:per|/|a|an)\s*"
    r"(?:sample|well|test|reaction|assay)\s*\)", re.I)
"""'11 mL luciferase reagent (100 µL per sample)': the per-well volume of a reagent."""
_VOLUME_HINT_TAIL = re.compile(
    r"\(\s*\d+(?:\.\d+)?\s*(?:µ|μ|u)[lL]\s*(?:per|/|a|an)\s*(?:sample|well|test|reaction|assay)\s*\)",
    re.I)
"""The bracket of a _VOLUME_HINT alone: found first, so that the name is only looked for in
the few characters before it (the lazy name tried from every letter is quadratic-like)."""


def _volume_hints(text: str):
    """The _VOLUME_HINT matches of ``text``, each searched in a bounded window."""
    done = 0
    for tail in _VOLUME_HINT_TAIL.finditer(text):
        hint = _VOLUME_HINT.search(text, max(done, tail.start() - 80), tail.end())
        if hint is not None:
            done = hint.end()
            yield hint
_REPEAT_FOR = re.compile(
    r"^\s*(?:(?:the|these|this|those)\s+)?(?:above\s+|previous\s+|same\s+)?"
    r"(?:steps?|procedure|process)?\s*(?:\d+|and|&|,|-|\s)*?\s*(?:for|with)\s+"
    r"(?P<what>(?!each\b|every\b|all\b|the\s+(?:other|remaining)\s+(?:wells|plates))[^,;]+)",
    re.I)
_ORDER_NOTE = re.compile(
    r"(?P<wait>\b(?:incubate|wait|leave|let\b[^.]{0,30}?(?:stand|develop)|allow\b[^.]{0,30}?"
    r"(?:stand|develop|incubate))[^.;]*?)\s+before\s+(?:adding|the\s+addition\s+of|you\s+add|"
    r"addition\s+of|pipetting|dispensing)\s+(?:the\s+)?(?P<what>[^.,;()]+)", re.I)
_DOWN_THE_PLATE = re.compile(
    r"\b(?:down|across|along)\s+(?:the\s+)?(?:plate|rows?|columns?)\b", re.I)
_MEASURED = re.compile(
    r"\b(?:absorbance|optical\s+density|OD|fluorescence|luminescence)\b[^.;]{0,40}?\b(?:was\s+|were\s+)?"
    r"(?:measured|read|recorded|determined|monitored)\b[^.;]*?\d{3}\s*nm|"
    r"\bby\s+(?:measuring|reading)\s+(?:the\s+)?(?:absorbance|optical\s+density|OD|fluorescence|"
    r"luminescence)\b[^.;]*?\d{3}\s*nm", re.I)
_OVERVIEW_INTRO = re.compile(
    r"\b(?:involves?|consists?\s+of|includes?|comprises?)\b[^.]*\b(?:following\s+)?steps\s*:?\s*$",
    re.I)
_WELLS_OBJECT = re.compile(
    r"^\s*(?:up\s+)?(?:(?:every|each|all|the)\s+(?:used\s+)?wells?\b|"
    r"(?:the\s+)?(?:rows?|columns?|lines?)\s+[\dA-P])", re.I)
_READER_PROGRAM = re.compile(r"\bincubat\w*\b[^.;]*?(?=\s*,?\s*and\s+(?:measures|reads)|$)", re.I)
_USE_TO = re.compile(r"^.{0,80}?\bto\s+(?P<rest>[a-z].*)$", re.I | re.S)
_PLATE_INTO_READER = re.compile(
    r"^\s*(?:the\s+|your\s+|a\s+)?(?:micro)?plates?\b.{0,40}?\b(?:plate\s+)?(?:reader|"
    r"luminometer|spectrophotometer|fluorometer|fluorimeter|photometer|luminex|bio-?plex|"
    r"magpix|flexmap|bead\s+(?:array\s+)?analy[sz]er)\b", re.I)
_PRIOR_WORK = re.compile(
    r"\b(?:the\s+(?:day|night|week)\s+before|the\s+previous\s+(?:day|night)|previously|"
    r"beforehand|yesterday|earlier|in\s+advance|already)\b", re.I)


def _is_title(text: str, sentence: Sentence) -> bool:
    """A list item's first sentence that only names the step: "Wash the plate.", "Block."

    Numbered web protocols often start an item with such a title and give the
    quantities in the next sentence of the same item ("300 µl PBS/well, wash 3 times").
    """
    if not sentence.first_in_block or sentence.kind not in {"list", "para"}:
        return False
    words = re.findall(r"[A-Za-z]+", text)
    if not words or len(words) > 5 or not re.search(r"[.:]\s*$", text):
        return False
    return not (find_volumes(text) or find_durations(text) or find_temperatures(text)
                or find_repeats(text) or find_wavelengths(text))


def destination(obj: str) -> str:
    """The part of an object phrase that says where the liquid goes."""
    masked = _mask_parens(obj)
    match = re.search(r"\b(?:to|into|onto|in(?=\s+(?:each|all|every|the|a|an|duplicate|"
                      r"triplicate|wells?|plates?|tubes?|vials?)\b))\s+(?P<d>.+)$", masked, re.I)
    dest = obj[match.start("d"):] if match else ""
    if _PER_WELL.search(obj):
        dest += " per well"
    return dest


_DIGIT = re.compile(r"\d")
_INERT_CHARS = 16


def _inert(text: str) -> bool:
    """A fragment with no letter ("1", "--"), or a short one with no number, verb, time,
    temperature, plate word or colon ("x", "ab"): it says nothing the reader uses, so it
    costs nothing (a flood of them otherwise costs the full reading of a sentence each)."""
    if not any(c.isalpha() for c in text):
        return True  # "1", "12.5", "--": no unit, no word, nothing to read
    return (len(text) <= _INERT_CHARS and ":" not in text and not _DIGIT.search(text)
            and clause_verb(text) is None and not may_hold_quantity(text)
            and not PLATE_RE.search(text))


_CONCENTRATION = re.compile(
    r"(?<![\d.,])\d[\d.,]*\s*(?:[-–]\s*\d[\d.,]*\s*)?(?:[munpfµμ]?g|[munpµμ]?M|U|IU|EU)\s*/\s*"
    r"[munpµμ]?[lL]\b")
"""A concentration ("10 µg/mL"); entered only at the start of a number (a run of digits is
scanned once, not once per digit)."""
_DILUTION = re.compile(r"\b1\s*:\s*[\d,]+\b|\b\d+(?:\.\d+)?[- ]fold\b|\b1/\d{2,}\b")


def _quantities(text: str) -> list[StatedQuantity]:
    found: list[StatedQuantity] = []
    for hit in find_volumes(text):
        found.append(StatedQuantity(kind="volume", text=hit.text, value=hit.value, unit="µL"))
    for hit in find_durations(text):
        found.append(StatedQuantity(kind="duration", text=hit.text, value=hit.value, unit="s"))
    for hit in find_temperatures(text):
        found.append(StatedQuantity(kind="temperature", text=hit.text, value=hit.value,
                                    unit="°C"))
    for match in _CONCENTRATION.finditer(text):
        found.append(StatedQuantity(kind="concentration", text=match.group(0)))
    for match in _DILUTION.finditer(text):
        found.append(StatedQuantity(kind="dilution", text=match.group(0)))
    return found


def _manual_section(text: str, verb: str) -> str:
    low = text.lower()
    if "reservoir" in low or "trough" in low:
        return "reservoir loading"
    if re.search(r"\bstrips?\b|\bpouch\b|plate\s+holder|plate\s+layout|plate\s+map|"
                 r"\bassign\b|\bframe\b|\bdesiccant\b", low):
        return "plate setup"
    if SAMPLE_WORDS.search(low) or re.search(r"serial|curve|calibra", low):
        return "standard and sample preparation"
    if verb in {"dilute", "prepare", "reconstitute", "make", "thaw", "bring", "equilibrate",
                "warm", "dissolve", "combine", "mix", "vortex", "label", "aliquot", "add",
                "pipette", "take", "remove", "transfer", "incubate", "centrifuge", "spin",
                "store", "keep", "allow", "let", "use", "prewarm", "pre-warm", "cool"}:
        return "reagent preparation"
    return "other"


class SentenceReader:
    """Reads sentences one by one into ``ctx`` (drafts, manual steps, warnings)."""

    def __init__(self, ctx: ParseContext, vocab_clean) -> None:
        self.ctx = ctx
        self.clean = vocab_clean
        self.released_heading: str | None = None

    # --- entry point --------------------------------------------------------------------

    def read(self, sentence: Sentence) -> None:
        """Interpret one sentence (or table row, or key-value block) of the source."""
        ctx = self.ctx
        section = section_kind(sentence.heading)
        self.sentence = sentence
        note_step_number(ctx, sentence.mark, sentence.block)
        self.span = Span(line=sentence.line, start=sentence.start, end=sentence.end,
                         text=sentence.raw)
        if sentence.kind == "table":
            text = self._table_row(sentence, section)
            if not text:
                return
        else:
            ctx.table_dispense = False
            ctx.table_columns = None
            section = self._released(sentence, section)
            if self._overview(sentence):
                return
            if sentence.note and section != "none":
                self._order_note(self.clean(sentence.raw), sentence)
                name_role(ctx, self.clean(sentence.raw))
            if sentence.note or section == "none":
                return
            if sentence.kind == "kv":
                for text in key_value_sentences(sentence.cells):
                    self._process(self.clean(text), section)
                return
            text = self.clean(sentence.raw)
        if sentence.kind == "table":
            for piece in re.split(r"(?<=\.)\s+(?=[A-Z])", text):
                self._process(piece, section)
            return
        self._process(text, section)

    def _overview(self, sentence: Sentence) -> bool:
        """Bullets after "The assay involves the following steps:" that only name the steps.

        Such an overview ("Coating of antigen ...", "Washing off unbound antibodies")
        precedes the real procedure; its items carry no quantities.
        """
        text = self.clean(sentence.raw)
        if sentence.kind == "para" and _OVERVIEW_INTRO.search(text):
            self.overview_after = sentence.block
            return False
        after = getattr(self, "overview_after", None)
        if after is None and sentence.kind == "list" and _OVERVIEW_INTRO.search(
                sentence.heading or ""):
            after = self.overview_after = sentence.block  # the intro is the list's heading
        if after is None:
            return False
        if sentence.kind != "list" or re.fullmatch(r"\d.*", sentence.mark or "") or (
                find_volumes(text) or find_durations(text) or find_temperatures(text)
                or find_repeats(text)):
            self.overview_after = None
            return False
        return True

    def _released(self, sentence: Sentence, section: str) -> str:
        """A materials list ends where a numbered procedure starts without its own heading.

        "Solutions needed" followed (after a blank line) by "1. Dilute ... 2. Add 100 µL
        ..." is a procedure: from the item numbered 1 whose text is an instruction, the
        sentences under that heading are read as steps again.
        """
        if section != "none":
            return section
        if self.released_heading is not None and sentence.heading == self.released_heading:
            return "normal"
        if (sentence.kind == "list" and re.fullmatch(r"(?:step\s*)?1[.):]?", sentence.mark, re.I)
                and _SECTION_MATERIALS.search(sentence.heading or "")
                and is_base_verb_start(self.clean(sentence.raw))):
            self.released_heading = sentence.heading
            return "normal"
        return section

    def _order_note(self, text: str, sentence: Sentence) -> None:
        """A note that orders a wait before an addition ("incubate 15 min before adding stop")."""
        match = _ORDER_NOTE.search(text)
        if match and find_durations(match.group("wait")):
            self.ctx.order_notes.append((build_incubate(match.group("wait")),
                                         clean_phrase(match.group("what")), self.span))

    def _conditional_reference(self, text: str, sentence: Sentence) -> bool:
        """ "If your reader allows it, use 570 nm as reference": keep the reference wavelength.

        The main line of the protocol stays as written; the optional correction is
        added to the read with a warning, so a reader without a second filter can drop it.
        """
        waves = find_wavelengths(text)
        references = [float(resolve(w.value) or 0) for w in waves if w.role == "reference"]
        if not references and waves and re.search(r"\b(?:reference|correction|dual|"
                                                  r"background|subtract)", text, re.I):
            references = [float(resolve(w.value) or 0) for w in waves]
        if not references:
            return False
        self.ctx.pending_references.append((references, sentence.line))
        return True

    def _process(self, text: str, section: str) -> None:
        ctx = self.ctx
        sentence = self.sentence
        text = plain_step(one_action(strip_fronted_instrument(terse_to_prose(text))))
        text = by_adding(verb_then_destination(for_each_well(robot_prompt(text))))
        if not text or _inert(text) or name_role(self.ctx, text):
            return
        if is_calculation(text):
            self._add_manual(text)  # a worked calculation: listed for the reader, no step
            return
        previous, self.previous_text = getattr(self, "previous_text", ""), text
        if len(text) >= 20 and len(previous) > len(text) and \
                previous.lower().endswith(text.lower()):  # an instruction stated twice is two
            return  # a step title repeated as its body ("Pour X, fill and add" / "Fill and add")
        for hint in _volume_hints(text):
            # "prepare 12 mL detection mix (100 µL per well)": the name follows the quantity
            name = clean_phrase(re.sub(r"^\s*(?:[A-Za-z]+\s+){1,3}(?=\d)", "", hint.group("name")))
            if name and is_reagent_phrase(name):
                ctx.volume_hints.setdefault(reagent_key(name), (float(hint.group("v")),
                                                                sentence.line))
        reservoir_line = re.match(r"^\s*reservoir\s+(\d{1,2})\s*[:=–-]\s*(.+?)\s*$", text, re.I)
        if reservoir_line:
            name = re.sub(r"\s*\((?:wash|reagent)\)\s*$", "", reservoir_line.group(2))
            ctx.explicit_reservoirs[int(reservoir_line.group(1))] = name.strip(" .")
            return
        if re.search(r"\breservoir", text, re.I):
            for match in _RESERVOIR_ITEM.finditer(text):
                ctx.explicit_reservoirs.setdefault(int(match.group(1)), match.group(2).strip())
        if _WASH_DETAIL.match(text):
            return  # "After the last wash, invert and blot": part of the wash
        if _DESCRIPTIVE.match(text):
            return  # "This is the step where the dye is added": a description of a step
        if _CONDITIONAL.match(text) or _NEGATION.match(text):
            if not _NEGATION.match(text) and self._conditional_reference(text, sentence):
                return
            if PLATE_RE.search(text) and find_volumes(text) and not _NEGATION.match(text):
                ctx.warn(f"line {sentence.line}: conditional or optional remark not executed: "
                         f"'{_short(text)}'")
            return
        listed = _colon_list(text)
        if listed:
            # "Load 10 µL per well: water in the blank wells, standards in the standard wells"
            for piece in listed:
                self._process(piece, section)
            return
        self.manual_here = False
        self.manual_parts: list[str] = []
        self.plate_dispense_here = False
        # a pick-up ("Aspirate 100 µL of X from the reservoir.") serves the next dispense of
        # the same list item, even when that dispense is the next sentence
        block_pickup = getattr(self, "block_pickup", None)
        self.pickup = block_pickup[1] if block_pickup and block_pickup[0] == sentence.block \
            else None
        self.group = ""
        group = _FOR_EVERY.match(text)
        if group:
            self.group = group.group("who")
            text = text[group.end():]
        fronted = _FRONTED_DESTINATION.match(text)
        if fronted:
            # "To each cell well, control well and standard well add 50 µL X": the verb first
            text = f"{fronted.group('verb')} {fronted.group('rest').rstrip(' .')} to " \
                   f"{fronted.group('dest').strip()}."
        changed = _CHANGE_MEDIUM.match(text)
        if changed:
            # "Change media in the plated cells, adding 100 µL media": empty, then refill
            where = re.sub(r"^\s*\w+", " from", changed.group("where") or "")
            text = f"Remove the {changed.group('m')}{where}, then add {text[changed.end():]}"
        if _IN_THE_PLATE.match(_mask_parens(text)):
            # "In a clear 96-well plate, add 10 µL ...": what follows happens in the wells
            ctx.plate_mentioned = True
            ctx.tube_context = False
        elif _IN_A_VESSEL.match(_mask_parens(text)):
            self._add_manual(text)  # "In a 15 mL falcon tube, add 245 µL oil ...": bench work
            ctx.tube_context = True
            self.recipe_rows = bool(_RECIPE_TABLE.search(text))
            return
        produced = False
        clauses = [text] if _WASH_LABEL.match(text) else _fold_wash_details(
            _share_wash_object(split_clauses(text)))
        self.clauses = clauses
        self.text = text
        self.title = _is_title(text, sentence)
        for clause in clauses:
            produced |= self._clause(clause, section)
        if self.manual_here:
            # a sentence that mixes plate work and preparation lists only the preparation
            self._add_manual("; ".join(self.manual_parts) if produced else text)
        # "prepare the mix according to the table below": the verbless rows that follow are
        # its recipe, not plate work
        self.recipe_rows = bool(self.manual_here and not produced and _RECIPE_TABLE.search(
            text)) or (getattr(self, "recipe_rows", False) and clause_verb(text) is None)
        if not any(isinstance(d.step, ReadStep) for d in ctx.drafts_at(sentence.start)) \
                and ctx.plate_phase:
            measured = _MEASURED.search(text)
            if measured and find_wavelengths(measured.group(0)):
                step, named = build_read(measured.group(0))  # "... absorbance measured at 540 nm"
                self._emit(step, measured.group(0), mode_named=named)
                produced = True
        mix_after_dispense(ctx, text, sentence.start)
        if produced:
            shaking_of_the_sentence(ctx, text, sentence.start)
        if not produced:
            self._late_volume(text, sentence)
        if not produced and not self.manual_here:
            self._verbless(text)
        if PLATE_RE.search(_mask_parens(text)) and not self.manual_here:
            ctx.tube_context = False
            ctx.plate_mentioned = True
        elif self.manual_here and ctx.tube_context:
            ctx.plate_mentioned = False

    # --- clauses ------------------------------------------------------------------------

    def _clause(self, clause: str, section: str) -> bool:
        """Interpret one clause; True when it produced an instrument step."""
        ctx = self.ctx
        if _WASH_DETAIL.match(clause):
            return False
        prefix = ""
        sub = _LEADING_SUB.match(clause)
        if sub and is_base_verb_start(clause[sub.end():]):
            prefix, clause = sub.group("prefix"), clause[sub.end():]
        label = _LABEL.match(clause)
        if label and is_base_verb_start(clause[label.end():]) and not _WASH_LABEL.match(clause):
            name = clean_phrase(label.group("label"))
            if name and not clause_verb(label.group("label")) and not re.match(
                    r"(?:step|part|day|stage|phase)\b", name, re.I):
                ctx.subject = name
            clause = clause[label.end():]
        hit = clause_verb(clause)
        if hit is None:
            return self._implicit(clause, section)
        verb = hit.lemma
        obj = clause[hit.end:]
        reagent_text = hit.subject if hit.form == "passive" else obj
        if hit.form == "passive":
            # "Next the conjugate is added": the sequence word is no part of the liquid's name
            reagent_text = re.sub(r"^\s*(?:next|then|afterwards|finally|subsequently|now|"
                                  r"after\s+that)\s*,?\s+", "", reagent_text, flags=re.I)
        if hit.form == "passive" and _PRIOR_WORK.search(clause):
            # "The cells were seeded ... the day before": work done before this protocol
            self._manual_clause(verb, obj, clause)
            return False
        first_list = getattr(self, "first_list_block", None)
        if hit.form == "passive" and re.match(r"(?:is|are)\b", clause[len(hit.subject):].strip()
                                                   or "", re.I) \
                and self.sentence.kind == "para" and first_list is not None \
                and self.sentence.block < first_list:
            # "Enzyme conjugated antibody is added to wells and ...": the principle paragraph
            # above a numbered procedure describes the assay; the list below is the protocol
            return False
        full = f"{prefix} {clause}".strip()
        pronoun = re.match(r"^\s*it\b", obj, re.I) and (
            self.plate_dispense_here or PLATE_RE.search(self.text))
        if verb in {"store", "set", "keep", "leave", "hold", "stand"} and ctx.plate_phase and (
                pronoun or re.match(
                    r"^\s*(?:the\s+(?:micro)?plates?|(?:micro)?plates?|the\s+wells)\b", obj, re.I)
        ) and not re.search(r"\bice\b", obj, re.I) and (
                find_durations(obj) or find_temperatures(obj)):
            self._emit(build_incubate(full), full)
            return True
        if verb == "use":
            purpose = _USE_TO.match(obj)
            if purpose and is_base_verb_start(purpose.group("rest")):
                # "Use a multichannel pipette to add 100 µL ...": the purpose is the step
                return self._clause(purpose.group("rest"), section)
            if any(v.per == "well" for v in find_volumes(obj)) and not _TUBE_RE.search(obj):
                # colloquial "I use pNPP, 100 µl a well": a dispense of what is used
                return self._do_dispense("add", full, obj, obj, section)
            if find_wavelengths(obj) and re.search(r"wavelength|filter", obj, re.I) and not \
                    re.search(r"reference|background|correction|blank", obj, re.I):
                return self._do_read("read", full, obj, obj, section)  # "use a 480 nm filter"
        if verb in {"set", "adjust"} and find_wavelengths(obj) and re.search(
                r"reader|wavelength|filter", obj, re.I):
            return self._do_read("read", full, obj, obj, section)  # "set the reader to 450 nm"
        if verb in {"run", "load", "insert", "put", "place"} and _PLATE_INTO_READER.match(obj):
            return self._do_read("read", full, obj, obj, section)  # "run the plate on a reader"
        if verb in {"dilute", "serially"} and ctx.plate_phase and _DOWN_THE_PLATE.search(obj):
            # "Dilute samples down rows", "Serially dilute down the plate": in-plate series
            last = next((d.step.reagent for d in reversed(ctx.drafts)
                         if isinstance(d.step, DispenseStep)), "")
            name = clean_phrase(_DOWN_THE_PLATE.split(obj)[0])
            step = build_transfer(full, name if name and is_reagent_phrase(name) else last)
            self._emit(step, full)
            return True
        if verb == "resuspend" and ctx.plate_phase and SHAKING.search(obj) and not re.search(
                r"tubes?|vials?|flasks?|falcons?|eppendorfs?|bottles?", obj, re.I) and \
                find_durations(obj) and not ctx.tube_context:
            # "resuspend the beads on a plate shaker for 5 min": the plate is shaken
            self._emit(build_shake(full), full)
            return True
        if verb in {"cool", "warm", "equilibrate"} and ctx.plate_phase and re.match(
                r"^\s*(?:the\s+)?(?:micro)?plates?\b", obj, re.I):
            # "Cool plate to RT": the plate waits until it reaches that temperature
            return self._do_incubate("incubate", full, obj, reagent_text, section)
        if verb in {"culture", "grow"} and ctx.plate_phase and re.search(r"\bfor\b", obj, re.I) \
                and not _TUBE_RE.search(obj):
            # "Culture cells for the desired exposure period": the plate waits in the incubator
            return self._do_incubate("incubate", full, obj, reagent_text, section)
        if verb == "take" and hit.form == "subject" and re.match(r"\s*it\b", clause, re.I):
            return self._do_take(verb, full, obj, reagent_text, section)  # "it takes 15-45 min"
        if verb == "continue" and ctx.drafts and isinstance(ctx.drafts[-1].step, TransferStep):
            return self._continue_serial(ctx.drafts[-1], full)  # "continue this 5 times"
        if verb in MANUAL_VERBS or verb not in ACTIONS:
            self._manual_clause(verb, obj, full)
            return False
        action = ACTIONS[verb]
        if section == "manual_tag" or (section == "manual"
                                       and not PLATE_RE.search(_mask_parens(full))):
            self._manual_clause(verb, obj, full)
            return False
        handler = getattr(self, f"_do_{action}", None)
        if handler is None:
            self._manual_clause(verb, obj, full)
            return False
        return bool(handler(verb, full, obj, reagent_text, section))

    def _manual_clause(self, verb: str, obj: str, clause: str) -> None:
        ctx = self.ctx
        if not self.manual_here:
            self.manual_verb = verb
        self.manual_here = True
        if clause not in self.manual_parts:
            self.manual_parts.append(clause)
        if _TUBE_RE.search(_mask_parens(clause)) or _TUBE_CUES.search(clause):
            ctx.tube_context = True
        if verb in {"dilute", "prepare", "reconstitute", "make", "thaw", "mix", "dissolve",
                    "combine", "warm", "equilibrate", "bring"}:
            phrase = clean_phrase(re.sub(r"^\s*(?:up\s+)?", "", obj))
            phrase = re.sub(r"\b(?:well|thoroughly|gently|it|them|for\s+use)\b", "", phrase,
                            flags=re.I).strip(" ,")
            if phrase and is_reagent_phrase(phrase) and not is_generic(phrase) and not re.match(
                    r"^(?:\d|the\s+plate|plates?$|wells?$|all\b|reagents?$|kit\b|plus\b|and\b|or\b|"
                    r"with\b|of\b|for\b|to\b|per\b|extra\b)", phrase, re.I) and \
                    "%" not in phrase[:3]:
                ctx.subject = phrase

    def _add_manual(self, text: str) -> None:
        key = f"{self.sentence.start}"
        if key in self.ctx.manual_keys:
            return
        self.ctx.manual_keys.add(key)
        self.ctx.manual.append(ManualStep(
            text=text, section=_manual_section(text, getattr(self, "manual_verb", "")),
            quantities=_quantities(text), span=self.span))

    def _emit(self, step, clause: str, **flags) -> Draft:
        step.span = self.span
        if isinstance(step, DispenseStep | RemoveStep | WashStep):
            self._aim(step, clause)
        elif isinstance(step, TransferStep) and step.targets:
            self.ctx.last_wells = list(step.targets)
            self.ctx.named_wells.update(step.targets)
        flags.setdefault("title", getattr(self, "title", False))
        draft = Draft(step=step, span=self.span, clause=clause,
                      plate_cue=bool(PLATE_RE.search(_mask_parens(clause))),
                      block=self.sentence.block, **flags)
        self.ctx.add_draft(draft)
        self.ctx.tube_context = False
        return draft

    def _aim(self, step, clause: str) -> None:
        """Explicit wells of a step: named ("wells B2-G11", "row B", "columns 1-2") or
        referred to ("the same wells": the last step's; "the remaining wells": the plate's
        wells no step named yet)."""
        ctx = self.ctx
        wells = step.target if isinstance(step.target, list) else []
        if not wells:
            where = _mask_parens(clause)
            if isinstance(step, DispenseStep):
                where = destination(where) or where
            wells = line_wells(where, ctx.grid)
            reference = well_reference(where) if not wells else None
            if reference == "same":
                wells = list(ctx.last_wells)
            elif reference == "remaining" and ctx.named_wells:
                wells = [w for w in ctx.grid.wells() if w not in ctx.named_wells]
        wells = [w for w in wells if ctx.grid.holds(w)]
        if wells:
            step.target = wells
            ctx.last_wells = wells
            ctx.named_wells.update(wells)

    def _on_plate(self, clause: str) -> bool:
        """Waiting/mixing/emptying/reading only make sense once liquid is on the plate."""
        ctx = self.ctx
        # "shake on the plate shaker": an instrument's name says nothing of where the liquid is
        masked = _PLATE_INSTRUMENT.sub(" ", _mask_parens(clause))
        if _TUBE_RE.search(masked) and not PLATE_RE.search(masked):
            return False
        if ctx.tube_context and not PLATE_RE.search(masked):
            return False
        return ctx.plate_phase

    # --- liquid in --------------------------------------------------------------------------

    def _is_plate_dispense(self, kind: str, clause: str, dest: str) -> bool:
        ctx = self.ctx
        masked = _mask_parens(clause)
        # "a NEST 12 Well Reservoir" is a reservoir, whatever its name says about wells
        dest_masked = _RESERVOIR_NAME.sub(" reservoir", _mask_parens(dest))
        plate = bool(PLATE_RE.search(dest_masked) or _PER_WELL.search(clause))
        tube = bool(_TUBE_RE.search(dest_masked) or _TUBE_CUES.search(masked)
                    or _NOT_WELL_VOLUME.search(masked))
        if not dest.strip():
            # "Add 400 µL of X and 200 µL of Y to each sample tube": the destination is shared
            shared = _RESERVOIR_NAME.sub(" reservoir", destination(_mask_parens(self.text)))
            tube = tube or bool(_TUBE_RE.search(shared) and not PLATE_RE.search(shared))
        small_volume = any((resolve(v.value) or 0) <= 300 for v in find_volumes(dest))
        if not plate and ((_LIQUID_DESTINATION.match(dest_masked) and not small_volume)
                          or _MIX_RATIO.search(masked)):
            return False  # "add the substrate to the buffer 1:100": making a reagent
        if kind in {"coat", "block"} and not tube:
            return True
        if tube and not plate:
            return False
        if plate:
            return True
        if not ctx.plate_phase:
            return bool(PLATE_RE.search(masked)) or (ctx.plate_mentioned and not ctx.tube_context)
        if ctx.tube_context:
            return False
        volume = [v for v in find_volumes(masked) if v.per != "other"]
        return not volume or (resolve(volume[0].value) or 0) <= 1000

    def _do_dispense(self, verb: str, clause: str, obj: str, reagent_text: str,
                     section: str, kind: str = "dispense") -> bool:
        ctx = self.ctx
        if verb in {"pipette", "pipet"} and re.match(r"^\s*(?:up\s+and\s+down|it|them)\b", obj,
                                                      re.I):
            return False  # "pipette up and down" mixes, it moves no new liquid
        if verb in {"load", "fill", "top"} and _DEVICE_OBJECT.match(obj):
            self._manual_clause(verb, obj, clause)  # "Fill the pipetter", "Load your plate"
            return False
        dest = destination(obj if reagent_text is obj else f"{obj}")
        if not self._is_plate_dispense(kind, clause, dest):
            self._manual_clause(verb, obj, clause)
            return False
        source = reagent_text
        with_match = re.search(r"\b(?:with|using)\s+(.+)$", obj, re.I)
        if kind in {"coat", "block", "stop"}:
            adding = re.search(r"\bby\s+adding\s+(.+)$", obj, re.I)
            if adding:
                source = adding.group(1)
            elif with_match:
                source = with_match.group(1)
            elif kind != "coat" and not find_volumes(obj):
                source = ""
        elif with_match and _WELLS_OBJECT.match(obj):
            source = with_match.group(1)  # "top up every well with 200 µL", "fill rows 4-11 with X"
        if kind in {"develop", "incubate_in"}:
            inside = re.search(r"\b(?:in|with)\s+(.+)$", obj, re.I)
            source = inside.group(1) if inside else ""
        if kind == "dispense" and re.match(r"^\s*(?:it|them|this)\b", source, re.I):
            source = ""
        reagent = without_tool(clean_phrase(source))
        if kind == "coat" and reagent and names_only_labware(reagent):
            reagent = ""  # "Coat the plates overnight": the plate is coated, its liquid unnamed
        if reagent and is_labware(reagent) and not find_volumes(clause):
            self._manual_clause(verb, obj, clause)  # "Load a 384-well plate": the deck, no liquid
            return False
        pickup = self.pickup if not find_volumes(clause) else None
        if pickup and (not reagent or is_generic(reagent)):
            clause = f"{pickup}, {clause}"
            picked = _PICKUP.search(pickup)
            liquid = clean_phrase(re.sub(r"^\s*\S+\s+", "", pickup[:picked.start()])) \
                if picked else ""
            if liquid and is_reagent_phrase(liquid):
                reagent = liquid
        if pickup:
            self.pickup = None
            self.block_pickup = None
        reservoir = _RESERVOIR.search(clause)
        if reservoir and (not reagent or re.fullmatch(r"(?:reservoir\s*|R)\d+", reagent, re.I)):
            reagent = ctx.explicit_reservoirs.get(int(reservoir.group(1)), "")
        if re.fullmatch(r"(?:(?:all|each|every|the)\s+)?(?:used\s+|respective\s+|remaining\s+|"
                        r"appropriate\s+|corresponding\s+|designated\s+|matching\s+)?(?:well\s+)?"
                        r"(?:wells?|lines?|rows?|columns?)|(?:the\s+)?plate", reagent, re.I):
            reagent = ""  # "fill the respective well lines": the wells, not a liquid
        if reagent and not is_reagent_phrase(reagent):
            reagent = ""  # a clause leftover ("well.", "before.") names no liquid
        if not reagent and self.group:
            reagent = self.group
        reagent = resolve_generic(reagent, ctx.subject)
        if not reagent:
            if kind == "block":
                reagent = "blocking buffer"
            elif kind == "stop":
                reagent = "stop solution"
            elif kind == "coat":
                reagent = "coating solution"
        if re.search(r"\bto\s+stop\b|\bstop\s+the\s+reaction\b", clause, re.I):
            kind = "stop" if kind == "dispense" else kind
        if kind == "dispense" and _STOP_REAGENT.search(reagent) and "stop" not in reagent.lower():
            kind = "stop"  # an acid or base added after the substrate stops the reaction
        if kind == "stop" and "stop" not in reagent.lower():
            reagent = f"{reagent} (stop solution)"
        already = _INTO_VOLUME_OF.match(dest) if kind == "dispense" else None
        if already and is_reagent_phrase(clean_phrase(already.group("liquid"))):
            # "add 10 µL sample into 190 µL of reagent" in the wells: the reagent goes in first
            first = clean_phrase(already.group("liquid"))
            self._emit(build_dispense(already.group(0), first, "each well", ctx.subject),
                       already.group(0))
            clause = clause.replace(already.group(0), "the wells")
        step = build_dispense(clause, reagent, dest or obj, ctx.subject)
        if kind == "block" and not source.strip():
            step.warnings.append("the blocking liquid is not named; loading 'blocking buffer'")
        if reservoir and not step.from_layout:
            step.reservoir = int(reservoir.group(1))
        if re.search(r"\(from the layout\)", clause, re.I) and not step.from_layout:
            step.from_layout = True
            step.target = "sample_like"
        self._emit(step, clause, restated=not find_volumes(clause))
        ctx.plate_phase = True
        self.plate_dispense_here = True
        timed = bool(find_durations(clause) or find_temperatures(clause))
        wants_wait = kind in {"develop", "incubate_in"} or (
            kind in {"coat", "block"} and timed) or (
            kind == "dispense" and bool(find_durations(_mask_parens(clause))))
        if wants_wait:
            self._emit(build_incubate(clause), clause)
        return True

    def _do_coat(self, verb, clause, obj, reagent_text, section) -> bool:
        return self._do_dispense(verb, clause, obj, reagent_text, section, kind="coat")

    def _do_block(self, verb, clause, obj, reagent_text, section) -> bool:
        if self.plate_dispense_here and not find_volumes(obj) and not re.search(
                r"\b(?:with|using|by\s+adding)\b", obj, re.I):
            # "Add 200 µL Reagent Diluent and block 1 h at 37 °C": the block is the wait
            self._emit(build_incubate(clause), clause)
            return True
        return self._do_dispense(verb, clause, obj, reagent_text, section, kind="block")

    def _do_stop(self, verb, clause, obj, reagent_text, section) -> bool:
        if not self.ctx.plate_phase:
            self._manual_clause(verb, obj, clause)
            return False
        return self._do_dispense(verb, clause, obj, reagent_text, section, kind="stop")

    def _do_develop(self, verb, clause, obj, reagent_text, section) -> bool:
        if not self.ctx.plate_phase and not PLATE_RE.search(clause):
            self._manual_clause(verb, obj, clause)
            return False
        if re.match(r"^\s*(?:in|with)\s+", obj, re.I) and _REAGENT_HEAD.search(obj) or \
                find_volumes(obj):
            return self._do_dispense(verb, clause, obj, reagent_text, section, kind="develop")
        self._emit(build_incubate(clause), clause)
        return True

    def _do_place(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if re.search(r"\blid\b|\bseal", low):
            return self._do_cover(verb, clause, obj, reagent_text, section)
        if re.search(r"\b(?:plate\s+)?washer\b|\bwash(?:ing)?\s+station\b", low) and \
                self.ctx.plate_phase:
            return self._do_wash("wash", clause, obj, reagent_text, section)  # automated wash
        if "reader" in low or "spectrophotometer" in low or "luminometer" in low:
            return self._do_read("read", clause, obj, reagent_text, section)
        if re.search(r"\bin(?:to)?\s+(?:the\s+)?(?:each\s+|all\s+)?wells?\b", low) or (
                find_volumes(clause) and PLATE_RE.search(low)):
            if re.search(r"following\s*:?\s*$", low):
                self.ctx.table_dispense = True
                self.ctx.plate_phase = True
                return True
            return self._do_dispense(verb, clause, obj, reagent_text, section)
        if _LIQUID_INTO_PLATE.match(_mask_parens(obj)):
            # "Place the diluted samples in the reaction plate": a liquid goes into the wells
            return self._do_dispense(verb, clause, obj, reagent_text, section)
        put_in = re.match(r"^\s*in\s+(?P<liquid>[^,;]+?)\s*[.,;]?\s*$", obj, re.I)
        if verb == "put" and put_in and self.ctx.plate_phase and is_reagent_phrase(
                clean_phrase(put_in.group("liquid"))):
            # "Put in secondary antibody": the wells are the place already in use
            return self._do_dispense(verb, clause, obj, put_in.group("liquid"), section)
        if re.search(r"following\s*:?\s*$", low) and PLATE_RE.search(low):
            self.ctx.table_dispense = True
            self.ctx.plate_phase = True
            return True
        if "shaker" in low or "rotator" in low or "rocker" in low:
            if any(c != clause and (hit := clause_verb(c)) is not None
                   and ACTIONS.get(hit.lemma) in {"shake", "mix", "agitate", "incubate"}
                   for c in getattr(self, "clauses", [])):
                return False  # "Place the plate on a shaker and shake for 1 hr": one step
            return self._do_shake("shake", clause, obj, reagent_text, section)
        if re.search(r"incubator|oven|water\s*bath", low) or (
                find_durations(clause) and find_temperatures(clause) and (
                    PLATE_RE.search(low) or (self.ctx.plate_phase and not _TUBE_RE.search(low)
                                             and not self.ctx.tube_context))):
            # "cover, and place at 4 °C overnight" after a plate step: the plate waits there
            return self._do_incubate("incubate", clause, obj, reagent_text, section)
        self._manual_clause(verb, obj, clause)
        return False

    def _do_transfer(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if re.match(r"^\s*(?:the\s+)?(?:micro)?plates?\s+(?:to|onto|into|in)\b", obj, re.I):
            return self._do_place("place", clause, obj, reagent_text, section)
        in_plate = re.search(
            r"\bfrom\s+(?:the\s+)?(?:each\s+)?(?:wells?|columns?|rows?|[A-P]\d{1,2})\b|"
            r"\bfrom\s+(?:the|this|that|each)\s+(?:assay\s+|first\s+|original\s+)?"
            r"(?:micro)?(?:plate|wells?)\b|"
            r"\b(?:next|adjacent|following)\s+(?:wells?|columns?|rows?)\b|serial", low) or \
            re.search(r"\b(?:in|of)\s+(?:each|every|all(?:\s+the)?|the)\s+wells?\b", reagent_text,
                      re.I)
        # ("the supernatant in each well is transferred to the final plate": well to well)
        source = FROM_SOURCE.search(clause)
        if source and OFF_PLATE_SOURCE.search(source.group(1)):
            # "Transfer 50 µL of X from column 1 of the reservoir to A1": a dispense
            return self._do_dispense(verb, clause, obj, reagent_text, section)
        before = self.text[:self.text.find(clause)] if clause in self.text else ""
        named_wells = bool(line_wells(destination(obj))) and bool(line_wells(before))
        if (in_plate or named_wells) and self.ctx.plate_phase:
            reagent = clean_phrase(reagent_text)
            if not reagent or re.fullmatch(r"(?:the\s+)?(?:contents?|mixture|it|them)", reagent,
                                           re.I) or line_wells(reagent):
                # what the source wells hold: the subject, else the liquid last added
                last = next((d.step.reagent for d in reversed(self.ctx.drafts)
                             if isinstance(d.step, DispenseStep)), "")
                reagent = self.ctx.subject or last
            self._emit(build_transfer(clause, reagent, before), clause)
            return True
        return self._do_dispense(verb, clause, obj, reagent_text, section)

    # --- liquid out -------------------------------------------------------------------------

    def _do_remove(self, verb, clause, obj, reagent_text, section) -> bool:
        masked = _mask_parens(obj)
        if verb in {"aspirate", "remove", "withdraw", "asp"} and _PICKUP.search(masked) and \
                not re.search(r"\bwaste\b", masked, re.I):
            self.pickup = clause  # a pick-up for the dispense that follows, not an emptying
            self.block_pickup = (self.sentence.block, clause)
            return False
        if verb in {"remove", "take"} and _LID_WORDS.search(masked) and not re.search(
                r"residual|liquid|solution|contents|fluid|supernatant", masked, re.I):
            return self._do_uncover(verb, clause, obj, reagent_text, section)
        if _NOT_LIQUID.search(masked) and not re.search(
                r"residual|liquid|solution|buffer|contents|fluid|supernatant|antibod|antigen",
                masked, re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if verb == "invert" and not re.search(r"to\s+(?:remove|discard|empty|drain)|onto|"
                                              r"\bon\s+(?:\w+\s+)?(?:paper|towels?|tissue)|"
                                              r"over|sink|waste|\band\s+tap", clause, re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if verb in {"discard", "remove"} and re.match(r"^\s*(?:it|them)\b", obj, re.I):
            return False  # the liquid just drawn, not the wells
        if verb == "discard" and re.search(r"\btips?\b|\btubes?\b|\bunused\b|\bremaining\s+"
                                           r"(?:reagent|solution)", masked, re.I):
            self._manual_clause(verb, obj, clause)
            return False
        early = verb in {"flick", "decant", "dump"} and not _TUBE_RE.search(masked) and \
            not self.ctx.tube_context
        # "Remove media from the plated cells" with a plate named: the cells grow in the wells
        cells = bool(_MEDIUM_FROM_CELLS.search(masked)) and not _TUBE_RE.search(masked) and (
            bool(re.search(r"\bplated\b", masked, re.I)) or self.ctx.plate_mentioned)
        if not self._on_plate(clause) and not early and not cells:
            self._manual_clause(verb, obj, clause)
            return False
        if cells:
            self.ctx.plate_phase = True
        if verb in {"remove", "withdraw"} and _TUBE_RE.search(masked):
            self._manual_clause(verb, obj, clause)
            return False
        self._emit(build_remove(clause), clause)
        return True

    def _do_pour(self, verb, clause, obj, reagent_text, section) -> bool:
        into_reservoir = _INTO_RESERVOIR.search(obj)
        if re.search(r"\b(?:off|out)\b|contents|liquid|solution", obj, re.I) and not \
                into_reservoir:
            return self._do_remove(verb, clause, obj, reagent_text, section)
        self._manual_clause(verb, obj, clause)
        if into_reservoir:
            # "Pour the working solution into a reservoir": the liquid the next step draws
            phrase = clean_phrase(obj[:into_reservoir.start()])
            if phrase and is_reagent_phrase(phrase) and not is_generic(phrase):
                self.ctx.subject = phrase
        return False

    def _do_tap(self, verb, clause, obj, reagent_text, section) -> bool:
        if re.search(r"\bout\b|\bdry\b|\bon(?:to)?\b|against|upside|invert|towel|paper|tissue|"
                     r"blot|remove|residual", obj, re.I):
            return self._do_remove(verb, clause, obj, reagent_text, section)
        return self._do_shake("tap", clause, obj, reagent_text, section)

    # --- wash ---------------------------------------------------------------------------------

    def _do_wash(self, verb, clause, obj, reagent_text, section) -> bool:
        masked = _mask_parens(obj)
        off_plate = re.search(r"\b(?:pellets?|beads|tubes?|columns?|resin|blot|gel|tissue|embryos?|"
                              r"filters?|slides?|coverslips?)\b", masked, re.I)
        cells_off_plate = re.search(r"\bcells\b", masked, re.I) and (
            self.ctx.tube_context or _TUBE_RE.search(masked) or not (
                self.ctx.plate_phase or self.ctx.plate_mentioned))
        if (off_plate or cells_off_plate) and not PLATE_RE.search(obj):
            # "wash the pellet", "wash cells in the tube"; cells already in the wells are washed
            # on the plate ("Wash the cells 3x with 200 ul PBS" in a plate protocol)
            self._manual_clause(verb, obj, clause)
            return False
        step, info = build_wash(clause)
        detail = bool(re.match(r"^\s*wash\w*\s+(?:\w+\s+)?by\s+(?:filling|adding|dispensing)",
                               clause, re.I)) and not find_repeats(clause)
        self._emit(step, clause, inherit=info.get("inherit", False), more=info.get("more", 0),
                   unrolled=info.get("unrolled"), named=info.get("named", True), detail=detail)
        self.ctx.plate_phase = True
        return True

    def _do_repeat(self, verb, clause, obj, reagent_text, section) -> bool:
        ctx = self.ctx
        again = repeated_drafts(ctx, clause, self.sentence.block)
        if again:
            for draft in again:  # "Repeat steps 4-6": those plate steps once more, in order
                step = draft.step.model_copy(deep=True)
                step.warnings = [*step.warnings, f"repeats line {draft.span.line}"]
                self._emit(step, clause)
            return True
        last = next((d for d in reversed(ctx.drafts)
                     if not isinstance(d.step, RemoveStep | LidStep)), None)
        if last is not None and isinstance(last.step, TransferStep):
            return self._continue_serial(last, clause)
        washish = last is not None and (isinstance(last.step, WashStep) or (
            isinstance(last.step, DispenseStep) and "wash" in last.step.reagent.lower()))
        if not washish and re.search(r"\b(?:wash\w*|rins\w*|aspiration)\b", clause, re.I):
            step, info = build_wash(clause)
            self._emit(step, clause, inherit=True, named=info["named"])
            ctx.plate_phase = True
            return True
        other = _REPEAT_FOR.search(obj)
        if not washish and last is not None and isinstance(last.step, DispenseStep) and other \
                and not last.step.from_layout:
            # "Repeat steps 7 and 8 for dilution tube #8-#1": the same dispense, another liquid
            liquid = clean_phrase(other.group("what"))
            if _TUBE_RE.search(liquid) and not PLATE_RE.search(liquid):
                self._add_manual(clause)  # "Repeat this process for tubes 3 through 6"
                return True
            if liquid and is_reagent_phrase(liquid):
                step = last.step.model_copy(deep=True)
                step.reagent, step.target, step.warnings = liquid, "all", [
                    f"repeats the dispense of line {last.span.line} for {liquid}; give its "
                    "target wells"]
                self._emit(step, clause)
                ctx.subject = liquid
                return True
        if not washish:
            if ctx.drafts:
                ctx.warn(f"line {self.sentence.line}: repeat instruction not applied "
                         f"(it follows no wash): '{_short(clause)}'")
            return False
        hits = find_repeats(clause)
        by_role = {h.role: int(resolve(h.value) or 1) for h in hits}
        if "total" in by_role:
            last.more = 0
            last.unrolled = None
            last.total = by_role["total"]
        else:
            extra = by_role.get("more") or by_role.get("plain") or 1
            if "more" not in by_role and "plain" in by_role:
                last.step.warnings.append(
                    f"'repeat {extra} times' read as {extra} more washes")
            last.extra_repeats += extra
        return False

    # --- wait, mix ----------------------------------------------------------------------------

    def _do_incubate(self, verb, clause, obj, reagent_text, section) -> bool:
        liquid = incubated_liquid(obj) if verb == "incubate" else None
        if liquid:  # "Incubate 100 µL of antigen in each well overnight": added, then a wait
            return self._do_dispense("add", clause, obj, liquid, section)
        inside = re.match(r"^\s*(?:the\s+(?:micro)?plates?\s+|wells\s+)?(?:in|with)\s+(.+)$",
                          obj, re.I)
        if inside and verb == "incubate" and not _INCUBATE_PLACE.match(inside.group(1)) and (
                _REAGENT_HEAD.search(inside.group(1)) or find_volumes(inside.group(1))) and not \
                SHAKING.match(inside.group(1)) and not re.match(
                    r"(?:gentle|constant|continuous|moderate|vigorous)\b", inside.group(1), re.I):
            return self._do_dispense(verb, clause, obj, reagent_text, section,
                                     kind="incubate_in")
        if verb == "incubate" and _LIQUIDS_TOGETHER.match(obj):
            # "Incubate the samples and standards with the conjugate": a pre-mix in tubes
            self._manual_clause(verb, obj, clause)
            return False
        if verb in {"leave", "stand", "wait", "keep"} and not (
                find_durations(clause) or find_temperatures(clause)):
            return False
        if verb == "keep" and not PLATE_RE.search(clause) and not (
                re.match(r"^\s*it\b", obj, re.I) and self.plate_dispense_here):
            self._manual_clause(verb, obj, clause)
            return False
        if not self._on_plate(clause):
            self._manual_clause(verb, obj, clause)
            return False
        order = _ORDER_NOTE.search(self.text)
        if order and self._dispensed(order.group("what")):
            # "incubate 15 min BEFORE adding the stop solution" written after that addition:
            # the wait goes where the text orders it (see apply_order_notes)
            self.ctx.order_notes.append((build_incubate(clause), clean_phrase(order.group("what")),
                                         self.span))
            return True
        self._emit(build_incubate(clause), clause)
        return True

    def _dispensed(self, what: str) -> bool:
        """True when a liquid named ``what`` was already added to the plate."""
        key = reagent_key(clean_phrase(what))
        return bool(key) and any(
            isinstance(d.step, DispenseStep) and (key in reagent_key(d.step.reagent)
                                                 or reagent_key(d.step.reagent) in key)
            for d in self.ctx.drafts)

    def _do_keep(self, verb, clause, obj, reagent_text, section) -> bool:
        return self._do_incubate(verb, clause, obj, reagent_text, section)

    def _do_allow(self, verb, clause, obj, reagent_text, section) -> bool:
        if re.search(r"\b(?:reagents?|components?|kit|buffers?|solutions?|samples?|standards?|"
                     r"everything|all)\b[^.]{0,40}\bto\s+(?:reach|come|warm|equilibrate|thaw|"
                     r"stand\s+at\s+room)", obj, re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if re.search(r"\b(?:to\s+)?(?:develop|stand|incubate|react|sit|proceed|settle)\b", obj,
                     re.I) or re.match(r"^\s*(?:the\s+)?(?:micro)?plates?\s+(?:to\s+)?(?:cool|warm|"
                                       r"equilibrate|come|return)", obj, re.I):
            return self._do_incubate("incubate", clause, obj, reagent_text, section)
        self._manual_clause(verb, obj, clause)
        return False

    def _do_agitate(self, verb, clause, obj, reagent_text, section) -> bool:
        return self._do_shake(verb, clause, obj, reagent_text, section)

    def _continue_serial(self, draft: Draft, clause: str) -> bool:
        """ "Repeat/continue this procedure 5 times" after an in-plate transfer."""
        hits = find_repeats(clause)
        times = int(resolve(hits[0].value) or 0) if hits else 0
        goal = re.search(
            r"\b(?:to|through|until)\s+(?P<line>(?:the\s+)?(?:columns?|rows?|wells?)\b.*)", clause,
            re.I)
        through = line_wells(goal.group("line")) if goal else []
        step = draft.step
        if not times and through and step.targets:
            # "continue to column 11": as many steps as it takes to reach that line
            last, goal = step.targets[-1], through[-1]
            first = step.sources[0]
            rows, columns = ord(last[0]) - ord(first[0]), int(last[1:]) - int(first[1:])
            span = (int(goal[1:]) - int(last[1:])) if columns else (ord(goal[0]) - ord(last[0]))
            times = max(0, span // (columns or rows or 1))
        if times and extend_serial(step, times):
            step.warnings = [w for w in step.warnings if not w.startswith("the source and target")]
            return False
        step.warnings.append(f"the serial dilution goes on ('{_short(clause)}'); list the "
                             "source and target wells of every step")
        return False

    def _do_mix(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if re.search(r"pipett\w*\s+up\s+and\s+down|\bby\s+(?:repeated\s+|repeat\s+|gentle\s+)?"
                     r"(?:pipett\w*|aspiration|aspirating|drawing)", low):
            return False  # mixing by pipetting belongs to the dispense or transfer
        if _TUBE_CUES.search(low) or _TUBE_RE.search(_mask_parens(low)) or "pipetting" in low \
                or re.search(r"\b\d+\s*:\s*\d+\b|\bratio\b", low):
            self._manual_clause(verb, obj, clause)  # "mix at a 1:1 ratio with the conjugate"
            return False
        last = self.ctx.drafts[-1] if self.ctx.drafts else None
        if last is not None and isinstance(last.step, DispenseStep) and \
                last.span.line >= self.sentence.line - 3 and not re.search(r"\b(?:tubes?|vials?)\b",
                                                                            self.text, re.I):
            self.plate_dispense_here = True
        plate = re.search(r"plate|well|shaker|platform|orbital|rotator|rocker|incubator|frame|"
                          r"tapping|\bside\b", low)
        if not plate and not self.plate_dispense_here:
            self._manual_clause(verb, obj, clause)
            return False
        return self._do_shake(verb, clause, obj, reagent_text, section)

    def _do_shake(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if re.search(r"to\s+remove|shake\s+out|\bout\b", low):
            return self._do_remove("remove", clause, obj, reagent_text, section)
        if re.search(r"well\s+before\s+use|bottles?|tubes?|vials?|before\s+(?:use|opening)", low):
            self._manual_clause(verb, obj, clause)
            return False
        if not self._on_plate(clause):
            self._manual_clause(verb, obj, clause)
            return False
        if re.search(r"incubator|\bincubate", low) or find_temperatures(clause):
            self._emit(build_incubate(clause, shaken=True), clause)
            return True
        step = build_shake(clause)
        self._emit(step, clause)
        return True

    # --- read, lid ---------------------------------------------------------------------------

    def _do_read(self, verb, clause, obj, reagent_text, section) -> bool:
        low = clause.lower()
        if re.search(r"\b(?:instructions?|manual|certificate|protocol|datasheet|insert|label|"
                     r"section|sds|msds)\b", low):
            return False
        if verb != "read" and not _READ_CUES.search(clause):
            self._manual_clause(verb, obj, clause)
            return False
        if verb in {"record", "quantify", "monitor"} and not re.search(
                r"absorb|\bOD\b|optical\s+density|fluoresc|lumines|signal|\bnm\b|reading", clause,
                re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if not self.ctx.plate_phase:
            self._manual_clause(verb, obj, clause)
            return False
        extra = [c for c in getattr(self, "clauses", []) if c != clause and re.search(
            r"\b(?:subtract|correct|reference|correction)\w*\b", c, re.I) and find_wavelengths(c)]
        text = clause + "".join(f"; reference {w.text} nm" for c in extra
                                for w in find_wavelengths(c))
        program = _READER_PROGRAM.search(clause)
        if program and find_temperatures(program.group(0)):
            # "read in a reader with a program that incubates with shaking at 28C and measures
            # A600 every 30 min": the plate waits in the reader, then is read
            self._emit(build_incubate(program.group(0), shaken=bool(SHAKING.search(
                program.group(0)))), clause)
        wait = wait_before(self.text)
        if wait and not any(isinstance(d.step, IncubateStep)
                            for d in self.ctx.drafts_at(self.sentence.start)):
            incubation = build_incubate(wait)
            last = self.ctx.drafts[-1].step if self.ctx.drafts else None
            if not (isinstance(last, IncubateStep) and last.duration_s == incubation.duration_s):
                self._emit(incubation, clause)  # "read after 5 min": wait, then read
        step, named = build_read(text)
        self._emit(step, clause, mode_named=named)
        return True

    def _do_record(self, verb, clause, obj, reagent_text, section) -> bool:
        return self._do_read(verb, clause, obj, reagent_text, section)

    def _do_take(self, verb, clause, obj, reagent_text, section) -> bool:
        """"Take the lid off" (lid), "it takes 15 to 45 minutes" (a wait), else manual."""
        if _LID_WORDS.search(obj):
            return self._do_uncover(verb, clause, obj, reagent_text, section)
        if find_durations(clause) and not find_volumes(clause) and self.ctx.plate_phase and \
                not _INSTRUMENT_TIME.search(clause):
            self._emit(build_incubate(clause), clause)
            return True
        self._manual_clause(verb, obj, clause)
        return False

    def _do_cover(self, verb, clause, obj, reagent_text, section) -> bool:
        if not self.ctx.plate_phase or _TUBE_RE.search(_mask_parens(obj)) or re.search(
                r"\bunused\b|\bstrips?\b|\bpouch\b", obj, re.I):
            self._manual_clause(verb, obj, clause)
            return False
        if find_durations(clause) or find_temperatures(clause):
            step = build_incubate(clause)
            step.covered = True
            self._emit(step, clause)
            return True
        self._emit(LidStep(action="on"), clause)
        return True

    def _do_uncover(self, verb, clause, obj, reagent_text, section) -> bool:
        if not self.ctx.plate_phase:
            return False
        self._emit(LidStep(action="off"), clause)
        return True

    # --- sentences without a verb ----------------------------------------------------------

    def _implicit(self, clause: str, section: str) -> bool:
        """A clause with no verb: "50 µL TMB, 30 min RT", "37 °C, 60 min", "A595", "x3 washes".

        Terse notes leave the verb out; the quantities say what is meant.  Only once
        something is on the plate (or the clause names the wells), never in
        preparation sections, and never for descriptive text (modal verbs, storage).
        """
        ctx = self.ctx
        heading = self.sentence.heading or ""
        if section in {"manual", "manual_tag"} or self.manual_here or getattr(
                self, "recipe_rows", False) or (_RECIPE_TABLE.search(heading) and re.search(
                    r"\b(?:prepar\w*|make|mak\w+|combin\w*|mix|tubes?|vials?)\b", heading, re.I)):
            return False  # "we prepare 600 µL, a 100 µL extra": quantities of the preparation
        masked = _mask_parens(clause)
        if _MODAL.search(masked) or _TUBE_CUES.search(masked) or (
                _TUBE_RE.search(masked) and not PLATE_RE.search(masked)):
            return False
        if re.match(r"^\s*(?:a\s+)?total\b", clause, re.I) or _SUBORDINATE.match(clause):
            return False
        first_volume = find_volumes(masked)
        if _PERSONAL_PROSE.search(masked[:first_volume[0].start] if first_volume else masked):
            return False  # "In this case, we prepare 600 µL": prose with its own verb
        volumes = [v for v in find_volumes(masked) if v.per != "other"
                   and (resolve(v.value) or 0) <= 1000]
        on_plate = ctx.plate_phase or ctx.plate_mentioned or bool(PLATE_RE.search(masked))
        if volumes and (on_plate or volumes[0].per == "well"):
            return self._implicit_dispense(clause, volumes[0])
        if not ctx.plate_phase:
            return False
        waves = find_wavelengths(clause)
        if waves and (re.fullmatch(r"[\s,;.:()-]*(?:OD|A|Abs\.?)?\s?\d{3}[\s\w,;.:()/-]*", masked)
                      or _READ_CUES.search(clause) or re.search(r"\bread", clause, re.I)):
            if not re.search(r"\b(?:also\s+work|acceptable|alternatively|instead|between|capable|"
                             r"able\s+to|suitable|compatible|equipped)\b", clause, re.I):
                step, named = build_read(clause)
                self._emit(step, clause, mode_named=named)
                return True
            return False
        durations = [d for d in find_durations(masked) if (resolve(d.value) or 0) <= 172800]
        temperatures = find_temperatures(masked)
        if durations or temperatures:
            if temperatures and not durations and (not re.search(
                    r"incubat|shak|heat|plate|rpm|dark|cover|seal|lid", clause, re.I) or re.search(
                    r"\bto\s+(?:come|reach|warm|return|equilibrate)\b", clause, re.I)):
                return False  # "(reagents and) assay plate to come to room temperature": no wait
            if re.search(r"\bshak|\bmix|orbital|agitat", clause, re.I) and not temperatures:
                self._emit(build_shake(clause), clause)  # "orbital shake 30 s at 300 rpm"
                return True
            self._emit(build_incubate(clause), clause)
            self._nominal_wash(clause)
            return True
        return self._nominal_wash(clause)

    def _implicit_dispense(self, clause: str, volume) -> bool:
        ctx = self.ctx
        if re.match(r"^\s*(?:the|this|these|those|it|they|we|you|i|there|he|she|our|my)\b",
                    clause, re.I):
            return False  # prose without an instruction verb: reported, not guessed
        before = re.sub(r"^\s*(?:then|next|first|finally|after\s+that|afterwards|and)\b[\s,]*",
                        "", clause[:volume.start], flags=re.I).strip(" ,;:-")
        label = clause[:volume.start].rstrip().endswith(":")
        if before and not label and re.search(r"[A-Za-z]{2}", before):
            reagent = clean_phrase(before)
        else:
            reagent = clean_phrase(clause[volume.start:])
            if label and before and not reagent:
                reagent = clean_phrase(before)
        reservoir = _RESERVOIR.search(clause)
        if reservoir:
            named = ctx.explicit_reservoirs.get(int(reservoir.group(1)))
            if named and (not reagent or re.match(r"^(?:from\s+)?R?\d", reagent)):
                reagent = named
        if re.fullmatch(r"(?:from\s+)?R\d{1,2}|(?:into\s+)?(?:all\s+)?(?:used\s+)?wells?", reagent,
                        re.I):
            reagent = ""
        if not reagent and self.group:
            reagent = self.group
        reagent = resolve_generic(reagent, ctx.subject)
        step = build_dispense(clause, reagent, destination(clause) or clause, ctx.subject)
        if reservoir and not step.from_layout:
            step.reservoir = int(reservoir.group(1))
        self._emit(step, clause)
        ctx.plate_phase = True
        self.plate_dispense_here = True
        rest = clause[volume.end:]
        if find_durations(_mask_parens(rest)) or (
                find_temperatures(rest) and re.search(r"incubat|shak|rpm|dark", rest, re.I)):
            self._emit(build_incubate(rest), rest)
        self._nominal_wash(rest)
        return True

    def _nominal_wash(self, clause: str) -> bool:
        """"... and the same four washes" / "3 washes": a wash named by its count."""
        match = re.search(r"\b(?P<same>the\s+same\s+)?(?P<n>\d+|one|two|three|four|five|six|"
                          r"seven|eight|nine|ten)\s+(?:more\s+)?(?:washes|wash\s+cycles|rinses)\b",
                          clause, re.I)
        if not match:
            return False
        step, info = build_wash(clause[match.start():])
        self._emit(step, clause, inherit=bool(match.group("same")), named=info["named"])
        return True

    def _late_volume(self, text: str, sentence: Sentence) -> None:
        """"Incubate in X for 2 h. I do 1/10 dilutions (50 ul/well)": the volume comes later."""
        per_well = [v for v in find_volumes(text) if v.per == "well"]
        if not per_well:
            return
        for draft in reversed(self.ctx.drafts[-3:]):
            if draft.span.start >= sentence.start:
                continue
            step = draft.step
            if isinstance(step, DispenseStep):
                if step.volume_ul is None and draft.block == sentence.block:
                    step.volume_ul = per_well[0].value
                    step.warnings = [w for w in step.warnings if not w.startswith("no volume")]
                    step.warnings.append(f"volume taken from the next sentence: {per_well[0].text}")
                return

    def _verbless(self, text: str) -> None:
        masked = _mask_parens(text)
        if find_volumes(masked) and PLATE_RE.search(masked) and not re.match(
                r"^\s*(?:a\s+)?total\b", text, re.I):
            if self.ctx.drafts_at(self.sentence.start):
                return
            self.ctx.warn(f"line {self.sentence.line}: this sentence names a volume and the "
                          f"plate but was not read as a step: '{_short(text)}' (write it as an "
                          "instruction, e.g. 'Add 100 µL of X to each well')")

    # --- tables -------------------------------------------------------------------------------

    def _table_row(self, sentence: Sentence, section: str) -> str | None:
        """A table row: a step-table row becomes a sentence; a pipetting row a dispense."""
        ctx = self.ctx
        cells = [self.clean(c) for c in sentence.cells]
        if len(cells) < 2 or section == "none":
            return None
        roles = _column_roles(cells)
        if roles is not None:
            ctx.table_columns = roles
            return None
        if ctx.table_columns and "action" in ctx.table_columns.values():
            return _row_sentence(cells, ctx.table_columns)
        label = cells[0]
        unit = re.search(r"\(\s*(µ|μ|u)?[lL]\s*\)|\b(?:µ|μ|u)[lL]\b|\bvolume\b", label)
        numbers = []
        for cell in cells[1:]:
            try:
                numbers.append(float(cell.replace(",", ".")))
            except ValueError:
                numbers = []
                break
        if not unit or not numbers or not (ctx.table_dispense or ctx.plate_phase):
            return None
        reagent = expand_abbreviation(clean_phrase(re.sub(r"\(.*?\)", "", label)), ctx.words)
        positive = [n for n in numbers if n > 0]
        target = sample_like_target(reagent)
        step = DispenseStep(reagent=reagent or "unnamed reagent",
                            target=target or "all", from_layout=target is not None)
        if positive and len(set(positive)) == 1:
            step.volume_ul = positive[0]
        else:
            low, high = (min(positive), max(positive)) if positive else (0, 0)
            step.warnings.append(
                f"the table gives different volumes per well ({low:g} to {high:g} µL); "
                "no single volume can be used: split the step by well or give it in the layout")
        self._emit(step, sentence.raw)
        ctx.plate_phase = True
        return None


def _short(text: str, limit: int = 90) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"
