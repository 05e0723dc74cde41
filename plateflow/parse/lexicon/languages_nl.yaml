# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows (see languages_de.yaml for the
# keys). This file: Dutch (the Netherlands and Flanders). A Dutch instruction opens with its
# verb ("Voeg 50 µl buffer toe aan elk putje", "Incubeer 30 min bij 37 °C"): a separable
# verb leaves its particle at the clause's end ("toe", "af"), which says nothing more; the
# infinitive of a recipe closes its clause ("Twee keer wassen met PBS", "50 µl substraat
# toevoegen"), as German does, and is moved to the front (final_verbs).
nl:
  # (words no German, English or Romance text uses: not "de", "in", "en", "na", "alle" or
  # "minuten", which those languages write too)
  markers: [het, een, van, voor, bij, voeg, toe, aan, wordt, worden, putje, putjes, keer, elk,
            elke, incubeer, incuberen, pipetteer, pipetteren, toevoegen, kamertemperatuur,
            plaat, donker, oplossing, niet, zijn, deze, uur, kolom, wassen, zuig]
  decimal_comma: true
  # "1 t/m 10", "2 tot 8 °C", "A1 tot en met H1": a range's middle word
  range_words: [t/m, tot en met, tot]
  final_verbs: [toevoegen, pipetteren, doseren, verdelen, incuberen, wassen, spoelen,
                afzuigen, opzuigen, verwijderen, meten, aflezen, schudden, mengen, afdekken,
                stoppen, wachten, lyseren, centrifugeren, vortexen, drogen, uitkloppen,
                # the participle that closes a passive ("werd 20 µl monster toegevoegd")
                toegevoegd, gepipetteerd, geïncubeerd, gewassen, gemeten, gestopt,
                verwijderd, afgezogen, geschud]
  # a passive's participle goes after its auxiliary ("werd ... toegevoegd": "was added ...")
  auxiliaries: [werd, werden, wordt, worden]
  openers: [daarna, vervolgens, dan, eerst, nu, tenslotte, nogmaals, opnieuw]
  fronted: [na het, na de, na elke, na elk, voor het, voor de, tijdens het, tijdens de]
  words:
    # how long a colour or signal lasts ("De kleur is een uur stabiel"): a remark
    is: is
    zijn: are
    stabiel: stable
    blijft: remains
    # the passive of a methods section ("werd toegevoegd", "worden gewassen")
    wordt: is
    worden: are
    werd: was
    werden: were
    # verbs: the imperative ("Voeg", "Incubeer") and the infinitive
    voeg: add
    voeg toe: add
    voegt: add
    toevoegen: add
    toegevoegd: added
    toe: ""
    pipetteer: pipette
    pipetteren: pipette
    gepipetteerd: pipetted
    doseer: dispense
    doseren: dispense
    verdeel: dispense
    verdelen: dispense
    breng: add
    vul: fill
    vullen: fill
    incubeer: incubate
    incuberen: incubate
    geïncubeerd: incubated
    lyseren: incubate
    was: wash
    wassen: wash
    gewassen: washed
    spoel: rinse
    spoelen: rinse
    zuig: aspirate
    zuig af: aspirate
    afzuigen: aspirate
    opzuigen: aspirate
    afgezogen: aspirated
    af: ""
    verwijder: remove
    verwijderen: remove
    verwijderd: removed
    gooi: discard
    weg: ""
    meet: read
    meten: read
    gemeten: read
    lees: read
    aflezen: read
    schud: shake
    schudden: shake
    geschud: shaken
    meng: mix
    mengen: mix
    gemengd: mixed
    dek: cover
    afdekken: cover
    afgedekt: covered
    sluit: seal
    stop: stop
    stoppen: stop
    gestopt: stopped
    wacht: wait
    wachten: wait
    zet: put
    plaats: place
    plaatsen: place
    afkoelen: cool
    hem: it
    door: by
    laat: let
    laten: let
    staan: stand
    verdun: dilute
    verdunnen: dilute
    verdund: diluted
    verdunde: diluted
    bereid: prepare
    bereiden: prepare
    maak: make
    maken: make
    los op: dissolve
    oplossen: dissolve
    bewaren: store
    bewaar: store
    ontdooi: thaw
    ontdooien: thaw
    centrifugeer: centrifuge
    centrifugeren: centrifuge
    vortex: vortex
    vortexen: vortex
    droog: dry
    drogen: dry
    klop: tap
    uitkloppen: tap out
    herhaal: repeat
    herhalen: repeat
    # a remark's label ("Let op: ...", "Opmerking: ...") marks a note, not a step
    let op: note
    opmerking: note
    opmerkingen: notes
    belangrijk: important
    # a prohibition ("Niet schudden", "Niet op de cellaag pipetteren"): no step
    niet: do not
    geen: "no"
    hoeven niet: need not
    # plate words
    in elk putje: to each well
    in elke well: to each well
    in alle putjes: to all wells
    in de putjes: to the wells
    aan elk putje: to each well
    aan elke well: to each well
    aan alle putjes: to all wells
    aan alle wells: to all wells
    aan de putjes: to the wells
    aan de wells: to the wells
    per putje: per well
    putjes: wells
    putje: well
    cupjes: wells
    cupje: well
    # ("96-wells plaat": the number and its word apart first, as "96 wells plaat")
    wells plaat: well plate
    wellsplaat: well plate
    microtiterplaat: microplate
    plaat: plate
    plaatschudder: plate shaker
    plaatschudden: plate shaker
    schudder: shaker
    kolommen: columns
    kolom: column
    rijen: rows
    rij: row
    lege: empty
    leeg: empty
    overige: remaining
    resterende: remaining
    # liquids
    monsters: samples
    monster: sample
    stalen: samples
    staal: sample
    standaarden: standards
    standaard: standard
    standaardreeks: standard series
    standaardcurve: standard curve
    blanco: blank
    blanco's: blanks
    controles: controls
    controle: control
    wasbuffer: wash buffer
    lysisbuffer: lysis buffer
    substraatbuffer: substrate buffer
    substraatoplossing: substrate solution
    substraat: substrate
    stopoplossing: stop solution
    oplossing: solution
    vloeistof: liquid
    inhoud: contents
    reagens: reagent
    werkreagens: working reagent
    werkoplossing: working solution
    verdunningsreeks: dilution series
    verhouding: ratio
    folie: sealing film
    afdekfolie: sealing film
    reagentia: reagents
    zwavelzuur: sulfuric acid
    zoutzuur: hydrochloric acid
    kweekmedium: culture medium
    medium: medium
    cellen: cells
    cellaag: cell layer
    reactie: reaction
    de reactie: the reaction
    water: water
    gedestilleerd water: distilled water
    conjugaat: conjugate
    antilichaam: antibody
    # reads
    absorptie: absorbance
    absorbantie: absorbance
    extinctie: absorbance
    optische dichtheid: optical density
    fluorescentie: fluorescence
    golflengte: wavelength
    referentiegolflengte: reference wavelength
    referentie: reference
    # times, temperatures, conditions
    minuten: minutes
    minuut: minute
    een uur: 1 h
    een half uur: 30 min
    half uur: 30 min
    uur: h
    seconden: seconds
    seconde: second
    een nacht: overnight
    overnacht: overnight
    "'s nachts": overnight
    kamertemperatuur: room temperature
    op kamertemperatuur: at room temperature
    kt: RT
    in het donker: in the dark
    donker houden: keep in the dark
    donker: dark
    beschermd tegen licht: protected from light
    afgeschermd van licht: protected from light
    "binnen #": within
    onmiddellijk: immediately
    direct: directly
    meteen: immediately
    voorzichtig: gently
    zacht: gently
    goed: thoroughly
    vers: fresh
    toeren per minuut: rpm
    tpm: rpm
    # counts
    keer: times
    maal: times
    eenmaal: once
    eens: once
    tweemaal: twice
    driemaal: three times
    viermaal: four times
    vijfmaal: five times
    één: one
    twee: two
    drie: three
    vier: four
    vijf: five
    zes: six
    zeven: seven
    acht: eight
    negen: nine
    tien: ten
    in duplo: in duplicate
    in triplo: in triplicate
    # steps that refer to another
    zoals in stap: as in step
    zoals beschreven: as described
    zoals hierboven: as above
    stap: step
    stappen: steps
    # function words
    de: the
    het: the
    een: a
    deze: these
    die: those
    dit: this
    elk: each
    elke: each
    ieder: each
    iedere: each
    alle: all
    ook: also
    van: of
    met: with
    zonder: without
    bij: at
    op: "on"
    aan: to
    naar: to
    uit de: from the
    uit: from
    in: in
    voor gebruik: before use
    vlak voor: just before
    voor het: before the
    voor: for
    na het: after the
    na de: after the
    na: after
    tijdens: during
    gedurende: for
    tot: to
    en: and
    of: or
    dan: then
    daarna: then
    vervolgens: then
    eerst: first
    nu: now
    tenslotte: finally
    ten slotte: finally
    tot slot: finally
    opnieuw: again
    nogmaals: again
    ongeveer: about
    als: as
    ze: they
    pas: only
    mee: along
    te: to
    # cells on the plate before the run (parse/plate_start.py)
    uitgezaaid: seeded
    gezaaid: seeded
    de dag ervoor: the day before
    gekweekte: cultured
