"""Word orders that put a step's parts where the reader does not look for them.

* the destination between the verb and its liquid: "Add to each well, 100 µL of X and
  incubate ..." is "Add 100 µL of X to each well and incubate ...", and any comma-bounded
  insert there: "Pipette, in duplicate, 50 µL of X" is "Pipette 50 µL of X, in duplicate";
* a volume of liquid that is incubated in the wells: "Incubate 100 µL aliquots of the antigen
  in a 96-well plate overnight" puts the liquid in the wells, then waits;
* "start the reaction by adding 100 µL of X": the liquid is what is added;
* "read the plate after 5 minutes": the plate waits, then is read;
* "continue to incubate 45 min", "continue incubating": the verb continued is the step;
* "take 100 µL from row A and transfer it to row B": one transfer of that volume;
* robot texts: "User is prompted to move the plate to a microplate reader" is a read, and
  "place the working plate pre-loaded with samples (100 µL per sample)" puts the samples in
  the wells.
"""

from __future__ import annotations

import re

from plateflow.parse.clauses import _mask_parens
from plateflow.parse.gate import gated
from plateflow.parse.lazy import lazy_re
from plateflow.parse.numbers import NUMBER
from plateflow.parse.quantities import find_volumes
from plateflow.parse.verbs import ACTIONS, NOMINALS, lemma

_VOLUME = rf"{NUMBER}\s*(?:µ|μ|u|m)[lL]\b"
_VERB_THEN_DESTINATION = lazy_re(
    r"^\s*(?P<verb>add|dispense|pipette|pipet|load|transfer)\s+"
    r"(?P<dest>(?:to|into|in)\s+(?:each|all|every|the)\b[^.;:,]{0,60}?\bwells?"
    r"(?:\s+(?:of|in)\s+(?:columns?|rows?)\s+(?:[A-P]\d{0,2}|\d{1,2})"
    r"(?:\s*(?:-|–|to|and)\s*(?:[A-P]\d{0,2}|\d{1,2}))?)?)\s*,?\s+(?:also\s+)?"
    rf"(?P<rest>(?:(?:an?\s+)?(?:aliquots?\s+of\s+)?){_VOLUME}.*)$", re.I | re.S)
"""(the wells may name their column or row: "Pipette into the empty wells of column 12
50 µL of X", the word order of a Dutch or German procedure read in English)"""
_LIST_GOES_ON = lazy_re(r"\s*(?:of\s+|or\s+|and\s+(?!then\b))(?:the\s+)?[a-z]", re.I)
_LIQUID_END = lazy_re(r"\s*,|\s+(?:and|then|which|that|before|after|followed)\b", re.I)

_INCUBATED_VOLUME = lazy_re(
    rf"^\s*(?:(?:an?\s+)?aliquots?\s+of\s+)?(?P<volume>{_VOLUME})\s*(?:aliquots?\s+)?(?:of\s+)?"
    r"(?P<liquid>(?:(?!\b(?:in|into|on|at|for|overnight)\b)[^,;])+?)"
    r"(?=\s+(?:in|into|on|at|for|overnight)\b|\s*[,;]|\s*$)", re.I)
_IN_WELLS = lazy_re(r"\b(?:in|into)\s+(?:the\s+|each\s+|all\s+|a\s+|an\s+)?"
                       r"(?:[\w-]+\s+){0,4}?(?:wells?|(?:micro)?plates?|strips?)\b", re.I)

_BY_ADDING = lazy_re(
    r"^\s*(?:(?:now|then|immediately|next|first),?\s+)?"
    r"(?:(?:you|we)(?:['’]ll)?\s+(?:will\s+|should\s+|can\s+)?)?"  # "You'll start by adding"
    r"(?:(?:start|initiate|begin|trigger|develop)\s+(?:the\s+)?(?:\w+\s+){0,2}?"
    r"(?:reactions?|colou?r|signal|assay)\s+(?:immediately\s+)?|(?:start|begin)\s+(?!with\b)|"
    # "Start with 100 µL substrate mix": a volume after "with" is the liquid that starts it
    # ("start with the blanks" orders the work and adds nothing)
    rf"(?:start|begin|initiate|kick\s+off)\s+(?=with\s+{_VOLUME}))"
    r"(?:by\s+(?:adding|dispensing|pipetting|loading)|with|by\s+(?:the\s+)?addition\s+of)\s+"
    r"(?P<rest>.+)$", re.I | re.S)
