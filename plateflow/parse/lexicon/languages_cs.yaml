# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows (see languages_de.yaml for the
# keys). This file: Czech, its verbs and function words; its nouns, which change their ending
# with their case ("jamka", "do každé jamky", "v jamkách", "z jamek"), are in
# languages_cs_nouns.yaml. A Czech instruction opens with its imperative ("Napipetujte 100 µl
# konjugátu do každé jamky") or its infinitive ("Přidat 100 µl ..."), with a reflexive
# passive ("přidá se", "inkubuje se") in a recipe; the verb says it alone. A negative verb is
# one word ("nepipetujte": do not pipette), so its forms are listed under "do not ...".
# "po 100 µl" is "100 µl each": before a number "po" says nothing, before a duration it is
# "after"; "do 30 minut" is "within 30 minutes". Decimal commas ("0,5 ml"); "3×" is 3 times.
# `verbs` and `forms` (here and in languages_cs_nouns.yaml): each English word and the Czech
# forms that all read as it (a word of `words` wins over a form); `verbs` are also the words
# a fronted object goes after (`fronted_objects`).
cs:
  # (words no other read language writes, and spelled as Slovak does not: "při", not "pri";
  # "jamek", not "jamiek"; not "jamky", "napipetujte", "inkubujte", "roztoku", which Slovak
  # writes the same, nor "do", "na", "minut", which Polish writes)
  markers: [přidejte, přidat, promyjte, promýt, propláchněte, jamek, jamce, jamkám,
            destičku, destičky, destičce, destičkou, každé, každou, pokojové, laboratorní,
            teplotě, při, tmě, změřte, změřit, vzorků, vzorek, nebo, podle, roztokem,
            promývacího, promývací, promývacím, ředicího, třepačce, přikryjte, odsajte]
  decimal_comma: true
  # "2-8 °C" is written with a dash; "od 2 do 8 °C" says the same
  range_words: [do]
  # a clause may open with its object before the verb ("Jamky promyjte 3×": the wells wash
  # 3 times): the object goes after the verb (parse/object_first.py); where a clause starts:
  # a sentence's start, a comma, or one of the openers
  fronted_objects: [jamky, jamku, destičku, destičky, mikrodestičku, mikrotitrační destičku,
                    stripy, obsah, obsah jamek, obsah jamky, obsah destičky, absorbanci,
                    fluorescenci, luminiscenci, reakci, enzymatickou reakci]
  openers: [a, poté, potom, pak, následně, nejprve, znovu, opět]
  # the verbs, their imperative ("přidejte", "přidej"), infinitive ("přidat") and reflexive
  # passive ("přidá se") forms, by the English verb they read as
  verbs:
    add: [přidejte, přidej, přidat, přidávejte, přidávat, přidá se, se přidá, přidávají se,
          se přidávají, dodejte, dodat, doplňte, doplnit]
    pipette: [napipetujte, napipetuj, napipetovat, pipetujte, pipetuj, pipetovat, odpipetujte,
              odpipetovat, pipetuje se, se pipetuje, napipetuje se, naneste, nanést]
    dispense: [dávkujte, dávkovat, nadávkujte, nadávkovat, rozpipetujte, rozpipetovat]
    fill: [naplňte, naplnit]
    incubate: [inkubujte, inkubuj, inkubovat, inkubuje se, se inkubuje, nechte inkubovat,
               ponechte inkubovat]
    wash: [promyjte, promyj, promýt, promývejte, promývat, propláchněte, propláchnout,
           promyje se, se promyje, promývá se]
    aspirate: [odsajte, odsaj, odsát, odsávejte, odsávat, aspirujte, aspirovat, odsaje se]
    remove: [odstraňte, odstranit, odeberte, odebrat]
    discard: [vylijte, vylít, vyklepejte obsah, vyklepat obsah]
    empty: [vyprázdněte, vyprázdnit]
    read: [změřte, změřit, měřte, měřit, změří se, odečtěte absorbanci, odečíst absorbanci,
           odečítejte absorbanci, proměřte, proměřit]
    shake: [protřepejte, protřepat, třepejte, třepat, protřepávejte, krátce protřepejte,
            krátce jemně protřepejte, jemně protřepejte]
    mix: [promíchejte, promíchat, zamíchejte, zamíchat, smíchejte, smíchat, krátce promíchejte,
          jemně promíchejte]
    cover: [přikryjte, přikrýt, zakryjte, zakrýt, překryjte, překrýt]
    seal: [přelepte, přelepit, zalepte, zalepit, utěsněte]
    stop: [zastavte, zastavit, zastaví se, ukončete, ukončit]
    wait: [počkejte, počkat, vyčkejte, vyčkat]
    let stand: [ponechte, ponechat, nechte stát, nechat stát, nechte, nechat]
    tap: [vyklepejte, vyklepat, vyklepte, poklepejte, poklepat, oklepejte]
    dry: [osušte, osušit, vysušte, vysušit]
    dilute: [nařeďte, naředit, řeďte, ředit, zřeďte, zředit]
    diluted: [naředěný, naředěná, naředěné, naředěného, naředěných, naředěným, naředěnými,
              zředěný, zředěná, zředěné, zředěného, zředěných]
    prepare: [připravte, připravit]
    dissolve: [rozpusťte, rozpustit]
    reconstitute: [rekonstituujte, rekonstituovat]
    thaw: [rozmrazte, rozmrazit]
    store: [uchovávejte, uchovávat, skladujte, skladovat]
    centrifuge: [centrifugujte, centrifugovat, odstřeďte, odstředit]
    vortex: [vortexujte, vortexovat, zvortexujte]
    repeat: [opakujte, opakovat, zopakujte]
    transfer: [přeneste, přenést, převeďte, převést]
    place: [vložte, vložit, umístěte, umístit, postavte]
    protect from light: [chraňte před světlem, chránit před světlem]
    bring to room temperature: [vytemperujte na pokojovou teplotu,
                                vytemperujte na laboratorní teplotu,
                                vytemperovat na pokojovou teplotu,
                                vytemperovat na laboratorní teplotu,
                                nechte vytemperovat na pokojovou teplotu,
                                nechte vytemperovat na laboratorní teplotu]
    bring: [vytemperujte, vytemperovat]
    seed: [vysejte, vysít, nasaďte, nasadit]
    # the one-word negative: "nepipetujte" is "do not pipette"
    do not pipette: [nepipetujte, nepipetovat, nepipetuje se, se nepipetuje]
    do not add: [nepřidávejte, nepřidávat]
    do not dilute: [neřeďte, neředit, neředí se]
    do not use: [nepoužívejte, nepoužívat]
    do not wash: [nepromývejte]
  forms:
    fresh: [čerstvý, čerstvá, čerstvé, čerstvého, čerstvou, čerstvým]
    incubation: [inkubace, inkubaci, inkubací]
    # the washing a step names ("Po posledním promytí": after the last wash)
    wash: [promytí, promývání, promytím]
    washes: [promytími]
    by adding: [přidáním, napipetováním]
    by tapping: [poklepáním, poklepem]
    protected from light: [chráněné před světlem, bez přístupu světla]
    "": [se, je]
    note: [poznámka, pozn.]
    caution: [upozornění]
    important: [důležité]
  words:
    # how long a colour or signal lasts ("Zbarvení je stabilní 60 minut"): a remark
    jsou: are
    stabilní: stable
    # times, temperatures, conditions
    při pokojové teplotě: at room temperature
    při laboratorní teplotě: at room temperature
    při teplotě místnosti: at room temperature
    pokojová teplota: room temperature
    pokojové teplotě: room temperature
    pokojovou teplotu: room temperature
    laboratorní teplota: room temperature
    laboratorní teplotě: room temperature
    laboratorní teplotu: room temperature
    na pokojovou teplotu: to room temperature
    na laboratorní teplotu: to room temperature
    při teplotě: at
    teplotě: temperature
    teploty: temperature
    teplota: temperature
    ve tmě: in the dark
    v temnu: in the dark
    v temnu a chladu: in the dark
    ve tmě na třepačce: in the dark on a shaker
    tmě: dark
    na ledu: on ice
    přes noc: overnight
    "po dobu #": for
    "během #": within
    "do #": within
    "po #": after
    # ("po 100 µl": 100 µl each; after "po #", which a duration follows)
    "po #n": ""
    minuta: minute
    minutu: minute
    minuty: minutes
    minut: minutes
    minutách: minutes
    minutami: minutes
    hodina: hour
    hodinu: hour
    po dobu jedné hodiny: for 1 hour
    # (the genitive after a number: "po dobu 1 hodiny", for 1 hour)
    1 hodiny: 1 hour
    jedné hodiny: 1 hour
    hodiny: hours
    hodin: hours
    hodinách: hours
    hodinami: hours
    půl hodiny: 30 min
    hod.: h
    hod: h
    sekunda: second
    sekundy: seconds
    sekund: seconds
    sekundách: seconds
    ot./min: rpm
    ot/min: rpm
    otáček za minutu: rpm
    důkladně: thoroughly
    jemně: gently
    opatrně: gently
    ihned: immediately
    okamžitě: immediately
    bezprostředně: immediately
    krátce: briefly
    čerstvě: freshly
    # counts ("3krát", "třikrát", "3×")
    krát: times
    # (the count and "krát" run together: "3krát")
    2krát: 2 times
    3krát: 3 times
    4krát: 4 times
    5krát: 5 times
    6krát: 6 times
    8krát: 8 times
    10krát: 10 times
    jednou: once
    dvakrát: twice
    třikrát: three times
    čtyřikrát: four times
    pětkrát: five times
    šestkrát: six times
    pokaždé: each time
    jeden: one
    jedna: one
    dva: two
    dvě: two
    tři: three
    čtyři: four
    pět: five
    šest: six
    v duplikátu: in duplicate
    v duplikátech: in duplicate
    v dubletech: in duplicate
    v triplikátu: in triplicate
    v triplikátech: in triplicate
    # steps that refer to another
    stejně jako v bodě: as in step
    stejně jako v kroku: as in step
    jako v bodě: as in step
    jako v kroku: as in step
    jak je popsáno v bodě: as described in step
    viz bod: see step
    bodě: step
    bod: step
    kroku: step
    krok: step
    # function words
    do: to
    na: "on"
    v: in
    ve: in
    z: from
    ze: from
    # (not "s", with: after a number it is the seconds, "30 s"; the instrumental after it says
    # the "with" itself, "s promývacím roztokem")
    při: at
    po: after
    před použitím: before use
    před zahájením: before starting
    před: before
    během: during
    bez: without
    od: from
    pro: for
    a: and
    i: and
    nebo: or
    či: or
    ani: nor
    poté: then
    potom: then
    pak: then
    následně: then
    nejprve: first
    znovu: again
    opět: again
    nakonec: finally
    asi: about
    přibližně: about
    cca: about
    cca.: about
    např.: e.g.
    tj.: i.e.
    podle: according to
    dle: according to
    podle schématu: according to the layout
    podle schématu rozložení: according to the layout
    podle schématu pipetování: according to the layout
    tak, aby: so that
    aby: so that
    který: that
    která: that
    které: that
    ten: this
    ta: this
    to: this
    této: this
    tomto: this
    tyto: these
    těchto: these
    každý: each
    každé: each
    každou: each
    každá: each
    každém: each
    všechny: all
    všech: all
    všem: all
    všemi: all
    všechna: all
    zbývající: remaining
    zbývajících: remaining
    příslušných: the appropriate
    příslušné: the appropriate
    odpovídajících: the appropriate
    kromě: except
    proti: against
    doporučená: recommended
    doporučený: recommended
    doporučené: recommended
    doporučuje se: it is recommended
    včetně: including
    ve stejném pořadí: in the same order
    stejném pořadí: the same order
    pořadí: order
    mezi: between
    jednotlivými: individual
    posledním: last
    poslední: last
    prvním: first
    # cells on the plate before the run (parse/plate_start.py)
    byly vysety: were seeded
    den předem: the day before
    předchozí den: the day before
