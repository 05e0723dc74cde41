"""The FORMAT.md score: normalization rules, value matching, alignment, T/C/P, misses."""

from __future__ import annotations

import json

import pytest

from plateflow.evaluation.score import normalize, satisfies, score_case, score_dir


def case(*steps):
    return {"instrument": list(steps)}


def test_rule_1_unknown_ops_are_dropped():
    assert normalize([{"op": "lid"}, {"op": "read"}, {"op": "dance"}]) == [{"op": "read"}]


def test_rule_2_remove_before_wash_is_dropped():
    steps = [{"op": "remove"}, {"op": "wash", "repeats": 3}, {"op": "remove"}]
    assert normalize(steps) == [{"op": "wash", "repeats": 3}, {"op": "remove"}]


def test_rule_3_wash_liquid_added_then_removed_is_one_wash():
    steps = [{"op": "dispense", "reagent": "1X Wash Buffer", "volume_ul": 300},
             {"op": "remove"}, {"op": "dispense", "reagent": "wash buffer", "volume_ul": 300},
             {"op": "remove"}]
    assert normalize(steps) == [
        {"op": "wash", "repeats": 2, "reagent": "1X Wash Buffer / wash buffer", "volume_ul": 300}]


def test_rule_4_consecutive_washes_merge_when_volumes_agree():
    steps = [{"op": "wash", "repeats": 2, "volume_ul": 300}, {"op": "wash"},
             {"op": "wash", "repeats": {"min": 3, "max": 5}, "volume_ul": 300},
             {"op": "wash", "volume_ul": 200}]
    assert normalize(steps) == [
        {"op": "wash", "repeats": {"min": 6, "max": 8}, "volume_ul": 300},
        {"op": "wash", "volume_ul": 200}]


def test_rule_5_sample_like_dispenses_of_one_volume_merge():
    steps = [{"op": "dispense", "reagent": "blank", "volume_ul": 20},
             {"op": "dispense", "reagent": "Standards", "volume_ul": 20},
             {"op": "dispense", "reagent": "controls", "volume_ul": 25},
             {"op": "dispense", "reagent": "detection antibody", "volume_ul": 25}]
    merged = normalize(steps)
    assert [s["reagent"] for s in merged] == ["blank / Standards", "controls",
                                              "detection antibody"]


@pytest.mark.parametrize("param, expected, predicted, ok", [
    ("volume_ul", 100, 100.0000001, True), ("volume_ul", 100, 101, False),
    ("volume_ul", [5, 25], 25, True), ("volume_ul", [5, 25], 10, False),
    ("duration_s", {"min": 900, "max": 1800}, 1200, True),
    ("duration_s", {"min": 900, "max": 1800}, 1801, False),
    ("temperature_c", "RT", 20, True), ("temperature_c", "RT", 26, False),
    ("temperature_c", "RT", "room temperature", True),
    ("reagent", ["detection antibody"], "Biotinylated Detection-Antibody", True),
    ("reagent", ["stop", "hcl"], "1 M HCl", True), ("reagent", ["tmb"], "substrate", False),
    ("mode", ["luminescence"], "luminescence", True),
    ("reference_nm", [620, 630], [620, 630], True), ("reference_nm", 620, [620, 630], False),
    ("duration_s", {"min": 600, "max": 1200}, {"min": 700, "max": 900}, True),
    ("volume_ul", 100, None, False), ("volume_ul", 100, "a lot", False),
    ("volume_ul", 100, True, False),
])
def test_value_matching(param, expected, predicted, ok):
    assert satisfies(param, expected, predicted) is ok


def test_perfect_prediction_scores_one():
    expected = case({"op": "dispense", "reagent": ["sample"], "volume_ul": 100},
                    {"op": "incubate", "duration_s": 3600, "temperature_c": "RT"},
                    {"op": "read", "wavelength_nm": 450})
    predicted = case({"op": "dispense", "reagent": "Sample", "volume_ul": 100},
                     {"op": "incubate", "duration_s": 3600, "temperature_c": 20},
                     {"op": "read", "mode": "absorbance", "wavelength_nm": 450})
    result = score_case(expected, predicted)
    assert (result.t, result.c, result.p, result.score) == (8, 8, 0, 1.0)
    assert result.exact and result.misses == {}


