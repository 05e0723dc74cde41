"""One reading of "is this liquid cells" for the compiler and the validator."""

from __future__ import annotations

import pytest

from plateflow.assays.cell_liquids import is_cell_liquid


@pytest.mark.parametrize("name", ["HepG2 cells", "cell suspension", "cells", "HeLa cell"])
def test_a_liquid_of_cells_is_cells(name: str) -> None:
    assert is_cell_liquid(name)


@pytest.mark.parametrize("name", ["cell lysate", "cell-free medium", "complete medium without "
                                  "cells", "medium, no cells", "lysis buffer", "PBS"])
def test_a_liquid_without_cells_is_no_cells(name: str) -> None:
    assert not is_cell_liquid(name)
