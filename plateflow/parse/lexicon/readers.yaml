# Plate readers by kind and by model: "load the plate into the GloMax", "plate to the
# Infinite M200 PRO", "read on the SpectraMax". Lower case; matched as whole words after
# the plate ("the plate ... into/on/to the <reader>"). A model name reads the plate only
# where the sentence moves the plate to it.
kinds: [reader, plate reader, microplate reader, luminometer, spectrophotometer, fluorometer,
        fluorimeter, photometer, luminex, bioplex, bio-plex, magpix, flexmap,
        bead array analyzer, bead analyzer, bead array analyser, bead analyser,
        multimode reader, multi-mode reader, elisa reader]
models: [glomax, synergy, infinite, spectramax, clariostar, pherastar, fluostar, polarstar,
         omega, envision, victor, enspire, varioskan, spark, cytation, imark, multiskan,
         sunrise, epoch, flexstation, filtermax, paradigm, lumistar, mithras, tristar,
         microbeta, chameleon, safire, genios, ultra evolution, biotek, molecular devices]
