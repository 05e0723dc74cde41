# Languages the rules parser does NOT read, each with words that are common in a kit
# procedure and rare in English, German, French, Spanish, Italian, Portuguese, Dutch, Swedish,
# Polish and Czech (the languages it reads, whose markers are in languages_*.yaml; Swedish's
# leave out the words it shares with Norwegian and Danish, Czech's those it shares with
# Slovak).  A text whose words are mostly of one of these is refused with one line that names
# the language, instead of being half read through the Spanish, French or Czech tables
# (parse/unread_language.py).
"no":
  name: Norwegian
  markers: [brønn, brønner, brønnene, tilsett, tilsettes, inkuber, inkuberes, vask, vaskes,
            platen, platene, romtemperatur, minutter, timer, hver, og, etter, deretter, mørket,
            løsning, løsningen, les, skal]
da:
  name: Danish
  markers: [brønd, brønde, brøndene, tilsæt, tilsættes, inkuber, inkuberes, vask, vaskes,
            pladen, pladerne, stuetemperatur, minutter, timer, hver, og, efter, derefter,
            mørke, opløsning, opløsningen, aflæs, skal]
# (Slovak: its own spellings only - "pri", "pridajte", "izbovej teplote", "v tme", "jamiek" -
# not the words Czech writes the same: "jamky", "napipetujte", "inkubujte", "roztoku")
sk:
  name: Slovak
  markers: [pridajte, pridať, premyte, premyť, pri, izbovej, teplote, tme, každej, každú,
            jamiek, doštičky, doštičku, platničky, platničku, alebo, podľa, minút, vzoriek,
            zmerajte, zmerať, absorbanciu, roztokom, premývacieho, premývacím, zakryte]
