"""Verbs and phrases that start a protocol step, and what kind of work each one names.

A step is an imperative clause ("Add 100 µL ...", "Wash 4 times ..."), a robot-centric
sentence ("The robot dispenses ..."), a past-tense lab note ("Incubated 2 h RT") or a
passive sentence ("The plate is washed ...").  :func:`clause_verb` finds the verb that
starts a clause in any of these forms and returns its lemma; :data:`ACTIONS` maps the
lemma to an action that the step builder turns into instrument or manual work.
"""

from __future__ import annotations

import itertools
import re
from dataclasses import dataclass
from functools import lru_cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.memo import short_text_cache
from plateflow.parse.subordinates import subordinate_opener
from plateflow.parse.verb_typos import one_edit_verb

ACTIONS: dict[str, str] = {
    # liquid into the wells
    "add": "dispense", "pipette": "dispense", "pipet": "dispense", "dispense": "dispense",
    "apply": "dispense", "load": "dispense", "aliquot": "dispense", "fill": "dispense",
    "overlay": "dispense", "distribute": "dispense", "inject": "dispense", "layer": "dispense",
    "deliver": "dispense",  # "injector 1 delivers 50 µL to each well"
    "seed": "dispense", "plate_out": "dispense",
    "spike": "dispense",  # "spike 10 µL of 1 µM ATP into wells G11-H12": a known amount added
    "place": "place", "put": "place", "transfer": "transfer", "coat": "coat",
    "block": "block", "develop": "develop", "stop": "stop", "quench": "stop",
    "fix": "fix", "permeabilize": "fix", "permeabilise": "fix",
    "terminate": "stop",
    # liquid out of the wells
    "aspirate": "remove", "decant": "remove", "flick": "remove", "discard": "remove",
    "empty": "remove", "dump": "remove", "remove": "remove", "drain": "remove",
    "withdraw": "remove", "invert": "remove", "blot": "remove", "pour": "pour",
    "shake_out": "remove", "tap": "tap", "pat": "remove",
    # wash
    "wash": "wash", "rinse": "wash", "repeat": "repeat", "pre-wash": "wash", "prewash": "wash",
    # wait
    "incubate": "incubate", "pre-incubate": "incubate", "preincubate": "incubate",
    "leave": "incubate", "stand": "incubate", "wait": "incubate", "air-dry": "incubate",
    "rest": "incubate",  # "shake 1 min -> rest 1 min -> read": the plate waits
    "starve": "incubate",  # "starve 2 h in serum-free medium": the cells wait in their wells
    "allow": "allow", "let": "allow", "keep": "keep", "agitate": "agitate",
    # mix
    "shake": "shake", "mix": "mix", "rotate": "mix", "swirl": "mix", "rock": "mix",
    "oscillate": "shake", "vibrate": "shake",  # ("oscillate the plate 30 s": a translated shake)
    # read
    "read": "read", "measure": "read", "record": "record", "scan": "read", "detect": "read",
    "quantify": "record", "monitor": "record",
    # (a read only with a signal as object, "integrate the luminescence 1 s": else manual)
    "integrate": "record", "count": "record",
    # lid
    "cover": "cover", "seal": "cover", "uncover": "uncover", "unseal": "uncover",
    "reseal": "cover",  # ("reseal the unused strips in the pouch": bench work, as for seal)
    # robot-centric and lab-note words
    "determine": "record", "throw": "remove", "hold": "incubate", "move": "place",
    "transport": "place", "strike": "tap", "return": "place",
    "knock": "tap", "bang": "tap", "slap": "tap", "top": "dispense", "blk": "block",
    "inc": "incubate", "incub": "incubate", "asp": "remove", "take": "take", "pause": "pause",
    "pull": "remove", "vacuum": "remove",  # a filter plate emptied on its manifold
}
"""Lemma -> action for verbs that can name plate work (whether they do depends on context)."""

