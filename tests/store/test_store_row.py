"""A run's store row is a compressed copy (issue 15), on SQLite and PostgreSQL alike.

``runs.record_json`` holds the run without its attempts and without its layout, packed;
``runs.layout_json`` holds the layout once, packed; each attempt's record is packed.  Every
reader goes through :meth:`RunStore.get_run`, which gives back the very record that was
saved, and rows written before (plain JSON, the layout in both columns) still read.
"""

from __future__ import annotations

import json

import pytest
from records import make_record, save

from plateflow.model.layout import PlateFormat, PlateLayout, WellAssignment, WellRole
from plateflow.store import RunStore
from plateflow.store.compress import CorruptRecordError, is_packed, pack, unpack
from plateflow.store.runs import run_record_json


def _big_layout(size: int = 384) -> PlateLayout:
    plate = PlateFormat(size=size)  # type: ignore[arg-type]
    wells = [WellAssignment(well=f"{row}{col}", role=WellRole.SAMPLE, sample=f"S{col % 7}")
             for row in plate.row_names() for col in range(1, plate.columns + 1)]
    return PlateLayout(plate=plate, wells=wells, name="every well a sample")


def _columns(store: RunStore, run_id: str) -> tuple[str, str, list[str]]:
    with store._connect() as db:  # the raw row, as any reader of the database sees it
        record_json, layout_json = db.execute(
            "SELECT record_json, layout_json FROM runs WHERE id = ?", (run_id,)).fetchone()
        attempts = [r[0] for r in db.execute(
            "SELECT record_json FROM attempts WHERE run_id = ?", (run_id,)).fetchall()]
    return record_json, layout_json, attempts


def test_the_run_row_is_packed_holds_the_layout_once_and_reads_back_the_same(store_url):
    store = RunStore(store_url)
    record = make_record("20260301-000000-packed", attempts=2)
    record.layout = _big_layout()
    save(store, record)
    record_json, layout_json, attempts = _columns(store, record.id)
    assert all(is_packed(v) for v in (record_json, layout_json, *attempts))
    # bytes where the database keeps them (SQLite), base64 text on PostgreSQL
    kinds = {type(v) for v in (record_json, layout_json, *attempts)}
    assert kinds == ({bytes} if store.dialect == "sqlite" else {str})
    assert '"wells"' not in unpack(record_json)  # the layout is not kept a second time
    plain = len(record.model_dump_json()) + len(record.layout.model_dump_json())
    assert len(record_json) + len(layout_json) + sum(map(len, attempts)) * 5 < plain
    again = store.get_run(record.id[:-2])
    assert again.model_dump_json() == record.model_dump_json()


def test_saving_a_run_again_updates_the_packed_row(store_url):
    store = RunStore(store_url)
    record = make_record("20260301-000001-update", finished=False)
    store.save_run(record)
    record.outcome, record.error = "final fail", "the wash volume is missing"
    store.save_run(record)
    again = store.get_run(record.id)
    assert (again.outcome, again.error, again.layout) == (record.outcome, record.error,
                                                          record.layout)


def test_a_run_row_written_before_packing_still_reads(store_url):
    store = RunStore(store_url)
    record = make_record("20260301-000002-oldrow")
    save(store, record)
    with store._write() as db:  # the row as the store wrote it before issue 15
        db.execute("UPDATE runs SET record_json = ?, layout_json = ? WHERE id = ?",
                   (record.model_dump_json(exclude={"attempts"}),
                    record.layout.model_dump_json(), record.id))
    assert store.get_run(record.id).model_dump_json() == record.model_dump_json()
    assert [r.id for r in store.list_runs()] == [record.id]


def test_an_interrupted_packed_run_is_marked_and_still_reads(store_url):
    store = RunStore(store_url)
    record = make_record("20260301-000003-killed", finished=False)
    store.save_run(record)
    with store._write() as db:  # its process is gone: no owner row
        db.execute("DELETE FROM run_owners WHERE run_id = ?", (record.id,))
    assert store.recover() == [record.id]
    record_json, _, _ = _columns(store, record.id)
    assert is_packed(record_json)
    assert isinstance(record_json, bytes) == (store.dialect == "sqlite")  # as it was stored
    again = store.get_run(record.id)
    assert again.outcome == "interrupted" and again.finished_at is not None
    assert again.layout == record.layout and again.protocol_text == record.protocol_text


@pytest.mark.parametrize("binary", [False, True])
@pytest.mark.parametrize("body", ["{}", '{"id": "x"}', '{ "id": "x", "parser": "rules"}'])
def test_the_layout_goes_back_into_any_packed_record(body, binary):
    layout = '{"plate": {"size": 96}}'
    data = json.loads(run_record_json(pack(body, binary=binary), pack(layout, binary=binary)))
    assert data == {"layout": json.loads(layout), **json.loads(body)}


def test_an_old_run_row_marked_interrupted_stays_plain(store_url):
    store = RunStore(store_url)
    record = make_record("20260301-000004-oldkill", finished=False)
    store.save_run(record)
    with store._write() as db:  # as written before issue 15, and its process gone
        db.execute("UPDATE runs SET record_json = ?, layout_json = ? WHERE id = ?",
                   (record.model_dump_json(exclude={"attempts"}),
                    record.layout.model_dump_json(), record.id))
        db.execute("DELETE FROM run_owners WHERE run_id = ?", (record.id,))
    assert store.recover() == [record.id]
    record_json, _, _ = _columns(store, record.id)
    assert not is_packed(record_json)
    assert store.get_run(record.id).outcome == "interrupted"


def test_a_packed_record_that_is_not_an_object_is_one_clear_error():
    with pytest.raises(CorruptRecordError, match="not a JSON object"):
        run_record_json(pack("[1, 2]"), pack("{}"))
