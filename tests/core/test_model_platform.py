"""The reference robot as data: it loads, it is complete, and bad files fail clearly."""

from __future__ import annotations

import pytest
import yaml

from plateflow.errors import PlatformError
from plateflow.model.commands import SlotRef
from plateflow.model.platform import PLATFORM_DIR, bundled_platforms, load_platform


def test_reference_robot_has_the_papers_decks_and_handlers(bioforge):
    assert [s.name for s in bioforge.decks["main"].slots] == [
        "sample_plate", "magnet", "heating_plate", "tip_rack", "reagent_reservoir", "shaker",
        "tip_waste", "solution_waste", "lid_holder", "source_plate"]
    assert [s.name for s in bioforge.decks["analyzer"].slots] == [
        "sample_plate", "lid_holder", "plate_reader"]
    assert set(bioforge.stackers) == {"input", "output"}
    assert [h.channels for h in bioforge.handlers.liquid_handler.heads] == [4, 1]
    assert bioforge.handlers.liquid_handler.widest_head().line_axis() == "row"
    grid = bioforge.reservoir
    assert grid.troughs == 15  # the paper's 3 x 5 grid ...
    assert grid.positions == 15 + 96  # ... and a source plate for the layout's liquids
    assert [grid.place(p) for p in (1, 15, 16, 27, 28, 111)] == [
        "trough 1", "trough 15", "source plate A1", "source plate A12", "source plate B1",
        "source plate H12"]
    assert (grid.dead_volume(15), grid.dead_volume(16)) == (2000, 20)
    assert (grid.capacity(15), grid.capacity(16)) == (60000, 2000)
    assert bioforge.reservoir_xy(16) == (440, 120)  # the plate's slot
    assert bioforge.reservoir_xy(29) == (449, 129)  # B2
    assert bioforge.tips.total == 384
    assert bioforge.well_capacity(96) == 360
    for op in ("ASPIRATE", "TRANS", "GET", "ANALYZER_START", "SHAKE_ON", "TEMPPLATE_ON"):
        assert bioforge.duration(op) > 0


def test_plate_slots_and_lid_holders(bioforge):
    assert bioforge.holds_plate(SlotRef(deck="main", slot="heating_plate"))
    assert not bioforge.holds_plate(SlotRef(deck="main", slot="tip_rack"))
    assert bioforge.lid_holder("analyzer") == SlotRef(deck="analyzer", slot="lid_holder")
    assert bioforge.modules.reader.slot == SlotRef(deck="analyzer", slot="plate_reader")


def test_coordinates(bioforge):
    x1, y1 = bioforge.well_xy(96, 0, 0)
    x2, y2 = bioforge.well_xy(96, 1, 2)
    assert (x2 - x1, y2 - y1) == pytest.approx((18.0, 9.0))
    assert bioforge.reservoir_xy(6)[1] - bioforge.reservoir_xy(1)[1] == pytest.approx(18.0)


def test_the_well_grid_places_every_well_as_well_xy_does(bioforge):
    # the simulator places the wells of a plate from the grid, asked once per run
    for size in (96, 384, 1536):
        x0, y0, pitch = bioforge.well_grid(size)
        home = bioforge.require_slot(bioforge.home)
        geometry = bioforge.plates[size]
        assert (x0, y0) == (home.x + geometry.a1_x, home.y + geometry.a1_y)
        assert pitch == geometry.pitch_mm
        for row, column in ((0, 0), (3, 7), (7, 11)):
            assert bioforge.well_xy(size, row, column) == (x0 + column * pitch,
                                                           y0 + row * pitch)


def test_every_bundled_platform_loads():
    for name in bundled_platforms():
        assert load_platform(name).id


def _write(tmp_path, data, name="robot.yaml"):
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else yaml.safe_dump(data), encoding="utf-8")
    return path


def _reference() -> dict:
    return yaml.safe_load((PLATFORM_DIR / "bioforge.yaml").read_text(encoding="utf-8"))


def test_a_platform_file_by_path(tmp_path):
    data = _reference()
    data["id"] = "wide"
    data["handlers"]["liquid_handler"]["heads"][0]["channels"] = 8
    assert load_platform(_write(tmp_path, data)).handlers.liquid_handler.widest_head() \
        .line_axis() == "column"


@pytest.mark.parametrize(("change", "words"), [
    (lambda d: d.pop("tips"), "tips: Field required"),
    (lambda d: d["tips"].update(capacity_ul=-5), "tips.capacity_ul"),
    (lambda d: d.update(home={"deck": "main", "slot": "garage"}), "no slot main/garage"),
    (lambda d: d["reservoir"].update(wash_position=20), "wash_position is outside"),
    (lambda d: d["handlers"]["plate_loader"].update(deck="roof"), "'roof' is not among"),
])
def test_broken_platform_files_fail_with_the_field_named(tmp_path, change, words):
    data = _reference()
    change(data)
    path = _write(tmp_path, data)
    with pytest.raises(PlatformError) as info:
        load_platform(path)
    assert str(path) in str(info.value) and words in str(info.value)


def test_unreadable_platform_files(tmp_path):
    with pytest.raises(PlatformError, match="unknown platform 'nope'.*bioforge"):
        load_platform("nope")
    with pytest.raises(PlatformError, match="not valid YAML"):
        load_platform(_write(tmp_path, "id: [unclosed", "a.yaml"))
    with pytest.raises(PlatformError, match="must be a YAML mapping"):
        load_platform(_write(tmp_path, "- just\n- a list\n", "b.yaml"))
