# An INI-style method file ("[Step1]" over "Action=Dispense", "Reagent=...", "Volume=50";
# "; comment" lines): parse/ini_methods.py writes each step section as its sentence through
# the config step writer, so a step's kind and parameter keys are config_steps.yaml's.
#
# sections of bench work, not of the deck (lower case; a trailing number is ignored): their
# "Key=value" lines are written as "Key: value" under the heading bench_heading, a heading
# the section reader takes for preparation (parse/sections.py). The first step section after
# other sections gets the heading steps_heading: one that names the plate (under one that
# named none, after a preparation, the steps were read as bench work too)
bench_sections: [prep, preparation, preparations, bench, bench work, bench prep, manual,
                reagents, reagent prep, reagent preparation, solutions, buffers, setup,
                before run, pre run, sample prep, sample preparation, offline]
bench_heading: "Preparation ({name})"
steps_heading: "Plate steps"
# a section that declares the unit of each parameter's bare numbers ("[Units]" over
# "Volume=uL", "Time=min")
units_sections: [units, unit, settings units, default units]
# the words of a unit a header comment declares for bare numbers ("; units: Volume in uL,
# Time in min unless a unit is written"): the unit the config writer spells, then its words
units:
  µL: [uL, ul, µL, µl, microlitre, microlitres, microliter, microliters]
  mL: [mL, ml, millilitre, millilitres, milliliter, milliliters]
  s: [s, sec, secs, second, seconds]
  min: [min, mins, minute, minutes]
  h: [h, hr, hrs, hour, hours]
# the keys of an other section ([General], [Method]) that name the method: its heading, and so
# the text's title, is the name ("Name=Caspase-3 fluorogenic assay"), not the section's
title_keys: [name, title, method name, assay, assay name, protocol, protocol name]
