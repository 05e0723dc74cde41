"""The assay family of a text in another language is recognised with its English words too
(review25: a Polish indirect ELISA tied four ways on "ELISA" and was called competitive)."""

from __future__ import annotations

import pytest

from plateflow.model.platform import load_platform
from plateflow.validate.symbolic import SymbolicValidator

_TEXTS = [
    "ELISA anty-dsDNA IgG\n\n1. Do studzienek dodać po 100 µl rozcieńczonych próbek "
    "surowicy.\n2. Inkubować 30 minut w temperaturze pokojowej.\n3. Przemyć studzienki 3 razy "
    "buforem płuczącym.\n4. Dodać 100 µl koniugatu.\n5. Odczytać absorbancję przy 450 nm.\n",
    "ELISA anti-dsDNA IgG\n\n1. Añadir 100 µl de suero diluido a cada pocillo.\n2. Incubar 30 "
    "minutos a temperatura ambiente.\n3. Lavar tres veces con tampón de lavado.\n4. Añadir "
    "100 µl de conjugado.\n5. Leer la absorbancia a 450 nm.\n",
    "ELISA anti-ADNdb IgG\n\n1. Ajouter 100 µl de sérum dilué dans chaque puits.\n2. Incuber "
    "30 minutes à température ambiante.\n3. Laver trois fois avec le tampon de lavage.\n"
    "4. Ajouter 100 µl de conjugué.\n5. Lire l'absorbance à 450 nm.\n",
]


@pytest.mark.parametrize("text", _TEXTS)
def test_a_serum_elisa_in_another_language_is_an_indirect_elisa(text):
    assert SymbolicValidator(load_platform("bioforge")).family(text).id == "indirect_elisa"
