# Czech (see languages_cs.yaml): the nouns of a kit procedure in the forms their case gives
# them. A noun's ending says its case: "jamka", "do každé jamky" (to each well), "v jamkách"
# (in the wells), "z jamek" (from the wells); "promývacím roztokem" (instrumental: with wash
# buffer) says the "with" an English sentence writes, so those forms read as "with ...".
# `forms`: each English word and the Czech forms that read as it.
cs:
  forms:
    # the plate and its wells
    well: [jamka, jamce, jamku, jamkou, jamkový, jamková, jamkové]
    wells: [jamky, jamek, jamkám, jamkách, jamkami]
    to each well: [do každé jamky, do každé z jamek, na každou jamku]
    in each well: [v každé jamce, ve každé jamce]
    from each well: [z každé jamky, ze každé jamky]
    to all wells: [do všech jamek, do všech jamek destičky, do všech jamek mikrodestičky]
    from all wells: [ze všech jamek, z všech jamek]
    in all wells: [ve všech jamkách]
    to the wells: [do jamek, do jamek destičky, do jamek mikrotitrační destičky,
                   do jamek mikrodestičky]
    to the well: [do jamky, do ní]
    from the wells: [z jamek]
    in the wells: [v jamkách]
    per well: [na jamku, na jednu jamku, na 1 jamku]
    plate: [destička, destičky, destičce, destičku, destičkou, destiček, destičkách,
            mikrodestička, mikrodestičky, mikrodestičce, mikrodestičku, mikrodestičkou,
            mikrotitrační destička, mikrotitrační destičky, mikrotitrační destičce,
            mikrotitrační destičku, mikrotitrační destičkou]
    from the plate: [z destičky, z mikrodestičky]
    on the plate: [na destičce, na destičku]
    strip: [strip, stripu, proužek, proužku]
    strips: [stripy, stripů, stripech, proužky, proužků]
    frame: [rámeček, rámečku, rámečkem]
    row: [řada, řady, řadě, řadu, řádek, řádku]
    rows: [řad, řadách, řádky, řádků]
    # (row A after its noun is no "a", and: "do jamek řady A")
    row A: [řada a, řady a, řadě a, řadu a, řádek a, řádku a]
    column: [sloupec, sloupce, sloupci, sloupcem]
    columns: [sloupců, sloupcích]
    plate shaker: [třepačka destiček, třepačce destiček, třepačka na destičky,
                   třepačce na destičky, třepačku na destičky]
    orbital shaker: [orbitální třepačka, orbitální třepačce, orbitální třepačku]
    on a shaker: [na třepačce]
    on an orbital shaker: [na orbitální třepačce]
    on a plate shaker: [na třepačce destiček, na třepačce na destičky]
    shaker: [třepačka, třepačky, třepačku, třepačkou]
    plate reader: [čtečka, čtečky, čtečce, čtečku, čtečkou, fotometr, fotometru, fotometrem,
                   čtečka mikrodestiček, čtečce mikrodestiček]
    sealing film: [fólie, fólii, krycí fólie, krycí fólii, adhezivní fólie, adhezivní fólii]
    with sealing film: [fólií, krycí fólií, adhezivní fólií, samolepicí fólií]
    paper towel: [filtrační papír, filtračním papíru, filtrační papíře, buničina, buničinu,
                  buničině, savý papír, savém papíru]
    # liquids
    buffer: [pufr, pufru]
    with buffer: [pufrem]
    wash buffer: [promývací roztok, promývacího roztoku, promývacím roztoku, promývací pufr,
                  promývacího pufru, promývacím pufru, promývací roztoky]
    with wash buffer: [promývacím roztokem, promývacím pufrem]
    wash buffer concentrate: [koncentrát promývacího roztoku, koncentrátu promývacího roztoku,
                              koncentrát promývacího pufru, koncentrátu promývacího pufru]
    concentrate: [koncentrát, koncentrátu]
    sample diluent: [ředicí roztok vzorků, ředicího roztoku vzorků, ředicí pufr,
                     ředicího pufru, ředicí roztok pro vzorky, ředicího roztoku pro vzorky]
    with sample diluent: [ředicím roztokem vzorků, ředicím pufrem, ředicím roztokem pro vzorky]
    diluent: [ředicí roztok, ředicího roztoku, ředidlo, ředidla]
    with diluent: [ředicím roztokem, ředidlem]
    solution: [roztok, roztoku, roztoky]
    with solution: [roztokem]
    working solution: [pracovní roztok, pracovního roztoku]
    substrate solution: [substrátový roztok, substrátového roztoku, roztok substrátu,
                         roztoku substrátu]
    substrate: [substrát, substrátu, substrátem]
    stop solution: [stop roztok, stop roztoku, stop roztokem, stopovací roztok,
                    stopovacího roztoku, stopovacím roztokem, zastavovací roztok,
                    zastavovacího roztoku, zastavovacím roztokem, ukončovací roztok,
                    ukončovacího roztoku]
    conjugate: [konjugát, konjugátu, konjugátem]
    enzyme conjugate: [enzymový konjugát, enzymového konjugátu, enzymatický konjugát,
                       enzymatického konjugátu]
    sample: [vzorek, vzorku, vzorkem]
    samples: [vzorky, vzorků, vzorcích, vzorkům, vzorky pacientů]
    diluted samples: [naředěných vzorků, naředěné vzorky, zředěných vzorků, zředěné vzorky]
    standard: [standard, standardu]
    standards: [standardy, standardů, standardech]
    calibrator: [kalibrátor, kalibrátoru]
    calibrators: [kalibrátory, kalibrátorů, kalibrátorech]
    control: [kontrola, kontrolu]
    controls: [kontroly, kontrol, kontrolami]
    positive control: [pozitivní kontrola, pozitivní kontroly, pozitivní kontrolu]
    negative control: [negativní kontrola, negativní kontroly, negativní kontrolu]
    # one noun, two adjectives: "pozitivní a negativní kontroly" is both controls
    positive and negative controls: [pozitivní a negativní kontroly, pozitivní a negativní
                                     kontrola, pozitivní a negativní kontrolu,
                                     pozitivní a negativní kontrol]
    blank: [blanku, slepý pokus, slepého pokusu, slepou zkoušku, slepá zkouška,
            slepé zkoušky]
    antibody: [protilátka, protilátku, protilátky]
    antibodies: [protilátek, protilátkami]
    serum: [sérum, séra]
    plasma: [plazma, plazmu, plazmy]
    reagent: [činidlo, činidla]
    reagents: [činidel, činidly]
    the contents: [obsah]
    the contents of the wells: [obsah jamek]
    liquid: [tekutina, tekutiny, tekutinu, kapalina, kapaliny, kapalinu]
    water: [voda, vody, vodě]
    with water: [vodou]
    distilled water: [destilovaná voda, destilované vody, destilovanou vodu]
    with distilled water: [destilovanou vodou]
    deionized water: [deionizovaná voda, deionizované vody]
    with deionized water: [deionizovanou vodou]
    sulfuric acid: [kyselina sírová, kyseliny sírové, kyselinu sírovou]
    medium: [médium, média, kultivační médium, kultivačního média]
    cells: [buňky, buněk, buňkami]
    tube: [zkumavka, zkumavky, zkumavce, zkumavku]
    tubes: [zkumavek, zkumavkách]
    bottle: [lahvička, lahvičky, lahvičku, lahev, lahve]
    residual liquid: [zbytky tekutiny, zbytky kapaliny, zbytek tekutiny, zbytek kapaliny]
    # reads
    absorbance: [absorbance, absorbanci]
    fluorescence: [fluorescence, fluorescenci]
    luminescence: [luminiscence, luminiscenci]
    optical density: [optická hustota, optickou hustotu, optické hustoty]
    wavelength: [vlnová délka, vlnové délce, vlnové délky, vlnovou délku]
    # (a kit's "recommended" reference is the reference it reads at)
    reference wavelength: [doporučená referenční vlnová délka, doporučené referenční vlnové
                           délce, referenční vlnová délka, referenční vlnové délce,
                           referenční vlnové délky, referenční vlnovou délku]
    with reference wavelength: [s referenční vlnovou délkou, referenční vlnovou délkou]
    with wavelength: [s vlnovou délkou, vlnovou délkou]
    reference: [referenční, referenčním]
    excitation: [excitace, excitaci, excitační vlnové délce]
    emission: [emise, emisi, emisní vlnové délce]
    reaction: [reakce, reakci]
    colour: [zbarvení, barva, barvu]
