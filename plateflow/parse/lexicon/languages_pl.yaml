# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows (see languages_de.yaml for the
# keys). This file: Polish, its verbs and function words; its nouns, which change their ending
# with their case ("dołek", "do każdego dołka", "w dołkach"), are in languages_pl_nouns.yaml.
# A Polish instruction opens with its infinitive ("Dodać 100 µl koniugatu do każdego
# dołka"), with the imperative ("Dodaj ...") or after "należy" ("Należy dodać ...", one
# should add); the verb says it alone. "po 100 µl" is "100 µl each": before a number "po"
# says nothing, before a duration it is "after". Decimal commas ("0,5 ml", "0,3 ml").
# `verbs` and `forms` (here and in languages_pl_nouns.yaml): each English word and the Polish
# forms that all read as it (a word of `words` wins over a form); `verbs` are also the words
# a fronted object goes after (`fronted_objects`).
pl:
  # (words no other language read writes: not "do", "na", "minut" or "z")
  markers: [dodać, dodaj, inkubować, inkubuj, dołka, dołków, dołkach, dołku, studzienki,
            studzienek, studzienkach, płytkę, płytki, płukać, przepłukać, przemyć, razy,
            każdego, każdej, roztworu, buforu, temperaturze, pokojowej, ciemności, należy,
            odczytać, zmierzyć, absorbancję, przy, się, oraz, w]
  decimal_comma: true
  # "2-8 °C" is written with a dash; "od 2 do 8 °C" says the same
  range_words: [do]
  # a recipe's clause may close with its infinitive ("Kalibratorów nie rozcieńczać")
  final_verbs: [rozcieńczać, rozcieńczyć, wytrząsać, wstrząsać, mieszać, wymieszać]
  # a clause may open with its object before the verb ("Płytkę przemyć 3 razy": the plate
  # wash 3 times): the object goes after the verb (parse/object_first.py); where a clause
  # starts: a sentence's start, a comma, or one of the openers
  fronted_objects: [płytkę, płytki, mikropłytkę, dołki, studzienki, paski, zawartość,
                    zawartość płytki, zawartość dołków, zawartość studzienek, absorbancję,
                    fluorescencję, luminescencję]
  openers: [i, oraz, następnie, potem, najpierw, ponownie]
  # the verbs, their infinitive ("dodać"), imperative ("dodaj", "dodajcie") and impersonal
  # ("dodaje się") forms, by the English verb they read as
  verbs:
    add: [dodać, dodaj, dodajcie, dodawać, dodaje się, dodać po, dodaj po, dodawać po]
    pipette: [pipetować, pipetuj, odpipetować, odpipetuj, napipetować, napipetuj,
              pipetuje się, nanieść, nanieś, nanosić, nakroplić]
    dispense: [rozdozować, rozdozuj, rozpipetować, rozpipetuj, rozlać, rozlej]
    fill: [napełnić, napełnij, wypełnić, wypełnij]
    incubate: [inkubować, inkubuj, zainkubować, zainkubuj, inkubuje się]
    wash: [płukać, płucz, przepłukać, przepłucz, wypłukać, wypłucz, przemyć, przemyj, przemywać,
           myć, umyć, płucze się]
    aspirate: [odessać, odessij, odsysać, aspirować, zaaspirować, odciągnąć]
    remove: [usunąć, usuń, usuwać, odrzucić, odrzuć]
    discard: [wylać, wylej, wyrzucić, wyrzuć]
    empty: [opróżnić, opróżnij]
    read: [odczytać, odczytaj, odczytywać, zmierzyć, zmierz, mierzyć, zmierzyć absorbancję]
    shake: [wytrząsać, wytrząsaj, wytrząsnąć, wstrząsać, wstrząsnąć, wstrząśnij]
    mix: [mieszać, wymieszać, wymieszaj, zamieszać, zamieszaj, zmieszać]
    cover: [przykryć, przykryj, zakryć, zakryj]
    seal: [okleić, oklej, zakleić, zaklej, uszczelnić]
    stop: [zatrzymać, zatrzymaj, zahamować]
    wait: [odczekać, odczekaj, poczekać, poczekaj, czekać]
    let stand: [pozostawić, pozostaw, zostawić, zostaw]
    tap: [ostukać, ostukaj, opukać, opukaj, wystukać, wystukaj]
    dry: [osuszyć, osusz, wysuszyć, wysusz]
    dilute: [rozcieńczyć, rozcieńcz, rozcieńczać]
    diluted: [rozcieńczony, rozcieńczona, rozcieńczone, rozcieńczonego, rozcieńczonej,
              rozcieńczonych, rozcieńczonym, rozcieńczonymi]
    prepare: [przygotować, przygotuj, sporządzić, sporządź]
    dissolve: [rozpuścić, rozpuść]
    reconstitute: [rekonstytuować, odtworzyć]
    thaw: [rozmrozić, rozmroź]
    store: [przechowywać, przechowuj]
    centrifuge: [odwirować, odwiruj, wirować]
    vortex: [worteksować, zworteksować]
    repeat: [powtórzyć, powtórz]
    transfer: [przenieść, przenieś, przełożyć]
    place: [umieścić, umieść, włożyć, włóż, wstawić, wstaw]
    protect from light: [chronić przed światłem, chroń przed światłem]
    bring: [doprowadzić, doprowadź]
    seed: [wysiać, wysiej]
  forms:
    fresh: [świeży, świeża, świeże, świeżej, świeżego, świeżą, świeżym]
    incubation: [inkubacja, inkubacji, inkubację, inkubacją]
    # the washing a step names ("Płukanie jak w punkcie 3": wash as in step 3)
    wash: [płukanie, płukania, płukaniu, płukań, przemywanie, przemywania, przemywaniu]
    protected from light: [chroniąc przed światłem, bez dostępu światła, bez dostępu do światła]
    # an instruction's frame: "należy dodać" (one should add) is "add"
    "": [należy, trzeba, się]
    do not: [nie należy, nie, nigdy nie]
    note: [uwaga, uwagi]
    important: [ważne]
  words:
    # how long a colour or signal lasts ("Barwa jest stabilna 60 minut"): a remark
    jest: is
    są: are
    stabilny: stable
    stabilna: stable
    stabilne: stable
    zmienia: changes
    # times, temperatures, conditions
    w temperaturze pokojowej: at room temperature
    w temp. pokojowej: at room temperature
    w temperaturze otoczenia: at room temperature
    temperaturze pokojowej: room temperature
    temperatury pokojowej: room temperature
    temperatura pokojowa: room temperature
    do temperatury pokojowej: to room temperature
    w temperaturze: at
    temperaturze: temperature
    temperatury: temperature
    w ciemności: in the dark
    w ciemnym miejscu: in the dark
    w ciemni: in the dark
    ciemności: dark
    na lodzie: on ice
    przez noc: overnight
    przez całą noc: overnight
    na noc: overnight
    "przez #": for
    "w ciągu #": within
    "po #": after
    # ("po 100 µl": 100 µl each; after "po #", which a duration follows)
    "po #n": ""
    minuta: minute
    minutę: minute
    minuty: minutes
    minut: minutes
    minutach: minutes
    minutami: minutes
    godzina: hour
    godzinę: hour
    przez godzinę: for 1 hour
    przez pół godziny: for 30 min
    pół godziny: 30 min
    godziny: hours
    godzin: hours
    godzinach: hours
    godz.: h
    sekunda: second
    sekundy: seconds
    sekund: seconds
    sekundach: seconds
    sek.: s
    obr/min: rpm
    obr./min: rpm
    obrotów na minutę: rpm
    dokładnie: thoroughly
    delikatnie: gently
    ostrożnie: gently
    natychmiast: immediately
    bezpośrednio: directly
    niezwłocznie: immediately
    krótko: briefly
    świeżo: freshly
    # counts ("3 razy", "trzykrotnie", "3-krotnie")
    raz: once
    jeden raz: once
    dwa razy: twice
    razy: times
    krotnie: times
    dwukrotnie: twice
    trzykrotnie: three times
    czterokrotnie: four times
    pięciokrotnie: five times
    sześciokrotnie: six times
    każdorazowo: each time
    za każdym razem: each time
    jeden: one
    jedna: one
    dwa: two
    dwie: two
    trzy: three
    cztery: four
    pięć: five
    sześć: six
    w duplikatach: in duplicate
    w duplikacie: in duplicate
    w dwóch powtórzeniach: in duplicate
    w triplikatach: in triplicate
    w trzech powtórzeniach: in triplicate
    # steps that refer to another
    jak w punkcie: as in step
    jak w kroku: as in step
    jak opisano w punkcie: as described in step
    jak opisano: as described
    patrz punkt: see step
    punkcie: step
    punkt: step
    kroku: step
    krok: step
    # function words
    do: to
    na: "on"
    w: in
    we: in
    z: from
    ze: from
    przy: at
    po: after
    przed użyciem: before use
    przed: before
    podczas: during
    przez: through
    bez: without
    od: from
    dla: for
    oraz: and
    i: and
    a: and
    lub: or
    albo: or
    następnie: then
    potem: then
    nastepnie: then
    najpierw: first
    ponownie: again
    jeszcze raz: again
    na koniec: finally
    około: about
    # (not "ok.": the sentence splitter would read it as an abbreviation in every language,
    # and "Prep ok. Then ..." is two sentences)
    np.: e.g.
    tj.: i.e.
    zgodnie z: according to
    według: according to
    tak aby: so that
    aby: so that
    który: that
    która: that
    które: that
    je: them
    go: it
    ją: it
    ten: this
    ta: this
    to: this
    tej: this
    tym: this
    te: these
    tych: these
    każdy: each
    każdego: each
    każdej: each
    każdym: each
    każdą: each
    wszystkie: all
    wszystkich: all
    wszystkim: all
    pozostałe: remaining
    pozostałych: remaining
    odpowiednich: the appropriate
    odpowiednie: the appropriate
    odpowiednio: respectively
    osobnych: separate
    osobno: separately
    tej samej: the same
    tym samym: the same
    tej samej kolejności: the same order
    kolejności: order
    równolegle: in parallel
    # cells on the plate before the run (parse/plate_start.py)
    wysiano: were seeded
    wysiane: seeded
    wysiewa się: seed
    dzień wcześniej: the day before
    poprzedniego dnia: the day before
    dzień przed: the day before
