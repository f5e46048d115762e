"""read_runs: a campaign folder's runs.csv, one row per run, with the metrics' units."""

import csv
import math
import pathlib
import re

import pandas as pd

from eodbench._files import FormatError, Fields, load_json
from eodbench.units import METRIC_UNITS

_FIRST = ["run", "sample", "scenario", "controller"]
_JOINT_COLUMN = re.compile(r"^(?P<metric>.+)_q(?P<joint>[123])$")


def read_runs(folder):
    """runs.csv of a campaign folder (`eodbench sweep --out DIR`, or `merge`) as a DataFrame.

    `folder` is the folder or its runs.csv. One row per run, in the file's order, with its
    columns as written: run and sample (int64), scenario, controller (str), then one column per
    drawn field named by its JSON pointer (float64, or str for a choice of strings), status
    (str: ok, diverged, invalid, crashed, timed_out), failed (bool), the metrics
    `<key>_q1`..`_q3` and the tool's `<key>` (float64, NaN for an empty cell: no value), and
    reason (str, "" when there is none).

    ``df.attrs["units"]`` maps each metric column to its unit, from the "metrics" map of the
    summary.json beside runs.csv; without one (a runs.csv copied alone, or a summary.json from
    before the map) from eodbench.units.METRIC_UNITS, and ``df.attrs["units_from"]`` says
    which. ``df.attrs["drawn"]`` lists the drawn columns and ``df.attrs["metrics"]`` is the
    map ({key: {"unit", "description"}}).
    Raises FormatError naming the file, the line and the column for a malformed file.
    """
    path = pathlib.Path(folder)
    runs = path if path.suffix == ".csv" and not path.is_dir() else path / "runs.csv"
    try:
        with open(runs, newline="", encoding="utf-8") as stream:
            table = list(csv.reader(stream))
    except FileNotFoundError:
        raise FormatError(f"{runs}: no such file (a campaign folder has it once the sweep, "
                          "or the merge of its shards, is complete)") from None
    except OSError as error:
        raise FormatError(f"{runs}: cannot read it: {error.strerror or error}") from None
    except (UnicodeDecodeError, csv.Error) as error:
        raise FormatError(f"{runs}: not a CSV file of UTF-8 text: {error}") from None
    if not table:
        raise FormatError(f"{runs}: empty; expected a header starting with "
                          f"{','.join(_FIRST)}")
    header, body = table[0], table[1:]
    if header[:4] != _FIRST or "status" not in header or header[-1] != "reason":
        raise FormatError(f"{runs}: line 1: expected the header of runs.csv ("
                          f"{','.join(_FIRST)}, the drawn fields, status, failed, the metrics, "
                          f"reason), got {','.join(header[:6])}...")
    status = header.index("status")
    if header[status + 1] != "failed":
        raise FormatError(f"{runs}: line 1: expected failed after status, got "
                          f"{header[status + 1]}")
    drawn = header[4:status]
    metric_columns = header[status + 2:-1]
    for line, row in enumerate(body, start=2):
        if len(row) != len(header):
            raise FormatError(f"{runs}: line {line}: {len(row)} cells, expected "
                              f"{len(header)} as in the header")

    def column(index, convert, what):
        values = []
        for line, row in enumerate(body, start=2):
            try:
                values.append(convert(row[index]))
            except ValueError:
                raise FormatError(f"{runs}: line {line}: {header[index]}: expected {what}, "
                                  f"got \"{row[index]}\"") from None
        return values

    data = {}
    for i, name in enumerate(header):
        if name in ("run", "sample"):
            data[name] = pd.Series(column(i, _whole, "a whole number ≥ 0"), dtype="int64")
        elif name == "failed":
            data[name] = pd.Series(column(i, _flag, "0 or 1"), dtype="bool")
        elif name in metric_columns:
            data[name] = pd.Series(column(i, _number, "a number or an empty cell"),
                                   dtype="float64")
        elif name in drawn:
            cells = [row[i] for row in body]
            try:
                data[name] = pd.Series([float(c) for c in cells], dtype="float64")
            except ValueError:
                data[name] = pd.Series(cells, dtype=object)
        else:
            data[name] = pd.Series([row[i] for row in body], dtype=object)
    frame = pd.DataFrame(data, columns=header)

    summary = runs.parent / "summary.json"
    metrics = None
    if summary.is_file():
        metrics = Fields(summary).object(load_json(summary, "summary.json"), "metrics", "",
                                         optional=True)
    source = str(summary)
    if metrics is None:
        metrics = {key: {"unit": unit} for key, unit in METRIC_UNITS.items()}
        source = "eodbench.units.METRIC_UNITS"
    known = Fields(source).metric_units({"metrics": metrics})
    units = {}
    for name in metric_columns:
        match = _JOINT_COLUMN.match(name)
        key = match["metric"] if match and match["metric"] in known else name
        if key not in known:
            raise FormatError(f"{source}: metrics: no entry for {key} (column {name} of "
                              f"{runs})")
        units[name] = known[key]
    frame.attrs = {"file": str(runs), "units": units, "units_from": source, "drawn": drawn,
                   "metrics": metrics}
    return frame


def _whole(text):
    if not re.fullmatch(r"[0-9]+", text):
        raise ValueError(text)
    return int(text)


def _flag(text):
    if text not in ("0", "1"):
        raise ValueError(text)
    return text == "1"


def _number(text):
    if text == "":
        return math.nan
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(text)
    return value