MANUAL_VERBS = frozenset({
    "dilute", "prepare", "reconstitute", "make", "label", "thaw", "bring", "equilibrate",
    "warm", "prewarm", "pre-warm", "store", "centrifuge", "spin", "vortex", "calculate",
    "assemble", "dissolve", "combine", "use", "run", "perform", "weigh", "filter", "cool",
    "freeze", "obtain", "collect", "take", "set", "plot", "analyze", "analyse", "check",
    "ensure", "avoid", "do", "continue", "follow", "see", "refer", "resuspend",
    "adjust", "titrate", "sonicate", "homogenize", "lyse", "harvest", "culture",
    "count", "integrate", "dry", "assign", "select", "choose",
    "view", "go",
    "visit", "remember", "note", "contact", "consult", "plan", "design", "generate",
    "compute", "subtract", "average", "construct", "draw", "fit", "multiply", "divide",
    "transport", "ship", "open", "close", "turn", "switch", "program", "save", "export",
    "discard_tube", "heat", "boil", "autoclave", "mark", "number", "record_note", "allocate",
    "designate", "arrange", "organize", "pre-coat", "precoat", "wipe", "clean", "sterilize",
    "serially", "pool", "split", "premix", "pre-mix", "setup", "gather", "retrieve", "stir",
    "inspect", "observe", "confirm", "verify", "protect", "recap", "mount", "install",
    "eject", "load_reservoir", "fetch", "print", "write", "email", "skip",
    # instrument software and robot set-up ("Calibrate your tiprack", "Upload the protocol")
    "calibrate", "upload", "download", "input", "click", "press", "hit", "unzip", "navigate",
    "launch", "login", "log", "sign", "replenish", "refill", "restock", "wear", "schedule",
})
"""Verbs of off-plate preparation, planning and analysis: never an instrument step."""

NOMINALS = {
    "incubation": "incubate", "washing": "wash", "washes": "wash", "shaking": "shake",
    "mixing": "mix", "reading": "read", "readout": "read", "read-out": "read",
    "measurement": "read", "coating": "coat", "blocking": "block", "aspiration": "aspirate",
    "addition": "add", "development": "develop", "absorbance": "read", "fluorescence": "read",
    "luminescence": "read", "stopping": "stop", "integration": "read",
}
"""Nouns that name a step in terse notes ("Incubation: 1 h RT", "Absorbance: 595 nm")."""

_NOMINAL_NOUNS = frozenset({
    "buffer", "buffers", "solution", "solutions", "reagent", "reagents", "antibody",
    "antibodies", "step", "steps", "time", "volume", "plate", "plates", "conditions",
    "concentration", "medium", "media", "substrate", "wavelength", "mode", "settings",
    "stock", "kit", "is", "are", "was", "were", "of", "should", "will", "can", "may",
    "must", "has", "have", "values", "value", "data", "curve", "maximum", "spectrum",
    "reader", "filter", "range", "limit", "signal", "unit", "units", "increase",
})

@lru_cache(maxsize=4096)
def fuzzy_lemma(word: str) -> str | None:
    """A verb misspelled by one letter ("Dispence", "Incubte"), for words of 6+ letters."""
    target = one_edit_verb(word)
    return NOMINALS.get(target, target) if target else None


_IRREGULAR = {
    "shaken": "shake", "shook": "shake", "left": "leave", "kept": "keep", "spun": "spin",
    "made": "make", "taken": "take", "took": "take", "brought": "bring", "stood": "stand",
    "let": "let", "put": "put", "read": "read", "set": "set", "run": "run", "ran": "run",
    "done": "do", "did": "do", "frozen": "freeze", "froze": "freeze", "pipetted": "pipette",
    "pipetting": "pipette", "pipettes": "pipette", "held": "hold",
}

NOUN_FOLLOWERS = frozenset({
    "buffer", "buffers", "solution", "solutions", "reagent", "reagents",
    "program", "programs", "cycle", "cycles", "bottle", "bottles", "station", "volume",
    "volumes", "concentrate", "fluid", "liquid", "procedure", "button", "head", "manifold",
    "mode", "settings", "setting", "kit", "media", "medium", "length", "well", "wells",
    "diluent", "out:", "off:", "buf", "buff", "soln", "sol",
})
"""Words that, right after a verb-like first word, show it is a noun ("Wash Buffer ...",
"Stop Solution ...").  "well"/"wells" count only for verbs whose object is rarely the
wells (see :func:`is_imperative`): "Empty wells" is a step, "Stop wells" is not."""