"""(also "Start the reaction with 5 µL of X", "Initiate the reaction by the addition of X": the
liquid that starts it is added)"""


_INSERT = lazy_re(
    r"\b(?P<verb>[A-Za-z]{3,12}),[ \t]+(?P<insert>[^,;:.()\d\n][^,;:.()\n]{1,59}?),[ \t]+"
    r"(?P<rest>\d[^,;\n]*?)(?=[,;]|\.(?:\s|$)|\s+(?:and|then)\s|$)")
"""A step verb, a comma-bounded insert ("in duplicate", "to each well", "using a
multichannel pipette") and the object from its number to the end of its clause: the reader
takes a verb's object from the words after it, so the insert stood where the liquid is."""


def _move_insert(match: re.Match[str]) -> str:
    verb, insert, rest = match.group("verb", "insert", "rest")
    if verb.lower() not in ACTIONS or find_volumes(insert) or not find_volumes(rest[:24]):
        return match.group(0)
    return f"{verb} {rest}, {insert.strip()}"


def move_fronted_inserts(text: str) -> str:
    """``text`` with each "verb, insert, quantity ..." written "verb quantity ..., insert"."""
    return _INSERT.sub(_move_insert, text) if text.count(",") >= 2 else text


def verb_then_destination(text: str) -> str:
    """"Add to each well, 100 µL of X, which ..." -> "Add 100 µL of X to each well, which ..."."""
    match = _VERB_THEN_DESTINATION.match(text)
    if not match:
        return text
    rest = match.group("rest")
    return f"{match.group('verb')} {_with_place(rest, match.group('dest'))}"


_FRONTED_SOURCE = lazy_re(
    r"^\s*(?P<src>from\s+(?:the\s+)?(?:(?:wells?|columns?|cols?\.?|rows?)\s+)?"
    r"(?:[A-P]\d{1,2}|\d{1,2}|[A-P])(?:\s*(?:-|–|to|and|,)\s*(?:[A-P]\d{1,2}|\d{1,2}|[A-P]))*)"
    r"\s*,?\s+(?P<verb>[A-Za-z]+)\s+(?P<rest>\S.*)$", re.I | re.S)
"""A source fronted before its verb: "From column 11 aspirate the extra 5 µL ..."."""


def fronted_source_last(text: str) -> str:
    """"From column 11 aspirate the extra 5 µL and drop it in the trash" -> "aspirate the
    extra 5 µL from column 11 and drop it ...": read with the place first, the wells were
    the destination of a dispense of an unnamed liquid; after the object they are the wells
    the liquid leaves."""
    match = _FRONTED_SOURCE.match(text) if text[:5].lower() == "from " else None
    if match is None or ACTIONS.get(lemma(match.group("verb").lower()) or "") not in {
            "remove", "take", "transfer"}:
        return text
    return f"{match.group('verb')} {_with_place(match.group('rest'), match.group('src'))}"


def _with_place(rest: str, place: str) -> str:
    """``rest`` (an object, then maybe more) with ``place`` after the object's liquid, before
    a bracketed aside of it ("50 µL of X into the wells (Sigma, 1 µM final), followed by ...":
    the aside stays out of the liquid's name)."""
    masked = _mask_parens(rest)
    end = _LIQUID_END.search(masked)
    while end is not None and _LIST_GOES_ON.match(masked, end.end()) and "," in end.group(0):
        end = _LIQUID_END.search(masked, end.end())  # "of the standards, of the samples or X"
    cut = end.start() if end else len(rest.rstrip(" ."))
    head, tail = rest[:cut].rstrip(), rest[cut:].lstrip(" ")
    place = place[:1].lower() + place[1:]
    return f"{head} {place}{'' if tail[:1] in {'', ',', ';', '.'} else ' '}{tail}"


