# Portuguese, second part (see languages_pt.yaml): the words of the read, times and
# temperatures, shaking and light, step references, remarks, rows and columns, function words.
# A language's words may be spread over files: the loader joins them (parse/language.py).
pt:
  words:
    # the read
    a absorbância: the absorbance
    absorbância: absorbance
    a absorvância: the absorbance
    absorvância: absorbance
    densidade óptica: optical density
    densidade ótica: optical density
    comprimento de onda de referência: reference wavelength
    comprimento de onda: wavelength
    filtro de referência: reference filter
    referência: reference
    incubação: incubation
    fluorescência: fluorescence
    luminescência: luminescence
    excitação: excitation
    emissão: emission
    leitura: reading
    etapas: steps
    etapa: step
    passos: steps
    passo: step
    # times, temperatures, shaking, light
    durante a noite: overnight
    durante toda a noite: overnight
    por toda a noite: overnight
    a noite toda: overnight
    por uma noite: overnight
    à temperatura ambiente: at room temperature
    em temperatura ambiente: at room temperature
    temperatura ambiente: room temperature
    à t.a.: at room temperature
    em t.a.: at room temperature
    t.a.: room temperature
    ta: room temperature
    horas: hours
    hora: hour
    minutos: minutes
    minuto: minute
    segundos: seconds
    vezes: times
    uma vez: once
    duas vezes: two times
    no escuro: in the dark
    ao escuro: in the dark
    em local escuro: in the dark
    em ambiente escuro: in the dark
    protegido da luz: in the dark
    protegida da luz: in the dark
    protegidos da luz: in the dark
    protegidas da luz: in the dark
    ao abrigo da luz: in the dark
    em agitador orbital: on an orbital shaker
    num agitador orbital: on an orbital shaker
    em um agitador orbital: on an orbital shaker
    em agitador de placas: on a plate shaker
    num agitador: on a shaker
    em um agitador: on a shaker
    em agitador: on a shaker
    agitador orbital: orbital shaker
    agitador: shaker
    sob agitação suave: with gentle shaking
    com agitação suave: with gentle shaking
    sob agitação: with shaking
    com agitação: with shaking
    em agitação: with shaking
    agitação: shaking
    r.p.m.: rpm
    "dentro de #": within
    "em até #": within
    "no prazo de #": within
    "nos próximos #": within
    "a #n": at
    "à #n": at
    em duplicata: in duplicate
    em duplicado: in duplicate
    em triplicata: in triplicate
    em triplicado: in triplicate
    duplicata: duplicate
    triplicata: triplicate
    dois: two
    duas: two
    três: three
    quatro: four
    cinco: five
    seis: six
    sete: seven
    oito: eight
    # a step that refers to another ("Lave como no passo 4", "conforme descrito acima")
    como no passo: as in step
    como na etapa: as in step
    como no item: as in step
    como descrito no passo: as in step
    como descrito na etapa: as in step
    como descrito no item: as in step
    conforme descrito no passo: as in step
    conforme descrito na etapa: as in step
    conforme descrito no item: as in step
    conforme o passo: as in step
    conforme o item: as in step
    conforme item: as in step
    conforme passo: as in step
    conforme a etapa: as in step
    como descrito acima: as described above
    conforme descrito acima: as described above
    como descrito anteriormente: as described above
    conforme descrito anteriormente: as described above
    ver passo: see step
    ver etapa: see step
    como acima: as above
    como antes: as before
    item: step
    # a remark's label
    notas: notes
    nota: note
    observação: note
    obs.: note
    atenção: caution
    cuidado: caution
    importante: important
    # rows and columns
    da linha: from row
    até a linha: to row
    até à linha: to row
    à linha: to row
    na linha: in row
    da coluna: from column
    até a coluna: to column
    até à coluna: to column
    à coluna: to column
    na coluna: in column
    linhas: rows
    linha: row
    colunas: columns
    coluna: column
    # cells on the plate before the run (parse/plate_start.py)
    células: cells
    célula: cell
    foram semeadas: were seeded
    semeadas: seeded
    no dia anterior: the day before
    já: already
    pré-revestida: pre-coated
    pré-sensibilizada: pre-coated
    sensibilizada: coated
    fornecida: supplied
    fornecido: supplied
    fornecidos: supplied
    meio de cultura: culture medium
    meio: medium
    # function words (after the phrases above, which are longer)
    antes do uso: before use
    antes de usar: before use
    após a última lavagem: after the last wash
    depois da última lavagem: after the last wash
    exceto: except
    excepto: except
    exceto nos: except the
    exceto os: except the
    exceto as: except the
    com exceção dos: except the
    com exceção de: except
    de acordo com o esquema: according to the layout
    conforme o esquema: according to the layout
    conforme o mapa da placa: according to the plate map
    mapa da placa: plate map
    ao final da: at the end of the
    ao final do: at the end of the
    ao final: at the end
    no final da: at the end of the
    no final do: at the end of the
    ao término da: at the end of the
    ao término do: at the end of the
    ao fim da: at the end of the
    ao fim do: at the end of the
    de acordo com: according to
    conforme: according to
    após: after
    depois de: after
    depois: then
    em seguida: then
    a seguir: then
    então: then
    logo após: immediately after
    imediatamente: immediately
    suavemente: gently
    suave: gentle
    não: do not
    esta: this
    este: this
    estas: these
    estes: these
    a cada: every
    estufa: incubator
    câmara úmida: humid chamber
    câmara húmida: humid chamber
    cuidadosamente: gently
    aproximadamente: about
    cerca de: about
    pelo menos: at least
    no mínimo: at least
    antes de: before
    cada: each
    todos os: all
    todas as: all
    ", de": ","
    ", do": ","
    ", da": ","
    ou de: or
    ou do: or
    ou da: or
    e de: and
    e do: and
    e da: and
    do: of the
    da: of the
    dos: of the
    das: of the
    "no": in the
    na: in the
    nos: in the
    nas: in the
    num: in a
    numa: in a
    ao: to the
    à: to the
    aos: to the
    às: to the
    pelo: by the
    pela: by the
    sobre: "on"
    durante: for
    por: for
    para: to
    até: to
    com: with
    c/: with
    s/: without
    sem: without
    em: in
    de: of
    um: a
    uma: a
    o: the
    a: the
    os: the
    as: the
    e: and
    ou: or
