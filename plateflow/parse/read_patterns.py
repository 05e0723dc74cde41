"""Word patterns and small helpers the sentence reader shares across its stage files."""

from __future__ import annotations

import re
from functools import cached_property
from itertools import islice

from plateflow.parse.alternation import phrase_alternation
from plateflow.parse.clauses import (
    _mask_parens,
)
from plateflow.parse.gate import gated
from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.quantities import (
    find_durations,
    find_repeats,
    find_temperatures,
    find_volumes,
    find_wavelengths,
    may_hold_quantity,
)
from plateflow.parse.segment import Sentence
from plateflow.parse.verbs import clause_verb

_IN_THE_PLATE = lazy_re(
    r"^\s*(?:in|on|into)\s+(?:a|an|the|each|your)\s+[^,;.]{0,40}?\b(?:(?:micro)?plates?|wells?)"
    r"\s*,", re.I)
"""A sentence that opens by naming the plate as the place of its work."""
_IN_A_VESSEL = lazy_re(
    r"^\s*(?:in|into)\s+(?:a|an|the|each|your|one)\s+[^,;.]{0,40}?\b(?:tubes?|falcons?|vials?|"
    r"flasks?|bottles?|beakers?|cylinders?|eppendorfs?|cuvettes?)\s*,", re.I)
"""A sentence that opens by naming a tube, flask or cuvette as the place of its work."""
PLATE_RE = gated(r"\b(?:wells?|plates?|microplates?|strips?|microtit(?:er|re)|titer\s+plate|"
                 r"microwells?|stripwells?|columns?\s+\d{1,2}|rows?\s+[A-P])\b",
                 ("well", "plate", "strip", "microtit", "titer", "column", "row"), re.I)
_TUBE_RE = gated(r"(?:tubes?|vials?|bottles?|flasks?|beakers?|containers?|cylinders?|"
                 r"falcons?|eppendorfs?|cuvettes?|\bjars?|troughs?|reservoirs?|pellets?|\btrays?|"
                 r"\bbeads\b|\bcolumn\s+of\s+resin)\b",
                 ("tube", "vial", "bottle", "flask", "beaker", "container", "cylinder", "falcon",
                  "eppendorf", "cuvette", "jar", "trough", "reservoir", "pellet", "tray", "beads",
                  "column"), re.I)
_PLATE_INSTRUMENT = lazy_re(
    r"\b(?:micro)?plate[\s-]+(?:shakers?|readers?|washers?|sealers?|rotators?|mixers?|"
    r"centrifuges?|incubators?|hotel)\b", re.I)
_TUBE_CUES = gated(r"vortex|by\s+inversion|invert(?:ing)?\s+(?:the\s+)?tubes?|centrifug|"
                   r"\d\s*[x×]\s*g\b|\bx\s?g\b|"
                   r"microfuge|pellet|\bspin\b",
                   ("vortex", "inversion", "invert", "centrifug", "microfuge", "pellet", "spin"),
                   re.I, probes=(r"[x×]\s*g",))
_PER_WELL = lazy_re(r"/\s*well\b|\bper\s+well\b|\beach\s+well\b|\ball\s+wells\b", re.I)
_NOT_WELL_VOLUME = lazy_re(
    r"\bper\s+\d*\s*m[lL]\b|\b\d*\.?\d+\s+volumes?\s+of\b|"
    r"\bto\s+make\s+(?:up\b|\d|a\s+\d|an?\s+(?:final|total|working|stock|fresh)|the\s+(?:final|total|"
    r"working|stock)|enough|[\w-]+\s+(?:solution|buffer|stock|reagent|dilution))|"
    r"\bfinal\s+volume\b|\btotal\s+volume\b", re.I)