_PLACE_FIRST = lazy_re(
    r"^(?P<lead>\s*)(?:into|to|in)\s+[^,;:.()]{0,60}?\b(?:wells?|rows?|columns?|cols?)\b", re.I)
_PLACE_END = lazy_re(r"(?:\s*\([^()]{0,60}\))?(?=\s*,?\s+[a-z])", re.I)
_WHO_AND_VERB = lazy_re(
    r"\s*,?\s+(?P<who>(?:(?:we|i|you|they|one)\s+)?(?:(?:then|next|first|also|now|finally)"
    r"\s+)*)(?P<verb>[a-z]+)\b(?P<rest>.*)$", re.I | re.S)


def place_then_who(text: str) -> str:
    """ "Into the reaction wells (columns 1-10) we then added 50 µL of X, ..." -> "we then
    added 50 µL of X into the reaction wells (columns 1-10), ...", "In column 12 put 100 µL
    of medium only" -> "put 100 µL of medium only in column 12": a sentence that names the
    wells before who added what (or before its verb); the readers take the wells from after
    the liquid."""
    if text[:6].lstrip()[:2].lower() not in {"in", "to"}:
        return text  # (most sentences: no fronted place)
    fronted = _PLACE_FIRST.match(text)
    if fronted is None:
        return text
    # the place ends at the first word end after its noun (within 40 characters) where who
    # and a step verb follow: "In the columns 1 to 11, add ..." (not "... columns 1" + "to")
    for cut in [fronted.end()] + [m.end() for m in _WORD_END.finditer(
            text, fronted.end(), min(len(text), fronted.end() + 40))]:
        place_end = _PLACE_END.match(text, cut)
        said = _WHO_AND_VERB.match(text, place_end.end()) if place_end else None
        if said is not None and ACTIONS.get(lemma(said.group("verb")) or "") in _ADDING:
            rest = said.group("rest")
            if not find_volumes(rest[:30]):
                return text  # "In the wells we added the substrate": the readers' order serves
            place = text[len(fronted.group("lead")):place_end.end()]
            if not said.group("who").strip() and not _EXPLICIT.search(place):
                return text  # "To the inhibitor-control wells only, add ...": kept for the
                # readers of named groups (an imperative moves explicit wells only)
            if _EXPLICIT.search(place):  # "in columns 1 to 2" said after the liquid: "into"
                place = re.sub(r"^in\b", "into", place, flags=re.I)
            return f"{fronted.group('lead')}{said.group('who')}{said.group('verb')}" \
                   f"{_with_place(rest, place)}"
        if cut < len(text) and text[cut:cut + 2].lstrip()[:1] in {",", ";", "."}:
            break  # (the place ends at its comma)
    return text


_EXPLICIT = lazy_re(r"\b(?:rows?|columns?|cols?)\s+[A-P\d]|\b[A-P]\d{1,2}\b", re.I)
_ADDING = frozenset({"dispense", "place"})  # ("put 100 µL of X": a volume follows, checked)
_WORD_END = lazy_re(r"(?<=[\w)])(?=[\s,;]|$)")


def incubated_liquid(obj: str) -> str | None:
    """The liquid of "incubate 100 µL of X in the wells ...", or None for a plain wait.

    Only a volume that opens the object and a place in the wells or the plate make it an
    addition: "incubate 1 h at 37 °C" and "incubate the tubes with 100 µL" do not.
    """
    match = _INCUBATED_VOLUME.match(obj)
    if not match or not _IN_WELLS.search(_mask_parens(obj)):
        return None
    return f"{match.group('volume')} {match.group('liquid').strip()}"


