# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows. Phrases are lower case;
# longer phrases win over their words. `markers` decide the language of a text.
# `final_verbs` close a clause in that language's word order ("Dreimal mit 300 µl
# Waschpuffer waschen"): such a verb is moved to its clause's front before the words are
# rewritten (parse/verb_final.py). A phrase ending in " #" is rewritten only before a duration
# ("dans les # : within" reads "dans les 30 minutes"; "dans les 96 puits" stays in the wells).
de:
  markers: [sie, die, der, und, mit, vertiefung, vertiefungen, jede, bei, minuten, stunde]
  decimal_comma: true
  final_verbs: [waschen, pipettieren, geben, zugeben, hinzugeben, hinzufügen, zufügen,
                inkubieren, messen, ablesen, lesen, abdecken, bedecken, zudecken, versiegeln,
                abkleben, abstoppen, stoppen, beenden, schütteln, mischen, absaugen,
                aspirieren, entfernen, verwerfen, ausklopfen, dekantieren, auftragen, füllen,
                befüllen, dispensieren, vorbereiten, herstellen, verteilen, bringen, verdünnen, lagern, aufbewahren,
                equilibrieren, durchführen, inkubiert, gewaschen, zugegeben, pipettiert, gemessen]
  openers: [anschließend, danach, dann, zunächst, zuerst, nun, jetzt, abschließend, bitte,
            nochmals, erneut]
  # a phrase of time and its noun that opens a clause before the verb moves in after it
  fronted: [nach dem, nach der, nach jedem, nach jeder, vor dem, vor der, während der,
            während des, nach abschluss der, nach ablauf der]
  words:
    geben sie: add
    fügen sie: add
    hinzufügen: add
    zugeben: add
    geben: add
    pipettieren sie: pipette
    pipettieren: pipette
    inkubieren sie: incubate
    inkubieren: incubate
    waschen sie: wash
    waschen: wash
    saugen sie: aspirate
    absaugen: aspirate
    messen sie: read
    lesen sie: read
    messen: read
    schütteln sie: shake
    schütteln: shake
    decken sie: cover
    abdecken: cover
    die extinktion: the absorbance
    extinktion: absorbance
    optische dichte: optical density
    in jede vertiefung: to each well
    in alle vertiefungen: to all wells
    pro vertiefung: per well
    vertiefungen: wells
    vertiefung: well
    kavitäten: wells
    kavität: well
    mikrotiterplatte: microplate
    platte: plate
    über nacht: overnight
    raumtemperatur: room temperature
    im dunkeln: in the dark
    stunden: hours
    stunde: hour
    minuten: minutes
    minute: minute
    sekunden: seconds
    "-mal": " times"
    mal: times
    # in-plate serial dilutions (parse/serial_dilution.py)
    übertragen sie: transfer
    übertragen: transfer
    überführen sie: transfer
    überführen: transfer
    mischen sie: mix
    wiederholen sie: repeat
    wiederholen: repeat
    verwerfen sie: discard
    verwerfen: discard
    verdünnungsreihe: serial dilution
    verdünnungsreihen: serial dilutions
    von reihe: from row
    bis reihe: to row
    in reihe: to row
    von spalte: from column
    bis spalte: to column
    in spalte: to column
    aus den vertiefungen: from wells
    in die vertiefungen: to wells
    reihe: row
    spalte: column
    proben: samples
    probe: sample
    waschpuffer: wash buffer
    waschlösung: wash solution
    waschschritte: wash steps
    waschschritt: wash step
    waschgänge: washes
    waschgang: wash
    durchführen: perform
    führen sie: perform
    stopplösung: stop solution
    substratlösung: substrate solution
    substrat: substrate
    konjugat: conjugate
    detektionsantikörper: detection antibody
    hinzugeben: add
    zufügen: add
    zugegeben: added
    pipettiert: pipetted
    dispensieren: dispense
    verteilen: dispense
    auftragen: add
    füllen: fill
    befüllen: fill
    inkubiert: incubated
    gewaschen: washed
    gemessen: read
    ablesen: read
    bedecken: cover
    zudecken: cover
    versiegeln: seal
    abkleben: seal
    abstoppen: stop
    vorbereitung: preparation
    vorbereiten: prepare
    herstellen: prepare
    konzentrat: concentrate
    stoppen sie: stop
    beenden sie: stop
    durch zugabe von: by adding
    unter zugabe von: by adding
    mischen sie: mix
    entfernen sie: remove
    stoppen: stop
    beenden: stop
    die reaktion: the reaction
    reaktion: reaction
    mischen: mix
    aspirieren: aspirate
    entfernen: remove
    verwerfen: discard
    ausklopfen: tap out
    dekantieren: decant
    bringen: bring
    verdünnen: dilute
    lagern: store
    aufbewahren: store
    equilibrieren: equilibrate
    einmal: once
    zweimal: twice
    dreimal: three times
    viermal: four times
    fünfmal: five times
    sechsmal: six times
    zwei: two
    drei: three
    vier: four
    fünf: five
    sechs: six
    sieben: seven
    acht: eight
    neun: nine
    zehn: ten
    je: ""
    unter schütteln: with shaking
    unter leichtem schütteln: with gentle shaking
    schüttelnd: with shaking
    auf einem schüttler: on a shaker
    auf dem schüttler: on the shaker
    auf einem plattenschüttler: on a plate shaker
    auf einem horizontalschüttler: on a shaker
    plattenschüttler: plate shaker
    schüttler: shaker
    u/min: rpm
    upm: rpm
    umdrehungen pro minute: rpm
    lichtgeschützt: in the dark
    vor licht geschützt: in the dark
    unter lichtausschluss: in the dark
    dunkel: in the dark
    "innerhalb von #": within
    "innerhalb #": within
    "binnen #": within
    sofort: immediately
    unverzüglich: immediately
    in die vorgesehenen vertiefungen: to the designated wells
    in die entsprechenden vertiefungen: to the appropriate wells
    in die vertiefungen: to the wells
    in die: into the
    vorgesehenen: designated
    entsprechenden: appropriate
    streifen: strips
    leerwerte: blanks
    leerwert: blank
    kontrollen: controls
    kontrolle: control
    standards: standards
    standard: standard
    referenz: reference
    referenzwellenlänge: reference wavelength
    wellenlänge: wavelength
    reagenzien: reagents
    vor gebrauch: before use
    destilliertem wasser: distilled water
    destilliertes wasser: distilled water
    wasser: water
    vorsichtig: gently
    leicht: gently
    auf raumtemperatur: to room temperature
    auf: on
    nach: after
    von: of
    hinzu: ""
    ab: ""
    bei: at
    für: for
    mit: with
    und: and
    oder: or
    dann: then
    danach: then
    anschließend: then
    zunächst: first
    zuerst: first
    nun: now
    jetzt: now
    abschließend: finally
    nochmals: again
    bitte: ""
    erneut: again
    jede: each
    jeder: each
    jedes: each
    jedem: each
    inkubation: incubation
    inkubationszeit: incubation time
    alle: all
    die: the
    der: the
    das: the
    den: the
    dem: the
    # cells on the plate before the run (parse/plate_start.py)
    zellen: cells
    zelle: cell
    wurden: were
    wurde: was
    am vortag: the day before
    vortag: the day before
    bereits: already
    ausgesät: seeded
    ausgesäht: seeded
    ausplattiert: plated
    vorbeschichtete: pre-coated
    vorbeschichtet: pre-coated
    nährmedium: medium
    aus den: from the
    aus der: from the
