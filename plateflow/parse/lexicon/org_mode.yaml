# An Org-mode file ("* TODO Plate run", "** DONE 1) 40 ul enzyme into every well"): the
# words that mark a heading's state (plateflow/parse/org_mode.py). A file may name its own
# in a "#+TODO: TODO WAIT | DONE" line; these are Org's default and the common ones.
keywords: [TODO, DONE, NEXT, WAIT, WAITING, HOLD, STARTED, DOING, CANCELLED, CANCELED, SKIP]
# Lines that say when, not what: a heading's planning line and a logged clock.
planning: [SCHEDULED, DEADLINE, CLOSED, CLOCK]
