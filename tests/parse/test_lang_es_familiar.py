"""Spanish instructions told to "tú" or "vosotros" (a teaching lab's practical) read as the
formal "usted" forms do."""

from __future__ import annotations

import pytest

from plateflow.model.protocol import DispenseStep, IncubateStep, ReadStep, ShakeStep
from plateflow.parse import parse_protocol

HEAD = "Práctica: ensayo de proteínas\n\nProcedimiento\n"


@pytest.mark.parametrize("lines, kinds", [
    (["1. Pipetead 5 µl de cada patrón en los pocillos.",
      "2. Añadid 250 µl de reactivo a cada pocillo.", "3. Leed la absorbancia a 595 nm."],
     [DispenseStep, DispenseStep, ReadStep]),
    (["1. Añade 10 µl de muestra a cada pocillo.", "2. Agita la placa durante 30 segundos.",
      "3. Incuba 10 minutos a temperatura ambiente.", "4. Mide la absorbancia a 595 nm."],
     [DispenseStep, ShakeStep, IncubateStep, ReadStep]),
    (["1. Agregad 20 µl de patrón o muestra a los pocillos.",
      "2. Incubad 30 minutos a 37 °C.", "3. Leed la placa a 562 nm."],
     [DispenseStep, IncubateStep, ReadStep]),
])
def test_familiar_forms_are_steps(lines: list[str], kinds: list[type]) -> None:
    steps = parse_protocol(HEAD + "\n".join(lines) + "\n").instrument
    assert [type(s) for s in steps] == kinds
    assert not any(getattr(s, "reagent", "").lower().startswith(("pipet", "añad", "agreg"))
                   for s in steps)
