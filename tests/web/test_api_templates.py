"""Named templates in the run store and the bundled examples, through the TestClient."""

from __future__ import annotations

import filecmp
from pathlib import Path

import pytest

from plateflow.store import RunStore
from plateflow.store import templates as store_templates

REPO = Path(__file__).resolve().parents[2]


def _layout(client) -> dict:
    view = client.post("/api/layout/preset", json={"size": 96, "levels": 3, "samples": 2}).json()
    return view["layout"]


def test_a_template_saves_lists_opens_replaces_and_deletes(client):
    layout = _layout(client)
    saved = client.post("/api/templates", json={
        "name": "  Leptin   ELISA ", "text": "Add 50 uL of sample.", "layout": layout,
        "options": {"parser": "rules"}})
    assert saved.status_code == 200, saved.text
    tid = saved.json()["id"]
    assert saved.json()["name"] == "Leptin ELISA"  # spaces folded
    listed = client.get("/api/templates").json()["templates"]
    assert [t["name"] for t in listed] == ["Leptin ELISA"] and "text" not in listed[0]
    opened = client.get(f"/api/templates/{tid}").json()
    assert opened["text"] == "Add 50 uL of sample."
    assert opened["layout"]["wells"] == layout["wells"] and opened["options"] == {"parser": "rules"}
    # The same name replaces, it does not add a second one.
    again = client.post("/api/templates", json={"name": "Leptin ELISA", "text": "v2"}).json()
    assert again["id"] == tid
    assert client.get(f"/api/templates/{tid}").json()["layout"] is None
    assert len(client.get("/api/templates").json()["templates"]) == 1
    assert client.delete(f"/api/templates/{tid}").status_code == 200
    assert client.get("/api/templates").json()["templates"] == []
    gone = client.get(f"/api/templates/{tid}")
    assert gone.status_code == 422 and "no template" in gone.json()["error"]["message"]


@pytest.mark.parametrize("name", ["", "   ", "x" * 81])
def test_a_template_without_a_usable_name_is_refused_in_one_line(client, name):
    response = client.post("/api/templates", json={"name": name, "text": "t"})
    assert response.status_code == 422
    assert "\n" not in response.json()["error"]["message"]


def test_a_template_whose_layout_cannot_open_again_is_refused(client):
    response = client.post("/api/templates", json={"name": "bad", "layout": {"wells": 7}})
    assert response.status_code == 422
    assert client.get("/api/templates").json()["templates"] == []


def test_templates_are_per_owner_in_the_store(store_path):
    store = RunStore(store_path)
    mine = store_templates.save_template(store, "A", "text", None, owner="ann")
    store_templates.save_template(store, "A", "other", None, owner="bob")
    assert [t["name"] for t in store_templates.list_templates(store, owner="ann")] == ["A"]
    with pytest.raises(Exception, match="no template"):
        store_templates.get_template(store, mine["id"], owner="bob")
    assert store_templates.get_template(store, mine["id"], owner="ann")["text"] == "text"


def test_the_examples_come_with_their_layouts_from_package_data(client):
    examples = client.get("/api/examples").json()["examples"]
    names = [e["name"] for e in examples]
    assert {"bca", "bradford", "elisa_kit_manual"} <= set(names)
    assert all(e["title"] and "=" not in e["title"] for e in examples)
    one = client.get("/api/examples/bradford").json()
    assert "Bradford" in one["text"] or "bradford" in one["text"].lower()
    assert len(one["layout"]["wells"]) > 10
    for bad in ("../pyproject", "nope"):
        response = client.get(f"/api/examples/{bad}")
        assert response.status_code in (404, 422)


def test_the_packaged_examples_are_the_repositorys():
    packaged = REPO / "plateflow" / "web" / "examples"
    for path in packaged.iterdir():
        assert filecmp.cmp(path, REPO / "examples" / path.name, shallow=False), path.name
