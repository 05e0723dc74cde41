# Detection chemistries and the read they need.  A chemistry is recognised when one of
# its words occurs in the protocol text (case folded).  Each accepted read is a mode and
# inclusive wavelength bands in nm; an absorbance read of the protocol must fall in a
# band of one recognised chemistry, or the check "chemistry_wavelength" reports it.
# Sources: the chemistries' usual readouts (kit inserts, reader application notes).
chemistries:
  - id: tmb
    name: TMB (HRP substrate)
    words: ["tmb", "tetramethylbenzidine"]
    absorbance:
      stopped: [[445, 455]]            # yellow product after the acid stop
      unstopped: [[600, 660], [365, 375]]  # blue product before stopping
      tolerated: [[440, 495]]          # off-peak reads of the stopped product (490 nm)
    reference: [[490, 700]]
  - id: pnpp
    name: pNPP (alkaline phosphatase substrate)
    words: ["pnpp", "p-nitrophenyl phosphate", "para-nitrophenyl", "nitrophenyl phosphate"]
    absorbance:
      any: [[400, 420]]
    reference: [[450, 700]]
  - id: opd
    name: OPD (HRP substrate)
    words: ["opd", "o-phenylenediamine"]
    absorbance:
      stopped: [[485, 495]]
      unstopped: [[445, 455]]
    reference: [[600, 700]]
  - id: abts
    name: ABTS (HRP substrate)
    words: ["abts"]
    absorbance:
      any: [[405, 420]]
    reference: [[480, 700]]
  - id: bca
    name: BCA (bicinchoninic acid) protein assay
    words: ["bca", "bicinchoninic"]
    absorbance:
      any: [[540, 590]]
    reference: []
  - id: bradford
    name: Bradford (Coomassie dye) protein assay
    words: ["bradford", "coomassie"]
    absorbance:
      any: [[570, 610]]
    reference: [[440, 470]]
  - id: lowry
    name: Lowry (Folin) protein assay
    words: ["lowry", "folin"]
    absorbance:
      any: [[650, 760]]
    reference: []
  - id: crystal_violet
    name: crystal violet stain
    words: ["crystal violet"]
    absorbance:
      any: [[540, 600]]
    reference: [[600, 700]]
  - id: mtt
    name: MTT (formazan)
    words: ["mtt"]
    absorbance:
      any: [[550, 600]]
    reference: [[620, 700]]