_STARTED_BY = lazy_re(
    r"^\s*(?:the\s+)?(?:enzyme\s+|colou?r\s+)?(?:reactions?|assays?)\s+(?:was|were|is|are)\s+"
    r"(?:then\s+)?(?:started|initiated|begun|triggered)\s+"
    r"(?:(?P<place>(?:in|into|to)\s+(?:the\s+)?(?:wells?|columns?|rows?)\b[^,;]{0,40}?)\s+)?"
    r"(?:by\s+(?:adding|dispensing|pipetting)|by\s+(?:the\s+)?addition\s+of|with)\s+"
    r"(?P<rest>.+)$", re.I | re.S)
"""The same in a methods section's passive: "Reactions were started by adding 25 µL of X",
"the reaction was started in columns 3-12 by adding 50 µL of X" (its wells before "by")."""


_STARTS = gated(r"start|initiat|begin|begun|trigger|develop|kick",
                ("start", "initiat", "begin", "begun", "trigger", "develop", "kick"), re.I)
"""A word each of the two patterns needs: the cheap test first."""


def by_adding(text: str) -> str:
    """"Initiate the reaction by adding 100 µL of X to the wells" -> "Add 100 µL of X to ...";
    and a category before a list of what is added ("Detection reagents were added in order:
    5 µL of X followed by 5 µL of Y") -> "Add 5 µL of X followed by 5 µL of Y"."""
    if ":" in text and (listed := _CATEGORY_LIST.match(text)) and \
            not find_volumes(listed.group("head")):
        head = listed.group("head")
        if not _PLACE_WORD.search(head):
            return f"Add {listed.group('items')}"
        fronted = _FRONTED_PLACE.match(head)
        if fronted:  # "Add to the blank wells: 50 µL of buffer"
            items = listed.group("items").rstrip(" .")
            return f"{fronted.group('verb')} {items} {fronted.group('dest')}."
    if not _STARTS.search(text):
        return text  # (most clauses: no word that starts anything)
    if "; " in text:  # "Add X to the standard wells; the reaction was started ... by adding Y"
        head, _, tail = text.rpartition("; ")
        if _STARTED_BY.match(tail):
            return f"{head}; {by_adding(tail)}"
    match = _BY_ADDING.match(text) or _STARTED_BY.match(text)
    if match and "place" in match.groupdict() and match.group("place"):
        return f"Add {match.group('rest').rstrip(' .')} {match.group('place')}."
    return f"Add {match.group('rest')}" if match else text


_CATEGORY_LIST = lazy_re(
    r"^(?P<head>\s*(?:(?:then|now|next|finally),?\s+)?(?:add|dispense|pipett?e|pipet)\b[^:()\[\]]*|"
    r"[^:()\[\]]*?\b(?:was|were|is|are)\s+(?:then\s+|next\s+|finally\s+)?(?:added|dispensed|"
    r"pipett?ed)\b[^:()\[\]]*):\s*"
    rf"(?P<items>{_VOLUME}.*)$", re.I | re.S)
"""An addition whose object is a category and whose liquids follow a colon, each with its
volume: the liquids are the objects ("Add the detection reagents in this order: ...")."""
_FRONTED_PLACE = lazy_re(r"^\s*(?P<verb>add|dispense|pipett?e|pipet)\s+"
                         r"(?P<dest>(?:to|into|in)\b[^:]*?)\s*$", re.I)
_PLACE_WORD = lazy_re(r"\b(?:wells?|rows?|columns?|plates?|[A-P]\d{1,2})\b", re.I)
"""A head that says where ("Add to the blank wells: 50 µL of X") keeps its words."""


_AFTER_WAIT = lazy_re(
    r"\bafter\s+(?:an?\s+(?:further|additional)\s+|another\s+|exactly\s+)?"
    rf"(?P<wait>{NUMBER}\s*(?:-\s*{NUMBER}\s*)?(?:min(?:ute)?s?|h(?:ou)?rs?|h|sec(?:ond)?s?|s)\b)",
    re.I)


def wait_before(text: str) -> str | None:
    """The wait of "read the plate after 5 minutes" / "after 20 min, measure ...", or None.

    "Read within 30 min after adding the stop solution" is a deadline, not a wait: only a
    duration right after "after" counts.
    """
    match = _AFTER_WAIT.search(text)
    return match.group("wait") if match else None


