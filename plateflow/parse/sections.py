"""Section headings: whether the text under a heading holds plate steps, preparation or none."""

from __future__ import annotations

import re
from functools import lru_cache

from plateflow.parse.lazy import lazy_re

_SECTION_NONE = lazy_re(
    r"\b(?:background|introduction|summary|principle|data\s+analysis|calculations?|"
    r"calcs?|results|interpretation|troubleshooting|storage|precautions|safety|limitations|"
    r"performance|specificity|sensitivity|expected\s+values|warranty|disclaimer|kit\s+contents|"
    r"materials|equipment|requirements|reagents\s+provided|components|abstract|intended\s+use|"
    r"typical\s+data|standard\s+curve\s+example|technical\s+hints|you\s+(?:will\s+)?need|"
    r"what\s+you\s+need|needed|guidelines?|overview|notes?|comments?|tips?|^reagents?\b|"
    r"^kit\s+reagents|consumables|supplies|labware|^pipettes?$|deck\s+(?:setup|layout|map)|^deck$|"
    r"^(?:deck|robot|instrument)\s+(?:slots?|positions?|configuration)|"
    r"stability|explanation|\brequire[sd]?\b|recommended\s+controls|^controls?$|"
    r"acknowledge?ments?|remarks?|warnings?|"
    # the same headings in German, French, Spanish, Italian, Portuguese, Dutch, Swedish,
    # Polish and Czech kit texts
    r"zweck|hintergrund|prinzip|materialien|material|literatur|auswertung|ergebnisse|"
    r"hinweise|lagerung|principe|matériel|résultats|calculs?|conservation|"
    r"compte[\s-]rendu|exploitation|informe|análisis|relazione|analisi|"
    r"fundamento|principio|materiales|resultados|cálculos?|almacenamiento|"
    r"materiale|materiali|risultati|calcoli|conservazione|avvertenze|"
    r"materiais|princípio|armazenamento|conservação|precauções|advertências|"
    r"benodigdheden|materialen|opmerkingen|achtergrond|resultaten|berekening(?:en)?|"
    r"bakgrund|princip|resultat|beräkning(?:ar)?|förvaring|säkerhet|anmärkningar|"
    r"wyniki|zasada|obliczenia|interpretacja|przechowywanie|ostrzeżenia|uwagi|materiały|"
    r"środki\s+ostrożności|piśmiennictwo|"
    r"vyhodnocení|výsledky|výpočty?|interpretace|skladování|uchovávání|"
    r"upozornění|poznámky|varování|bezpečnostní\s+opatření|materiály?|literatura|"
    # a document's history and a FAQ: what changed and what people ask, not the run
    r"revision\s+history|revisions|(?:document|version|change|amendment)\s+(?:history|log|record)|"
    r"changelog|faqs?|frequently\s+asked|questions\s+(?:and|&)\s+answers|q\s*&\s*a|"
    # a worksheet's questions to the student ("Part C - Questions", "Pre-lab questions")
    r"^(?:study\s+|review\s+|pre-?lab\s+|post-?lab\s+|discussion\s+)?questions$|"
    r"bibliography|literature\s+cited|further\s+reading)\b",
    re.I,
)
_BIBLIOGRAPHY = lazy_re(
    r"^(?:[\d.]+\s*)?(?:key\s+|selected\s+|further\s+|cited\s+)?"
    r"(?:references?|références|referencias|referências|literaturverzeichnis|bibliografia)"
    r"(?:\s+(?:cited|(?:and|&)\s+(?:further\s+reading|notes|links)))?\s*:?\s*$|^literature\b",
    re.I,
)
"""A bibliography is headed by the word itself ("References", "7. Selected references");
"Nitrite Standard Reference Curve" or "Reference Standard Dilutions" head plate work."""
_COMPOSITION = lazy_re(r"\b(?:contains?|consists?\s+of|is\s+made\s+(?:up\s+)?of)\b", re.I)
"""A lead-in that describes what a reaction holds, not what to do."""
_SECTION_OFF_PLATE = lazy_re(
    r"\bbefore\s+you\s+(?:start|begin)\b|\boff[-\s]?(?:deck|plate)\b|\bbefore\s+the\s+(?:run|robot)\b|\bcell\s+count|\bcounting\b|\btrypsin|\bpassag|"
    r"\bharvest(?:ing)?\s+(?:the\s+)?cells\b|\bthaw(?:ing)?\s+(?:the\s+)?cells\b",
    re.I,
)
"""Sections whose work never touches the assay plate: planning advice, cell counting, what a
liquid-handler method leaves to a person ("Off-deck, before the run (human):"), the
reaction run in tubes before the plate ("Off-plate (screw-cap tubes)")."""
_SECTION_MATERIALS = lazy_re(
    r"materials|equipment|requirements|reagents?|components|kit\s+contents|you\s+(?:will\s+)?need|"
    r"needed|consumables|supplies|labware|solutions|pipettes?|instruments?|hardware", re.I)
