"""read_tables, read_segments, read_pulses: `eodbench tables`' tables.json as DataFrames."""

import math

import pandas as pd

from eodbench._files import FormatError, Fields, load_json
from eodbench.units import JOINT_COUNTS, METRIC_UNITS, PAPER_COLUMNS, PULSE_UNITS, SEGMENT_UNITS

COLUMNS = ["section", "scenario", "controller", "joint", "metric", "value", "unit", "paper"]
_RUN_COLUMNS = ["section", "scenario", "controller", "joint"]


class _Tables:
    """One tables.json, read: its units and its finished runs, in report order."""

    def __init__(self, path):
        self.document = load_json(path, "tables.json")
        self.f = f = Fields(path)
        self.path = path
        self.units = f.metric_units(self.document)
        self.metrics = f.object(self.document, "metrics", "", optional=True)
        if self.units is None:  # a tables.json from before the "metrics" map
            self.units = dict(METRIC_UNITS)
            self.metrics = {k: {"unit": u} for k, u in METRIC_UNITS.items()}
        self.controllers = f.array(self.document, "controllers", "")
        for i, c in enumerate(self.controllers):
            if not isinstance(c, str):
                f.fail(f"controllers[{i}]", "a controller's name", c)
        self.failures = []
        self.parameters = {}

    def unit(self, key, where, extra):
        """The unit of `key`: the file's "metrics" map, else `extra` (keys that are no metric)."""
        unit = self.units.get(key, extra.get(key))
        if unit is None:
            raise FormatError(f"{self.f.file}: {where}: {key} has no unit (it is neither in the "
                              "file's \"metrics\" map nor a key eodbench.units knows)")
        return unit

    def runs(self):
        """(section title, scenario, controller, run object, where, paper experiment or None)
        for every run that finished; the others go to self.failures."""
        f = self.f
        experiments = f.object(self.document, "experiments", "")
        paper_of = f.object(self.document, "paper_of", "")
        paper = f.object(self.document, "paper", "")
        for s, section in enumerate(f.array(self.document, "sections", "")):
            title = f.text(section, "title", f"sections[{s}]")
            for i, scenario in enumerate(f.array(section, "scenarios", f"sections[{s}]")):
                if not isinstance(scenario, str):
                    f.fail(f"sections[{s}].scenarios[{i}]", "a scenario's name", scenario)
                runs = f.object(experiments, scenario, "experiments")
                experiment = paper_of.get(scenario)
                paper_experiment = (f.object(paper, experiment, "paper")
                                    if isinstance(experiment, str) else None)
                for controller in self.controllers:
                    where = f"experiments.{scenario}.{controller}"
                    run = f.object(runs, controller, f"experiments.{scenario}")
                    status = f.text(run, "status", where)
                    if status != "ok":
                        failure = f.object(run, "failure", where)
                        entry = {
                            "scenario": scenario, "controller": controller, "status": status,
                            "time": f.number(f.get(failure, "time", where + ".failure"),
                                             where + ".failure.time"),
                            "reason": f.text(failure, "reason", where + ".failure")}
                        if entry not in self.failures:  # a scenario in two sections
                            self.failures.append(entry)
                        continue
                    self.parameters.setdefault(scenario, {})[controller] = dict(
                        f.object(run, "parameters", where))
                    yield title, scenario, controller, run, where, (experiment, paper_experiment)

    def joints(self, run, where):
        """(joint number, joint object, where) of a finished run."""
        for j, joint in enumerate(self.f.array(run, "joints", where)):
            at = f"{where}.joints[{j}]"
            number = self.f.get(joint, "joint", at)
            if isinstance(number, bool) or number not in (1, 2, 3):
                self.f.fail(at + ".joint", "1, 2 or 3", number)
            yield number, joint, at

    def attrs(self, **extra):
        return {"file": str(self.path), "metrics": self.metrics, "failures": self.failures,
                "parameters": self.parameters,
                "provenance": self.f.object(self.document, "provenance", "", optional=True) or {},
                **extra}


