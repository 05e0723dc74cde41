# Words a protocol uses for groups of plate wells, lower case.  A destination such as
# "into the NSB wells" or "to the standard, zero standard and sample wells" becomes a
# selection of these names; the compiler resolves each against the layout: its named
# group first (CSV column `group`), else the roles given as `fallback`, in turn.
# A new way of naming a group is a word here (with a test sentence), not a new pattern.
groups:
  NSB:
    fallback: [blanks]
    words: [nsb, non-specific binding, nonspecific binding, non specific binding,
            non-specific-binding]
  B0:              # competitive kits: maximum binding; sandwich kits: the blank
    fallback: [controls, blanks]
    words: [b0, b₀, zero standard, zero calibrator, zero-standard, "0 standard",
            maximum binding, max binding, maximum-binding]
  TA:
    words: [ta, total activity, total-activity]
  Blank:
    fallback: [blanks]
    words: [substrate blank, reagent blank]
roles:             # the built-in targets every layout has (from the roles)
  standards: [standard, standards, calibrator, calibrators, calibrant, calibrants, std, stds]
  samples: [sample, samples, unknown, unknowns, specimen, specimens, test sample, test samples]
  blanks: [blank, blanks]
  controls: [control, controls, qc, qcs, quality control]
every:             # "every well except ...": the whole used plate
  [every, all, all the, all of the, each, all other, every other, all used, all remaining]
except:            # words that leave groups out of "every well"
  [except, except for, excluding, but, but not, other than, apart from, save for, bar,
   not to, not into, not in, not, never to, never into, skipping, omitting, leaving out,
   avoiding]
# Words before a role word that do not narrow it: "the remaining control wells" are the
# control wells. Any other word there names a group of that role ("the maximum-release
# control wells", "the high control wells"): the layout's group of that name, else the
# role's wells when the role has no groups of its own.
not_qualifiers:
  [the, a, an, to, into, in, onto, "on", of, each, all, every, both, other, remaining, rest,
   designated, respective, appropriate, corresponding, assigned, used, empty, same, these,
   those, its, their, individual, separate, duplicate, triplicate, replicate, different,
   following, above, below, indicated, relevant, wells, well, only, and, or, plus, then,
   add, pipette, dispense, transfer, including, include, includes, except, excluding,
   also, with, without, into, plus, but, not, for, from, between, among, over, across]
# Words before "wells" that describe wells without naming a group of the layout: "the
# coated wells", "the test wells", "the inner wells".  Any other word there ("the LPS
# wells", "the laminin-1 wells") is a name the layout must have (its group or sample
# column), else the compiler refuses the step and says how to fix it.
not_names:
  [coated, uncoated, blocked, washed, test, assay, reaction, experimental, cell, plate,
   microtiter, microplate, matching, any, inner, outer, edge, middle, central, centre, center,
   corner, filled, occupied, prepared, labelled, labeled, marked, desired, required, selected,
   chosen, needed, previous, next, first, last, new, fresh, clean, dry, emptied, loaded,
   seeded, culture, mix, unused, spare, neighbouring, neighboring, adjacent, relevant,
   specified, respective, applicable, allocated, reserved, intended, given, listed, named,
   numbered, lettered, appropriate, correct, right, proper, individual, these, those, this,
   that, your, our, my, its, their, such, many, several, some, few, most, more, remaining,
   per, a, one, two, three, four, all, every, each, both, other, same, sample-containing,
   die, alle, den, der, les, des, todos, los, las, tous, tutti, gli, het, de, os, as]
# Liquids that are a layout well's own liquid when they go to a group of a role ("diluted
# sera to the high control wells"); any other liquid sent to such a group is an addition
# from a reservoir ("lysis solution to the maximum-release control wells").
# Listed with layout roles ("cells/std", "standards or plasma") such a word is the samples'
# side of the list too (parse/reagents.py).
sample_matrices:
  [serum, sera, plasma, plasmas, supernatant, supernatants, lysate, lysates, urine, saliva,
   csf, extract, extracts, specimen, specimens, dilution, dilutions, cell, cells]
# What a reaction made off the plate sits in, one per standard or sample: "pipette 200 µL of
# each cooled tube into the plate", "100 µL from every reaction vial" is the layout wells' own
# liquid, each from its own container (after 'each', 'every' or 'individual' only).
sample_containers:
  [tube, tubes, vial, vials, reaction, reactions, mixture, mixtures, digest, digests,
   cuvette, cuvettes, eppendorf, eppendorfs, microtube, microtubes, aliquot, aliquots]