_SIDE_NOUN = lazy_re(r"\s+(?:[\w-]+\s+)?(?:pipett\w*|mount|arm|side|hand|half|corner|edge|"
                     r"channel|multi\w*|single\w*)\b|\s+[\w-]+\s*:", re.I)
"""After "left": a side of the deck, plate or robot ("Left mount:", "left pipette")."""

_REST_TIME = lazy_re(r"\s+(?:(?:the\s+)?(?:plate|wells?)\s+)?(?:for\s+)?(?:about\s+|~\s*)?\d",
                     re.I)
"""After "rest": its time, when it is the plate's wait ("rest 1 min", "rest for 00:01:00")."""

_PLURAL_NOUN_FOLLOWERS = frozenset({"at", "of", "stored", "kept", "frozen", "left", "remaining"})
"""After a verb's -s form, words that show it is a plural noun ("aliquots at -80")."""
_PIPETTE_NOUN = lazy_re(
    r"\s*(?:,|and\b|or\b|using\b|tips?\b|tipracks?\b|calibration\b|settings\b|channels?\b|"
    r"heads?\b|type\b|model\b|controller\b)", re.I)

_LIQUID_HANDLING_VERBS = frozenset({
    "add", "dispense", "pipette", "pipet", "aspirate", "remove", "discard", "transfer", "decant",
    "dump", "withdraw", "apply", "distribute", "empty", "drain", "aliquot", "inject", "flick",
    # bench verbs that name no liquid either ("Prepare reagents, standards and samples")
    "prepare", "reconstitute", "equilibrate", "incubate",
})
"""Verbs never used as the first word of a reagent name ("Wash Buffer", "Stop Solution" are)."""

_COPULAS = frozenset({"is", "are", "was", "were", "should", "must", "will", "can", "may",
                      "could", "has", "have", "contains", "contain", "provides"})

_WELL_OBJECT_VERBS = frozenset({
    "wash", "rinse", "block", "coat", "empty", "aspirate", "fill", "incubate", "read", "mix",
    "shake", "tap", "cover", "seal", "decant", "dump", "blot", "flick", "drain", "invert",
})

ADVERBS = frozenset({
    "then", "next", "now", "immediately", "gently", "carefully", "firmly", "quickly",
    "rapidly", "slowly", "finally", "again", "also", "subsequently", "afterwards", "lastly",
    "first", "firstly", "second", "secondly", "thoroughly", "briefly", "vigorously", "sequentially",
    "simultaneously", "please", "manually", "automatically", "thereafter", "once", "just",
    "promptly", "directly", "optionally", "always", "completely", "softly", "meanwhile",
    "meantime", "concurrently", "and", "&",
})