def read_tables(path):
    """tables.json as a long DataFrame, one row per (section, scenario, controller, joint, metric).

    Columns: section (the section's title), scenario, controller, joint (1-3; <NA> for the
    tool's metrics, one value per run), metric (the key in tables.json), value (float; NaN
    where tables.json has null, e.g. a settling time that never came), unit (from the file's
    "metrics" map; "1" for the counts measured_segments and unsettled_segments), paper (the
    paper's value for that cell: its settling time, RMSE and IAE beside our settling_time,
    rmse_10s and iae_paper, for the scenarios that stand for one of its experiments and the
    controllers of its tables; NaN elsewhere, and for the paper's dash: never settled).

    Rows come in report order: sections, their scenarios, the controllers, the joints, each
    joint's numbers in the file's order, then the tool's. A joint's segments and pulses are
    read_segments' and read_pulses'. Only runs that finished ("ok") have rows; the others are
    in ``df.attrs["failures"]`` ([{"scenario", "controller", "status", "time", "reason"}]).
    ``df.attrs`` also holds "metrics" ({key: {"unit", "description"}}, the file's map),
    "parameters" ({scenario: {controller: {name: value}}}, as run), "provenance" and "file".

    A tables.json from before the "metrics" map takes its units from eodbench.units.
    Raises FormatError (naming the file and the field) for anything eodbench would not write.
    """
    t = _Tables(path)
    f = t.f
    rows = {name: [] for name in COLUMNS}

    def add(section, scenario, controller, joint, metric, value, unit, paper_value):
        for name, x in zip(COLUMNS, (section, scenario, controller, joint, metric, value, unit,
                                     paper_value)):
            rows[name].append(x)

    for title, scenario, controller, run, where, (experiment, paper) in t.runs():
        for number, joint, at in t.joints(run, where):
            for key, value in joint.items():
                if key in ("joint", "segments", "disturbances"):
                    continue
                add(title, scenario, controller, number, key,
                    f.number(value, f"{at}.{key}", nullable=True),
                    t.unit(key, f"{at}.{key}", JOINT_COUNTS),
                    _paper_value(f, paper, key, controller, number, f"paper.{experiment}"))
        tool = f.object(run, "tool", where, optional=True)
        for key, value in (tool or {}).items():
            add(title, scenario, controller, pd.NA, key,
                f.number(value, f"{where}.tool.{key}", nullable=True),
                t.unit(key, f"{where}.tool.{key}", {}), math.nan)

    frame = pd.DataFrame({
        "section": pd.Series(rows["section"], dtype=object),
        "scenario": pd.Series(rows["scenario"], dtype=object),
        "controller": pd.Series(rows["controller"], dtype=object),
        "joint": pd.Series(rows["joint"], dtype="Int64"),
        "metric": pd.Series(rows["metric"], dtype=object),
        "value": pd.Series(rows["value"], dtype="float64"),
        "unit": pd.Series(rows["unit"], dtype=object),
        "paper": pd.Series(rows["paper"], dtype="float64"),
    })
    frame.attrs = t.attrs()
    return frame


def read_segments(path):
    """Every joint's segments of tables.json: one row per (section, scenario, controller,
    joint, segment).

    A segment is a stretch of the reference between two of its changes (bench/metrics/
    README.md). Columns: section, scenario, controller, joint, segment (0, 1, ... in time
    order), then the segment's keys as tables.json has them: start, end (s), e0 (deg, |e| at
    its start), skipped (bool), settling_time, max_error_after_band, steady_rmse, limit_cycle,
    overshoot, rise_time, peak_time (float, NaN for null). ``df.attrs["units"]`` gives each
    column's unit; the other attrs are read_tables'.
    """
    return _nested(path, "segments", "segment", SEGMENT_UNITS, booleans={"skipped"})


def read_pulses(path):
    """Every joint's torque pulses (a scenario's "disturbances") of tables.json: one row per
    (section, scenario, controller, joint, pulse).

    Columns: section, scenario, controller, joint, pulse (0, 1, ... in time order), start, end,
    window_end (s), peak_deviation (deg), recovery_time (s after the pulse's end; NaN: never
    recovered). ``df.attrs["units"]`` gives each column's unit; the other attrs are
    read_tables'. Empty (with these columns) when no scenario has pulses.
    """
    return _nested(path, "disturbances", "pulse", PULSE_UNITS, booleans=set(),
                   empty=["start", "end", "window_end", "peak_deviation", "recovery_time"])


def _nested(path, key, index_name, extra_units, booleans, empty=()):
    t = _Tables(path)
    f = t.f
    rows = []
    units = {}
    for title, scenario, controller, run, where, _ in t.runs():
        for number, joint, at in t.joints(run, where):
            for n, item in enumerate(f.array(joint, key, at)):
                here = f"{at}.{key}[{n}]"
                if not isinstance(item, dict):
                    f.fail(here, "an object", item)
                row = {"section": title, "scenario": scenario, "controller": controller,
                       "joint": number, index_name: n}
                for name, value in item.items():
                    if name == "joint":
                        if value != number:
                            f.fail(f"{here}.joint", f"{number}, its joint's number", value)
                        continue
                    if name in booleans:
                        if not isinstance(value, bool):
                            f.fail(f"{here}.{name}", "true or false", value)
                        row[name] = value
                    else:
                        row[name] = f.number(value, f"{here}.{name}", nullable=True)
                    units[name] = t.unit(name, f"{here}.{name}", extra_units)
                rows.append(row)
    # The bounds first (start, end, ...), then the metrics in the file's order.
    keys = list(dict.fromkeys(k for row in rows for k in row))[len(_RUN_COLUMNS) + 1:]
    keys = [k for k in extra_units if k in keys] + [k for k in keys if k not in extra_units]
    frame = pd.DataFrame(rows, columns=_RUN_COLUMNS + [index_name] + (keys if rows else
                                                                       list(empty)))
    if not rows:  # no file's map names the pulses' metrics then
        units = {name: t.units.get(name, METRIC_UNITS.get(name, extra_units.get(name)))
                 for name in empty}
    frame["joint"] = frame["joint"].astype("int64")
    frame[index_name] = frame[index_name].astype("int64")
    frame.attrs = t.attrs(units=units)
    return frame


def _paper_value(f, experiment, metric, controller, joint, where):
    """The paper's number beside our `metric` for this cell, or NaN."""
    column = PAPER_COLUMNS.get(metric)
    if experiment is None or column is None:
        return math.nan
    table = f.object(experiment, column, where, optional=True) or {}
    row = table.get(controller)
    if row is None:
        return math.nan
    if not isinstance(row, list) or len(row) != 3:
        f.fail(f"{where}.{column}.{controller}", "an array of 3 numbers", row)
    return f.number(row[joint - 1], f"{where}.{column}.{controller}[{joint - 1}]", nullable=True)
