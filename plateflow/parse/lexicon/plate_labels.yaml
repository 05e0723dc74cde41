# A plate named as a label before a verb with no object: "cell plate: discard, or keep for
# CTG", "Assay plate: seal and incubate". The plate is that verb's object
# (plateflow/parse/label_objects.py). Lower case.
#
# plate_nouns: the label's last word names a plate with one of these ("Sample wells: ..."
# labels wells, whose verb is read as written).
plate_nouns: [plate, plates, microplate, microplates, microtiter plate, microtitre plate]
# no_object: what may follow a verb that has no object of its own (besides a comma, a bracket
# or the end): a conjunction, an adverb or a preposition ("discard after reading", "keep at
# 4 C", "seal and incubate").
no_object: [
  or, and, then, after, when, if, once, unless, until, at, in, into, to, for, "on", immediately,
  afterwards, afterward, now, later, promptly, properly, appropriately, as, according,
]
