"""FORMAT.md v1.1: the optional ``wells`` parameter and the new normalization order."""

from __future__ import annotations

import pytest

from plateflow.evaluation.score import normalize, satisfies, score_case, well_set


@pytest.mark.parametrize("expected, predicted, ok", [
    (["A1", "A2"], ["A2", "A1"], True),  # order ignored
    (["A1", "B12"], ["A01", "b12"], True),  # A01 = A1, case folded
    (["A1", "A2"], ["A1"], False),  # a subset is not the set
    (["A1"], ["A1", "A2"], False),  # nor a superset
    (["B2-G11"], [f"{r}{c}" for r in "BCDEFG" for c in range(2, 12)], True),  # a written range
    (["A1"], "A1", True),
    (["A1"], [1, 2], False), (["A1"], ["top row"], False),
])
def test_wells_name_exactly_the_same_set(expected, predicted, ok):
    assert satisfies("wells", expected, predicted) is ok


def test_a_range_is_its_rectangle():
    assert len(well_set(["A1-H8"])) == 64
    assert well_set(["G11-B2"]) == well_set(["B2-G11"])
    assert len(well_set(["B2-G11"])) == 60


def test_wash_rule_comes_before_the_remove_rule():
    """Remove, then dispense wash buffer and remove it: one wash, as written (v1.1)."""
    steps = [{"op": "remove"}, {"op": "dispense", "reagent": "wash buffer", "volume_ul": 200},
             {"op": "remove"}]
    assert normalize(steps) == [
        {"op": "wash", "repeats": 1, "reagent": "wash buffer", "volume_ul": 200}]


def test_a_wash_made_of_a_dispense_keeps_its_wells():
    steps = [{"op": "dispense", "reagent": "PBS wash", "volume_ul": 100, "wells": ["A1", "A2"]},
             {"op": "remove"}]
    assert normalize(steps)[0]["wells"] == ["A1", "A2"]


def test_washes_of_other_wells_do_not_merge_and_merged_wells_unite():
    steps = [{"op": "wash", "repeats": 2, "wells": ["A1", "A2"]},
             {"op": "wash", "repeats": 1, "wells": ["B1"]}]
    assert len(normalize(steps)) == 2
    steps = [{"op": "wash", "repeats": 2, "wells": ["A1", "A2"]},
             {"op": "wash", "repeats": 1, "wells": ["A2", "A1"]}, {"op": "wash"}]
    merged = normalize(steps)
    assert len(merged) == 1 and merged[0]["repeats"] == 4
    assert set(merged[0]["wells"]) == {"A1", "A2"}


def test_merged_sample_dispenses_take_the_union_of_their_wells():
    steps = [{"op": "dispense", "reagent": "standard", "volume_ul": 50, "wells": ["A1", "A2"]},
             {"op": "dispense", "reagent": "sample", "volume_ul": 50, "wells": ["B1"]}]
    merged = normalize(steps)
    assert len(merged) == 1 and set(merged[0]["wells"]) == {"A1", "A2", "B1"}


def test_wells_count_in_the_score_like_any_stated_parameter():
    expected = {"instrument": [
        {"op": "dispense", "reagent": ["diluent"], "volume_ul": 25, "wells": ["A1", "A2"]}]}
    right = {"instrument": [
        {"op": "dispense", "reagent": "diluent", "volume_ul": 25, "wells": ["A2", "A1"]}]}
    wrong = {"instrument": [{"op": "dispense", "reagent": "diluent", "volume_ul": 25}]}
    assert score_case(expected, right).score == 1.0
    result = score_case(expected, wrong)
    assert result.t == 4 and result.c == 3 and result.score == pytest.approx(0.75)
    assert result.misses["dispense"].params == {"wells": 1}