"""Volumes of preparation: "per ml", "to make 10 mL of buffer", "final volume" (not "to
make the enzyme detectable", which is the purpose of a plate step)."""
FINAL_CONCENTRATION = lazy_re(r"\bfinal\s+concentration\b", re.I)
""""... to a final concentration of 1 µg/mL": a preparation, except a few µL added to wells once
the plate work has begun ("5 µL of TNF was added to give a final concentration of 10 ng/mL")."""
_CONDITIONAL = lazy_re(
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
_WASH_DETAIL = gated(
    r"^\s*(?:after\s+(?:each|every|the\s+(?:final|last)|final|last)\s+(?:wash|rinse)|"
    r"between\s+(?:washes|each\s+wash|rinses|each\s+rinse)|during\s+(?:the\s+)?wash|"
    r"at\s+the\s+end\s+of\s+(?:the\s+|each\s+)?wash|"
    r"(?:allow|let|leave)\s+(?:the\s+)?(?:wash(?:ing)?|rinse|rinsing)\s*(?:buffer|solution|liquid)?"
    r"\w*\s+(?:to\s+)?(?:sit|soak|stand|remain)|soak\s+(?:the\s+)?(?:wells|plate|strips))",
    ("wash", "rins", "soak"), re.I)
_LEADING_SUB = lazy_re(
    r"^\s*(?P<prefix>(?:after|once|when|to|for|before|while|during|following|upon|prior\s+to|"
    r"immediately\s+after|at\s+the\s+end\s+of|in\s+order\s+to|within|next|then|finally|"
    r"subsequently|with|using|(?:still\s+)?(?:protected|shielded|kept\s+away)\s+from\s+"
    r"(?:the\s+)?light|(?:kept\s+)?in\s+the\s+dark|(?:still\s+)?covered)\b[^,]{0,100}),\s*",
    re.I,
)
"""(also a condition the step keeps, fronted: "Protected from light, fluorescence was read
...", "In the dark, add 100 µL TMB": the step is the main clause after it)"""
_LEADING_SUB_BARE = lazy_re(
    r"^\s*(?P<prefix>(?:(?:\d+(?:\.\d+)?|one|two|a\s+few)\s*(?:min(?:utes?)?|h(?:ours?)?|hrs?|"
    r"s(?:ec(?:onds?)?)?|days?)\s+(?:before|prior\s+to)|after|following|before|upon)\s+"
    r"(?:the\s+|each\s+|every\s+)?"
    r"(?:(?:last|final|first|second)\s+)?(?:[a-z]+(?:ion|ing)|wash(?:es)?)s?)\s+(?=[a-z])",
    re.I,
)
"""The same with no comma, the step noun right before the verb: "After the incubation wash
the plate ...", "Dopo l'incubazione lavare" as read from Italian or Spanish; and a lead time
before it ("30 min before staining add ...", "1 h prior to the reading add ..."): when, not
a wait of its own (a time "after" an event is one: fronted_waits)."""
_LABEL = lazy_re(r"^\s*(?P<label>(?:\d{1,2}\s*-?\s*(?:fold|x|st|nd|rd|th|ch(?:annel)?)\b[\s-]*)?"
                 r"[A-Za-z][\w/+ -]{0,30}?"
                 r"(?:,\s*(?:in\s+)?(?:columns?|rows?|wells?|plates?)\s+[\w-]{1,6}"
                 r"|\s+(?:across|along|down|over)\s+[\w ]{1,20}?)?)\s*:\s+(?=\S)")
"""A step's label before its instruction ("Detection: add ...", "Left pipette: ..."), which may
open with a factor, an ordinal or a pipette's channels ("2-fold serial dilution: take ...",
"2nd antibody: ...", "8-ch serial dilution: ..."), and end in a place after a comma or a
direction ("Serial dilution, column 1: ...", "Serial dilution across the plate: ...")."""
_RESERVOIR = lazy_re(
    r"(?:(?i:\b(?:reservoir|trough|basin|boat)\s*(?:#|no\.?|position|pos\.?)?\s*)|"
    r"(?<![\w-])R(?=\d))(\d{1,2})\b")
_LIQUID_WORDS = lazy_re(
    r"residual|liquid|solution|buffer|contents|fluid|supernatant|antibod|antigen|reagent|"
    r"samples?|standards?|substrate|medium|media|wash|coating|blocking|serum|sera|conjugate|"
    r"mixture|\bwells?\b|\bplate\b",
    re.I,
)
_NOT_LIQUID = lazy_re(
    r"\b(?:strips?|pouch|holder|frame|plates?\s+from|plates?\s+out\s+of|from\s+(?:the\s+)?"
    r"(?:refrigerator|fridge|freezer|incubator|kit|box|bag|foil|shaker|reader|package)|tips?|"
    r"bubbles?|stripwells?|extra\s+wells|unused)\b",
    re.I,
)
_LID_WORDS = lazy_re(
    r"\b(?:seal(?:er|s|ing)?|lid|cover|film|foil|tape|adhesive|plate\s+sealer)\b",
                        re.I)
_INCUBATE_PLACE = lazy_re(
    r"^\s*(?:an?\s+|the\s+)?(?:\d+\s*[°º']?\s*C?\s*)?(?:humidified\s+|humid\s+|moist\s+|dark\s+)?"
    r"(?:incubator|dark|fridge|refrigerator|oven|water\s*bath|chamber|shaker|room|cold\s+room|"
    r"box|foil|\d+\s*[°º]|rt\b|a\s+humidified)",
    re.I,
)
_REAGENT_HEAD = lazy_re(
    r"antibod|conjugate|serum|sera|solution|buffer|substrate|sample|standard|reagent|avidin|"
    r"\bhrp\b|antigen|antiserum|milk|\bbsa\b|blocking|detection|primary|secondary|\btmb\b|pnpp|"
    r"abts|peptide|protein|lysate|supernatant|medium|\bx\b|nfdm|casein|\big[gmae]\b|immunoglobulin|"
    r"biotin|streptavidin|avidin|substrate|dye|stain",
    re.I,
)
_READ_CUES = lazy_re(r"absorb|abosorb|\bOD\b|optical\s+density|fluoresc|lumin|\bnm\b|"
                        r"reader|signal|\bRLU\b|light\s+units|(?<![A-Za-z])A\d{3}\b", re.I)
_DISPENSE_KINDS = {"dispense", "coat", "block", "develop", "stop"}


_RESERVOIR_ITEM = lazy_re(
    r"(?<![\w-])R(\d{1,2})\s+(?!-|–|to\b)([A-Za-z][^,;()]{1,60}?)(?=\s*(?:\(|,|;|\.|$))")
_FOR_EVERY = lazy_re(r"^\s*for\s+(?:every|each|all(?:\s+the)?)\s+(?P<who>[^:]{1,80}?)\s*wells?"
                        r"\s*[:,]\s*", re.I)
_WASH_LABEL = lazy_re(
    r"^\s*(?:\(\d+\)\s*)?wash(?:ing|es)?\s*(?:\(\s*\d+\s*/\s*\d+\s*\)|\d+|#\d+)?\s*:", re.I)
_NEGATION = lazy_re(r"^\s*(?:do\s+not|don't|dont|never|avoid|no\s+need)\b", re.I)
_MODAL = lazy_re(r"\b(?:can|may|should|must|will|would|could|might|is|are|was|were|be|been|"
                    r"stable|constant|remains?|remained|stays?|stayed|lasts?|persists?|"
                    r"storage|store|stored|expire\w*|valid|shelf|days|weeks|months|"
                    r"before|prior|ago|earlier|usually|typically|recommended)\b", re.I)
_STOP_REAGENT = lazy_re(
    r"\b(?:H2SO4|HCl|H3PO4|NaOH|sulfuric|sulphuric|hydrochloric|phosphoric)\b", re.I)
_PICKUP = lazy_re(
    r"\bfrom\s+(?:the\s+|that\s+|its\s+|each\s+|a\s+)?(?:\w+'s\s+)?(?:own\s+)?"
    r"(?:[\w-]+\s+){0,2}?(?:reservoir|trough|R\d{1,2}\b|position|pos\.?\s*\d|source)", re.I)
_SUBORDINATE = lazy_re(
    r"^\s*(?:for|to|if|when|once|as|since|because|although|though|while|during|with|without|"
    r"unless|in\s+order|depending|where|which|that|whereas|so|but|or)\b", re.I)
_DESCRIPTIVE = lazy_re(
    r"^\s*(?:this|that|here|there|it)\s+(?:is|was|are|were)\s+(?:the|a|an|where|what|how|why)\b|"
    r"^\s*(?:usually|typically|normally|generally|in\s+general),?\s+(?:we|i|one|people)\s",
    re.I)
"""A description of a step or of a habit ("Usually we add 50 µL + 50 µL"), not an instruction."""
_INTO_RESERVOIR = lazy_re(
    r"\b(?:into|in|to)\s+(?:a|the|an)?\s*(?:new\s+|clean\s+|fresh\s+|sterile\s+)?(?:reagent\s+)?"
    r"(?:reservoir|trough|boat|tray)\w*", re.I)
_DEVICE_OBJECT = lazy_re(
    r"^\s*(?:up\s+)?(?:the\s+|a\s+|an\s+|your\s+)?(?:multi-?channel\s+|electronic\s+|repeating\s+)?"
    r"(?:pipett\w*|tips?\b|tip\s*racks?|reservoirs?|trays?\b|troughs?|syringes?|tubes?|bottles?|"
    r"funnels?|(?:micro)?plates?\s*(?:$|[.,;]|into\b|in\b|on\b|onto\b|to\b)|"
    # a reader's or a robot's program: "load the kinetic protocol", "load method ELISA-450"
    r"(?:[\w-]+\s+){0,2}?(?:protocols?|programs?|programmes?|methods?|templates?|"
    r"experiment\s+files?|settings)\b)", re.I)
_PERSONAL_PROSE = lazy_re(r"\b(?:we|i|you|they)\s+(?:[a-z]+\s+)?[a-z]{3,}", re.I)
_RESERVOIR_NAME = gated(r"\b\d+\s*[- ]?\s*wells?\s+(?=(?:reagent\s+)?(?:reservoir|trough))",
                        ("reservoir", "trough"), re.I)
_LIQUID_DESTINATION = lazy_re(
    r"^\s*(?:the\s+|a\s+|an\s+|some\s+)?(?:[\w()-]+\s+){0,3}?(?:buffer|solution|diluent|medium|"
    r"media|reagent|water|pbs|mixture|mix|substrate|stock)\b", re.I)
_INTO_VOLUME_OF = lazy_re(
    r"^\s*(?P<v>\d+(?:\.\d+)?\s*(?:µl|μl|ul|uL|µL|μL|microlit(?:er|re)s?))\s+(?:of\s+)?"
    r"(?P<liquid>[^,;.()]+?)\s*(?=$|[,;.])", re.I)
"""A destination that is a stated volume of a liquid already in the well."""
_INSTRUMENT_TIME = lazy_re(
    r"\bto\s+(?:read|run|measure|scan|start(?:\s+up)?|warm\s+up|boot|load|finish|complete|"
    r"process|analy[sz]e|initiali[sz]e)\b", re.I)
""""it takes less than a minute to read": how long the instrument works, not a wait."""
_RECIPE_TABLE = gated(r"\b(?:table\s+below|following\s+table|as\s+follows)\b",
                      ("table", "follows"), re.I)
_FRONTED_DESTINATION = lazy_re(
    r"^\s*(?:to|into|in)\s+(?P<dest>(?:each|all|every|the)\b[^.;:]{0,80}?\bwells?"
    r"(?:\s+[\"'“‘][^\"'”’]{1,30}[\"'”’])?(?:\s+(?:of|for|with|containing|holding)\s+[^.;:,]{1,60}?)?)\s*,?\s+"
    r"(?P<verb>add|dispense|pipette|pipet|load|apply)\s+(?P<rest>[^;]+)$", re.I)
"""A destination written before the verb ("To the wells of the coloured samples add ...",
"In each blank well, pipette ...")."""
_LIQUID_INTO_PLATE = lazy_re(
    r"^\s*(?:the\s+|all\s+|your\s+)?(?:[\w-]+\s+){0,3}?(?:samples?|standards?|controls?|"
    r"antibod(?:y|ies)|conjugates?|substrates?|reagents?|solutions?|buffers?|calibrators?)\s+"
    r"(?:in|into|onto)\s+(?:the\s+|each\s+|an?\s+)?(?:[\w-]+\s+){0,3}?(?:micro)?plates?\b",
    re.I)
"""Placing a liquid (not the plate) into a plate: a dispense."""
_MEDIUM_FROM_CELLS = lazy_re(
    r"\b(?:(?:culture\s+|growth\s+|old\s+|spent\s+)?medi(?:a|um)|supernatants?)\s+"
    r"(?:[a-z]+ly\s+)?from\s+"
    r"(?:the\s+|all\s+|each\s+|every\s+)?(?:plated\s+|adherent\s+|seeded\s+|treated\s+)?"
    r"(?:cells|wells?|columns?\s+\d|rows?\s+[A-P]\b)", re.I)
"""Emptying the cells' medium ("from the plated cells", "from the wells"): plate work where
the cells sit in the assay wells, before any liquid was added."""
_MIX_RATIO = lazy_re(r"\b\d+\s*:\s*\d+\s*(?:v/v|w/v|vol)\b|\b(?:v/v|w/v)\b|\bratio\b", re.I)
_LIQUIDS_TOGETHER = lazy_re(
    r"^\s*(?:the\s+)?(?:diluted\s+)?(?:samples?|standards?|antibod\w+|sera|serum|reagents?|"
    r"solutions?|cells|lysates?|supernatants?)\b[\w\s,-]{0,40}?\bwith\b", re.I)
_VOLUME_HINT = lazy_re(
    r"(?P<name>\w[\w .µμ-]{2,60}?)\s*\(\s*(?P<v>\d+(?:\.\d+)?)\s*(?:µ|μ|u)[lL]\s*(?:per|/|a|an)\s*"
    r"(?:sample|well|test|reaction|assay)\s*\)", re.I)
"""'11 mL luciferase reagent (100 µL per sample)': the per-well volume of a reagent."""
_VOLUME_HINT_TAIL = lazy_re(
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
_REPEAT_FOR = lazy_re(
    r"^\s*(?:(?:the|these|this|those)\s+)?(?:above\s+|previous\s+|same\s+)?"
    r"(?:steps?|procedure|process)?\s*(?:\d+|and|&|,|-|\s)*?\s*(?:for|with)\s+"
    r"(?P<what>(?!each\b|every\b|all\b|the\s+(?:other|remaining)\s+(?:wells|plates))[^,;]+)",
    re.I)
_ORDER_NOTE = lazy_re(
    r"(?P<wait>\b(?:incubate|wait|leave|let\b[^.]{0,30}?(?:stand|develop)|allow\b[^.]{0,30}?"
    r"(?:stand|develop|incubate))[^.;]*?)\s+before\s+(?:adding|the\s+addition\s+of|you\s+add|"
    r"addition\s+of|pipetting|dispensing)\s+(?:the\s+)?(?P<what>[^.,;()]+)", re.I)
_DOWN_THE_PLATE = lazy_re(
    r"\b(?:down|across|along)\s+(?:the\s+)?(?:plate|rows?|columns?)\b", re.I)
_MEASURED = gated(
    r"\b(?:absorbance|optical\s+density|OD|fluorescence|luminescence)\b[^.;]{0,40}?\b(?:was\s+|were\s+)?"
    r"(?:measured|read|recorded|determined|monitored)\b[^.;]*?\d{3}\s*nm|"
    r"\bby\s+(?:measuring|reading)\s+(?:the\s+)?(?:absorbance|optical\s+density|OD|fluorescence|"
    r"luminescence)\b[^.;]*?\d{3}\s*nm|"
    # a change watched at a wavelength: "the colour was followed at 412 nm", "product
    # formation was tracked at 405 nm", "the reaction was monitored at 340 nm"
    r"\b(?:was|were|is|are)\s+(?:then\s+)?(?:followed|tracked|monitored|recorded|measured)\s+"
    r"(?:at|by\s+(?:the\s+)?(?:absorbance|OD)\s+at)\s+\d{3}\s*nm", (), re.I,
    probes=(r"\d{3}\s*nm",))
"""A read stated in passing; every match ends with a wavelength ("... 450 nm"), the gate."""
_OVERVIEW_INTRO = gated(
    r"\b(?:involves?|consists?\s+of|includes?|comprises?)\b[^.]*\b(?:following\s+)?steps\s*:?\s*$",
    ("steps",), re.I)
_WELLS_OBJECT = lazy_re(
    r"^\s*(?:up\s+)?(?:(?:every|each|all|the)(?:\s+of\s+the)?\s+(?:[\w-]+\s+){0,3}?wells?\b|"
    r"(?:the\s+)?(?:rows?|columns?|lines?)\s+[\dA-P]|wells?\s+[A-P]\d|[A-P]\d{1,2}\b|"
    r"(?:an?|the|each|every)\s+(?:[\w-]+\s+){0,3}?(?:micro)?plates?\b)", re.I)
"""The wells a fill names before its liquid: "fill every well / the outer wells / the edge
wells / each of the 36 perimeter wells / wells A1-A12 / rows 4-11 / B2-G10 / a black 96-well
plate with 200 µL X" (the
liquid follows "with")."""
_READER_PROGRAM = lazy_re(r"\bincubat\w*\b[^.;]*?(?=\s*,?\s*and\s+(?:measures|reads)|$)", re.I)
_USE_TO = lazy_re(r"^.{0,80}?\bto\s+(?P<rest>[a-z].*)$", re.I | re.S)


def use_purpose(obj: str) -> str | None:
    """The step of "use <tool> to <step>" (``obj``: what follows "use"), or None, with the
    tool's wavelength when only the tool names one ("Use microplate reader in 290nm to measure
    the absorbance value": the read is at 290 nm, not a read with no wavelength)."""
    purpose = _USE_TO.match(obj)
    if purpose is None:
        return None
    rest = purpose.group("rest")
    tool = obj[:purpose.start("rest")]
    tool = tool[:tool.lower().rstrip().rfind("to")].strip(" ,")
    if tool and find_wavelengths(tool) and not find_wavelengths(rest):
        return f"{rest.rstrip(' .')} with {tool}"
    return rest
class _ReaderPattern:
    """The plate put into a reader: "the plate into the reader / GloMax / Synergy H1" (the
    reader words of ``lexicon/readers.yaml``), built on first use."""

    @cached_property
    def _pattern(self) -> re.Pattern[str]:
        table = lexicon("readers.yaml")
        words = phrase_alternation(str(w) for w in [*table["kinds"], *table["models"]])
        return re_compile(r"^\s*(?:the\s+|your\s+|a\s+)?(?:micro)?plates?\b.{0,40}?"
                          rf"(?<![\w-])(?:{words})(?![\w-])", re.I)

    def match(self, text: str) -> re.Match[str] | None:
        return self._pattern.match(text)


_PLATE_INTO_READER = _ReaderPattern()
_FOR_EACH_WELL = lazy_re(
    r"^\s*for\s+(?:every|each)\s+(?:used\s+)?wells?\b[^,();]{0,80}(?:\([^()]{0,120}\))?\s*,\s*"
    r"(?P<rest>[a-z].*)$", re.I | re.S)
_TIME_OF_A_TASK = lazy_re(r"\bto\s+(?:read|scan|measure|warm\s+up|start(?:\s+up)?|boot|"
                             r"load|finish|complete|run)\b", re.I)
_DECK_HOLD = lazy_re(
    r"\b(?:temperature|heat(?:er|ing)?|thermo|cold)\s*[- ]?(?:deck|module|block)|"
    r"\b(?:deck|slot)\s*\d*\b", re.I)
_PRIOR_WORK = lazy_re(
    r"\b(?:the\s+(?:day|night|week)\s+before|the\s+previous\s+(?:day|night)|previously|"
    r"beforehand|yesterday|earlier|in\s+advance|already)\b", re.I)


def _is_title(text: str, sentence: Sentence) -> bool:
    """A list item's first sentence that only names the step: "Wash the plate.", "Block."

    Numbered web protocols often start an item with such a title and give the
    quantities in the next sentence of the same item ("300 µl PBS/well, wash 3 times").
    """
    if not sentence.first_in_block or sentence.kind not in {"list", "para"}:
        return False
    words = list(islice(_LETTER_RUN.finditer(text), 6))  # more than 5 words: no title
    if not words or len(words) > 5 or not re.search(r"[.:]\s*$", text):
        return False
    return not (find_volumes(text) or find_durations(text) or find_temperatures(text)
                or find_repeats(text) or find_wavelengths(text))


_LETTER_RUN = lazy_re(r"[A-Za-z]+")
_DESTINATION = lazy_re(r"\b(?:to(?!\s+(?:give|obtain|achieve|reach|yield|make|produce|get)\b|"
                          r"\s+(?:an?\s+|the\s+)?final\s+(?:concentrations?|volumes?|dilutions?)\b)"
                          r"|into|onto|in(?=\s+(?:each|all|every|the|a|an|duplicate|"
                          r"triplicate|wells?|plates?|tubes?|vials?)\b))\s+(?P<d>.+)$", re.I)
"""Where the liquid goes; "to give a final concentration of 10 ng/mL" and "to a final volume of
200 µL" say what the addition achieves, not where it goes."""


def destination(obj: str) -> str:
    """The part of an object phrase that says where the liquid goes."""
    masked = _mask_parens(obj)
    match = _DESTINATION.search(masked)
    dest = obj[match.start("d"):] if match else ""
    if _PER_WELL.search(obj):
        dest += " per well"
    return dest


_DIGIT = lazy_re(r"\d")
_INERT_CHARS = 16


def _inert(text: str) -> bool:
    """A fragment with no letter ("1", "--"), or a short one with no number, verb, time,
    temperature, plate word or colon ("x", "ab"): it says nothing the reader uses, so it
    costs nothing (a flood of them otherwise costs the full reading of a sentence each)."""
    for char in text:  # (a loop: any() of a generator cost more, on every sentence)
        if char.isalpha():
            break
    else:
        return True  # "1", "12.5", "--": no unit, no word, nothing to read
    return (len(text) <= _INERT_CHARS and ":" not in text and not _DIGIT.search(text)
            and clause_verb(text) is None and not may_hold_quantity(text)
            and not PLATE_RE.search(text))


def _short(text: str, limit: int = 90) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[: limit - 1] + "…"
