# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows (see languages_de.yaml for the
# keys). This file: Swedish. A Swedish instruction opens with its verb ("Tillsätt 50 µl
# buffert till varje brunn", "Inkubera 30 min vid 37 °C"); a recipe's passive ends in -s
# ("Plattan tvättas tre gånger", "späds till 4 µM"), read as the English participle of a lab
# note ("washed", "diluted"). The article is the noun's ending ("brunnen", "brunnarna",
# "plattan"), so the definite forms are words of their own. Decimal commas ("0,5 ml").
sv:
  # (words no Norwegian or Danish text writes: not "med", "eller", "efter" or "minutter";
  # those two are refused as unread, lexicon/unread_languages.yaml)
  markers: [och, till, vid, brunn, brunnen, brunnar, brunnarna, tillsätt, tillsätts, inkubera,
            inkuberas, tvätta, tvättas, plattan, plattor, rumstemperatur, minuter, timmar,
            varje, mörker, lösning, lösningen, läs, avlägsna, från, ska, gånger]
  decimal_comma: true
  words:
    # how long a colour or signal lasts ("Färgen är stabil i 30 minuter"): a remark
    är: is
    blir: becomes
    stabil: stable
    har: has
    ska: should
    bör: should
    kan: can
    # verbs: the imperative ("Tillsätt", "Inkubera"), the infinitive and the -s passive
    tillsätt: add
    tillsätta: add
    tillsätts: added
    tillsatt: added
    tillför: add
    tillförs: added
    pipettera: pipette
    pipetteras: pipetted
    fördela: dispense
    fördelas: dispensed
    fyll: fill
    fylla: fill
    fylls: filled
    belägg: coat
    belägga: coat
    beläggs: coated
    blockera: block
    blockeras: blocked
    inkubera: incubate
    inkuberas: incubated
    inkuberad: incubated
    tvätta: wash
    tvättas: washed
    skölj: rinse
    skölja: rinse
    sköljs: rinsed
    sug bort: aspirate
    sug upp: aspirate
    sug: aspirate
    sugs bort: aspirated
    aspirera: aspirate
    aspireras: aspirated
    avlägsna: remove
    avlägsnas: removed
    ta bort: remove
    tas bort: removed
    kassera: discard
    häll bort: discard
    töm: empty
    töms: emptied
    bort: "off"
    läs av: read
    läses av: read
    läs: read
    avläs: read
    avläses: read
    mät: read
    mäta: read
    mäts: read
    skaka: shake
    skakas: shaken
    blanda: mix
    blandas: mixed
    täck över: cover
    täck: cover
    täcks: covered
    försegla: seal
    stoppa: stop
    stoppas: stopped
    vänta: wait
    låt stå: let stand
    låt: let
    stå: stand
    knacka: tap
    upprepa: repeat
    sätt tillbaka: return
    sätt: put
    placera: place
    flytta över: move
    flytta: move
    lyft: lift
    torka bort: wipe off
    torka: dry
    späd: dilute
    späda: dilute
    späds: diluted
    spädd: diluted
    bered: prepare
    bereds: prepared
    förbered: prepare
    gör: make
    lös: dissolve
    lös upp: dissolve
    tina: thaw
    tinas: thawed
    förvara: store
    förvaras: stored
    centrifugera: centrifuge
    vortexa: vortex
    värm: warm
    värms: warmed
    svält: starve
    räkna: count
    trypsinera: detach with trypsin
    kör: run
    # a prohibition ("Rör inte membranet", "Skaka inte"): no step
    rör inte: do not touch
    inte: not
    aldrig: never
    # a remark's label ("Obs: ...", "Anmärkning: ...") marks a note, not a step
    obs: note
    observera: note
    anmärkning: note
    viktigt: important
    tips: tip
    # plate words (the article is the ending: "brunnen" the well, "brunnarna" the wells)
    i varje brunn: to each well
    till varje brunn: to each well
    i alla brunnar: to all wells
    till alla brunnar: to all wells
    i brunnarna: to the wells
    till brunnarna: to the wells
    per brunn: per well
    brunnarna: the wells
    brunnar: wells
    brunnen: the well
    brunn: well
    # ("96-brunnsplatta": the number and its word apart first, "96 brunnsplatta")
    brunnsplattan: well plate
    brunnsplatta: well plate
    brunnsplattor: well plates
    brunnsformat: well format
    mikroplattan: the microplate
    mikroplatta: microplate
    plattan: the plate
    platta: plate
    plattorna: the plates
    plattor: plates
    plattkartan: the plate map
    plattkarta: plate map
    plattskakare: plate shaker
    skakare: shaker
    # a Transwell insert is one well of the insert plate
    insatsplattan: the insert plate
    insatsplatta: insert plate
    insatsen: the insert well
    insatserna: the insert wells
    insatser: insert wells
    insats: insert well
    svart: black
    svarta: black
    vit: white
    vita: white
    genomskinlig: clear
    klar: clear
    plan: flat
    övre: upper
    nedre: lower
    kolumnerna: the columns
    kolumner: columns
    kolumn: column
    raderna: the rows
    rader: rows
    rad: row
    tomma: empty
    övriga: remaining
    återstående: remaining
    överskottet: the excess
    överskott: excess
    # liquids
    proverna: the samples
    prover: samples
    provet: the sample
    prov: sample
    standarder: standards
    standarden: the standard
    standardkurvan: the standard curve
    standardkurva: standard curve
    blanker: blanks
    kontrollerna: the controls
    kontroller: controls
    kontroll: control
    tvättbuffert: wash buffer
    tvättlösning: wash solution
    lysbuffert: lysis buffer
    buffert: buffer
    substratlösning: substrate solution
    substrat: substrate
    stopplösning: stop solution
    stamlösning: stock solution
    arbetslösning: working solution
    lösningen: the solution
    lösning: solution
    vätskan: the liquid
    vätska: liquid
    innehållet: the contents
    reagens: reagent
    spädningsserie: dilution series
    svavelsyra: sulfuric acid
    saltsyra: hydrochloric acid
    odlingsmedium: culture medium
    mediet: the medium
    medium: medium
    serumfritt: serum-free
    serumfri: serum-free
    cellsuspensionen: the cell suspension
    cellsuspension: cell suspension
    cellerna: the cells
    celler: cells
    cellagret: the cell layer
    antikroppen: the antibody
    antikropp: antibody
    konjugat: conjugate
    destillerat vatten: distilled water
    vatten: water
    reaktionen: the reaction
    gelen: the gel
    kalcein: calcein
    # reads
    absorbansen: the absorbance
    absorbans: absorbance
    fluorescensen: the fluorescence
    fluorescens: fluorescence
    luminescensen: the luminescence
    luminescens: luminescence
    våglängd: wavelength
    referensvåglängd: reference wavelength
    referens: reference
    underifrån: from the bottom
    ovanifrån: from the top
    avläsning: reading
    # times, temperatures, conditions
    minuter: minutes
    minut: minute
    en timme: 1 h
    en halvtimme: 30 min
    timmar: hours
    timme: hour
    tim: h
    sekunder: seconds
    sekund: second
    över natten: overnight
    över natt: overnight
    i rumstemperatur: at room temperature
    vid rumstemperatur: at room temperature
    rumstemperatur: room temperature
    i mörker: in the dark
    mörkt: dark
    mörker: dark
    skyddat från ljus: protected from light
    ljusskyddat: protected from light
    ljuskänsligt: light-sensitive
    på is: on ice
    "inom #": within
    "under #": for
    "i #": for
    omedelbart: immediately
    direkt: directly
    genast: immediately
    försiktigt: gently
    ordentligt: thoroughly
    noggrant: thoroughly
    färsk: fresh
    nyberedd: freshly prepared
    varv per minut: rpm
    # counts
    gånger: times
    gång: time
    en gång: once
    två gånger: twice
    en: a
    ett: a
    två: two
    tre: three
    fyra: four
    fem: five
    sex: six
    sju: seven
    åtta: eight
    nio: nine
    tio: ten
    i duplikat: in duplicate
    i triplikat: in triplicate
    # steps that refer to another
    som i steg: as in step
    som beskrivet: as described
    steg: step
    # function words
    den: it
    det: it
    de: the
    denna: this
    dessa: these
    varje: each
    alla: all
    också: also
    av: of
    med: with
    utan: without
    vid: at
    på: "on"
    till: to
    från: from
    i: in
    före användning: before use
    strax före: just before
    före: before
    innan: before
    efter: after
    och: and
    eller: or
    sedan: then
    därefter: then
    först: first
    nu: now
    slutligen: finally
    igen: again
    ungefär: about
    cirka: about
    så att: so that
    som: that
    enligt: according to
    parallellt: in parallel
    separat: separate
    alltid: always
    dag: day
    försöket: the experiment
    # cells on the plate before the run (parse/plate_start.py)
    såddes: were seeded
    sådda: seeded
    dagen innan: the day before