_SUBJECTS = lazy_re(
    r"^(?:(?:here|now|then|so|usually|normally|typically|generally|today|first|finally|next|"
    r"lastly|afterwards|after\s+th(?:at|is)|at\s+this\s+(?:point|stage)),?\s+)?"
    r"(?:(?:for|in|during|after|at)\s+(?:the\s+|this\s+)?[\w-]+(?:\s+[\w-]+)?,?\s+(?=(?:i|we)\s))?"
    r"(?:(?:let|have)\s+(?=the\s+(?:reader|robot|washer|shaker)\s))?"  # "let the reader mix it"
    # "the reader's injector adds ...": before "reader", which would end the subject early
    r"(?:the\s+)?(?:(?:plate\s+)?reader(?:['’]s)?\s+injectors?(?:\s+\d)?|"
    r"robot|instrument|system|liquid\s+handler|pipettor|platform|arm|washer|"
    r"plate\s+washer|reader|machine|workstation|software|script|device|user|operator|it|we|you|"
    r"students?|(?:each|every|your)\s+(?:group|pair|student|team|(?:lab\s+)?partner)|"
    r"i|(?:(?:left|right)\s+)?(?:p-?\d{2,4}\s*(?:gen\s*\d\s*)?(?:(?:multi|single|8|12)-?\s?"
    r"channel)?(?:\s+pipettes?)?|(?:multi|single|8|12)-?\s?channel\s+pipettes?|(?<=the\s)pipettes?|"
    # a robot part named with its model and volume: "the Flex 8-Channel 1000 µL pipette"
    r"(?<=the\s)(?:[\w.-]+\s+){1,5}?pipett(?:es?|ors?)(?:\s*\([^()]{1,30}\))?|"
    r"(?:multi|single|8|12)-?\s?channel|injectors?(?:\s+\d)?|dispensers?|gripper|"
    # a liquid handler's head or pod, with its model or channel count: "the 96-channel head",
    # "the Span-8 pod", "the MCA96 head", "the left pod"
    r"(?<=the\s)(?:[\w.-]+\s+){0,2}?(?:head|pod)|liha|mca(?:96|384)?|"
    # a robot by its name, after "the" ("OT-2 run sheet" is a title, "the OT-2 adds" a step;
    # last, so that "the Flex 8-Channel 50 µL pipette" is the pipette)
    r"(?<=the\s)(?:(?:opentrons\s+)?(?:ot-?2|flex)|opentrons|hamilton(?:\s+star(?:let)?)?|"
    r"biomek(?:\s+i\d)?|epmotion|tecan(?:\s+(?:evo|fluent))?|protocol)))(?:['’](?:ll|re))?\s+"
    r"(?:will\s+|then\s+|now\s+|next\s+|first\s+|should\s+|must\s+|can\s+|usually\s+|"
    r"always\s+|normally\s+|typically\s+|just\s+|generally\s+|also\s+|let\s+the\s+reader\s+|"
    # "you need to add", "you are going to read" (a practical), "I like to read it" (a video)
    r"(?:need|have|has|needs|like|likes|prefer|prefers|want|wants|got|are\s+going|is\s+going|"
    r"going|are|is)\s+to\s+)*",
    re.I,
)
IRREGULAR_PARTICIPLES = "read|left|kept|shaken|spun|run|put|set|let|taken|given|held|stood|brought"
"""Past participles that do not end in -ed: "were taken out ... and kept at RT", "was held"."""
_PASSIVE = lazy_re(
    r"\b(?:is|are|was|were|gets|get|(?P<modal>(?:should|must|will|shall|needs?\s+to|"
    r"ha(?:s|ve)\s+to|(?:is|are)\s+to)\s+(?:then\s+|now\s+|also\s+|first\s+|next\s+)?be))\s+"
    r"(?:then\s+|next\s+|now\s+|subsequently\s+|"
    r"immediately\s+|gently\s+|carefully\s+|again\s+|also\s+|first\s+|finally\s+)*"
    # "is pre-incubated", "were pre-washed": the ACTIONS table has the prefixed verbs
    rf"(?P<verb>(?:pre-)?[a-z]+(?:ed|en)|{IRREGULAR_PARTICIPLES})\b",
    re.I,
)


_SHORT_SYLLABLE = lazy_re(r"^[^aeiou]*[aeiou][^aeiouwxy]$")
"""A stem of one short syllable ("tap", "stop", "blot"): its -ed and -ing forms double the last
consonant, so "taped" and "taping" come from another verb ("tape")."""


@lru_cache(maxsize=8192)
def lemma(word: str) -> str | None:
    """The dictionary form of a verb form (``added`` -> ``add``), or None if unknown."""
    low = word.lower().strip(".,;:!?()[]\"'")
    if low in _IRREGULAR:
        return _IRREGULAR[low]
    if low in ACTIONS or low in MANUAL_VERBS:
        return low
    candidates: list[str] = []
    if low.endswith("ing"):
        stem = low[:-3]
        candidates += [stem, stem + "e", stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2]
                       else stem]
    if low.endswith("ed"):
        stem = low[:-2]
        candidates += [stem, low[:-1], stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2]
                       else stem]
        if stem.endswith("i"):
            candidates.append(stem[:-1] + "y")
    if candidates and _SHORT_SYLLABLE.match(stem):
        candidates = [c for c in candidates if c != stem]  # "taped" is "tape", not "tap"
        # (a verb of one short syllable doubles its consonant: "tapped", "stopped")
    if low.endswith("es"):
        candidates += [low[:-2], low[:-1]]
    elif low.endswith("s"):
        candidates.append(low[:-1])
    for candidate in candidates:
        if candidate in ACTIONS or candidate in MANUAL_VERBS:
            return candidate
    if low.startswith("pre-") and len(low) > 6:
        # "pre-dilute", "pre-chilled", "pre-filled": the verb's own work, done earlier (not
        # "pre-visit", "pre-run": names of a stage)
        base = lemma(low[4:])
        return base if base in ACTIONS or base in {"dilute", "cool", "heat"} else None
    return None


