# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows. Phrases are lower case;
# longer phrases win over their words. `markers` decide the language of a text.
# `final_verbs` close a clause in that language's word order ("Dreimal mit 300 µl
# Waschpuffer waschen"): such a verb is moved to its clause's front before the words are
# rewritten (parse/verb_final.py). A phrase ending in " #" is rewritten only before a duration
# ("dans les # : within" reads "dans les 30 minutes"; "dans les 96 puits" stays in the wells).
# This file: Spanish.
es:
  # (the kit words too: a short procedure of three lines holds few function words)
  # (not the words Portuguese shares - incubar, lavar, minutos, placa, ambiente - so that a
  # Portuguese text is still named as unread)
  markers: [los, las, pocillo, pocillos, con, cada, durante, del, una, añadir, agregar,
            pipetear, leer, muestra, muestras]
  decimal_comma: true
  words:
    # how long a colour or signal lasts ("el color es estable durante 1 h"): a remark
    es: is
    son: are
    estable: stable
    estables: stable
    permanece: remains
    permanecen: remain
    constante: constant
    añada: add
    añadir: add
    # "iniciar la reacción con 10 µl de enzima" (start the reaction with)
    iniciar: start
    inicie: start
    comenzar: start
    sin: without
    empezar: start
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
    # the same verbs told to "tú" and to "vosotros" (a teaching lab: "Pipetead 5 µl ...",
    # "Añade 200 µl ..."), as the formal "usted" forms above
    añade: add
    añadid: add
    agrega: add
    agregad: add
    dispensa: dispense
    dispensad: dispense
    pipetea: pipette
    pipetead: pipette
    incuba: incubate
    incubad: incubate
    lavad: wash
    aspira: aspirate
    aspirad: aspirate
    leed: read
    medid: read
    agita: shake
    agitad: shake
    cubre: cover
    cubrid: cover
    deja: leave
    dejad: leave
    retira: remove
    retirad: remove
    mezcla: mix
    mezclad: mix
    transfiere: transfer
    transferid: transfer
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
    muestras: samples
    muestra: sample
    sueros: sera
    suero: serum
    estándares: standards
    estándar: standard
    patrones: standards
    patrón: standard
    reactivo: reagent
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
    transferir: transfer
    # a step that refers to another ("Lavar como en el paso 4", "como se describe arriba")
    como en el paso: as in step
    como en los pasos: as in steps
    como se describe arriba: as described above
    como se describió: as described
    como se describe en el paso: as in step
    como se describe en el punto: as in step
    como en el punto: as in step
    como se indica en el paso: as in step
    como se indica: as described
    como se indicó: as described
    # a remark's label ("Notas: ...", "Precaución: ...") marks a note, not a step
    notas: notes
    nota: note
    precaución: caution
    importante: important
    como arriba: as above
    como antes: as before
    repetir: repeat
    repita: repeat
    paso: step
    pasos: steps
    transfiera: transfer
    trasvasar: transfer
    trasvase: transfer
    llenar: fill
    llene: fill
    centrifugar: centrifuge
    secar: dry
    esperar: wait
    espere: wait
    # the vosotros and tú forms of a teaching protocol ("no esperéis más de 5 minutos")
    esperad: wait
    esperéis: wait
    esperes: wait
    esperen: wait
    más de: more than
    menos de: less than
    dejar: leave
    deje: leave
    reconstituir: reconstitute
    reconstituya: reconstitute
    conservar: store
    conserve: store
    invertir: invert
    invierta: invert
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
    "antes de #": within
    inmediatamente: immediately
    en los pocillos: to the wells
    en el pocillo: to the well
    en: in
    sobre: "on"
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
    transfiriendo: transferring
    mezclando: mixing
    continúe: continue
    continuar: continue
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
