"""A run in which a person pipettes is said so: banner, "Manual steps (yours)", materials."""

from __future__ import annotations

from pathlib import Path

import pytest
from conftest import ELISA_384

from plateflow.model.layout import PlateLayout


@pytest.mark.parametrize("levels, samples", [(7, None), (5, 120), (6, 150)])
def test_a_preset_the_robot_cannot_hold_lists_every_hand_pipetted_liquid(
        client, levels, samples):
    view = client.post("/api/layout/preset", json={"size": 384, "levels": levels,
                                                   "samples": samples, "replicates": 2}).json()
    layout = PlateLayout.model_validate(view["layout"])
    text = ELISA_384
    job = client.post("/api/translate", json={"text": text, "layout": view["layout"],
                                              "attempts": 1}).json()
    run_id = client.app.state.jobs.wait(job["id"], timeout=120)["result"]["run_id"]
    run = client.get(f"/api/runs/{run_id}").json()
    hand = run["by_hand"]
    assert hand["steps"] and "by hand" in hand["steps"][0]["message"]
    assert sum(item["wells"] for item in hand["liquids"]) == len(layout.used_wells())
    names = [item["liquid"] for item in hand["liquids"]]
    assert len(names) == len(set(names)) == view["liquids"]


def test_a_run_the_robot_does_alone_has_nothing_by_hand(client, repo: Path):
    text = (repo / "examples" / "elisa_kit_manual.txt").read_text(encoding="utf-8")
    csv = (repo / "examples" / "elisa_kit_manual_layout.csv").read_text(encoding="utf-8")
    layout = client.post("/api/layout/import", json={"csv": csv, "name": "kit"}).json()["layout"]
    job = client.post("/api/translate", json={"text": text, "layout": layout,
                                              "attempts": 1}).json()
    run_id = client.app.state.jobs.wait(job["id"], timeout=120)["result"]["run_id"]
    assert client.get(f"/api/runs/{run_id}").json()["by_hand"] == {"steps": [], "liquids": []}
