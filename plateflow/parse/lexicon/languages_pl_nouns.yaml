# Polish (see languages_pl.yaml): the nouns of a kit procedure in the forms their case gives
# them. A noun's ending says its case: "dołek", "do każdego dołka" (to each well), "w dołkach"
# (in the wells), "z dołków" (from the wells); "buforem płuczącym" (instrumental: with wash
# buffer) says the "with" an English sentence writes, so those forms read as "with ...".
# `forms`: each English word and the Polish forms that read as it.
pl:
  forms:
    # the plate and its wells
    well: [dołek, dołka, dołku, dołkiem, studzienka, studzienki, studzienkę, studzience,
           studzienką, dołkowa, dołkowej, dołkową, dołkowy, dołkowych]
    wells: [dołki, dołków, dołkach, dołkom, dołkami, studzienek, studzienkach, studzienkom,
            studzienkami]
    to each well: [do każdego dołka, do każdej studzienki, na każdy dołek,
                   na każdą studzienkę, do każdego z dołków, do każdej ze studzienek]
    in each well: [w każdym dołku, w każdej studzience]
    from each well: [z każdego dołka, z każdej studzienki]
    to all wells: [do wszystkich dołków, do wszystkich studzienek]
    from all wells: [ze wszystkich dołków, ze wszystkich studzienek]
    to the wells: [do dołków, do studzienek]
    from the wells: [z dołków, ze studzienek]
    in the wells: [w dołkach, w studzienkach]
    per well: [na dołek, na studzienkę, na jeden dołek, na jedną studzienkę]
    plate: [płytka, płytki, płytkę, płytce, płytką, płytek, płytkach, płytkami, mikropłytka,
            mikropłytki, mikropłytkę, mikropłytce, mikropłytką]
    from the plate: [z płytki, z mikropłytki]
    on the plate: [na płytce, na płytkę]
    strip: [pasek, paska, pasku]
    strips: [paski, pasków, paskach]
    row: [rząd, rzędu, rzędzie, rzędem]
    rows: [rzędy, rzędów, rzędach]
    column: [kolumna, kolumny, kolumnę, kolumnie]
    columns: [kolumn, kolumnach]
    plate shaker: [wytrząsarka do płytek, wytrząsarki do płytek, wytrząsarce do płytek,
                   wytrząsarkę do płytek]
    orbital shaker: [wytrząsarka orbitalna, wytrząsarce orbitalnej, wytrząsarki orbitalnej]
    on a shaker: [na wytrząsarce]
    shaker: [wytrząsarka, wytrząsarki, wytrząsarce, wytrząsarkę, wytrząsarką]
    plate reader: [czytnik, czytnika, czytniku, czytnikiem, czytnik płytek, czytniku płytek]
    sealing film: [folia, folii, folię, folia samoprzylepna, folii samoprzylepnej]
    with sealing film: [folią, folią samoprzylepną]
    paper towel: [ręcznik papierowy, ręczniku papierowym, bibuła, bibule, bibułę]
    # liquids
    buffer: [bufor, buforu, buforze]
    with buffer: [buforem]
    wash buffer: [bufor płuczący, buforu płuczącego, buforze płuczącym, bufor do płukania,
                  buforu do płukania, roztwór płuczący, roztworu płuczącego, płyn płuczący,
                  płynu płuczącego]
    with wash buffer: [buforem płuczącym, buforem do płukania, roztworem płuczącym,
                       płynem płuczącym]
    working wash buffer: [roztworu roboczego buforu płuczącego,
                          roztwór roboczy buforu płuczącego]
    sample diluent: [bufor do rozcieńczania próbek, buforu do rozcieńczania próbek,
                     buforem do rozcieńczania próbek, rozcieńczalnik próbek,
                     rozcieńczalnika próbek, bufor do rozcieńczania,
                     buforem do rozcieńczania, buforu do rozcieńczania]
    solution: [roztwór, roztworu, roztworze]
    with solution: [roztworem]
    working solution: [roztwór roboczy, roztworu roboczego]
    substrate solution: [roztwór substratu, roztworu substratu]
    substrate: [substrat, substratu, substratem]
    stop solution: [roztwór zatrzymujący, roztworu zatrzymującego, roztwór stopujący,
                    roztworu stopującego, roztworem zatrzymującym, roztworem stopującym]
    conjugate: [koniugat, koniugatu, koniugatem]
    enzyme conjugate: [koniugat enzymatyczny, koniugatu enzymatycznego]
    sample: [próbka, próbki, próbkę, próbce]
    samples: [próbek, próbkami, próbkach]
    standard: [standard, standardu]
    standards: [standardy, standardów, standardami]
    calibrator: [kalibrator, kalibratora]
    calibrators: [kalibratory, kalibratorów, kalibratorami]
    control: [kontrola, kontrolę]
    controls: [kontroli, kontrolami, kontrole]
    positive control: [kontrola dodatnia, kontroli dodatniej, kontrolę dodatnią]
    negative control: [kontrola ujemna, kontroli ujemnej, kontrolę ujemną]
    # one noun, two adjectives: "kontroli dodatniej i ujemnej" is both controls
    positive and negative controls: [kontroli dodatniej i ujemnej, kontrola dodatnia i ujemna,
                                     kontrolę dodatnią i ujemną, kontrole dodatnie i ujemne]
    blank: [ślepa próba, ślepej próby, ślepą próbę]
    antibody: [przeciwciało, przeciwciała]
    antibodies: [przeciwciał, przeciwciałami]
    serum: [surowica, surowicy]
    plasma: [osocze, osocza]
    reagent: [odczynnik, odczynnika]
    reagents: [odczynniki, odczynników]
    the contents: [zawartość]
    liquid: [płyn, płynu]
    water: [woda, wody, wodzie]
    with water: [wodą]
    distilled water: [woda destylowana, wody destylowanej]
    with distilled water: [wodą destylowaną]
    deionized water: [woda dejonizowana, wody dejonizowanej]
    sulfuric acid: [kwas siarkowy, kwasu siarkowego]
    medium: [podłoże, podłoża, pożywka, pożywki, pożywkę]
    cells: [komórki, komórek, komórkami]
    test compound: [badany związek, badanego związku, badana substancja, badanej substancji]
    with test compound: [z badanym związkiem, z badaną substancją, badanym związkiem,
                         badaną substancją]
    # (the genitive follows its noun: "koncentrat buforu płuczącego", wash buffer concentrate)
    wash buffer concentrate: [koncentrat buforu płuczącego, koncentratu buforu płuczącego,
                              koncentrat buforu do płukania, koncentratu buforu do płukania]
    concentrate: [koncentrat, koncentratu]
    bottle: [butelka, butelki]
    tube: [probówka, probówki, probówce]
    tubes: [probówek, probówkach]
    # reads
    absorbance: [absorbancja, absorbancję, absorbancji, absorbancją]
    fluorescence: [fluorescencja, fluorescencję, fluorescencji]
    luminescence: [luminescencja, luminescencję, luminescencji]
    optical density: [gęstość optyczna, gęstość optyczną, gęstości optycznej]
    wavelength: [długość fali, długości fali]
    reference wavelength: [długość fali odniesienia, długości fali odniesienia,
                           fala odniesienia]
    reference: [odniesienia, referencyjna, referencyjnej]
    excitation: [wzbudzenie, wzbudzenia, wzbudzeniu, wzbudzeniem, długość fali wzbudzenia,
                 długości fali wzbudzenia]
    emission: [emisja, emisji, emisję, emisją, długość fali emisji, długości fali emisji]
    reaction: [reakcja, reakcję, reakcji]
    colour: [barwa, barwę, kolor]
