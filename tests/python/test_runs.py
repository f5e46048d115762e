"""read_runs against runs.csv read with csv alone, and its units against summary.json's."""

import math
import shutil

import pytest

import eodbench
from conftest import load
from expected import read_csv


def metric_key(column, units):
    """The metric key of a metric column: `<key>_q1..3` or a tool metric's `<key>`."""
    if column in units:
        return column
    assert column[-3:] in ("_q1", "_q2", "_q3") and column[:-3] in units, column
    return column[:-3]


@pytest.mark.outputs
def test_every_cell_of_runs_csv(outputs):
    header, rows = read_csv(outputs.campaign / "runs.csv")
    frame = eodbench.read_runs(outputs.campaign)
    assert list(frame.columns) == header
    assert len(frame) == len(rows) == 12
    status, reason = header.index("status"), header.index("reason")
    drawn = header[4:status]
    metrics = header[status + 2:reason]
    assert frame.attrs["drawn"] == drawn == ["/payload_mass", "/plant/backlash_deg/1",
                                             "/sensors/mode"]
    for i, row in enumerate(rows):
        for c, (name, cell) in enumerate(zip(header, row)):
            value = frame.iat[i, c]
            if name in ("run", "sample"):
                assert value == int(cell)
            elif name == "failed":
                assert value == (cell == "1") and cell in ("0", "1")
            elif name in metrics:
                assert (math.isnan(value) if cell == "" else value == float(cell)), (i, name)
            elif name == "/sensors/mode":
                assert value == cell
            elif name in drawn:
                assert value == float(cell)
            else:
                assert value == cell, (i, name)
    assert frame["run"].dtype == "int64" and frame["failed"].dtype == bool
    assert all(frame[m].dtype == "float64" for m in metrics)
    # The law that throws: rows with a status, a reason and no metrics.
    crashed = frame[frame.controller == "bad_throw"]
    assert len(crashed) == 3 and (crashed.status == "crashed").all()
    assert crashed["reason"].str.contains("threw in Update").all()
    assert crashed[metrics].isna().all().all()
    assert (frame[frame.controller != "bad_throw"]["reason"] == "").all()


@pytest.mark.outputs
def test_units_come_from_summary_json(outputs, tmp_path):
    summary = load(outputs.campaign / "summary.json")
    units = {key: entry["unit"] for key, entry in summary["metrics"].items()}
    frame = eodbench.read_runs(outputs.campaign / "runs.csv")
    header, _ = read_csv(outputs.campaign / "runs.csv")
    metrics = header[header.index("status") + 2:header.index("reason")]
    assert frame.attrs["units"] == {m: units[metric_key(m, units)] for m in metrics}
    assert frame.attrs["units_from"] == str(outputs.campaign / "summary.json")
    assert frame.attrs["metrics"] == summary["metrics"]
    # A runs.csv copied alone has the same units, from the package's table.
    shutil.copy(outputs.campaign / "runs.csv", tmp_path / "runs.csv")
    alone = eodbench.read_runs(tmp_path)
    assert alone.attrs["units"] == frame.attrs["units"]
    assert alone.attrs["units_from"] == "eodbench.units.METRIC_UNITS"
    assert alone.equals(frame)
