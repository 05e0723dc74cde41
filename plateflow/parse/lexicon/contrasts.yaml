# Words that set a second fact against the first after a comma ("..., whereas the blanks
# received buffer"): no condition, so each half is a clause of its own (parse/contrasts.py).
# "while" is not here: "while shaking" says when.
contrast_words: [whereas, whilst by contrast, while by contrast, by contrast, in contrast]
