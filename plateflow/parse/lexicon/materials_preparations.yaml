# A line of a materials or reagents list that says how the user makes a liquid ("Working
# reagent (WR): 50 parts A + 1 part B, made fresh", "BSA standards 0-2000 ug/mL made in lysis
# buffer", "Dilute the conjugate 1:100 before use") is bench work: a MANUAL item, in the words
# of the text (plateflow/parse/materials_preparations.py). Lower case; a phrase matches across
# spaces.
participles: [made, made up, made fresh, freshly made, prepared, freshly prepared, diluted,
  dissolved, reconstituted, mixed, combined, thawed, aliquoted, filtered, warmed, equilibrated]
imperatives: [make, prepare, dilute, dissolve, reconstitute, mix, combine, thaw, aliquot,
  filter, warm, equilibrate, bring]
