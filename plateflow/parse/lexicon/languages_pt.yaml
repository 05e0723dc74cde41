# Kit procedures in other languages are read by the same grammar: each sentence is first
# rewritten word by word into the English the reader knows (see languages_es.yaml for the
# keys). This file: Portuguese, of Brazil and of Portugal ("controle"/"controlo",
# "solução de parada"/"solução de paragem", "detecção"/"deteção"). Its word order is the
# English one (verb first: "Adicione 100 µL do conjugado em cada poço"), so it needs no final
# verbs. A phrase ending in " #n" is rewritten only before a number: "a 37 °C" is "at 37 °C",
# where "a solução" is "the solution".
pt:
  # (words no Spanish or Italian text uses: "poços", "com", "uma", "não", "vezes", "das" - not
  # "placa", "lavar", "minutos", "cada", "durante", which Spanish shares - so that a Spanish
  # text keeps its language and a Portuguese one is not taken for Spanish)
  # (not "dos", Spanish "two"; "do" and "na", Polish and Dutch words; "ou", French "or")
  markers: [poço, poços, cavidade, cavidades, com, uma, não, após, até, ao, aos, das, pelo,
            pela, nos, nas, em, "no", da, vezes, solução, soluções, lavagem, lavagens, escuro,
            adicionar, adicione, pipetar, pipete, leia, deixe, transfira, meça, misture, aguarde,
            amostra, amostras, tampão, então, seguida]
  decimal_comma: true
  # "de 2 a 8 °C", "2 até 3 horas", "poços B2 a G11": a range, the word between its two ends
  # read as "to" (elsewhere "a" is "the" or "at")
  range_words: [a, até]
  # a verb's object pronoun after a hyphen ("incube-a", "lave-os", "cubra-a"): the plate or its
  # wells, said by the verb's object already; "-se" of a methods section's passive ("adicionou-se")
  enclitics: [a, o, as, os, la, lo, las, los, se]
  words:
    # how long a colour or signal lasts ("a cor é estável por 30 minutos"): a remark
    é: is
    são: are
    estável: stable
    estáveis: stable
    permanece: remains
    permanecem: remain
    # verbs: the infinitive of kit manuals, the imperative ("adicione", "pipete") and its
    # plural ("adicionem") of Brazilian and European texts
    adicionar: add
    adicione: add
    adicionem: add
    acrescentar: add
    acrescente: add
    juntar: add
    junte: add
    colocar: put
    coloque: put
    coloquem: put
    solubilizar: dissolve
    solubilize: dissolve
    dissolver: dissolve
    dissolva: dissolve
    apenas: only
    somente: only
    corante: dye
    corantes: dyes
    metanol: methanol
    etanol: ethanol
    viabilidade: viability
    dispensar: dispense
    dispense: dispense
    distribuir: dispense
    distribua: dispense
    pipetar: pipette
    pipete: pipette
    pipetem: pipette
    carregar: load
    carregue: load
    incubar: incubate
    incube: incubate
    incubem: incubate
    lavar: wash
    lave: wash
    lavem: wash
    enxaguar: rinse
    enxágue: rinse
    enxague: rinse
    aspirar: aspirate
    aspire: aspirate
    retirar: remove
    retire: remove
    remover: remove
    remova: remove
    esvaziar: empty
    esvazie: empty
    descartar: discard
    descarte: discard
    desprezar: discard
    despreze: discard
    inverter: invert
    inverta: invert
    bater: tap
    bata: tap
    secar: dry
    seque: dry
    ler: read
    leia: read
    leiam: read
    medir: read
    meça: read
    efetuar a leitura: read
    faça a leitura: read
    fazer a leitura: read
    agitar: shake
    agite: shake
    misturar: mix
    misture: mix
    homogeneizar: mix
    homogeneíze: mix
    homogeneize: mix
    cobrir: cover
    cubra: cover
    tampar: cover
    tampe: cover
    tapar: cover
    tape: cover
    selar: seal
    sele: seal
    vedar: seal
    vede: seal
    transferir: transfer
    transfira: transfer
    repetir: repeat
    repita: repeat
    deixar: leave
    deixe: leave
    aguardar: wait
    aguarde: wait
    esperar: wait
    espere: wait
    diluir: dilute
    dilua: dilute
    preparar: prepare
    prepare: prepare
    reconstituir: reconstitute
    reconstitua: reconstitute
    levar: bring
    leve: bring
    centrifugar: centrifuge
    centrifugue: centrifuge
    conservar: store
    conserve: store
    armazenar: store
    armazene: store
    calcular: calculate
    calcule: calculate
    construir: construct
    usar: use
    use: use
    utilizar: use
    utilize: use
    realizar: perform
    realize: perform
    efetuar: perform
    efetue: perform
    efectuar: perform
    efectue: perform
    encher: fill
    encha: fill
    parar a reação: stop the reaction
    pare a reação: stop the reaction
    interromper a reação: stop the reaction
    interrompa a reação: stop the reaction
    bloquear a reação: stop the reaction
    bloqueie a reação: stop the reaction
    reação: reaction
    adicionando: by adding
    transferindo: transferring
    misturando: mixing
    continuar: continue
    continue: continue
    # the same verbs told to "tu" (a practical in Portugal: "Adiciona 100 µL ...", "Lê a
    # placa ...")
    adiciona: add
    pipeta: pipette
    incuba: incubate
    lava: wash
    lê: read
    agita: shake
    deixa: leave
    retira: remove
    descarta: discard
    transfere: transfer
    mistura: mix
    cobre: cover
    aguarda: wait
    mede: read
    # a methods section's past ("adicionou-se", "foram adicionados 100 µL de ...", "as placas
    # foram incubadas"): the verb first or after its subject, read as the English past
    foram adicionados: added
    foram adicionadas: added
    foi adicionado: added
    foi adicionada: added
    foram pipetados: pipetted
    foram pipetadas: pipetted
    foi pipetado: pipetted
    foram distribuídos: dispensed
    foram distribuídas: dispensed
    foram transferidos: transferred
    foram transferidas: transferred
    adicionou: added
    adicionaram: added
    pipetou: pipetted
    pipetaram: pipetted
    incubou: incubated
    incubaram: incubated
    lavou: washed
    lavaram: washed
    leu: read
    leram: read
    mediu: read
    transferiu: transferred
    bloqueou: blocked
    foi: was
    foram: were
    incubada: incubated
    incubadas: incubated
    incubado: incubated
    incubados: incubated
    lavada: washed
    lavadas: washed
    lavados: washed
    lida: read
    lidas: read
    agitada: shaken
    agitadas: shaken
    placas: plates
    faça: make
    fazer: make
    faça as diluições: make the dilutions
    deixar de molho: soak
    deixe de molho: soak
    de molho: soaking
    bloquear: block
    bloqueie: block
    sensibilizar: coat
    sensibilize: coat
    revestir: coat
    revista: coat
    pipeta multicanal: multichannel pipette
    multicanal: multichannel
    ponteiras: tips
    ponteira: tip
    usando: using
    # the plate and its wells ("cavidade" in some Brazilian kits)
    em cada um dos poços: to each well
    a cada um dos poços: to each well
    em cada poço: to each well
    a cada poço: to each well
    para cada poço: to each well
    em todos os poços: to all wells
    a todos os poços: to all wells
    em cada cavidade: to each well
    a cada cavidade: to each well
    em todas as cavidades: to all wells
    por poço: per well
    por cavidade: per well
    nos poços correspondentes: to the corresponding wells
    nos respectivos poços: to the respective wells
    nos respetivos poços: to the respective wells
    nos poços respectivos: to the respective wells
    nos poços respetivos: to the respective wells
    nos poços designados: to the designated wells
    nos poços apropriados: to the appropriate wells
    nos poços adequados: to the appropriate wells
    nos poços: to the wells
    no poço: to the well
    aos poços: to the wells
    ao poço: to the well
    nas cavidades: to the wells
    dos poços: from the wells
    nos poços restantes: to the remaining wells
    aos poços restantes: to the remaining wells
    poços restantes: remaining wells
    restantes: remaining
    nos mesmos poços: to the same wells
    aos mesmos poços: to the same wells
    mesmos poços: same wells
    poços do branco: blank wells
    poços dos brancos: blank wells
    poços de branco: blank wells
    poços dos padrões: standard wells
    poços das amostras: sample wells
    poços dos controles: control wells
    poços dos controlos: control wells
    das cavidades: from the wells
    poços: wells
    poço: well
    cavidades: wells
    cavidade: well
    microplaca: microplate
    tubos de ensaio: test tubes
    tubo de ensaio: test tube
    microtubos: microtubes
    microtubo: microtube
    tubos: tubes
    tubo: tube
    frascos: bottles
    frasco: bottle
    cubeta: cuvette
    cubetas: cuvettes
    vórtex: vortex
    reservatório: reservoir
    placa: plate
    # liquids
    amostras diluídas: diluted samples
    soros diluídos: diluted sera
    soro: serum
    soros: sera
    amostras: samples
    amostra: sample
    padrões: standards
    padrão: standard
    calibradores: calibrators
    calibrador: calibrator
    controle negativo: negative control
    controle positivo: positive control
    controlo negativo: negative control
    controlo positivo: positive control
    controles negativos: negative controls
    controles positivos: positive controls
    controles: controls
    controle: control
    controlos: controls
    controlo: control
    brancos: blanks
    branco: blank
    conjugado enzimático: enzyme conjugate
    conjugado: conjugate
    solução de substrato: substrate solution
    solução substrato: substrate solution
    substrato: substrate
    solução de lavagem concentrada: wash solution concentrate
    solução de lavagem diluída: diluted wash solution
    tampão de lavagem: wash buffer
    solução de lavagem: wash solution
    solução de parada: stop solution
    solução de paragem: stop solution
    solução stop: stop solution
    solução bloqueadora: stop solution
    anticorpo de detecção: detection antibody
    anticorpo de deteção: detection antibody
    anticorpo biotinilado: biotinylated antibody
    anticorpo secundário: secondary antibody
    anticorpo primário: primary antibody
    anticorpo de captura: capture antibody
    anticorpos: antibodies
    anticorpo: antibody
    estreptavidina: streptavidin
    biotinilado: biotinylated
    água destilada: distilled water
    água deionizada: deionized water
    todos os reagentes: all reagents
    reagentes: reagents
    reagente: reagent
    soluções: solutions
    solução: solution
    conteúdo: contents
    tampão de diluição: dilution buffer
    diluente: diluent
    tampão carbonato-bicarbonato: carbonate-bicarbonate buffer
    tampão carbonato: carbonate buffer
    tampão fosfato: phosphate buffer
    tampão: buffer
    lavagens: washes
    lavagem: wash
    película adesiva: adhesive film
    selador adesivo: adhesive seal
    selo adesivo: adhesive seal
    película: film
    filme adesivo: adhesive film
    filme: film
    solução de bloqueio: blocking solution
    tampão de bloqueio: blocking buffer
    bloqueio: blocking
    sobrenadante: supernatant
    papel absorvente: absorbent paper
    papel toalha: absorbent paper
    diluições seriadas: serial dilutions
    diluição seriada: serial dilution
    diluições em série: serial dilutions
    diluição em série: serial dilution
    concentrado: concentrate
    antígeno: antigen
    antigénio: antigen
    pela mesma ordem: in the same order
    na mesma ordem: in the same order
    placa de diluição: dilution plate
    ácido sulfúrico: sulfuric acid
    ácido clorídrico: hydrochloric acid
    pipetando para cima e para baixo: by pipetting up and down
    por pipetagem: by pipetting
    pipetagem: pipetting
    de todos os poços: from all wells
    diluições: dilutions
    diluição: dilution
    placa revestida: coated plate
    revestida: coated
    em repouso: standing
    sem agitação: without shaking
    # (the read, times, references, rows and function words: languages_pt_phrases.yaml)
