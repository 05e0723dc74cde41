# A two-column SOP (the instruction on the left, a remark on the right) flattened into text
# keeps its header line, "Step | Note", and writes each row as "left half | right half"
# (parse/note_columns.py). The header's left cell is one of `step_words`, its right cell one of
# `note_words`: only such a header makes the right halves remarks.
step_words: [step, steps, procedure, action, actions, instruction, instructions, what, task,
             "what to do", stap, handeling, schritt, arbeitsschritt, étape, paso, passo, passaggio]
note_words: [note, notes, comment, comments, remark, remarks, why, reason, rationale,
             explanation, hint, hints, tip, tips, "notes/why", opmerking, opmerkingen,
             hinweis, bemerkung, anmerkung, remarque, nota, notas, commento]
