"""A transfer from one plate into the same wells of another is held well for well on the
deck, or never VERIFIED (review finding F4).

"Transfer 50 µL of supernatant from wells B2-G11 of the cell plate to the same wells of the
assay plate" was read as the assay plate's dispense of the layout's liquids: each sample
*name* one source well, so the three replicate wells of a treatment drew one pooled
supernatant, and the run was VERIFIED with a parse warning.  The step now names the plate its
wells come from (``DispenseStep.per_well_from``).  On bioforge, whose source plate has the
run plate's 96-well format, that plate stands on the deck well for well: B2 is drawn from
source-plate B2 with a tip of its own (``compile.source_plates``), and the run is VERIFIED.
A robot without such a place (OT-2, Flex, STARLet), or samples pipetted by hand, NEEDS REVIEW
with one line that names the step and says the transfer between plates is done by hand.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from plateflow.loop import translate
from plateflow.model.layout_io import read_layout
from plateflow.model.outcome import Outcome
from plateflow.model.platform import load_platform
from plateflow.parse import parse_protocol
from plateflow.parse.per_well_moves import per_well_source

_TAIL = ("Add 50 uL of reaction mix to each well of the assay plate.\n"
         "Incubate 30 min at room temperature.\n"
         "Read absorbance at 490 nm.\n")

# (text, the plate the wells come from): three wordings of a transfer between plates
_MOVES = [
    ("Culture HepG2 cells in a 96-well cell plate, 100 uL medium per well.\n"
     "Transfer 50 uL of supernatant from wells B2-D3 of the cell plate to the same wells of "
     "a new flat-bottom assay plate, new tip each well.\n" + _TAIL, "cell plate"),
    ("Dilute the samples in a polypropylene dilution plate.\n"
     "Move 50 uL of each dilution from the dilution plate into the corresponding wells of the "
     "assay plate.\n" + _TAIL, "dilution plate"),
    ("The compound plate holds the inhibitor dose series.\n"
     "Stamp 50 uL from every well of the compound plate into the same well of the assay "
     "plate.\n" + _TAIL, "compound plate"),
]


def _layout(tmp_path: Path) -> Path:
    """Two samples in triplicate down columns 2 and 3 (B-D): replicates share a name."""
    rows = ["well,role,level,concentration,sample,replicate"]
    rows += [f"{r}{c},sample,,,S{c - 1},{i + 1}" for c in (2, 3) for i, r in enumerate("BCD")]
    path = tmp_path / "layout.csv"
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return path


def _sources(record) -> dict[str, int]:  # noqa: ANN001 - a RunRecord
    """Per plate well, the reservoir position its step-1 liquid was aspirated from."""
    sequence = record.attempts[-1].sequence
    drawn: int | None = None
    came: dict[str, int] = {}
    for command in sequence.commands:
        if command.step != 0:
            continue
        if command.op == "ASPIRATE":
            drawn = command.source.position
        elif command.op == "DISPENSE" and command.dest.kind == "plate":
            came.update({well: drawn for well in command.dest.wells})
    return came


@pytest.mark.parametrize("text, source", _MOVES)
def test_the_move_names_its_source_plate(text, source):
    first = parse_protocol(text).instrument[0]
    assert first.op == "dispense" and first.per_well_from == source


def _by_hand(record) -> list:  # noqa: ANN001 - a RunRecord
    return [f for f in record.attempts[-1].verdict.findings
            if f.check == "plates.transfer_by_hand"]


_WELLS = [f"{r}{c}" for r in "BCD" for c in (2, 3)]


@pytest.mark.parametrize("text, source", _MOVES)
def test_the_source_plate_stands_on_the_deck_well_for_well(tmp_path: Path, text, source):
    record = translate(text, read_layout(_layout(tmp_path)))
    assert record.verification is Outcome.VERIFIED and _by_hand(record) == []
    sequence = record.attempts[-1].sequence
    grid = load_platform("bioforge").reservoir
    came = _sources(record)
    assert set(came) == set(_WELLS)
    # each plate well from the source-plate well of the same name, none shared
    assert {well: grid.place(position) for well, position in came.items()} == {
        well: f"source plate {well}" for well in _WELLS}
    installs = [c for c in sequence.commands if c.step == 0 and c.op == "INSTALL"]
    assert len(installs) == len(_WELLS)  # a fresh tip for every well
    wells = record.attempts[-1].simulation.wells
    assert wells["B2"].contents.get("sample S1") == pytest.approx(50.0)
    assert wells["B2"].added() == pytest.approx(100.0)  # the move and the reaction mix
    assert any(f"the {source} stands on the deck as the source plate" in a.message
               for a in sequence.assumptions)


@pytest.mark.parametrize("text, source", _MOVES)
@pytest.mark.parametrize("platform", ["opentrons-ot2", "pylabrobot-starlet"])
def test_without_a_source_plate_the_move_needs_review_naming_the_step(
        tmp_path: Path, text, source, platform):
    record = translate(text, read_layout(_layout(tmp_path)), platform=platform)
    assert record.verification is Outcome.NEEDS_REVIEW
    found = _by_hand(record)
    assert len(found) == 1 and found[0].location.step == 0
    assert f"each well of the {source}" in found[0].message
    assert "done by hand" in found[0].message
    # the per-well ledger shows the pooling the warning names: the replicates B2-D2 of S1
    # drew one source, not three
    came = _sources(record)
    assert set(came) == set(_WELLS)
    assert came["B2"] == came["C2"] == came["D2"] != came["B3"]
    assert "replicate wells would share one source well (B2-D2" in found[0].message


def test_samples_pipetted_by_hand_leave_the_transfer_to_the_person(tmp_path: Path):
    record = translate(_MOVES[0][0], read_layout(_layout(tmp_path)), samples="manual")
    assert record.verification is Outcome.NEEDS_REVIEW and len(_by_hand(record)) == 1


def test_the_warning_says_nothing_of_pooling_when_every_well_has_its_own_name(tmp_path):
    path = tmp_path / "layout.csv"
    path.write_text("well,role,level,concentration,sample,replicate\n" + "".join(
        f"{r}2,sample,,,S{r},1\n" for r in "BCD"), encoding="utf-8")
    record = translate(_MOVES[0][0].replace("B2-D3", "B2-D2"), read_layout(path),
                       platform="opentrons-ot2")
    found = _by_hand(record)
    assert record.verification is Outcome.NEEDS_REVIEW and len(found) == 1
    assert "share" not in found[0].message
    came = _sources(record)
    assert len({came[w] for w in ("B2", "C2", "D2")}) == 3  # three sources, one per well


@pytest.mark.parametrize("sentence", [
    "Transfer 100 uL of each dilution into the coated plate.",  # no one-to-one word
    "Add 100 uL of TMB to each well.",
    "Transfer 50 uL from row A to the same column of row B.",  # inside one plate
    "Add 100 uL of standards to the corresponding wells.",  # no plate to come from
])
def test_other_moves_are_no_transfer_between_plates(sentence):
    assert per_well_source(sentence) is None


def test_a_step_without_a_source_plate_dumps_as_before():
    step = parse_protocol("Add 50 uL of reaction mix to each well.\nRead at 490 nm.\n")
    assert "per_well_from" not in step.instrument[0].model_dump()
