# A LIMS worksheet or worklist print (parse/worksheet_tables.py): a header line names a step
# column first and an instruction column, space-aligned: "STEP  FIELD CODES  INSTRUCTION",
# "STEP  INSTRUCTION  VALUE / LIMIT  INIT  TIME". Lower case; a header cell is matched whole.
step_columns: [step, steps, "step no", "step no.", "no", "no.", "#", id, "step id", seq, pos]
instruction_columns: [instruction, instructions, action, actions, description, procedure,
                      "what to do", "work instruction", task]
# A column of the LIMS's own field codes ("EQP=MDC-02; VOL=40", "WELLS=A01:P02"): the
# machine's record of the step the instruction says in words. Its cells are cut by their
# content (the codes run, then the instruction), for the print does not align them.
code_columns: ["field codes", codes, fields, "lims codes", "lims fields", parameters, params]
# The columns a person signs a printed step off in ("INIT", "Done", "Checked by"): with a
# code column, what makes a step table a worksheet print (a plain "Step  Action  Time" table
# is read as it is).
signoff_columns: [init, inits, initials, initial, sign, signature, "signed", done, check,
                  checked, "checked by", by, operator, "done by", "performed by", visa, ok]
# A line of a step that records what happened, not what to do: "RES: 2.91E5 cells/mL",
# "DEV-0311-02: plates 3-4 read at 4 h 10 min". The label, an optional "-ID", a colon.
record_labels: [res, result, results, actual, recorded, measured, dev, deviation, obs,
                observation, comment, reviewer]
# A step printed as skipped: its sign-off cell or its text says so ("[N/A]", "NOT PERFORMED").
skipped_marks: ["n/a", "na", "not performed", "not done", "skipped", "not applicable",
                "omitted"]
