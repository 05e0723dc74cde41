"""A methods paragraph that tells the plate in words: a layout role as the subject of
"received" (plateflow/parse/recipients.py), two additions set against each other by "whereas"
(plateflow/parse/contrasts.py), a reaction "started in columns 3-12 by adding ..."
(plateflow/parse/word_order.py) and a wavelength before its role word, "485 nm excitation"
(plateflow/parse/wavelengths.py).  Our own paragraphs."""

from __future__ import annotations

from plateflow.parse import parse_protocol
from plateflow.parse.bench import to_bench
from plateflow.parse.contrasts import contrast_as_clauses
from plateflow.parse.recipients import recipient_first
from plateflow.parse.wavelengths import find_wavelengths


def _ops(text: str) -> list[tuple]:
    return [(s["op"], s.get("reagent"), s.get("volume_ul"), len(s.get("wells", [])))
            for s in to_bench(parse_protocol(text))["instrument"]]


def test_a_role_as_the_subject_of_receiving() -> None:
    assert recipient_first("The blanks then received 80 uL of diluent.") == \
        "Add 80 uL of diluent to the blank wells."
    assert recipient_first("Controls got 20 µl of vehicle only") == \
        "Add 20 µl of vehicle only to the control wells."
    assert recipient_first("The standards received no substrate.") == \
        "The standards received no substrate."  # no quantity: nothing added


def test_whereas_makes_two_clauses() -> None:
    assert contrast_as_clauses("A got buffer, whereas B got substrate") == \
        "A got buffer; B got substrate"
    assert contrast_as_clauses("Shake while reading") == "Shake while reading"


def test_a_methods_paragraph_with_a_contrast() -> None:
    text = ("Calibrators were pipetted into columns 1 and 2 (40 uL per well) and samples into "
            "columns 3 to 10 (40 uL). The calibrators then received 60 uL of buffer, whereas "
            "the reaction was started in columns 3-10 by adding 60 uL of substrate mix. "
            "The plate was read at 340 nm.")
    ops = _ops(text)
    assert ("dispense", "buffer", 60, 0) in ops
    assert ("dispense", "substrate mix", 60, 64) in ops
    assert ops[-1][0] == "read"


def test_reactions_started_in_named_wells() -> None:
    text = ("Add 20 uL lysate to every well. Reactions were initiated in the wells "
            "of rows A-D by adding 30 uL of ATP. Luminescence was measured.")
    assert ("dispense", "ATP", 30, 48) in _ops(text)


def test_a_wavelength_before_its_role_word() -> None:
    hits = find_wavelengths("read at 485 nm excitation and 535 nm emission")
    assert [(h.value, h.role) for h in hits] == [(485, "excitation"), (535, "emission")]
    hits = find_wavelengths("fluorescence, 340 nm (ex) / 460 nm (em)")
    assert [(h.value, h.role) for h in hits] == [(340, "excitation"), (460, "emission")]
