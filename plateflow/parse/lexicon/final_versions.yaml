# A discussion that ends in the version to run (a chat with a colleague or an assistant, an
# e-mail thread, a forum answer revised after questions): a line announcing the final list
# ("Here are the agreed steps:", "Revised procedure - use this one:", "Updated protocol
# below") makes the earlier lists drafts (parse/final_versions.py). The announcement is an
# adjective of settling before a noun of a procedure, one word apart at most. Lower case.
adjectives: [agreed, revised, updated, corrected, amended, settled, approved, definitive,
  finalised, finalized, final]
nouns: [steps, protocol, procedure, list, version, method, plan, sequence, workflow]
# "Final steps: add the stop and read" closes a procedure; it announces no new version
not_leads: [final step, final steps, final procedure]
