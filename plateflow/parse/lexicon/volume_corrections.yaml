# A note that corrects the volumes of earlier additions ("CORRECTION (EK 12/11): use 20 uL
# std/sample + 180 uL FRAP reagent; all else same", "Erratum: use 40 ul sample and 160 ul
# working reagent instead"): its first words mark it, and each "<volume> <liquid>" in it is
# the new volume of the addition of that liquid (parse/volume_corrections.py). Lower case.
markers: [correction, corrected, corrections, erratum, errata, amendment, amended, update,
  updated, revision, revised, change, changed]