@dataclass(frozen=True)
class VerbHit:
    """The verb that starts a clause: its lemma, where the object text begins, and the form."""

    lemma: str
    start: int  # offset of the verb in the clause
    end: int  # offset just after the verb (the object text starts here)
    form: str  # imperative | subject | passive
    subject: str = ""  # passive: the text before "is/are ..."


_RELATIVE_BEFORE = lazy_re(r"\b(?:that|which|who)\s+$", re.I)
_OF_THE_PLATE = lazy_re(
    r"\s+of\s+(?:the\s+)?(?:elisa\s+|micro)?(?:plates?|wells?|strips?)\b", re.I)
"""'Washing of plate 3 times': a step named by its noun, done to the plate."""
_WORD = lazy_re(r"[A-Za-z][A-Za-z'-]*|&")
_LABWARE_NEXT = lazy_re(r"\s+(?:the\s+|a\s+)?\d+\s*[- ]?\s*wells?\b", re.I)
_LEAD = lazy_re(
    r"^(?:(?:(?:the\s+)?(?:next|following)\s+(?:morning|day|afternoon|evening)|tomorrow|"
    r"in\s+the\s+(?:morning|afternoon|evening)),?\s+|"
    r"(?:step\s*)?\d+[.):]\s*|\(\w\)\s*|[a-z][.)]\s+|[ivx]{1,4}[.)]\s+|[-–•*]\s*|then,?\s+|next,?\s+|"
    r"(?:straight|right)\s+away,?\s+|at\s+once,?\s+|without\s+delay,?\s+)+",
    re.I,
)
"""What may stand before a clause's verb: a list mark, "then", "next", when in the run ("Next
morning add ...", "The following day, aspirate ...") and the adverbs of two or three words
that say "at once" ("Straight away add ...", "Right away, add ...")."""


def _words(text: str) -> list[re.Match]:
    return list(_WORD.finditer(text))


def is_imperative(words: list[str], index: int) -> bool:
    """False when the verb-like word at ``index`` is a noun ("Wash buffer is ...")."""
    if index + 1 >= len(words):
        return True
    word = lemma(words[index]) or words[index].lower()
    follower = words[index + 1].lower()
    if any(w.lower() in _COPULAS for w in words[index + 1:index + 4]):
        return False
    if words[index].lower().endswith("s") and word != words[index].lower() and \
            follower in _PLURAL_NOUN_FOLLOWERS:
        return False  # "aliquots at -80 °C", "washes of the plate": a plural noun, no verb
    if follower in {"well", "wells"}:
        return word in _WELL_OBJECT_VERBS or word in {"add", "pipette", "dispense"}
    if word in _LIQUID_HANDLING_VERBS:
        return True  # "Add buffer", "Remove media": these verbs make no compound nouns
    return follower not in NOUN_FOLLOWERS


@short_text_cache()
def clause_verb(clause: str) -> VerbHit | None:
    """Find the verb that starts ``clause`` (after markers, adverbs and a subject)."""
    return _clause_verb(clause)