def test_missing_wrong_and_extra_steps_cost_as_specified():
    expected = case({"op": "dispense", "reagent": ["conjugate"], "volume_ul": 100},
                    {"op": "wash", "repeats": 4, "volume_ul": 300},
                    {"op": "incubate", "duration_s": 1800},
                    {"op": "read", "wavelength_nm": 450})
    predicted = case({"op": "dispense", "reagent": "conjugate", "volume_ul": 50},
                     {"op": "shake", "duration_s": 10, "speed_rpm": 500},
                     {"op": "incubate", "duration_s": 1800},
                     {"op": "read", "wavelength_nm": 450})
    result = score_case(expected, predicted)
    # T = 3 + 3 + 2 + 2; C = 2 (volume wrong) + 0 (wash missing) + 2 + 2; P = 1 + 2 (shake)
    assert (result.t, result.c, result.p) == (10, 6, 3)
    assert result.score == pytest.approx(0.3)
    assert result.misses["wash"].missing == 1
    assert result.misses["shake"].extra == 1
    assert result.misses["dispense"].params == {"volume_ul": 1}


def test_alignment_keeps_order_and_maximizes_credit():
    expected = case({"op": "dispense", "reagent": ["a"], "volume_ul": 10},
                    {"op": "dispense", "reagent": ["b"], "volume_ul": 20})
    predicted = case({"op": "dispense", "reagent": "b", "volume_ul": 20})
    result = score_case(expected, predicted)
    assert result.pairs == [(1, 0)] and result.c == 3
    crossing = score_case(case({"op": "read"}, {"op": "wash"}),
                          case({"op": "wash"}, {"op": "read"}))
    assert crossing.c == 1 and crossing.p == 1  # one pair at most: order is kept


def test_negative_example_scores_one_only_when_empty():
    assert score_case(case(), case()).score == 1.0
    assert score_case(case(), case()).negative
    assert score_case(case(), case({"op": "read"})).score == 0.0


def test_score_is_never_negative():
    result = score_case(case({"op": "read"}), case(*[{"op": "wash", "repeats": 3}] * 1,
                                                     {"op": "shake"}, {"op": "dispense"}))
    assert result.score == 0.0 and result.p > result.c


def test_score_dir_scores_every_case_and_keeps_errors(tmp_path):
    (tmp_path / "one.txt").write_text("Add 100 µL of sample to each well.\nRead at 450 nm.\n")
    (tmp_path / "one.json").write_text(json.dumps({"id": "one", "instrument": [
        {"op": "dispense", "reagent": ["sample"], "volume_ul": 100},
        {"op": "read", "wavelength_nm": 450}]}))
    (tmp_path / "two.txt").write_text("nothing to see")
    (tmp_path / "two.json").write_text(json.dumps({"id": "two", "notes": "EXCLUDE: no plate",
                                                   "instrument": []}))

    def predict(text):
        if text.startswith("nothing"):
            raise RuntimeError("scripted failure")
        return {"instrument": [{"op": "dispense", "reagent": "sample", "volume_ul": 100},
                               {"op": "read", "wavelength_nm": 450}]}

    summary = score_dir(tmp_path, predict)
    assert [c.case for c in summary.cases] == ["one", "two"]
    assert summary.mean == 1.0 and summary.exact == 2
    assert summary.cases[1].negative and "scripted failure" in summary.cases[1].error


DEV_FLOOR = 0.990
"""The shared set's figure as last measured (0.995 over 29 cases, 28 exact) minus 0.005: a
regression floor.

It is not the goal (issue 13 asks for 0.92); raise it whenever the parser gets better.
"""


def test_dev_set_does_not_fall_below_its_last_measured_figure(shared_dev):
    from plateflow.parse import parse_protocol, to_bench

    summary = score_dir(shared_dev, lambda text: to_bench(parse_protocol(text)))
    assert summary.count >= 29
    assert summary.mean >= DEV_FLOOR, [(c.case, round(c.score, 3)) for c in summary.cases]


def test_bundled_benchmark_score(repo):
    from plateflow.parse import parse_protocol, to_bench

    cases = repo / "benchmarks" / "elisa"
    if not cases.is_dir():
        pytest.skip("benchmarks/elisa is not present")
    summary = score_dir(cases, lambda text: to_bench(parse_protocol(text)))
    assert summary.mean >= 0.85, [(c.case, round(c.score, 3)) for c in summary.cases]
    assert not [c.case for c in summary.cases if c.error]
