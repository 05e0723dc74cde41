# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows. Phrases are lower case;
# longer phrases win over their words. `markers` decide the language of a text.
# `final_verbs` close a clause in that language's word order ("Dreimal mit 300 µl
# Waschpuffer waschen"): such a verb is moved to its clause's front before the words are
# rewritten (parse/verb_final.py). A phrase ending in " #" is rewritten only before a duration
# ("dans les # : within" reads "dans les 30 minutes"; "dans les 96 puits" stays in the wells).
# This file: French.
fr:
  # (the kit words too: a short procedure of three lines holds few function words)
  markers: [les, dans, puits, avec, chaque, pendant, ajouter, ajoutez, une, des,
            pipeter, incuber, laver, lire, échantillon, échantillons, plaque, ambiante]
  decimal_comma: true
  # a verb's object pronoun after a hyphen ("incubez-la", "lavez-les", "agitez-la"): the
  # plate or its wells, said by the verb's object already; it goes before the words are read
  enclitics: [la, le, les, en, y, lui, leur]
  # a range's middle word between two numbers, wells or rows ("colonnes 3 à 8", "2 à 8 °C")
  range_words: [à]
  words:
    # how long a colour or signal lasts ("la coloration reste stable 1 h"): a remark
    est: is
    sont: are
    reste: remains
    restent: remain
    # planning what a step will need ("Comptez 200 µL par puits, plus 10 % de marge"): no step
    comptez: count
    compter: count
    prévoyez: allow
    prévoir: allow
    marge: margin
    répartissez: dispense
    répartir: dispense
    introduisez: add
    introduire: add
    homogénéisez: mix
    homogénéiser: mix
    placez: place
    placer: place
    tapotez: tap
    tapoter: tap
    retournez: invert
    retourner: invert
    papier absorbant: absorbent paper
    après le dernier lavage: after the last wash
    après le lavage final: after the final wash
    après chaque lavage: after each wash
    dernier: last
    dernière: last
    puits restants: remaining wells
    restants: remaining
    restant: remaining
    dilué: diluted
    diluée: diluted
    dilués: diluted
    diluées: diluted
    film adhésif: adhesive seal
    un: a
    une: a
    colonnes: columns
    colonne: column
    lignes: rows
    ligne: row
    en double: in duplicate
    en dupliqué: in duplicate
    en triple: in triplicate
    en triplicat: in triplicate
    au lecteur de microplaques: on the microplate reader
    au lecteur de plaques: on the plate reader
    lecteur de microplaques: microplate reader
    lecteur de plaques: plate reader
    lecteur: reader
    microplaques: microplates
    à la pipette multicanaux: with the multichannel pipette
    à la pipette multicanal: with the multichannel pipette
    pipette multicanaux: multichannel pipette
    pipette multicanal: multichannel pipette
    dans l'étuve: in the incubator
    à l'étuve: in the incubator
    étuve: incubator
    agitateur orbital: orbital shaker
    sur l'agitateur orbital: on the orbital shaker
    agitateur: shaker
    utilisé: used
    utilisés: used
    revenir: return
    ajoutez: add
    ajouter: add
    déposez: add
    déposer: add
    distribuez: dispense
    distribuer: dispense
    pipetez: pipette
    pipeter: pipette
    incubez: incubate
    incuber: incubate
    lavez: wash
    laver: wash
    aspirez: aspirate
    aspirer: aspirate
    lisez: read
    lire: read
    mesurez: read
    mesurer: read
    agitez: shake
    agiter: shake
    couvrez: cover
    couvrir: cover
    # a notebook's words: "démarrer avec 10 µl d'enzyme" (start with), "mélanger à la
    # pipette" (mix by pipetting), "laisser développer 15 min à TA" (room temperature)
    démarrer: start
    démarrez: start
    commencer: start
    commencez: start
    lancer: start
    lancez: start
    la réaction: the reaction
    développer: develop
    à la pipette: by pipetting
    à ta: at RT
    sans: without
    seul: alone
    seule: alone
    couverte: covered
    couvert: covered
    l'absorbance: the absorbance
    densité optique: optical density
    l'arrêt de la réaction: stopping the reaction
    l'arrêt: stopping
    absorbance: absorbance
    dans chaque puits: to each well
    dans tous les puits: to all wells
    par puits: per well
    puits: wells
    microplaque: microplate
    plaque: plate
    pendant la nuit: overnight
    une nuit: overnight
    température ambiante: room temperature
    à l'obscurité: in the dark
    dans l'obscurité: in the dark
    heures: hours
    heure: hour
    secondes: seconds
    fois: times
    échantillons: samples
    échantillon: sample
    sérums: sera
    sérum: serum
    étalons: standards
    étalon: standard
    tampon de lavage: wash buffer
    solution de lavage: wash solution
    lavages: washes
    lavage: wash
    effectuer: perform
    effectuez: perform
    réaliser: perform
    réalisez: perform
    avec agitation douce: with gentle shaking
    agitation douce: gentle shaking
    solution d'arrêt: stop solution
    solution de substrat: substrate solution
    substrat: substrate
    conjugué: conjugate
    anticorps de détection: detection antibody
    arrêter la réaction: stop the reaction
    arrêtez la réaction: stop the reaction
    stopper la réaction: stop the reaction
    stoppez la réaction: stop the reaction
    arrêter: stop
    transférer: transfer
    # a step that refers to another ("Laver comme à l'étape 4", "comme décrit ci-dessus")
    comme à l'étape: as in step
    comme à l’étape: as in step
    comme dans l'étape: as in step
    comme aux étapes: as in steps
    comme décrit ci-dessus: as described above
    comme décrit: as described
    comme décrit à l'étape: as in step
    comme décrit au point: as in step
    comme au point: as in step
    comme indiqué à l'étape: as in step
    comme indiqué à l’étape: as in step
    comme indiqué: as described
    # a remark's label ("Remarques : ...", "Attention : ...") marks a note, not a step
    remarques: notes
    remarque: note
    attention: caution
    comme ci-dessus: as above
    comme précédemment: as before
    répéter: repeat
    répétez: repeat
    étape: step
    étapes: steps
    transférez: transfer
    transvaser: transfer
    transvasez: transfer
    remplir: fill
    remplissez: fill
    vortexer: vortex
    centrifuger: centrifuge
    jeter: discard
    jetez: discard
    sécher: dry
    attendre: wait
    attendez: wait
    laisser: leave
    laissez: leave
    reconstituer: reconstitute
    reconstituez: reconstitute
    conserver: store
    conservez: store
    préparation: preparation
    préparer: prepare
    préparez: prepare
    concentré: concentrate
    en ajoutant: by adding
    par l'ajout de: by adding
    par addition de: by adding
    dans les puits correspondants: to the corresponding wells
    dans les puits appropriés: to the appropriate wells
    dans les puits prévus: to the designated wells
    dans les puits prévus à cet effet: to the designated wells
    puits correspondants: corresponding wells
    puits appropriés: appropriate wells
    puits prévus: designated wells
    arrêtez: stop
    stopper: stop
    stoppez: stop
    réaction: reaction
    recouvrir: cover
    recouvrez: cover
    sceller: seal
    scellez: seal
    mélanger: mix
    mélangez: mix
    retirer: remove
    retirez: remove
    éliminer: remove
    éliminez: remove
    vider: empty
    videz: empty
    tapoter: tap
    amener: bring
    amenez: bring
    diluer: dilute
    diluez: dilute
    une fois: once
    deux: two
    trois: three
    quatre: four
    cinq: five
    sept: seven
    huit: eight
    dix: ten
    sous agitation douce: with gentle shaking
    sous agitation: with shaking
    avec agitation: with shaking
    en agitant: with shaking
    sur un agitateur de plaques: on a plate shaker
    sur un agitateur: on a shaker
    agitateur: shaker
    agitation: shaking
    tr/min: rpm
    trs/min: rpm
    tours/min: rpm
    tours par minute: rpm
    à l'abri de la lumière: in the dark
    protégé de la lumière: in the dark
    protégée de la lumière: in the dark
    protégés de la lumière: in the dark
    dans le noir: in the dark
    "dans les #": within
    "dans un délai de #": within
    "en moins de #": within
    "avant #": within
    immédiatement: immediately
    dans les puits: to the wells
    dans le puits: to the well
    dans les cupules: to the wells
    cupules: wells
    cupule: well
    dans: in
    sur: "on"
    après: after
    blancs: blanks
    blanc: blank
    contrôles: controls
    contrôle: control
    standards: standards
    standard: standard
    streptavidine: streptavidin
    biotinylé: biotinylated
    référence: reference
    longueur d'onde: wavelength
    tous les réactifs: all reagents
    réactifs: reagents
    réactif: reagent
    avant utilisation: before use
    eau distillée: distilled water
    doucement: gently
    ", de": ","
    ", d'": ","
    ", du": ","
    ", des": ","
    ou de: or
    "ou d'": or
    ou du: or
    ou des: or
    et de: and
    "et d'": and
    et du: and
    et des: and
    pendant: for
    avec: with
    et: and
    ou: or
    "d'": of
    puis: then
    ensuite: then
    chaque: each
    tous les: all
    du: of the
    des: of the
    de: of
    à: at
    les: the
    la: the
    le: the
    "l'": the
    # cells on the plate before the run (parse/plate_start.py)
    cellules: cells
    cellule: cell
    ont été: have been
    a été: has been
    ensemencées: seeded
    ensemencés: seeded
    ensemencée: seeded
    ensemencé: seeded
    la veille: the day before
    déjà: already
    pré-coatée: pre-coated
    précoatée: pre-coated
    pré-revêtue: pre-coated
    milieu de culture: culture medium
    milieu: medium
