# A PDF pasted as text keeps what the page printed around the protocol: a footer or header
# with the page number ("Page 3 of 4", "Seite 2 von 5", "- 3 -") and a table of contents
# (section titles with a dot leader and a page number). Neither is a step or part of one.
# Lower case; the words of each language, one a line.
page:            # "Page 3 of 4"
  - page
  - pg.
  - p.
  - seite
  - página
  - pagina
  - pág.
of:              # between the page and the page count
  - of
  - von
  - de
  - di
  - sur
  - /
contents:        # the heading above a table of contents
  - contents
  - table of contents
  - inhalt
  - inhaltsverzeichnis
  - sommaire
  - table des matières
  - índice
  - indice
  - sommario
