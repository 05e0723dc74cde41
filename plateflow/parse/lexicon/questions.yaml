# A sentence that asks ("Can I wash 5 times instead of 3?", "Why do we incubate at 37 °C?",
# "Q: Should the plate be shaken?") is no instruction: a FAQ, a chat thread or a teaching
# handout asks it and the answer (or the procedure) says what to do. A question is a
# sentence that ends with "?" and opens with one of these words (after a "Q:"/"Q3." label),
# or opens with an inverted question mark. Lower case; per language.
labels: ["q", "question", "frage", "pregunta", "domanda"]
openers:
  en: [can, could, should, shall, do, does, did, is, are, was, were, will, would, may, might,
       must, have, has, had, what, why, how, when, where, which, who, whose, whom, am]
  de: [kann, können, soll, sollte, sollen, muss, müssen, darf, ist, sind, wie, warum, wann,
       was, wo, welche, welcher, welches, gibt]
  fr: [peut-on, puis-je, peut, dois-je, doit-on, faut-il, est-ce, pourquoi, comment, quand,
       quel, quelle, quels, quelles, où, combien]
  es: [puedo, puede, debo, debe, es, hay, por, cómo, cuándo, cuál, qué, dónde, cuánto]
  it: [posso, può, devo, deve, è, perché, come, quando, quale, quali, dove, quanto]
# The label of an answer to a labelled question ("Q: Then the standards?" / "A: 10 µL each"),
# and the reply words an answer may open with before its instruction ("Yes, dilute them ...",
# "Right, 10 µL each"): neither is the instruction. Lower case.
answer_labels: ["a", "answer", "antwort", "respuesta", "risposta", "réponse"]
replies: ["yes", "no", "right", "ok", "okay", "sure", "exactly", "correct", "yep", "yeah",
          "good question", "ja", "oui", "sí", "si"]
# Words that open a labelled question before what it asks about ("Q: And the substrate?",
# "Q: Then standards and samples?", "Q: What about the blanks?").
topic_openers: ["and then", "and", "then", "so", "what about", "how about", "and the", "the"]
