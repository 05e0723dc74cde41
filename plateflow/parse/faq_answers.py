"""A FAQ whose answers are the steps: the question says the action, the answer the quantities.

"5. How do I wash?" over "3 times with 300 µl PBS-T", "12. What do I read?" over "450 nm with
620 nm reference", "9. How many washes after the antibody?" over "Five, 300 µl each", "7. Do I
wash after blocking?" over "Yes - same as question 5".  The question is a note (it asks; see
:mod:`.questions`) and its answer, read alone, has no verb: "3 times with 300 µl" read as an
addition of "times with", "450 nm with ..." as nothing, "same as question 5" as nothing.
:func:`faq_answers_with_verbs` gives such an answer the verb of its question's action
(``lexicon/faq_answers.yaml``): "Wash 3 times with 300 µl PBS-T"; a count answers a "how
many" question as the action's count ("Wash Five times, 300 µl each"); a reference to an
earlier question is a reference to that numbered step ("Wash as in step 5").  An answer that
refuses ("No - ...") or opens with a verb of its own is left as written.  Each answer keeps
its line.
"""

from __future__ import annotations

import re
from functools import cache

from plateflow.parse.lazy import lazy_re
from plateflow.parse.lexicons import lexicon
from plateflow.parse.numbers import WORD_NUMBERS
from plateflow.parse.questions import is_question
from plateflow.parse.verbs import is_verb_start

_ANSWER_LABEL = lazy_re(r"^(?P<lead>\s*(?:(?:a|answer)\s*\d{0,3}\s*[:.)]\s*)?)(?P<body>\S.*)$",
                        re.I)
_REPLY = lazy_re(r"^(?P<reply>(?:yes|yeah|yep|sure|right|correct|ok|okay)\b\s*[-–—,.:;!]*\s*)",
                 re.I)
_WORD = lazy_re(r"[a-z']+")


@cache
def _tables() -> tuple[dict[str, str], tuple[str, ...], dict[str, str], re.Pattern[str]]:
    data = lexicon("faq_answers.yaml")
    actions = {str(w): str(verb) for verb, words in data["actions"].items() for w in words}
    refusal = "|".join(map(re.escape, sorted(data["refusals"], key=len, reverse=True)))
    return (actions, tuple(data["count_openers"]), dict(data["references"]),
            re.compile(rf"^(?:{refusal})\b", re.I))


@cache
def _noun_phrase_words() -> tuple[frozenset[str], frozenset[str]]:
    data = lexicon("faq_answers.yaml")["compound_nouns"]
    return frozenset(data["determiners"]), frozenset(data["modifiers"])


def _question_verbs(question: str) -> list[str]:
    """The actions ``question`` asks about, in its order. An action word that ends a
    compound noun ("the luciferase mix", "a master mix": a determiner, then a noun before
    it) names a liquid, not the action ("the final wash", "the second read" still do)."""
    actions = _tables()[0]
    determiners, modifiers = _noun_phrase_words()
    words = _WORD.findall(question.lower())
    return [actions[w] for i, w in enumerate(words) if w in actions and not (
        i >= 2 and words[i - 2] in determiners and words[i - 1] not in actions
        and words[i - 1] not in modifiers and len(words[i - 1]) > 2)]


def _count_word(body: str) -> re.Match[str] | None:
    """The number an answer opens with ("5", "Five", "twelve"), its match."""
    match = re.match(r"(\d{1,2}|[A-Za-z]+(?:-[a-z]+)?)(?=\s*(?:[,.;:]|$|\s+(?!times\b|x\b)))",
                     body)
    if match and (match.group(1).isdigit() or match.group(1).lower() in WORD_NUMBERS) and \
            match.group(1).lower() not in {"a", "an", "another", "half"}:
        return match
    return None


def _answer(question: str, answer: str) -> str:
    """``answer`` with the verb of ``question``'s action, or as it is (see the module)."""
    _, count_openers, references, refusal = _tables()
    verbs = _question_verbs(question)
    if not verbs:
        return answer
    label = _ANSWER_LABEL.match(answer)
    if label is None:
        return answer
    lead, body = label.group("lead"), label.group("body")
    if refusal.match(body):
        return answer
    reply = _REPLY.match(body)
    if reply:  # "Yes - same as question 5": the reply is no part of the instruction
        body = body[reply.end():]
    if not body or is_verb_start(body):
        return answer
    verb = verbs[0].capitalize()
    for phrase, replacement in references.items():
        found = re.match(rf"(?:the\s+)?{re.escape(phrase)}\b", body, re.I)
        if found:
            return f"{lead}{verb} {replacement}{body[found.end():]}"
    asked = f" {' '.join(_WORD.findall(question.lower()))} "
    asks_count = any(f" {opener} " in asked for opener in count_openers)
    count = _count_word(body) if asks_count else None
    if count:
        return f"{lead}{verb} {count.group(1)} times{body[count.end():]}"
    return f"{lead}{verb} {body}"


def faq_answers_with_verbs(text: str) -> str:
    """``text`` with each FAQ answer that lacks a verb given its question's (see the module);
    a text without a question line is returned unchanged."""
    if "?" not in text:
        return text
    lines = text.split("\n")
    changed = False
    for index, line in enumerate(lines):
        if not line.rstrip().endswith("?") or not is_question(
                re.sub(r"^\s*(?:\d{1,3}[.)]|[-*•])\s*", "", line)):
            continue
        following = next((k for k in range(index + 1, min(index + 3, len(lines)))
                          if lines[k].strip()), None)
        if following is None or lines[following].rstrip().endswith("?"):
            continue
        new = _answer(line, lines[following])
        if new != lines[following]:
            lines[following], changed = new, True
    return "\n".join(lines) if changed else text
