# French, a lab notebook's shorthand (see languages_fr.yaml): the abbreviations a bench
# notebook writes for its words ("50 ul/pt ds tous les pts", "incub. 20 min TA", "lire DO
# 570 nm, réf 690"), each as the English word it stands for. A key ending in "." is the
# abbreviation with its full stop; the sentence splitter reads no sentence end after those
# (parse/sentences.py).
fr:
  words:
    # the plate and its wells
    pts: wells
    pt: well
    fd plat: flat-bottom
    fd rond: round-bottom
    col: column
    cols: columns
    # function words
    ds: in
    tt: all
    tts: all
    # verbs and their nouns
    incub.: incubate
    incub: incubate
    centrif.: centrifuge
    centri.: centrifuge
    vérif.: check
    neutralis.: neutralization
    extr.: extraction
    dil.: dilution
    prép.: preparation
    prépa: preparation
    # liquids
    éch.: samples
    éch: samples
    ech.: samples
    tp: buffer
    surnag.: supernatant
    # conditions and the read
    ta: RT
    t.a.: RT
    do: OD
    réf: reference
    réf.: reference
    obscurité: dark
    multicanal: multichannel
    lum.: light
    # a remark's label ("rq : pas de stop", "NB : ...")
    rq: note
    rq2: note
    nb: note