fr:
  markers: [les, dans, puits, avec, chaque, pendant, ajouter, ajoutez, une, des]
  decimal_comma: true
  words:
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
    immédiatement: immediately
    dans les puits: to the wells
    dans le puits: to the well
    dans les cupules: to the wells
    cupules: wells
    cupule: well
    dans: in
    sur: on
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
es:
  markers: [los, las, pocillo, pocillos, con, cada, durante, del, una, añadir, agregar]
  decimal_comma: true
  words:
    añada: add
    añadir: add
    agregue: add
    agregar: add
    dispense: dispense
    dispensar: dispense
    pipetee: pipette
    pipetear: pipette
    incube: incubate
    incubar: incubate
    lave: wash
    lavar: wash
    aspire: aspirate
    aspirar: aspirate
    lea: read
    leer: read
    mida: read
    medir: read
    agite: shake
    agitar: shake
    cubra: cover
    cubrir: cover
    la absorbancia: the absorbance
    densidad óptica: optical density
    absorbancia: absorbance
    en cada pocillo: to each well
    a cada pocillo: to each well
    en todos los pocillos: to all wells
    por pocillo: per well
    pocillos: wells
    pocillo: well
    microplaca: microplate
    placa: plate
    toda la noche: overnight
    temperatura ambiente: room temperature
    en la oscuridad: in the dark
    horas: hours
    hora: hour
    minutos: minutes
    segundos: seconds
    veces: times
    # in-plate serial dilutions (parse/serial_dilution.py)
    transfiera: transfer
    transferir: transfer
    transfiriendo: transferring
    mezcle: mix
    mezclar: mix
    mezclando: mixing
    continúe: continue
    continuar: continue
    realice: perform
    realizar: perform
    deseche: discard
    desechar: discard
    descarte: discard
    descartar: discard
    diluciones seriadas: serial dilutions
    dilución seriada: serial dilution
    diluciones en serie: serial dilutions
    dilución en serie: serial dilution
    desde la fila: from row
    desde la fila a: from row A  # "a" after "fila" is the row letter, not "at"
    de la fila a: from row A
    a la fila a: to row A
    de la fila: from row
    a la fila: to row
    hasta la fila: to row
    desde la columna: from column
    de la columna: from column
    a la columna: to column
    hasta la columna: to column
    de los pocillos: from wells
    a los pocillos: to wells
    fila: row
    filas: rows
    columna: column
    columnas: columns
    muestras: samples
    muestra: sample
    estándares: standards
    estándar: standard
    tampón de lavado: wash buffer
    solución de lavado: wash solution
    lavados: washes
    lavado: wash
    realizar: perform
    realice: perform
    efectuar: perform
    buffer de lavado: wash buffer
    solución de parada: stop solution
    solución de frenado: stop solution
    solución de sustrato: substrate solution
    sustrato: substrate
    conjugado: conjugate
    anticuerpo de detección: detection antibody
    detener la reacción: stop the reaction
    detenga la reacción: stop the reaction
    parar la reacción: stop the reaction
    pare la reacción: stop the reaction
    detener: stop
    diluir: dilute
    diluya: dilute
    atemperar: bring to room temperature
    atempere: bring to room temperature
    llevar: bring
    lleve: bring
    preparar: prepare
    prepare: prepare
    preparación: preparation
    concentrado: concentrate
    añadiendo: by adding
    agregando: by adding
    mediante la adición de: by adding
    en los pocillos correspondientes: to the corresponding wells
    en los pocillos asignados: to the designated wells
    en los pocillos apropiados: to the appropriate wells
    pocillos correspondientes: corresponding wells
    pocillos asignados: designated wells
    pocillos apropiados: appropriate wells
    detenga: stop
    reacción: reaction
    sellar: seal
    selle: seal
    mezclar: mix
    mezcle: mix
    retirar: remove
    retire: remove
    desechar: discard
    deseche: discard
    una vez: once
    dos: two
    tres: three
    cuatro: four
    cinco: five
    seis: six
    siete: seven
    ocho: eight
    nueve: nine
    diez: ten
    en agitación suave: with gentle shaking
    con agitación suave: with gentle shaking
    en agitación: with shaking
    con agitación: with shaking
    bajo agitación: with shaking
    agitando: with shaking
    en un agitador de placas: on a plate shaker
    en un agitador: on a shaker
    agitador: shaker
    agitación: shaking
    r.p.m.: rpm
    en oscuridad: in the dark
    a oscuras: in the dark
    protegido de la luz: in the dark
    protegida de la luz: in the dark
    protegidos de la luz: in the dark
    protegidas de la luz: in the dark
    al abrigo de la luz: in the dark
    "dentro de los #": within
    "dentro de #": within
    "en los siguientes #": within
    "en un plazo de #": within
    inmediatamente: immediately
    en los pocillos: to the wells
    en el pocillo: to the well
    en: in
    sobre: on
    después de: after
    blancos: blanks
    blanco: blank
    controles: controls
    estreptavidina: streptavidin
    biotinilado: biotinylated
    referencia: reference
    longitud de onda: wavelength
    todos los reactivos: all reagents
    reactivos: reagents
    antes de su uso: before use
    agua destilada: distilled water
    suavemente: gently
    ", de": ","
    ", del": ","
    o de: or
    o del: or
    y de: and
    y del: and
    durante: for
    con: with
    y: and
    o: or
    e: and
    luego: then
    después: then
    cada: each
    todos los: all
    del: of the
    de: of
    a: at
    los: the
    las: the
    el: the
    la: the
    # cells on the plate before the run (parse/plate_start.py)
    células: cells
    célula: cell
    se sembraron: were seeded
    fueron sembradas: were seeded
    sembradas: seeded
    el día anterior: the day before
    ya: already
    prerrecubierta: pre-coated
    pre-recubierta: pre-coated
    medio de cultivo: culture medium
    medio: medium
    de los: from the
