# "Add X, shake briefly, incubate 15 min": a shake that says it is short is a mix of its own
# before the wait, not shaking during the wait (parse/incubation.py). `words` say a shake is
# short; lower case, a phrase matches across spaces.
words: [briefly, brief, a few seconds, few seconds, momentarily, a moment, quick, short,
        shortly]
