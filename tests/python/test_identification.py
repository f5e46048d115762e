"""read_identification against the committed reports/identification.json read with json alone."""

import math

import pytest

import eodbench
from conftest import SOURCE, load
from expected import PAPER_BESIDE, same

PATH = SOURCE / "reports" / "identification.json"
pytestmark = pytest.mark.committed


def test_the_fit_and_its_ranges():
    doc = load(PATH)
    ident = eodbench.read_identification(PATH)
    assert list(ident.fit.index) == list(doc["fit"]["values"])
    profiles = {p["key"]: p for p in doc["profiles"]}
    for key, value in doc["fit"]["values"].items():
        row = ident.fit.loc[key]
        assert row["value"] == value and row["before"] == doc["before"]["values"][key]
        bounds = doc["procedure"]["bounds"][key]
        assert (row["search_low"], row["search_high"]) == (min(bounds), max(bounds))
        assert [row["prior_low"], row["prior_high"]] == profiles[key]["prior"]
        assert [row["identified_low"], row["identified_high"]] == profiles[key]["identified"]
        assert row["verdict"] == profiles[key]["verdict"]
        assert row["slice_verdict"] == profiles[key]["slice"]["verdict"]
        assert row["unit"] == eodbench.units.EFFECT_UNITS[key]
    assert ident.objective == {
        "before": doc["before"]["objective"], "fit": doc["fit"]["objective"],
        "fit_unrounded": doc["fit_unrounded_objective"],
        "per_latency": {int(k): v for k, v in doc["objective_per_latency"].items()}}
    assert ident.raw == doc


def test_the_fitted_cells_are_in_the_objectives_order():
    doc = load(PATH)
    ident = eodbench.read_identification(PATH)
    assert list(ident.cells.point) == ["before"] * 6 + ["fit"] * 6
    for point in ("before", "fit"):
        rows = ident.cells[ident.cells.point == point].to_dict("records")
        for n, row in enumerate(rows):
            assert row["ours"] == doc[point]["ours"][n]
            assert row["log_ratio"] == doc[point]["log_ratio"][n]
            assert row["paper"] == doc["target"][row["metric"]][row["joint"] - 1]
            # The (metric, joint) of each number is right if its log ratio is its own cell's.
            assert math.log(row["ours"] / row["paper"]) == pytest.approx(row["log_ratio"],
                                                                         abs=1e-12)
            assert row["unit"] == {"settling_time": "s", "rmse_10s": "deg"}[row["metric"]]
        assert {(r["metric"], r["joint"]) for r in rows} == {
            (m, j) for m in ("settling_time", "rmse_10s") for j in (1, 2, 3)}


def test_profiles_basins_and_the_evidence_set():
    doc = load(PATH)
    ident = eodbench.read_identification(PATH)
    expected = []
    for p in doc["profiles"]:
        expected += [(p["key"], "profile", x, y) for x, y in zip(p["values"], p["objective"])]
        expected += [(p["key"], "slice", x, y) for x, y in zip(p["slice"]["values"],
                                                               p["slice"]["objective"])]
    assert list(ident.profiles.itertuples(index=False, name=None)) == expected
    for name, frame, keys in (("basins", ident.basins, ["objective", "ok", "starts"]),
                              ("evidence_set", ident.evidence_set, ["label", "objective"])):
        assert len(frame) == len(doc[name])
        for i, point in enumerate(doc[name]):
            assert list(frame.columns) == keys + list(point["values"])
            row = frame.iloc[i]
            for key in keys:
                assert row[key] == point[key]
            for key, value in point["values"].items():
                assert row[key] == value


def test_out_of_sample_cells_and_claims():
    doc = load(PATH)
    ident = eodbench.read_identification(PATH)
    cells = doc["out_of_sample"]["cells"]
    assert len(ident.out_of_sample) == len(cells)
    for i, cell in enumerate(cells):
        row = ident.out_of_sample.iloc[i].to_dict()
        for key, value in cell.items():
            assert same(row[key], value), (i, key)
        assert row["unit"] == eodbench.units.METRIC_UNITS[cell["metric"]]
    assert ident.claims.to_dict("records") == [
        {k: c[k] for k in ("id", "claim", "holds", "evidence")}
        for c in doc["out_of_sample"]["claims"]]


def test_the_paper_columns_are_the_ones_its_cells_are_set_beside():
    # identification.json sets each predicted cell beside the paper's number; reports/paper.json
    # holds the paper's tables. Both the reader's table and the tests' agree with them.
    paper = load(SOURCE / "reports" / "paper.json")["experiments"]
    cells = load(PATH)["out_of_sample"]["cells"]
    assert {c["metric"] for c in cells} == set(PAPER_BESIDE) == set(eodbench.units.PAPER_COLUMNS)
    assert eodbench.units.PAPER_COLUMNS == PAPER_BESIDE
    for c in cells:
        column = paper[c["experiment"]][PAPER_BESIDE[c["metric"]]][c["controller"]]
        assert same(column[c["joint"] - 1], c["paper"]), c