_PROMPTED = lazy_re(
    r"^\s*(?:the\s+)?(?:user|operator|you)\s+(?:is|are|will\s+be|gets?)\s+(?:prompted|asked|"
    r"instructed|told|reminded)\s+to\s+(?P<rest>.+)$", re.I | re.S)
_TO_READER = lazy_re(
    r"^\s*(?:move|take|bring|carry|transfer|place|put|load)\s+(?:the\s+|your\s+)?"
    r"(?:[\w-]+\s+){0,3}?(?:micro)?plates?\s+(?:to|into|onto|in|on)\s+(?:a|the|your)\s+"
    r"(?:[\w-]+\s+){0,2}?(?:plate\s+)?(?:reader|luminometer|spectrophotometer|fluorometer)\b"
    r"(?P<rest>.*)$", re.I | re.S)
_TO_MODULE = lazy_re(
    r"^\s*(?:move|bring|carry|return|relocate)\s+(?:the\s+|your\s+)?(?:[\w-]+\s+){0,3}?"
    r"(?:micro)?plates?\s+(?:back\s+)?(?:to|onto|on)\s+(?:the\s+|a\s+)?(?:[\w-]+\s+){0,3}?"
    r"(?:modules?|slot\s*\d*|deck|magnets?|positions?|adapters?)\b", re.I)
_THEN = lazy_re(r",?\s+(?:and\s+)?then\s+(?P<rest>\S.*)$", re.I | re.S)
_PRELOADED = gated(
    r"\b(?:micro)?plates?\s*,?\s+(?:that\s+is\s+|already\s+)?(?:pre-?loaded|pre-?filled)\s+with\s+"
    r"(?P<what>(?:(?!\s(?:on|onto|in|into|at)\s+(?:the|a|an|slot)\b)[^,;.])+(?:\.\d[^,;.]*)*)",
    ("loaded", "filled"), re.I)


def reader_placement(text: str) -> bool:
    """The sentence puts the plate into the reader ("Put the plate into the reader and
    pre-warm it", "The user is prompted to move the plate to a plate reader")."""
    prompted = _PROMPTED.match(text)
    return bool(_TO_READER.match(prompted.group("rest") if prompted else text))


def robot_prompt(text: str) -> str:
    """What a robot text prompts the user to do, as an instruction of its own.

    "User is prompted to move the FINAL plate to a microplate reader" -> "Read the plate.";
    "... place the working plate pre-loaded with samples (100 µL per sample) ..." -> "Add
    100 µL of samples to each well." (the liquid already in the wells when the run starts).
    """
    prompted = _PROMPTED.match(text)
    if prompted:
        text = prompted.group("rest")
        text = text[:1].upper() + text[1:]
    if _TO_MODULE.match(text) and not re.search(r"\d\s*(?:min|h\b|hours?|s\b|sec|rpm)", text):
        # "Move the plate to the Heater-Shaker Module": where it stands, no step; what
        # follows it ("..., then add X") is a step of its own.
        then = _THEN.search(text)
        return then.group("rest")[:1].upper() + then.group("rest")[1:] if then else ""
    reader = _TO_READER.match(text)
    if reader:
        return f"Read the plate{reader.group('rest')}"
    loaded = _PRELOADED.search(text)
    if loaded:
        what = loaded.group("what")
        volumes = find_volumes(what)
        if volumes:
            rest = what[:volumes[0].start] + what[volumes[0].end:]
            liquid = re.sub(r"\s*\([^()]*\)|\s+", " ", rest)
            liquid = re.sub(r"^\s*(?:of\s+)|\s*\(\s*\)|\s*(?:per\s+\w+)\s*$", "", liquid).strip()
            return f"Add {volumes[0].text} of {liquid} to each well."
    return text


_FOR_EACH_WELL = lazy_re(
    r"^\s*for\s+(?:each|every|all(?:\s+the)?)\s+wells?\b(?P<who>[^,]{0,120}?(?:\([^()]*\))?"
    r"[^,(]{0,40}),\s*(?P<rest>(?:add|pipette|pipet|dispense|load|transfer)\b.+)$", re.I | re.S)


