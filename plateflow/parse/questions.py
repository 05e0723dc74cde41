"""Questions are not instructions: "Can I incubate 2 h instead?" asks, the answer tells.

The words are data (``lexicon/questions.yaml``). The segmenter marks a question as a note
(no step is read from it) and source accounting (``plateflow.validate.accounting``) does not
ask a step of it, so a FAQ or a chat thread's questions neither make steps nor warnings.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import compile_started as re_compile  # first characters, on disk
from plateflow.parse.lexicons import lexicon
from plateflow.parse.verbs import is_verb_start


@cache
def _question() -> re.Pattern[str]:
    data = lexicon("questions.yaml")
    words = sorted({w for group in data["openers"].values() for w in group},
                   key=lambda w: (-len(w), w))
    labels = sorted(data["labels"], key=lambda w: (-len(w), w))
    label = r"(?:(?:" + "|".join(map(re.escape, labels)) + r")\s*\d{0,3}\s*[:.)]\s*)?"
    return re_compile(r"^[\s\-*•>#\d.)(]*" + label + r"(?:¿|(?:" + "|".join(
        map(re.escape, words)) + r")(?![\w-]))", re.I)


def is_question(sentence: str) -> bool:
    """True for a sentence that asks: it ends with "?" (closing quotes and brackets aside)
    and opens with a question word of the table or a question's label ("Q: Then the
    standards?"), or it opens with "¿"."""
    body = sentence.rstrip(" \t\"'”’)]*_")
    if not body.endswith("?"):
        return False
    return bool(_question().match(body) or _labels()["question"].match(body))


@cache
def _labels() -> dict[str, re.Pattern[str]]:
    data = lexicon("questions.yaml")

    def alternation(key: str) -> str:
        return "|".join(map(re.escape, sorted(data[key], key=lambda w: (-len(w), w))))

    return {
        "question": re.compile(rf"^\s*(?:{alternation('labels')})\s*\d{{0,3}}\s*[:.)]\s*", re.I),
        "answer": re.compile(rf"^\s*(?:{alternation('answer_labels')})\s*\d{{0,3}}\s*:\s*", re.I),
        "reply": re.compile(rf"^(?:{alternation('replies')})\s*[,.!;]\s*(?=\S)", re.I),
        "opener": re.compile(rf"^(?:(?:{alternation('topic_openers')})\s+)+", re.I),
    }


def has_labelled_questions(text: str) -> bool:
    """True when ``text`` asks in labelled questions ("Q: ...?") and so answers in "A: ..."."""
    return bool(re.search(r"(?im)^\s*(?:q|question)\s*\d{0,3}\s*[:.)].*\?\s*$", text))


def answer_body(sentence: str) -> str:
    """The instruction of an answer, without its label and its reply ("A: Right, 10 µL each"
    -> "10 µL each"); any other sentence as it is."""
    labels = _labels()
    label = labels["answer"].match(sentence)
    if label is None:
        return sentence
    body = sentence[label.end():]
    reply = labels["reply"].match(body)
    return body[reply.end():] if reply else body


def question_topic(sentence: str) -> str:
    """What a labelled question without a verb asks about ("Q: Then standards and samples?"
    -> "standards and samples", "Q: And the substrate - the hairpin oligo?" -> "substrate"),
    or "" for a sentence that is none (a question that asks something of a verb)."""
    labels = _labels()
    label = labels["question"].match(sentence)
    body = sentence.rstrip(" \t\"'”’)]*_")
    if label is None or not body.endswith("?"):
        return ""
    body = body[label.end():].rstrip("?").strip()
    body = body[labels["opener"].match(body).end():] if labels["opener"].match(body) else body
    body = re.split(r"\s+[-–—]\s+|[,;:(]", body)[0].strip()
    if not body or _question().match(body) or len(body.split()) > 5 or is_verb_start(
            body.lower()) or re.search(r"\b(?:is|are|was|were|do|does|did)\b", body, re.I):
        return ""  # "How long do I incubate?": it asks of a step, it names no liquid
    return body
