"""Layout editor endpoints through FastAPI's TestClient."""

from __future__ import annotations

from plateflow.model.layout_io import parse_layout_csv


def _preset(client, **body):
    response = client.post("/api/layout/preset", json={"size": 96, **body})
    assert response.status_code == 200, response.text
    return response.json()


def test_preset_view_has_labels_counts_and_head_groups(client):
    view = _preset(client, levels=7, samples=8)
    assert view["counts"] == {"blank": 2, "calibrant": 14, "sample": 16, "control": 0}
    assert view["cells"]["A1"]["label"] == "L1" and view["cells"]["H2"]["label"] == "B"
    assert view["cells"]["A3"]["liquid"] == "sample S1"
    # A reagent into every used well: rows A-D hold 6 wells (2 standards + 4 sample wells)
    # -> one 4-channel run and two singles; the compiler's grouping decides, not the page.
    assert ["A1", "A2", "A3", "A4"] in view["groups"]
    assert all(len(g) in (1, 4) for g in view["groups"])
    # Each layout liquid alone: duplicates never fill a 4-channel head.
    assert all(len(g) == 1 for g in view["liquid_groups"])


def test_384_groups_use_every_second_well(client):
    empty = client.post("/api/layout/empty", json={"size": 384}).json()
    wells = [f"A{c}" for c in range(1, 9)]
    view = client.post("/api/layout/assign", json={
        "layout": empty["layout"], "wells": wells,
        "assignment": {"role": "blank"}}).json()
    assert view["stride"] == 2
    assert sorted(map(sorted, view["groups"])) == [["A1", "A3", "A5", "A7"],
                                                    ["A2", "A4", "A6", "A8"]]


def test_assign_then_export_then_import_gives_the_same_wells(client):
    view = client.post("/api/layout/empty", json={"size": 96}).json()
    view = client.post("/api/layout/assign", json={
        "layout": view["layout"], "wells": ["A1", "A2", "B1", "B2"],
        "assignment": {"role": "calibrant", "replicates": 2, "concentration": 100}}).json()
    view = client.post("/api/layout/assign", json={
        "layout": view["layout"], "wells": ["C5", "C6", "C7"],
        "assignment": {"role": "sample", "prefix": "FBS-", "replicates": 3}}).json()
    exported = client.post("/api/layout/export", json={"layout": view["layout"]})
    assert exported.status_code == 200
    assert exported.headers["content-type"].startswith("text/csv")
    assert "attachment" in exported.headers["content-disposition"]
    layout = parse_layout_csv(exported.text)
    assert {w.well: w.liquid() for w in layout.wells} == {
        "A1": "calibrant 1", "A2": "calibrant 1", "B1": "calibrant 2", "B2": "calibrant 2",
        "C5": "sample FBS-1", "C6": "sample FBS-1", "C7": "sample FBS-1"}
    again = client.post("/api/layout/import", json={"csv": exported.text}).json()
    assert again["cells"] == view["cells"]


def test_import_reports_the_bad_line(client):
    response = client.post("/api/layout/import", json={"csv": "well,role\nA1,blank\nZ99,sample\n"})
    assert response.status_code == 422
    error = response.json()["error"]
    assert error["kind"] == "LayoutError"
    assert "line 3" in error["message"] and "Z99" in error["message"]


def test_bad_role_and_off_plate_well_are_json_errors_not_tracebacks(client):
    empty = client.post("/api/layout/empty", json={"size": 96}).json()["layout"]
    response = client.post("/api/layout/assign", json={
        "layout": empty, "wells": ["M40"], "assignment": {"role": "blank"}})
    assert response.status_code == 422
    assert "M40" in response.json()["error"]["message"]
    response = client.post("/api/layout/assign", json={
        "layout": empty, "wells": ["A1"], "assignment": {"role": "reagent"}})
    assert response.status_code == 422
    assert response.json()["error"]["message"].startswith("invalid request: assignment.role")
    assert "Traceback" not in response.text


def test_export_filename_cannot_inject_headers(client):
    view = _preset(client, levels=2, samples=1)
    layout = {**view["layout"], "name": 'x"\r\nSet-Cookie: a=b'}
    response = client.post("/api/layout/export", json={"layout": layout})
    assert "set-cookie" not in response.headers
    assert response.headers["content-disposition"] == 'attachment; filename="xSet-Cookieab.csv"'


def test_a_named_group_is_kept_in_the_layout_and_exported(client):
    view = _preset(client, levels=7, samples=4)
    named = client.post("/api/layout/group", json={
        "layout": view["layout"], "wells": ["H1", "h2"], "name": "NSB"})
    assert named.status_code == 200, named.text
    data = named.json()
    assert data["named_groups"] == {"NSB": ["H1", "H2"]}
    assert data["cells"]["H1"]["group"] == "NSB" and data["cells"]["A1"]["group"] is None
    csv = client.post("/api/layout/export", json={"layout": data["layout"]}).text
    assert parse_layout_csv(csv).groups() == {"NSB": ["H1", "H2"]}
    again = client.post("/api/layout/import", json={"csv": csv}).json()
    assert again["named_groups"] == {"NSB": ["H1", "H2"]}


def test_naming_empty_wells_is_refused_with_one_line(client):
    view = _preset(client, levels=7, samples=4)
    refused = client.post("/api/layout/group", json={
        "layout": view["layout"], "wells": ["G12", "H12"], "name": "QC1"})
    assert refused.status_code in (400, 422)
    error = refused.json()["error"]
    assert error["kind"] == "LayoutError" and "G12, H12 hold nothing yet" in error["message"]


def test_a_layout_written_with_units_dilutions_and_named_levels_imports_and_exports(client):
    text = ("well,role,level,concentration,sample,replicate\n"
            "A1,standard,1,1000 pg/mL,TNF,1\nA2,sample,,1:100,mouse1,1\n"
            "A3,control,NC,,,1\nA4,sample,1,100 ng/mL EGF,ERK,1\n")
    view = client.post("/api/layout/import", json={"csv": text})
    assert view.status_code == 200, view.text
    cells = view.json()["cells"]
    assert cells["A1"]["concentration"] == 1000
    assert cells["A1"]["concentration_text"] == "1000 pg/mL"
    assert (cells["A2"]["liquid"], cells["A2"]["dilution"]) == ("sample mouse1 1:100", 100)
    assert cells["A3"]["liquid"] == "control NC"
    assert cells["A4"]["concentration_text"] == "100 ng/mL EGF"
    exported = client.post("/api/layout/export", json={"layout": view.json()["layout"]})
    assert parse_layout_csv(exported.text).wells == parse_layout_csv(text).wells


def test_a_calibrants_named_level_is_a_json_error_of_one_line(client):
    response = client.post("/api/layout/import", json={
        "csv": "well,role,level,concentration\nA1,standard,NC,5 ng/mL\n"})
    assert response.status_code == 422
    assert "line 2: level 'NC' of a calibrant must be a number" in response.text