def for_each_well(text: str) -> str:
    """"For each well that is going to be used (standards and samples), pipette 200 µL of X"
    -> "pipette 200 µL of X to each well that is going to be used (...)"."""
    match = _FOR_EACH_WELL.match(text)
    if not match:
        return text
    rest = match.group("rest").rstrip(" .")
    return f"{rest} to each well{match.group('who')}."


_TAKE_THEN_IT = lazy_re(
    # the verbs as an instruction gives them and as a robot's run summary tells them ("the
    # pod aspirates 20 µL ... and dispenses it"; "we took 50 µL ... and put it")
    r"\b(?:take|takes|took|remove[sd]?|withdr[ae]ws?|withdrawn|aspirate[sd]?|draw(?:s|n)?"
    r"(?:\s+up)?|drew(?:\s+up)?|pick(?:s|ed)?\s+up|pipette[sd]?)\s+"
    rf"(?P<volume>{_VOLUME}|\d[\d.,]*\s*microlit\w*)\s+"
    # "20 µL of LB from the reservoir": the liquid, then where it is drawn from
    r"(?:of\s+(?P<liquid>[^,;]{1,40}?)\s+(?=from\s|out\s+of\s))?"
    r"(?:out\s+)?(?:of|from)\s+(?P<source>[^,;]{1,60}?)\s*(?:,\s*(?:and\s+)?|\s+and\s+)"
    r"(?:then\s+)?(?:transfer(?:s|red)?|puts?|move[sd]?|add(?:s|ed)?|dispense[sd]?|place[sd]?|"
    r"pipette[sd]?|expel(?:s|led)?|deliver(?:s|ed)?|release[sd]?)\s+"
    r"(?:it|them|this|that)\s+(?:all\s+|both\s+)?(?:in|into|to|onto)\b", re.I)
"""A volume taken up and then moved by a pronoun, in one clause or two ("take 100 µL out of
column 1, put it into column 2"): the pronoun's volume is the transfer's, and a liquid named
with it ("20 µL of LB from the reservoir") is what the transfer moves."""


def take_then_transfer(text: str) -> str:
    """"take 100 µL from row A and transfer it to row B" -> "transfer 100 µL from row A to row
    B"; "Take 50 µL out of A1, put it into B1" -> "transfer 50 µL from A1 to B1". Read clause
    by clause the pick-up went nowhere and "put it into B1" had no liquid."""
    if " it " not in text and " them " not in text and " this " not in text \
            and " that " not in text:
        return text
    def transfer(m: re.Match[str]) -> str:
        what = f"{m.group('volume')} of {m.group('liquid')}" if m.group("liquid") else \
            m.group("volume")
        taken = m.group(0).split()[0].lower()  # the first verb's person and tense, kept
        verb = "transferred" if taken.endswith("ed") or taken in {"took", "drew", "withdrew"} \
            else "transfers" if taken.endswith("s") else "transfer"
        return f"{verb} {what} from {m.group('source')} to"

    return _TAKE_THEN_IT.sub(transfer, text)


_CONTINUED = lazy_re(
    r"\b(?P<c>continue|keep)\s+(?:on\s+)?(?:to\s+|with\s+)?(?:the\s+)?(?P<verb>[a-z]+)\b", re.I)


def continued_action(text: str) -> str:
    """"continue to incubate 45 min", "continue incubate 45 min", "keep shaking for 5 min",
    "continue the incubation for 1 h": the action continued is the step ("continue" alone
    is no plate work, so the wait was lost)."""
    if "ontinue" not in text and "eep" not in text:
        return text

    def verb(match: re.Match[str]) -> str:
        word = match.group("verb").lower()
        base = NOMINALS.get(word) or lemma(word)  # "the incubation", "shaking"
        if base is None or ACTIONS.get(base) not in {"incubate", "shake", "mix", "wash",
                                                        "agitate"}:
            return match.group(0)
        return base if match.group("c")[:1].islower() else base.capitalize()

    return _CONTINUED.sub(verb, text)
