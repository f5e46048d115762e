"""read_trace against the trace CSVs read with csv alone; the attached units against physics."""

import math

import numpy as np
import pytest

import eodbench
from conftest import SOURCE, load
from expected import read_csv

BASE = ["t", "qd1", "qd2", "qd3", "q1", "q2", "q3", "u1", "u2", "u3", "dq1", "dq2", "dq3",
        "qm1", "qm2", "qm3", "dqm1", "dqm2", "dqm3", "sample"]
TO_DEGREES = {"rad": 180 / math.pi, "deg": 1.0}


def traces(outputs):
    files = sorted(outputs.traces.glob("*.csv")) + sorted((outputs.campaign / "traces").glob(
        "*-sample0.csv"))
    assert len(files) == 8 + 3  # 2 scenarios x 4 laws; the campaign's 3 laws that ran
    return files


@pytest.mark.outputs
def test_every_cell_of_every_trace(outputs):
    for path in traces(outputs):
        header, rows = read_csv(path)
        frame = eodbench.read_trace(path)
        assert header[:20] == BASE
        signals = [column.split("[")[0] for column in header[20:]]
        assert list(frame.columns) == BASE + signals
        assert frame.attrs["signals"] == signals and signals, path
        assert len(frame) == len(rows)
        cells = np.array(rows, dtype=object)
        assert set(cells[:, 19]) <= {"0", "1"}
        assert np.array_equal(frame["sample"].to_numpy(), cells[:, 19] == "1")
        numbers = np.delete(cells, 19, axis=1).astype(float)  # float() of each cell
        assert np.array_equal(frame.drop(columns="sample").to_numpy(), numbers), path.name
        assert frame["sample"].dtype == bool
        assert all(frame[c].dtype == "float64" for c in frame.columns if c != "sample")


@pytest.mark.outputs
def test_the_units_are_attached_and_right(outputs):
    for path in traces(outputs):
        header, _ = read_csv(path)
        frame = eodbench.read_trace(path)
        units = frame.attrs["units"]
        assert set(units) == set(frame.columns)
        # A signal's unit is the one its header gives: <law>.<signal>[<unit>].
        for column in header[20:]:
            name, unit = column[:-1].split("[")
            assert units[name] == unit, column
        assert {c: units[c] for c in BASE} == {name: unit for name, unit, _ in
                                               eodbench.units.TRACE_COLUMNS}
        # And the units say what the numbers are. Time in s: one row per 1 ms physics step.
        assert np.allclose(np.diff(frame["t"]), 0.001) and units["t"] == "s"
        scenario = load(outputs.root / ("exp1.json" if path.name.startswith("exp1")
                                        else "knocks.json"))
        assert frame["t"].iloc[-1] == pytest.approx(scenario["duration"])
        for j in (1, 2, 3):
            # Angles in deg: the run starts at the scenario's initial pose, given in degrees.
            assert units[f"q{j}"] == "deg"
            assert frame[f"q{j}"].iloc[0] == pytest.approx(scenario["initial_pose"][j - 1])
            # Rates in deg/s: integrated over the time in s, they give the angle's change in deg
            # (to 0.02 deg, over moves of 10-15 deg in exp1; a rate in rad/s would miss by 98 %).
            assert units[f"dq{j}"] == "deg/s"
            q, rate, t = (frame[c].to_numpy() for c in (f"q{j}", f"dq{j}", "t"))
            moved = np.concatenate([[0.0], np.cumsum((rate[1:] + rate[:-1]) / 2 * np.diff(t))])
            assert np.abs(moved - (q - q[0])).max() < 0.01 * np.abs(q - q[0]).max() + 0.02, (
                path.name, j)
            # Volts, within the ±12 V clamp; the reading within a fraction of a degree.
            assert units[f"u{j}"] == "V" and np.abs(frame[f"u{j}"]).max() <= 12.0
            assert units[f"qm{j}"] == "deg"
            assert np.median(np.abs(frame[f"qm{j}"] - frame[f"q{j}"])) < 0.5
        # One control sample per 10 ms.
        assert units["sample"] == "1" and frame["sample"].sum() == pytest.approx(
            len(frame) / 10, abs=1)
        # Every law's error_j is the reference minus the reading, in the unit its column says.
        samples = frame[frame["sample"]]
        for j in (1, 2, 3):
            (name,) = [s for s in frame.attrs["signals"] if s.endswith(f".error{j}")]
            degrees = samples[name] * TO_DEGREES[units[name]]
            assert np.abs(degrees - (samples[f"qd{j}"] - samples[f"qm{j}"])).max() < 1e-9, name


@pytest.mark.committed
def test_the_base_columns_are_the_ones_the_writer_writes():
    # bench/runner/simulation.cc, TraceCsv: the header it writes before the signals.
    source = (SOURCE / "bench" / "runner" / "simulation.cc").read_text(encoding="utf-8")
    assert '"' + ",".join(BASE) + '"' in source
    assert [name for name, _, _ in eodbench.units.TRACE_COLUMNS] == BASE


@pytest.mark.committed
def test_the_base_units_are_the_formats_pages():
    # docs/formats.md, "Trace CSV": one table row per group of columns, "| `q1`, `q2` | deg |".
    text = (SOURCE / "docs" / "formats.md").read_text(encoding="utf-8")
    section = text[text.index("## Trace CSV"):]
    section = section[:section.index("\n## ", 1)]
    documented = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 3 or not cells[0].startswith("`") or cells[0].startswith("`<law>"):
            continue
        for name in cells[0].split(","):
            documented[name.strip().strip("`")] = cells[1]
    ours = {name: unit for name, unit, _ in eodbench.units.TRACE_COLUMNS}
    assert set(documented) == set(ours) == set(BASE)
    for name in BASE:
        # The page writes the flag's unit as "0 or 1"; the reader as "1", dimensionless.
        assert ours[name] == ("1" if documented[name] == "0 or 1" else documented[name]), name
