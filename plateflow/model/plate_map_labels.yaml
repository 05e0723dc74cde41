# The words a plate map's cells use for a well's role (a grid "  ,1,2,...,12" / "A,STD_1,..."
# exported from a plate reader or drawn in a spreadsheet): plateflow/model/plate_map.py reads
# each cell's first word (before "_", "-", a space or a number) against these. Lower case.
# A cell whose word is in none of them names a sample (its text is the sample's name).
roles:
  blank: [blank, blanks, blk, bl, bkg, background, reagent blank, buffer blank, zero, nsb]
  calibrant: [std, stds, standard, standards, cal, cals, calibrant, calibrator, st, curve]
# (a bare "S3" is a standard, unless the map names its standards another way: then a sample)
  sample: [sample, samples, smp, spl, sam, unk, unknown, u, x, test, specimen]
  control: [ctrl, ctl, control, controls, qc, pc, nc, pos, neg, positive, negative, vehicle,
            veh, max, min, hpc, lpc, mpc, b0, bo, ta, tb, ref, reference]
  empty: [empty, none, na, "n/a", "-", "--", ".", unused, blank well, no well, void]
# the kinds that are a group of their own as well as a role (a competitive kit's wells)
groups: [nsb, b0, bo, ta, tb]
# role words that say the role wherever they stand in the cell ("no enzyme blank")
anywhere: [blank, control, ctrl, standard, std, calibrator, nsb, empty]
