# A text that says what its square brackets hold (parse/bracket_remarks.py): "[brackets] =
# deviation from the plan", "text in square brackets: what the SOP says", "values in [ ] are
# the planned ones". A legend is a line that names brackets (one of `bracket_words`, lower
# case) and one of `remark_words`: then every bracketed passage of the text is that remark,
# no instruction, and is read as blank.
bracket_words: ["[brackets]", "[ ]", "[]", "square brackets", "brackets", "in brackets",
                "bracketed"]
remark_words: [deviation, deviations, deviated, plan, planned, sop, original, originally,
               remark, remarks, comment, comments, why, reason, reasons, instead, changed,
               changes, intended, protocol said, should have]