_SECTION_MANUAL = lazy_re(
    r"(?:\b(?:reagent|standard|sample|buffer|solution|antibody|substrate|control)s?\s+"
    r"(?:and\s+\w+\s+)?prep|\bprep\w*\s+of\s+(?:the\s+)?(?:reagents?|standards?|samples?|buffers?|"
    r"solutions?|antibod\w+|working)|\bbefore\s+you\s+begin|^manual$|\bdilution\s+of\b|"
    r"\breconstitution\b|^prep\w*\b|^before$|^day\s+before$|^the\s+day\s+before$|"
    r"^bench\s+(?:prep\w*|work)\b|"
    r"\brecipes?\b|\bratios\b|\bmixing\s+table\b|"
    r"^(?:vorbereitung(?:en)?|probenvorbereitung|préparations?|preparaci[oó]n(?:es)?|"
    r"preparazion[ei]|preparo|prepara(?:ção|ções)|voorbereiding(?:en)?|bereiding|"
    r"förberedelser?|beredning|przygotowanie|příprava)\b|"
    # a heading that only names liquids to make: "Solutions (make fresh)", "Working buffers:"
    r"^(?:(?:working|stock|reagent)\s+)?(?:solutions?|buffers?)(?:\s+(?:and|&)\s+"
    r"(?:solutions?|buffers?|reagents?))?\s*(?:\(|:|$))",
    re.I,
)


_REMARK = lazy_re(r"\s*\([^()]*\)")
"""A heading's bracketed remark ("At the plate (UV plate, half-area not needed)"): it says how,
not what the section is, so its words ("needed", "notes") do not make the section one without
steps; a heading that is all remark ("(Notes)") is read whole."""


_PART_LABEL = lazy_re(r"^(?:part|section|stage|phase|session|module|exercise|activity|task|"
                      r"experiment)\s+(?:[A-Z]|\d{1,2}|[IVX]{1,4})\s*[-–—:.)]\s*(?=\w)", re.I)
"""The label of a labelled part ("Part A - ", "Section 2: "): the words after it name it."""


@lru_cache(maxsize=1024)
def section_kind(heading: str) -> str:
    """``none`` (no steps: background, storage ...), ``manual`` (preparation) or ``normal``."""
    if not heading:
        return "normal"
    head = _PART_LABEL.sub("", heading.strip()) or heading.strip()  # "Part A - Preparing ..."
    if head.upper().startswith("MANUAL"):
        return "manual_tag"  # the <MANUAL> part of a tagged text: all user work
    if head.upper().startswith(("INSTRUMENT", "KIT_TITLE")):
        return "normal"
    if _SECTION_OFF_PLATE.search(head):
        return "manual_tag"
    if _SECTION_MANUAL.search(head):
        return "manual"
    if re.fullmatch(r"(?:time\s+estimates?|estimated\s+(?:run\s*)?time|run\s*time|"
                    r"(?:total\s+)?duration)\s*:?", head, re.I):
        return "none"  # "Time Estimate: 16 hours": how long the run takes, not a wait
    if _COMPOSITION.search(head):
        return "none"  # "Each reaction contains (per well):" lists what is in a well
    if _BIBLIOGRAPHY.search(head):
        return "none"
    if _SECTION_NONE.search(_REMARK.sub(" ", head).strip() or head) and not re.search(
            r"procedure|protocol|steps|method|workflow", head, re.I):
        return "none"
    return "normal"


_NOTES = lazy_re(r"^\W*(?:(?:general|technical|important|practical)\s+)?"
                 r"(?:notes?|tips?|hints?|remarks?|comments?)\W*$", re.I)


def is_notes_heading(heading: str) -> bool:
    """A heading over the person's notes ("Notes", "Technical hints"): no plate steps under
    it, but each line is listed for the person, so that nothing it says is dropped."""
    return bool(heading) and bool(_NOTES.match(heading))


_LEAD_LABEL = lazy_re(r"^[\s>]*(?P<label>[A-Za-z][\w ()/,-]{2,40}?)\s*:\s+(?=\S)")


def preparation_label(line: str) -> str:
    """The label that opens a paragraph and makes it preparation ("Bench prep: keep GVB++
    on ice. Wash the erythrocytes twice ..."), or "": the paragraph is bench work, as under
    a heading of that name, and the next paragraph is not."""
    match = _LEAD_LABEL.match(line)
    if match is None:
        return ""
    label = match.group("label").strip()
    return label if section_kind(label) in {"manual", "manual_tag"} else ""