def _clause_verb(clause: str) -> VerbHit | None:
    lead = _LEAD.match(clause)
    offset = lead.end() if lead else 0
    subject = _SUBJECTS.match(clause[offset:])
    form = "imperative"
    if subject:
        offset += subject.end()
        form = "subject"
    # the verb is among the first four words; is_imperative looks three words further
    words = list(itertools.islice(_WORD.finditer(clause, offset), 8))
    texts = [w.group(0) for w in words]
    offset = 0  # the matches hold offsets into the whole clause
    for index, match in enumerate(words[:4]):
        word = match.group(0)
        if word.lower() in ADVERBS:
            continue
        low = word.lower()
        if low in NOMINALS:
            nxt = index + 2 if clause.startswith("/", offset + match.end()) else index + 1
            follower = texts[nxt].lower() if nxt < len(texts) else ""  # ("Blocking/assay
            after = clause[offset + match.end():offset + match.end() + 2]  # buffer": its noun)
            plate_object = _OF_THE_PLATE.match(clause, match.end())
            if follower in _NOMINAL_NOUNS and not after.startswith(":") and not plate_object:
                break  # "Absorbance is read ...": a noun; the passive search below decides
            return VerbHit(lemma(NOMINALS[low]) or NOMINALS[low], offset + match.start(),
                           offset + match.end(), "nominal")
        if low.endswith("ing") and low not in ACTIONS and low not in MANUAL_VERBS:
            break  # a gerund label or a noun, not an instruction
        base = lemma(word) or fuzzy_lemma(word)
        if base == "top" and (index + 1 >= len(texts) or texts[index + 1].lower() != "up") or \
                base == "rest" and not _REST_TIME.match(clause, match.end()):
            base = None  # "top up" adds liquid, "top std" is no verb; "rest 1 min", not "rest of"
        if base is None or (low == "left" and _SIDE_NOUN.match(clause, match.end())) or (
                low != base and low.endswith("s") and base in ACTIONS
                and clause.startswith(":", match.end())
                and clause_verb(clause[match.end() + 1:]) is None):
            break  # ("Left pipette: 100 µL ...", "left side"; "seeds: fibrils ...": nouns)
        if low.endswith("ed") and low not in ACTIONS and low not in MANUAL_VERBS and \
                form != "subject":
            # "Added 100 µL", "Washed 3x" are lab-note verbs; "Blocked, coated plate" is not
            # (after a subject the past is the verb: "I seeded HEK293 at ...", "we added X")
            after = clause[offset + match.end():offset + match.end() + 30]
            if not re.match(r"\s+(?:\d|the\b|a\b|an\b|all\b|each\b|with\b|in\b|at\b|for\b|to\b|"
                            r"into\b|on\b|overnight\b|[xX×]\d|twice|three|four|five)", after):
                return None
        labware_next = _LABWARE_NEXT.match(clause, match.end())
        if not labware_next and not is_imperative(texts, index):
            # ("Put 96 well plate in the reader": "well" names the plate type); a noun that
            # looks like a verb may open a passive: "Stop Solution (50 µL) is added ..."
            break
        if base in {"pipette", "pipet"} and _PIPETTE_NOUN.match(clause, match.end()):
            return None  # "tiprack, pipette, and labware", "pipette tips": the instrument
        # "Remove plate sealer", "Tap out", "shake out" keep their particle for the builder
        return VerbHit(base, offset + match.start(), offset + match.end(), form)
    first = None
    # one search for a subordinating word, not one per passive over the text before it
    subordinate = subordinate_opener(clause)
    for passive in _PASSIVE.finditer(clause):
        if subordinate is not None and subordinate.end() <= passive.start() and \
                "," not in clause[subordinate.end():passive.start()]:
            # "... when the detection antibody is added": a condition, not the step ("After
            # the last step, the plate is incubated": the comma closes the condition)
            continue
        if _RELATIVE_BEFORE.search(clause, max(0, passive.start() - 8), passive.start()):
            continue  # "the plate that is kept on the deck": a relative clause, not the step
        if passive.group("modal") and not re.search(r"\d", clause[passive.end():]):
            continue  # "X must be dispensed with equal force": advice, no quantity to run
        first = first or passive
        base = lemma(passive.group("verb"))
        if base and base in ACTIONS:
            return VerbHit(base, passive.start("verb"), passive.end("verb"), "passive",
                           clause[:passive.start()].strip())
    if first is not None:
        # "Samples were diluted 1:100 and added to the plate": the second verb is the step
        rest = clause[first.end():]
        for joined in re.finditer(r"\band\s+(?:then\s+)?(?P<verb>[a-z]+ed)\b", rest):
            base = lemma(joined.group("verb"))
            if base and base in ACTIONS:
                start = first.end() + joined.start("verb")
                return VerbHit(base, start, first.end() + joined.end("verb"), "passive",
                               clause[:first.start()].strip())
    return None


def is_verb_start(text: str) -> bool:
    """True when ``text`` begins with a step or manual verb (used to split clauses)."""
    hit = clause_verb(text)
    return hit is not None and hit.form != "passive" and hit.start < 25
