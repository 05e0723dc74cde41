# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows. Phrases are lower case;
# longer phrases win over their words. `markers` decide the language of a text.
de:
  markers: [sie, die, der, und, mit, vertiefung, vertiefungen, jede, bei, minuten, stunde]
  decimal_comma: true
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
    stopplösung: stop solution
    substratlösung: substrate solution
    substrat: substrate
    konjugat: conjugate
    detektionsantikörper: detection antibody
    hinzu: ""
    ab: ""
    bei: at
    für: for
    mit: with
    und: and
    oder: or
    dann: then
    danach: then
    jede: each
    jeder: each
    jedes: each
    alle: all
    die: the
    der: the
    das: the
    den: the
    dem: the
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
    solution d'arrêt: stop solution
    solution de substrat: substrate solution
    substrat: substrate
    conjugué: conjugate
    anticorps de détection: detection antibody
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
    l': the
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
    buffer de lavado: wash buffer
    solución de parada: stop solution
    solución de frenado: stop solution
    solución de sustrato: substrate solution
    sustrato: substrate
    conjugado: conjugate
    anticuerpo de detección: detection antibody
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
