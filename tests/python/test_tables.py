"""read_tables, read_segments, read_pulses against tables.json read with json alone."""

import copy
import json

import pandas as pd
import pytest

import eodbench
from conftest import SOURCE, load
from expected import COUNTS, frame_cells, nested_rows, same, table_cells


def check_tables(path):
    doc = load(path)
    frame = eodbench.read_tables(path)
    assert list(frame.columns) == ["section", "scenario", "controller", "joint", "metric", "value",
                                   "unit", "paper"]
    expected = table_cells(doc)
    got = frame_cells(frame)
    assert set(got) == set(expected)  # every value, each once
    assert len(frame) == len(expected)
    for key, (value, paper) in expected.items():
        row = got[key]
        assert same(row.value, value), key
        assert same(row.paper, paper), key
    assert frame["value"].dtype == "float64" and frame["paper"].dtype == "float64"
    assert str(frame["joint"].dtype) == "Int64"
    # Some cells have a paper value, and some values are null (in the committed tables): the
    # checks above saw both kinds.
    assert frame["paper"].notna().any() == any(p is not None for _, p in expected.values())
    return doc, frame


@pytest.mark.outputs
def test_every_value_of_a_small_runs_tables_json(outputs):
    doc, frame = check_tables(outputs.tables)
    # The units are the file's "metrics" map's; the segment counts, which are no metric, "1".
    units = {key: entry["unit"] for key, entry in doc["metrics"].items()}
    for row in frame.itertuples(index=False):
        assert row.unit == (units[row.metric] if row.metric not in COUNTS else "1"), row
    assert set(frame["metric"]) - COUNTS <= set(units)
    assert frame.attrs["metrics"] == doc["metrics"]
    assert frame.attrs["failures"] == []
    assert frame.attrs["provenance"] == doc["provenance"]
    for scenario, runs in doc["experiments"].items():
        for controller, run in runs.items():
            assert frame.attrs["parameters"][scenario][controller] == run["parameters"]
    # exp1 stands for the paper's exp1: its settling, RMSE and IAE cells have the paper's value.
    beside = frame[(frame.scenario == "exp1") & frame.controller.isin(["pid", "rcsmc", "abftsmc"])
                   & frame.metric.isin(["settling_time", "rmse_10s", "iae_paper"])]
    assert len(beside) == 27 and beside["paper"].notna().all()


@pytest.mark.committed
def test_every_value_of_the_committed_tables_json():
    check_tables(SOURCE / "reports" / "tables.json")


def check_nested(path, reader, list_key, index):
    doc = load(path)
    frame = reader(path)
    expected = nested_rows(doc, list_key)
    assert len(frame) == len(expected)
    for row in frame.to_dict("records"):
        item = expected[(row["section"], row["scenario"], row["controller"], row["joint"],
                         row[index])]
        assert set(row) == {"section", "scenario", "controller", "joint", index} | (
            set(item) - {"joint"})
        for key, value in item.items():
            if key != "joint":
                assert same(row[key], value), (key, row)
    return doc, frame


@pytest.mark.outputs
def test_segments_and_pulses_of_a_small_run(outputs):
    doc, segments = check_nested(outputs.tables, eodbench.read_segments, "segments", "segment")
    assert len(segments) > 0 and segments["skipped"].dtype == bool
    units = {key: entry["unit"] for key, entry in doc["metrics"].items()}
    for column, unit in segments.attrs["units"].items():
        assert unit == units.get(column, eodbench.units.SEGMENT_UNITS.get(column)), column
    assert set(segments.attrs["units"]) == set(segments.columns[5:])
    doc, pulses = check_nested(outputs.tables, eodbench.read_pulses, "disturbances", "pulse")
    assert len(pulses) > 0  # the knocks' first pulse, on every joint it hits
    assert pulses.attrs["units"]["peak_deviation"] == units["peak_deviation"]
    assert pulses.attrs["units"]["recovery_time"] == units["recovery_time"]


@pytest.mark.committed
def test_segments_and_pulses_of_the_committed_tables():
    check_nested(SOURCE / "reports" / "tables.json", eodbench.read_segments, "segments",
                 "segment")
    check_nested(SOURCE / "reports" / "tables.json", eodbench.read_pulses, "disturbances",
                 "pulse")


@pytest.mark.committed
def test_a_diverged_run_has_no_rows_and_is_listed(tmp_path):
    # The form TablesJson writes for a run that diverged (bench/report/tables.cc).
    doc = load(SOURCE / "reports" / "tables.json")
    diverged = copy.deepcopy(doc)
    diverged["experiments"]["exp2"]["rcsmc"] = {
        "status": "diverged", "failure": {"time": 1.25, "reason": "mj_step: warning"},
        "joints": None, "tool": None}
    path = tmp_path / "tables.json"
    path.write_text(json.dumps(diverged), encoding="utf-8")
    frame = eodbench.read_tables(path)
    assert frame.attrs["failures"] == [{"scenario": "exp2", "controller": "rcsmc",
                                        "status": "diverged", "time": 1.25,
                                        "reason": "mj_step: warning"}]
    assert not ((frame.scenario == "exp2") & (frame.controller == "rcsmc")).any()
    whole = eodbench.read_tables(SOURCE / "reports" / "tables.json")
    lost = (whole.scenario == "exp2") & (whole.controller == "rcsmc")
    assert len(frame) == len(whole) - lost.sum() and lost.sum() > 0


@pytest.mark.committed
def test_usable_as_a_dataframe():
    # What a reader does with it: our RMSE beside the paper's, per joint.
    frame = eodbench.read_tables(SOURCE / "reports" / "tables.json")
    rmse = frame[(frame.metric == "rmse_10s") & (frame.scenario == "exp1")].pivot(
        index="controller", columns="joint", values="value")
    assert list(rmse.columns) == [1, 2, 3]
    assert set(rmse.index) == set(load(SOURCE / "reports" / "tables.json")["controllers"])
    assert isinstance(rmse.loc["pid", 1], float)
    assert pd.isna(frame[frame.metric == "tool_rmse"]["joint"]).all()
